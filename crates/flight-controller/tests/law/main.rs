//! The control law in closed loop with the rigid-body quadrotor of `tether_model::uav`, without the
//! FMI layer ([`plant`]): a fixed external force stands in for the tether's pull (45 N at 50°
//! below the horizontal, downwind, as at the default base case), applied 0.1 m below the centre of
//! mass. Run with `cargo test --profile ci -p flight-controller --test law`.

mod plant;

use flight_controller::controller::Controller;
use flight_controller::settings::Settings;
use nalgebra::Vector3;
use plant::{Plant, State};
use tether_model::numerics::math;

/// The tether's pull at the default base case: 45 N, 50° below the horizontal, downwind (+x).
fn pull() -> Vector3<f64> {
    let (s, c) = math::sin_cos(50f64.to_radians());
    Vector3::new(45.0 * c, -45.0 * s, 0.0)
}

/// The attachment 0.1 m below the centre of mass (body FRD: +z is down).
fn below() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, 0.1)
}

/// The trajectory: time, position and whether the mixer saturated, at every sample.
struct Trace {
    t: Vec<f64>,
    position: Vec<Vector3<f64>>,
    tilt: Vec<f64>,
    saturated: Vec<bool>,
    speeds: Vec<[f64; 4]>,
}

/// `duration` s of the law against the plant from `start`, holding `setpoint` with yaw `yaw`;
/// the plant is integrated at 1 ms, the controller sampled at its own period.
fn fly(
    settings: Settings,
    plant: &Plant,
    start: State,
    setpoint: Vector3<f64>,
    yaw: f64,
    duration: f64,
) -> Trace {
    let mut controller = Controller::new(settings, 0.0).unwrap();
    let mut s = start;
    let period = settings.sample_period;
    let substeps = 10;
    let h = period / substeps as f64;
    let n = (duration / period).round() as u64;
    let mut trace = Trace {
        t: Vec::new(),
        position: Vec::new(),
        tilt: Vec::new(),
        saturated: Vec::new(),
        speeds: Vec::new(),
    };
    for k in 0..n {
        let t_end = (k + 1) as f64 * period;
        // As a co-simulation master exchanges (Jacobi): the plant flies [t_k, t_k+1] on the
        // output in force at t_k, while the controller samples the plant at t_k.
        let commands = controller.output.rotor_speeds;
        controller
            .advance(t_end, &s.measurements(&setpoint, yaw))
            .unwrap();
        for _ in 0..substeps {
            s = plant.step(&s, &commands, h);
        }
        let q = nalgebra::UnitQuaternion::new_normalize(s.rotation.attitude);
        trace.t.push(t_end);
        trace.position.push(s.position);
        trace
            .tilt
            .push(flight_controller::law::attitude::tilt_of(&q));
        trace.saturated.push(controller.output.saturated);
        trace.speeds.push(commands);
    }
    trace
}

/// The first time after which the position error stays below `band` (m).
fn settling_time(trace: &Trace, setpoint: &Vector3<f64>, band: f64) -> f64 {
    let mut settled = 0.0;
    for (t, p) in trace.t.iter().zip(&trace.position) {
        if (p - setpoint).norm() >= band {
            settled = *t;
        }
    }
    settled
}

/// The largest excursion past the setpoint along the initial offset's direction (m): the
/// overshoot.
fn overshoot(trace: &Trace, start: &Vector3<f64>, setpoint: &Vector3<f64>) -> f64 {
    let direction = (setpoint - start).normalize();
    trace
        .position
        .iter()
        .map(|p| (p - setpoint).dot(&direction))
        .fold(0.0, f64::max)
}

/// A summary of a run for the assertion messages.
fn summary(trace: &Trace, start: &Vector3<f64>, setpoint: &Vector3<f64>) -> String {
    let saturated = trace.saturated.iter().filter(|&&s| s).count();
    let tilt = trace.tilt.iter().cloned().fold(0.0, f64::max);
    format!(
        "settling {} s, overshoot {:.3} m, {saturated} saturated samples, largest tilt {tilt:.3} rad, final {:?}",
        settling_time(trace, setpoint, 0.1),
        overshoot(trace, start, setpoint),
        trace.position.last().unwrap().as_slice()
    )
}

const OFFSET: [f64; 3] = [4.0, 3.0, -5.0];

/// C121: from rest 7.1 m away (not an equilibrium: the integrators start at zero,
/// `integrator_start` = zero; 4 m downwind, 3 m below, 5 m aside), with the pull fed forward:
/// within 0.1 m after at most 8 s (5.2 s measured), at most 0.25 m past the setpoint along the
/// offset (0.08 m measured), a rotor limit reached for at most 0.1 s (0.06 s measured: the first
/// samples of the move), the tilt within `tilt_max`, and at 30 s at the setpoint to 1e-3 m with
/// the rotors steady.
#[test]
fn c121_from_an_offset_it_settles_with_a_bounded_overshoot_the_pull_fed_forward() {
    let settings = Settings {
        force_feedforward: pull().into(),
        bumpless_start: false,
        ..Settings::default()
    };
    let plant = Plant::paper(pull(), below());
    let start = Vector3::zeros();
    let setpoint = Vector3::from(OFFSET);
    let trace = fly(
        settings,
        &plant,
        State::at_rest(start, 482.0),
        setpoint,
        0.0,
        30.0,
    );
    let why = summary(&trace, &start, &setpoint);
    assert!(settling_time(&trace, &setpoint, 0.1) <= 8.0, "{why}");
    assert!(overshoot(&trace, &start, &setpoint) <= 0.25, "{why}");
    assert!(
        trace.saturated.iter().filter(|&&s| s).count() <= 10,
        "{why}"
    );
    let tilt = trace.tilt.iter().cloned().fold(0.0, f64::max);
    assert!(tilt <= settings.tilt_max + 0.02, "{why}");
    assert!(
        (trace.position.last().unwrap() - setpoint).norm() < 1e-3,
        "{why}"
    );
    let n = trace.speeds.len();
    for i in 0..4 {
        assert!(
            (trace.speeds[n - 1][i] - trace.speeds[n - 100][i]).abs() < 0.5,
            "{why}"
        );
    }
}

/// C121: the same without the feed-forward: the velocity integrators take up the 45 N pull and the
/// rate integrators its 2.9 N·m about the pitch axis (0.1 m below the centre of mass): within
/// 0.1 m after at most 15 s (10.9 s measured), at most 2 m past the setpoint (1.4 m measured), at
/// 30 s at the setpoint to 1e-2 m. The front rotors (1, 3) then turn slower than the rear ones
/// (2, 4): the pull below the centre of mass pitches the nose up (the rear pair must push it down).
#[test]
fn c121_without_feedforward_the_integrators_take_up_the_pull_and_its_torque() {
    let settings = Settings {
        bumpless_start: false,
        ..Settings::default()
    };
    let plant = Plant::paper(pull(), below());
    let start = Vector3::zeros();
    let setpoint = Vector3::from(OFFSET);
    let trace = fly(
        settings,
        &plant,
        State::at_rest(start, 482.0),
        setpoint,
        0.0,
        30.0,
    );
    let why = summary(&trace, &start, &setpoint);
    assert!(settling_time(&trace, &setpoint, 0.1) <= 15.0, "{why}");
    assert!(overshoot(&trace, &start, &setpoint) <= 2.0, "{why}");
    assert!(
        (trace.position.last().unwrap() - setpoint).norm() < 1e-2,
        "{why}"
    );
    let w = trace.speeds.last().unwrap();
    assert!(w[0] < w[1] - 10.0 && w[2] < w[3] - 10.0, "{w:?}");
    // Without a torque (attachment at the centre of mass) the four speeds are equal in pairs of
    // the same spin, and the pitch difference vanishes.
    let plant = Plant::paper(pull(), Vector3::zeros());
    let trace = fly(
        settings,
        &plant,
        State::at_rest(start, 482.0),
        setpoint,
        0.0,
        30.0,
    );
    let w = trace.speeds.last().unwrap();
    assert!(
        (w[0] - w[3]).abs() < 1.0 && (w[2] - w[1]).abs() < 1.0,
        "{w:?}"
    );
}

/// C121: a yaw step of 1 rad while holding the position: the nose turns to it (1e-3 rad after
/// 20 s) and the position stays within 0.5 m of the setpoint (0.24 m measured: the pull's torque
/// turns with the body in body axes, and the rate integrators that held it follow with a lag).
#[test]
fn c121_it_turns_to_the_yaw_setpoint_while_holding_the_position() {
    let settings = Settings {
        force_feedforward: pull().into(),
        bumpless_start: false,
        ..Settings::default()
    };
    let plant = Plant::paper(pull(), below());
    let start = Vector3::zeros();
    let mut controller = Controller::new(settings, 0.0).unwrap();
    let mut s = State::at_rest(start, 482.0);
    // Start from the trimmed hover: fly 20 s at yaw 0 first.
    let mut worst: f64 = 0.0;
    for k in 0..4000u64 {
        let yaw = if k < 2000 { 0.0 } else { 1.0 };
        let t_end = (k + 1) as f64 * 0.01;
        let commands = controller.output.rotor_speeds;
        controller
            .advance(t_end, &s.measurements(&start, yaw))
            .unwrap();
        for _ in 0..10 {
            s = plant.step(&s, &commands, 1e-3);
        }
        if k >= 2000 {
            worst = worst.max(s.position.norm());
        }
    }
    let q = nalgebra::UnitQuaternion::new_normalize(s.rotation.attitude);
    let yaw = flight_controller::law::frames::yaw_of(&q);
    assert!((yaw - 1.0).abs() < 1e-3, "yaw {yaw}");
    assert!(worst < 0.5, "largest deviation while turning {worst} m");
}

/// The margins of the default tuning (docs/flight-control.md §4.1), printed for the document.
#[test]
fn c122_every_loop_has_a_phase_margin_of_30_degrees_and_a_gain_margin_of_6_db() {
    let inertia =
        tether_model::uav::QuadrotorMassModel::paper(&tether_model::Parameters::default())
            .principal_moments()[0];
    let m = flight_controller::margins::loop_margins(&Settings::default(), inertia, 0.03);
    eprintln!("{m:#?}");
    for (name, l) in [
        ("rate", m.rate),
        ("attitude", m.attitude),
        ("horizontal velocity", m.horizontal_velocity),
        ("horizontal position", m.horizontal_position),
        ("vertical velocity", m.vertical_velocity),
        ("vertical position", m.vertical_position),
    ] {
        assert!(
            l.phase_margin >= 30.0 && l.gain_margin >= 6.0,
            "{name}: {l:?}"
        );
    }
}

/// The largest |roll rate| over [from, to) of a hover at the setpoint after a 0.2 rad/s roll-rate
/// kick, with the rate PID's gains scaled by `factor` (no pull, so only the loops act).
fn roll_rate_envelope(factor: f64, windows: [(f64, f64); 2]) -> [f64; 2] {
    let mut settings = Settings::default();
    let g = &mut settings.rate[0];
    g.proportional *= factor;
    g.integral *= factor;
    g.derivative *= factor;
    let plant = Plant::paper(Vector3::zeros(), Vector3::zeros());
    let hover = (5.8 * 9.81 / (4.0 * plant.k_thrust)).sqrt();
    let mut s = State::at_rest(Vector3::zeros(), hover);
    s.rotation.body_rates.x = 0.2;
    let mut controller = Controller::new(settings, 0.0).unwrap();
    let mut peaks = [0.0f64; 2];
    for k in 0..500u64 {
        let t_end = (k + 1) as f64 * 0.01;
        let commands = controller.output.rotor_speeds;
        controller
            .advance(t_end, &s.measurements(&Vector3::zeros(), 0.0))
            .unwrap();
        for _ in 0..10 {
            s = plant.step(&s, &commands, 1e-3);
        }
        for (peak, (from, to)) in peaks.iter_mut().zip(windows) {
            if (from..to).contains(&t_end) {
                *peak = peak.max(s.rotation.body_rates.x.abs());
            }
        }
    }
    peaks
}

/// C122: the margin analysis predicts the nonlinear loop: with the rate gains scaled to 0.8 of
/// the gain margin the kick dies out (the fifth second's peak below a tenth of the first's), at
/// 1.25 of it an oscillation larger than the 0.2 rad/s kick persists in the fifth second.
#[test]
fn c122_the_rate_loop_gain_margin_is_where_the_simulated_loop_turns_unstable() {
    let inertia =
        tether_model::uav::QuadrotorMassModel::paper(&tether_model::Parameters::default())
            .principal_moments()[0];
    let m = flight_controller::margins::loop_margins(&Settings::default(), inertia, 0.03);
    let factor = math::powf(10f64, m.rate.gain_margin / 20.0);
    let windows = [(0.0, 1.0), (4.0, 5.0)];
    let [first, last] = roll_rate_envelope(0.8 * factor, windows);
    assert!(
        last < 0.1 * first,
        "x{:.2}: {first} then {last}",
        0.8 * factor
    );
    let [first, last] = roll_rate_envelope(1.25 * factor, windows);
    // Unstable: an oscillation larger than the kick persists (the rotor limits bound it).
    assert!(last > 0.2, "x{:.2}: {first} then {last}", 1.25 * factor);
}

/// C121: the bumpless start (`integrator_start` = command). A UAV in equilibrium under the pull
/// (tilted so that four equal rotor speeds balance pull and weight, attachment at the centre of
/// mass) keeps the speeds it has: the first command equals them to 1e-9 rad/s and the UAV stays
/// within 1 mm over 10 s; with the integrators starting at zero it leaves by more than 0.1 m.
#[test]
fn c121_the_bumpless_start_keeps_a_uav_in_equilibrium_where_it_is() {
    let plant = Plant::paper(pull(), Vector3::zeros());
    // The rotors' force that balances the pull and the weight, in world axes, then in NED.
    let force = -(pull() + Vector3::new(0.0, -plant.mass * plant.gravity, 0.0));
    let force_ned = flight_controller::law::frames::world_to_ned(force.into());
    let q = flight_controller::law::attitude::attitude_setpoint(&force_ned, 0.0);
    let speed = (force.norm() / (4.0 * plant.k_thrust)).sqrt();
    let start = State {
        rotation: tether_model::uav::RotationalState {
            attitude: *q.quaternion(),
            body_rates: Vector3::zeros(),
        },
        ..State::at_rest(Vector3::zeros(), speed)
    };
    for (bumpless, bound) in [(true, 1e-3), (false, 0.1)] {
        let settings = Settings {
            initial_rotor_speed: speed,
            bumpless_start: bumpless,
            ..Settings::default()
        };
        let trace = fly(settings, &plant, start, Vector3::zeros(), 0.0, 10.0);
        let worst = trace.position.iter().map(|p| p.norm()).fold(0.0, f64::max);
        if bumpless {
            for w in trace.speeds[1] {
                assert!((w - speed).abs() < 1e-9, "{w} vs {speed}");
            }
            assert!(worst < bound, "bumpless: {worst} m");
        } else {
            assert!(worst > bound, "from zero: {worst} m");
        }
    }
}
