//! # The rigid-body UAV on the three-dimensional lumped tether (`uav_dynamics` = rigid_body)
//!
//! docs/model.md §15 (the rigid body) and §17 (the 3-D tether). The state ([`layout`], in the
//! second-order form positions then velocities): the free cable nodes 1..N−1 in 3-D, the UAV's
//! centre of mass, its attitude quaternion (body FRD → navigation NED, docs/vehicle-interface.md),
//! then their rates (q̇ for the attitude, which carries the body rates).
//!
//! * [`cable`]: the planar lumped model's laws in 3-D (axial spring-damper, Morison drag with the
//!   3-D relative velocity, frictionless penalty ground, node masses); the anchor at the origin.
//! * [`body`]: per-rotor thrust and reaction torque ([`crate::rotor::RotorSet`]), body drag in
//!   body axes, weight; the top segment's tension F acts at the attachment point
//!   P = r + R(q) d: the force F and the moment (R d) × F about the centre of mass. The top
//!   node's half segment (mass ρL0/2, weight, drag, ground contact) rides with the UAV's
//!   translation, as in the planar model, where the top node carries m + ρL0/2.
//! * [`statics`]: the planar lumped static state in the vertical plane of the mean wind, turned by
//!   ψ_w about the vertical; the UAV at the trim attitude (roll 0, pitch −φ, yaw ψ_w).
//! * Quaternion: the exact kinematics q̇ = ½ q ⊗ (0, ω) differentiated once,
//!   q̈ = ½ q̇ ⊗ (0, ω) + ½ q ⊗ (0, ω̇), with ω̇ from Euler's equations;
//!   [`TetherSystem::project`] renormalises q and takes the part along q out of q̇ after every
//!   accepted step (docs/model.md §15.1), which leaves ω unchanged.
//!
//! A 3-D chain bordered by the body ([`TetherSystem::bordered_chain`]): the automatic integrator
//! is BDF2, as for the planar chain, its Newton matrix block-tridiagonal with 3×3 blocks closed by
//! the body's block and factored in O(N) (docs/model.md §7.16).

mod body;
mod cable;
mod domain;
mod frames;
#[cfg(test)]
mod gust_direction_tests;
mod jacobian;
#[cfg(test)]
mod jacobian_tests;
mod kernel_dispatch;
mod lanes;
pub(crate) mod layout;
mod line_alone;
mod outputs;
#[cfg(test)]
mod refusal_tests;
#[cfg(test)]
mod speed_tests;
mod statics;
#[cfg(test)]
mod tests;
mod wind;

use nalgebra::{Quaternion, Vector3};

use crate::lumped::forces::CableConstants;
use crate::numerics::Bordered;
use crate::params::{OperatingPoint, Parameters};
use crate::signals::Inputs;
use crate::system::{ModelError, Outputs, StaticSummary, TetherSystem};
use crate::uav::rigid_body::body_rate_derivative;
use crate::wind::WindField;
use body::{Body, BodyLoads};
use cable::Cable3;
use frames::{attitude, body_to_world};
use layout::{body_rates, quaternion, triple, StateLayout};
pub use line_alone::LineAlone;

/// The rigid-body UAV on the 3-D lumped tether.
#[derive(Debug, Clone)]
pub struct SpatialSystem {
    params: Parameters,
    statics: StaticSummary,
    layout: StateLayout,
    inner: Box<Inner>,
}

/// The parts of a [`SpatialSystem`] (boxed: the model switch [`crate::AnyTether`] stays small).
#[derive(Debug, Clone)]
struct Inner {
    constants: CableConstants,
    body: Body,
    cable: Cable3,
    wind: WindField,
    /// The static state (velocities and body rates zero).
    initial: Vec<f64>,
    /// Static node positions 0..=N (node N: the attachment point), world axes.
    static_positions: Vec<[f64; 3]>,
    /// The static basis at the nodes 0..=N: tangent e1 and in-plane normal e2 (world axes, in the
    /// vertical plane of the mean wind; at the top e1 is the UAV's net static load direction).
    static_basis: Vec<[[f64; 3]; 2]>,
    /// Scratch of the Jacobian ([`jacobian`]): the wind's height gradient at the nodes and the
    /// perturbed state (kept to allocate once).
    gradients: Vec<Vector3<f64>>,
    perturbed: Vec<f64>,
}

/// The body's kinematics of one state.
#[derive(Debug, Clone, Copy)]
struct Kinematics {
    /// The centre of mass and its velocity (world, m and m/s).
    r: [f64; 3],
    v: [f64; 3],
    /// The attitude (normalised) and the body rates ω (rad/s).
    q: nalgebra::UnitQuaternion<f64>,
    omega: Vector3<f64>,
}

/// One evaluation's results beyond the node forces.
#[derive(Debug, Clone, Copy)]
struct Evaluation {
    loads: BodyLoads,
    /// The centre of mass acceleration (m/s²).
    acceleration: [f64; 3],
    /// The body angular acceleration ω̇ (rad/s²).
    angular_acceleration: Vector3<f64>,
    /// The body rates ω (rad/s).
    body_rates: Vector3<f64>,
    /// The wind at the UAV's centre of mass, world (m/s), and its (along, vertical) components.
    uav_wind: [f64; 3],
    uav_wind_components: [f64; 2],
    /// The rotor speeds the loads were computed at (rad/s).
    rotor_speeds: [f64; 4],
}

impl SpatialSystem {
    /// Builds the rigid-body UAV on the 3-D cable in its static equilibrium at the operating
    /// point `op` (its `wind_direction` turns the planar static state about the vertical).
    pub fn new(params: &Parameters, op: &OperatingPoint) -> Result<Self, ModelError> {
        statics::build(params, op)
    }

    /// Number of segments N.
    pub fn segments(&self) -> usize {
        self.layout.segments
    }

    /// Loads the state into the cable scratch and the wind, then evaluates every force.
    fn evaluate(&mut self, t: f64, x: &[f64], u: &Inputs, with_gust: bool) -> Evaluation {
        let lay = self.layout;
        self.inner
            .cable
            .load_free_nodes(&x[lay.node_position(1)..], &x[lay.node_velocity(1)..]);
        let k = self.attach(x);
        let (components, wind) = self.set_winds(t, u, k.r[1], with_gust, false);
        let inner = &mut *self.inner;
        inner.cable.evaluate(&inner.constants, &self.params);
        self.body_evaluation(x, u, &k, components, wind)
    }

    /// What the body feels at state `x` when only node N − 1 and the body differ from the state
    /// the cable scratch was last fully evaluated at (with the same t and inputs): node N − 1 and
    /// the attachment point reloaded, the top segment and the top node alone recomputed
    /// ([`Cable3::evaluate_top`]). The body's columns of the Jacobian (docs/model.md §7.16).
    fn evaluate_body(&mut self, t: f64, x: &[f64], u: &Inputs) -> Evaluation {
        let lay = self.layout;
        let last = lay.free_nodes();
        self.inner.cable.set_node(
            last,
            triple(x, lay.node_position(last)),
            triple(x, lay.node_velocity(last)),
        );
        let k = self.attach(x);
        let (components, wind) = self.set_winds(t, u, k.r[1], true, true);
        let inner = &mut *self.inner;
        inner.cable.evaluate_top(&inner.constants, &self.params);
        self.body_evaluation(x, u, &k, components, wind)
    }

    /// The body's kinematics of `x`, and node N at the attachment point P = r + R(q) d with the
    /// velocity v + (R ω) × (R d).
    fn attach(&mut self, x: &[f64]) -> Kinematics {
        let lay = self.layout;
        let inner = &mut *self.inner;
        let r = triple(x, lay.uav_position());
        let v = triple(x, lay.uav_velocity());
        let q = attitude(&x[lay.attitude()..lay.attitude() + 4]);
        let omega = body_rates(x, &lay);
        let d = inner.body.attachment_world(&q);
        let spin = Vector3::from(body_to_world(&q, &omega));
        let lever = spin.cross(&Vector3::from(d));
        inner.cable.set_node(
            lay.segments,
            [r[0] + d[0], r[1] + d[1], r[2] + d[2]],
            [v[0] + lever.x, v[1] + lever.y, v[2] + lever.z],
        );
        Kinematics { r, v, q, omega }
    }

    /// The wind at the nodes (`top_only`: at node N alone, the others as they were) and at the
    /// UAV's height `uav_height`: its (along, vertical) components and its vector (world).
    fn set_winds(
        &mut self,
        t: f64,
        u: &Inputs,
        uav_height: f64,
        with_gust: bool,
        top_only: bool,
    ) -> ([f64; 2], [f64; 3]) {
        let n = self.layout.segments;
        let p = &self.params;
        let inner = &mut *self.inner;
        let cable = &mut inner.cable;
        let psi = u.wind_direction;
        let (uav_components, uav_wind) = if inner.wind.is_uniform() {
            // the same wind everywhere, the UAV's height included: computed once
            let c = wind::components(&mut inner.wind, p, u, t, 0.0, with_gust);
            let w = wind::wind_vector(c, psi);
            if top_only {
                cable.set_wind(n, w);
            } else {
                cable.set_uniform_wind(w);
            }
            (c, w)
        } else {
            for i in if top_only { n..=n } else { 0..=n } {
                let h = cable.heights()[i];
                let c = wind::components(&mut inner.wind, p, u, t, h, with_gust);
                cable.set_wind(i, wind::wind_vector(c, psi));
            }
            let c = wind::components(&mut inner.wind, p, u, t, uav_height, with_gust);
            (c, wind::wind_vector(c, psi))
        };
        ([uav_components[0], uav_components[1]], uav_wind)
    }

    /// The body's loads and accelerations, after the cable scratch is evaluated.
    fn body_evaluation(
        &self,
        x: &[f64],
        u: &Inputs,
        k: &Kinematics,
        uav_wind_components: [f64; 2],
        uav_wind: [f64; 3],
    ) -> Evaluation {
        let lay = self.layout;
        let n = lay.segments;
        let inner = &*self.inner;
        let cable = &inner.cable;
        let rotor_speeds = if lay.motors {
            std::array::from_fn(|i| x[lay.rotor_speed(i)])
        } else {
            u.rotor_speeds
        };
        let loads = inner
            .body
            .loads(&self.params, &k.q, k.v, uav_wind, &rotor_speeds);
        let tension = cable.top_tension();
        let half = cable.node_force(n);
        let m = inner.constants.top_mass;
        let acceleration = std::array::from_fn(|i| (loads.force[i] + tension[i] + half[i]) / m);
        let moment = loads.moment + inner.body.attachment_moment(&k.q, tension);
        let angular_acceleration = body_rate_derivative(&inner.body.inertia, &k.omega, &moment);
        Evaluation {
            loads,
            acceleration,
            angular_acceleration,
            body_rates: k.omega,
            uav_wind,
            uav_wind_components,
            rotor_speeds,
        }
    }

    /// The body's accelerations into `out` (the body's part of the velocities' derivative, b
    /// values): r̈, then q̈ = ½ q̇ ⊗ (0, ω) + ½ q ⊗ (0, ω̇) (q̇ = ½ q ⊗ (0, ω) differentiated),
    /// then with lagging motors each rotor's Ω̇.
    fn body_accelerations(&self, x: &[f64], u: &Inputs, e: &Evaluation, out: &mut [f64]) {
        let lay = self.layout;
        out[..3].copy_from_slice(&e.acceleration);
        let (q, q_dot) = (
            quaternion(x, lay.attitude()),
            quaternion(x, lay.attitude_rate()),
        );
        let q_ddot = (q_dot * Quaternion::from_imag(e.body_rates)
            + q * Quaternion::from_imag(e.angular_acceleration))
            * 0.5;
        out[3..7].copy_from_slice(&[q_ddot.w, q_ddot.i, q_ddot.j, q_ddot.k]);
        if lay.motors {
            let motor = crate::rotor::MotorLag::from_params(&self.params);
            for (i, &command) in u.rotor_speeds.iter().enumerate() {
                out[7 + i] = motor.derivative(x[lay.rotor_speed(i)], command);
            }
        }
    }
}

impl TetherSystem for SpatialSystem {
    fn set_time_origin(&mut self, t0: f64) {
        self.inner.wind.set_origin(t0);
    }

    fn state_len(&self) -> usize {
        self.layout.len()
    }

    fn initial_state(&self, x: &mut [f64]) {
        x.copy_from_slice(&self.inner.initial);
    }

    fn derivative(&mut self, t: f64, x: &[f64], u: &Inputs, dx: &mut [f64]) {
        let e = self.evaluate(t, x, u, true);
        let lay = self.layout;
        let inner = &*self.inner;
        let inverse_mass = 1.0 / inner.constants.node_mass;
        let free = 3 * lay.free_nodes();
        let (p1, v1) = (lay.node_position(1), lay.node_velocity(1));
        dx[p1..p1 + free].copy_from_slice(&x[v1..v1 + free]);
        inner
            .cable
            .free_accelerations(inverse_mass, &mut dx[v1..v1 + free]);
        // the body's positions (r, q, the rotor angles) move with its velocities (v, q̇, Ω)
        let (rp, rv, end) = (lay.uav_position(), lay.uav_velocity(), lay.len());
        dx[rp..lay.half()].copy_from_slice(&x[rv..end]);
        self.body_accelerations(x, u, &e, &mut dx[rv..end]);
    }

    fn outputs(&mut self, t: f64, x: &[f64], u: &Inputs) -> Outputs {
        let e = self.evaluate(t, x, u, true);
        self.outputs_of(x, &e)
    }

    fn rotor_loads(&mut self, t: f64, x: &[f64], u: &Inputs) -> [crate::rotor::RotorLoads; 4] {
        // each rotor in its own air (the body's rates and attitude), as the derivative sees it
        self.evaluate(t, x, u, true).loads.rotors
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

    /// The free nodes 1..N−1 (a 3-D chain), bordered by the UAV: its centre of mass, quaternion
    /// and (with lagging motors) rotor angles. The attachment point, node N, is where the body
    /// and node N − 1 meet; nothing else of the body reaches the cable (the wind at a node
    /// depends on that node's height only).
    fn bordered_chain(&self) -> Option<(usize, usize)> {
        let lay = self.layout;
        Some((lay.free_nodes(), lay.half() - 3 * lay.free_nodes()))
    }

    /// The cable's blocks in closed form, the body's by differences of the body alone
    /// (docs/model.md §7.16): one evaluation of f, and 1 + 2 (b + 3) + 8 of the body alone.
    fn bordered_jacobian(
        &mut self,
        t: f64,
        x: &[f64],
        u: &Inputs,
        positions: &mut Bordered,
        velocities: &mut Bordered,
    ) -> Option<u64> {
        Some(self.own_jacobian(t, x, u, positions, velocities))
    }

    fn check_restored(&self, x: &[f64]) -> Result<(), ModelError> {
        if x.len() != self.state_len() {
            return Ok(()); // the simulation names the wrong length
        }
        let q = quaternion(x, self.layout.attitude());
        crate::uav::rigid_body::checked_attitude(&q, domain::ATTITUDE_NAME)?;
        Ok(())
    }

    /// q ← q/|q| and q̇ ← (q̇ − (q̂·q̇) q̂)/|q|: back onto |q| = 1 and q·q̇ = 0, with the same body
    /// rates ω = 2 Im(q* ⊗ q̇)/|q|² (a part of q̇ along q changes only the real part of q* ⊗ q̇).
    fn project(&self, x: &mut [f64]) {
        let (a, ar) = (self.layout.attitude(), self.layout.attitude_rate());
        let q = quaternion(x, a);
        let norm = q.norm();
        let unprojectable = norm.is_nan() || norm <= 0.0;
        if unprojectable || norm == 1.0 && q.dot(&quaternion(x, ar)) == 0.0 {
            return;
        }
        let unit = q / norm;
        let q_dot = quaternion(x, ar);
        let q_dot = (q_dot - unit * unit.dot(&q_dot)) / norm;
        x[a..a + 4].copy_from_slice(&[unit.w, unit.i, unit.j, unit.k]);
        x[ar..ar + 4].copy_from_slice(&[q_dot.w, q_dot.i, q_dot.j, q_dot.k]);
    }

    fn cable_position(&self, x: &[f64], s: f64) -> [f64; 2] {
        let r = self.cable_position_3d(x, s);
        [r[0], r[1]]
    }

    fn cable_displacement(&self, x: &[f64], s: f64) -> [f64; 2] {
        self.displacement_at(x, s)
    }

    fn cable_shape_3d(&self, x: &[f64], points: usize) -> Vec<[f64; 3]> {
        let l = self.params.cable_length;
        let last = points.saturating_sub(1).max(1) as f64;
        (0..points)
            .map(|k| self.cable_position_3d(x, l * k as f64 / last))
            .collect()
    }
}
