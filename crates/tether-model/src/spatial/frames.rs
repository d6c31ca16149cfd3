//! The frames of docs/vehicle-interface.md: world (x, y up, z = x × y), navigation NED
//! (x_n = x, y_n = z, z_n = −y) and body FRD, with the attitude q mapping body to navigation axes.

use crate::numerics::math;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// World → navigation axes: (x, y, z) ↦ (x, z, −y).
#[inline]
pub(crate) fn world_to_nav(w: [f64; 3]) -> Vector3<f64> {
    Vector3::new(w[0], w[2], -w[1])
}

/// Navigation → world axes: (x_n, y_n, z_n) ↦ (x_n, −z_n, y_n).
#[inline]
pub(crate) fn nav_to_world(n: &Vector3<f64>) -> [f64; 3] {
    [n.x, -n.z, n.y]
}

/// The attitude of the state's quaternion values (w, x, y, z), normalised for the rotation (the
/// state's own |q| is kept by the kinematics and projected after each step).
#[inline]
pub(crate) fn attitude(q: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::new_normalize(Quaternion::new(q[0], q[1], q[2], q[3]))
}

/// A body-axes vector in world axes.
#[inline]
pub(crate) fn body_to_world(q: &UnitQuaternion<f64>, b: &Vector3<f64>) -> [f64; 3] {
    nav_to_world(&(q * b))
}

/// A world-axes vector in body axes.
#[inline]
pub(crate) fn world_to_body(q: &UnitQuaternion<f64>, w: [f64; 3]) -> Vector3<f64> {
    q.inverse_transform_vector(&world_to_nav(w))
}

/// The trim attitude of docs/vehicle-interface.md: roll 0, pitch −φ, yaw ψ_w.
pub(crate) fn trim_attitude(pitch_angle: f64, wind_direction: f64) -> UnitQuaternion<f64> {
    math::from_euler_angles(0.0, -pitch_angle, wind_direction)
}
