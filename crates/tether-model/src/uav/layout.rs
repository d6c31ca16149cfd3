//! The rotor layout of an X quadrotor and its thrust/torque map (docs/model.md §15.2).
//!
//! Numbering and spin directions follow PX4's "Quadrotor X" airframe geometry (the `quad_x`
//! mixer): body axes FRD (x forward, y right, z down), rotor 1 front right, 2 rear left,
//! 3 front left, 4 rear right; rotors 1 and 2 spin counter-clockwise seen from above, 3 and 4
//! clockwise. Each thrust T_i acts along −z at r_i; each rotor's reaction torque on the airframe
//! is opposite to its spin: s_i Q_i about +z (s = +1 for counter-clockwise), so speeding up the
//! counter-clockwise pair yaws the nose right (positive yaw in FRD).
//!
//! With T_i = k_T Ω_i² and Q_i = k_Q Ω_i², the wrench (T, M_x, M_y, M_z) = B (Ω_1², …, Ω_4²) with
//!
//! ```text
//! T   = Σ k_T Ω_i²
//! M_x = Σ −y_i k_T Ω_i²      (roll: the right rotors roll the UAV left)
//! M_y = Σ  x_i k_T Ω_i²      (pitch: the front rotors raise the nose)
//! M_z = Σ  s_i k_Q Ω_i²      (yaw: reaction torques)
//! ```
//!
//! and the mixer is B⁻¹.

use nalgebra::{Matrix4, Vector3, Vector4};

use crate::numerics::math;
use crate::params::ParamError;

/// Centre of mass to rotor axis of the paper's UAV (m): 0.33 m, a 660 mm motor-to-motor diagonal,
/// the frame class that carries 16-inch propellers with 5 cm between neighbouring discs
/// (√2 L − 2R = 0.467 − 0.405 m). The paper gives no frame size.
pub const PAPER_ARM_LENGTH: f64 = 0.33;

/// Spin directions s_i of PX4's quad X, +1 = counter-clockwise seen from above.
pub const PX4_QUAD_X_SPIN: [f64; 4] = [1.0, 1.0, -1.0, -1.0];

/// Azimuths of PX4's quad X rotors from the nose towards the right wing (rad): 1 front right,
/// 2 rear left, 3 front left, 4 rear right.
const PX4_QUAD_X_AZIMUTH_DEG: [f64; 4] = [45.0, -135.0, -45.0, 135.0];

/// Rotor positions (body axes, FRD, m) and spin directions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorLayout {
    /// r_i relative to the centre of mass.
    pub positions: [Vector3<f64>; 4],
    /// s_i, +1 = counter-clockwise seen from above.
    pub spin: [f64; 4],
}

impl RotorLayout {
    /// PX4's quad X with `arm_length` L > 0 and the rotor plane `rotor_height` above the centre of
    /// mass (m, positive up, so z_i = −height in FRD; it does not enter the thrust moments).
    pub fn quad_x(arm_length: f64, rotor_height: f64) -> Result<RotorLayout, ParamError> {
        if !(arm_length.is_finite() && arm_length > 0.0 && arm_length <= 10.0) {
            return Err(ParamError {
                name: "arm_length",
                value: arm_length,
                allowed: "> 0 and <= 10 m (centre of mass to rotor axis)".into(),
                fixes: Vec::new(),
            });
        }
        if !(rotor_height.is_finite() && rotor_height.abs() <= arm_length) {
            return Err(ParamError {
                name: "rotor_height",
                value: rotor_height,
                allowed: format!(">= -{arm_length} and <= {arm_length} m (|height| <= arm_length)"),
                fixes: Vec::new(),
            });
        }
        // Each rotor at (±L/√2, ±L/√2): the one magnitude with the signs of the azimuth's cosine
        // and sine, so that equal thrusts give exactly zero moment (the rigid body then keeps its
        // attitude to the bit, docs/model.md check C70).
        let a = arm_length * std::f64::consts::FRAC_1_SQRT_2;
        let positions = PX4_QUAD_X_AZIMUTH_DEG.map(|deg: f64| {
            let (s, c) = math::sin_cos(deg.to_radians());
            Vector3::new(a.copysign(c), a.copysign(s), -rotor_height)
        });
        Ok(RotorLayout {
            positions,
            spin: PX4_QUAD_X_SPIN,
        })
    }

    /// The force and moment about the centre of mass (body axes) of rotor thrusts T_i (N, along
    /// −z) and aerodynamic torques Q_i (N·m, against each rotor's spin).
    pub fn wrench(&self, thrusts: &[f64; 4], torques: &[f64; 4]) -> (Vector3<f64>, Vector3<f64>) {
        let mut force = Vector3::zeros();
        let mut moment = Vector3::zeros();
        for i in 0..4 {
            let f = Vector3::new(0.0, 0.0, -thrusts[i]);
            force += f;
            moment +=
                self.positions[i].cross(&f) + Vector3::new(0.0, 0.0, self.spin[i] * torques[i]);
        }
        (force, moment)
    }

    /// B: (Ω_1², …, Ω_4²) → (T, M_x, M_y, M_z) for T_i = k_T Ω_i², Q_i = k_Q Ω_i² (module docs).
    pub fn allocation_matrix(&self, k_thrust: f64, k_torque: f64) -> Matrix4<f64> {
        let mut b = Matrix4::zeros();
        for i in 0..4 {
            let r = self.positions[i];
            b.set_column(
                i,
                &Vector4::new(
                    k_thrust,
                    -r.y * k_thrust,
                    r.x * k_thrust,
                    self.spin[i] * k_torque,
                ),
            );
        }
        b
    }

    /// The mixer B⁻¹: (T, M_x, M_y, M_z) → (Ω_1², …, Ω_4²). Refuses coefficients that make B
    /// singular (k_T or k_Q not > 0).
    pub fn mixer(&self, k_thrust: f64, k_torque: f64) -> Result<Matrix4<f64>, ParamError> {
        for (name, value) in [
            ("lift_coefficient", k_thrust),
            ("yaw_torque_coefficient", k_torque),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(ParamError {
                    name,
                    value,
                    allowed: "> 0 (without it the rotors cannot make every wrench)".into(),
                    fixes: Vec::new(),
                });
            }
        }
        self.allocation_matrix(k_thrust, k_torque)
            .try_inverse()
            .ok_or_else(|| ParamError {
                name: "arm_length",
                value: self.positions[0].xy().norm(),
                allowed: "> 0 (the layout's allocation matrix is singular)".into(),
                fixes: Vec::new(),
            })
    }
}
