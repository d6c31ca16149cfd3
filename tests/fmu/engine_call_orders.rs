//! The call orders of real engines in initialization mode (docs/model.md §9.12): libcosim sets
//! the parameters, enters initialization mode and reads every variable *before* it sets the
//! inputs' start values. A configuration valid only with those inputs (the Galerkin model at
//! 555 rad/s; at the 482 rad/s start value its cable hangs below the anchor) must survive the
//! reads: provisional values with fmi2Warning, never fmi2Error, and the refusal, if the inputs
//! set next do not make it valid, from ExitInitializationMode.

use crate::common;

use common::uav::{guid, vr};
use common::{uav_fmu, Instance, ERROR, OK};
use fmi_host::fmi3::{Fmu3, Instance3Handle};
use fmi_host::WARNING;
use fmi_shell::FmuModel;
use tethered_uav_fmu::TetheredUav;

const RUNNABLE: f64 = 555.0;

/// Every Real variable's value reference (parameters, inputs, outputs, calculated parameters).
fn real_vrs() -> Vec<u32> {
    TetheredUav::variables()
        .iter()
        .filter(|v| matches!(v.kind, fmi_shell::variables::VariableType::Real { .. }))
        .map(|v| v.value_reference)
        .collect()
}

fn rotor_vrs() -> Vec<u32> {
    (1..=4).map(|i| vr(&format!("rotor_speed_{i}"))).collect()
}

/// libcosim's order through FMI 2.0, with the rotor speeds libcosim would set (`rotors`): the reads
/// before the inputs warn, never fail; the exit succeeds exactly when the inputs make the
/// configuration valid, and names the fix when they do not.
fn libcosim_order_fmi2(rotors: f64) -> (bool, String) {
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "libcosim", guid());
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.set_integer(&[vr("tether_model")], &[2]), OK);
    assert_eq!(inst.enter_init(), OK);
    let vrs = real_vrs();
    let (status, before) = inst.get_real(&vrs);
    assert_eq!(status, WARNING, "provisional reads warn");
    assert!(before.iter().all(|v| v.is_finite()), "{before:?}");
    let log: String = inst.take_log().into_iter().map(|r| r.message).collect();
    assert!(
        log.contains("provisional") && log.contains("rotor_speeds >="),
        "{log}"
    );
    let (status, _) = inst.get_integer(&[vr("tether_model")]);
    assert_eq!(status, OK, "a parameter is no provisional value");
    assert_eq!(inst.set_real(&rotor_vrs(), &[rotors; 4]), OK);
    let exit = inst.exit_init();
    let log: String = inst.take_log().into_iter().map(|r| r.message).collect();
    if exit == OK {
        let (status, after) = inst.get_real(&vrs);
        assert_eq!(status, OK);
        assert_ne!(
            before, after,
            "the values at the inputs set are the real ones"
        );
        for k in 0..20 {
            assert_eq!(
                inst.do_step(0.05 * k as f64, 0.05),
                OK,
                "{:?}",
                inst.take_log()
            );
        }
    } else {
        assert_eq!(exit, ERROR);
    }
    (exit == OK, log)
}

#[test]
fn libcosim_order_runs_the_galerkin_model_at_555_rad_s_fmi2() {
    let (ran, log) = libcosim_order_fmi2(RUNNABLE);
    assert!(ran, "{log}");
    // the inputs set do not make it valid: the exit refuses, naming the fix
    let (ran, log) = libcosim_order_fmi2(482.0);
    assert!(!ran && log.contains("rotor_speeds >="), "{log}");
}

#[test]
fn libcosim_order_runs_the_galerkin_model_at_555_rad_s_fmi3() {
    let fmu = Fmu3::load(&common::library_path()).expect("FMI 3.0 API");
    let token = fmi_shell::fmi3::lifecycle::description::<tethered_uav_fmu::TetheredUav>().guid;
    let inst = Instance3Handle::new(&fmu, "libcosim3", &token, false)
        .0
        .expect("instantiated");
    assert_eq!(inst.set_int32(&[vr("tether_model")], &[2]), OK);
    assert_eq!(inst.enter_init(0.0, None), OK);
    let vrs = real_vrs();
    let (status, values) = inst.get_float64(&vrs, vrs.len());
    assert_eq!(status, WARNING, "{:?}", inst.take_log());
    assert!(values.iter().all(|v| v.is_finite()));
    assert_eq!(inst.set_float64(&rotor_vrs(), &[RUNNABLE; 4]), OK);
    assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());
    let (status, _) = inst.get_float64(&vrs, vrs.len());
    assert_eq!(status, OK);
    for k in 0..20 {
        assert_eq!(
            inst.do_step(0.05 * k as f64, 0.05).0,
            OK,
            "{:?}",
            inst.take_log()
        );
    }
}

/// After a failed exit the instance is in the error state: reads there are refused as before
/// (no provisional values outside initialization mode), and the instance can still be freed.
#[test]
fn reads_after_a_failed_exit_are_refused_not_provisional() {
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "failed", guid());
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.set_integer(&[vr("tether_model")], &[2]), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.exit_init(), ERROR);
    let (status, _) = inst.get_real(&[vr("top_tension")]);
    assert_eq!(status, ERROR);
}
