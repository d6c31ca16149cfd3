//! Four nodes or segments at a time (docs/model.md §17.6): `[f64; LANES]` values and the
//! operations the 3-D kernel is written in, each of which the compiler emits as one vector
//! instruction (AVX2: four doubles). LLVM's own vectorisation of the loops takes 16 or 32 nodes per
//! iteration and leaves the rest, at N = 20 nearly all of it, as scalar code with branches;
//! written this way every chunk of four is vector code. Each operation is the scalar one lane by
//! lane, in the same order (no fused multiply-add), so the results are those of the scalar law to
//! the bit.

/// Nodes per vector the loops are padded to (four doubles in an AVX2 register).
pub(super) const LANES: usize = 4;

/// LANES values, one per node or segment of a chunk.
pub(super) type V = [f64; LANES];

/// `LANES` results of `f` (a loop the compiler unrolls, where `std::array::from_fn` is a call
/// it may leave out of line).
#[inline(always)]
pub(super) fn lanes<T: Copy + Default>(f: impl Fn(usize) -> T) -> [T; LANES] {
    let mut r = [T::default(); LANES];
    for (l, r) in r.iter_mut().enumerate() {
        *r = f(l);
    }
    r
}

#[inline(always)]
pub(super) fn splat(v: f64) -> V {
    [v; LANES]
}
#[inline(always)]
pub(super) fn add(a: V, b: V) -> V {
    lanes(|l| a[l] + b[l])
}
#[inline(always)]
pub(super) fn sub(a: V, b: V) -> V {
    lanes(|l| a[l] - b[l])
}
#[inline(always)]
pub(super) fn mul(a: V, b: V) -> V {
    lanes(|l| a[l] * b[l])
}
#[inline(always)]
pub(super) fn div(a: V, b: V) -> V {
    lanes(|l| a[l] / b[l])
}
#[inline(always)]
pub(super) fn neg(a: V) -> V {
    lanes(|l| -a[l])
}
#[inline(always)]
pub(super) fn abs(a: V) -> V {
    lanes(|l| a[l].abs())
}
#[inline(always)]
pub(super) fn sqrt(a: V) -> V {
    lanes(|l| a[l].sqrt())
}
#[inline(always)]
pub(super) fn map(a: V, f: impl Fn(f64) -> bool) -> [bool; LANES] {
    lanes(|l| f(a[l]))
}
#[inline(always)]
pub(super) fn select(m: [bool; LANES], a: V, b: V) -> V {
    lanes(|l| if m[l] { a[l] } else { b[l] })
}

/// Lane `l` of the results of `f` over [`splat`] inputs: a scalar law evaluated by its lanes
/// form, so that the kernel's loops and its single-node uses (the top node, the outputs) share
/// one definition.
#[inline(always)]
pub(super) fn first_lane<const K: usize>(v: [V; K]) -> [f64; K] {
    let mut r = [0.0; K];
    for (r, v) in r.iter_mut().zip(v) {
        *r = v[0];
    }
    r
}

/// Unit vector and length of `d` (zero and 0 for a zero vector): selects, not branches.
#[inline(always)]
pub(super) fn unit(d: [V; 3]) -> ([V; 3], V) {
    let len = sqrt(add(add(mul(d[0], d[0]), mul(d[1], d[1])), mul(d[2], d[2])));
    let inv = div(splat(1.0), len);
    let positive = map(len, |v| v > 0.0);
    (
        [
            select(positive, mul(d[0], inv), splat(0.0)),
            select(positive, mul(d[1], inv), splat(0.0)),
            select(positive, mul(d[2], inv), splat(0.0)),
        ],
        select(positive, len, splat(0.0)),
    )
}

/// The dot product a · b, summed x, y, z in that order.
#[inline(always)]
pub(super) fn dot(a: [V; 3], b: [V; 3]) -> V {
    add(add(mul(a[0], b[0]), mul(a[1], b[1])), mul(a[2], b[2]))
}
