//! Checks of the rigid body, the layout and the inertia (docs/model.md Appendix A.12, C102–C104).
#![allow(clippy::disallowed_methods)] // nalgebra's attitudes are the independent reference

use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3, Vector4};

use super::inertia::{Inertia, QuadrotorMassModel};
use super::layout::{RotorLayout, PAPER_ARM_LENGTH};
use super::rigid_body::*;
use crate::numerics::math;
use crate::params::{OperatingPoint, Parameters};

/// One RK4 step of the rotational state under a constant body moment, renormalised after the step.
fn rk4(s: &RotationalState, inertia: &Inertia, moment: &Vector3<f64>, h: f64) -> RotationalState {
    let add = |a: &RotationalState, k: &RotationalState, f: f64| RotationalState {
        attitude: a.attitude + k.attitude * f,
        body_rates: a.body_rates + k.body_rates * f,
    };
    let k1 = rotational_derivative(s, inertia, moment);
    let k2 = rotational_derivative(&add(s, &k1, 0.5 * h), inertia, moment);
    let k3 = rotational_derivative(&add(s, &k2, 0.5 * h), inertia, moment);
    let k4 = rotational_derivative(&add(s, &k3, h), inertia, moment);
    let q = s.attitude
        + (k1.attitude + k2.attitude * 2.0 + k3.attitude * 2.0 + k4.attitude) * (h / 6.0);
    let w = s.body_rates
        + (k1.body_rates + k2.body_rates * 2.0 + k3.body_rates * 2.0 + k4.body_rates) * (h / 6.0);
    RotationalState {
        attitude: renormalise(&q),
        body_rates: w,
    }
}

fn paper_inertia() -> Inertia {
    QuadrotorMassModel::paper(&Parameters::default())
        .inertia()
        .unwrap()
}

#[test]
fn torque_free_asymmetric_body_conserves_momentum_and_energy_over_100_s() {
    // Distinct principal moments, principal axes turned away from the body axes (off-diagonal
    // terms), spinning about no principal axis.
    let rotation = Rotation3::from_euler_angles(0.3, -0.5, 1.1);
    let principal = Matrix3::from_diagonal(&Vector3::new(0.078, 0.095, 0.139));
    let inertia = Inertia::from_tensor(rotation * principal * rotation.transpose()).unwrap();
    let mut s = RotationalState {
        attitude: *UnitQuaternion::from_euler_angles(0.1, 0.2, -0.4).quaternion(),
        body_rates: Vector3::new(0.4, -0.3, 1.1),
    };
    let (l0, e0) = (
        angular_momentum(&s, &inertia),
        rotational_energy(&s, &inertia),
    );
    let h = 1e-3;
    let mut max_l: f64 = 0.0;
    let mut max_e: f64 = 0.0;
    for _ in 0..100_000 {
        s = rk4(&s, &inertia, &Vector3::zeros(), h);
        max_l = max_l.max((angular_momentum(&s, &inertia) - l0).norm() / l0.norm());
        max_e = max_e.max((rotational_energy(&s, &inertia) - e0).abs() / e0);
    }
    assert!(max_l < 1e-9, "angular momentum drift {max_l:e}");
    assert!(max_e < 1e-9, "energy drift {max_e:e}");
    // The body did move: the rates are not their start values (no frozen integration).
    assert!((s.body_rates - Vector3::new(0.4, -0.3, 1.1)).norm() > 0.1);
}

#[test]
fn quaternion_kinematics_turn_at_the_body_rate() {
    // A constant rate about body z for 1 s turns the attitude by exactly that angle.
    let inertia = Inertia::principal(0.1, 0.1, 0.1).unwrap(); // a sphere: ω stays constant
    let mut s = RotationalState {
        attitude: Quaternion::identity(),
        body_rates: Vector3::new(0.0, 0.0, 0.7),
    };
    for _ in 0..1000 {
        s = rk4(&s, &inertia, &Vector3::zeros(), 1e-3);
    }
    let (roll, pitch, yaw) = roll_pitch_yaw(&s.attitude);
    assert!(roll.abs() < 1e-14 && pitch.abs() < 1e-14);
    assert!((yaw - 0.7).abs() < 1e-12, "{yaw}");
}

/// Rotor thrusts and torques from rotor speeds with the paper's k1 and a yaw coefficient.
fn rotor_loads(omegas: [f64; 4], k_t: f64, k_q: f64) -> ([f64; 4], [f64; 4]) {
    (omegas.map(|w| k_t * w * w), omegas.map(|w| k_q * w * w))
}

/// A yaw-torque coefficient of the paper's propeller class (N·m·s²): k_Q/k_T ≈ 0.016 m.
const K_Q: f64 = 1.0e-6;

#[test]
fn front_rear_thrust_difference_gives_pitch_acceleration_m_over_iyy() {
    let layout = RotorLayout::quad_x(PAPER_ARM_LENGTH, 0.05).unwrap();
    let inertia = paper_inertia();
    let k_t = Parameters::default().lift_coefficient;
    let w = OperatingPoint::default().rotor_speeds[0];
    let dw = 10.0;
    // Front rotors 1 (front right) and 3 (front left) faster.
    let (t, q) = rotor_loads([w + dw, w, w + dw, w], k_t, K_Q);
    let (_, moment) = layout.wrench(&t, &q);
    let omega_dot = body_rate_derivative(&inertia, &Vector3::zeros(), &moment);
    let arm = PAPER_ARM_LENGTH / 2f64.sqrt();
    let expected_moment = arm * (t[0] + t[2] - t[1] - t[3]);
    let iyy = QuadrotorMassModel::paper(&Parameters::default()).principal_moments()[1];
    assert!((omega_dot.y - expected_moment / iyy).abs() < 1e-12 * omega_dot.y.abs());
    assert!(omega_dot.y > 0.0, "front thrust raises the nose");
    assert!(omega_dot.x.abs() < 1e-12 * omega_dot.y);
    // The two CCW/CW pairs each got one faster rotor: their torques cancel.
    assert!(omega_dot.z.abs() < 1e-12 * omega_dot.y);
}

#[test]
fn yaw_step_gives_the_yaw_acceleration_of_the_reaction_torques() {
    let layout = RotorLayout::quad_x(PAPER_ARM_LENGTH, 0.0).unwrap();
    let inertia = paper_inertia();
    let k_t = Parameters::default().lift_coefficient;
    let w = OperatingPoint::default().rotor_speeds[0];
    let dw = 15.0;
    // The counter-clockwise pair (1, 2) faster, the clockwise pair (3, 4) slower.
    let omegas = [w + dw, w + dw, w - dw, w - dw];
    let (t, q) = rotor_loads(omegas, k_t, K_Q);
    let (force, moment) = layout.wrench(&t, &q);
    let omega_dot = body_rate_derivative(&inertia, &Vector3::zeros(), &moment);
    let izz = QuadrotorMassModel::paper(&Parameters::default()).principal_moments()[2];
    let expected = K_Q
        * (math::powi(omegas[0], 2) + math::powi(omegas[1], 2)
            - math::powi(omegas[2], 2)
            - math::powi(omegas[3], 2))
        / izz;
    assert!(
        (omega_dot.z - expected).abs() < 1e-12 * expected,
        "{} vs {expected}",
        omega_dot.z
    );
    assert!(
        omega_dot.z > 0.0,
        "CCW rotors faster yaw the nose right (FRD)"
    );
    assert!(omega_dot.x.abs() < 1e-9 && omega_dot.y.abs() < 1e-9);
    assert!((force.z + t.iter().sum::<f64>()).abs() < 1e-12);
}

#[test]
fn px4_numbering_positions_and_roll_sign() {
    let l = RotorLayout::quad_x(0.33, 0.0).unwrap();
    let p = l.positions;
    assert!(p[0].x > 0.0 && p[0].y > 0.0, "1 front right");
    assert!(p[1].x < 0.0 && p[1].y < 0.0, "2 rear left");
    assert!(p[2].x > 0.0 && p[2].y < 0.0, "3 front left");
    assert!(p[3].x < 0.0 && p[3].y > 0.0, "4 rear right");
    for r in p {
        assert!((r.norm() - 0.33).abs() < 1e-15);
    }
    // The right rotors (1, 4) faster roll the UAV left: negative roll in FRD.
    let (_, m) = l.wrench(&[2.0, 1.0, 1.0, 2.0], &[0.0; 4]);
    assert!(m.x < 0.0 && m.y.abs() < 1e-15);
}

#[test]
fn mixer_inverts_the_allocation_to_1e_12() {
    let layout = RotorLayout::quad_x(PAPER_ARM_LENGTH, 0.05).unwrap();
    let k_t = Parameters::default().lift_coefficient;
    let b = layout.allocation_matrix(k_t, K_Q);
    let mixer = layout.mixer(k_t, K_Q).unwrap();
    let identity = b * mixer;
    assert!(
        (identity - nalgebra::Matrix4::identity()).amax() < 1e-12,
        "{identity}"
    );
    // A wrench → Ω² → the forward map (the wrench of the layout's own per-rotor sums) → the wrench.
    let wanted = Vector4::new(60.0, 0.3, -0.5, 0.05);
    let omega2 = mixer * wanted;
    let (t, q) = (
        [0, 1, 2, 3].map(|i| k_t * omega2[i]),
        [0, 1, 2, 3].map(|i| K_Q * omega2[i]),
    );
    let (force, moment) = layout.wrench(&t, &q);
    let got = Vector4::new(-force.z, moment.x, moment.y, moment.z);
    for k in 0..4 {
        assert!(
            (got[k] - wanted[k]).abs() < 1e-12 * wanted.amax(),
            "{got} vs {wanted}"
        );
    }
    // Hover: equal speeds, k_T Ω² = T/4.
    let hover = mixer * Vector4::new(4.0 * k_t * 482.0 * 482.0, 0.0, 0.0, 0.0);
    for k in 0..4 {
        assert!((hover[k] - 482.0 * 482.0).abs() < 1e-9 * 482.0 * 482.0);
    }
}

#[test]
fn paper_inertia_is_derived_from_its_parts() {
    let p = Parameters::default();
    let model = QuadrotorMassModel::paper(&p);
    assert!((model.total_mass() - p.uav_mass).abs() < 1e-12);
    let [ixx, iyy, izz] = model.principal_moments();
    assert!(
        (ixx - 0.0780).abs() < 5e-5 && (iyy - ixx).abs() < 1e-15,
        "{ixx} {iyy}"
    );
    assert!((izz - 0.13875).abs() < 5e-6, "{izz}");
    // Independent: the same bodies as point masses on fine grids (midpoint rule).
    let n = 40;
    let [a, b, h] = model.body_size;
    let cell = model.body_mass / (n * n * n) as f64;
    let mut numeric = Vector3::zeros();
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                let c = |m: usize, size: f64| (m as f64 + 0.5) / n as f64 * size - size / 2.0;
                let (x, y, z) = (c(i, a), c(j, b), c(k, h));
                numeric += Vector3::new(y * y + z * z, x * x + z * z, x * x + y * y) * cell;
            }
        }
    }
    let layout = RotorLayout::quad_x(model.arm_length, 0.0).unwrap();
    let segments = 2000;
    for r in layout.positions {
        numeric += Vector3::new(r.y * r.y, r.x * r.x, r.x * r.x + r.y * r.y) * model.motor_mass;
        for s in 0..segments {
            let point = r * ((s as f64 + 0.5) / segments as f64);
            let dm = model.arm_mass / segments as f64;
            numeric += Vector3::new(
                math::powi(point.y, 2),
                math::powi(point.x, 2),
                math::powi(point.x, 2) + math::powi(point.y, 2),
            ) * dm;
        }
    }
    for (k, analytic) in [ixx, iyy, izz].into_iter().enumerate() {
        assert!(
            (numeric[k] - analytic).abs() < 1e-3 * analytic,
            "{k}: {} vs {analytic}",
            numeric[k]
        );
    }
}

#[test]
fn bad_inertia_and_layout_are_refused_with_name_value_and_range() {
    let e = Inertia::principal(0.08, -0.01, 0.14).unwrap_err();
    assert_eq!((e.name, e.value), ("inertia_yy", -0.01));
    assert!(e.allowed.contains("> 0"));
    let e = Inertia::principal(0.01, 0.01, 0.14).unwrap_err();
    assert_eq!(e.name, "inertia_zz");
    assert!(e.allowed.contains("sum of the other two"), "{e}");
    let not_definite = Matrix3::new(0.1, 0.2, 0.0, 0.2, 0.1, 0.0, 0.0, 0.0, 0.1);
    let e = Inertia::from_tensor(not_definite).unwrap_err();
    assert_eq!(e.name, "inertia_tensor");
    assert!(
        e.value < 0.0 && e.to_string().contains("positive-definite"),
        "{e}"
    );
    let asymmetric = Matrix3::new(0.1, 0.01, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.1);
    assert!(Inertia::from_tensor(asymmetric).is_err());
    let e = RotorLayout::quad_x(0.0, 0.0).unwrap_err();
    assert_eq!(e.name, "arm_length");
    let e = RotorLayout::quad_x(0.33, 0.0)
        .unwrap()
        .mixer(6e-5, 0.0)
        .unwrap_err();
    assert_eq!(e.name, "yaw_torque_coefficient");
}

#[test]
fn attitude_from_outside_must_be_unit_length() {
    let q = Quaternion::new(1.0, 1e-7, 0.0, 0.0);
    assert!(checked_attitude(&q, "attitude").is_ok());
    let e = checked_attitude(&Quaternion::new(1.0, 0.01, 0.0, 0.0), "attitude").unwrap_err();
    assert_eq!(e.name, "attitude");
    assert!(e.allowed.contains("unit quaternion"));
    assert!(checked_attitude(&Quaternion::new(f64::NAN, 0.0, 0.0, 0.0), "attitude").is_err());
}
