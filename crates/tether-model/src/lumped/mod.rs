//! The lumped-mass tether with ground contact: N segments of unstretched length L0 = l/N between
//! N + 1 nodes, the anchor fixed at the origin on the ground y = 0 and the UAV a point mass at the
//! top node.
//!
//! * **Unstretched length.** `cable_length` is read as the *unstretched* cable length here (as in
//!   MoorDyn), so every segment is l/N long when slack. The Galerkin model reads l as the arc length
//!   of the pre-stressed static state; the two differ by the static stretch, ≈ l·T/EA (about
//!   0.08 %, 16 cm, for Table 1), which is well inside every tolerance the two are compared to.
//! * **Forces** ([`forces`]): tension-only axial elasticity EA (l − L0)/L0 with internal damping
//!   c l̇/L0 (`lumped_axial_damping`, N·s, MoorDyn's BA), gravity, Morison drag on every node in the
//!   wind relative to the node (the `exact` law of [`crate::loads::cable_drag_per_length`]),
//!   a frictionless penalty ground (per unit length, as MoorDyn's seabed) and, at the top node, the
//!   UAV's lift, drag and weight from [`crate::loads::uav_loads`].
//! * **Initial state** ([`statics`]): the discrete static equilibrium at the mean wind and the
//!   initial rotor speeds, grounded part included.
//! * **State layout**: positions of nodes 1..=N as (x, y) pairs, then their velocities.
//! * **Outputs**: the top tension is the cable force on the UAV by the force method of
//!   docs/model.md §8.1, |m a_N − F_uav| (the UAV rides on the top node, whose mass is m + ρL0/2;
//!   at rest this is the UAV's net load, i.e. P(l), for every N — the top segment's own force is
//!   the tension half a segment lower, ρgL0/2 sin θ less); the bottom tension is the cable force on
//!   the anchor, the anchor segment's force plus the weight and drag of the anchor node's half
//!   segment (the ground carries that weight when the half segment rests on it); u1, u2 are the UAV
//!   displacement from its static position along the static top tangent e1 and normal e2, where e1
//!   is the direction of the UAV's net static load (the continuous θ0(l) of docs/model.md §3, so
//!   the basis is the Galerkin model's).

mod accuracy;
mod advice;
pub(crate) mod chain_statics;
mod domain;
pub(crate) mod forces;
mod jacobian;
mod node_wind;
pub(crate) mod outputs;
#[cfg(test)]
pub(crate) mod reference;
pub mod resolution;
#[cfg(test)]
mod tests;

use super::loads::{gust, uav_loads_in};
use super::params::{Fix, OperatingPoint, Parameters, Refusal, Setting, ALL_ROTOR_SPEEDS};
use super::wind::WindField;
use crate::numerics::math;
use crate::numerics::Tridiagonal;
use crate::numerics::RK4_STABILITY_LIMIT;
use crate::signals::Inputs;
use crate::system::{ModelError, Outputs, StaticSummary, TetherSystem};
use advice::{check_axial_damping, check_step, grounded_uav_message};
use forces::{node_forces, CableConstants, ForceScratch};

/// Largest segment strain the model accepts before [`TetherSystem::check_state`] reports the state
/// as out of its validity domain (a real tether breaks long before).
pub(crate) const MAX_STRAIN: f64 = 0.5;

/// The lumped-mass tether–UAV system.
#[derive(Debug, Clone)]
pub struct LumpedSystem {
    params: Parameters,
    statics: StaticSummary,
    /// The discrete cable, its static shape and scratch space (boxed: the model switch
    /// [`crate::AnyTether`] stays small).
    cable: Box<Cable>,
}

/// The discrete cable of a [`LumpedSystem`].
#[derive(Debug, Clone)]
struct Cable {
    constants: CableConstants,
    /// Static node positions 0..=N.
    static_positions: Vec<[f64; 2]>,
    /// Static unit tangents at the nodes 0..=N (top: the UAV's net-load direction e1).
    static_tangents: Vec<[f64; 2]>,
    /// Largest static force imbalance left by the solver (N).
    static_residual: f64,
    /// Scratch: node positions and velocities 0..=N, segment states and node forces.
    scratch: ForceScratch,
    /// The wind over the height (docs/model.md §14).
    wind: WindField,
}

fn normalized(v: [f64; 2]) -> [f64; 2] {
    let n = math::hypot(v[0], v[1]);
    if n > 0.0 {
        [v[0] / n, v[1] / n]
    } else {
        [1.0, 0.0]
    }
}

impl LumpedSystem {
    /// Builds the cable of `params.lumped_segments` segments in its static equilibrium at the mean
    /// wind `op.wind_speed` and the rotor speeds `op.rotor_speeds`.
    ///
    /// Errors: parameters out of range, no converged equilibrium, or (unless
    /// `allow_unphysical_statics`) a static state with the UAV at or below the anchor or, without
    /// ground contact, the cable hanging below it.
    pub fn new(params: &Parameters, op: &OperatingPoint) -> Result<Self, ModelError> {
        params.validate()?;
        super::params::validate_operating_point(op)?;
        let constants = CableConstants::new(params);
        let n = constants.segments;
        // Only the fixed-step RK4 has a stability limit on solver_step: the adaptive integrators
        // choose their own step (docs/model.md §7.4).
        if params.integrator == super::params::IntegratorKind::Rk4 {
            check_step(params, &constants)?;
        }
        let wind = WindField::new(params, op.wind_speed);
        let static_wind = chain_statics::StaticWind {
            mean: op.wind_speed,
            profile: *wind.profile(),
            rotor_speeds: op.rotor_speeds,
        };
        let shape = chain_statics::solve_statics(&constants, params, &static_wind)
            .map_err(|why| advice::no_equilibrium(params, op, why))?;
        let uav_height = shape.positions[n][1];
        let rest = uav_loads_in(
            params,
            [static_wind.at(uav_height), 0.0],
            &op.rotor_speeds,
            [0.0, 0.0],
        );
        let mut system = LumpedSystem {
            params: params.clone(),
            statics: StaticSummary::default(),
            cable: Box::new(Cable {
                static_tangents: vec![[1.0, 0.0]; n + 1],
                static_positions: shape.positions,
                static_residual: shape.residual,
                scratch: ForceScratch::new(n),
                constants,
                wind,
            }),
        };
        let sp = &system.cable.static_positions;
        let mut tangents = vec![[1.0, 0.0]; n + 1];
        tangents[0] = normalized([sp[1][0] - sp[0][0], sp[1][1] - sp[0][1]]);
        for i in 1..n {
            tangents[i] = normalized([sp[i + 1][0] - sp[i - 1][0], sp[i + 1][1] - sp[i - 1][1]]);
        }
        tangents[n] = normalized(rest.force);
        system.cable.static_tangents = tangents;

        let mut x0 = vec![0.0; system.state_len()];
        system.initial_state(&mut x0);
        let inputs = Inputs {
            wind_speed: op.wind_speed,
            rotor_speeds: op.rotor_speeds,
            ..Default::default()
        };
        let out = system.evaluate_outputs(0.0, &x0, &inputs, false);
        let sp = &system.cable.static_positions;
        let (lowest_index, lowest) =
            sp.iter().enumerate().fold(
                (0, 0.0f64),
                |(bi, b), (i, r)| if r[1] < b { (i, r[1]) } else { (bi, b) },
            );
        let bottom_dir = system.segments_direction_static(0);
        let penetration_allowance = 1e-3 * system.params.cable_length;
        let physical = out.uav_y > 0.0 && lowest > -penetration_allowance;
        system.statics = StaticSummary {
            top_tension: out.top_tension,
            top_angle: math::atan2(rest.force[1], rest.force[0]),
            bottom_tension: out.bottom_tension,
            bottom_angle: math::atan2(bottom_dir[1], bottom_dir[0]),
            uav_x: sp[n][0],
            uav_y: sp[n][1],
            uav_z: 0.0,
            lowest_height: lowest,
            lowest_s: lowest_index as f64 * system.cable.constants.segment_length,
            on_ground_length: out.cable_on_ground_length,
            physical,
        };
        // A UAV at or below the anchor is outside the model whatever allow_unphysical_statics says
        // (that flag is for a cable hanging below a ground-less anchor, docs/model.md §6.3).
        if params.ground_contact && out.uav_y <= 0.0 {
            return Err(ModelError::Unphysical(grounded_uav_message(
                params,
                op,
                Some(sp[n][1]),
            )));
        }
        if !physical && !params.allow_unphysical_statics {
            // With the ground on, the cable sinks below the anchor only into a ground too soft to
            // carry it (ground_stiffness = 0 carries nothing; a cable of weight w per length
            // sinks w/k): then the fix is the stiffness, not the switch that is already on — the
            // default's, or the one that sinks it half the allowance.
            let soft_ground = params.ground_contact;
            let ground = if soft_ground {
                let weight = params.cable_linear_density * params.gravity;
                let needed = (weight / (0.5 * penetration_allowance))
                    .max(Parameters::default().ground_stiffness);
                Fix::set(Setting::at_least("ground_stiffness", needed))
                    .because("(a ground that then carries that part)")
            } else {
                Fix::set(Setting::equal("ground_contact", 1.0))
                    .because("(the ground then carries that part)")
            };
            let without = if soft_ground {
                format!(
                    "on a ground of stiffness {} N/m2",
                    number_text::approx(params.ground_stiffness)
                )
            } else {
                "without ground contact".to_string()
            };
            let rotors = crate::statics::minimum_physical_rotor_speed(params, op)
                .map(|w| Fix::set(Setting::at_least(ALL_ROTOR_SPEEDS, w)));
            let unphysical = Fix::set(Setting::equal("allow_unphysical_statics", 1.0))
                .because("for a comparison with the Galerkin model");
            return Err(ModelError::Unphysical(Refusal::new(
                format!(
                    "the lumped static state {without} has the UAV at y = {} m and the cable \
                     hanging to y = {} m, below the anchor",
                    number_text::approx(sp[n][1]),
                    number_text::approx(lowest)
                ),
                [Some(ground), rotors, Some(unphysical)]
                    .into_iter()
                    .flatten()
                    .collect(),
            )));
        }
        // after the statics' own refusals: the bound needs the tension of a hovering UAV
        check_axial_damping(params, &system.cable.constants, system.statics.top_tension)?;
        Ok(system)
    }

    fn segments_direction_static(&self, j: usize) -> [f64; 2] {
        let sp = &self.cable.static_positions;
        normalized([sp[j + 1][0] - sp[j][0], sp[j + 1][1] - sp[j][1]])
    }

    /// Number of segments N.
    pub fn segments(&self) -> usize {
        self.cable.constants.segments
    }

    /// Unstretched segment length L0 = l/N (m).
    pub fn segment_length(&self) -> f64 {
        self.cable.constants.segment_length
    }

    /// Static node positions, anchor first (m).
    pub fn static_positions(&self) -> &[[f64; 2]] {
        &self.cable.static_positions
    }

    /// The largest step RK4 accepts on this cable (s): [`RK4_STABILITY_LIMIT`] over its fastest
    /// rate (docs/model.md §7.2).
    pub fn max_stable_step(&self) -> f64 {
        RK4_STABILITY_LIMIT / fastest_rate(&self.params, &self.cable.constants)
    }

    /// Largest force imbalance the static solver left on any node (N).
    pub fn static_residual(&self) -> f64 {
        self.cable.static_residual
    }

    /// Switches the uniform-wind fast path of the force kernel on (default) or off (docs/model.md
    /// §14.7): off, a uniform wind is written into the per-node wind arrays as a sheared one is.
    /// The results are the same bits; `cargo bench -p tether-model --bench lumped` compares the
    /// two costs.
    pub fn set_uniform_fast_path(&mut self, on: bool) {
        self.cable.scratch.set_uniform_fast_path(on);
    }

    /// Mass of node `i` (1..=N): ρ L0 inside, m + ρ L0/2 at the top (kg).
    pub fn node_mass(&self, i: usize) -> f64 {
        self.cable.constants.mass(i)
    }

    /// Writes the wind at every node 0..=N of state `x` at time `t` into the scratch
    /// (docs/model.md §14): the field at each node's height, or with the paper's uniform field the
    /// one value V̄ + gust(t) everywhere (`with_gust` false: the mean field of the statics).
    fn load_wind(&mut self, t: f64, x: &[f64], u: &Inputs, with_gust: bool) {
        let cable = &mut *self.cable;
        let gust_now = if with_gust {
            gust(&self.params, t)
        } else {
            0.0
        };
        if cable.wind.is_uniform() {
            cable
                .scratch
                .set_uniform_wind([u.wind_speed + gust_now, u.vertical_wind_speed]);
            return;
        }
        let (wx, wy) = cable.scratch.wind_mut();
        for (i, (wx, wy)) in wx.iter_mut().zip(wy.iter_mut()).enumerate() {
            let height = if i == 0 { 0.0 } else { x[2 * i - 1] };
            let w = if with_gust {
                cable.wind.at(&self.params, u, t, height)
            } else {
                cable.wind.mean_at(u, height)
            };
            (*wx, *wy) = (w[0], w[1]);
        }
    }

    /// Evaluates every node force for state `x` in the wind already in the scratch
    /// ([`Self::load_wind`]); returns the UAV loads.
    fn evaluate(&mut self, x: &[f64], u: &Inputs) -> super::loads::UavLoads {
        let cable = &mut *self.cable;
        cable.scratch.load_state(x);
        let n = cable.constants.segments;
        let uav = uav_loads_in(
            &self.params,
            cable.scratch.wind(n),
            &u.rotor_speeds,
            cable.scratch.velocity(n),
        );
        node_forces(
            &cable.constants,
            &self.params,
            uav.force,
            &mut cable.scratch,
        );
        uav
    }

    /// Net force on each node 1..=N at (t, x, u), for tests and diagnostics (allocates).
    pub fn node_forces(&mut self, t: f64, x: &[f64], u: &Inputs) -> Vec<[f64; 2]> {
        self.load_wind(t, x, u, true);
        self.evaluate(x, u);
        let scratch = &self.cable.scratch;
        (1..=self.segments())
            .map(|i| scratch.node_force(i))
            .collect()
    }

    /// Axial force of every segment (anchor segment first) at state `x`, zero velocity effects
    /// included (allocates; for tests and diagnostics).
    pub fn segment_forces(&mut self, t: f64, x: &[f64], u: &Inputs) -> Vec<f64> {
        self.load_wind(t, x, u, true);
        self.evaluate(x, u);
        self.cable.scratch.axial_forces().to_vec()
    }

    /// Fractional node index of reference arc length `s` (clamped to [0, l]).
    fn locate(&self, s: f64) -> (usize, f64) {
        let n = self.cable.constants.segments;
        let u = (s / self.cable.constants.segment_length).clamp(0.0, n as f64);
        let j = (u.floor() as usize).min(n - 1);
        (j, u - j as f64)
    }

    fn node_position(&self, x: &[f64], i: usize) -> [f64; 2] {
        if i == 0 {
            [0.0, 0.0]
        } else {
            [x[2 * (i - 1)], x[2 * (i - 1) + 1]]
        }
    }
}

impl TetherSystem for LumpedSystem {
    fn set_time_origin(&mut self, t0: f64) {
        self.cable.wind.set_origin(t0);
    }

    fn state_len(&self) -> usize {
        4 * self.cable.constants.segments
    }

    fn initial_state(&self, x: &mut [f64]) {
        let n = self.cable.constants.segments;
        for i in 1..=n {
            let k = 2 * (i - 1);
            x[k] = self.cable.static_positions[i][0];
            x[k + 1] = self.cable.static_positions[i][1];
            x[2 * n + k] = 0.0;
            x[2 * n + k + 1] = 0.0;
        }
    }

    fn derivative(&mut self, t: f64, x: &[f64], u: &Inputs, dx: &mut [f64]) {
        self.load_wind(t, x, u, true);
        let n = self.cable.constants.segments;
        let top_velocity = [x[4 * n - 2], x[4 * n - 1]];
        let cable = &mut *self.cable;
        let top_wind = cable.scratch.wind(n);
        let uav = uav_loads_in(&self.params, top_wind, &u.rotor_speeds, top_velocity);
        let (c, s) = (&cable.constants, &mut cable.scratch);
        forces::state_derivative(c, &self.params, uav.force, x, dx, s);
    }

    fn outputs(&mut self, t: f64, x: &[f64], u: &Inputs) -> Outputs {
        self.evaluate_outputs(t, x, u, true)
    }

    fn statics(&self) -> &StaticSummary {
        &self.statics
    }

    fn parameters(&self) -> &Parameters {
        &self.params
    }

    fn set_tunable(&mut self, p: &Parameters) {
        self.params.copy_tunable_from(p);
    }

    fn check_every_step(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
        self.uav_above_ground(t, x)
    }

    fn check_state(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
        self.inside_domain(t, x)
    }

    fn chain_nodes(&self) -> Option<usize> {
        Some(self.cable.constants.segments)
    }

    fn explicit_stable_step(&self) -> Option<f64> {
        Some(self.max_stable_step())
    }

    fn crossed_kink(&self, a: &[f64], b: &[f64]) -> bool {
        accuracy::tautness_changed(&self.cable.constants, a, b)
    }

    fn axial_force_error(&self, x: &[f64], err: &[f64], rtol: f64) -> Option<f64> {
        Some(accuracy::axial_force_error(
            &self.cable.constants,
            x,
            err,
            rtol,
        ))
    }

    fn chain_jacobian(
        &mut self,
        t: f64,
        x: &[f64],
        u: &Inputs,
        positions: &mut Tridiagonal,
        velocities: &mut Tridiagonal,
    ) -> bool {
        self.load_wind(t, x, u, true);
        self.evaluate(x, u);
        let cable = &*self.cable;
        jacobian::chain_jacobian(
            &cable.constants,
            &self.params,
            &cable.scratch,
            &u.rotor_speeds,
            positions,
            velocities,
        );
        true
    }

    fn cable_position(&self, x: &[f64], s: f64) -> [f64; 2] {
        let (j, f) = self.locate(s);
        let a = self.node_position(x, j);
        let b = self.node_position(x, j + 1);
        [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]
    }

    /// A point that falls on node j (k·N divisible by points − 1) is that node's position, bit for
    /// bit; one between nodes lies on the straight segment between them, as the lumped cable does.
    fn cable_shape(&self, x: &[f64], points: usize) -> Vec<[f64; 2]> {
        let n = self.cable.constants.segments;
        let last = points.saturating_sub(1).max(1);
        (0..points)
            .map(|k| {
                let (node, rest) = ((k * n) / last, (k * n) % last);
                let a = self.node_position(x, node);
                if rest == 0 {
                    return a;
                }
                let b = self.node_position(x, node + 1);
                let f = rest as f64 / last as f64;
                [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]
            })
            .collect()
    }

    fn cable_displacement(&self, x: &[f64], s: f64) -> [f64; 2] {
        let (j, f) = self.locate(s);
        let r = self.cable_position(x, s);
        let (a, b) = (
            self.cable.static_positions[j],
            self.cable.static_positions[j + 1],
        );
        let r0 = [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])];
        let (ta, tb) = (
            self.cable.static_tangents[j],
            self.cable.static_tangents[j + 1],
        );
        let e1 = normalized([ta[0] + f * (tb[0] - ta[0]), ta[1] + f * (tb[1] - ta[1])]);
        let d = [r[0] - r0[0], r[1] - r0[1]];
        [d[0] * e1[0] + d[1] * e1[1], -d[0] * e1[1] + d[1] * e1[0]]
    }
}

/// The fastest rate of the discrete cable (1/s): the highest axial chain mode
/// ω = 2 √(EA / (L0 · ρ L0)), the highest mode of the internal damping 4 c / (L0 · ρ L0), and the
/// ground contact √(k_g / ρ) and c_g / ρ, whichever is largest.
pub(crate) fn fastest_rate(p: &Parameters, c: &CableConstants) -> f64 {
    let l0 = c.segment_length;
    let axial = 2.0 * (c.axial_stiffness / (l0 * c.node_mass)).sqrt();
    let damping = 4.0 * c.axial_damping / (l0 * c.node_mass);
    let (ground_k, ground_c) = match c.ground {
        Some((k, d)) => (
            (k / p.cable_linear_density).sqrt(),
            d / p.cable_linear_density,
        ),
        None => (0.0, 0.0),
    };
    axial.max(damping).max(ground_k).max(ground_c)
}
