//! The model-independent whole-FMU checks of `fmi2_host::checks` (the same ones TetheredUAV
//! passes), for TetherController.

use fmi2_host::checks;
use fmi2_host::{Instance, OK};

/// The value reference of the controller variable `name`.
fn vr(name: &str) -> u32 {
    tether_controller::variable_table()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// hover_rotor_speed above rotor_speed_max: in its own range, refused at
/// fmi2ExitInitializationMode (state error).
fn hover_above_maximum(inst: &Instance) {
    assert_eq!(inst.set_real(&[vr("hover_rotor_speed")], &[1e5]), OK);
}

/// rotor_speed_min above rotor_speed_max: each in its range, the pair refused at
/// fmi2ExitInitializationMode.
fn minimum_above_maximum(inst: &Instance) {
    assert_eq!(inst.set_real(&[vr("rotor_speed_min")], &[1e5]), OK);
}

fn tether_controller() -> checks::FmuUnderTest {
    checks::FmuUnderTest {
        library: fmi2_host::cdylib_beside_executable("tether_controller"),
        guid: tether_controller::guid().to_string(),
        variables: checks::variables_of(tether_controller::variable_table()),
        capabilities: checks::Capabilities::of(&tether_controller::fmu::INFO),
        step: 0.01,
        // The controller never fails a step numerically: no fmi2Discard path.
        discard: None,
        init_error: Some(hover_above_maximum),
    }
}

fmi2_host::whole_fmu_checks!(tether_controller);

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
