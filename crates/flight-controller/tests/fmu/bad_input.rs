//! C123: bad input through the FMI 2.0 API. A setpoint outside its declared range and a NaN input
//! are refused by `fmi2SetReal` (fmi2Error, naming the variable, the value and the range, the old
//! value kept); an attitude off the unit sphere by more than 1e-3 is refused by `fmi2DoStep`
//! (fmi2Error, naming the four inputs and |q|, time and outputs unchanged), after which a corrected
//! attitude steps on; no rotor speed is ever NaN or outside the rotor limits.

use super::checks::{flight_controller, vr};
use fmi_host::{Host, ERROR, OK};
use tether_model::numerics::math;

const ROTORS: [&str; 4] = [
    "rotor_speed_1",
    "rotor_speed_2",
    "rotor_speed_3",
    "rotor_speed_4",
];

fn messages(inst: &fmi_host::Instance) -> String {
    inst.take_log()
        .iter()
        .map(|r| r.message.clone())
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn c123_setpoints_out_of_range_and_nan_inputs_are_refused_by_name() {
    let fut = flight_controller();
    let fmu = fut.load();
    let inst = fut.initialized(&fmu, "bad");
    inst.take_log();
    for (name, value) in [
        ("setpoint_x", 2e5),
        ("setpoint_y", -1e6),
        ("setpoint_yaw", 7.0),
        ("uav_vx", f64::NAN),
        ("uav_qw", f64::INFINITY),
        ("setpoint_z", f64::NAN),
    ] {
        let before = inst.get_real(&[vr(name)]).1[0];
        assert_eq!(
            inst.set_real(&[vr(name)], &[value]),
            ERROR,
            "{name} = {value}"
        );
        let log = messages(&inst);
        assert!(log.contains(name) && log.contains("allowed"), "{log}");
        let after = inst.get_real(&[vr(name)]).1[0];
        assert_eq!(after.to_bits(), before.to_bits(), "{name} unchanged");
    }
    // The instance is still usable.
    assert_eq!(inst.do_step(0.0, 0.01), OK);
}

#[test]
fn c123_a_non_unit_attitude_is_refused_at_the_step_and_a_corrected_one_steps_on() {
    let fut = flight_controller();
    let fmu = fut.load();
    let inst = fut.initialized(&fmu, "quaternion");
    assert_eq!(inst.do_step(0.0, 0.01), OK);
    let rotors: Vec<u32> = ROTORS.iter().map(|n| vr(n)).collect();
    let before = inst.get_real(&rotors).1;
    inst.take_log();
    // Each component within [-1, 1], the four together |q| = 1.118.
    assert_eq!(inst.set_real(&[vr("uav_qx")], &[0.5]), OK);
    assert_eq!(inst.do_step(0.01, 0.01), ERROR);
    let log = messages(&inst);
    assert!(
        log.contains("uav_qw, uav_qx, uav_qy, uav_qz") && log.contains("|q| = 1.118"),
        "{log}"
    );
    assert!(log.contains("<= 0.001"), "names the tolerance: {log}");
    assert_eq!(inst.current_time().1, 0.01, "time unchanged");
    assert_eq!(inst.get_real(&rotors).1, before, "outputs unchanged");
    // Within the tolerance (|q| = 1 + 5e-4) it flies, normalised.
    let (s, c) = math::sin_cos(0.25f64);
    let k = 1.0 + 5e-4;
    assert_eq!(
        inst.set_real(&[vr("uav_qw"), vr("uav_qx")], &[c * k, s * k]),
        OK
    );
    assert_eq!(inst.do_step(0.01, 0.01), OK, "{}", messages(&inst));
    assert_eq!(inst.do_step(0.02, 0.01), OK);
}

/// Extreme but legal inputs and gains, many steps: every rotor speed stays finite and within
/// [rotor_speed_min, rotor_speed_max].
#[test]
fn c123_no_input_in_range_makes_a_nan_or_out_of_limit_rotor_speed() {
    let fut = flight_controller();
    let fmu = fut.load();
    let inst = fut.instance(&fmu, "extreme");
    assert_eq!(
        inst.set_real(&[vr("roll_pitch_rate_proportional_gain")], &[1e6]),
        OK
    );
    assert_eq!(
        inst.set_real(&[vr("horizontal_velocity_integral_gain")], &[1e6]),
        OK
    );
    assert_eq!(inst.enter_init_at(0.0, None), OK);
    assert_eq!(inst.exit_init(), OK);
    let rotors: Vec<u32> = ROTORS.iter().map(|n| vr(n)).collect();
    let mut t = 0.0;
    for k in 0..200 {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        let inputs = [
            ("uav_x", 1e5 * sign),
            ("uav_y", -1e5 * sign),
            ("uav_vz", 1e3 * sign),
            ("uav_roll_rate", 1e4 * sign),
            ("uav_yaw_rate", -1e4 * sign),
            ("setpoint_yaw", std::f64::consts::TAU * sign),
        ];
        for (name, value) in inputs {
            assert_eq!(inst.set_real(&[vr(name)], &[value]), OK);
        }
        assert_eq!(inst.do_step(t, 0.01), OK);
        t += 0.01;
        for w in inst.get_real(&rotors).1 {
            assert!((100.0..=1000.0).contains(&w), "step {k}: {w}");
        }
    }
}
