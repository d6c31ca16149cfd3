//! Rotational dynamics of the rigid UAV (docs/model.md §15.1): attitude as a unit
//! quaternion, body rates, Euler's equations.
//!
//! The attitude q maps body axes to the reference frame, v_ref = q v_body q*; the body rates ω are
//! in body axes. Then
//!
//! ```text
//! q̇ = ½ q ⊗ (0, ω)                 (quaternion kinematics)
//! I ω̇ + ω × I ω = M                 (Euler's equations, M the moment about the centre of mass, body axes)
//! ```
//!
//! Renormalisation policy: the derivative is the exact kinematics, without a correction term that
//! would pull |q| towards 1 (such terms change the dynamics' stiffness). The integrator renormalises
//! q once after every accepted step ([`renormalise`]), which moves it by no more than the step's
//! own truncation error. An attitude that arrives from outside (an FMU state restored, a state
//! vector set by a master) is refused when ||q| − 1| exceeds [`UNIT_TOLERANCE`], and renormalised
//! otherwise ([`checked_attitude`]).

use crate::numerics::math;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use super::inertia::Inertia;
use crate::params::ParamError;

/// The largest ||q| − 1| accepted from outside: 1e-6, a thousand times what a float
/// round trip through text or a step's truncation error leaves, far below an attitude error that
/// would matter (1e-6 of scale).
pub const UNIT_TOLERANCE: f64 = 1e-6;

/// The rotational state: attitude and body rates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotationalState {
    /// q (body → reference), unit length between steps.
    pub attitude: Quaternion<f64>,
    /// ω (rad/s), body axes.
    pub body_rates: Vector3<f64>,
}

/// q̇ = ½ q ⊗ (0, ω).
pub fn attitude_derivative(q: &Quaternion<f64>, body_rates: &Vector3<f64>) -> Quaternion<f64> {
    (q * Quaternion::from_imag(*body_rates)) * 0.5
}

/// ω̇ = I⁻¹ (M − ω × I ω).
pub fn body_rate_derivative(
    inertia: &Inertia,
    body_rates: &Vector3<f64>,
    moment: &Vector3<f64>,
) -> Vector3<f64> {
    let momentum = inertia.tensor() * body_rates;
    inertia.inverse() * (moment - body_rates.cross(&momentum))
}

/// The time derivative of the rotational state under the moment M (body axes, N·m), as a
/// [`RotationalState`] of rates.
pub fn rotational_derivative(
    state: &RotationalState,
    inertia: &Inertia,
    moment: &Vector3<f64>,
) -> RotationalState {
    RotationalState {
        attitude: attitude_derivative(&state.attitude, &state.body_rates),
        body_rates: body_rate_derivative(inertia, &state.body_rates, moment),
    }
}

/// q/|q|: the projection applied after every accepted step.
pub fn renormalise(q: &Quaternion<f64>) -> Quaternion<f64> {
    q / q.norm()
}

/// An attitude from outside: refused (naming `name`) when not finite or ||q| − 1| >
/// [`UNIT_TOLERANCE`], else renormalised.
pub fn checked_attitude(
    q: &Quaternion<f64>,
    name: &'static str,
) -> Result<UnitQuaternion<f64>, ParamError> {
    let norm = q.norm();
    if !(norm.is_finite() && (norm - 1.0).abs() <= UNIT_TOLERANCE) {
        return Err(ParamError {
            name,
            value: norm,
            allowed: format!(
                "a unit quaternion: | |q| - 1 | <= {UNIT_TOLERANCE} (the value is |q|); restore a \
                 state this model saved, or set the attitude from roll, pitch and yaw"
            ),
            fixes: Vec::new(),
        });
    }
    Ok(UnitQuaternion::new_normalize(*q))
}

/// The angular momentum in the reference frame, q (I ω) q* (kg·m²/s): constant without moments.
pub fn angular_momentum(state: &RotationalState, inertia: &Inertia) -> Vector3<f64> {
    let q = UnitQuaternion::new_normalize(state.attitude);
    q * (inertia.tensor() * state.body_rates)
}

/// The rotational kinetic energy ½ ωᵀ I ω (J).
pub fn rotational_energy(state: &RotationalState, inertia: &Inertia) -> f64 {
    0.5 * state.body_rates.dot(&(inertia.tensor() * state.body_rates))
}

/// Roll, pitch, yaw (rad): the Z-Y-X (yaw, then pitch, then roll) Tait–Bryan angles of the
/// attitude, the aerospace convention (and PX4's).
pub fn roll_pitch_yaw(q: &Quaternion<f64>) -> (f64, f64, f64) {
    math::euler_angles(&UnitQuaternion::new_normalize(*q))
}
