//! The 34 functions of the FMI 2.0 common and Co-Simulation API, exported from the shared library.
//!
//! Each is a plain `#[no_mangle] extern "C"` item (so cbindgen sees it for `include/TetheredUAV.h`)
//! whose body is one call into [`crate::fmi2::boundary`]: the panic boundary, null checks and the
//! state-machine check happen there, the function's own logic in [`crate::fmi2::instance`],
//! [`crate::fmi2::access`] and [`crate::fmi2::fmu_state`]. A second FMU built on the same shell
//! exports the same list with another `Model`.
//!
//! # Safety
//! These functions are called by an FMI master and trust it for what C cannot check: a component
//! from `fmi2Instantiate` not yet freed, arrays of the stated lengths, NUL-terminated strings. NULL
//! pointers, unknown value references, illegal call orders and bad values are detected and refused.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::boundary::{c_str, call, free_instance, input_slice, instantiate, output_slice};
use super::instance::{CallError, CallResult, Instance};
use super::state_machine::allowed;
use super::tethered_uav::TetheredUav;
use super::types::*;
use std::ffi::c_char;

/// The model these entry points serve.
type Model = TetheredUav;

fn status_kind(kind: fmi2StatusKind) -> Result<StatusKind, CallError> {
    StatusKind::from_raw(kind)
        .ok_or_else(|| CallError::error(format!("status kind {kind} is not defined by FMI 2.0")))
}

fn ok() -> CallResult {
    Ok(fmi2Status::fmi2OK)
}

/// Returns `"default"`.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// Returns `"2.0"`.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// Enables or disables debug logging, for all categories or the listed ones.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: the master's array of nCategories strings (FMI contract).
        let names = unsafe { input_slice(categories, nCategories, "categories")? };
        let mut list = Vec::with_capacity(names.len());
        for &name in names {
            // SAFETY: each entry is NULL or a NUL-terminated string (FMI contract).
            let name = unsafe { c_str(name) }
                .ok_or_else(|| CallError::error("a category name is NULL"))?;
            list.push(name);
        }
        i.logger
            .set_debug_logging(loggingOn != fmi2False, &list)
            .map_err(CallError::error)?;
        ok()
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2SetDebugLogging", allowed::SET_DEBUG_LOGGING, body) }
}

/// Creates an instance; NULL if the arguments are refused (reason logged where possible).
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = visible;
    // SAFETY: the FMI contract for fmi2Instantiate's arguments (see `instantiate`).
    unsafe {
        instantiate::<Model>(
            instanceName,
            fmuType,
            fmuGUID,
            fmuResourceLocation,
            functions,
            loggingOn != fmi2False,
        )
    }
}

/// Frees an instance and every FMU state it holds; NULL is ignored.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: a component from fmi2Instantiate, freed once (FMI contract).
    unsafe { free_instance::<Model>(c) }
}

/// Sets the start and (optionally) stop time; the tolerance is not used (fixed-step RK4).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let _ = (toleranceDefined, tolerance);
    let body = |i: &mut Instance<Model>| {
        i.setup_experiment(startTime, stopTimeDefined != fmi2False, stopTime)
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2SetupExperiment", allowed::SETUP, body) }
}

/// Enters initialization mode.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    let body = |i: &mut Instance<Model>| i.enter_initialization();
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2EnterInitializationMode", allowed::SETUP, body) }
}

/// Computes the static equilibrium and leaves initialization mode.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    let body = |i: &mut Instance<Model>| i.exit_initialization();
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe {
        call::<Model>(
            c,
            "fmi2ExitInitializationMode",
            allowed::EXIT_INITIALIZATION,
            body,
        )
    }
}

/// Ends the simulation (values stay readable).
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2Terminate", allowed::TERMINATE, |i| i.terminate()) }
}

/// Returns the instance to the state right after fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2Reset", allowed::RESET, |i| i.reset()) }
}

/// Reads Real variables.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: arrays of nvr elements (FMI contract).
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                output_slice(value, nvr, "value")?,
            )
        };
        i.get_real(vr, value)
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2GetReal", allowed::GET, body) }
}

/// Reads Integer and Enumeration variables.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: arrays of nvr elements (FMI contract).
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                output_slice(value, nvr, "value")?,
            )
        };
        i.get_integer(vr, value)
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2GetInteger", allowed::GET, body) }
}

/// Reads Boolean variables.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: arrays of nvr elements (FMI contract).
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                output_slice(value, nvr, "value")?,
            )
        };
        i.get_boolean(vr, value)
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2GetBoolean", allowed::GET, body) }
}

/// Reads String variables (the FMU has none).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: arrays of nvr elements (FMI contract).
        let (vr, _) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                output_slice(value, nvr, "value")?,
            )
        };
        i.string_access(vr)
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2GetString", allowed::GET, body) }
}

/// Writes Real inputs and parameters (all or nothing).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: arrays of nvr elements (FMI contract).
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(value, nvr, "value")?,
            )
        };
        i.set_real(vr, value)
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2SetReal", allowed::SET, body) }
}

/// Writes Integer and Enumeration parameters (all or nothing).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: arrays of nvr elements (FMI contract).
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(value, nvr, "value")?,
            )
        };
        i.set_integer(vr, value)
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2SetInteger", allowed::SET, body) }
}

/// Writes Boolean parameters (all or nothing).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: arrays of nvr elements (FMI contract).
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(value, nvr, "value")?,
            )
        };
        i.set_boolean(vr, value)
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2SetBoolean", allowed::SET, body) }
}

/// Writes String variables (the FMU has none).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: arrays of nvr elements (FMI contract).
        let (vr, _) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(value, nvr, "value")?,
            )
        };
        i.string_access(vr)
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2SetString", allowed::SET, body) }
}

/// Saves the instance into a new FMU state (or into `*FMUstate` if it is one of ours).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: one writable handle slot (FMI contract).
        let slot = unsafe { output_slice(FMUstate, 1, "FMUstate")? };
        i.get_fmu_state(&mut slot[0])
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2GetFMUstate", allowed::FMU_STATE, body) }
}

/// Restores the instance from an FMU state it created.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    let body = |i: &mut Instance<Model>| i.set_fmu_state(FMUstate);
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2SetFMUstate", allowed::FMU_STATE, body) }
}

/// Frees an FMU state and sets `*FMUstate` to NULL.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: one writable handle slot (FMI contract).
        let slot = unsafe { output_slice(FMUstate, 1, "FMUstate")? };
        i.free_fmu_state(&mut slot[0])
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2FreeFMUstate", allowed::FMU_STATE, body) }
}

/// The size of the serialized FMU state.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: one writable size (FMI contract).
        let size = unsafe { output_slice(size, 1, "size")? };
        size[0] = i.serialized(FMUstate)?.len();
        ok()
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2SerializedFMUstateSize", allowed::FMU_STATE, body) }
}

/// Serializes an FMU state into the master's buffer of `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        let bytes = i.serialized(FMUstate)?;
        if size < bytes.len() {
            return Err(CallError::error(format!(
                "buffer of {size} bytes is too small for the {} bytes of the FMU state",
                bytes.len()
            )));
        }
        // SAFETY: a writable buffer of `size` bytes (FMI contract).
        let out =
            unsafe { output_slice(serializedState as *mut u8, bytes.len(), "serializedState")? };
        out.copy_from_slice(&bytes);
        ok()
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2SerializeFMUstate", allowed::FMU_STATE, body) }
}

/// Creates an FMU state from serialized bytes (checked: magic, version, GUID, length, checksum).
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: `size` readable bytes and one writable handle slot (FMI contract).
        let (bytes, slot) = unsafe {
            (
                input_slice(serializedState as *const u8, size, "serializedState")?,
                output_slice(FMUstate, 1, "FMUstate")?,
            )
        };
        i.deserialize_fmu_state(bytes, &mut slot[0])
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2DeSerializeFMUstate", allowed::FMU_STATE, body) }
}

/// ∂outputs/∂inputs at the current point, times the seed.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: arrays of the stated lengths (FMI contract).
        let (unknowns, knowns, seed, result) = unsafe {
            (
                input_slice(vUnknown_ref, nUnknown, "vUnknown_ref")?,
                input_slice(vKnown_ref, nKnown, "vKnown_ref")?,
                input_slice(dvKnown, nKnown, "dvKnown")?,
                output_slice(dvUnknown, nUnknown, "dvUnknown")?,
            )
        };
        i.directional_derivative(unknowns, knowns, seed, result)
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2GetDirectionalDerivative", allowed::GET, body) }
}

/// Sets first derivatives of Real inputs for the next step (order 1 only).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: arrays of nvr elements (FMI contract).
        let (vr, order, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(order, nvr, "order")?,
                input_slice(value, nvr, "value")?,
            )
        };
        i.set_input_derivatives(vr, order, value)
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2SetRealInputDerivatives", allowed::SET, body) }
}

/// First derivatives of Real outputs at the current communication point.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: arrays of nvr elements (FMI contract).
        let (vr, order, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(order, nvr, "order")?,
                output_slice(value, nvr, "value")?,
            )
        };
        i.get_output_derivatives(vr, order, value)
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe {
        call::<Model>(
            c,
            "fmi2GetRealOutputDerivatives",
            allowed::OUTPUT_DERIVATIVES,
            body,
        )
    }
}

/// Advances from `currentCommunicationPoint` by `communicationStepSize`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    let body =
        |i: &mut Instance<Model>| i.do_step(currentCommunicationPoint, communicationStepSize);
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2DoStep", allowed::DO_STEP, body) }
}

/// Steps are synchronous: there is never a step to cancel.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2CancelStep", allowed::CANCEL_STEP, |_| ok()) }
}

/// No asynchronous steps: refused for every kind.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: one writable status (FMI contract).
        let value = unsafe { output_slice(value, 1, "value")? };
        value[0] = i.status(status_kind(s)?)?;
        ok()
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2GetStatus", allowed::STATUS, body) }
}

/// `fmi2LastSuccessfulTime`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: one writable value (FMI contract).
        let value = unsafe { output_slice(value, 1, "value")? };
        value[0] = i.real_status(status_kind(s)?)?;
        ok()
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2GetRealStatus", allowed::STATUS, body) }
}

/// No Integer status is defined by FMI 2.0: refused.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let body = |_: &mut Instance<Model>| {
        // SAFETY: one writable value (FMI contract).
        let _ = unsafe { output_slice(value, 1, "value")? };
        Err(CallError::error(format!(
            "no Integer status is provided (kind {s})"
        )))
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2GetIntegerStatus", allowed::STATUS, body) }
}

/// `fmi2Terminated`: true after a discarded step.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    let body = |i: &mut Instance<Model>| {
        // SAFETY: one writable value (FMI contract).
        let value = unsafe { output_slice(value, 1, "value")? };
        value[0] = i.boolean_status(status_kind(s)?)? as fmi2Boolean;
        ok()
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2GetBooleanStatus", allowed::STATUS, body) }
}

/// No String status is provided (steps are never pending): refused.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    let body = |_: &mut Instance<Model>| {
        // SAFETY: one writable value (FMI contract).
        let _ = unsafe { output_slice(value, 1, "value")? };
        Err(CallError::error(format!(
            "no String status is provided (kind {s}; steps are never pending)"
        )))
    };
    // SAFETY: the component is the master's, from fmi2Instantiate (FMI contract).
    unsafe { call::<Model>(c, "fmi2GetStringStatus", allowed::STATUS, body) }
}
