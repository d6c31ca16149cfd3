//! Forces on the nodes of the lumped-mass cable: axial elasticity and damping (tension only),
//! gravity, Morison drag in the wind relative to each node, and the penalty ground.
//!
//! The discretisation follows the MoorDyn line model (Hall & Goupee 2015) in 2-D so that the two can
//! be compared node for node: N segments of unstretched length L0 = l/N between nodes 0..=N (node 0
//! is the anchor, node N carries the UAV); every node owns half of each adjacent segment for its
//! mass, weight, drag and ground contact; the drag at an interior node uses the tangent through its
//! two neighbours, at the top node the direction of the top segment.

use crate::model::loads::cable_drag_per_length;
use crate::model::params::Parameters;

/// Constants of the discrete cable derived once from the parameters.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct CableConstants {
    /// Number of segments N.
    pub segments: usize,
    /// Unstretched segment length L0 = l / N (m).
    pub segment_length: f64,
    /// 1 / L0 (1/m).
    pub inverse_length: f64,
    /// Axial stiffness EA (N).
    pub axial_stiffness: f64,
    /// Internal axial damping c (N·s): damping force = c · (dl/dt) / L0.
    pub axial_damping: f64,
    /// Cable weight per unit length ρ g (N/m).
    pub weight_per_length: f64,
    /// Mass of an interior node ρ L0 (kg).
    pub node_mass: f64,
    /// Mass of the top node: UAV mass m plus half a segment, m + ρ L0 / 2 (kg).
    pub top_mass: f64,
    /// Ground penalty (stiffness per length N/m², damping per length N·s/m²), `None` without ground.
    pub ground: Option<(f64, f64)>,
    /// Let segments carry compression too (a smooth law the static solver starts with; never in
    /// the dynamics).
    pub bilateral: bool,
}

impl CableConstants {
    /// The constants of `p`.
    pub fn new(p: &Parameters) -> Self {
        let n = p.lumped_segments;
        let l0 = p.cable_length / n as f64;
        CableConstants {
            segments: n,
            segment_length: l0,
            inverse_length: 1.0 / l0,
            axial_stiffness: p.axial_stiffness(),
            axial_damping: p.lumped_axial_damping,
            weight_per_length: p.cable_linear_density * p.gravity,
            node_mass: p.cable_linear_density * l0,
            top_mass: p.uav_mass + 0.5 * p.cable_linear_density * l0,
            ground: p
                .ground_contact
                .then_some((p.ground_stiffness, p.ground_damping)),
            bilateral: false,
        }
    }

    /// Mass of node `i` (1..=N).
    pub fn mass(&self, i: usize) -> f64 {
        if i == self.segments {
            self.top_mass
        } else {
            self.node_mass
        }
    }
}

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

/// Axial force of a segment with stretched length `length`, stretch rate `rate` (m/s): the elastic
/// force EA (l − L0)/L0 plus the damping c l̇ / L0 while the segment is stretched, clamped at zero
/// (a cable cannot push); zero when slack. (With `bilateral`, the linear law in both directions.)
#[inline]
pub(crate) fn axial_force(c: &CableConstants, length: f64, rate: f64) -> f64 {
    let strain = length * c.inverse_length - 1.0;
    let force = c.axial_stiffness * strain + c.axial_damping * rate * c.inverse_length;
    if c.bilateral {
        force
    } else if strain > 0.0 {
        force.max(0.0)
    } else {
        0.0
    }
}

/// Segment states and node forces of one evaluation (the scratch space of [`node_forces`]).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ForceScratch {
    /// Segments 0..N (segment j joins nodes j and j+1).
    pub segments: Vec<Segment>,
    /// Net force on nodes 0..=N (index 0, the anchor, is left at zero).
    pub forces: Vec<[f64; 2]>,
}

impl ForceScratch {
    /// Scratch space for `segments` segments.
    pub fn new(segments: usize) -> Self {
        ForceScratch {
            segments: vec![Segment::default(); segments],
            forces: vec![[0.0; 2]; segments + 1],
        }
    }
}

/// Computes the segment states and the net force on every free node 1..=N.
///
/// `pos` and `vel` hold nodes 0..=N (node 0 is the anchor). `wind` is the total horizontal wind,
/// `uav_force` the lift + drag + weight of the UAV (eqs 14–16, from [`crate::model::loads::uav_loads`]).
/// `out.forces[i]` receives the force on node i. Allocates nothing.
pub(crate) fn node_forces(
    c: &CableConstants,
    p: &Parameters,
    pos: &[[f64; 2]],
    vel: &[[f64; 2]],
    wind: f64,
    uav_force: [f64; 2],
    out: &mut ForceScratch,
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
