//! The checks of the rotor interface, the calibration of the defaults and the blade-element
//! rotor's sign, size and limits through it (docs/model.md §16, Appendix A.10: C110–C113, C117).

use super::bemt::blade_element_thrust;
use super::calibration::static_state_pitch;
use super::inflow::WorkingState;
use super::*;
use crate::loads::{rotor_lift_in, uav_loads_in};
use crate::numerics::math;
use crate::params::{OperatingPoint, Parameters, RotorModel, DEFAULT_BLADE_PITCH};

fn model_2() -> Parameters {
    Parameters {
        rotor_model: RotorModel::BladeElement,
        ..Parameters::default()
    }
}

/// The flow of the point mass at rest at the trim attitude in the wind (V, W) (docs/model.md
/// §16.6), typed out here: body x = (cos φ, −sin φ), body z = −(sin φ, cos φ).
fn trim_flow(p: &Parameters, v: f64, w: f64) -> RotorFlow {
    let (s, c) = math::sin_cos(p.pitch_angle);
    RotorFlow {
        wind_world: [v, w, 0.0],
        thrust_axis_world: [s, c, 0.0],
        air_body: [v * c - w * s, 0.0, -v * s - w * c],
    }
}

fn level_rotor(air_body: [f64; 3]) -> RotorFlow {
    RotorFlow {
        wind_world: [0.0; 3],
        thrust_axis_world: [0.0, 1.0, 0.0],
        air_body,
    }
}

/// C110: the default pitch is the calibration at the base case's static state, where model 2's
/// thrust equals model 1's to 1e-9, per rotor and as the point mass's lift; model 1 through the
/// interface is `loads::rotor_lift_in` in the plane.
#[test]
fn c110_model_2_meets_eq_16_at_the_base_case_static_state() {
    let op = OperatingPoint::default();
    let p1 = Parameters::default();
    let p2 = model_2();
    let pitch = static_state_pitch(&p2, &op).unwrap();
    assert!((pitch - DEFAULT_BLADE_PITCH).abs() < 1e-12, "{pitch}");
    let omega = op.rotor_speeds[0];
    let flow = trim_flow(&p1, op.wind_speed, 0.0);
    let t1 = RotorSet::new(&p1).unwrap().loads(0, omega, &flow).thrust;
    let t2 = RotorSet::new(&p2).unwrap().loads(0, omega, &flow).thrust;
    assert!((t2 - t1).abs() <= 1e-9 * t1, "{t2} vs {t1}");
    assert!((t1 - 17.1641).abs() < 1e-4, "{t1}"); // docs/model.md §2.1
    let rest = [0.0, 0.0];
    let l1 = uav_loads_in(&p1, [op.wind_speed, 0.0], &op.rotor_speeds, rest);
    let l2 = uav_loads_in(&p2, [op.wind_speed, 0.0], &op.rotor_speeds, rest);
    assert!((l2.lift - l1.lift).abs() <= 1e-9 * l1.lift);
    assert_eq!(l1.drag, l2.drag);
    // Model 1 per rotor is the planar eq (16) in any wind, updrafts included.
    let set = RotorSet::new(&p1).unwrap();
    for (v, w) in [
        (0.0, 0.0),
        (5.0, 0.0),
        (11.0, 0.0),
        (5.0, 2.0),
        (-3.0, -1.5),
        (0.0, 6.0),
    ] {
        for omega in [0.0, 300.0, 482.0, 555.0] {
            let a = set.loads(2, omega, &trim_flow(&p1, v, w));
            let b = rotor_lift_in(&p1, [v, w], omega);
            assert!(
                (a.thrust - b).abs() <= 1e-12 * b.max(1.0),
                "{v} {w} {omega}"
            );
            assert_eq!(a.h_force, [0.0, 0.0]);
            assert_eq!(a.state, WorkingState::Normal);
        }
    }
}

/// Issue 26's closed form typed out again: the thrust of the default rotor at Ω in axial flow
/// with climb speed V_c.
fn closed_form_thrust(p: &Parameters, omega: f64, climb_speed: f64) -> f64 {
    let r = p.rotor_radius;
    let sigma = p.blade_count as f64 * p.blade_chord / (std::f64::consts::PI * r);
    let sa = sigma * p.lift_curve_slope;
    let lc = climb_speed / (omega * r);
    let lambda = -(sa / 16.0 - lc / 2.0)
        + (math::powi(sa / 16.0 - lc / 2.0, 2) + sa * p.blade_pitch / 12.0).sqrt();
    let ct = sa / 2.0 * (p.blade_pitch / 3.0 - lambda / 2.0);
    p.air_density * std::f64::consts::PI * r * r * math::powi(omega * r, 2) * ct
}

/// C111: at fixed Ω a level rotor's thrust rises in an updraft of 1 and 2 m/s and falls in a
/// downdraft by the closed form's amounts (1e-9); the air coming up through the disc is air_body
/// with a negative z (FRD). Eq (16) (model 1) has the opposite sign.
#[test]
fn c111_an_updraft_raises_the_thrust_by_the_closed_form() {
    let p = model_2();
    let set = RotorSet::new(&p).unwrap();
    let omega = 482.0;
    let hover = set.loads(0, omega, &level_rotor([0.0; 3])).thrust;
    assert!((hover - closed_form_thrust(&p, omega, 0.0)).abs() <= 1e-9 * hover);
    let mut previous = (hover, hover);
    for w in [1.0, 2.0] {
        let up = set.loads(1, omega, &level_rotor([0.0, 0.0, -w])).thrust;
        let down = set.loads(1, omega, &level_rotor([0.0, 0.0, w])).thrust;
        assert!(up > previous.0 && down < previous.1, "W = {w}: {up} {down}");
        for (t, vc) in [(up, -w), (down, w)] {
            let expected = closed_form_thrust(&p, omega, vc);
            assert!((t - expected).abs() <= 1e-9 * expected, "V_c = {vc}");
        }
        previous = (up, down);
    }
    // +4.6 % and +8.9 % at 1 and 2 m/s for this rotor (docs/model.md §16.4).
    assert!(
        (previous.0 / hover - 1.089).abs() < 0.005,
        "{}",
        previous.0 / hover
    );
    // The point mass at rest: model 2's lift rises with an updraft, model 1's falls (§14.4).
    let rest = [0.0, 0.0];
    let speeds = [482.0; 4];
    let lift = |q: &Parameters, w: f64| uav_loads_in(q, [5.0, w], &speeds, rest).lift;
    assert!(lift(&p, 2.0) > lift(&p, 0.0));
    assert!(lift(&Parameters::default(), 2.0) < lift(&Parameters::default(), 0.0));
}

/// C112: momentum limits. In a fast axial climb the thrust tends to the blade element's
/// (σa/2)(θ_75/3 − λ_c/2) (the induced inflow vanishes); at hover in still air the figure of merit
/// C_T^{3/2}/(√2 C_Q) of the default rotor is 0.66, inside the 0.4–0.7 of small rotors.
#[test]
fn c112_fast_climb_tends_to_the_blade_element_and_hover_figure_of_merit() {
    let p = model_2();
    let g = RotorGeometry::from_params(&p);
    let omega = 482.0;
    let tip = omega * p.rotor_radius;
    let scale = p.air_density * g.disc_area() * tip * tip;
    let set = RotorSet::new(&p).unwrap();
    let mut previous = f64::INFINITY;
    for lc in [0.5, 1.0, 2.0, 5.0, 10.0, 100.0] {
        let t = set
            .loads(0, omega, &level_rotor([0.0, 0.0, lc * tip]))
            .thrust;
        let blade = scale * blade_element_thrust(&g, lc, 0.0);
        let deviation = ((t - blade) / blade).abs();
        assert!(deviation < previous, "λ_c = {lc}: {deviation}");
        previous = deviation;
    }
    assert!(previous < 1e-3, "{previous}");
    let hover = set.loads(0, omega, &level_rotor([0.0; 3]));
    let ct = hover.thrust / scale;
    let cq = hover.torque / (scale * p.rotor_radius);
    let fm = math::powf(ct, 1.5) / (2f64.sqrt() * cq);
    assert!((0.4..=0.7).contains(&fm), "FM = {fm}");
    // C_Q = λ C_T + σ C_d0/8 at hover (issue 26).
    let lambda = hover.inflow_ratio;
    assert!((cq - (lambda * ct + g.solidity() * p.profile_drag_coefficient / 8.0)).abs() < 1e-15);
}

/// C113: the H-force lies in the disc plane along the in-plane air velocity (a drag opposing the
/// rotor's motion through the air, as RotorS's rotor drag), grows with the edgewise speed, and is
/// the blade-element value; translational lift raises the thrust.
#[test]
fn c113_h_force_follows_the_in_plane_air() {
    let p = model_2();
    let set = RotorSet::new(&p).unwrap();
    let g = RotorGeometry::from_params(&p);
    let mut previous = (0.0, set.loads(0, 482.0, &level_rotor([0.0; 3])).thrust);
    for speed in [1.0, 3.0, 6.0] {
        let air = [0.6 * speed, -0.8 * speed, 0.0];
        let l = set.loads(3, 482.0, &level_rotor(air));
        let h = math::hypot(l.h_force[0], l.h_force[1]);
        let along = (l.h_force[0] * air[0] + l.h_force[1] * air[1]) / speed;
        assert!(
            (along - h).abs() <= 1e-12 * h,
            "parallel to the air at {speed}"
        );
        let disc = rotor_loads(
            &g,
            p.air_density,
            482.0,
            DiscFlow {
                climb_speed: 0.0,
                edgewise_speed: speed,
            },
        );
        assert!((h - disc.h_force).abs() <= 1e-12 * h);
        assert!(h > previous.0 && l.thrust > previous.1, "V_e = {speed}");
        previous = (h, l.thrust);
    }
}

/// C117: bad rotors are refused with the parameter, its value, the range and a fix; the motor
/// lag is refused for the point mass and a limit without a lag, each fix validates, and the rigid
/// body takes a lagging motor; stall and windmill states are
/// reported once per rotor.
#[test]
fn c117_bad_rotors_are_refused_and_states_reported_once() {
    let cases: [(Parameters, &str); 4] = [
        (
            Parameters {
                blade_chord: 0.4,
                ..model_2()
            },
            "blade_chord",
        ),
        (
            Parameters {
                rotor_radius: 0.0,
                ..model_2()
            },
            "rotor_radius",
        ),
        (
            Parameters {
                blade_pitch: 0.6,
                ..model_2()
            },
            "blade_pitch",
        ),
        (
            Parameters {
                motor_time_constant: -0.1,
                ..Parameters::default()
            },
            "motor_time_constant",
        ),
    ];
    for (p, name) in cases {
        let e = p.validate().unwrap_err();
        assert_eq!(e.name, name, "{e}");
        assert!(!e.allowed.is_empty());
    }
    let e = Parameters {
        blade_chord: 0.4,
        ..model_2()
    }
    .validate()
    .unwrap_err();
    assert!(e.to_string().contains("solidity"), "{e}");
    assert_eq!(e.fixes.len(), 1, "{e}");
    // A wide chord is not refused while the rotors are eq (16)'s.
    Parameters {
        blade_chord: 0.4,
        ..Parameters::default()
    }
    .validate()
    .unwrap();
    // The point mass takes a lagging motor (docs/model.md §16.8), as the rigid body does; an
    // acceleration limit without a lag is refused naming the lag, and each fix validates.
    for uav_dynamics in [
        crate::params::UavDynamics::PointMass,
        crate::params::UavDynamics::RigidBody,
    ] {
        let mut p = Parameters {
            uav_dynamics,
            ..model_2()
        };
        p.set_by_name("motor_time_constant", 0.05).unwrap();
        p.validate().expect("a lagging motor is taken");
        p.motor_time_constant = 0.0;
        p.set_by_name("motor_max_acceleration", 0.05).unwrap();
        let e = p.validate().unwrap_err();
        assert_eq!(e.name, "motor_max_acceleration");
        assert!(e.allowed.contains("motor_time_constant = 0"), "{e}");
        assert_eq!(e.fixes.len(), 2, "{e}");
        for fix in &e.fixes {
            let (mut q, mut op) = (p.clone(), OperatingPoint::default());
            fix.apply(&mut q, &mut op).unwrap();
            q.validate().unwrap_or_else(|e| panic!("{fix}: {e}"));
        }
    }
    // Windmill: air up through the disc at 40 m/s (6 hover induced velocities; at 3 the rotor,
    // whose thrust rises in the descent, is still in the vortex-ring band, docs/model.md §16.3).
    let set = RotorSet::new(&model_2()).unwrap();
    let windmill = set.loads(0, 482.0, &level_rotor([0.0, 0.0, -40.0]));
    assert_eq!(windmill.state, WorkingState::Windmill);
    let stalled = set.loads(1, 482.0, &level_rotor([70.0, 0.0, 0.0]));
    assert!(stalled.stalled, "μ = 0.72: {stalled:?}");
    let mut events = RotorEvents::default();
    let first = events.note(1.5, 0, &windmill);
    // The air up through the disc also stalls the blades (α = θ + atan(|λ|/(3/4)) > 0.26 rad).
    assert_eq!(first[0].as_ref().unwrap().category, "rotor_stall");
    let w = first[1].as_ref().unwrap();
    assert_eq!((w.category, w.time, w.rotor), ("rotor_windmill", 1.5, 1));
    assert_eq!(events.note(2.0, 0, &windmill), [None, None]);
    let s = events.note(2.5, 1, &stalled);
    assert_eq!(s[0].as_ref().unwrap().category, "rotor_stall");
    assert_eq!(s[0].as_ref().unwrap().rotor, 2);
    assert_eq!(events.note(3.0, 1, &stalled)[0], None);
    // What an FMU state stores: rotor 1 stall and windmill, rotor 2 stall.
    assert_eq!(events.bits(), 0b0111);
    assert_eq!(RotorEvents::from_bits(events.bits()), events);
    assert_ne!(RotorEvents::from_bits(0b0011), events);
    // Hover and the base case are neither.
    let hover = set.loads(2, 482.0, &trim_flow(&model_2(), 5.0, 0.0));
    assert!(!hover.stalled && hover.state == WorkingState::Normal);
}
