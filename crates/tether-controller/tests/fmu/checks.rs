//! The model-independent whole-FMU checks and fuzzing of `fmi_conformance` (the same ones TetheredUAV
//! passes), for TetherController.

use fmi_conformance::checks;
use fmi_conformance::fuzz::{Configuration, Fuzzing, Preset, StepOutcome};
use fmi_host::{Host, OK};
use tether_controller::fmu::MAX_SAMPLES_PER_CALL;

/// The value reference of the controller variable `name`.
fn vr(name: &str) -> u32 {
    <tether_controller::TetherControllerFmu as fmi_shell::FmuModel>::variables()
        .into_iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// hover_rotor_speed above rotor_speed_max: in its own range, refused at
/// fmi2ExitInitializationMode (state error).
fn hover_above_maximum(inst: &dyn Host) {
    assert_eq!(inst.set_real(&[vr("hover_rotor_speed")], &[1e5]), OK);
}

/// rotor_speed_min above rotor_speed_max: each in its range, the pair refused at
/// fmi2ExitInitializationMode.
fn minimum_above_maximum(inst: &dyn Host) {
    assert_eq!(inst.set_real(&[vr("rotor_speed_min")], &[1e5]), OK);
}

/// The controller's initialization rule: the rotor limits in order, the hover speed within them.
fn initializes(c: &Configuration) -> bool {
    let (min, max) = (c.value("rotor_speed_min"), c.value("rotor_speed_max"));
    min <= max && (min..=max).contains(&c.value("hover_rotor_speed"))
}

/// A step of more than [`MAX_SAMPLES_PER_CALL`] samples is refused; the controller never fails a
/// step numerically.
fn step(c: &Configuration, t_end: f64) -> StepOutcome {
    let samples = (t_end - c.time) / c.value("sample_period");
    if samples <= MAX_SAMPLES_PER_CALL {
        StepOutcome::Ok
    } else {
        StepOutcome::Refused
    }
}

fn tether_controller() -> checks::FmuUnderTest {
    checks::FmuUnderTest {
        library: fmi_host::cdylib_beside_executable("tether_controller"),
        guid: tether_controller::guid().to_string(),
        variables: checks::variables_of(
            &<tether_controller::TetherControllerFmu as fmi_shell::FmuModel>::variables(),
        ),
        capabilities: checks::Capabilities::of(&tether_controller::fmu::INFO),
        step: 0.01,
        // The controller never fails a step numerically: no fmi2Discard path.
        discard: None,
        init_error: Some(hover_above_maximum),
        held_inputs: &[],
        fuzzing: Fuzzing {
            step,
            presets: vec![
                // Each refused at fmi2ExitInitializationMode.
                Preset::Values(vec![("rotor_speed_min", 2000.0)]),
                Preset::Values(vec![("hover_rotor_speed", 1e5)]),
                // Tension mode.
                Preset::Values(vec![("controlled_variable", 2.0)]),
                // Saturates the rotors from the first command on (anti-windup).
                Preset::Values(vec![("height_proportional_gain", 1e9)]),
                // Every step of the fuzzer's grid takes too many samples.
                Preset::Values(vec![("sample_period", 1e-9)]),
            ],
            // A sequence costs a fifth of TetheredUAV's: together the two take what TetheredUAV
            // alone took at 10 000 sequences.
            cases: 6_000,
            // A warm start continues the restored controller and refuses a fixed setting changed
            // since the state was saved (docs/closed-loop.md), as TetheredUAV does.
            warm_start_keeps_fixed_parameters: true,
            ..Fuzzing::new(initializes)
        },
    }
}

fmi_conformance::whole_fmu_checks!(tether_controller);
fmi_conformance::whole_fmu_fuzzing!(tether_controller);

/// A sequence the fuzzer once shrank to (CI, after the warm start began to continue the restored
/// controller): a state saved in Step Mode, Reset, restored in Initialization Mode, a fixed setting
/// changed (`controlled_variable`, the third preset), then ExitInitializationMode. The set call
/// refuses the changed setting by name and changes nothing (it was once the exit that refused it,
/// leaving the instance in state error), so the exit continues the restored controller. Kept as
/// a regression: the reference model must predict that refusal.
#[test]
fn a_warm_start_with_a_changed_fixed_setting_is_refused_as_predicted() {
    use fmi_conformance::fuzz::{HandleSel, Op};
    let ops = [
        Op::Init,
        Op::GetState(HandleSel::Null),
        Op::Reset,
        Op::EnterInit,
        Op::SetState(HandleSel::Live(0)),
        Op::Preset(47),
        Op::Init,
    ];
    fmi_conformance::fuzz::replay_call_sequence(&tether_controller(), &ops);
}

/// The same state-table and get/set checks with the other way into state error: rotor limits the
/// wrong way round. (`Command::initial` once clamped with min > max, which panicked in
/// fmi2GetReal after the refused initialization and turned the instance Fatal.)
#[test]
fn state_error_after_minimum_above_maximum_has_no_panic() {
    let fut = checks::FmuUnderTest {
        init_error: Some(minimum_above_maximum),
        ..tether_controller()
    };
    checks::every_function_in_every_state_follows_the_fmi2_state_table(&fut);
    checks::set_and_get_follow_causality_and_variability_in_every_state(&fut);
}

/// The shared checks on the FMI 3.0 front of the same library (docs/model.md §13.5, check C74).
mod fmi3 {
    use fmi_conformance::checks;
    use fmi_shell::FmuModel;
    use tether_controller::fmu::TetherControllerFmu as Controller;

    fn tether_controller_fmi3() -> checks::FmuUnderTest {
        checks::FmuUnderTest {
            guid: fmi_shell::fmi3::lifecycle::description::<Controller>().guid,
            variables: checks::scalar_variables_of(&Controller::fmi3_variables()),
            ..super::tether_controller()
        }
    }

    fmi_conformance::whole_fmu_checks_fmi3!(tether_controller_fmi3);
    fmi_conformance::whole_fmu_fuzzing_fmi3!(tether_controller_fmi3);
}
