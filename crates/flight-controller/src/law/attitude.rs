//! The attitude loop (docs/flight-control.md §2.3): the thrust vector and the yaw setpoint make
//! the attitude setpoint; a P law on the quaternion error makes the body-rate setpoint, with the
//! tilt served before the yaw, as PX4's attitude controller does it.
//!
//! **Attitude setpoint.** The body z axis (down) must point along −F/|F|; the nose follows the
//! yaw setpoint ψ_sp: with y_C = (−sin ψ_sp, cos ψ_sp, 0), x_b = y_C × z_b / |y_C × z_b|,
//! y_b = z_b × x_b, R_sp = [x_b y_b z_b] (body FRD → NED). The tilt limit keeps z_b away from
//! the horizontal, so y_C × z_b never vanishes.
//!
//! **Tilt before yaw.** q_red is the shortest rotation that takes the current thrust axis to the
//! wanted one, applied to q; q_mix = q_red⁻¹ q_sp is then a pure rotation about the body z axis
//! (the yaw still to go), which enters scaled by w = K_yaw / K_rp (≤ 1):
//! q_cmd = q_red · (cos(w·acos q_mix,w), 0, 0, sin(w·asin q_mix,z)).
//!
//! **P law.** q_e = q⁻¹ q_cmd (body axes), ω_sp = 2 sign(q_e,w) (K_rp q_e,x, K_rp q_e,y,
//! K_yaw q_e,z / w), each axis then clamped to its rate limit. 2 q_e,vec is the rotation vector of the
//! error to second order, so the gains are in 1/s; sign(q_e,w) takes the short way round.

use nalgebra::{Quaternion, Rotation3, UnitQuaternion, Vector3};
use tether_model::numerics::math;

/// The attitude loop's configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeLoop {
    /// K_rp, K_yaw (1/s).
    pub gain: [f64; 2],
    /// The largest roll/pitch and yaw rate setpoints (rad/s).
    pub rate_max: [f64; 2],
}

/// The attitude (body FRD → NED) whose body z axis is along −`force` and whose nose points at
/// `yaw` as far as the tilt allows. A force too small to give a direction (below 1e-9 N) keeps
/// the UAV level.
pub fn attitude_setpoint(force: &Vector3<f64>, yaw: f64) -> UnitQuaternion<f64> {
    let body_z = if force.norm() > 1e-9 {
        -force.normalize()
    } else {
        Vector3::z()
    };
    let y_c = Vector3::new(-math::sin(yaw), math::cos(yaw), 0.0);
    let cross = y_c.cross(&body_z);
    // |y_C × z_b| = 0 only for a horizontal thrust axis along y_C, which the tilt limit excludes;
    // fall back to the level attitude's nose rather than divide by zero.
    let body_x = if cross.norm() > 1e-9 {
        cross.normalize()
    } else {
        Vector3::new(math::cos(yaw), math::sin(yaw), 0.0)
    };
    let body_y = body_z.cross(&body_x);
    let r = Rotation3::from_basis_unchecked(&[body_x, body_y, body_z]);
    UnitQuaternion::from_rotation_matrix(&r)
}

/// The angle between the body z axis of `q` and the down axis (rad): the tilt.
pub fn tilt_of(q: &UnitQuaternion<f64>) -> f64 {
    math::acos((q * Vector3::z()).z.clamp(-1.0, 1.0))
}

/// The body-rate setpoint (rad/s, body FRD) that turns `q` towards `q_sp`, tilt first.
pub fn rate_setpoint(
    config: &AttitudeLoop,
    q: &UnitQuaternion<f64>,
    q_sp: &UnitQuaternion<f64>,
) -> Vector3<f64> {
    let [k_rp, k_yaw] = config.gain;
    let e_z = q * Vector3::z();
    let e_z_d = q_sp * Vector3::z();
    // Near a half turn of the thrust axis the shortest rotation is ill defined: then the whole
    // setpoint, as PX4 does.
    let q_red = match math::rotation_between(&e_z, &e_z_d) {
        Some(r) if r.i.abs() <= 1.0 - 1e-5 && r.j.abs() <= 1.0 - 1e-5 => r * q,
        _ => *q_sp,
    };
    let mut q_mix = (q_red.inverse() * q_sp).into_inner();
    if q_mix.w < 0.0 {
        q_mix = -q_mix;
    }
    let weight = if k_rp > 0.0 {
        (k_yaw / k_rp).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let half_yaw = math::acos(q_mix.w.clamp(-1.0, 1.0));
    let half_yaw_z = math::asin(q_mix.k.clamp(-1.0, 1.0));
    let yaw_part = Quaternion::new(
        math::cos(weight * half_yaw),
        0.0,
        0.0,
        math::sin(weight * half_yaw_z),
    );
    let q_cmd = q_red * UnitQuaternion::new_normalize(yaw_part);
    let q_e = (q.inverse() * q_cmd).into_inner();
    let sign = if q_e.w < 0.0 { -1.0 } else { 1.0 };
    let gain = Vector3::new(k_rp, k_rp, k_yaw);
    let mut rates = (q_e.imag() * (2.0 * sign)).component_mul(&gain);
    // q_e,z holds w times the yaw error: PX4 divides K_yaw by w so that K_yaw is the yaw loop's
    // gain on the yaw error itself; the same here.
    if weight > 1e-4 {
        rates.z /= weight;
    }
    rates.x = rates.x.clamp(-config.rate_max[0], config.rate_max[0]);
    rates.y = rates.y.clamp(-config.rate_max[0], config.rate_max[0]);
    rates.z = rates.z.clamp(-config.rate_max[1], config.rate_max[1]);
    rates
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // nalgebra's attitudes are the independent reference
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    const CONFIG: AttitudeLoop = AttitudeLoop {
        gain: [6.0, 3.0],
        rate_max: [3.0, 1.0],
    };

    #[test]
    fn the_setpoint_points_the_body_z_axis_against_the_force_with_the_nose_at_the_yaw() {
        let force = Vector3::new(10.0, -4.0, -50.0);
        for yaw in [0.0, 0.7, -2.5, 3.0] {
            let q = attitude_setpoint(&force, yaw);
            let z = q * Vector3::z();
            assert!((z + force.normalize()).norm() < 1e-12, "thrust axis");
            let (_, _, psi) = q.euler_angles();
            let d = (psi - yaw + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI)
                - std::f64::consts::PI;
            assert!(d.abs() < 1e-12, "yaw {yaw}: {psi}");
        }
        let hover = attitude_setpoint(&Vector3::new(0.0, 0.0, -57.0), 0.3);
        assert!(tilt_of(&hover) < 1e-12);
        assert!((hover.angle_to(&UnitQuaternion::from_euler_angles(0.0, 0.0, 0.3))) < 1e-12);
    }

    #[test]
    fn a_small_error_gives_the_gain_times_the_rotation_vector() {
        let q = UnitQuaternion::identity();
        for (axis, gain) in [
            (Vector3::x(), 6.0),
            (Vector3::y(), 6.0),
            (Vector3::z(), 3.0),
        ] {
            let q_sp = UnitQuaternion::from_scaled_axis(axis * 0.01);
            let w = rate_setpoint(&CONFIG, &q, &q_sp);
            let expected = axis * (gain * 0.01);
            assert!((w - expected).norm() < 1e-6 * gain, "{axis:?}: {w:?}");
        }
        assert_eq!(rate_setpoint(&CONFIG, &q, &q), Vector3::zeros());
    }

    #[test]
    fn tilt_is_served_before_yaw_and_rates_are_limited() {
        let q = UnitQuaternion::identity();
        // A tilt of 0.1 rad about x together with a quarter turn of yaw: the roll rate is what the
        // tilt alone asks, the yaw rate at its limit.
        let q_sp = UnitQuaternion::from_euler_angles(0.0, 0.0, FRAC_PI_2)
            * UnitQuaternion::from_euler_angles(0.1, 0.0, 0.0);
        let w = rate_setpoint(&CONFIG, &q, &q_sp);
        let tilt_only = rate_setpoint(
            &CONFIG,
            &q,
            &UnitQuaternion::from_euler_angles(0.1, 0.0, 0.0),
        );
        let horizontal = |v: Vector3<f64>| v.xy().norm();
        assert!((horizontal(w) - horizontal(tilt_only)).abs() < 0.05 * horizontal(tilt_only));
        assert_eq!(w.z, CONFIG.rate_max[1]);
        // A large tilt error: roll rate at its limit.
        let w = rate_setpoint(
            &CONFIG,
            &q,
            &UnitQuaternion::from_euler_angles(1.0, 0.0, 0.0),
        );
        assert_eq!(w.x, CONFIG.rate_max[0]);
    }

    #[test]
    fn q_and_minus_q_give_the_same_rates_the_short_way_round() {
        let q = UnitQuaternion::from_euler_angles(0.2, -0.1, 3.0);
        let q_sp = UnitQuaternion::from_euler_angles(0.0, 0.0, -3.0);
        let minus = UnitQuaternion::new_unchecked(-q.into_inner());
        let (a, b) = (
            rate_setpoint(&CONFIG, &q, &q_sp),
            rate_setpoint(&CONFIG, &minus, &q_sp),
        );
        assert!((a - b).norm() < 1e-12);
        // From yaw 3 to −3 rad the short way is +0.28 rad (through π): a positive yaw rate.
        assert!(a.z > 0.0, "{a:?}");
    }
}
