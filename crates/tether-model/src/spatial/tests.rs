//! Checks of the rigid-body UAV on the 3-D lumped tether (docs/model.md Appendix A.12).

use super::cable::cable_drag_per_length_3d;
use super::frames::trim_attitude;
use super::SpatialSystem;
use crate::loads::{cable_drag_per_length, rotor_lift_in};
use crate::numerics::math;
use crate::params::{IntegratorKind, OperatingPoint, Parameters, UavDynamics};
use crate::rotor::set::RotorFlow;
use crate::rotor::RotorSet;
use crate::system::{Outputs, TetherSystem};
use crate::{build_simulation, InputSignal, Inputs};

fn rigid(p: Parameters) -> Parameters {
    Parameters {
        uav_dynamics: UavDynamics::RigidBody,
        ..p
    }
}

fn rk4() -> Parameters {
    Parameters {
        integrator: IntegratorKind::Rk4,
        ..Parameters::default()
    }
}

fn inputs(op: &OperatingPoint) -> Inputs {
    Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        wind_direction: op.wind_direction,
        ..Default::default()
    }
}

/// The outputs every `step` s up to `end` s.
fn run(p: &Parameters, op: &OperatingPoint, end: f64, step: f64) -> Vec<Outputs> {
    let mut sim = build_simulation(p, op, 0.0).unwrap();
    let u = InputSignal::constant(inputs(op));
    let steps = (end / step).round() as usize;
    (1..=steps)
        .map(|k| {
            sim.advance(k as f64 * step, &u).unwrap();
            sim.outputs(&u)
        })
        .collect()
}

fn relative(a: f64, b: f64, scale: f64) -> f64 {
    (a - b).abs() / scale
}

/// C108: the 3-D Morison drag is the planar one to the bit when the third components are 0, and
/// it is invariant under a turn about the vertical.
#[test]
fn c108_drag_in_3d_is_the_planar_drag_and_turns_with_the_cable() {
    let p = Parameters {
        cable_tangential_drag_coefficient: 0.3,
        ..Parameters::default()
    };
    let (t, w) = ([0.6, 0.8], [5.0, -1.25]);
    let planar = cable_drag_per_length(&p, t, w);
    let spatial = cable_drag_per_length_3d(&p, [t[0], t[1], 0.0], [w[0], w[1], 0.0]);
    assert_eq!(planar[0].to_bits(), spatial[0].to_bits());
    assert_eq!(planar[1].to_bits(), spatial[1].to_bits());
    assert_eq!(spatial[2], 0.0);
    let (s, c) = math::sin_cos(0.7f64);
    let turn = |v: [f64; 2]| [v[0] * c, v[1], v[0] * s];
    let turned = cable_drag_per_length_3d(&p, turn(t), turn(w));
    let expect = turn(planar);
    for k in 0..3 {
        assert!(
            (turned[k] - expect[k]).abs() < 1e-14,
            "{turned:?} vs {expect:?}"
        );
    }
}

/// C107: eq (16) per rotor through the rotor interface in the trim attitude and a planar wind is
/// the planar lift of that rotor, [`rotor_lift_in`].
#[test]
fn c107_rotor_set_in_the_trim_attitude_is_the_planar_lift() {
    let p = Parameters::default();
    let rotors = RotorSet::new(&p).expect("valid rotors");
    let q = trim_attitude(p.pitch_angle, 0.0);
    let axis = super::frames::body_to_world(&q, &nalgebra::Vector3::new(0.0, 0.0, -1.0));
    for (wind, omega) in [
        ([5.0, 0.0], 482.0),
        ([11.0, 1.5], 555.0),
        ([-3.0, -2.0], 300.0),
    ] {
        let flow = RotorFlow {
            wind_world: [wind[0], wind[1], 0.0],
            thrust_axis_world: axis,
            air_body: [0.0; 3],
        };
        let t = rotors.loads(0, omega, &flow).thrust;
        let planar = rotor_lift_in(&p, wind, omega);
        assert!(relative(t, planar, planar) < 1e-14, "{t} vs {planar}");
        // the same wind turned about the vertical with the UAV yawed into it
        let q = trim_attitude(p.pitch_angle, 1.1);
        let (s, c) = math::sin_cos(1.1f64);
        let flow = RotorFlow {
            wind_world: [wind[0] * c, wind[1], wind[0] * s],
            thrust_axis_world: super::frames::body_to_world(
                &q,
                &nalgebra::Vector3::new(0.0, 0.0, -1.0),
            ),
            air_body: [0.0; 3],
        };
        let turned = rotors.loads(0, omega, &flow).thrust;
        assert!(relative(turned, planar, planar) < 1e-14);
    }
}

/// C100: with the tether at the centre of mass, equal rotors and the wind along x, no moment acts:
/// the rigid body keeps the trim attitude and moves as the point mass, base case with the gust,
/// RK4 at the same step, 20 s.
#[test]
fn c100_the_two_modes_agree_when_no_moment_acts() {
    let op = OperatingPoint::default();
    let planar = run(&rk4(), &op, 20.0, 0.5);
    let spatial = run(&rigid(rk4()), &op, 20.0, 0.5);
    let (mut position, mut tension, mut attitude) = (0.0f64, 0.0f64, 0.0f64);
    let trim = trim_attitude(Parameters::default().pitch_angle, 0.0);
    for (a, b) in planar.iter().zip(&spatial) {
        let scale = math::hypot(a.uav_x, a.uav_y);
        position = position
            .max(relative(a.uav_x, b.uav_x, scale))
            .max(relative(a.uav_y, b.uav_y, scale))
            .max(b.uav_z.abs() / scale);
        tension = tension
            .max(relative(a.top_tension, b.top_tension, a.top_tension))
            .max(relative(
                a.bottom_tension,
                b.bottom_tension,
                a.bottom_tension,
            ));
        attitude = attitude
            .max((b.uav_qw - trim.w).abs())
            .max((b.uav_qy - trim.j).abs())
            .max(b.uav_qx.abs())
            .max(b.uav_qz.abs())
            .max(b.uav_pitch_rate.abs());
        // the planar model's vehicle outputs are the same
        assert!((a.uav_qy - b.uav_qy).abs() < 1e-12);
        for i in 0..4 {
            assert!(relative(a.rotor_thrust[i], b.rotor_thrust[i], a.rotor_thrust[i]) < 1e-9);
        }
    }
    eprintln!("C100: position {position:e}, tension {tension:e}, attitude {attitude:e}");
    assert!(position < 1e-9, "{position}");
    assert!(tension < 1e-9, "{tension}");
    assert!(attitude < 1e-12, "{attitude}");
}

/// C101: the same case with the wind from 30°: the same tensions, the positions turned by 30°.
#[test]
fn c101_a_wind_from_30_degrees_turns_the_solution() {
    let op = OperatingPoint::default();
    let turned_op = OperatingPoint {
        wind_direction: 30f64.to_radians(),
        ..op
    };
    let p = rigid(rk4());
    let along = run(&p, &op, 20.0, 0.5);
    let turned = run(&p, &turned_op, 20.0, 0.5);
    let (s, c) = math::sin_cos(turned_op.wind_direction);
    let (mut position, mut tension) = (0.0f64, 0.0f64);
    for (a, b) in along.iter().zip(&turned) {
        let scale = math::hypot(a.uav_x, a.uav_y);
        position = position
            .max(relative(a.uav_x * c, b.uav_x, scale))
            .max(relative(a.uav_y, b.uav_y, scale))
            .max(relative(a.uav_x * s, b.uav_z, scale));
        tension = tension
            .max(relative(a.top_tension, b.top_tension, a.top_tension))
            .max(relative(
                a.bottom_tension,
                b.bottom_tension,
                a.bottom_tension,
            ));
        assert!((b.uav_yaw - turned_op.wind_direction).abs() < 1e-9);
        assert!(relative(a.wind_x * c, b.wind_x, a.wind_x) < 1e-12);
        assert!(relative(a.wind_x * s, b.wind_z, a.wind_x) < 1e-12);
    }
    eprintln!("C101: position {position:e}, tension {tension:e}");
    assert!(position < 1e-9, "{position}");
    assert!(tension < 1e-9, "{tension}");
}

/// The static state, the system, its body angular acceleration ω̇ (from Euler's equations and,
/// independently, from q̈ = ½ q ⊗ (0, ω̇) of the derivative at ω = 0) and the outputs, at rotor
/// speeds `omega`.
fn first_derivative(p: &Parameters, omega: [f64; 4]) -> (SpatialSystem, Vec<f64>, Outputs) {
    let op = OperatingPoint::default();
    let mut system = SpatialSystem::new(p, &op).unwrap();
    let mut x = vec![0.0; system.state_len()];
    system.initial_state(&mut x);
    let u = Inputs {
        rotor_speeds: omega,
        ..inputs(&op)
    };
    let mut dx = vec![0.0; x.len()];
    system.derivative(0.0, &x, &u, &mut dx);
    let lay = system.layout;
    let (q, q_ddot) = (
        super::layout::quaternion(&x, lay.attitude()),
        super::layout::quaternion(&dx, lay.attitude_rate()),
    );
    let from_kinematics = (q.conjugate() * q_ddot).imag() * 2.0;
    let euler = system.evaluate(0.0, &x, &u, true).angular_acceleration;
    assert!((from_kinematics - euler).norm() <= 1e-12 * euler.norm().max(1e-300));
    let out = system.outputs(0.0, &x, &u);
    (system, euler.as_slice().to_vec(), out)
}

/// C102: a front–rear thrust difference (rotors 1 and 3 front, 2 and 4 rear) gives the pitch
/// acceleration M/I_yy at the first step, M = (L/√2)(T1 + T3 − T2 − T4), and no roll or yaw.
#[test]
fn c102_front_rear_thrust_difference_gives_m_over_iyy() {
    let p = rigid(Parameters::default());
    let (_, dx, out) = first_derivative(&p, [492.0, 482.0, 492.0, 482.0]);
    let b = 0;
    let t = out.rotor_thrust;
    let moment = p.arm_length / 2f64.sqrt() * (t[0] + t[2] - t[1] - t[3]);
    let expect = moment / p.inertia_yy;
    assert!(expect > 1.0, "{expect}");
    assert!(
        relative(dx[b + 1], expect, expect) < 1e-12,
        "{} vs {expect}",
        dx[b + 1]
    );
    assert!(dx[b].abs() < 1e-12 * expect && dx[b + 2].abs() < 1e-12 * expect);
}

/// C103: the counter-clockwise pair (1, 2) faster, the clockwise pair (3, 4) slower: the yaw
/// acceleration of the reaction torques, k_Q Σ s_i Ω_i² / I_zz, and no roll or pitch.
#[test]
fn c103_yaw_step_gives_the_reaction_torques_yaw_acceleration() {
    let p = rigid(Parameters::default());
    let omega = [497.0, 497.0, 467.0, 467.0];
    let (_, dx, out) = first_derivative(&p, omega);
    let b = 0;
    let spin = [1.0, 1.0, -1.0, -1.0];
    let expect: f64 = (0..4)
        .map(|i| spin[i] * p.yaw_torque_coefficient * omega[i] * omega[i])
        .sum::<f64>()
        / p.inertia_zz;
    assert!(expect > 0.1, "{expect}");
    assert!(
        relative(dx[b + 2], expect, expect) < 1e-12,
        "{} vs {expect}",
        dx[b + 2]
    );
    assert!(dx[b].abs() < 1e-12 * expect && dx[b + 1].abs() < 1e-12 * expect);
    for (torque, w) in out.rotor_torque.iter().zip(omega) {
        let q = p.yaw_torque_coefficient * w * w;
        assert!(relative(*torque, q, q) < 1e-15);
    }
}

/// C105: the tether attached 0.1 m below the centre of mass: the tension, leaning downwind and
/// down, pulls the attachment point back, so its moment pitches the nose down (negative pitch
/// acceleration about body y) from t = 0, and the open-loop UAV pitches under the gust.
#[test]
fn c105_an_attachment_offset_below_the_centre_of_mass_pitches_the_uav() {
    let p = rigid(Parameters {
        tether_attachment_offset_z: 0.1,
        ..rk4()
    });
    let (system, dx, _) = first_derivative(&p, [482.0; 4]);
    let b = 0;
    // d × Rᵀ F with d = (0, 0, d_z) and F, the top segment's tension, in body axes:
    // M_y = d_z F_x,body.
    let q = trim_attitude(p.pitch_angle, 0.0);
    let f = super::frames::world_to_body(&q, system.inner.cable.top_tension());
    let expect = 0.1 * f.x / p.inertia_yy;
    assert!(expect < 0.0, "{expect}");
    assert!(
        relative(dx[b + 1], expect, expect.abs()) < 1e-9,
        "{} vs {expect}",
        dx[b + 1]
    );
    // Open loop the moment tips the UAV over within seconds (it reaches the ground at 3.7 s):
    // the first second, where the pitch runs away from the trim nose down.
    let op = OperatingPoint::default();
    let history = run(&p, &op, 1.0, 0.05);
    let trim = -p.pitch_angle;
    let deviation: Vec<f64> = history.iter().map(|o| o.uav_pitch - trim).collect();
    eprintln!(
        "C105: pitch minus trim after 0.25 s {:.4} rad, 0.5 s {:.4} rad, 1 s {:.4} rad",
        deviation[4], deviation[9], deviation[19]
    );
    assert!(deviation[4] < -1e-3, "{deviation:?}");
    assert!(
        deviation.windows(2).take(9).all(|w| w[1] < w[0]),
        "{deviation:?}"
    );
}

/// The defaults of the rigid body are the groundwork's: the arm length of uav/layout.rs and the
/// inertia of `QuadrotorMassModel::paper` (to the rounding docs/model.md §15.3 prints).
#[test]
fn rigid_body_defaults_are_the_derived_ones() {
    let p = Parameters::default();
    assert_eq!(p.arm_length, crate::uav::PAPER_ARM_LENGTH);
    let [ixx, iyy, izz] = crate::uav::QuadrotorMassModel::paper(&p).principal_moments();
    for (a, b) in [
        (p.inertia_xx, ixx),
        (p.inertia_yy, iyy),
        (p.inertia_zz, izz),
    ] {
        assert!(relative(a, b, b) < 1e-4, "{a} vs {b}");
    }
}

/// C109: the rigid body feels the lateral turbulence (docs/model.md §14.8): with 15 % turbulence
/// and the wind along x, the wind at the UAV has a z component and the UAV leaves the x–y plane;
/// the along-wind and vertical components are the planar field's (C93), so with the turbulence
/// off the UAV stays in the plane to the bit.
#[test]
fn c109_the_rigid_body_feels_the_lateral_turbulence() {
    let op = OperatingPoint::default();
    let calm = run(&rigid(rk4()), &op, 4.0, 0.5);
    assert!(calm.iter().all(|o| o.uav_z == 0.0 && o.wind_z == 0.0));
    let turbulent = Parameters {
        turbulence_intensity: 0.15,
        gust_amplitude: 0.0,
        ..rigid(rk4())
    };
    let out = run(&turbulent, &op, 4.0, 0.5);
    let wind_z = out.iter().fold(0.0f64, |m, o| m.max(o.wind_z.abs()));
    let uav_z = out.iter().fold(0.0f64, |m, o| m.max(o.uav_z.abs()));
    eprintln!("C109: largest |wind_z| {wind_z:.3} m/s, |uav_z| {uav_z:.4} m in 4 s");
    assert!(wind_z > 0.05, "lateral wind at the UAV: {wind_z}");
    assert!(uav_z > 1e-3, "the UAV leaves the plane: {uav_z}");
}

/// C118: lagging motors on the rigid body (docs/model.md §16.5): with `motor_time_constant` τ =
/// 50 ms the rotor speeds are states (8 more values: the rotor angles and their rates), a step of
/// the command from the static 482 rad/s to 500 rad/s gives Ω(t) = 500 + (482 − 500) e^{−t/τ} at
/// `rotor_speed_actual_i` (RK4 at 0.5 ms: to 1e-6 rad/s), the thrust follows the actual speed, not
/// the command, and τ = 0 keeps the instantaneous state layout.
#[test]
fn c118_lagging_motors_follow_the_command_exponentially() {
    let instantaneous = rigid(rk4());
    let lagging = Parameters {
        motor_time_constant: 0.05,
        solver_step: 0.0005,
        ..rigid(rk4())
    };
    let op = OperatingPoint::default();
    let n0 = build_simulation(&instantaneous, &op, 0.0)
        .unwrap()
        .state()
        .len();
    let mut sim = build_simulation(&lagging, &op, 0.0).unwrap();
    assert_eq!(sim.state().len(), n0 + 8);
    let command = Inputs {
        rotor_speeds: [500.0; 4],
        ..inputs(&op)
    };
    let u = InputSignal::constant(command);
    let first = sim.outputs(&u);
    assert_eq!(
        first.rotor_speed_actual, [482.0; 4],
        "at rest the motors turn at 482"
    );
    for t in [0.01, 0.05, 0.1, 0.2] {
        sim.advance(t, &u).unwrap();
        let out = sim.outputs(&u);
        let expect = 500.0 + (482.0 - 500.0) * math::exp(-t / 0.05f64);
        for w in out.rotor_speed_actual {
            assert!((w - expect).abs() < 1e-6, "t = {t}: {w} vs {expect}");
        }
    }
    // the thrust of the actual speed (eq (16) at 500 rad/s would be larger than at Ω(0.01))
    let mut early = build_simulation(&lagging, &op, 0.0).unwrap();
    early.advance(0.01, &u).unwrap();
    let lagged = early.outputs(&u).rotor_thrust[0];
    let mut at_once = build_simulation(&instantaneous, &op, 0.0).unwrap();
    at_once.advance(0.01, &u).unwrap();
    assert!(
        lagged < at_once.outputs(&u).rotor_thrust[0],
        "the lag delays the thrust"
    );
}
