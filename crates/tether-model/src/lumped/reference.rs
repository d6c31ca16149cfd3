//! The force assembly of the lumped cable as it was before the structure-of-arrays kernel of
//! [`super::forces`] (array-of-structures, one node at a time), kept for tests only: the kernel
//! must reproduce it bit for bit.

use super::forces::{axial_force, CableConstants};
use crate::loads::cable_drag_per_length;
use crate::params::Parameters;

/// State of one segment after a force evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Segment {
    /// Unit vector from the lower node to the upper node.
    pub direction: [f64; 2],
    /// Stretched length (m).
    pub length: f64,
    /// Axial force, ≥ 0 (elastic + damping, zero when slack) (N); negative only with `bilateral`.
    pub force: f64,
    /// Whether the segment is not stretched (length ≤ L0).
    pub slack: bool,
}

/// Unit vector and length of `v` (zero vector for zero length). `sqrt(x² + y²)` rather than
/// `hypot`: the components are cable-scale lengths, far from overflow, and it is several times
/// faster in this innermost loop.
#[inline]
fn unit(v: [f64; 2]) -> ([f64; 2], f64) {
    let len = (v[0] * v[0] + v[1] * v[1]).sqrt();
    if len > 0.0 {
        let inv = 1.0 / len;
        ([v[0] * inv, v[1] * inv], len)
    } else {
        ([0.0, 0.0], 0.0)
    }
}

/// Segment states and node forces of one evaluation (the scratch space of [`node_forces`]).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct RefScratch {
    /// Segments 0..N (segment j joins nodes j and j+1).
    pub segments: Vec<Segment>,
    /// Net force on nodes 0..=N (index 0, the anchor, is left at zero).
    pub forces: Vec<[f64; 2]>,
}

impl RefScratch {
    /// Scratch space for `segments` segments.
    pub fn new(segments: usize) -> Self {
        RefScratch {
            segments: vec![Segment::default(); segments],
            forces: vec![[0.0; 2]; segments + 1],
        }
    }
}

/// Computes the segment states and the net force on every free node 1..=N.
///
/// `pos` and `vel` hold nodes 0..=N (node 0 is the anchor). `wind` is the total horizontal wind,
/// `uav_force` the lift + drag + weight of the UAV (eqs 14–16, from [`crate::loads::uav_loads`]).
/// `out.forces[i]` receives the force on node i. Allocates nothing.
pub(crate) fn node_forces(
    c: &CableConstants,
    p: &Parameters,
    pos: &[[f64; 2]],
    vel: &[[f64; 2]],
    wind: f64,
    uav_force: [f64; 2],
    out: &mut RefScratch,
) {
    let n = c.segments;
    // Slices of exactly the lengths the loops use, so the compiler drops the bounds checks.
    let (pos, vel) = (&pos[..=n], &vel[..=n]);
    let segments = &mut out.segments[..n];
    let forces = &mut out.forces[..=n];
    for ((segment, r), v) in segments.iter_mut().zip(pos.windows(2)).zip(vel.windows(2)) {
        let (dir, len) = unit([r[1][0] - r[0][0], r[1][1] - r[0][1]]);
        let rate = dir[0] * (v[1][0] - v[0][0]) + dir[1] * (v[1][1] - v[0][1]);
        *segment = Segment {
            direction: dir,
            length: len,
            force: axial_force(c, len, rate),
            slack: len <= c.segment_length,
        };
    }
    let (stiffness, damping) = c.ground.unwrap_or((0.0, 0.0));
    let ground = c.ground.is_some();
    let node_loads =
        |r: [f64; 2], v: [f64; 2], tangent: [f64; 2], length: f64, f: &mut [f64; 2]| {
            f[1] -= c.weight_per_length * length;
            let drag = cable_drag_per_length(p, tangent, [wind - v[0], -v[1]]);
            f[0] += drag[0] * length;
            f[1] += drag[1] * length;
            if ground && r[1] < 0.0 {
                f[1] += (-stiffness * r[1] - damping * v[1]) * length;
            }
        };
    forces[0] = [0.0, 0.0];
    // interior nodes: the two segments, and the tangent through the neighbours (MoorDyn's q_i)
    for i in 1..n {
        let (below, above) = (&segments[i - 1], &segments[i]);
        let mut f = [
            above.force * above.direction[0] - below.force * below.direction[0],
            above.force * above.direction[1] - below.force * below.direction[1],
        ];
        let tangent = unit([pos[i + 1][0] - pos[i - 1][0], pos[i + 1][1] - pos[i - 1][1]]).0;
        node_loads(pos[i], vel[i], tangent, c.segment_length, &mut f);
        forces[i] = f;
    }
    // the top node: the top segment, the UAV loads, and the top segment's direction as tangent
    let below = &segments[n - 1];
    let mut f = [
        uav_force[0] - below.force * below.direction[0],
        uav_force[1] - below.force * below.direction[1],
    ];
    node_loads(
        pos[n],
        vel[n],
        below.direction,
        0.5 * c.segment_length,
        &mut f,
    );
    forces[n] = f;
}
