//! C124: the model-independent whole-FMU checks and fuzzing of `fmi_conformance` (the same ones
//! TetheredUAV and TetherController pass), for FlightController, on the FMI 2.0 and 3.0 fronts.

use flight_controller::fmu::MAX_SAMPLES_PER_CALL;
use flight_controller::law::frames::QUATERNION_NORM_TOLERANCE;
use fmi_conformance::checks::{self, VariableInfo};
use fmi_conformance::fuzz::{Configuration, Fuzzing, Preset, StepOutcome};
use fmi_host::{Host, OK};
use tether_model::numerics::math;

/// The value reference of the controller variable `name`.
pub fn vr(name: &str) -> u32 {
    <flight_controller::FlightControllerFmu as fmi_shell::FmuModel>::variables()
        .into_iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// initial_rotor_speed above rotor_speed_max: in its own range, refused at
/// fmi2ExitInitializationMode (state error).
fn initial_above_maximum(inst: &dyn Host) {
    assert_eq!(inst.set_real(&[vr("initial_rotor_speed")], &[1e5]), OK);
}

/// The controller's initialization rule (`Settings::check`): the rotor limits in order, the
/// initial speed within them, enough thrust to hover (the same expression as the model's).
fn initializes(c: &Configuration) -> bool {
    let (min, max) = (c.value("rotor_speed_min"), c.value("rotor_speed_max"));
    let weight = c.value("uav_mass") * c.value("gravity");
    let hover = (weight / (4.0 * c.value("lift_coefficient"))).sqrt();
    min < max && (min..=max).contains(&c.value("initial_rotor_speed")) && max > hover
}

/// A step of more than [`MAX_SAMPLES_PER_CALL`] samples is refused, and so is a step with an
/// attitude input off the unit sphere; the controller never fails a step numerically.
fn step(c: &Configuration, t_end: f64) -> StepOutcome {
    let samples = (t_end - c.time) / c.value("sample_period");
    let q = ["uav_qw", "uav_qx", "uav_qy", "uav_qz"].map(|n| c.value(n));
    let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    if samples <= MAX_SAMPLES_PER_CALL && (norm - 1.0).abs() <= QUATERNION_NORM_TOLERANCE {
        StepOutcome::Ok
    } else {
        StepOutcome::Refused
    }
}

/// The attitude of the checks' k-th input set: a rotation of 0.05 k rad about the body x axis, a
/// unit quaternion (the other inputs move by k % as for every FMU).
fn input_value(v: &VariableInfo, k: usize) -> Option<f64> {
    let half = 0.025 * k as f64;
    match v.name.as_str() {
        "uav_qw" => Some(math::cos(half)),
        "uav_qx" => Some(math::sin(half)),
        "uav_qy" | "uav_qz" => Some(0.0),
        _ => None,
    }
}

/// The fuzzer's usual values: the attitude at its start (level), so that most steps fly; the
/// random and extreme values the fuzzer also sets reach the refusal.
fn tame_value(v: &VariableInfo, _u: f64) -> Option<f64> {
    match v.name.as_str() {
        "uav_qw" => Some(1.0),
        "uav_qx" | "uav_qy" | "uav_qz" => Some(0.0),
        _ => None,
    }
}

pub fn flight_controller() -> checks::FmuUnderTest {
    checks::FmuUnderTest {
        library: fmi_host::cdylib_beside_executable("flight_controller"),
        guid: flight_controller::guid().to_string(),
        variables: checks::variables_of(
            &<flight_controller::FlightControllerFmu as fmi_shell::FmuModel>::variables(),
        ),
        capabilities: checks::Capabilities::of(&flight_controller::fmu::INFO),
        step: 0.01,
        // The controller never fails a step numerically: no fmi2Discard path.
        discard: None,
        init_error: Some(initial_above_maximum),
        // The attitude's inputs are legal only together: `input_value` sets them as a unit
        // quaternion instead of holding them.
        held_inputs: &[],
        fuzzing: Fuzzing {
            step,
            tame_value,
            input_value,
            presets: vec![
                // Each refused at fmi2ExitInitializationMode.
                Preset::Values(vec![("rotor_speed_min", 2000.0)]),
                Preset::Values(vec![("initial_rotor_speed", 1e5)]),
                Preset::Values(vec![("rotor_speed_max", 300.0)]),
                // A non-unit attitude: every step refused.
                Preset::Values(vec![("uav_qx", 0.5)]),
                // Far from the setpoint: the tilt and the mixer saturate (anti-windup).
                Preset::Values(vec![("setpoint_x", 1e4), ("setpoint_y", -1e4)]),
                // Stiff gains: the rotors saturate from the first command on.
                Preset::Values(vec![("roll_pitch_rate_proportional_gain", 1e6)]),
                // Every step of the fuzzer's grid takes too many samples.
                Preset::Values(vec![("sample_period", 1e-9)]),
            ],
            cases: 4_000,
            ..Fuzzing::new(initializes)
        },
    }
}

fmi_conformance::whole_fmu_checks!(flight_controller);
fmi_conformance::whole_fmu_fuzzing!(flight_controller);

/// The shared checks on the FMI 3.0 front of the same library (docs/model.md §13.5).
mod fmi3 {
    use flight_controller::fmu::FlightControllerFmu as Controller;
    use fmi_conformance::checks;
    use fmi_shell::FmuModel;

    fn flight_controller_fmi3() -> checks::FmuUnderTest {
        checks::FmuUnderTest {
            guid: fmi_shell::fmi3::lifecycle::description::<Controller>().guid,
            variables: checks::scalar_variables_of(&Controller::fmi3_variables()),
            ..super::flight_controller()
        }
    }

    fmi_conformance::whole_fmu_checks_fmi3!(flight_controller_fmi3);
    fmi_conformance::whole_fmu_fuzzing_fmi3!(flight_controller_fmi3);
}
