//! The frames of docs/vehicle-interface.md ("Frames") as the law uses them: every loop works in
//! the navigation frame NED, so that the attitude, the body rates and the mixer read as in every
//! flight stack; positions and velocities arrive in the world frame and are relabelled here.
//!
//! World (x, y up, z = x × y) → NED: x_n = x, y_n = z, z_n = −y. The map is a proper rotation
//! (det = +1: (x, z, −y) is right-handed), so cross products and quaternions carry over unchanged.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use tether_model::numerics::math;

/// A world-frame vector in NED axes.
pub fn world_to_ned(v: [f64; 3]) -> Vector3<f64> {
    Vector3::new(v[0], v[2], -v[1])
}

/// A NED vector in world axes (the inverse of [`world_to_ned`]).
pub fn ned_to_world(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, -v.z, v.y]
}

/// The largest ||q| − 1| the controller accepts in an attitude input: 1e-3. The rigid body puts out
/// |q| = 1 to 1e-6 (tether_model's `UNIT_TOLERANCE`), and a master that interpolates or
/// extrapolates the four components linearly over a communication step h at body rate ω leaves
/// about (ω h)²/8: 1.25e-5 at h = 0.01 s and 1 rad/s, 1e-3 only at h = 0.1 s and 0.9 rad/s. A
/// larger deviation means the components are not one attitude (an input not connected, or
/// connected to something else), which the controller must not fly on.
pub const QUATERNION_NORM_TOLERANCE: f64 = 1e-3;

/// The attitude input (q_w, q_x, q_y, q_z), body FRD → NED, normalised; `Err` with the norm when
/// it is not finite or ||q| − 1| > [`QUATERNION_NORM_TOLERANCE`].
pub fn checked_attitude(q: [f64; 4]) -> Result<UnitQuaternion<f64>, f64> {
    let q = Quaternion::new(q[0], q[1], q[2], q[3]);
    let norm = q.norm();
    if norm.is_finite() && (norm - 1.0).abs() <= QUATERNION_NORM_TOLERANCE {
        Ok(UnitQuaternion::new_normalize(q))
    } else {
        Err(norm)
    }
}

/// The yaw ψ (rad) of an attitude, the Z-Y-X angle about the down axis (from +x towards +z of the
/// world), in (−π, π].
pub fn yaw_of(q: &UnitQuaternion<f64>) -> f64 {
    math::euler_angles(q).2
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // nalgebra's attitudes are the independent reference
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn the_relabelling_is_a_proper_rotation_and_round_trips() {
        let (a, b) = ([1.0, 2.0, 3.0], [-0.5, 0.25, 4.0]);
        let (an, bn) = (world_to_ned(a), world_to_ned(b));
        let cross_world = Vector3::from(a).cross(&Vector3::from(b));
        let cross_ned = an.cross(&bn);
        // A proper rotation maps a × b to (R a) × (R b).
        assert!((world_to_ned(cross_world.into()) - cross_ned).norm() < 1e-15);
        assert_eq!(ned_to_world(&an), a);
        // Up (world +y) is NED −z.
        assert_eq!(world_to_ned([0.0, 1.0, 0.0]), Vector3::new(0.0, 0.0, -1.0));
    }

    #[test]
    fn yaw_turns_the_nose_from_world_x_towards_world_z() {
        let q = UnitQuaternion::from_euler_angles(0.0, 0.0, FRAC_PI_2);
        let nose = ned_to_world(&(q * Vector3::x()));
        assert!((nose[0]).abs() < 1e-15 && (nose[2] - 1.0).abs() < 1e-15);
        assert!((yaw_of(&q) - FRAC_PI_2).abs() < 1e-15);
    }

    #[test]
    fn attitudes_off_the_unit_sphere_are_refused_with_their_norm() {
        assert!(checked_attitude([1.0, 0.0, 0.0, 0.0]).is_ok());
        let near = checked_attitude([1.0 + 0.9e-3, 0.0, 0.0, 0.0]).unwrap();
        assert!(
            (near.quaternion().norm() - 1.0).abs() < 1e-15,
            "renormalised"
        );
        assert_eq!(checked_attitude([1.002, 0.0, 0.0, 0.0]), Err(1.002));
        assert_eq!(checked_attitude([0.0; 4]), Err(0.0));
        assert!(checked_attitude([f64::NAN, 0.0, 0.0, 0.0]).is_err());
    }
}
