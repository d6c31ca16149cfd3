//! The rigid body's own Jacobian in the bordered shape (docs/model.md §7.16): the 3-D cable's
//! blocks in closed form (the planar formulas of §7.14 in three dimensions), the body's rows and
//! columns by differences of the body alone ([`SpatialSystem::evaluate_body`]: the top segment,
//! the top node and the UAV's loads, not the whole cable). One evaluation of f and
//! 1 + 2 (b + 3) + 8 evaluations of the body (29, 37 with lagging motors; each about a third of f)
//! replace the coloured differences' 1 + 2 (9 + b − 3) evaluations of f.
//!
//! * Cable blocks: each segment's ∂(T e)/∂d and ∂(T e)/∂ḋ ([`segment_blocks`]), each node's drag
//!   derivatives in the relative flow and in its tangent ([`drag_blocks`]), the penalty ground,
//!   and, in a sheared or turbulent field, the drag's change with the wind's height gradient
//!   (∂D/∂u · ∂w/∂y, the gradient by central differences of the wind field): nothing left out.
//! * Node N − 1 and the body: node N is the attachment point P = r + R(q) d, so ∂a_(N−1)/∂(body)
//!   is node N − 1's closed-form ∂a/∂P and ∂a/∂Ṗ times the change of P and Ṗ that each
//!   body column's difference makes (the chain rule, no evaluation of the cable).
//! * The body's rows: differences of the body's accelerations over node N − 1's six values and
//!   the body's 2b values, each from one evaluation of the body, the quaternion's eight central
//!   (two each).

use nalgebra::{Matrix3, Vector3};

use super::cable::Cable3;
use super::frames::attitude;
use super::{wind, SpatialSystem};
use crate::lumped::forces::CableConstants;
use crate::numerics::Bordered;
use crate::params::Parameters;
use crate::signals::Inputs;

/// The most body values (7, 11 with lagging motors).
const MAX_BODY: usize = 11;

/// The step of the body's differences: 3e-7 in the unit of the value (relative for the rotor
/// speeds, hundreds of rad/s), not the usual √ε: the body's accelerations carry the top tension,
/// EA·strain rounded to about ε EA, and a node velocity changes it by (c/L0) h only, so a step of
/// √ε would leave rounding of 1e-6 of the derivative; at 3e-7 the rounding stays near 3e-8 and the
/// truncation (h/2 times the second derivative: a rotation's, about the first) near 1.5e-7.
fn step_for(v: f64, relative: bool) -> f64 {
    3e-7 * if relative { v.abs().max(1.0) } else { 1.0 }
}

/// ∂(T e)/∂d and ∂(T e)/∂ḋ of a segment with vector d from its lower to its upper node: its axial
/// force T (elastic + damping, tension only) along its unit vector e. With P = I − e eᵀ,
/// ∂T/∂d = (EA/L0) e + (c/L0) P ḋ/l and ∂e/∂d = P/l, so
/// ∂(T e)/∂d = (EA/L0) e eᵀ + (c/(L0 l)) e (P ḋ)ᵀ + (T/l) P and ∂(T e)/∂ḋ = (c/L0) e eᵀ;
/// both zero where the segment carries nothing (slack, or damping that would push).
pub(super) fn segment_blocks(
    c: &CableConstants,
    e: Vector3<f64>,
    length: f64,
    force: f64,
    rate: Vector3<f64>,
) -> (Matrix3<f64>, Matrix3<f64>) {
    if !(length > 0.0 && force > 0.0) {
        return (Matrix3::zeros(), Matrix3::zeros());
    }
    let outer = e * e.transpose();
    let projector = Matrix3::identity() - outer;
    let (k, d) = (
        c.axial_stiffness * c.inverse_length,
        c.axial_damping * c.inverse_length,
    );
    let position = outer * k
        + e * (projector * rate).transpose() * (d / length)
        + projector * (force / length);
    (position, outer * d)
}

/// ∂D/∂q and ∂D/∂u of the drag D = `length` · (c_n |n| n + c_t |a| a t) of a node whose tangent t
/// is along q, in the relative flow u = w − v (a = u·t, n = u − a t its normal part, P = I − t tᵀ):
///
/// ```text
/// ∂D/∂u = c_n (|n| P + n nᵀ/|n|) + 2 c_t |a| t tᵀ                    (∂D/∂v = −∂D/∂u)
/// ∂D/∂t = −c_n (a n nᵀ/|n| + |n| t uᵀ + |n| a I) + c_t (2 |a| t uᵀ + |a| a I)
/// ∂D/∂q = ∂D/∂t · P / |q|
/// ```
///
/// (the n nᵀ/|n| terms vanish with n; a zero q, whose tangent the kernel takes as zero, gives
/// zero blocks for q).
pub(super) fn drag_blocks(
    p: &Parameters,
    q: Vector3<f64>,
    u: Vector3<f64>,
    length: f64,
) -> (Matrix3<f64>, Matrix3<f64>) {
    let norm = q.norm();
    let t = if norm > 0.0 {
        q / norm
    } else {
        Vector3::zeros()
    };
    let cn = 0.5 * p.air_density * p.cable_normal_drag_coefficient * p.cable_diameter * length;
    let ct = 0.5 * p.air_density * p.cable_tangential_drag_coefficient * p.cable_diameter * length;
    let a = u.dot(&t);
    let n = u - t * a;
    let speed = n.norm();
    let nn = if speed > 0.0 {
        n * n.transpose() / speed
    } else {
        Matrix3::zeros()
    };
    let projector = Matrix3::identity() - t * t.transpose();
    let tt = t * t.transpose();
    let tu = t * u.transpose();
    let by_u = (projector * speed + nn) * cn + tt * (2.0 * ct * a.abs());
    let by_t = -(nn * a + tu * speed + Matrix3::identity() * (speed * a)) * cn
        + (tu * (2.0 * a.abs()) + Matrix3::identity() * (a.abs() * a)) * ct;
    let by_q = if norm > 0.0 {
        by_t * projector / norm
    } else {
        Matrix3::zeros()
    };
    (by_q, by_u)
}

/// Node `i`'s position or velocity in the cable scratch.
fn node(values: &[Vec<f64>; 3], i: usize) -> Vector3<f64> {
    Vector3::new(values[0][i], values[1][i], values[2][i])
}

/// Writes the cable's blocks of ∂a/∂r (`positions`) and ∂a/∂v (`velocities`) for the free nodes
/// 1..N−1 (block k is node k + 1) from the scratch of a force evaluation, `gradients[i]` the wind's
/// ∂w/∂y at node i (world, 1/s; `None` in a uniform wind), and returns node N − 1's ∂a/∂P and ∂a/∂Ṗ
/// (node N, the attachment point, is no state: the body's columns take them).
pub(super) fn cable_blocks(
    cable: &Cable3,
    c: &CableConstants,
    p: &Parameters,
    gradients: Option<&[Vector3<f64>]>,
    positions: &mut Bordered,
    velocities: &mut Bordered,
) -> (Matrix3<f64>, Matrix3<f64>) {
    let n = cable.n;
    let free = n - 1;
    for t in [&mut *positions, &mut *velocities] {
        for b in t
            .lower
            .iter_mut()
            .chain(&mut t.diagonal)
            .chain(&mut t.upper)
        {
            *b = Matrix3::zeros();
        }
    }
    let (mut top_position, mut top_velocity) = (Matrix3::zeros(), Matrix3::zeros());
    // the forces of the blocks, before the division by the node mass
    for j in 0..n {
        // segment j joins nodes j and j + 1: +T e on node j, −T e on node j + 1
        let rate = node(&cable.velocity, j + 1) - node(&cable.velocity, j);
        let e = node(&cable.direction, j);
        let (kr, kv) = segment_blocks(c, e, cable.length[j], cable.force[j], rate);
        if j >= 1 {
            let k = j - 1; // node j
            positions.diagonal[k] -= kr;
            velocities.diagonal[k] -= kv;
            if j < free {
                positions.upper[k] += kr;
                velocities.upper[k] += kv;
            } else {
                top_position += kr;
                top_velocity += kv;
            }
        }
        if j < free {
            let k = j; // node j + 1
            positions.diagonal[k] -= kr;
            velocities.diagonal[k] -= kv;
            if j >= 1 {
                positions.lower[k] += kr;
                velocities.lower[k] += kv;
            }
        }
    }
    let l0 = c.segment_length;
    for i in 1..=free {
        let k = i - 1;
        // the drag on the tangent through the two neighbours, in the wind relative to the node
        let q = node(&cable.position, i + 1) - node(&cable.position, i - 1);
        let u = node(&cable.wind, i) - node(&cable.velocity, i);
        let (by_q, by_u) = drag_blocks(p, q, u, l0);
        velocities.diagonal[k] -= by_u;
        if i < free {
            positions.upper[k] += by_q;
        } else {
            top_position += by_q;
        }
        if i > 1 {
            positions.lower[k] -= by_q;
        }
        if let Some(g) = gradients {
            // the wind at the node moves with its height: ∂D/∂y = ∂D/∂u ∂w/∂y
            let column = by_u * g[i];
            for row in 0..3 {
                positions.diagonal[k][(row, 1)] += column[row];
            }
        }
        if let Some((stiffness, damping)) = c.ground {
            if cable.position[1][i] < 0.0 {
                positions.diagonal[k][(1, 1)] -= stiffness * l0;
                velocities.diagonal[k][(1, 1)] -= damping * l0;
            }
        }
    }
    let inverse_mass = 1.0 / c.node_mass;
    for t in [&mut *positions, &mut *velocities] {
        for b in t
            .lower
            .iter_mut()
            .chain(&mut t.diagonal)
            .chain(&mut t.upper)
        {
            *b *= inverse_mass;
        }
    }
    (top_position * inverse_mass, top_velocity * inverse_mass)
}

impl SpatialSystem {
    /// The wind's height gradient ∂w/∂y at nodes 0..=N (world, 1/s) by central differences of
    /// the wind field, into `out`; false (nothing written) in a uniform wind.
    fn wind_gradients(&mut self, t: f64, u: &Inputs, out: &mut Vec<Vector3<f64>>) -> bool {
        let inner = &mut *self.inner;
        if inner.wind.is_uniform() {
            return false;
        }
        let psi = u.wind_direction;
        out.clear();
        for i in 0..=self.layout.segments {
            let h = inner.cable.position[1][i];
            let dh = 1e-5 * h.abs().max(1.0);
            let at = |field: &mut _, y| {
                let c = wind::components(field, &self.params, u, t, y, true);
                Vector3::from(wind::wind_vector(c, psi))
            };
            let (above, below) = (at(&mut inner.wind, h + dh), at(&mut inner.wind, h - dh));
            out.push((above - below) / (2.0 * dh));
        }
        true
    }

    /// The body's accelerations (b values) at `xs` by [`SpatialSystem::evaluate_body`], the
    /// attachment point's offset R(q) d (apart from r, so that its change is not lost in the
    /// rounding of a position of 100 m) and its velocity Ṗ.
    fn probe(
        &mut self,
        t: f64,
        xs: &[f64],
        u: &Inputs,
    ) -> ([f64; MAX_BODY], Vector3<f64>, Vector3<f64>) {
        let lay = self.layout;
        let b = lay.half() - 3 * lay.free_nodes();
        let e = self.evaluate_body(t, xs, u);
        let mut out = [0.0; MAX_BODY];
        self.body_accelerations(xs, u, &e, &mut out[..b]);
        let q = attitude(&xs[lay.attitude()..lay.attitude() + 4]);
        let offset = Vector3::from(self.inner.body.attachment_world(&q));
        (out, offset, node(&self.inner.cable.velocity, lay.segments))
    }

    /// ∂a/∂r and ∂a/∂v at (t, x, u) in the bordered shape (module docs); one evaluation of f.
    pub(super) fn own_jacobian(
        &mut self,
        t: f64,
        x: &[f64],
        u: &Inputs,
        positions: &mut Bordered,
        velocities: &mut Bordered,
    ) -> u64 {
        let lay = self.layout;
        let (free, half) = (lay.free_nodes(), lay.half());
        let b = half - 3 * free;
        self.evaluate(t, x, u, true);
        let mut gradients = std::mem::take(&mut self.inner.gradients);
        let sheared = self.wind_gradients(t, u, &mut gradients);
        let inner = &*self.inner;
        let (top_position, top_velocity) = cable_blocks(
            &inner.cable,
            &inner.constants,
            &self.params,
            sheared.then_some(&gradients[..]),
            positions,
            velocities,
        );
        self.inner.gradients = gradients;
        // the body's rows and columns, by differences of the body alone
        let mut xs = std::mem::take(&mut self.inner.perturbed);
        xs.clear();
        xs.extend_from_slice(x);
        let base = self.probe(t, &xs, u);
        let (last, body) = (lay.node_position(free), lay.uav_position());
        let speeds = lay.motors.then(|| lay.rotor_speed(0));
        for (offset, target) in [(0, &mut *positions), (half, &mut *velocities)] {
            // node N − 1's three values (columns 0..3), then the body's (3..3 + b)
            for column in 0..3 + b {
                let k = offset
                    + if column < 3 {
                        last + column
                    } else {
                        body + column - 3
                    };
                // the quaternion's columns by central differences: q̈ is quadratic in q and q̇
                // (½ q̇ ⊗ ω with ω = 2 Im(q* ⊗ q̇)), so a one-sided difference would be off by
                // h/2 times a second derivative of order one, 1e-6 of the rows' ∂q̈/∂q̇
                let central = (3 + 3..3 + 7).contains(&column);
                let (h, ahead, behind) = if central {
                    xs[k] = x[k] + 1e-6;
                    let ahead = self.probe(t, &xs, u);
                    xs[k] = x[k] - 1e-6;
                    let behind = self.probe(t, &xs, u);
                    (2e-6, ahead, behind)
                } else {
                    xs[k] = x[k] + step_for(x[k], speeds.is_some_and(|s| k >= s));
                    let h = xs[k] - x[k];
                    (h, self.probe(t, &xs, u), base)
                };
                xs[k] = x[k];
                let d = |row: usize| (ahead.0[row] - behind.0[row]) / h;
                if column < 3 {
                    for row in 0..b {
                        target.body_node[(row, column)] = d(row);
                    }
                    continue;
                }
                let m = column - 3;
                for row in 0..b {
                    target.body[(row, m)] = d(row);
                }
                // P = r + R(q) d moves with r and q, Ṗ with v, q and q̇
                let mut moved = ahead.1 - behind.1;
                if offset == 0 && m < 3 {
                    moved[m] += h;
                }
                let through = (top_position * moved + top_velocity * (ahead.2 - behind.2)) / h;
                for row in 0..3 {
                    target.node_body[(row, m)] = through[row];
                }
            }
        }
        self.inner.perturbed = xs;
        1
    }
}
