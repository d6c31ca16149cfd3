//! Every function in every reachable state against the FMI 2.0 Co-Simulation state table (FMI 2.0.4
//! section 4.2.4), written out here independently of `src/fmi2/state_machine.rs`: an illegal call
//! returns fmi2Error and logs "illegal call sequence"; a legal one never does.

mod common;

use common::uav::*;
use common::*;
use std::ffi::c_void;
use std::ptr::null_mut;

#[derive(Debug, Clone, Copy, PartialEq)]
enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}
use State::*;

const ALL: [State; 6] = [
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];

/// Where the standard allows each function.
fn allowed(function: &str) -> &'static [State] {
    match function {
        "fmi2SetDebugLogging" | "fmi2Reset" | "fmi2GetFMUstate" => &ALL,
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => &[Instantiated],
        "fmi2ExitInitializationMode" => &[InitializationMode],
        "fmi2Terminate" => &[StepComplete, StepFailed],
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetDirectionalDerivative" => &[
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
        ],
        "fmi2SetReal" | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetRealInputDerivatives" => {
            &[Instantiated, InitializationMode, StepComplete]
        }
        "fmi2GetRealOutputDerivatives" => &[StepComplete, StepFailed, Terminated, Error],
        "fmi2DoStep" => &[StepComplete],
        "fmi2CancelStep" => &[],
        "fmi2GetRealStatus" | "fmi2GetBooleanStatus" => &[StepComplete, StepFailed, Terminated],
        other => panic!("no row for {other}"),
    }
}

type Call = fn(&Instance) -> Status;

fn calls() -> Vec<(&'static str, Call)> {
    vec![
        ("fmi2SetDebugLogging", |i| i.set_debug_logging(false, &[])),
        ("fmi2Reset", |i| i.reset()),
        ("fmi2GetFMUstate", |i| {
            let mut s: *mut c_void = null_mut();
            i.get_fmu_state(&mut s)
        }),
        ("fmi2SetupExperiment", |i| i.setup(0.0, None)),
        ("fmi2EnterInitializationMode", |i| i.enter_init()),
        ("fmi2ExitInitializationMode", |i| i.exit_init()),
        ("fmi2Terminate", |i| i.terminate()),
        ("fmi2GetReal", |i| i.get_real(&[vr("uav_x")]).0),
        ("fmi2GetInteger", |i| {
            i.get_integer(&[vr("lumped_segments")]).0
        }),
        ("fmi2GetBoolean", |i| i.get_boolean(&[vr("cable_slack")]).0),
        ("fmi2GetDirectionalDerivative", |i| {
            i.directional_derivative(&[vr("lift")], &[vr("rotor_speed_1")], &[1.0])
                .0
        }),
        ("fmi2SetReal", |i| i.set_real(&[vr("wind_speed")], &[5.0])),
        ("fmi2SetInteger", |i| {
            i.set_integer(&[vr("lumped_segments")], &[20])
        }),
        ("fmi2SetBoolean", |i| {
            i.set_boolean(&[vr("ground_contact")], &[1])
        }),
        ("fmi2SetRealInputDerivatives", |i| {
            i.set_input_derivatives(&[vr("wind_speed")], &[1], &[0.0])
        }),
        ("fmi2GetRealOutputDerivatives", |i| {
            i.output_derivatives(&[vr("uav_x")], &[1]).0
        }),
        ("fmi2DoStep", |i| {
            i.do_step(i.real_status(LAST_SUCCESSFUL_TIME).1.max(0.0), 0.01)
        }),
        ("fmi2CancelStep", |i| i.cancel_step()),
        ("fmi2GetRealStatus", |i| {
            i.real_status(LAST_SUCCESSFUL_TIME).0
        }),
        ("fmi2GetBooleanStatus", |i| i.boolean_status(TERMINATED).0),
    ]
}

/// A fresh instance brought into `state`.
fn instance_in(
    fmu: &std::sync::Arc<Fmu>,
    case: &Case,
    galerkin_482: &Option<Case>,
    state: State,
) -> Option<Instance> {
    let inst = match state {
        Instantiated => Instance::new(fmu, "table", guid()),
        InitializationMode => {
            let i = Instance::new(fmu, "table", guid());
            assert_eq!(i.enter_init(), OK);
            i
        }
        StepComplete => case.initialized(fmu, "table", 0.0, None),
        StepFailed => {
            let mut c = case.clone();
            c.params.solver_step = 10.0;
            let i = c.initialized(fmu, "table", 0.0, None);
            assert_eq!(i.do_step(0.0, 500.0), DISCARD);
            i
        }
        Terminated => {
            let i = case.initialized(fmu, "table", 0.0, None);
            assert_eq!(i.terminate(), OK);
            i
        }
        Error => {
            let c = galerkin_482.as_ref()?;
            let i = Instance::new(fmu, "table", guid());
            c.apply(&i);
            assert_eq!(i.enter_init(), OK);
            assert_eq!(i.exit_init(), ERROR);
            i
        }
    };
    inst.take_log();
    Some(inst)
}

#[test]
fn every_function_in_every_state_follows_the_fmi2_state_table() {
    let Some(case) = runnable_case() else { return };
    let galerkin_482 = runnable_cases()
        .into_iter()
        .find(|c| c.params.tether_model == tethered_uav_fmu::model::TetherKind::Galerkin)
        .map(|mut c| {
            c.op = tethered_uav_fmu::model::OperatingPoint::default();
            c
        });
    let fmu = uav_fmu();
    let mut checked = 0;
    for state in ALL {
        for (name, call) in calls() {
            let Some(inst) = instance_in(&fmu, &case, &galerkin_482, state) else {
                continue;
            };
            let status = call(&inst);
            let log = inst.take_log();
            let illegal = log
                .iter()
                .any(|r| r.message.contains("illegal call sequence"));
            let expected_illegal = !allowed(name).contains(&state);
            assert_eq!(
                illegal, expected_illegal,
                "{name} in {state:?}: {status} {log:?}"
            );
            if expected_illegal {
                assert_eq!(status, ERROR, "{name} in {state:?}");
                assert!(log.iter().any(|r| r.message.contains(name)), "{log:?}");
            }
            checked += 1;
        }
    }
    assert!(checked >= 100, "{checked}");
}
