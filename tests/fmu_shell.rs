//! The FMI shell through the shared library, in the states reachable without a tether model:
//! instantiation checks, null pointers, illegal call sequences, bad values, logging, FMU states and
//! their serialization before initialization.

mod common;

use common::uav::{guid, inputs, vr};
use common::*;
use std::ffi::{c_void, CStr};
use std::ptr::null_mut;

fn options<'a>(name: Option<&'a str>, guid: Option<&'a str>) -> InstantiateOptions<'a> {
    InstantiateOptions {
        name,
        fmu_type: CO_SIMULATION,
        guid,
        resource_location: None,
        with_logger: true,
        logging_on: false,
    }
}

#[test]
fn all_34_functions_are_exported_and_report_the_version() {
    let fmu = uav_fmu();
    assert_eq!(FUNCTION_NAMES.len(), 34);
    // SAFETY: static strings of the library.
    unsafe {
        assert_eq!(CStr::from_ptr((fmu.f.fmi2GetVersion)()).to_str(), Ok("2.0"));
        assert_eq!(
            CStr::from_ptr((fmu.f.fmi2GetTypesPlatform)()).to_str(),
            Ok("default")
        );
    }
}

#[test]
fn bad_instantiations_are_refused_and_a_good_one_works_afterwards() {
    let fmu = uav_fmu();
    let (inst, log) = Instance::new_with(&fmu, options(Some("a"), Some("{wrong}")));
    assert!(inst.is_none());
    assert!(
        log.iter()
            .any(|r| r.status == ERROR && r.message.contains("GUID '{wrong}'")),
        "{log:?}"
    );
    let mut me = options(Some("a"), Some(guid()));
    me.fmu_type = 0;
    let (inst, log) = Instance::new_with(&fmu, me);
    assert!(inst.is_none());
    assert!(
        log.iter().any(|r| r.message.contains("fmuType 0")),
        "{log:?}"
    );
    for name in [None, Some("")] {
        let (inst, log) = Instance::new_with(&fmu, options(name, Some(guid())));
        assert!(inst.is_none());
        assert!(
            log.iter().any(|r| r.message.contains("instance name")),
            "{log:?}"
        );
    }
    let mut no_logger = options(Some("a"), Some(guid()));
    no_logger.with_logger = false;
    assert!(Instance::new_with(&fmu, no_logger).0.is_none());
    let name = std::ffi::CString::new("a").unwrap();
    let g = std::ffi::CString::new(guid()).unwrap();
    // SAFETY: valid strings; the callback structure is NULL on purpose.
    let c = unsafe {
        (fmu.f.fmi2Instantiate)(
            name.as_ptr(),
            CO_SIMULATION,
            g.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null(), "NULL callback functions are refused");
    let (good, _) = Instance::new_with(&fmu, options(Some("good"), Some(guid())));
    let good = good.expect("a correct fmi2Instantiate after refused ones");
    assert_eq!(good.setup(0.0, None), OK);
    assert_eq!(good.enter_init(), OK);
}

#[test]
fn resource_locations_in_every_spelling_and_null_are_accepted() {
    let fmu = uav_fmu();
    for location in [
        None,
        Some("file:/tmp/x%20y/resources"),
        Some("file:///tmp/x%20y/resources/"),
        Some("file://localhost/tmp/x/resources"),
    ] {
        let mut o = options(Some("r"), Some(guid()));
        o.resource_location = location;
        let (inst, log) = Instance::new_with(&fmu, o);
        assert!(inst.is_some(), "{location:?}");
        assert!(log.iter().all(|r| r.status == OK), "{location:?}: {log:?}");
    }
    let mut o = options(Some("r"), Some(guid()));
    o.resource_location = Some("http://example.invalid/resources");
    let (inst, log) = Instance::new_with(&fmu, o);
    assert!(
        inst.is_some(),
        "an unusable resource URI is ignored, not fatal"
    );
    assert!(log
        .iter()
        .any(|r| r.status == WARNING && r.message.contains("not a file: URI")));
}

#[test]
fn null_instance_and_null_arrays_return_error_without_crashing() {
    let fmu = uav_fmu();
    let f = &fmu.f;
    let vrs = [vr("wind_speed")];
    let mut value = [0.0];
    // SAFETY: the FMU must refuse NULL instance pointers and NULL arrays.
    unsafe {
        assert_eq!((f.fmi2DoStep)(null_mut(), 0.0, 1.0, 1), ERROR);
        assert_eq!(
            (f.fmi2GetReal)(null_mut(), vrs.as_ptr(), 1, value.as_mut_ptr()),
            ERROR
        );
        assert_eq!((f.fmi2Reset)(null_mut()), ERROR);
        assert_eq!((f.fmi2EnterInitializationMode)(null_mut()), ERROR);
        (f.fmi2FreeInstance)(null_mut());
    }
    let inst = Instance::new(&fmu, "nulls", guid());
    inst.enter_init();
    // SAFETY: as above, on a live instance.
    unsafe {
        assert_eq!(
            (f.fmi2GetReal)(inst.c, std::ptr::null(), 1, value.as_mut_ptr()),
            ERROR
        );
        assert_eq!((f.fmi2GetReal)(inst.c, vrs.as_ptr(), 1, null_mut()), ERROR);
        assert_eq!(
            (f.fmi2SetReal)(inst.c, vrs.as_ptr(), 1, std::ptr::null()),
            ERROR
        );
        assert_eq!((f.fmi2GetFMUstate)(inst.c, null_mut()), ERROR);
        assert_eq!((f.fmi2FreeFMUstate)(inst.c, null_mut()), ERROR);
        assert_eq!(
            (f.fmi2DeSerializeFMUstate)(inst.c, std::ptr::null(), 10, null_mut()),
            ERROR
        );
        assert_eq!(
            (f.fmi2SetDebugLogging)(inst.c, 1, 2, std::ptr::null()),
            ERROR
        );
        // Zero-length calls with NULL arrays are fine.
        assert_eq!((f.fmi2GetReal)(inst.c, std::ptr::null(), 0, null_mut()), OK);
    }
    assert!(inst.logged("vr is NULL with length 1"));
    assert_eq!(
        inst.set_real(&vrs, &[7.0]),
        OK,
        "the instance is still usable"
    );
}

#[test]
fn illegal_call_sequences_are_refused_and_name_function_and_state() {
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "seq", guid());
    let mut state: *mut c_void = null_mut();
    type Call<'a> = (&'static str, Box<dyn Fn() -> Status + 'a>);
    let instantiated_illegal: [Call; 7] = [
        ("fmi2DoStep", Box::new(|| inst.do_step(0.0, 0.1))),
        ("fmi2ExitInitializationMode", Box::new(|| inst.exit_init())),
        ("fmi2Terminate", Box::new(|| inst.terminate())),
        (
            "fmi2GetReal",
            Box::new(|| inst.get_real(&[vr("wind_speed")]).0),
        ),
        (
            "fmi2GetRealOutputDerivatives",
            Box::new(|| inst.output_derivatives(&[vr("lift")], &[1]).0),
        ),
        (
            "fmi2GetRealStatus",
            Box::new(|| inst.real_status(LAST_SUCCESSFUL_TIME).0),
        ),
        ("fmi2CancelStep", Box::new(|| inst.cancel_step())),
    ];
    for (name, f) in &instantiated_illegal {
        assert_eq!(f(), ERROR, "{name} in instantiated");
        let log = inst.take_log();
        assert!(
            log.iter()
                .any(|r| r.message.contains("illegal call sequence")
                    && r.message.contains(name)
                    && r.message.contains("'instantiated'")
                    && r.category == "logStatusError"),
            "{name}: {log:?}"
        );
    }
    assert_eq!(
        inst.get_fmu_state(&mut state),
        OK,
        "FMU states are allowed when instantiated"
    );
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(
        inst.setup(0.0, None),
        ERROR,
        "fmi2SetupExperiment in initialization mode"
    );
    assert_eq!(inst.enter_init(), ERROR);
    assert_eq!(inst.do_step(0.0, 0.1), ERROR);
    assert_eq!(inst.terminate(), ERROR);
    assert!(inst.logged("'initialization mode'"));
    // Refused calls changed nothing: the instance is still in initialization mode.
    assert_eq!(inst.get_real(&[vr("wind_speed")]), (OK, vec![5.0]));
    assert_eq!(inst.free_fmu_state(&mut state), OK);
    assert!(state.is_null());
}

#[test]
fn bad_values_are_refused_named_and_leave_the_previous_value() {
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "values", guid());
    assert_eq!(inst.enter_init(), OK);
    let wind = vr("wind_speed");
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300] {
        assert_eq!(inst.set_real(&[wind], &[bad]), ERROR, "{bad}");
        let log = inst.take_log();
        assert!(
            log.iter().any(|r| r.message.contains("wind_speed")
                && r.message.contains(&format!("{bad}"))
                && r.message.contains("<= 200")),
            "{log:?}"
        );
    }
    assert_eq!(inst.get_real(&[wind]), (OK, vec![5.0]));
    // All or nothing: a good first value is not applied when the second is bad.
    let length = vr("cable_length");
    assert_eq!(inst.set_real(&[wind, length], &[7.0, -1.0]), ERROR);
    assert!(inst.logged("cable_length = -1") && inst.logged("> 0"));
    assert_eq!(inst.get_real(&[wind, length]), (OK, vec![5.0, 200.0]));
    assert_eq!(inst.set_integer(&[vr("galerkin_modes")], &[0]), ERROR);
    assert_eq!(inst.set_integer(&[vr("tether_model")], &[3]), ERROR);
    assert!(inst.logged("1 (lumped), 2 (galerkin)"));
    assert_eq!(inst.set_boolean(&[vr("ground_contact")], &[2]), ERROR);
    assert_eq!(
        inst.get_integer(&[vr("tether_model"), vr("galerkin_modes")]),
        (OK, vec![1, 2])
    );
    assert_eq!(inst.get_boolean(&[vr("ground_contact")]), (OK, vec![1]));
    // Outputs and calculated parameters cannot be set; unknown or mistyped references are refused.
    assert_eq!(inst.set_real(&[vr("top_tension")], &[1.0]), ERROR);
    assert!(inst.logged("top_tension (value reference 101) cannot be set: it is an output"));
    assert_eq!(inst.set_real(&[vr("static_top_tension")], &[1.0]), ERROR);
    assert_eq!(inst.set_real(&[9999], &[1.0]), ERROR);
    assert_eq!(
        inst.get_real(&[vr("tether_model")]).0,
        ERROR,
        "an enumeration is not Real"
    );
    assert_eq!(inst.set_integer(&[vr("wind_speed")], &[1]), ERROR);
    // Good values go through.
    assert_eq!(inst.set_real(&[wind, length], &[7.0, 150.0]), OK);
    assert_eq!(inst.get_real(&[wind, length]), (OK, vec![7.0, 150.0]));
}

#[test]
fn input_derivatives_accept_order_1_for_inputs_only() {
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "derivs", guid());
    let u = inputs();
    assert_eq!(
        inst.set_input_derivatives(&u, &[1; 5], &[0.1, 0.0, 0.0, 0.0, 0.0]),
        OK
    );
    assert_eq!(inst.set_input_derivatives(&[u[0]], &[2], &[0.1]), ERROR);
    assert!(inst.logged("order 2") && inst.logged("order 1 only"));
    assert_eq!(
        inst.set_input_derivatives(&[u[0]], &[1], &[f64::NAN]),
        ERROR
    );
    assert_eq!(
        inst.set_input_derivatives(&[vr("cable_length")], &[1], &[1.0]),
        ERROR
    );
    assert!(inst.logged("cable_length is not an input"));
}

#[test]
fn log_messages_reach_the_logger_as_text_with_percent_signs() {
    let fmu = uav_fmu();
    let (inst, log) = Instance::new_with(&fmu, options(Some("%s%n"), Some("%s%n%s%n")));
    assert!(inst.is_none());
    assert!(
        log.iter().any(|r| r.message.contains("GUID '%s%n%s%n'")),
        "{log:?}"
    );
    let inst = Instance::new(&fmu, "%s%n%x", guid());
    assert_eq!(inst.do_step(0.0, 1.0), ERROR);
    let log = inst.take_log();
    assert!(log.iter().all(|r| r.instance == "%s%n%x"), "{log:?}");
}

#[test]
fn debug_logging_categories_switch_event_messages() {
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "dbg", guid());
    assert_eq!(inst.set_debug_logging(true, &["logNoSuchCategory"]), ERROR);
    assert!(inst.logged("unknown log category 'logNoSuchCategory'"));
    assert_eq!(inst.set_debug_logging(true, &["logEvents"]), OK);
    inst.take_log();
    assert_eq!(inst.enter_init(), OK);
    let log = inst.take_log();
    assert!(
        log.iter()
            .any(|r| r.category == "logEvents" && r.message.contains("initialization mode")),
        "{log:?}"
    );
    assert!(!log.iter().any(|r| r.category == "logFmiCalls"), "{log:?}");
    assert_eq!(inst.set_debug_logging(false, &[]), OK);
    assert_eq!(inst.reset(), OK);
    assert!(
        inst.take_log().is_empty(),
        "debug logging off: no event messages"
    );
    assert_eq!(inst.set_debug_logging(true, &["logAll"]), OK);
    inst.take_log();
    assert_eq!(inst.enter_init(), OK);
    assert!(inst
        .take_log()
        .iter()
        .any(|r| r.category == "logFmiCalls" && r.message == "fmi2EnterInitializationMode"));
}

#[test]
fn reset_returns_to_a_fresh_instance() {
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "reset", guid());
    assert_eq!(inst.setup(3.0, Some(10.0)), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(
        inst.set_real(&[vr("cable_length"), vr("wind_speed")], &[120.0, 8.0]),
        OK
    );
    assert_eq!(inst.reset(), OK);
    assert_eq!(
        inst.get_real(&[vr("cable_length")]).0,
        ERROR,
        "instantiated again: no getters"
    );
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(
        inst.get_real(&[vr("cable_length"), vr("wind_speed")]),
        (OK, vec![200.0, 5.0])
    );
}

#[test]
fn fmu_states_before_initialization_save_restore_and_serialize() {
    let fmu = uav_fmu();
    let a = Instance::new(&fmu, "a", guid());
    let length = vr("cable_length");
    assert_eq!(a.set_real(&[length], &[150.0]), OK);
    let mut saved: *mut c_void = null_mut();
    assert_eq!(a.get_fmu_state(&mut saved), OK);
    assert!(!saved.is_null());
    let mut many: Vec<*mut c_void> = Vec::new();
    for i in 0..20 {
        assert_eq!(a.set_real(&[length], &[100.0 + i as f64]), OK);
        let mut s = null_mut();
        assert_eq!(a.get_fmu_state(&mut s), OK);
        many.push(s);
    }
    assert_eq!(a.set_fmu_state(many[5]), OK);
    assert_eq!(a.enter_init(), OK);
    assert_eq!(a.get_real(&[length]), (OK, vec![105.0]));
    assert_eq!(a.set_fmu_state(saved), OK);
    assert_eq!(
        a.enter_init(),
        OK,
        "the snapshot's machine state (instantiated) came back"
    );
    assert_eq!(a.get_real(&[length]), (OK, vec![150.0]));

    let (status, bytes) = a.serialize(saved);
    assert_eq!(status, OK);
    assert_eq!(&bytes[..8], b"FMI2STAT");
    let b = Instance::new(&fmu, "b", guid());
    let mut restored = null_mut();
    assert_eq!(b.deserialize(&bytes, &mut restored), OK);
    assert_eq!(b.set_fmu_state(restored), OK);
    assert_eq!(b.enter_init(), OK);
    assert_eq!(b.get_real(&[length]), (OK, vec![150.0]));

    // Truncated, corrupted and foreign buffers are refused.
    let mut s = null_mut();
    for n in [0, 7, 8, 20, bytes.len() - 1] {
        assert_eq!(
            b.deserialize(&bytes[..n], &mut s),
            ERROR,
            "truncated to {n}"
        );
    }
    let mut corrupted = bytes.clone();
    let middle = corrupted.len() / 2;
    corrupted[middle] ^= 0xff;
    assert_eq!(b.deserialize(&corrupted, &mut s), ERROR);
    assert!(b.logged("checksum"));
    assert!(s.is_null());
    // A handle of another instance, or a freed one, is refused, never dereferenced.
    assert_eq!(b.set_fmu_state(saved), ERROR);
    assert!(b.logged("was not created by this instance"));
    let mut copy = saved;
    assert_eq!(a.free_fmu_state(&mut saved), OK);
    assert_eq!(a.set_fmu_state(copy), ERROR);
    assert_eq!(a.free_fmu_state(&mut copy), ERROR);
    // `many` and `restored` are freed with their instances.
}
