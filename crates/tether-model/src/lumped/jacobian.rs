//! The Jacobian ∂a/∂r, ∂a/∂v of the lumped chain (docs/model.md §7.14), from the segment data of
//! one force evaluation: in closed form for the axial spring-dampers, the penalty ground and the
//! drag, and by differences of the UAV loads alone for the top node's velocity. It replaces the
//! 12 evaluations of the whole f that the coloured finite differences of
//! [`crate::integrators::chain`] need: the Newton iteration uses it as its matrix, so it must be
//! close, not exact (the solution of every stage is the same).
//!
//! What it leaves out: the wind's dependence on the node heights (a sheared or turbulent field);
//! it would add the shear times the drag's velocity derivative, a small part of the matrix.

use super::forces::{CableConstants, ForceScratch};
use crate::loads::uav_loads_in;
use crate::numerics::Tridiagonal;
use crate::params::Parameters;

type Block = [f64; 4];

fn add(target: &mut Block, scale: f64, b: &Block) {
    for (t, v) in target.iter_mut().zip(b) {
        *t += scale * v;
    }
}

/// ∂(T e)/∂d and ∂(T e)/∂ḋ of a segment with vector d from its lower to its upper node: its axial
/// force T (elastic + damping, tension only) along its unit vector e. With P = I − e eᵀ,
/// ∂T/∂d = (EA/L0) e + (c/L0) P ḋ/l and ∂e/∂d = P/l, so
/// ∂(T e)/∂d = (EA/L0) e eᵀ + (c/(L0 l)) e (P ḋ)ᵀ + (T/l) P and ∂(T e)/∂ḋ = (c/L0) e eᵀ;
/// both are zero where the segment carries nothing (slack, or the damping would push).
fn segment_blocks(
    c: &CableConstants,
    e: [f64; 2],
    length: f64,
    force: f64,
    rate: [f64; 2],
) -> (Block, Block) {
    let active = length > 0.0 && (c.bilateral || force > 0.0);
    if !active {
        return ([0.0; 4], [0.0; 4]);
    }
    let [ex, ey] = e;
    let outer = [ex * ex, ex * ey, ey * ex, ey * ey];
    let projector = [1.0 - outer[0], -outer[1], -outer[2], 1.0 - outer[3]];
    let p_rate = [
        projector[0] * rate[0] + projector[1] * rate[1],
        projector[2] * rate[0] + projector[3] * rate[1],
    ];
    let (k, d) = (
        c.axial_stiffness * c.inverse_length,
        c.axial_damping * c.inverse_length,
    );
    let (g, tl) = (d / length, force / length);
    let position = [
        k * outer[0] + g * ex * p_rate[0] + tl * projector[0],
        k * outer[1] + g * ex * p_rate[1] + tl * projector[1],
        k * outer[2] + g * ey * p_rate[0] + tl * projector[2],
        k * outer[3] + g * ey * p_rate[1] + tl * projector[3],
    ];
    let velocity = outer.map(|o| d * o);
    (position, velocity)
}

/// A difference step for a value of magnitude `v` (√ε relative, at least √ε in its unit).
fn step_for(v: f64) -> f64 {
    1.5e-8 * v.abs().max(1.0)
}

/// ∂D/∂q and ∂D/∂v of the drag D = `length` · cable_drag_per_length(q/|q|, w − v) of a node whose
/// tangent t is along q, in closed form. In the relative flow u = w − v, with a = u·t and
/// n = u − a t its normal part, D is c_n |n| n + c_t |a| a t per length, so
///
/// ```text
/// ∂D/∂u = c_n (|n| P + n nᵀ/|n|) + 2 c_t |a| t tᵀ                  (∂D/∂v = −∂D/∂u)
/// ∂D/∂t = −c_n (a n nᵀ/|n| + |n| t uᵀ + |n| a I) + c_t (2 |a| t uᵀ + |a| a I)
/// ∂D/∂q = ∂D/∂t · P / |q|
/// ```
///
/// times `length`, with P = I − t tᵀ (the n nᵀ/|n| terms vanish with n; a zero q, whose tangent
/// the kernel takes as zero, gives zero blocks for q).
fn drag_blocks(
    p: &Parameters,
    q: [f64; 2],
    w: [f64; 2],
    v: [f64; 2],
    length: f64,
) -> (Block, Block) {
    let norm = (q[0] * q[0] + q[1] * q[1]).sqrt();
    let t = if norm > 0.0 {
        [q[0] / norm, q[1] / norm]
    } else {
        [0.0, 0.0]
    };
    let cn = 0.5 * p.air_density * p.cable_normal_drag_coefficient * p.cable_diameter * length;
    let ct = 0.5 * p.air_density * p.cable_tangential_drag_coefficient * p.cable_diameter * length;
    let u = [w[0] - v[0], -(v[1] - w[1])];
    let a = u[0] * t[0] + u[1] * t[1];
    let n = [u[0] - a * t[0], u[1] - a * t[1]];
    let speed = (n[0] * n[0] + n[1] * n[1]).sqrt();
    let inverse_speed = if speed > 0.0 { 1.0 / speed } else { 0.0 };
    let projector = [
        1.0 - t[0] * t[0],
        -t[0] * t[1],
        -t[1] * t[0],
        1.0 - t[1] * t[1],
    ];
    let identity = [1.0, 0.0, 0.0, 1.0];
    let mut by_u = [0.0; 4];
    let mut by_t = [0.0; 4];
    for row in 0..2 {
        for col in 0..2 {
            let k = 2 * row + col;
            let nn = n[row] * n[col] * inverse_speed;
            by_u[k] = cn * (speed * projector[k] + nn) + 2.0 * ct * a.abs() * t[row] * t[col];
            by_t[k] = -cn * (a * nn + speed * t[row] * u[col] + speed * a * identity[k])
                + ct * (2.0 * a.abs() * t[row] * u[col] + a.abs() * a * identity[k]);
        }
    }
    let inverse_norm = if norm > 0.0 { 1.0 / norm } else { 0.0 };
    let mut by_q = [0.0; 4];
    for row in 0..2 {
        for col in 0..2 {
            by_q[2 * row + col] = inverse_norm
                * (by_t[2 * row] * projector[col] + by_t[2 * row + 1] * projector[2 + col]);
        }
    }
    (by_q, by_u.map(|v| -v))
}

/// Writes ∂a/∂r (`positions`) and ∂a/∂v (`velocities`) of the free nodes 1..=N, blocks indexed
/// by free node (node i is index i − 1), from `s` after a force evaluation at the state
/// (`node_forces`), with the wind `s` holds and the rotor speeds `rotor_speeds`.
pub(crate) fn chain_jacobian(
    c: &CableConstants,
    p: &Parameters,
    s: &ForceScratch,
    rotor_speeds: &[f64; 4],
    positions: &mut Tridiagonal,
    velocities: &mut Tridiagonal,
) {
    let n = c.segments;
    for t in [&mut *positions, &mut *velocities] {
        for b in t
            .lower
            .iter_mut()
            .chain(&mut t.diagonal)
            .chain(&mut t.upper)
        {
            *b = [0.0; 4];
        }
    }
    // the forces of the blocks, before the division by the masses
    let (lengths, forces) = (s.lengths(), s.axial_forces());
    for j in 0..n {
        // segment j joins nodes j and j + 1: +T e on node j, −T e on node j + 1
        let (va, vb) = (s.velocity(j), s.velocity(j + 1));
        let rate = [vb[0] - va[0], vb[1] - va[1]];
        let (kr, kv) = segment_blocks(c, s.direction(j), lengths[j], forces[j], rate);
        let upper_node = j; // free index of node j + 1
        add(&mut positions.diagonal[upper_node], -1.0, &kr);
        add(&mut velocities.diagonal[upper_node], -1.0, &kv);
        if j > 0 {
            let lower_node = j - 1; // free index of node j
            add(&mut positions.lower[upper_node], 1.0, &kr);
            add(&mut velocities.lower[upper_node], 1.0, &kv);
            add(&mut positions.diagonal[lower_node], -1.0, &kr);
            add(&mut velocities.diagonal[lower_node], -1.0, &kv);
            add(&mut positions.upper[lower_node], 1.0, &kr);
            add(&mut velocities.upper[lower_node], 1.0, &kv);
        }
    }
    let l0 = c.segment_length;
    for i in 1..=n {
        let k = i - 1;
        let top = i == n;
        let share = if top { 0.5 * l0 } else { l0 };
        // drag: the tangent through the two neighbours, at the top the top segment's direction
        let (below, above) = if top { (n - 1, n) } else { (i - 1, i + 1) };
        let (ra, rb) = (s.position(below), s.position(above));
        let q = [rb[0] - ra[0], rb[1] - ra[1]];
        let (dq, dv) = drag_blocks(p, q, s.wind(i), s.velocity(i), share);
        add(&mut velocities.diagonal[k], 1.0, &dv);
        // q = r_above − r_below
        if top {
            add(&mut positions.diagonal[k], 1.0, &dq);
            add(&mut positions.lower[k], -1.0, &dq);
        } else {
            add(&mut positions.upper[k], 1.0, &dq);
            if i > 1 {
                add(&mut positions.lower[k], -1.0, &dq);
            }
        }
        if let Some((stiffness, damping)) = c.ground {
            if s.position(i)[1] < 0.0 {
                positions.diagonal[k][3] -= stiffness * share;
                velocities.diagonal[k][3] -= damping * share;
            }
        }
    }
    // the UAV's drag depends on the top node's velocity
    let (wind, v) = (s.wind(n), s.velocity(n));
    let base = uav_loads_in(p, wind, rotor_speeds, v).force;
    let top = n - 1;
    for coordinate in 0..2 {
        let mut v1 = v;
        v1[coordinate] += step_for(v[coordinate]);
        let h = v1[coordinate] - v[coordinate];
        let f1 = uav_loads_in(p, wind, rotor_speeds, v1).force;
        for row in 0..2 {
            velocities.diagonal[top][2 * row + coordinate] += (f1[row] - base[row]) / h;
        }
    }
    for k in 0..n {
        let inverse_mass = 1.0 / c.mass(k + 1);
        for t in [&mut *positions, &mut *velocities] {
            for b in [&mut t.lower[k], &mut t.diagonal[k], &mut t.upper[k]] {
                *b = b.map(|v| v * inverse_mass);
            }
        }
    }
    positions.lower[0] = [0.0; 4];
    velocities.lower[0] = [0.0; 4];
    positions.upper[n - 1] = [0.0; 4];
    velocities.upper[n - 1] = [0.0; 4];
}

#[cfg(test)]
mod tests {
    use crate::integrators::chain::{ChainJacobian, Tridiagonal};
    use crate::lumped::LumpedSystem;
    use crate::numerics::math;
    use crate::params::PARAMETERS;
    use crate::params::{OperatingPoint, Parameters, Preset};
    use crate::signals::InputSignal;
    use crate::signals::Inputs;
    use crate::simulation::Simulation;
    use crate::system::{ModelError, Outputs, StaticSummary, TetherSystem};

    /// What the differences themselves may be off by (1/s² or 1/s): rounding of accelerations of
    /// about g over a step of 1.5e-8, twice, and then some.
    const NOISE: f64 = 1e-6;

    /// The largest difference between the model's Jacobian and the coloured finite differences
    /// of f beyond their [`NOISE`], each entry against the largest entry of its node's row in
    /// either matrix.
    fn mismatch(sys: &mut LumpedSystem, x: &[f64], u: Inputs) -> f64 {
        let n = sys.segments();
        let mut differences = ChainJacobian::new(n, 0);
        differences.evaluate_by_differences(sys, 0.0, x, &InputSignal::constant(u));
        let (mut positions, mut velocities) = (Tridiagonal::new(n), Tridiagonal::new(n));
        assert!(sys.chain_jacobian(0.0, x, &u, &mut positions, &mut velocities));
        let mut worst = 0.0f64;
        for (model, reference) in [
            (&positions, &differences.positions),
            (&velocities, &differences.velocities),
        ] {
            for i in 0..n {
                let blocks = |t: &Tridiagonal| [t.lower[i], t.diagonal[i], t.upper[i]];
                let (a, b) = (blocks(model), blocks(reference));
                let scale = a
                    .iter()
                    .chain(&b)
                    .flatten()
                    .fold(0.0f64, |m, v| m.max(v.abs()));
                assert!(scale > 0.0, "row {i} is zero");
                for (ab, bb) in a.iter().zip(&b) {
                    for (p, q) in ab.iter().zip(bb) {
                        worst = worst.max(((p - q).abs() - NOISE).max(0.0) / scale);
                    }
                }
            }
        }
        worst
    }

    /// Deterministic values in [−1, 1].
    fn pseudo_random(k: usize) -> f64 {
        let v = math::sin(k as f64 * 12.9898) * 43758.5453;
        2.0 * (v - v.floor()) - 1.0
    }

    fn inputs(op: &OperatingPoint) -> Inputs {
        Inputs {
            wind_speed: op.wind_speed,
            rotor_speeds: op.rotor_speeds,
            ..Default::default()
        }
    }

    /// The suspended case with `segments` and tangential drag, in its static state with node
    /// velocities of `speed` (m/s) in pseudo-random directions (`seed`), positions as `shape`
    /// leaves them; the segment forces there.
    fn moving_case(
        segments: usize,
        speed: f64,
        seed: usize,
        shape: impl Fn(&mut [f64], f64),
    ) -> (LumpedSystem, Vec<f64>, Inputs, Vec<f64>) {
        let (p, op) = Preset::Suspended.build();
        let p = Parameters {
            lumped_segments: segments,
            cable_tangential_drag_coefficient: 0.2,
            ..p
        };
        let mut sys = LumpedSystem::new(&p, &op).unwrap();
        let mut x = vec![0.0; sys.state_len()];
        sys.initial_state(&mut x);
        let half = x.len() / 2;
        shape(&mut x[..half], p.cable_length / segments as f64);
        for (k, v) in x[half..].iter_mut().enumerate() {
            *v = speed * pseudo_random(k + seed);
        }
        let u = inputs(&op);
        let forces = sys.segment_forces(0.0, &x, &u);
        (sys, x, u, forces)
    }

    /// A taut cable in motion: the axial stiffness, the damping of a segment whose stretch rate
    /// turns it (the e (P ḋ)ᵀ term), the drag in both directions and the UAV's drag.
    #[test]
    fn the_taut_chains_jacobian_matches_finite_differences() {
        let (mut sys, x, u, forces) = moving_case(20, 0.3, 0, |_, _| {});
        // away from the kinks of the tension-only law, where differences are not derivatives
        assert!(forces.iter().all(|&f| f > 1.0), "{forces:?}");
        let worst = mismatch(&mut sys, &x, u);
        assert!(worst < 1e-5, "worst relative mismatch {worst:e}");
    }

    /// A slack cable partly under the ground: no axial force, so the drag, the ground's stiffness
    /// and damping and the UAV's loads are all that is left, and must be right on their own.
    #[test]
    fn the_slack_chains_jacobian_matches_finite_differences() {
        let zigzag = |r: &mut [f64], l0: f64| {
            // at 45°, every segment 70 % of its length, the lower four nodes under the ground
            let along = 0.7 * l0 * std::f64::consts::FRAC_1_SQRT_2;
            for (i, node) in r.chunks_exact_mut(2).enumerate() {
                node[0] = along * (i + 1) as f64;
                let up = if i % 2 == 0 { along } else { 0.0 };
                node[1] = if i < 4 { -0.05 - 0.01 * i as f64 } else { up };
            }
        };
        let (mut sys, x, u, forces) = moving_case(12, 0.5, 7, zigzag);
        assert!(forces.iter().all(|&f| f == 0.0), "{forces:?}");
        let worst = mismatch(&mut sys, &x, u);
        assert!(worst < 1e-5, "worst relative mismatch {worst:e}");
    }

    /// The lumped model without its own Jacobian: the integrators difference f (§7.6).
    #[derive(Debug, Clone)]
    struct Differenced(LumpedSystem);

    impl TetherSystem for Differenced {
        fn state_len(&self) -> usize {
            self.0.state_len()
        }
        fn initial_state(&self, x: &mut [f64]) {
            self.0.initial_state(x)
        }
        fn derivative(&mut self, t: f64, x: &[f64], u: &Inputs, dx: &mut [f64]) {
            self.0.derivative(t, x, u, dx)
        }
        fn outputs(&mut self, t: f64, x: &[f64], u: &Inputs) -> Outputs {
            self.0.outputs(t, x, u)
        }
        fn statics(&self) -> &StaticSummary {
            self.0.statics()
        }
        fn parameters(&self) -> &Parameters {
            self.0.parameters()
        }
        fn set_tunable(&mut self, p: &Parameters) {
            self.0.set_tunable(p)
        }
        fn check_state(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
            self.0.check_state(t, x)
        }
        fn check_every_step(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
            self.0.check_every_step(t, x)
        }
        fn chain_nodes(&self) -> Option<usize> {
            self.0.chain_nodes()
        }
        // the same error test and rule by rate as the model (docs/model.md §7.15)
        fn axial_force_error(&self, x: &[f64], err: &[f64], rtol: f64) -> Option<f64> {
            self.0.axial_force_error(x, err, rtol)
        }
        fn explicit_stable_step(&self) -> Option<f64> {
            self.0.explicit_stable_step()
        }
        fn crossed_kink(&self, a: &[f64], b: &[f64]) -> bool {
            self.0.crossed_kink(a, b)
        }
        fn cable_position(&self, x: &[f64], s: f64) -> [f64; 2] {
            self.0.cable_position(x, s)
        }
        fn cable_displacement(&self, x: &[f64], s: f64) -> [f64; 2] {
            self.0.cable_displacement(x, s)
        }
    }

    /// What the model's Jacobian leaves out, the wind's dependence on height, costs nothing: in a
    /// strongly sheared field and in a sheared turbulent one (N = 40, the default BDF2, 30 s at
    /// 0.05 s), the Newton iterations and Jacobians are those of the differences (1.128 and 1.137
    /// iterations per step measured under the shear, the same 36 Jacobians under turbulence) and
    /// the top-tension extremes agree within 1e-6 relative (1e-8 measured), at fewer evaluations.
    #[test]
    fn in_sheared_and_turbulent_wind_the_models_jacobian_works_as_well_as_differences() {
        let (p, op) = Preset::Suspended.build();
        for changes in [
            &[("wind_shear_exponent", 0.3)][..],
            &[
                ("wind_profile", 2.0),
                ("turbulence_intensity", 0.15),
                ("turbulence_seed", 7.0),
            ][..],
        ] {
            let mut p = Parameters {
                lumped_segments: 40,
                ..p.clone()
            };
            for (name, value) in changes {
                let spec = PARAMETERS.iter().find(|s| s.name == *name).unwrap();
                (spec.set)(&mut p, *value);
            }
            let signal = InputSignal::constant(inputs(&op));
            let system = LumpedSystem::new(&p, &op).unwrap();
            let mut own = Simulation::new(system.clone(), 0.0);
            let mut differenced = Simulation::new(Differenced(system), 0.0);
            let (mut most_own, mut most_differenced) = (0.0f64, 0.0f64);
            for k in 1..=600 {
                let t = k as f64 * 0.05;
                own.advance(t, &signal).unwrap();
                differenced.advance(t, &signal).unwrap();
                most_own = most_own.max(own.outputs(&signal).top_tension);
                most_differenced = most_differenced.max(differenced.outputs(&signal).top_tension);
            }
            let (a, b) = (own.stats(), differenced.stats());
            let per_step = |s: &crate::integrators::IntegrationStats| {
                s.newton_iterations as f64 / s.accepted_steps as f64
            };
            assert!(
                per_step(&a) <= 1.02 * per_step(&b) && a.jacobians <= b.jacobians + 2,
                "{changes:?}: own {a:?}, differences {b:?}"
            );
            assert!(a.evaluations < b.evaluations, "{a:?} {b:?}");
            let off = (most_own - most_differenced).abs() / most_differenced;
            assert!(
                off < 1e-6,
                "{changes:?}: {most_own} against {most_differenced}"
            );
        }
    }
}
