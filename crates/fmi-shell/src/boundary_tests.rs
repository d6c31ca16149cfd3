//! The generic shell with a tiny probe model: a panic inside a model call becomes `fmi2Fatal` for
//! that instance only, is logged with its message, never unwinds into the caller, and the instance
//! can still be freed while another instance goes on. The probe declares no optional capability
//! and keeps every default method of [`FmuModel`], so the shell must refuse those calls itself.

use crate::boundary::{call, free_instance, instantiate};
use crate::fmi2::model_description::guid_of;
use crate::fmi2::state_machine::allowed;
use crate::fmi2::types::*;
use crate::instance::CallError;
use crate::machine_state::MachineState;
use crate::model_interface::{FmuModel, ModelInfo, StepFailure};
use crate::serialization::{ByteReader, ByteWriter};
use crate::variables::{Causality, Variability, Variable, VariableType};
use std::ffi::{c_char, c_void, CStr};
use std::sync::Mutex;

/// Input 1 is integrated; a step with input 13 panics; the output (vr 2) is the integral. Real
/// variables only, no derivatives: only the required methods of [`FmuModel`].
#[derive(Debug, Clone)]
struct Probe {
    input: f64,
    integral: f64,
    time: f64,
}

static PROBE_INFO: ModelInfo = ModelInfo {
    model_name: "Probe",
    model_identifier: "Probe",
    description: "test model",
    version: "0",
    default_start_time: 0.0,
    default_stop_time: 1.0,
    default_step_size: 0.1,
    default_tolerance: None,
    can_interpolate_inputs: false,
    max_output_derivative_order: 0,
    provides_directional_derivative: false,
};

fn real(vr: u32, name: &'static str, causality: Causality) -> Variable<u32> {
    Variable {
        value_reference: vr,
        name,
        description: String::new(),
        causality,
        variability: Variability::Continuous,
        initial: None,
        kind: VariableType::Real {
            unit: None,
            min: -100.0,
            max: 100.0,
            min_exclusive: false,
            start: (causality == Causality::Input).then_some(0.0),
        },
        output_dependencies: Vec::new(),
        initial_dependencies: Vec::new(),
        key: vr,
    }
}

impl FmuModel for Probe {
    type Key = u32;
    fn info() -> &'static ModelInfo {
        &PROBE_INFO
    }
    fn variables() -> Vec<Variable<u32>> {
        vec![
            real(1, "u", Causality::Input),
            real(2, "y", Causality::Output),
        ]
    }
    fn instantiate(_: Option<std::path::PathBuf>) -> Result<Self, String> {
        Ok(Probe {
            input: 0.0,
            integral: 0.0,
            time: 0.0,
        })
    }
    fn enter_initialization(&mut self, start_time: f64) {
        self.time = start_time;
    }
    fn exit_initialization(&mut self) -> Result<(), String> {
        Ok(())
    }
    fn do_step(&mut self, t_end: f64) -> Result<(), StepFailure> {
        if self.input == 13.0 {
            panic!("probe model panicked on purpose");
        }
        self.integral += self.input * (t_end - self.time);
        self.time = t_end;
        Ok(())
    }
    fn get_real(&mut self, key: u32) -> Result<f64, String> {
        Ok(if key == 1 { self.input } else { self.integral })
    }
    fn set_real(&mut self, _: u32, value: f64) -> Result<(), String> {
        self.input = value;
        Ok(())
    }
    fn serialize(&self, out: &mut ByteWriter) {
        out.f64(self.input);
        out.f64(self.integral);
        out.f64(self.time);
    }
    fn deserialize(input: &mut ByteReader<'_>) -> Result<Self, String> {
        Ok(Probe {
            input: input.f64()?,
            integral: input.f64()?,
            time: input.f64()?,
        })
    }
}

type Sink = Mutex<Vec<(fmi2Status, String)>>;

/// A logger with the fixed arguments and the one "%s" argument the shell passes (ABI-compatible
/// with the variadic type on x86-64 System V; Rust cannot define C-variadic functions on stable).
unsafe extern "C" fn record(
    env: *mut c_void,
    _instance: *const c_char,
    status: fmi2Status,
    _category: *const c_char,
    _format: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the Sink passed at instantiation, message a NUL-terminated string.
    let (sink, text) = unsafe { (&*(env as *const Sink), CStr::from_ptr(message)) };
    sink.lock()
        .unwrap()
        .push((status, text.to_string_lossy().into_owned()));
}

fn new_probe(sink: &Sink) -> fmi2Component {
    type Fixed = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        fmi2Status,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    // SAFETY: see `record`: the shell always calls the logger with exactly these six arguments.
    let logger: fmi2CallbackLogger = Some(unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(record)
    });
    let callbacks = fmi2CallbackFunctions {
        logger,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: sink as *const Sink as *mut c_void,
    };
    let guid = std::ffi::CString::new(guid_of(&PROBE_INFO, &Probe::variables())).unwrap();
    // SAFETY: valid strings and callbacks for the call.
    unsafe {
        instantiate::<Probe>(
            c"probe".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            false,
        )
    }
}

fn step(c: fmi2Component, t: f64) -> fmi2Status {
    // SAFETY: a live Probe instance.
    unsafe { call::<Probe>(c, "fmi2DoStep", allowed::DO_STEP, |i| i.do_step(t, 0.5)) }
}

fn set_input(c: fmi2Component, v: f64) -> fmi2Status {
    // SAFETY: a live Probe instance.
    unsafe { call::<Probe>(c, "fmi2SetReal", allowed::SET, |i| i.set_real(&[1], &[v])) }
}

fn initialize(c: fmi2Component) {
    // SAFETY: a live Probe instance.
    unsafe {
        assert_eq!(
            call::<Probe>(c, "enter", allowed::SETUP, |i| i.enter_initialization()),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            call::<Probe>(c, "exit", allowed::EXIT_INITIALIZATION, |i| i
                .exit_initialization()),
            fmi2Status::fmi2OK
        );
    }
}

#[test]
fn a_panic_is_fatal_for_its_instance_only_and_never_unwinds() {
    let (sink_a, sink_b) = (Sink::default(), Sink::default());
    let (a, b) = (new_probe(&sink_a), new_probe(&sink_b));
    assert!(!a.is_null() && !b.is_null());
    initialize(a);
    initialize(b);
    assert_eq!(set_input(a, 13.0), fmi2Status::fmi2OK);
    assert_eq!(set_input(b, 2.0), fmi2Status::fmi2OK);
    assert_eq!(step(a, 0.0), fmi2Status::fmi2Fatal);
    let log = sink_a.lock().unwrap().clone();
    assert!(
        log.iter().any(|(s, m)| *s == fmi2Status::fmi2Fatal
            && m.contains("fmi2DoStep: internal error (panic): probe model panicked on purpose")),
        "{log:?}"
    );
    // SAFETY: a is live (fatal, not freed).
    let state = unsafe {
        call::<Probe>(a, "probe", allowed::FREE_INSTANCE, |i| {
            Ok(if i.state() == MachineState::Fatal {
                fmi2Status::fmi2OK
            } else {
                fmi2Status::fmi2Error
            })
        })
    };
    assert_eq!(state, fmi2Status::fmi2OK, "the instance is in state Fatal");
    assert_eq!(
        step(a, 0.0),
        fmi2Status::fmi2Error,
        "nothing but free after fatal"
    );
    assert_eq!(set_input(a, 1.0), fmi2Status::fmi2Error);
    // The other instance is untouched.
    assert_eq!(step(b, 0.0), fmi2Status::fmi2OK);
    assert_eq!(step(b, 0.5), fmi2Status::fmi2OK);
    let mut y = [0.0];
    // SAFETY: b is live.
    let s = unsafe { call::<Probe>(b, "get", allowed::GET, |i| i.get_real(&[2], &mut y)) };
    assert_eq!((s, y[0]), (fmi2Status::fmi2OK, 2.0));
    assert!(sink_b.lock().unwrap().is_empty());
    // SAFETY: both live, freed once.
    unsafe {
        free_instance::<Probe>(a);
        free_instance::<Probe>(b);
    }
}

#[test]
fn an_error_from_the_body_is_logged_and_changes_no_state() {
    let sink = Sink::default();
    let c = new_probe(&sink);
    initialize(c);
    // SAFETY: c is live.
    let s = unsafe {
        call::<Probe>(c, "fmi2Custom", allowed::DO_STEP, |_| {
            Err(CallError::error("bad argument"))
        })
    };
    assert_eq!(s, fmi2Status::fmi2Error);
    assert!(sink
        .lock()
        .unwrap()
        .iter()
        .any(|(_, m)| m == "fmi2Custom: bad argument"));
    assert_eq!(step(c, 0.0), fmi2Status::fmi2OK, "still in step complete");
    assert_eq!(
        step(c, 0.3),
        fmi2Status::fmi2Error,
        "wrong communication point"
    );
    assert_eq!(
        step(c, 0.5 + 1e-12),
        fmi2Status::fmi2OK,
        "within the time tolerance"
    );
    // SAFETY: c live, freed once.
    unsafe { free_instance::<Probe>(c) };
}

/// The shell refuses what the probe does not declare before the model is asked: each call is
/// fmi2Error with the shell's reason, never the "internal" refusal of a default method (which the
/// call would log had it reached the model), and the instance steps on.
#[test]
fn undeclared_capabilities_and_absent_types_are_refused_before_the_model() {
    let sink = Sink::default();
    let c = new_probe(&sink);
    initialize(c);
    type Body = fn(&mut crate::instance::Instance<Probe>) -> crate::instance::CallResult;
    let calls: [(&str, &str, Body); 10] = [
        (
            "fmi2SetRealInputDerivatives",
            "canInterpolateInputs = false",
            |i| i.set_input_derivatives(&[1], &[1], &[0.5]),
        ),
        (
            "fmi2SetRealInputDerivatives",
            "canInterpolateInputs = false",
            |i| i.set_input_derivatives(&[], &[], &[]),
        ),
        (
            "fmi2GetRealOutputDerivatives",
            "maxOutputDerivativeOrder = 0",
            |i| i.get_output_derivatives(&[2], &[1], &mut [0.0]),
        ),
        (
            "fmi2GetRealOutputDerivatives",
            "maxOutputDerivativeOrder = 0",
            |i| i.get_output_derivatives(&[], &[], &mut []),
        ),
        (
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative = false",
            |i| i.directional_derivative(&[2], &[1], &[1.0], &mut [0.0]),
        ),
        (
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative = false",
            |i| i.directional_derivative(&[], &[], &[], &mut []),
        ),
        ("fmi2GetInteger", "Integer variable of this FMU", |i| {
            i.get_integer(&[1], &mut [0])
        }),
        ("fmi2SetInteger", "Integer variable of this FMU", |i| {
            i.set_integer(&[1], &[0])
        }),
        ("fmi2GetBoolean", "Boolean variable of this FMU", |i| {
            i.get_boolean(&[2], &mut [0])
        }),
        ("fmi2SetBoolean", "Boolean variable of this FMU", |i| {
            i.set_boolean(&[1], &[1])
        }),
    ];
    for (function, reason, body) in calls {
        let allowed = if function.starts_with("fmi2Set") {
            allowed::SET
        } else {
            allowed::GET
        };
        // SAFETY: c is a live Probe instance.
        let status = unsafe { call::<Probe>(c, function, allowed, body) };
        let log = std::mem::take(&mut *sink.lock().unwrap());
        assert_eq!(status, fmi2Status::fmi2Error, "{function}: {log:?}");
        assert!(
            log.iter().any(|(s, m)| *s == fmi2Status::fmi2Error
                && m.starts_with(function)
                && m.contains(reason)),
            "{function}: expected the shell's reason '{reason}' in {log:?}"
        );
        assert!(
            !log.iter().any(|(_, m)| m.contains("internal")),
            "{function} reached the model: {log:?}"
        );
    }
    assert_eq!(
        step(c, 0.0),
        fmi2Status::fmi2OK,
        "the refusals changed nothing"
    );
    // SAFETY: c live, freed once.
    unsafe { free_instance::<Probe>(c) };
}

/// A default method refuses with an error naming the function, never a panic or a made-up value:
/// a model that declares a capability without implementing it fails its calls safely.
#[test]
fn default_methods_refuse_with_an_internal_error() {
    let mut probe = Probe::instantiate(None).unwrap();
    let refusals = [
        probe.get_integer(1).map(drop),
        probe.set_integer(1, 0),
        probe.get_boolean(1).map(drop),
        probe.set_boolean(1, true),
        probe.set_input_derivative(1, 0.5),
        probe.output_derivative(2).map(drop),
        probe.directional_derivative(&[2], &[1], &[1.0], &mut [0.0]),
    ];
    for refusal in refusals {
        let message = refusal.expect_err("a default method refuses");
        assert!(
            message.starts_with("internal: the shell called FmuModel::"),
            "{message}"
        );
    }
}
