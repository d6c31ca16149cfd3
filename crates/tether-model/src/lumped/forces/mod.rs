//! Forces on the nodes of the lumped-mass cable: axial elasticity and damping (tension only),
//! gravity, Morison drag in the wind relative to each node, and the penalty ground.
//!
//! The discretisation follows the MoorDyn line model (Hall & Goupee 2015) in 2-D so that the two can
//! be compared node for node: N segments of unstretched length L0 = l/N between nodes 0..=N (node 0
//! is the anchor, node N carries the UAV); every node owns half of each adjacent segment for its
//! mass, weight, drag and ground contact; the drag at an interior node uses the tangent through its
//! two neighbours, at the top node the direction of the top segment.

mod constants;
mod dispatch;
mod kernels;
mod switches;

pub(crate) use constants::{axial_force, CableConstants};
pub(crate) use dispatch::{avx2_available, node_forces, state_derivative};

/// The kernel's loops run over whole multiples of this many nodes or segments (one AVX2 vector of
/// `f64`, the vectoriser's step), so that no scalar remainder iterations are left.
const LANES: usize = 4;

/// Node and segment data of one force evaluation, one array per component (structure of arrays,
/// so that the loops over nodes and segments vectorise). The arrays are padded past node N and
/// segment N − 1 to whole multiples of [`LANES`]; the padding is computed on and never read back.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ForceScratch {
    /// Number of segments N.
    n: usize,
    /// Node positions x, y and velocities vx, vy of nodes 0..=N (node 0, the anchor, stays at 0).
    x: Vec<f64>,
    y: Vec<f64>,
    vx: Vec<f64>,
    vy: Vec<f64>,
    /// The wind (horizontal, vertical) at nodes 0..=N (m/s), set by the caller before
    /// [`node_forces`] ([`ForceScratch::wind_mut`]); not read while `uniform_wind` is set.
    wx: Vec<f64>,
    wy: Vec<f64>,
    /// The one wind at every node ([`ForceScratch::set_uniform_wind`]): the kernel then reads this
    /// pair instead of the arrays (the paper's field, docs/model.md §14.2).
    uniform_wind: Option<[f64; 2]>,
    /// Whether [`ForceScratch::set_uniform_wind`] takes the fast path above (default) or fills the
    /// arrays like a sheared field (for the benchmark that compares the two).
    uniform_fast_path: bool,
    /// Unit vector (ux, uy) of segments 0..N from the lower to the upper node (segment j joins
    /// nodes j and j+1; zero for a zero-length segment).
    ux: Vec<f64>,
    uy: Vec<f64>,
    /// Stretched length of segments 0..N (m).
    length: Vec<f64>,
    /// Axial force of segments 0..N, ≥ 0 (elastic + damping, zero when slack) (N); negative only
    /// with `bilateral`.
    force: Vec<f64>,
    /// Net force (fx, fy) on nodes 0..=N (index 0, the anchor, is left at zero) (N).
    fx: Vec<f64>,
    fy: Vec<f64>,
    /// Whether [`node_forces`] runs the build chosen for this CPU (AVX2 where it has it; the
    /// default) rather than the portable one (set in [`ForceScratch::set_avx2`] by the tests that
    /// compare the two).
    avx2: bool,
}

/// Segments 0..S and interior nodes 1..=M the kernel's loops cover: S = N and M = N − 1 rounded up
/// to whole multiples of [`LANES`].
fn padded_counts(n: usize) -> (usize, usize) {
    (n.next_multiple_of(LANES), (n - 1).next_multiple_of(LANES))
}

impl ForceScratch {
    /// Scratch space for `segments` segments, all nodes at the origin and at rest.
    pub fn new(segments: usize) -> Self {
        let (s, m) = padded_counts(segments);
        // The segment loop reads nodes 0..=S; the node loop reads nodes 0..=M + 1, segments 0..=M
        // and writes node forces 1..=M. (Segments past S are only read for padding nodes.)
        let nodes = vec![0.0; (s + 1).max(m + 2)];
        let segs = vec![0.0; s.max(m + 1)];
        ForceScratch {
            n: segments,
            x: nodes.clone(),
            y: nodes.clone(),
            vx: nodes.clone(),
            vy: nodes.clone(),
            wx: nodes.clone(),
            wy: nodes.clone(),
            uniform_wind: None,
            uniform_fast_path: true,
            ux: segs.clone(),
            uy: segs.clone(),
            length: segs.clone(),
            force: segs,
            fx: nodes.clone(),
            fy: nodes,
            avx2: avx2_available(),
        }
    }

    /// Loads the free nodes 1..=N from a state vector laid out as the model's: positions of nodes
    /// 1..=N as (x, y) pairs, then their velocities. The anchor stays at rest at the origin.
    #[inline(always)]
    pub fn load_state(&mut self, state: &[f64]) {
        let n = self.n;
        let (positions, velocities) = state[..4 * n].split_at(2 * n);
        let (x, y) = (&mut self.x[1..=n], &mut self.y[1..=n]);
        for ((x, y), r) in x
            .iter_mut()
            .zip(y.iter_mut())
            .zip(positions.chunks_exact(2))
        {
            *x = r[0];
            *y = r[1];
        }
        let (vx, vy) = (&mut self.vx[1..=n], &mut self.vy[1..=n]);
        for ((vx, vy), v) in vx
            .iter_mut()
            .zip(vy.iter_mut())
            .zip(velocities.chunks_exact(2))
        {
            *vx = v[0];
            *vy = v[1];
        }
    }

    /// The same wind `wind` (horizontal, vertical) at every node (m/s).
    pub fn set_uniform_wind(&mut self, wind: [f64; 2]) {
        if self.uniform_fast_path {
            self.uniform_wind = Some(wind);
        } else {
            self.wx.iter_mut().for_each(|v| *v = wind[0]);
            self.wy.iter_mut().for_each(|v| *v = wind[1]);
            self.uniform_wind = None;
        }
    }

    /// The wind (horizontal, vertical) at nodes 0..=N, to be written (m/s).
    pub fn wind_mut(&mut self) -> (&mut [f64], &mut [f64]) {
        let n = self.n;
        self.uniform_wind = None;
        (&mut self.wx[..=n], &mut self.wy[..=n])
    }

    /// The wind (horizontal, vertical) at node `i` (0..=N) (m/s).
    pub fn wind(&self, i: usize) -> [f64; 2] {
        self.uniform_wind
            .unwrap_or_else(|| [self.wx[..=self.n][i], self.wy[..=self.n][i]])
    }

    /// Sets node `i` (1..=N) to position `r` and velocity `v`.
    pub fn set_node(&mut self, i: usize, r: [f64; 2], v: [f64; 2]) {
        assert!((1..=self.n).contains(&i), "node {i} is not a free node");
        (self.x[i], self.y[i]) = (r[0], r[1]);
        (self.vx[i], self.vy[i]) = (v[0], v[1]);
    }

    /// Position of node `i` (0..=N).
    pub fn position(&self, i: usize) -> [f64; 2] {
        [self.x[..=self.n][i], self.y[..=self.n][i]]
    }

    /// Velocity of node `i` (0..=N).
    pub fn velocity(&self, i: usize) -> [f64; 2] {
        [self.vx[..=self.n][i], self.vy[..=self.n][i]]
    }

    /// Heights y of nodes 0..=N (m).
    pub fn heights(&self) -> &[f64] {
        &self.y[..=self.n]
    }

    /// Net force on node `i` (0..=N) after [`node_forces`].
    pub fn node_force(&self, i: usize) -> [f64; 2] {
        [self.fx[..=self.n][i], self.fy[..=self.n][i]]
    }

    /// Unit vector of segment `j` (0..N) after [`node_forces`].
    pub fn direction(&self, j: usize) -> [f64; 2] {
        [self.ux[..self.n][j], self.uy[..self.n][j]]
    }

    /// Stretched lengths of segments 0..N after [`node_forces`] (m).
    pub fn lengths(&self) -> &[f64] {
        &self.length[..self.n]
    }

    /// Axial forces of segments 0..N after [`node_forces`] (N).
    pub fn axial_forces(&self) -> &[f64] {
        &self.force[..self.n]
    }
}
