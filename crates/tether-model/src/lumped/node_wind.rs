//! The wind at the nodes as the force kernel reads it (docs/model.md §14.7): one pair for every
//! node (the uniform field's fast path) or one pair per node (shear, turbulence).

/// The wind at the nodes as the kernel reads it: one pair everywhere, or one per node.
pub(super) trait NodeWind: Copy {
    /// (horizontal, vertical) at node `i`.
    fn at(&self, i: usize) -> [f64; 2];
    /// The same wind read at nodes 0..`len` only (slices of that length, so that a loop below
    /// `len` has no bounds checks).
    fn first(self, len: usize) -> Self;
}

/// The same (horizontal, vertical) wind at every node.
#[derive(Clone, Copy)]
pub(super) struct UniformWind(pub [f64; 2]);

impl NodeWind for UniformWind {
    #[inline(always)]
    fn at(&self, _: usize) -> [f64; 2] {
        self.0
    }
    #[inline(always)]
    fn first(self, _: usize) -> Self {
        self
    }
}

/// One wind per node: horizontal `wx[i]`, vertical `wy[i]`.
#[derive(Clone, Copy)]
pub(super) struct PerNodeWind<'a> {
    pub wx: &'a [f64],
    pub wy: &'a [f64],
}

impl NodeWind for PerNodeWind<'_> {
    #[inline(always)]
    fn at(&self, i: usize) -> [f64; 2] {
        [self.wx[i], self.wy[i]]
    }
    #[inline(always)]
    fn first(self, len: usize) -> Self {
        PerNodeWind {
            wx: &self.wx[..len],
            wy: &self.wy[..len],
        }
    }
}
