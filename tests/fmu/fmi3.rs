//! The whole-FMU checks of the FMI 3.0 front (docs/model.md §13, checks C55, C57, C59) through the
//! small FMI 3.0 host of `fmi_host::fmi3`: the FMI 3.0 instance steps to the same bits as the FMI
//! 2.0 one; FMU states and their serialization round-trip; bad requests are refused with a message
//! that names the thing and its allowed values, the fix then works and the instance stays usable;
//! adjoint and directional derivatives agree; an instance refuses the other standard's functions
//! (C75). The shared whole-FMU checks on this front are in `tests/fmu/checks.rs` (C74).

use crate::common;

use common::uav::{guid, inputs, real_outputs, vr};
use common::{Instance, ERROR, OK};
use fmi_host::fmi3::{Fmu3, Instance3Handle};
use std::sync::Arc;
use tether_model::numerics::math;
use tethered_uav_fmu::variables_fmi3::{CABLE_POINTS_VR, CABLE_X_VR};

fn token() -> String {
    fmi_shell::fmi3::lifecycle::description::<tethered_uav_fmu::TetheredUav>().guid
}

fn fmu3() -> Arc<Fmu3> {
    Fmu3::load(&common::library_path()).expect("the library exports the FMI 3.0 API")
}

fn instance3(fmu: &Arc<Fmu3>) -> Instance3Handle {
    Instance3Handle::new(fmu, "uav3", &token(), false)
        .0
        .expect("fmi3InstantiateCoSimulation returned NULL")
}

fn outputs3(i: &Instance3Handle) -> Vec<f64> {
    let vrs: Vec<u32> = real_outputs().iter().map(|(v, _)| *v).collect();
    let (s, y) = i.get_float64(&vrs, vrs.len());
    assert_eq!(s, OK, "{:?}", i.take_log());
    y
}

/// C55 in Rust: 3 s of a varying wind, step 0.01 s: every Real output of the FMI 3.0 instance
/// equals the FMI 2.0 instance's to the bit, and fmi3DoStep reports no event, no early return and
/// the end of the step as the last successful time.
#[test]
fn fmi3_instance_steps_to_the_fmi2_bits() {
    let two = Instance::new(&common::uav_fmu(), "uav2", guid());
    let fmu = fmu3();
    let three = instance3(&fmu);
    assert_eq!(two.setup(0.0, Some(10.0)), OK);
    assert_eq!(two.enter_init(), OK);
    assert_eq!(three.enter_init(0.0, Some(10.0)), OK);
    assert_eq!((two.exit_init(), three.exit_init()), (OK, OK));
    let h = 0.01;
    let wind = [inputs()[0]];
    for k in 0..300 {
        let t = k as f64 * h;
        let w = 5.0 + 3.0 * math::sin(0.7 * t);
        assert_eq!(
            (two.set_real(&wind, &[w]), three.set_float64(&wind, &[w])),
            (OK, OK)
        );
        assert_eq!(two.do_step(t, h), OK);
        let (s, out) = three.do_step(t, h);
        assert_eq!(s, OK);
        assert!(!out.event_handling_needed && !out.early_return && !out.terminate);
        assert_eq!(out.last_successful_time, t + h);
        if k % 50 == 49 {
            let (_, y2) = two.get_real(&real_outputs().iter().map(|(v, _)| *v).collect::<Vec<_>>());
            common::uav::assert_bits_equal(&outputs3(&three), &y2, &format!("t = {}", t + h));
        }
    }
}

/// FMU states and serialization: a state saved at 1 s, serialized and deserialized into a fresh
/// handle, restored after 1 s more, replays the next second to the same bits; an FMI 2.0
/// serialization (another identifier in its frame) is refused.
#[test]
fn fmi3_fmu_states_serialize_and_replay() {
    let fmu = fmu3();
    let i = instance3(&fmu);
    assert_eq!((i.enter_init(0.0, None), i.exit_init()), (OK, OK));
    let h = 0.05;
    for k in 0..20 {
        assert_eq!(i.do_step(k as f64 * h, h).0, OK);
    }
    let mut state = std::ptr::null_mut();
    assert_eq!(i.get_fmu_state(&mut state), OK);
    let (s, bytes) = i.serialize(state);
    assert_eq!(s, OK);
    let mut restored = std::ptr::null_mut();
    assert_eq!(i.deserialize(&bytes, &mut restored), OK);
    let run = |from: usize| {
        for k in from..from + 20 {
            assert_eq!(i.do_step(k as f64 * h, h).0, OK);
        }
        let (_, shape) = i.get_float64(&[CABLE_X_VR, CABLE_X_VR + 1], 42);
        (outputs3(&i), shape)
    };
    let first = run(20);
    assert_eq!(i.set_fmu_state(restored), OK);
    let again = run(20);
    common::uav::assert_bits_equal(&again.0, &first.0, "replayed outputs");
    common::uav::assert_bits_equal(&again.1, &first.1, "replayed cable shape");
    assert_eq!(i.free_fmu_state(&mut state), OK);
    assert_eq!(i.free_fmu_state(&mut restored), OK);
    assert!(restored.is_null());

    let two = Instance::new(&common::uav_fmu(), "uav2", guid());
    let mut s2 = std::ptr::null_mut();
    assert_eq!(two.get_fmu_state(&mut s2), OK);
    let (_, fmi2_bytes) = two.serialize(s2);
    let mut refused = std::ptr::null_mut();
    assert_eq!(i.deserialize(&fmi2_bytes, &mut refused), ERROR);
    assert!(refused.is_null());
}

/// Bad requests: each refused with what it was, what is allowed and what to do; the fix works.
#[test]
fn fmi3_refuses_bad_requests_naming_the_fix() {
    let fmu = fmu3();
    let (none, log) = Instance3Handle::new(&fmu, "u", guid(), false);
    assert!(none.is_none());
    assert!(log
        .iter()
        .any(|r| r.message.contains("does not match") && r.message.contains(&token())));
    let (none, log) = Instance3Handle::new(&fmu, "u", &token(), true);
    assert!(none.is_none());
    assert!(log
        .iter()
        .any(|r| r.message.contains("eventModeUsed = false")));

    let i = instance3(&fmu);
    assert_eq!(i.do_step(0.0, 0.1).0, ERROR);
    assert!(i.logged("illegal call sequence: fmi3DoStep is not allowed in state 'instantiated'"));
    // The structural parameter: range, Configuration Mode, and never after initialization.
    assert_eq!(i.enter_configuration(), OK);
    assert_eq!(i.set_uint64(&[CABLE_POINTS_VR], &[1]), ERROR);
    assert!(i.logged("cable_points = 1 is out of range: allowed >= 2 and <= 100001"));
    assert_eq!(i.set_float64(&[inputs()[0]], &[6.0]), ERROR);
    assert!(i.logged("only structural parameters"));
    assert_eq!(i.set_uint64(&[CABLE_POINTS_VR], &[5]), OK);
    assert_eq!(i.get_uint64(&[CABLE_POINTS_VR]), (OK, vec![5]));
    assert_eq!(i.exit_configuration(), OK);
    assert_eq!((i.enter_init(0.0, None), i.exit_init()), (OK, OK));
    assert_eq!(i.set_uint64(&[CABLE_POINTS_VR], &[9]), ERROR);
    assert!(i.logged("settable only before fmi3EnterInitializationMode"));
    // nValues must be what the arrays hold.
    assert_eq!(i.get_float64(&[CABLE_X_VR], 21).0, ERROR);
    assert!(
        i.logged("nValues = 21, but the value references given to fmi3GetFloat64 hold 5 values")
    );
    let (s, x) = i.get_float64(&[CABLE_X_VR, vr("uav_x")], 6);
    assert_eq!(s, OK);
    assert_eq!((x[0], x[4]), (0.0, x[5]), "anchor first, UAV last");
    // Types and features the FMU does not have.
    assert_eq!(i.get_float32(&[vr("uav_x")]), ERROR);
    assert!(i.logged("is not a Float32 variable of this FMU (it has none)"));
    assert_eq!(i.enter_event_mode(), ERROR);
    assert!(i.logged("no Event Mode (hasEventMode = false)"));
    // The instance goes on after every refusal.
    assert_eq!(i.do_step(0.0, 0.1).0, OK);
    assert_eq!(i.get_boolean(&[vr("cable_slack")]), (OK, vec![0]));
    assert_eq!(i.get_int32(&[vr("tether_model")]), (OK, vec![1]));
    assert_eq!(
        i.set_int32(&[vr("tether_model")], &[2]),
        ERROR,
        "fixed after initialization"
    );
    // Model Exchange is refused at instantiation.
    let name = std::ffi::CString::new("me").unwrap();
    // SAFETY: a NULL logger is allowed; the strings live for the call.
    let me = unsafe {
        (fmu.f.fmi3InstantiateModelExchange)(
            name.as_ptr(),
            name.as_ptr(),
            std::ptr::null(),
            0,
            0,
            std::ptr::null_mut(),
            None,
        )
    };
    assert!(me.is_null());
}

/// Adjoint derivatives are the transposed directional ones (seedᵀ J = (Jᵀ seed)ᵀ), output
/// derivatives are those of the FMI 2.0 front, and the dependencies are ModelStructure's.
#[test]
fn fmi3_derivatives_agree_with_each_other_and_fmi2() {
    let fmu = fmu3();
    let i = instance3(&fmu);
    assert_eq!((i.enter_init(0.0, None), i.exit_init()), (OK, OK));
    for k in 0..40 {
        assert_eq!(i.do_step(k as f64 * 0.05, 0.05).0, OK);
    }
    let unknowns = [vr("top_tension"), vr("lift"), vr("total_wind_speed")];
    let knowns = inputs();
    let mut jacobian = Vec::new();
    for known in knowns {
        let (s, column) = i.derivative(false, &unknowns, &[known], &[1.0], unknowns.len());
        assert_eq!(s, OK);
        jacobian.push(column);
    }
    let seed = [0.5, -2.0, 1.25];
    let (s, adjoint) = i.derivative(true, &unknowns, &knowns, &seed, knowns.len());
    assert_eq!(s, OK);
    for j in 0..knowns.len() {
        let expected: f64 = (0..unknowns.len()).map(|r| seed[r] * jacobian[j][r]).sum();
        assert!(
            (adjoint[j] - expected).abs() <= 1e-12 * expected.abs().max(1.0),
            "{j}"
        );
    }
    assert!(
        jacobian[0][2] > 0.9,
        "∂total_wind/∂wind ≈ 1: {}",
        jacobian[0][2]
    );
    assert_eq!(
        i.derivative(false, &unknowns, &knowns, &seed, 3).0,
        ERROR,
        "nSeed ≠ nKnowns"
    );

    let two = Instance::new(&common::uav_fmu(), "uav2", guid());
    assert_eq!(
        (two.setup(0.0, None), two.enter_init(), two.exit_init()),
        (OK, OK, OK)
    );
    for k in 0..40 {
        assert_eq!(two.do_step(k as f64 * 0.05, 0.05), OK);
    }
    let outs = [vr("uav_x"), vr("uav_y")];
    let (_, d2) = two.output_derivatives(&outs, &[1, 1]);
    assert_eq!(i.output_derivatives(&outs), (OK, d2));
    let md = tethered_uav_fmu::tethered_uav_model_description_fmi3();
    let line = md
        .lines()
        .find(|l| l.contains(&format!("<Output valueReference=\"{}\"", vr("top_tension"))))
        .expect("top_tension in ModelStructure");
    let declared = line
        .split("dependencies=\"")
        .nth(1)
        .and_then(|r| r.split('"').next())
        .map_or(0, |d| d.split_whitespace().count());
    assert_eq!(i.number_of_dependencies(vr("top_tension")), (OK, declared));
    assert!(declared > 0);
}

fn attribute_of(xml: &str, attribute: &str) -> String {
    xml.split(&format!(" {attribute}=\""))
        .nth(1)
        .and_then(|rest| rest.split('"').next())
        .unwrap_or_else(|| panic!("no {attribute}"))
        .to_string()
}

fn controller_vr(xml: &str, name: &str) -> u32 {
    let tag = xml
        .split('<')
        .find(|t| t.contains(&format!("name=\"{name}\"")))
        .unwrap_or_else(|| panic!("no {name}"));
    attribute_of(&format!(" {tag}"), "valueReference")
        .parse()
        .unwrap()
}

/// The controller FMU's FMI 3.0 front steps to its FMI 2.0 bits too (5 s of a height that drops
/// and recovers), from its committed descriptions (this crate cannot link the controller's rlib).
#[test]
fn controller_fmi3_steps_to_the_fmi2_bits() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let read = |p: &str| std::fs::read_to_string(root.join(p)).unwrap();
    let xml2 = read("crates/tether-controller/modelDescription/modelDescription.xml");
    let xml3 = read("crates/tether-controller/modelDescription/fmi3/modelDescription.xml");
    let library = fmi_host::cdylib_beside_executable("tether_controller");
    let two = Instance::new(
        &fmi_host::Fmu::load(&library).unwrap(),
        "c2",
        &attribute_of(&xml2, "guid"),
    );
    let fmu = Fmu3::load(&library).unwrap();
    let three = Instance3Handle::new(
        &fmu,
        "c3",
        &attribute_of(&xml3, "instantiationToken"),
        false,
    )
    .0
    .expect("the controller instantiates through FMI 3.0");
    let height = [controller_vr(&xml2, "uav_height")];
    assert_eq!(
        height[0],
        controller_vr(&xml3, "uav_height"),
        "same value references"
    );
    let rotors: Vec<u32> = (1..=4)
        .map(|i| controller_vr(&xml2, &format!("rotor_speed_{i}")))
        .collect();
    assert_eq!((two.setup(0.0, None), two.enter_init()), (OK, OK));
    assert_eq!(three.enter_init(0.0, None), OK);
    assert_eq!((two.exit_init(), three.exit_init()), (OK, OK));
    let mut moved = 0.0f64;
    for k in 0..500 {
        let t = k as f64 * 0.01;
        let y = 40.0 - 2.0 * math::sin(0.8 * t);
        assert_eq!(
            (
                two.set_real(&height, &[y]),
                three.set_float64(&height, &[y])
            ),
            (OK, OK)
        );
        assert_eq!((two.do_step(t, 0.01), three.do_step(t, 0.01).0), (OK, OK));
        let (_, a) = two.get_real(&rotors);
        let (s, b) = three.get_float64(&rotors, 4);
        assert_eq!(s, OK);
        common::uav::assert_bits_equal(&b, &a, &format!("t = {}", t + 0.01));
        moved = moved.max((a[0] - a[1]).abs().max((a[0] - 482.0).abs()));
    }
    assert!(moved > 1.0, "the controller acted: {moved}");
}

/// C75: an instance answers only its own standard's functions. An FMI 2.0 handle passed to fmi3
/// functions (and an FMI 3.0 handle to fmi2 ones) is refused with fmi*Error and a message through
/// that instance's logger saying what it is and what to call; the wrong front's free does not free
/// it, and it then runs through its own front as if nothing had happened.
#[test]
fn c75_an_instance_refuses_the_other_standards_functions() {
    let fmu2 = common::uav_fmu();
    let fmu = fmu3();
    let two = Instance::new(&fmu2, "uav2", guid());
    // SAFETY: a live instance of this library; the functions only read its tag, then refuse.
    let status = unsafe { (fmu.f.fmi3EnterInitializationMode)(two.c, 0, 0.0, 0.0, 0, 0.0) };
    assert_eq!(status, ERROR);
    let expected = "fmi3EnterInitializationMode: this is an FMI 2.0 instance (from fmi2Instantiate), \
                    not an FMI 3.0 instance (from fmi3InstantiateCoSimulation): call the fmi2* functions on it";
    assert!(two.logged(expected), "{:?}", two.take_log());
    // SAFETY: as above; the refusal leaves the instance allocated (freed by `two`'s drop).
    unsafe { (fmu.f.fmi3FreeInstance)(two.c) };
    assert!(two.logged("fmi3FreeInstance: this is an FMI 2.0 instance"));
    assert_eq!(two.setup(0.0, None), OK);
    assert_eq!((two.enter_init(), two.exit_init()), (OK, OK));
    assert_eq!(two.do_step(0.0, 0.05), OK);

    let three = instance3(&fmu);
    // SAFETY: a live instance of this library, as above.
    let status = unsafe { (fmu2.f.fmi2EnterInitializationMode)(three.c) };
    assert_eq!(status, ERROR);
    assert!(
        three.logged("fmi2EnterInitializationMode: this is an FMI 3.0 instance (from fmi3InstantiateCoSimulation), not an FMI 2.0 instance (from fmi2Instantiate): call the fmi3* functions on it"),
        "{:?}",
        three.take_log()
    );
    // SAFETY: as above.
    unsafe { (fmu2.f.fmi2FreeInstance)(three.c) };
    assert!(three.logged("fmi2FreeInstance: this is an FMI 3.0 instance"));
    assert_eq!((three.enter_init(0.0, None), three.exit_init()), (OK, OK));
    assert_eq!(three.do_step(0.0, 0.05).0, OK);
    let mut y2 = two.get_real(&[vr("uav_y")]).1;
    y2.extend(three.get_float64(&[vr("uav_y")], 1).1);
    assert_eq!(y2[0].to_bits(), y2[1].to_bits(), "both ran the same step");
}

/// C163 (issue 29 item 6): a deserialized FMU state from an instance with cable_points = 41 is
/// refused by fmi3SetFMUState in Step Mode of one with 21, naming the structural parameter and
/// both values; the instance is unchanged and steps on. Before initialization it is restored.
/// A day in one fmi3DoStep runs with the adaptive default (refused for RK4 naming the integrator
/// and both functions), and a step of 5e-324 s works.
#[test]
fn c163_a_restored_state_cannot_change_a_structural_parameter_and_steps_work_at_the_edges() {
    let fmu = fmu3();
    let wide = instance3(&fmu);
    assert_eq!(wide.enter_configuration(), OK);
    assert_eq!(wide.set_uint64(&[CABLE_POINTS_VR], &[41]), OK);
    assert_eq!(wide.exit_configuration(), OK);
    assert_eq!((wide.enter_init(0.0, None), wide.exit_init()), (OK, OK));
    assert_eq!(wide.do_step(0.0, 0.5).0, OK);
    let mut saved = std::ptr::null_mut();
    assert_eq!(wide.get_fmu_state(&mut saved), OK);
    let (_, bytes) = wide.serialize(saved);

    let i = instance3(&fmu);
    assert_eq!((i.enter_init(0.0, None), i.exit_init()), (OK, OK));
    assert_eq!(i.do_step(0.0, 0.5).0, OK);
    let before = outputs3(&i);
    let mut restored = std::ptr::null_mut();
    assert_eq!(i.deserialize(&bytes, &mut restored), OK);
    assert_eq!(i.set_fmu_state(restored), ERROR);
    assert!(i.logged("fmi3SetFMUState refused"), "{:?}", i.take_log());
    assert!(i.logged("cable_points = 41, this instance cable_points = 21"));
    assert_eq!(i.get_uint64(&[CABLE_POINTS_VR]), (OK, vec![21]));
    common::uav::assert_bits_equal(&outputs3(&i), &before, "unchanged after the refusal");
    // the edges of the communication step
    assert_eq!(i.do_step(0.5, 5e-324).0, OK);
    assert_eq!(i.do_step(0.5, 86_400.0).0, OK, "{:?}", i.take_log());
    // before initialization the configuration comes with the state
    let fresh = instance3(&fmu);
    let mut again = std::ptr::null_mut();
    assert_eq!(fresh.deserialize(&bytes, &mut again), OK);
    assert_eq!(fresh.set_fmu_state(again), OK);
    assert_eq!(fresh.get_uint64(&[CABLE_POINTS_VR]), (OK, vec![41]));

    let rk4 = instance3(&fmu);
    assert_eq!(rk4.set_int32(&[vr("integrator")], &[1]), OK);
    assert_eq!((rk4.enter_init(0.0, None), rk4.exit_init()), (OK, OK));
    assert_eq!(rk4.do_step(0.0, 86_400.0).0, ERROR);
    assert!(rk4.logged("RK4 solver steps of solver_step = 0.0025 s (integrator = 1)"));
    assert!(rk4.logged("fmi3DoStep"));
    let tiny = instance3(&fmu);
    assert_eq!((tiny.enter_init(0.0, None), tiny.exit_init()), (OK, OK));
    assert_eq!(tiny.do_step(0.0, 5e-324).0, OK, "{:?}", tiny.take_log());
    assert_eq!(tiny.do_step(5e-324, 0.1).0, OK, "{:?}", tiny.take_log());
    assert_eq!(wide.free_fmu_state(&mut saved), OK);
    assert_eq!(i.free_fmu_state(&mut restored), OK);
    assert_eq!(fresh.free_fmu_state(&mut again), OK);
}
