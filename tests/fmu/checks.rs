//! The model-independent whole-FMU checks and fuzzing of `fmi_conformance` (the same ones every FMU of
//! the workspace passes), for TetheredUAV. Its model-specific behaviour (physics, its Discard and
//! initialization-failure paths in detail, input and output derivatives) is tested in the other
//! `tests/fmu_*.rs` files.

use crate::common;

use common::uav::vr;
use common::OK;
use fmi_conformance::{checks, fuzz};
use fmi_host::Host;
use fuzz::{Configuration, Preset, StepOutcome};
use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};
use tether_model::simulation::VALIDITY_CHECK_INTERVAL;
use tether_model::{build_simulation, OperatingPoint, Parameters, PARAMETERS};
use tethered_uav_fmu::MAX_SOLVER_STEPS_PER_CALL;

/// [`common::uav::diverging_case`]: the Galerkin model in a 95 m/s headwind gust leaves its validity
/// domain about 5.5 s in, so the step to 8 s is discarded.
fn diverging(inst: &dyn Host) {
    common::uav::diverging_case().apply(inst);
}

/// The Galerkin model at the paper's Table 1 rotor speeds cannot lift its cable: initialization
/// fails (state error).
fn galerkin_at_table_1(inst: &dyn Host) {
    assert_eq!(inst.set_integer(&[vr("tether_model")], &[2]), OK);
}

/// Whether the static equilibrium can be computed for these settings: the physics decides
/// (`build_simulation`, cached, as sequences repeat settings).
fn initializes(c: &Configuration) -> bool {
    let mut params = Parameters::default();
    let mut key = Vec::new();
    for spec in PARAMETERS {
        let v = c.value(spec.name);
        (spec.set)(&mut params, v);
        key.push(v.to_bits());
    }
    let op = OperatingPoint {
        wind_speed: c.value("wind_speed"),
        rotor_speeds: std::array::from_fn(|i| c.value(&format!("rotor_speed_{}", i + 1))),
        wind_direction: c.value("wind_direction"),
    };
    key.push(op.wind_speed.to_bits());
    key.push(op.wind_direction.to_bits());
    key.extend(op.rotor_speeds.map(f64::to_bits));
    key.push(c.start_time.to_bits());
    static CACHE: OnceLock<Mutex<HashMap<Vec<u64>, bool>>> = OnceLock::new();
    let cache = CACHE.get_or_init(Default::default);
    if let Some(ok) = cache.lock().unwrap().get(&key) {
        return *ok;
    }
    let ok = build_simulation(&params, &op, c.start_time).is_ok();
    cache.lock().unwrap().insert(key, ok);
    ok
}

/// During the run a tunable change must keep the gust resolved by the solver step
/// (docs/model.md §9.6) and a turned gust on the rigid body (§15.5).
fn accepts_while_running(c: &Configuration) -> bool {
    let mut params = Parameters::default();
    for spec in PARAMETERS {
        (spec.set)(&mut params, c.value(spec.name));
    }
    tether_model::validity::check_gust_resolution(&params).is_ok()
        && params.validate_gust_direction().is_ok()
}

/// A step of more than [`MAX_SOLVER_STEPS_PER_CALL`] units of work (RK4's fixed steps of
/// `solver_step`; for the adaptive integrators the validity checks, one per
/// [`VALIDITY_CHECK_INTERVAL`] of simulated time, as the model counts them), or to a time beyond the
/// turbulence's horizon after the start time (docs/model.md §14.3), or to a time that cannot
/// resolve `solver_step` (§9.7, whatever the integrator), is refused; one may be
/// discarded after an extreme setting, with input derivatives that take an input out of range,
/// with fast input ramps, with a `wind_direction` other than 0 on the planar model (refused,
/// docs/model.md §17.1), or with the rigid body (open loop it may tumble to the ground).
fn step(c: &Configuration, t_end: f64) -> StepOutcome {
    let mut params = Parameters::default();
    for spec in PARAMETERS {
        (spec.set)(&mut params, c.value(spec.name));
    }
    let unit = if params.integrator == tether_model::IntegratorKind::Rk4 {
        c.value("solver_step")
    } else {
        VALIDITY_CHECK_INTERVAL
    };
    let solver_steps = (t_end - c.time) / unit;
    if solver_steps.is_nan()
        || solver_steps > MAX_SOLVER_STEPS_PER_CALL
        || tether_model::validity::check_turbulence_horizon(t_end - c.start_time, &params).is_err()
        || tether_model::validity::check_time_resolution(t_end, params.solver_step).is_err()
    {
        StepOutcome::Refused
    } else if c.extreme
        || c.inputs_may_leave_their_range_by(t_end)
        || params.uav_dynamics == tether_model::UavDynamics::RigidBody
        || c.known_value("wind_direction") != Some(0.0)
        || c.rates().any(|(v, _)| v.name == "wind_direction")
        || c.rates().any(|(_, rate)| rate.abs() > 0.4)
    {
        StepOutcome::OkOrDiscard
    } else {
        StepOutcome::Ok
    }
}

/// Legal values that keep a sequence fast: few segments and modes, a moderate wind, rotor speeds
/// near hover (or 555 rad/s, where the Galerkin model lifts its cable), a stable solver step or one
/// so small that every step is refused, or one that the models refuse at initialization.
fn tame_value(v: &checks::VariableInfo, u: f64) -> Option<f64> {
    let pick = |list: &[f64]| list[((u * list.len() as f64) as usize).min(list.len() - 1)];
    Some(match v.name.as_str() {
        "solver_step" => pick(&[0.0025, 0.005, 10.0, 1e-12]),
        "lumped_segments" => pick(&[2.0, 4.0, 20.0]),
        "galerkin_modes" => pick(&[1.0, 2.0, 3.0]),
        "galerkin_quadrature_points" => pick(&[8.0, 16.0, 96.0]),
        "wind_speed" => 4.0 + 2.0 * u,
        "wind_direction" => pick(&[0.0, 0.0, 0.0, 0.5]),
        n if n.starts_with("rotor_speed") && u < 0.3 => 555.0,
        n if n.starts_with("rotor_speed") => 472.0 + 20.0 * u,
        _ => return None,
    })
}

fn tethered_uav() -> checks::FmuUnderTest {
    let rotors_at_555 = [
        "rotor_speed_1",
        "rotor_speed_2",
        "rotor_speed_3",
        "rotor_speed_4",
    ]
    .map(|name| (name, 555.0))
    .to_vec();
    checks::FmuUnderTest {
        library: common::library_path(),
        guid: common::uav::guid().to_string(),
        variables: checks::variables_of(
            &<tethered_uav_fmu::TetheredUav as fmi_shell::FmuModel>::variables(),
        ),
        capabilities: checks::Capabilities::of(&tethered_uav_fmu::INFO),
        step: 0.05,
        discard: Some(checks::Discard {
            prepare: diverging,
            step: common::uav::DIVERGING_STEP,
        }),
        init_error: Some(galerkin_at_table_1),
        held_inputs: &["wind_direction", "gust_direction"],
        fuzzing: fuzz::Fuzzing {
            outputs_need_initial_state: true,
            step,
            tame_value,
            presets: vec![
                // Refused at initialization (RK4 stability).
                Preset::Values(vec![("solver_step", 10.0)]),
                // Unphysical at 482 rad/s, fine at 555 rad/s.
                Preset::Values(vec![("tether_model", 2.0)]),
                Preset::Values(rotors_at_555),
                Preset::InputDerivative("wind_speed", 0.3),
                // A tunable parameter.
                Preset::Values(vec![("gust_amplitude", 3.0)]),
            ],
            // 8 000 here and 6 000 for the controller cost what 10 000 here alone did.
            cases: 8_000,
            accepts_while_running,
            warm_start_keeps_fixed_parameters: true,
            provisional_values_in_initialization: true,
            ..fuzz::Fuzzing::new(initializes)
        },
    }
}

fmi_conformance::whole_fmu_checks!(tethered_uav);
fmi_conformance::whole_fmu_fuzzing!(tethered_uav);

/// A sequence the fuzzer once shrank to (CI, after the adaptive integrators' step bound became
/// their validity checks, docs/model.md §7.15): `solver_step` set to 1e-12 (the tame value at
/// u = 0.92; the variable index is taken modulo the table's length, as the fuzzer takes it), then a
/// grid step with the default integrator, which runs (it would be 3e10 RK4 steps, but the default
/// does not take them). Kept as a regression: the reference must predict the model's bound.
#[test]
fn a_tiny_solver_step_does_not_bound_the_adaptive_integrator() {
    use fmi_conformance::fuzz::{CurrentSel, Op, StepSel, ValKind, ValSel};
    let ops = [
        Op::SetReal(vec![(
            17112,
            ValSel {
                kind: ValKind::Valid,
                u: 0.9189667629357857,
            },
        )]),
        Op::Init,
        Op::DoStep(CurrentSel::Exact, StepSel::Grid(1)),
    ];
    fmi_conformance::fuzz::replay_call_sequence(&tethered_uav(), &ops);
    // ... and a solver_step the time cannot resolve (the smallest normal double) is refused at
    // any step, as the model's time-resolution check says (docs/model.md §9.7).
    let tiny = [
        Op::SetReal(vec![(
            62696,
            ValSel {
                kind: ValKind::Tiny,
                u: 0.0,
            },
        )]),
        Op::Init,
        Op::DoStep(CurrentSel::Exact, StepSel::Grid(1)),
    ];
    fmi_conformance::fuzz::replay_call_sequence(&tethered_uav(), &tiny);
}

/// The sequence CI's fuzzer found next (shrunk by hand to its core): a state saved after a step,
/// Reset, restored in initialization mode (a warm start), `tether_model` set to 2, then
/// ExitInitializationMode and a read. The exit used to refuse the changed fixed parameter,
/// leaving the instance in state error with the restored motion still readable (the reference
/// predicted no outputs there); now the set call itself is refused and changes nothing, so the
/// exit continues the restored motion and the read gives its outputs (docs/model.md §9.11).
#[test]
fn a_fixed_parameter_set_after_a_warm_start_is_refused_by_the_set_call() {
    use fmi_conformance::fuzz::{CurrentSel, HandleSel, Op, StepSel, ValKind, ValSel};
    let fut = tethered_uav();
    let index = |name: &str| fut.variables.iter().position(|v| v.name == name).unwrap() as u16;
    // u = 0.9 picks the selector's second item: 2 (galerkin)
    let galerkin = ValSel {
        kind: ValKind::Valid,
        u: 0.9,
    };
    let reads = vec![index("top_tension"), index("uav_y")];
    let ops = [
        Op::Init,
        Op::DoStep(CurrentSel::Exact, StepSel::Grid(3)),
        Op::GetState(HandleSel::Null),
        Op::Reset,
        Op::EnterInit,
        Op::SetState(HandleSel::Live(0)),
        Op::SetInteger(vec![(index("tether_model"), galerkin)]),
        Op::GetReal(reads.clone()),
        Op::ExitInit,
        Op::GetReal(reads),
        Op::DoStep(CurrentSel::Exact, StepSel::Grid(1)),
    ];
    fmi_conformance::fuzz::replay_call_sequence(&fut, &ops);
}

/// The shared checks on the FMI 3.0 front of the same library (docs/model.md §13.5, check C74):
/// the same descriptor with the FMI 3.0 token and table (its scalar rows; the arrays and
/// `cable_points` are tests/fmu/fmi3.rs's).
mod fmi3 {
    use fmi_conformance::checks;
    use fmi_shell::FmuModel;
    use tethered_uav_fmu::TetheredUav;

    fn tethered_uav_fmi3() -> checks::FmuUnderTest {
        checks::FmuUnderTest {
            guid: fmi_shell::fmi3::lifecycle::description::<TetheredUav>().guid,
            variables: checks::scalar_variables_of(&TetheredUav::fmi3_variables()),
            ..super::tethered_uav()
        }
    }

    fmi_conformance::whole_fmu_checks_fmi3!(tethered_uav_fmi3);
    fmi_conformance::whole_fmu_fuzzing_fmi3!(tethered_uav_fmi3);
}
