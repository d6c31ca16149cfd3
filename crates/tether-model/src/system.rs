//! The one small interface every tether model implements, and the values it exchanges.
//!
//! A tether model is a first-order system ẋ = f(t, x, u) with a static-equilibrium initial state;
//! [`crate::Simulation`] integrates any of them with the integrator `integrator` selects
//! (docs/model.md §7): by default the automatic rule, BDF2 for a chain of point masses and
//! ESDIRK4(3) otherwise; RK4 at the fixed `solver_step` on request.

use super::params::{Fix, ParamError, Parameters, Refusal};
use crate::numerics::{Bordered, Tridiagonal};
use crate::rotor::{RotorLoads, RotorSet};
use std::fmt;

pub use crate::signals::Inputs;

/// Everything a user reads off the model at one instant. All forces in N, lengths in m, speeds in m/s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    /// Cable force on the UAV, |T(l)| by the force method (docs/model.md §8.1).
    pub top_tension: f64,
    /// Cable force on the anchor, |T(0)| (global momentum balance for Galerkin, anchor segment for lumped).
    pub bottom_tension: f64,
    /// UAV displacement from its static position along the static top tangent e1(l): the paper's u1(l).
    pub uav_tangential_displacement: f64,
    /// UAV displacement from its static position along the static top normal e2(l): the paper's u2(l).
    pub uav_normal_displacement: f64,
    /// UAV horizontal position relative to the anchor (downwind positive).
    pub uav_x: f64,
    /// UAV height relative to the anchor.
    pub uav_y: f64,
    /// UAV horizontal velocity.
    pub uav_vx: f64,
    /// UAV vertical velocity.
    pub uav_vy: f64,
    /// Total rotor lift F_L (eq 16).
    pub lift: f64,
    /// Signed UAV drag F_D along the body axis (eq 14).
    pub uav_drag: f64,
    /// Horizontal wind at the UAV: the profile at its height + gust + turbulence (docs/model.md
    /// §14.4); with the defaults V(t) = wind_speed + gust.
    pub total_wind_speed: f64,
    /// Length of cable resting on the ground (0 for the Galerkin model, which has no ground).
    pub cable_on_ground_length: f64,
    /// Height of the lowest point of the cable relative to the anchor.
    pub cable_lowest_height: f64,
    /// Whether any part of the cable carries no tension (lumped: a slack segment; Galerkin: N < 0 somewhere).
    pub cable_slack: bool,
    /// Smallest axial force along the cable.
    pub min_axial_force: f64,
    /// Vertical wind at the UAV: the input plus the vertical turbulence (m/s, up positive).
    pub uav_vertical_wind: f64,
    // The vehicle's outputs (docs/vehicle-interface.md "New names"): world frame x, y up, z; the
    // planar models give z = 0, the trim attitude and zero body rates.
    /// UAV position across the paper's plane, z = x × y (m).
    pub uav_z: f64,
    /// UAV velocity along z (m/s).
    pub uav_vz: f64,
    /// Attitude quaternion (body FRD → navigation NED), scalar part.
    pub uav_qw: f64,
    /// Attitude quaternion, x part.
    pub uav_qx: f64,
    /// Attitude quaternion, y part.
    pub uav_qy: f64,
    /// Attitude quaternion, z part.
    pub uav_qz: f64,
    /// Roll φ, Z-Y-X Tait–Bryan (rad).
    pub uav_roll: f64,
    /// Pitch θ (rad).
    pub uav_pitch: f64,
    /// Yaw ψ (rad).
    pub uav_yaw: f64,
    /// Body rate p (rad/s).
    pub uav_roll_rate: f64,
    /// Body rate q (rad/s).
    pub uav_pitch_rate: f64,
    /// Body rate r (rad/s).
    pub uav_yaw_rate: f64,
    /// UAV (centre of mass) acceleration along x (m/s²).
    pub uav_ax: f64,
    /// UAV acceleration along y (m/s²).
    pub uav_ay: f64,
    /// UAV acceleration along z (m/s²).
    pub uav_az: f64,
    /// The cable's force on the UAV along x (N, force method, docs/model.md §8.1).
    pub top_tension_x: f64,
    /// The cable's force on the UAV along y (N).
    pub top_tension_y: f64,
    /// The cable's force on the UAV along z (N).
    pub top_tension_z: f64,
    /// Wind at the UAV along x (m/s).
    pub wind_x: f64,
    /// Wind at the UAV along y (m/s).
    pub wind_y: f64,
    /// Wind at the UAV along z (m/s).
    pub wind_z: f64,
    /// Thrust T_i of rotors 1..4 (N, PX4 quad X numbering).
    pub rotor_thrust: [f64; 4],
    /// Aerodynamic torque Q_i of rotors 1..4 (N·m, magnitude, against each rotor's spin).
    pub rotor_torque: [f64; 4],
    /// Inflow ratio λ_i of rotors 1..4 (1).
    pub rotor_inflow_ratio: [f64; 4],
    /// In-plane H-force of rotors 1..4 (N, magnitude).
    pub rotor_h_force: [f64; 4],
    /// Actual speed of rotors 1..4 (rad/s): the inputs without motor lag.
    pub rotor_speed_actual: [f64; 4],
    /// Σ Q_i Ω_i (W).
    pub aerodynamic_power: f64,
}

/// The static equilibrium at the mean wind and the initial rotor speeds (docs/model.md §3, §6.3).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StaticSummary {
    /// Top tension P(l) (N).
    pub top_tension: f64,
    /// Top angle θ0(l) above +x (rad).
    pub top_angle: f64,
    /// Bottom tension P(0) (N).
    pub bottom_tension: f64,
    /// Anchor angle θ0(0) above +x (rad).
    pub bottom_angle: f64,
    /// UAV static position x_l (m).
    pub uav_x: f64,
    /// UAV static height y_l (m).
    pub uav_y: f64,
    /// UAV static position across the paper's plane (m): 0 for the planar models, x_l sin ψ_w for
    /// the rigid body in a wind from ψ_w.
    pub uav_z: f64,
    /// Height of the lowest cable point (m).
    pub lowest_height: f64,
    /// Arc length of the lowest cable point (m).
    pub lowest_s: f64,
    /// Cable length resting on the ground (m); 0 without ground contact.
    pub on_ground_length: f64,
    /// Whether the state is physical for a ground anchor: cable nowhere below the anchor (beyond
    /// what rests on the ground) and UAV above it.
    pub physical: bool,
}

/// Why a model could not be built or advanced.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter or input out of range.
    Parameter(ParamError),
    /// The static state exists but the selected model cannot represent it (e.g. the Galerkin cable
    /// hanging below the anchor): why, and the fixes.
    Unphysical(Refusal),
    /// No static equilibrium could be computed.
    NoEquilibrium(String),
    /// The integration produced a non-finite state.
    NonFinite {
        /// Time of the failing step (s).
        time: f64,
    },
    /// The state left the model's validity domain.
    OutOfDomain {
        /// Time of the failing step (s).
        time: f64,
        /// What went wrong.
        reason: String,
    },
    /// A state vector of the wrong length or content was given.
    BadState(String),
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Parameter(e) => write!(f, "{e}"),
            ModelError::Unphysical(m) => write!(f, "unphysical static state: {m}"),
            ModelError::NoEquilibrium(m) => write!(f, "no static equilibrium: {m}"),
            ModelError::NonFinite { time } => {
                write!(f, "the state became non-finite at t = {time} s")
            }
            ModelError::OutOfDomain { time, reason } => {
                write!(
                    f,
                    "the state left the model's validity domain at t = {time} s: {reason}"
                )
            }
            ModelError::BadState(m) => write!(f, "bad state: {m}"),
        }
    }
}

impl std::error::Error for ModelError {}

impl ModelError {
    /// The alternative fixes the refusal offers (each makes the configuration work), as the
    /// message names them; empty for a refusal without a fix in the settings (a failed step, a
    /// start time `f64` cannot resolve).
    pub fn fixes(&self) -> &[Fix] {
        match self {
            ModelError::Parameter(e) => &e.fixes,
            ModelError::Unphysical(r) => &r.fixes,
            _ => &[],
        }
    }
}

impl From<ParamError> for ModelError {
    fn from(e: ParamError) -> Self {
        ModelError::Parameter(e)
    }
}

/// A tether model: ẋ = f(t, x, u) with its static-equilibrium initial state.
///
/// Implementations keep their scratch buffers inside, so `derivative` allocates nothing.
pub trait TetherSystem: Clone + Send {
    /// Number of state variables.
    fn state_len(&self) -> usize;
    /// The static-equilibrium state (velocities zero), written into `x` (length `state_len`).
    fn initial_state(&self, x: &mut [f64]);
    /// ẋ = f(t, x, u). Must not allocate.
    fn derivative(&mut self, t: f64, x: &[f64], u: &Inputs, dx: &mut [f64]);
    /// The outputs at (t, x, u).
    fn outputs(&mut self, t: f64, x: &[f64], u: &Inputs) -> Outputs;
    /// The static equilibrium the model started from.
    fn statics(&self) -> &StaticSummary;
    /// The parameters the model was built with (tunable ones as currently set).
    fn parameters(&self) -> &Parameters;
    /// Takes over the parameters of `p` that [`crate::PARAMETERS`] flags tunable (with
    /// [`Parameters::copy_tunable_from`]) and ignores the others. A model must read the tunable ones
    /// from its parameters at every evaluation, never from a value derived at construction.
    fn set_tunable(&mut self, p: &Parameters);
    /// Checks that `x` is inside the model's validity domain (finite, strains sane, ...).
    fn check_state(&self, t: f64, x: &[f64]) -> Result<(), ModelError>;
    /// The four rotors' loads at (t, x, u), with their working state and stall flag, for the
    /// once-per-run report of a stalled or windmilling rotor (docs/model.md §16.7). The default is
    /// the planar point mass's: every rotor at its speed in the wind and velocity of the UAV
    /// ([`Outputs::wind_x`], [`Outputs::uav_vx`], …) at the trim attitude, as the rotor outputs
    /// take them (`RotorSet::planar_loads`).
    fn rotor_loads(&mut self, t: f64, x: &[f64], u: &Inputs) -> [RotorLoads; 4] {
        let out = self.outputs(t, x, u);
        let p = self.parameters();
        let set = RotorSet::new_unchecked(p);
        let (wind, velocity) = ([out.wind_x, out.wind_y], [out.uav_vx, out.uav_vy]);
        std::array::from_fn(|i| set.planar_loads(p, u.rotor_speeds[i], wind, velocity))
    }
    /// The part of [`TetherSystem::check_state`] cheap enough for every fixed step, for an
    /// excursion too short for the checks every [`crate::simulation::VALIDITY_CHECK_INTERVAL`]:
    /// the lumped UAV touching the ground (docs/model.md §9.9). None by default.
    fn check_every_step(&self, _t: f64, _x: &[f64]) -> Result<(), ModelError> {
        Ok(())
    }
    /// `Some(n)` when the model is a chain of n point masses in the plane: the state is the n
    /// positions (x, y) then the n velocities, and each node's acceleration depends only on the
    /// positions and velocities of itself and its two neighbours, so the Jacobian of the
    /// accelerations is block-tridiagonal with 2×2 blocks (what the implicit integrator of
    /// docs/model.md §7.6 needs). `None` (the default) otherwise.
    fn chain_nodes(&self) -> Option<usize> {
        None
    }
    /// For a chain ([`TetherSystem::chain_nodes`]): the number m of lagging motors that close it
    /// (docs/model.md §16.8), 0 (the default) for none. The positions are then the n node pairs
    /// followed by the m rotor angles, the velocities the n node velocities followed by the m
    /// actual rotor speeds Ω_j (the angles' rates); nothing depends on an angle, Ω̇_j depends on
    /// Ω_j (and its command) only, and Ω_j reaches the chain through the top node's acceleration
    /// only. The implicit integrators then keep the chain's O(n) Newton solve
    /// ([`crate::integrators::chain`]).
    fn chain_motors(&self) -> usize {
        0
    }
    /// `Some((n, b))` when the model is a chain of n point masses in 3-D carrying a body of b
    /// position values (docs/model.md §7.16): the positions are the n node triples then the b
    /// body values, the velocities their rates in the same order; each node's acceleration
    /// depends on itself and its two neighbours only, and the body and the last node depend on
    /// each other (and on nothing else of the chain). The implicit integrators then factor their
    /// Newton matrix in O(n) ([`crate::integrators::bordered`]). `None` (the default) otherwise.
    fn bordered_chain(&self) -> Option<(usize, usize)> {
        None
    }
    /// For a chain ([`TetherSystem::chain_nodes`]): writes ∂a/∂r (`positions`) and ∂a/∂v
    /// (`velocities`) of the nodes (not of the motors of [`TetherSystem::chain_motors`], which
    /// the integrator differences itself) at (t, x, u) and returns true, where the model gives them at about the cost
    /// of one evaluation of f (docs/model.md §7.14). False (the default): the implicit integrators
    /// difference f instead, 12 evaluations.
    fn chain_jacobian(
        &mut self,
        _t: f64,
        _x: &[f64],
        _u: &Inputs,
        _positions: &mut Tridiagonal,
        _velocities: &mut Tridiagonal,
    ) -> bool {
        false
    }
    /// For a bordered chain ([`TetherSystem::bordered_chain`]): writes ∂a/∂r (`positions`) and
    /// ∂a/∂v (`velocities`) at (t, x, u) and returns the evaluations of f it counts as, where the
    /// model gives them for less than the coloured differences' 1 + 2 (9 + b − 3) evaluations
    /// (docs/model.md §7.16). `None` (the default): the implicit integrators difference f.
    fn bordered_jacobian(
        &mut self,
        _t: f64,
        _x: &[f64],
        _u: &Inputs,
        _positions: &mut Bordered,
        _velocities: &mut Bordered,
    ) -> Option<u64> {
        None
    }
    /// The error norm, in the tolerance's units, of the axial forces a state error `err` makes in
    /// state `x` (docs/model.md §7.15, the accuracy contract): the root mean square over the
    /// stretched segments of δT_i / (rtol·(1 N + |T_i|)), δT_i the linearised change of segment
    /// i's force. The adaptive integrators add it to their acceptance test when the contract is
    /// on, so that the error control sees the tension, whose sensitivity to the nodes' relative
    /// positions (EA/L0) the state norm does not. `None` (the default): the model has no such
    /// forces, the state norm alone decides.
    fn axial_force_error(&self, _x: &[f64], _err: &[f64], _rtol: f64) -> Option<f64> {
        None
    }
    /// Whether a step from state `a` to state `b` crossed a kink of the model's force law that
    /// the step's error estimate does not see, a cable segment snapping slack or taut
    /// (docs/model.md §7.15): the accuracy contract then integrates the step again with RK4
    /// under step doubling. False (the default): the model has no such kink.
    fn crossed_kink(&self, _a: &[f64], _b: &[f64]) -> bool {
        false
    }
    /// The largest step fixed-step RK4 is stable at on this model (s), where the model knows it
    /// (docs/model.md §7.2): the accuracy contract's rule by rate (§7.15) runs communication steps
    /// no longer than it (and than `solver_step`) as RK4 steps. `None` (the default): never.
    fn explicit_stable_step(&self) -> Option<f64> {
        None
    }
    /// Starts the wind's time grid at the experiment's start time `t0` (docs/model.md §14.3);
    /// [`crate::Simulation::new`] calls it. Nothing by default (a model without a wind field).
    fn set_time_origin(&mut self, _t0: f64) {}
    /// Position (x, y) of the cable point at reference arc length `s` ∈ [0, l] in state `x`.
    fn cable_position(&self, x: &[f64], s: f64) -> [f64; 2];
    /// Displacement (u1, u2) of the cable point at `s` from its static position, in the static
    /// tangent/normal basis e1(s), e2(s) (the paper's u1, u2).
    fn cable_displacement(&self, x: &[f64], s: f64) -> [f64; 2];
    /// The cable shape in state `x`: the positions (x, y) of `points` ≥ 2 points at equally spaced
    /// reference arc lengths s_k = l·k/(points − 1), from the anchor (k = 0) to the UAV
    /// (docs/model.md §13). By default [`TetherSystem::cable_position`] at each s_k.
    fn cable_shape(&self, x: &[f64], points: usize) -> Vec<[f64; 2]> {
        let l = self.parameters().cable_length;
        let last = points.saturating_sub(1).max(1) as f64;
        (0..points)
            .map(|k| self.cable_position(x, l * k as f64 / last))
            .collect()
    }
    /// The cable shape in 3-D (x, y, z), as [`TetherSystem::cable_shape`] samples it. By default
    /// the planar shape with z = 0 (the planar models' cable lies in the x–y plane).
    fn cable_shape_3d(&self, x: &[f64], points: usize) -> Vec<[f64; 3]> {
        self.cable_shape(x, points)
            .into_iter()
            .map(|[a, b]| [a, b, 0.0])
            .collect()
    }
    /// Projects the state back onto the model's manifold after every accepted step of every
    /// integrator: the rigid body's quaternion onto |q| = 1 (docs/model.md §15.1). Nothing by
    /// default, so the planar models' results keep their bits.
    fn project(&self, _x: &mut [f64]) {}
    /// Refuses inputs the model cannot represent, at the start of every [`crate::Simulation`]
    /// step sequence (docs/model.md §17.1: a planar model refuses a `wind_direction` other than
    /// 0). None by default.
    fn check_inputs(&self, _t: f64, _u: &Inputs) -> Result<(), ModelError> {
        Ok(())
    }
    /// Refuses a state set from outside ([`crate::Simulation::set_state`]: a restored FMU state)
    /// that the model's own steps could never produce: the rigid body's quaternion off unit length
    /// (docs/model.md §15.1). None by default.
    fn check_restored(&self, _x: &[f64]) -> Result<(), ModelError> {
        Ok(())
    }
}
