//! Simulation through the shared library as a master runs it: bit-identical to the library called
//! directly, instances independent, start time and tolerant communication points, discarded steps,
//! FMU states and serialization, initialization failures. Each test is skipped (with a message)
//! while no tether model of this build initializes.

use crate::common;

use common::uav::*;
use common::*;
use std::ffi::c_void;
use std::ptr::null_mut;
use tether_model::{build_simulation, InputSignal, Inputs, Parameters};

fn signal(values: [f64; 7], t0: f64) -> InputSignal {
    InputSignal {
        t0,
        value: Inputs::from_array(values),
        rate: Inputs::default(),
    }
}

#[test]
fn harness_run_equals_the_library_called_directly_bit_for_bit() {
    let Some(case) = runnable_case() else { return };
    let fmu = uav_fmu();
    let inst = case.initialized(&fmu, "bits", 0.0, Some(3.0));
    let mut sim = build_simulation(&case.params, &case.op, 0.0).unwrap();
    let mut u = input_values(&case.op);
    assert_bits_equal(
        &outputs_of(&inst),
        &library_outputs(&sim.outputs(&signal(u, 0.0))),
        "t = 0",
    );
    let (mut t, h) = (0.0f64, 0.05);
    for step in 0..60 {
        if step == 20 {
            u[0] += 2.0;
            u[2] += 1.0;
            assert_eq!(inst.set_real(&inputs(), &u), OK);
        }
        assert_eq!(inst.do_step(t, h), OK, "{:?}", inst.take_log());
        sim.advance(t + h, &signal(u, t)).unwrap();
        t += h;
        let direct = sim.outputs(&signal(u, t));
        assert_bits_equal(
            &outputs_of(&inst),
            &library_outputs(&direct),
            &format!("t = {t}"),
        );
        let (s, slack) = inst.get_boolean(&[vr("cable_slack")]);
        assert_eq!((s, slack[0] != 0), (OK, direct.cable_slack));
    }
    let statics = sim.system().statics();
    use tether_model::TetherSystem;
    let (s, v) = inst.get_real(&[vr("static_top_tension"), vr("static_uav_x")]);
    assert_eq!(s, OK);
    assert_eq!(v, vec![statics.top_tension, statics.uav_x]);
}

fn run(inst: &Instance, from: f64, steps: usize, h: f64) -> Vec<Vec<f64>> {
    let mut t = from;
    (0..steps)
        .map(|_| {
            assert_eq!(inst.do_step(t, h), OK, "{:?}", inst.take_log());
            t += h;
            outputs_of(inst)
        })
        .collect()
}

#[test]
fn interleaved_instances_with_different_parameters_equal_each_alone() {
    let Some(case) = runnable_case() else { return };
    let mut other = case.clone();
    other.params.gust_amplitude = 3.0;
    other.params.uav_mass = 6.5;
    other.op.wind_speed = 7.0;
    let fmu = uav_fmu();
    let alone_a = run(&case.initialized(&fmu, "a", 0.0, None), 0.0, 40, 0.05);
    let alone_b = run(&other.initialized(&fmu, "b", 0.0, None), 0.0, 40, 0.05);
    assert_ne!(
        alone_a, alone_b,
        "the two cases must differ for the test to mean something"
    );
    let (a, b) = (
        case.initialized(&fmu, "a", 0.0, None),
        other.initialized(&fmu, "b", 0.0, None),
    );
    let mut t = 0.0;
    for step in 0..40 {
        assert_eq!(a.do_step(t, 0.05), OK);
        assert_eq!(b.do_step(t, 0.05), OK);
        t += 0.05;
        assert_eq!(outputs_of(&a), alone_a[step]);
        assert_eq!(outputs_of(&b), alone_b[step]);
    }
}

#[test]
fn start_time_open_end_and_inexact_communication_points() {
    let Some(case) = runnable_case() else { return };
    let fmu = uav_fmu();
    let inst = case.initialized(&fmu, "times", 10.0, None);
    // fmpy-style accumulated times: 10.1, 10.2 + rounding, ...
    let mut t = 10.0f64;
    for _ in 0..10 {
        assert_eq!(inst.do_step(t, 0.1), OK, "{:?}", inst.take_log());
        t += 0.1;
    }
    let (s, last) = inst.real_status(LAST_SUCCESSFUL_TIME);
    assert_eq!(s, OK);
    assert!((last - 11.0).abs() < 1e-12, "{last}");
    // A step that is not a multiple of the solver step lands exactly on t + h.
    assert_eq!(inst.do_step(last, 0.0123), OK);
    assert_eq!(inst.real_status(LAST_SUCCESSFUL_TIME).1, last + 0.0123);
    // Wrong communication point, zero, negative and non-finite steps are refused.
    let now = last + 0.0123;
    assert_eq!(inst.do_step(now + 1e-3, 0.1), ERROR);
    assert_eq!(inst.do_step(now, 0.0), ERROR);
    assert_eq!(inst.do_step(now, -0.1), ERROR);
    assert_eq!(inst.do_step(now, f64::NAN), ERROR);
    assert_eq!(
        inst.do_step(now, 1e300),
        ERROR,
        "a huge step is refused, not run for ages"
    );
    assert!(inst.logged("per DoStep call"));
    assert_eq!(inst.do_step(now, 0.1), OK, "refused steps changed nothing");
    // With a stop time, a step beyond it is refused.
    let bounded = case.initialized(&fmu, "stop", 0.0, Some(0.2));
    assert_eq!(bounded.do_step(0.0, 0.2), OK);
    assert_eq!(bounded.do_step(0.2, 0.1), ERROR);
    assert!(bounded.logged("passes stopTime"));
}

#[test]
fn parameters_after_initialization_fixed_refused_tunable_accepted() {
    let Some(case) = runnable_case() else { return };
    let fmu = uav_fmu();
    let inst = case.initialized(&fmu, "tune", 0.0, None);
    assert_eq!(inst.set_real(&[vr("cable_length")], &[150.0]), ERROR);
    assert!(inst.logged("fixed parameter"));
    assert_eq!(inst.set_integer(&[vr("lumped_segments")], &[10]), ERROR);
    let reference = case.initialized(&fmu, "ref", 0.0, None);
    assert_eq!(inst.set_real(&[vr("gust_amplitude")], &[12.0]), OK);
    let tuned = run(&inst, 0.0, 20, 0.1);
    let plain = run(&reference, 0.0, 20, 0.1);
    assert_ne!(
        tuned, plain,
        "the tunable gust amplitude changed the response"
    );
    assert_eq!(inst.get_real(&[vr("gust_amplitude")]), (OK, vec![12.0]));
}

#[test]
fn numerical_failure_discards_the_step_and_keeps_the_last_good_state() {
    let case = diverging_case(); // leaves the Galerkin model's validity domain at t ≈ 5.5 s
    let fmu = uav_fmu();
    let inst = case.initialized(&fmu, "blowup", 0.0, None);
    let before = outputs_of(&inst);
    let mut saved: *mut c_void = null_mut();
    assert_eq!(inst.get_fmu_state(&mut saved), OK);
    assert_eq!(inst.do_step(0.0, DIVERGING_STEP), DISCARD);
    assert!(inst.logged("discarded"), "{:?}", inst.take_log());
    assert_eq!(
        outputs_of(&inst),
        before,
        "state of the last good point kept"
    );
    assert_eq!(inst.real_status(LAST_SUCCESSFUL_TIME), (OK, 0.0));
    assert_eq!(inst.boolean_status(TERMINATED), (OK, 1));
    assert_eq!(inst.do_step(0.0, 1.0), ERROR, "no step in step failed");
    assert_eq!(inst.set_fmu_state(saved), OK);
    assert_eq!(inst.boolean_status(TERMINATED), (OK, 0));
    assert_eq!(
        inst.do_step(0.0, DIVERGING_STEP),
        DISCARD,
        "restored to step complete: may step again"
    );
    assert_eq!(inst.terminate(), OK);
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.setup(0.0, None), OK);
}

/// The excursion of [`diverging_case`] is over by 20 s (the cable strain is back inside the
/// Galerkin bound), yet one step from 0 to 20 s is discarded as the short steps are: the validity
/// domain is checked along the way, not only at the communication point.
#[test]
fn an_excursion_out_of_the_validity_domain_is_caught_inside_a_long_step() {
    let case = diverging_case();
    let fmu = uav_fmu();
    let inst = case.initialized(&fmu, "long step", 0.0, None);
    assert_eq!(inst.do_step(0.0, 20.0), DISCARD, "{:?}", inst.take_log());
    assert!(inst.logged("strain"), "{:?}", inst.take_log());
    // Steps of 1 s are discarded at the first one that crosses the excursion, not later.
    let inst = case.initialized(&fmu, "short steps", 0.0, None);
    let mut t = 0.0;
    while inst.do_step(t, 1.0) == OK {
        t += 1.0;
    }
    assert!((5.0..8.0).contains(&t), "discarded at the step from {t} s");
}

#[test]
fn galerkin_with_table_1_rotor_speeds_is_refused_with_advice() {
    let galerkin = Parameters {
        tether_model: tether_model::TetherKind::Galerkin,
        ..Parameters::default()
    };
    let suspended = tether_model::OperatingPoint {
        wind_speed: 5.0,
        rotor_speeds: [555.0; 4],
        wind_direction: 0.0,
    };
    if build_simulation(&galerkin, &suspended, 0.0).is_err() {
        eprintln!("SKIPPED: the Galerkin model is not implemented yet");
        return;
    }
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "unphysical", guid());
    assert_eq!(inst.set_integer(&[vr("tether_model")], &[2]), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.exit_init(), ERROR);
    assert!(inst.logged("unphysical") && inst.logged("set tether_model = 1 (lumped)"));
    assert_eq!(inst.do_step(0.0, 0.1), ERROR, "in state error");
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.set_integer(&[vr("tether_model")], &[2]), OK);
    assert_eq!(
        inst.set_boolean(&[vr("allow_unphysical_statics")], &[1]),
        OK
    );
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());
    assert_eq!(inst.get_boolean(&[vr("static_physical")]), (OK, vec![0]));
}

/// A lumped cable too stiff for RK4's solver step (9 m in 20 segments at the default 0.0025 s) is
/// refused at initialization with the parameter, its value and the largest stable step; that step
/// then runs. Under the default (automatic, implicit for the lumped model) the same cable runs at
/// the default settings.
#[test]
fn an_unstable_lumped_solver_step_is_refused_with_the_largest_stable_step() {
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "stiff", guid());
    assert_eq!(inst.set_real(&[vr("cable_length")], &[9.0]), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());
    assert_eq!(inst.do_step(0.0, 1.0), OK, "{:?}", inst.take_log());
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.set_real(&[vr("cable_length")], &[9.0]), OK);
    assert_eq!(inst.set_integer(&[vr("integrator")], &[1]), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.exit_init(), ERROR);
    let log = inst.take_log();
    let message = log
        .iter()
        .map(|r| r.message.as_str())
        .find(|m| m.contains("solver_step = 0.0025"))
        .unwrap_or_else(|| panic!("no solver_step message: {log:?}"));
    assert!(message.contains("lumped_segments = 20"), "{message}");
    // "<= 1.234e-3 for ...": the largest stable step, parsed from the message, works.
    let limit: f64 = message
        .split("<= ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|x| x.parse().ok())
        .unwrap_or_else(|| panic!("no limit in {message}"));
    assert!(limit > 1e-5 && limit < 0.0025, "{limit}");
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.set_real(&[vr("cable_length")], &[9.0]), OK);
    assert_eq!(inst.set_integer(&[vr("integrator")], &[1]), OK);
    // The printed limit itself (rounded toward the allowed side) is accepted (C38).
    assert_eq!(inst.set_real(&[vr("solver_step")], &[limit]), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());
    assert_eq!(inst.do_step(0.0, 1.0), OK, "{:?}", inst.take_log());
}

fn bits_text(rows: &[Vec<f64>]) -> String {
    rows.iter()
        .map(|r| {
            r.iter()
                .map(|v| format!("{:016x}", v.to_bits()))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn a_state_serialized_here_continues_bit_for_bit_in_another_process() {
    let Some(case) = runnable_case() else { return };
    let fmu = uav_fmu();
    let a = case.initialized(&fmu, "parent", 0.0, None);
    run(&a, 0.0, 10, 0.1);
    let mut saved: *mut c_void = null_mut();
    assert_eq!(a.get_fmu_state(&mut saved), OK);
    let (status, bytes) = a.serialize(saved);
    assert_eq!(status, OK);
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let (state_file, output_file) = (dir.join("fmu_state.bin"), dir.join("fmu_state_outputs.txt"));
    std::fs::write(&state_file, &bytes).unwrap();
    let _ = std::fs::remove_file(&output_file);
    let uninterrupted = run(&a, 1.0, 10, 0.1);
    common::run_child_test(
        "simulation::serialized_state_child",
        &[
            ("FMU_STATE_FILE", &state_file),
            ("FMU_OUTPUT_FILE", &output_file),
        ],
    );
    assert_eq!(
        std::fs::read_to_string(&output_file).unwrap(),
        bits_text(&uninterrupted)
    );
}

/// Run by the test above in a child process: deserializes the state file and continues 1 s.
#[test]
#[ignore = "run by a_state_serialized_here_continues_bit_for_bit_in_another_process"]
fn serialized_state_child() {
    let (Ok(state_file), Ok(output_file)) = (
        std::env::var("FMU_STATE_FILE"),
        std::env::var("FMU_OUTPUT_FILE"),
    ) else {
        panic!("serialized_state_child is run by its parent test only");
    };
    let bytes = std::fs::read(state_file).unwrap();
    let fmu = uav_fmu();
    let b = Instance::new(&fmu, "child", guid());
    let mut state = null_mut();
    assert_eq!(b.deserialize(&bytes, &mut state), OK, "{:?}", b.take_log());
    assert_eq!(b.set_fmu_state(state), OK);
    std::fs::write(output_file, bits_text(&run(&b, 1.0, 10, 0.1))).unwrap();
}

#[test]
fn calculated_parameters_depend_only_on_their_declared_knowns() {
    let Some(case) = runnable_case() else { return };
    let fmu = uav_fmu();
    let statics: Vec<u32> = tethered_uav_fmu::variables::STATICS
        .iter()
        .filter(|s| s.unit.is_some())
        .map(|s| vr(s.name))
        .collect();
    let read = |changes: &dyn Fn(&Instance)| {
        let inst = Instance::new(&fmu, "statics", guid());
        case.apply(&inst);
        changes(&inst);
        assert_eq!(inst.enter_init(), OK);
        let (s, v) = inst.get_real(&statics);
        assert_eq!(s, OK, "{:?}", inst.take_log());
        v
    };
    let base = read(&|_| {});
    // Not declared: the gust and the integration step.
    let undeclared = read(&|i| {
        let r = [
            vr("gust_amplitude"),
            vr("gust_period"),
            vr("gust_start"),
            vr("solver_step"),
        ];
        assert_eq!(i.set_real(&r, &[9.0, 2.0, 1.0, 0.001]), OK);
        assert_eq!(i.set_integer(&[vr("gust_mode")], &[2]), OK);
    });
    assert_eq!(undeclared, base);
    // Declared: a physical parameter and an input.
    assert_ne!(
        read(&|i| assert_eq!(i.set_real(&[vr("uav_mass")], &[6.0]), OK)),
        base
    );
    assert_ne!(
        read(&|i| assert_eq!(i.set_real(&[vr("wind_speed")], &[6.0]), OK)),
        base
    );
    let table = <tethered_uav_fmu::TetheredUav as fmi_shell::FmuModel>::variables();
    let declared = &table
        .iter()
        .find(|v| v.name == "static_top_tension")
        .unwrap()
        .initial_dependencies;
    assert!(declared.iter().any(|d| d.name == "uav_mass"));
    assert!(!declared
        .iter()
        .any(|d| d.name == "gust_amplitude" || d.name == "solver_step"));
}
