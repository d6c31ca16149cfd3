//! Property-based attack on the FMU through the shared library: random sequences of fmi2 calls in
//! random order, with random value references (including unknown ones and ones of the wrong type),
//! random values (including NaN, ±inf, huge and boundary values), zero/negative/huge/non-finite
//! steps, wrong communication points, NULL arrays, foreign and stale FMU-state handles, and
//! serialized FMU states that are truncated, bit-flipped, extended or garbage.
//!
//! After every call the returned status must equal the one predicted by a reference model written
//! here from the FMI 2.0 Co-Simulation state table (FMI 2.0.4 section 4.2.4, independently of the
//! shell's own table) and the variables' declared causality, variability and range. The reference
//! also tracks every parameter and input value, the machine state, times, `fmi2Terminated` and the
//! FMU-state snapshots, so reads are checked value for value. Which configurations the model can
//! initialize is decided by the library itself (`build_simulation`), the physics oracle.
//!
//! Further properties checked after every call: the process is still alive (a panic unwinding into
//! C would abort it), no call ever returns `fmi2Fatal` or logs a panic, every non-OK status comes
//! with a log message of that status, OK outputs are finite. At the end of every sequence the
//! instance is reset and a well-formed run must equal a fresh instance's run bit for bit.
//!
//! `PROPTEST_CASES` overrides the number of sequences (default 10 000; the forged-state property runs
//! a fifth of that). `FMU_PROPTEST_STATS=1` prints how often each function returned what in which
//! state (a coverage check of the generator).

mod common;

use common::uav::guid;
use common::*;
use fmi2_shell::variables::{Causality, Variability, VariableType};
use proptest::prelude::*;
use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CString};
use std::ptr::{null, null_mut};
use std::sync::{Arc, Mutex, OnceLock};
use tether_model::{build_simulation, OperatingPoint, Parameters, PARAMETERS};
use tethered_uav_fmu::variable_table;

// ---------------------------------------------------------------------------------------------
// The variables as the model description declares them.

#[derive(Debug, Clone, Copy, PartialEq)]
enum Base {
    Real,
    Integer,
    Enumeration(i32),
    Boolean,
}

#[derive(Debug, Clone)]
struct Var {
    vr: u32,
    name: &'static str,
    causality: Causality,
    variability: Variability,
    base: Base,
    min: f64,
    max: f64,
    min_exclusive: bool,
    start: Option<f64>,
}

impl Var {
    fn is_value(&self) -> bool {
        matches!(self.causality, Causality::Input | Causality::Parameter)
    }
    /// Whether `v` is a legal value (declared type and range).
    fn accepts(&self, v: f64) -> bool {
        let above = if self.min_exclusive {
            v > self.min
        } else {
            v >= self.min
        };
        match self.base {
            Base::Real => v.is_finite() && above && v <= self.max,
            Base::Integer => above && v <= self.max,
            Base::Enumeration(n) => v >= 1.0 && v <= n as f64,
            Base::Boolean => v == 0.0 || v == 1.0,
        }
    }
}

fn vars() -> &'static [Var] {
    static VARS: OnceLock<Vec<Var>> = OnceLock::new();
    VARS.get_or_init(|| {
        variable_table()
            .iter()
            .map(|v| {
                let (base, min, max, min_exclusive, start) = match &v.kind {
                    VariableType::Real {
                        min,
                        max,
                        min_exclusive,
                        start,
                        ..
                    } => (Base::Real, *min, *max, *min_exclusive, *start),
                    VariableType::Integer { min, max, start } => (
                        Base::Integer,
                        *min as f64,
                        *max as f64,
                        false,
                        start.map(f64::from),
                    ),
                    VariableType::Enumeration { items, start, .. } => (
                        Base::Enumeration(items.len() as i32),
                        1.0,
                        items.len() as f64,
                        false,
                        start.map(f64::from),
                    ),
                    VariableType::Boolean { start } => (
                        Base::Boolean,
                        0.0,
                        1.0,
                        false,
                        start.map(|b| b as i32 as f64),
                    ),
                };
                Var {
                    vr: v.value_reference,
                    name: v.name,
                    causality: v.causality,
                    variability: v.variability,
                    base,
                    min,
                    max,
                    min_exclusive,
                    start,
                }
            })
            .collect()
    })
}

fn var(vr: u32) -> Option<&'static Var> {
    vars().iter().find(|v| v.vr == vr)
}

fn vr_of(name: &str) -> u32 {
    vars().iter().find(|v| v.name == name).unwrap().vr
}

/// Value references that are no variable at all (gaps, ends of the ranges, extremes).
const UNKNOWN_VRS: &[u32] = &[0, 6, 100, 116, 200, 230, 300, 311, 9999, u32::MAX];

/// A value reference: one of the table's or an unknown one.
fn pick_vr(sel: u16) -> u32 {
    let n = vars().len() + UNKNOWN_VRS.len();
    let i = sel as usize % n;
    if i < vars().len() {
        vars()[i].vr
    } else {
        UNKNOWN_VRS[i - vars().len()]
    }
}

// ---------------------------------------------------------------------------------------------
// The operations.

/// How a value is chosen; `Valid` draws a legal, physically tame value for the variable.
#[derive(Debug, Clone, Copy)]
enum ValKind {
    Valid,
    Nan,
    PosInf,
    NegInf,
    Huge,
    NegHuge,
    AboveMax,
    BelowMin,
    AtMin,
    AtMax,
    Tiny,
    NegZero,
}

fn val_kind() -> impl Strategy<Value = ValKind> {
    prop_oneof![
        12 => Just(ValKind::Valid),
        1 => Just(ValKind::Nan),
        1 => Just(ValKind::PosInf),
        1 => Just(ValKind::NegInf),
        1 => Just(ValKind::Huge),
        1 => Just(ValKind::NegHuge),
        1 => Just(ValKind::AboveMax),
        1 => Just(ValKind::BelowMin),
        1 => Just(ValKind::AtMin),
        1 => Just(ValKind::AtMax),
        1 => Just(ValKind::Tiny),
        1 => Just(ValKind::NegZero),
    ]
}

#[derive(Debug, Clone, Copy)]
struct ValSel {
    kind: ValKind,
    u: f64,
}

fn val_sel() -> impl Strategy<Value = ValSel> {
    (val_kind(), 0.0..1.0f64).prop_map(|(kind, u)| ValSel { kind, u })
}

/// A legal, physically tame value of a settable variable (cheap to simulate).
fn tame(v: &Var, u: f64) -> f64 {
    let pick = |list: &[f64]| list[((u * list.len() as f64) as usize).min(list.len() - 1)];
    let x = match v.name {
        "solver_step" => pick(&[0.0025, 0.005, 10.0, 1e-12]),
        "lumped_segments" => pick(&[2.0, 4.0, 20.0]),
        "galerkin_modes" => pick(&[1.0, 2.0, 3.0]),
        "galerkin_quadrature_points" => pick(&[8.0, 16.0, 96.0]),
        "wind_speed" => 4.0 + 2.0 * u,
        n if n.starts_with("rotor_speed") => {
            if u < 0.3 {
                555.0
            } else {
                472.0 + 20.0 * u
            }
        }
        _ => match v.base {
            Base::Boolean => (u >= 0.5) as i32 as f64,
            Base::Enumeration(n) => 1.0 + ((u * n as f64) as i32).min(n - 1) as f64,
            Base::Integer => v.start.unwrap_or(v.min),
            Base::Real => match v.start {
                Some(s) if s != 0.0 => s * (0.9 + 0.2 * u),
                _ => (0.01 + u) * v.max.min(1.0),
            },
        },
    };
    if v.accepts(x) {
        x
    } else {
        v.start.unwrap_or(v.min)
    }
}

/// The value a selector stands for, and whether it is an unusual one (boundaries and such, which
/// may be legal but physically extreme).
fn real_value(vr: u32, s: ValSel) -> (f64, bool) {
    let v = var(vr);
    let (min, max) = v.map_or((0.0, 1.0), |v| (v.min, v.max));
    match s.kind {
        ValKind::Valid => match v {
            Some(v) if v.is_value() => (tame(v, s.u), false),
            _ => (1.0 + s.u, false),
        },
        ValKind::Nan => (f64::NAN, true),
        ValKind::PosInf => (f64::INFINITY, true),
        ValKind::NegInf => (f64::NEG_INFINITY, true),
        ValKind::Huge => (1e300, true),
        ValKind::NegHuge => (-1e300, true),
        ValKind::AboveMax => (
            if max.is_finite() {
                max * 2.0 + 1.0
            } else {
                1e308
            },
            true,
        ),
        ValKind::BelowMin => (if min.is_finite() { min - 1.0 } else { -1e308 }, true),
        ValKind::AtMin => (min, true),
        ValKind::AtMax => (max, true),
        ValKind::Tiny => (f64::MIN_POSITIVE, true),
        ValKind::NegZero => (-0.0, true),
    }
}

fn int_value(vr: u32, s: ValSel) -> (i32, bool) {
    let v = var(vr);
    let (min, max) = v.map_or((0, 1), |v| (v.min as i32, v.max as i32));
    match s.kind {
        ValKind::Valid => match v {
            Some(v) if v.is_value() => (tame(v, s.u) as i32, false),
            _ => (1, false),
        },
        ValKind::Nan | ValKind::NegZero => (0, true),
        ValKind::PosInf | ValKind::Huge => (i32::MAX, true),
        ValKind::NegInf | ValKind::NegHuge => (i32::MIN, true),
        ValKind::AboveMax => (max.saturating_add(1), true),
        ValKind::BelowMin => (min.saturating_sub(1), true),
        // The minimum is the cheapest legal value; the maximum (2000 segments, 64 modes) is not
        // tried, to keep the sequences fast.
        ValKind::AtMin | ValKind::AtMax => (min, true),
        ValKind::Tiny => (-1, true),
    }
}

fn bool_value(s: ValSel) -> i32 {
    match s.kind {
        ValKind::Valid => (s.u >= 0.5) as i32,
        ValKind::Nan | ValKind::NegZero | ValKind::AtMin => 0,
        ValKind::AtMax => 1,
        ValKind::PosInf | ValKind::Huge => i32::MAX,
        ValKind::NegInf | ValKind::NegHuge => i32::MIN,
        ValKind::AboveMax => 2,
        ValKind::BelowMin | ValKind::Tiny => -1,
    }
}

#[derive(Debug, Clone, Copy)]
enum StartSel {
    Zero,
    Positive,
    Negative,
    Large,
    Enormous,
    Nan,
    Inf,
}

#[derive(Debug, Clone, Copy)]
enum StopSel {
    None,
    After(u8),
    BeforeStart,
    Nan,
}

#[derive(Debug, Clone, Copy)]
enum CurrentSel {
    Exact,
    Rounded,
    Off,
    Past,
    Nan,
}

#[derive(Debug, Clone, Copy)]
enum StepSel {
    Grid(u8),
    Zero,
    Negative,
    Nan,
    Inf,
    Huge(u8),
    Big,
}

#[derive(Debug, Clone, Copy)]
enum HandleSel {
    Null,
    Live(u8),
    Stale(u8),
    Foreign(u8),
}

#[derive(Debug, Clone, Copy)]
enum Mutation {
    Intact,
    Truncate(f64),
    Flip(f64, u8),
    Append(u8),
    Garbage(u8),
    Empty,
}

#[derive(Debug, Clone)]
enum Op {
    Setup(StartSel, StopSel),
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    DoStep(CurrentSel, StepSel),
    CancelStep,
    SetReal(Vec<(u16, ValSel)>),
    SetInteger(Vec<(u16, ValSel)>),
    SetBoolean(Vec<(u16, ValSel)>),
    GetReal(Vec<u16>),
    GetInteger(Vec<u16>),
    GetBoolean(Vec<u16>),
    String {
        set: bool,
        vrs: Vec<u16>,
    },
    InputDerivatives(Vec<(u16, i32, ValSel)>),
    OutputDerivatives(Vec<(u16, i32)>),
    Directional(Vec<u16>, Vec<u16>, ValSel),
    Status(u8, i32),
    DebugLogging(bool, Vec<u8>),
    GetState(HandleSel),
    SetState(HandleSel),
    FreeState(HandleSel),
    Serialize(HandleSel, bool),
    Deserialize(u8, Mutation, HandleSel),
    Nulls(u8),
    /// `EnterInit` then `ExitInit`, to reach the later states more often.
    Init,
    /// A legal setting that leads somewhere interesting, through the ordinary set calls: an
    /// unstable solver step, the Galerkin model (unphysical at 482 rad/s), 555 rad/s on all rotors,
    /// an input derivative, a tuned gust.
    Preset(u8),
}

fn handle_sel() -> impl Strategy<Value = HandleSel> {
    prop_oneof![
        3 => Just(HandleSel::Null),
        6 => any::<u8>().prop_map(HandleSel::Live),
        1 => any::<u8>().prop_map(HandleSel::Stale),
        1 => any::<u8>().prop_map(HandleSel::Foreign),
    ]
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        4 => Just(Mutation::Intact),
        2 => (0.0..1.0f64).prop_map(Mutation::Truncate),
        3 => (0.0..1.0f64, 1..=255u8).prop_map(|(p, x)| Mutation::Flip(p, x)),
        1 => any::<u8>().prop_map(Mutation::Append),
        1 => any::<u8>().prop_map(Mutation::Garbage),
        1 => Just(Mutation::Empty),
    ]
}

fn vr_list() -> impl Strategy<Value = Vec<u16>> {
    prop::collection::vec(any::<u16>(), 0..4)
}

fn op() -> impl Strategy<Value = Op> {
    let start = prop_oneof![
        4 => Just(StartSel::Zero),
        1 => Just(StartSel::Positive),
        1 => Just(StartSel::Negative),
        1 => Just(StartSel::Large),
        1 => Just(StartSel::Enormous),
        1 => Just(StartSel::Nan),
        1 => Just(StartSel::Inf),
    ];
    let stop = prop_oneof![
        4 => Just(StopSel::None),
        3 => (1..12u8).prop_map(StopSel::After),
        1 => Just(StopSel::BeforeStart),
        1 => Just(StopSel::Nan),
    ];
    let current = prop_oneof![
        8 => Just(CurrentSel::Exact),
        2 => Just(CurrentSel::Rounded),
        1 => Just(CurrentSel::Off),
        1 => Just(CurrentSel::Past),
        1 => Just(CurrentSel::Nan),
    ];
    let step = prop_oneof![
        10 => (1..=4u8).prop_map(StepSel::Grid),
        1 => Just(StepSel::Zero),
        1 => Just(StepSel::Negative),
        1 => Just(StepSel::Nan),
        1 => Just(StepSel::Inf),
        1 => (0..3u8).prop_map(StepSel::Huge),
        1 => Just(StepSel::Big),
    ];
    let sets = || prop::collection::vec((any::<u16>(), val_sel()), 0..4);
    prop_oneof![
        3 => (start, stop).prop_map(|(a, b)| Op::Setup(a, b)),
        5 => Just(Op::EnterInit),
        5 => Just(Op::ExitInit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        12 => (current, step).prop_map(|(c, s)| Op::DoStep(c, s)),
        1 => Just(Op::CancelStep),
        6 => sets().prop_map(Op::SetReal),
        2 => sets().prop_map(Op::SetInteger),
        2 => sets().prop_map(Op::SetBoolean),
        4 => vr_list().prop_map(Op::GetReal),
        2 => vr_list().prop_map(Op::GetInteger),
        2 => vr_list().prop_map(Op::GetBoolean),
        1 => (any::<bool>(), vr_list()).prop_map(|(set, vrs)| Op::String { set, vrs }),
        2 => prop::collection::vec((any::<u16>(), prop_oneof![4 => Just(1), 1 => -1..4i32], val_sel()), 0..3)
            .prop_map(Op::InputDerivatives),
        2 => prop::collection::vec((any::<u16>(), prop_oneof![4 => Just(1), 1 => -1..4i32]), 0..3)
            .prop_map(Op::OutputDerivatives),
        1 => (vr_list(), vr_list(), val_sel()).prop_map(|(u, k, s)| Op::Directional(u, k, s)),
        3 => (0..5u8, prop_oneof![4 => 0..4i32, 1 => -2..100i32]).prop_map(|(w, k)| Op::Status(w, k)),
        1 => (any::<bool>(), prop::collection::vec(0..7u8, 0..3)).prop_map(|(on, c)| Op::DebugLogging(on, c)),
        4 => handle_sel().prop_map(Op::GetState),
        3 => handle_sel().prop_map(Op::SetState),
        2 => handle_sel().prop_map(Op::FreeState),
        3 => (handle_sel(), prop_oneof![5 => Just(false), 1 => Just(true)]).prop_map(|(h, s)| Op::Serialize(h, s)),
        3 => (any::<u8>(), mutation(), prop_oneof![6 => Just(HandleSel::Null), 1 => handle_sel()])
            .prop_map(|(i, m, h)| Op::Deserialize(i, m, h)),
        2 => (0..16u8).prop_map(Op::Nulls),
        8 => Just(Op::Init),
        4 => (0..5u8).prop_map(Op::Preset),
    ]
}

// ---------------------------------------------------------------------------------------------
// The reference model.

/// The Co-Simulation states of FMI 2.0 reachable by a synchronous FMU (no stepInProgress or
/// stepCanceled, since fmi2DoStep always completes before it returns).
#[derive(Debug, Clone, Copy, PartialEq)]
enum St {
    Instantiated,
    InitMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

/// The function groups of the FMI 2.0 Co-Simulation state table.
#[derive(Debug, Clone, Copy)]
enum F {
    SetDebugLogging,
    SetupExperiment,
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    Get,
    Set,
    FmuState,
    SetInputDerivatives,
    GetOutputDerivatives,
    DirectionalDerivative,
    DoStep,
    CancelStep,
    Status,
}

/// FMI 2.0.4, table of section 4.2.4 ("Co-Simulation state machine"), columns instantiated,
/// initializationMode, stepComplete, stepFailed, terminated, error.
fn allowed(f: F, s: St) -> bool {
    use St::*;
    match f {
        F::SetDebugLogging | F::Reset | F::FmuState => true,
        F::SetupExperiment | F::EnterInit => s == Instantiated,
        F::ExitInit => s == InitMode,
        F::Terminate => matches!(s, StepComplete | StepFailed),
        F::Get | F::DirectionalDerivative => s != Instantiated,
        F::Set | F::SetInputDerivatives => matches!(s, Instantiated | InitMode | StepComplete),
        F::GetOutputDerivatives => matches!(s, StepComplete | StepFailed | Terminated | Error),
        F::DoStep => s == StepComplete,
        F::CancelStep => false, // stepInProgress only: never reached
        F::Status => matches!(s, StepComplete | StepFailed | Terminated),
    }
}

/// Everything of an instance the reference predicts (and an FMU state snapshot holds).
#[derive(Debug, Clone)]
struct Ref {
    st: St,
    start: f64,
    stop: Option<f64>,
    time: f64,
    last_ok: f64,
    terminated: bool,
    /// Inputs and parameters by value reference; `None` once an input derivative moved it.
    values: HashMap<u32, Option<f64>>,
    rates: [f64; 5],
    /// A legal but extreme value was set: a step may then be discarded.
    extreme: bool,
}

impl Ref {
    fn fresh() -> Ref {
        Ref {
            st: St::Instantiated,
            start: 0.0,
            stop: None,
            time: 0.0,
            last_ok: 0.0,
            terminated: false,
            values: vars()
                .iter()
                .filter(|v| v.is_value())
                .map(|v| (v.vr, v.start))
                .collect(),
            rates: [0.0; 5],
            extreme: false,
        }
    }

    fn value(&self, name: &str) -> f64 {
        self.values[&vr_of(name)].expect("known value")
    }

    /// Whether the model can compute its static state for the current values (the oracle).
    fn initializable(&self) -> bool {
        let mut params = Parameters::default();
        let mut key = Vec::new();
        for spec in PARAMETERS {
            let v = self.value(spec.name);
            (spec.set)(&mut params, v);
            key.push(v.to_bits());
        }
        let op = OperatingPoint {
            wind_speed: self.value("wind_speed"),
            rotor_speeds: std::array::from_fn(|i| self.value(&format!("rotor_speed_{}", i + 1))),
        };
        key.push(op.wind_speed.to_bits());
        key.extend(op.rotor_speeds.map(f64::to_bits));
        key.push(self.start.to_bits());
        static CACHE: OnceLock<Mutex<HashMap<Vec<u64>, bool>>> = OnceLock::new();
        let cache = CACHE.get_or_init(Default::default);
        if let Some(ok) = cache.lock().unwrap().get(&key) {
            return *ok;
        }
        let ok = build_simulation(&params, &op, self.start).is_ok();
        cache.lock().unwrap().insert(key, ok);
        ok
    }

    /// Whether outputs and calculated parameters can be read: in initialization mode only if the
    /// static state can be computed; never in the error state (the initialization failed).
    fn outputs_available(&self) -> bool {
        match self.st {
            St::InitMode => self.initializable(),
            St::Error => false,
            _ => true,
        }
    }

    /// Whether setting `v` is allowed in the current state, causality and variability.
    fn settable(&self, v: &Var) -> bool {
        match v.causality {
            Causality::Input => true,
            Causality::Parameter => {
                matches!(self.st, St::Instantiated | St::InitMode)
                    || v.variability == Variability::Tunable
            }
            _ => false,
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Running a sequence.

struct Run<'a> {
    inst: &'a Instance,
    r: Ref,
    /// Live FMU-state handles with the snapshot each holds.
    live: Vec<(*mut c_void, Ref)>,
    /// Freed handle addresses.
    freed: Vec<*mut c_void>,
    /// Serialized states with the snapshot they hold.
    pool: Vec<(Vec<u8>, Ref)>,
    trace: Vec<String>,
}

fn real_outputs() -> &'static [u32] {
    static V: OnceLock<Vec<u32>> = OnceLock::new();
    V.get_or_init(|| {
        vars()
            .iter()
            .filter(|v| v.causality == Causality::Output && v.base == Base::Real)
            .map(|v| v.vr)
            .collect()
    })
}

impl Run<'_> {
    fn fail(&self, what: String) -> ! {
        let r = &self.r;
        let fresh = Ref::fresh();
        let mut changed: Vec<String> = r
            .values
            .iter()
            .filter(|(vr, v)| fresh.values[*vr] != **v)
            .map(|(vr, v)| format!("{} = {v:?}", var(*vr).unwrap().name))
            .collect();
        changed.sort();
        panic!(
            "{what}\ncalls so far:\n  {}\nreference: {:?}, start {}, stop {:?}, time {}, last ok {}, terminated {}, rates {:?}, extreme {}, changed values [{}], {} FMU states alive",
            self.trace.join("\n  "),
            r.st, r.start, r.stop, r.time, r.last_ok, r.terminated, r.rates, r.extreme,
            changed.join(", "),
            self.live.len()
        );
    }

    /// Checks a status against the prediction, and the log of the call against the status.
    fn expect(&mut self, call: &str, got: Status, want: Status) {
        let log = self.inst.take_log();
        if std::env::var("FMU_PROPTEST_STATS").is_ok() {
            let key = format!(
                "{} {:?} -> {got}",
                call.split('(').next().unwrap(),
                self.r.st
            );
            *STATS.lock().unwrap().entry(key).or_insert(0) += 1;
        }
        self.trace.push(format!("{call} -> {got}"));
        if log
            .iter()
            .any(|r| r.status == FATAL || r.message.contains("panic"))
        {
            self.fail(format!(
                "{call}: a panic or fatal error was logged: {log:?}"
            ));
        }
        if got != want {
            self.fail(format!(
                "{call}: status {got}, expected {want}; log {log:?}"
            ));
        }
        if got != OK && !log.iter().any(|r| r.status == got) {
            self.fail(format!("{call}: status {got} without a message: {log:?}"));
        }
        if got == OK && log.iter().any(|r| r.status >= ERROR) {
            self.fail(format!("{call}: OK but an error was logged: {log:?}"));
        }
    }

    /// The handle a selector stands for.
    fn handle(&self, h: HandleSel) -> *mut c_void {
        match h {
            HandleSel::Null => null_mut(),
            HandleSel::Live(i) if !self.live.is_empty() => {
                self.live[i as usize % self.live.len()].0
            }
            HandleSel::Live(_) => null_mut(),
            HandleSel::Stale(i) => {
                let stale: Vec<_> = self
                    .freed
                    .iter()
                    .filter(|p| !self.live.iter().any(|(q, _)| q == *p))
                    .collect();
                if stale.is_empty() {
                    (0x7000_0000_0000usize + i as usize * 16) as *mut c_void
                } else {
                    *stale[i as usize % stale.len()]
                }
            }
            // Never dereferenced by a correct FMU: it looks handles up in its own table first.
            HandleSel::Foreign(i) => [
                0x10usize,
                0xdead_bee0,
                usize::MAX & !7,
                0x7fff_0000_1000 + i as usize,
            ][i as usize % 4] as *mut c_void,
        }
    }

    fn live_index(&self, h: *mut c_void) -> Option<usize> {
        if h.is_null() {
            return None;
        }
        self.live.iter().position(|(p, _)| *p == h)
    }

    fn run(&mut self, op: &Op) {
        let inst = self.inst;
        let f = &inst.fmu.f;
        let st = self.r.st;
        match op {
            Op::Setup(start, stop) => {
                let s = match start {
                    StartSel::Zero => 0.0,
                    StartSel::Positive => 2.5,
                    StartSel::Negative => -3.0,
                    StartSel::Large => 1e9,
                    StartSel::Enormous => 1e300,
                    StartSel::Nan => f64::NAN,
                    StartSel::Inf => f64::INFINITY,
                };
                let e = match stop {
                    StopSel::None => None,
                    StopSel::After(k) => Some(s + *k as f64 / 64.0),
                    StopSel::BeforeStart => Some(s - 1.0),
                    StopSel::Nan => Some(f64::NAN),
                };
                let got = inst.setup(s, e);
                let valid = s.is_finite() && e.map_or(true, |e| e.is_finite() && e >= s);
                let ok = allowed(F::SetupExperiment, st) && valid;
                if ok {
                    self.r.start = s;
                    self.r.stop = e;
                    self.r.time = s;
                    self.r.last_ok = s;
                }
                self.expect(
                    &format!("SetupExperiment({s}, {e:?})"),
                    got,
                    ok_or_error(ok),
                );
            }
            Op::EnterInit => {
                let got = inst.enter_init();
                let ok = allowed(F::EnterInit, st);
                if ok {
                    self.r.st = St::InitMode;
                }
                self.expect("EnterInitializationMode", got, ok_or_error(ok));
            }
            Op::ExitInit => {
                let got = inst.exit_init();
                let ok = allowed(F::ExitInit, st) && self.r.initializable();
                if ok {
                    self.r.st = St::StepComplete;
                    self.r.time = self.r.start;
                    self.r.last_ok = self.r.start;
                } else if allowed(F::ExitInit, st) {
                    self.r.st = St::Error;
                }
                self.expect("ExitInitializationMode", got, ok_or_error(ok));
            }
            Op::Terminate => {
                let got = inst.terminate();
                let ok = allowed(F::Terminate, st);
                if ok {
                    self.r.st = St::Terminated;
                }
                self.expect("Terminate", got, ok_or_error(ok));
            }
            Op::Reset => {
                let got = inst.reset();
                let ok = allowed(F::Reset, st);
                if ok {
                    self.r = Ref::fresh();
                }
                self.expect("Reset", got, ok_or_error(ok));
            }
            Op::DoStep(current, step) => self.do_step(*current, *step),
            Op::CancelStep => {
                let got = inst.cancel_step();
                self.expect("CancelStep", got, ok_or_error(allowed(F::CancelStep, st)));
            }
            Op::SetReal(list) => {
                let vrs: Vec<u32> = list.iter().map(|(s, _)| pick_vr(*s)).collect();
                let vals: Vec<(f64, bool)> = list
                    .iter()
                    .map(|(s, v)| real_value(pick_vr(*s), *v))
                    .collect();
                let values: Vec<f64> = vals.iter().map(|v| v.0).collect();
                let got = inst.set_real(&vrs, &values);
                let ok = allowed(F::Set, st)
                    && vrs.iter().zip(&vals).all(|(vr, (x, _))| {
                        var(*vr).is_some_and(|v| {
                            v.base == Base::Real && self.r.settable(v) && v.accepts(*x)
                        })
                    });
                if ok {
                    self.apply(&vrs, &vals);
                }
                self.expect(
                    &format!("SetReal({vrs:?}, {values:?})"),
                    got,
                    ok_or_error(ok),
                );
            }
            Op::SetInteger(list) => {
                let vrs: Vec<u32> = list.iter().map(|(s, _)| pick_vr(*s)).collect();
                let ints: Vec<(i32, bool)> = list
                    .iter()
                    .map(|(s, v)| int_value(pick_vr(*s), *v))
                    .collect();
                let values: Vec<i32> = ints.iter().map(|v| v.0).collect();
                let got = inst.set_integer(&vrs, &values);
                let ok = allowed(F::Set, st)
                    && vrs.iter().zip(&values).all(|(vr, x)| {
                        var(*vr).is_some_and(|v| {
                            matches!(v.base, Base::Integer | Base::Enumeration(_))
                                && self.r.settable(v)
                                && v.accepts(*x as f64)
                        })
                    });
                if ok {
                    let vals: Vec<(f64, bool)> =
                        ints.iter().map(|(x, e)| (*x as f64, *e)).collect();
                    self.apply(&vrs, &vals);
                }
                self.expect(
                    &format!("SetInteger({vrs:?}, {values:?})"),
                    got,
                    ok_or_error(ok),
                );
            }
            Op::SetBoolean(list) => {
                let vrs: Vec<u32> = list.iter().map(|(s, _)| pick_vr(*s)).collect();
                let values: Vec<i32> = list.iter().map(|(_, v)| bool_value(*v)).collect();
                let got = inst.set_boolean(&vrs, &values);
                let ok = allowed(F::Set, st)
                    && vrs.iter().zip(&values).all(|(vr, x)| {
                        var(*vr).is_some_and(|v| {
                            v.base == Base::Boolean && self.r.settable(v) && v.accepts(*x as f64)
                        })
                    });
                if ok {
                    let vals: Vec<(f64, bool)> =
                        values.iter().map(|x| (*x as f64, false)).collect();
                    self.apply(&vrs, &vals);
                }
                self.expect(
                    &format!("SetBoolean({vrs:?}, {values:?})"),
                    got,
                    ok_or_error(ok),
                );
            }
            Op::GetReal(list) => {
                let vrs: Vec<u32> = list.iter().map(|s| pick_vr(*s)).collect();
                let (got, values) = inst.get_real(&vrs);
                let ok = allowed(F::Get, st) && self.readable(&vrs, |b| b == Base::Real);
                self.expect(&format!("GetReal({vrs:?})"), got, ok_or_error(ok));
                if ok {
                    self.check_values(&vrs, &values);
                }
            }
            Op::GetInteger(list) => {
                let vrs: Vec<u32> = list.iter().map(|s| pick_vr(*s)).collect();
                let (got, values) = inst.get_integer(&vrs);
                let ok = allowed(F::Get, st)
                    && self.readable(&vrs, |b| matches!(b, Base::Integer | Base::Enumeration(_)));
                self.expect(&format!("GetInteger({vrs:?})"), got, ok_or_error(ok));
                if ok {
                    let v: Vec<f64> = values.iter().map(|x| *x as f64).collect();
                    self.check_values(&vrs, &v);
                }
            }
            Op::GetBoolean(list) => {
                let vrs: Vec<u32> = list.iter().map(|s| pick_vr(*s)).collect();
                let (got, values) = inst.get_boolean(&vrs);
                let ok = allowed(F::Get, st) && self.readable(&vrs, |b| b == Base::Boolean);
                self.expect(&format!("GetBoolean({vrs:?})"), got, ok_or_error(ok));
                if ok {
                    if values.iter().any(|b| *b != 0 && *b != 1) {
                        self.fail(format!("GetBoolean({vrs:?}) gave {values:?}"));
                    }
                    let v: Vec<f64> = values.iter().map(|x| *x as f64).collect();
                    self.check_values(&vrs, &v);
                }
            }
            Op::String { set, vrs } => {
                // The FMU has no String variable: only an empty call succeeds.
                let vrs: Vec<u32> = vrs.iter().map(|s| pick_vr(*s)).collect();
                let text = CString::new("%s%n").unwrap();
                let mut strings: Vec<*const c_char> = vec![text.as_ptr(); vrs.len()];
                // SAFETY: arrays of vrs.len() entries alive for the call.
                let got = unsafe {
                    if *set {
                        (f.fmi2SetString)(inst.c, vrs.as_ptr(), vrs.len(), strings.as_ptr())
                    } else {
                        (f.fmi2GetString)(inst.c, vrs.as_ptr(), vrs.len(), strings.as_mut_ptr())
                    }
                };
                let group = if *set { F::Set } else { F::Get };
                let ok = allowed(group, st) && vrs.is_empty();
                self.expect(
                    &format!("{}String({vrs:?})", if *set { "Set" } else { "Get" }),
                    got,
                    ok_or_error(ok),
                );
            }
            Op::InputDerivatives(list) => {
                let vrs: Vec<u32> = list.iter().map(|(s, _, _)| pick_vr(*s)).collect();
                let orders: Vec<i32> = list.iter().map(|(_, o, _)| *o).collect();
                let values: Vec<f64> = list
                    .iter()
                    .map(|(_, _, v)| match v.kind {
                        ValKind::Valid => v.u - 0.5,
                        _ => real_value(0, *v).0,
                    })
                    .collect();
                let got = inst.set_input_derivatives(&vrs, &orders, &values);
                let ok = allowed(F::SetInputDerivatives, st)
                    && vrs.iter().zip(&orders).zip(&values).all(|((vr, o), x)| {
                        var(*vr).is_some_and(|v| {
                            v.base == Base::Real && v.causality == Causality::Input
                        }) && *o == 1
                            && x.is_finite()
                    });
                if ok {
                    for (vr, x) in vrs.iter().zip(&values) {
                        self.r.rates[(*vr - 1) as usize] = *x;
                    }
                }
                self.expect(
                    &format!("SetRealInputDerivatives({vrs:?}, {orders:?}, {values:?})"),
                    got,
                    ok_or_error(ok),
                );
            }
            Op::OutputDerivatives(list) => {
                let vrs: Vec<u32> = list.iter().map(|(s, _)| pick_vr(*s)).collect();
                let orders: Vec<i32> = list.iter().map(|(_, o)| *o).collect();
                let (got, values) = inst.output_derivatives(&vrs, &orders);
                let ok = allowed(F::GetOutputDerivatives, st)
                    && vrs.iter().zip(&orders).all(|(vr, o)| {
                        var(*vr).is_some_and(|v| {
                            v.base == Base::Real && v.causality == Causality::Output
                        }) && *o == 1
                    })
                    && (vrs.is_empty() || self.r.outputs_available());
                self.expect(
                    &format!("GetRealOutputDerivatives({vrs:?}, {orders:?})"),
                    got,
                    ok_or_error(ok),
                );
                if ok && !self.r.extreme && values.iter().any(|x| !x.is_finite()) {
                    self.fail(format!("output derivatives not finite: {values:?}"));
                }
            }
            Op::Directional(unknowns, knowns, seed) => {
                let u: Vec<u32> = unknowns.iter().map(|s| pick_vr(*s)).collect();
                let k: Vec<u32> = knowns.iter().map(|s| pick_vr(*s)).collect();
                let s = match seed.kind {
                    ValKind::Valid => 1.0,
                    _ => real_value(0, *seed).0,
                };
                let seeds = vec![s; k.len()];
                let (got, values) = inst.directional_derivative(&u, &k, &seeds);
                let is = |vr: &u32, c: Causality| {
                    var(*vr).is_some_and(|v| v.base == Base::Real && v.causality == c)
                };
                let ok = allowed(F::DirectionalDerivative, st)
                    && u.iter().all(|vr| is(vr, Causality::Output))
                    && k.iter().all(|vr| is(vr, Causality::Input))
                    && seeds.iter().all(|x| x.is_finite())
                    && self.r.outputs_available();
                self.expect(
                    &format!("GetDirectionalDerivative({u:?}, {k:?}, {s})"),
                    got,
                    ok_or_error(ok),
                );
                if ok && !self.r.extreme && values.iter().any(|x| !x.is_finite()) {
                    self.fail(format!("directional derivatives not finite: {values:?}"));
                }
            }
            Op::Status(which, kind) => self.status(*which, *kind),
            Op::DebugLogging(on, cats) => {
                const NAMES: [&str; 7] = [
                    "logStatusError",
                    "logStatusWarning",
                    "logEvents",
                    "logFmiCalls",
                    "logAll",
                    "logNoSuchCategory",
                    "%s%n%s%n",
                ];
                let names: Vec<&str> = cats.iter().map(|c| NAMES[*c as usize]).collect();
                let got = inst.set_debug_logging(*on, &names);
                let ok = allowed(F::SetDebugLogging, st) && cats.iter().all(|c| *c < 5);
                self.expect(
                    &format!("SetDebugLogging({on}, {names:?})"),
                    got,
                    ok_or_error(ok),
                );
            }
            Op::GetState(h) => {
                let mut slot = self.handle(*h);
                let before = slot;
                let got = inst.get_fmu_state(&mut slot);
                let reuse = self.live_index(before);
                let ok = allowed(F::FmuState, st) && (before.is_null() || reuse.is_some());
                self.expect(&format!("GetFMUstate({before:p})"), got, ok_or_error(ok));
                if ok {
                    match reuse {
                        Some(i) => {
                            if slot != before {
                                self.fail(format!(
                                    "a reused FMU state moved: {before:p} -> {slot:p}"
                                ));
                            }
                            self.live[i].1 = self.r.clone();
                        }
                        None => {
                            if slot.is_null() || self.live_index(slot).is_some() {
                                self.fail(format!("GetFMUstate gave handle {slot:p}"));
                            }
                            self.live.push((slot, self.r.clone()));
                        }
                    }
                } else if slot != before {
                    self.fail("a refused GetFMUstate changed the slot".into());
                }
            }
            Op::SetState(h) => {
                let handle = self.handle(*h);
                let got = inst.set_fmu_state(handle);
                let found = self.live_index(handle);
                let ok = allowed(F::FmuState, st) && found.is_some();
                if let (true, Some(i)) = (ok, found) {
                    self.r = self.live[i].1.clone();
                }
                self.expect(&format!("SetFMUstate({handle:p})"), got, ok_or_error(ok));
            }
            Op::FreeState(h) => {
                let mut slot = self.handle(*h);
                let before = slot;
                let got = inst.free_fmu_state(&mut slot);
                let found = self.live_index(before);
                let ok = allowed(F::FmuState, st) && (before.is_null() || found.is_some());
                self.expect(&format!("FreeFMUstate({before:p})"), got, ok_or_error(ok));
                if ok && !slot.is_null() {
                    self.fail(format!("FreeFMUstate left the slot at {slot:p}"));
                }
                if let (true, Some(i)) = (ok, found) {
                    self.live.remove(i);
                    self.freed.push(before);
                }
            }
            Op::Serialize(h, short) => {
                let handle = self.handle(*h);
                let found = self.live_index(handle);
                let ok = allowed(F::FmuState, st) && found.is_some();
                let mut size = 0usize;
                // SAFETY: one writable size.
                let got = unsafe { (f.fmi2SerializedFMUstateSize)(inst.c, handle, &mut size) };
                self.expect(
                    &format!("SerializedFMUstateSize({handle:p})"),
                    got,
                    ok_or_error(ok),
                );
                if !ok {
                    let mut buffer = vec![0u8; 4096];
                    // SAFETY: a writable buffer of 4096 bytes.
                    let got = unsafe {
                        (f.fmi2SerializeFMUstate)(
                            inst.c,
                            handle,
                            buffer.as_mut_ptr() as *mut c_char,
                            4096,
                        )
                    };
                    self.expect(&format!("SerializeFMUstate({handle:p})"), got, ERROR);
                    if buffer.iter().any(|b| *b != 0) {
                        self.fail("a refused SerializeFMUstate wrote to the buffer".into());
                    }
                    return;
                }
                let n = if *short { size.saturating_sub(1) } else { size };
                let mut buffer = vec![0u8; size + 16];
                // SAFETY: a writable buffer of at least n bytes.
                let got = unsafe {
                    (f.fmi2SerializeFMUstate)(inst.c, handle, buffer.as_mut_ptr() as *mut c_char, n)
                };
                self.expect(
                    &format!("SerializeFMUstate({handle:p}, {n})"),
                    got,
                    ok_or_error(!*short),
                );
                if buffer[size..].iter().any(|b| *b != 0) {
                    self.fail("SerializeFMUstate wrote past the size it announced".into());
                }
                if !*short {
                    buffer.truncate(size);
                    let snapshot = self.live[found.unwrap()].1.clone();
                    if self.pool.len() >= 8 {
                        self.pool.remove(0);
                    }
                    self.pool.push((buffer, snapshot));
                }
            }
            Op::Deserialize(i, m, h) => {
                let (mut bytes, snapshot) = if self.pool.is_empty() {
                    (b"FMI2STAT".to_vec(), None)
                } else {
                    let (b, r) = &self.pool[*i as usize % self.pool.len()];
                    (b.clone(), Some(r.clone()))
                };
                let intact = snapshot.is_some() && matches!(m, Mutation::Intact);
                match *m {
                    Mutation::Intact => {}
                    Mutation::Truncate(p) => bytes.truncate((p * bytes.len() as f64) as usize),
                    Mutation::Flip(p, x) => {
                        let i = ((p * bytes.len() as f64) as usize).min(bytes.len() - 1);
                        bytes[i] ^= x;
                    }
                    Mutation::Append(b) => bytes.push(b),
                    Mutation::Garbage(seed) => {
                        let mut x = seed as u32 | 1;
                        let n = bytes.len();
                        bytes = (0..n)
                            .map(|_| {
                                x ^= x << 13;
                                x ^= x >> 17;
                                x ^= x << 5;
                                x as u8
                            })
                            .collect();
                        bytes[..4].copy_from_slice(b"FMI2");
                    }
                    Mutation::Empty => bytes.clear(),
                }
                let mut slot = self.handle(*h);
                let before = slot;
                let reuse = self.live_index(before);
                let got = inst.deserialize(&bytes, &mut slot);
                let ok =
                    allowed(F::FmuState, st) && intact && (before.is_null() || reuse.is_some());
                self.expect(
                    &format!(
                        "DeSerializeFMUstate({} bytes, {m:?}, {before:p})",
                        bytes.len()
                    ),
                    got,
                    ok_or_error(ok),
                );
                if ok {
                    let snapshot = snapshot.unwrap();
                    match reuse {
                        Some(i) => self.live[i].1 = snapshot,
                        None => {
                            if slot.is_null() || self.live_index(slot).is_some() {
                                self.fail(format!("DeSerializeFMUstate gave handle {slot:p}"));
                            }
                            self.live.push((slot, snapshot));
                        }
                    }
                } else if slot != before {
                    self.fail("a refused DeSerializeFMUstate changed the slot".into());
                }
            }
            Op::Nulls(which) => self.nulls(*which),
            Op::Init => {
                self.run(&Op::EnterInit);
                self.run(&Op::ExitInit);
            }
            Op::Preset(k) => {
                let sel = |name: &str| vars().iter().position(|v| v.name == name).unwrap() as u16;
                let valid = |u| ValSel {
                    kind: ValKind::Valid,
                    u,
                };
                let op = match k {
                    0 => Op::SetReal(vec![(sel("solver_step"), valid(0.6))]),
                    1 => Op::SetInteger(vec![(sel("tether_model"), valid(0.99))]),
                    2 => Op::SetReal(
                        (1..=4)
                            .map(|i| (sel(&format!("rotor_speed_{i}")), valid(0.1)))
                            .collect(),
                    ),
                    3 => Op::InputDerivatives(vec![(sel("wind_speed"), 1, valid(0.8))]),
                    _ => Op::SetReal(vec![(sel("gust_amplitude"), valid(0.3))]),
                };
                self.run(&op);
            }
        }
    }

    fn apply(&mut self, vrs: &[u32], vals: &[(f64, bool)]) {
        for (vr, (x, extreme)) in vrs.iter().zip(vals) {
            self.r.values.insert(*vr, Some(*x));
            self.r.extreme |= *extreme;
        }
    }

    /// Whether every value reference is a variable of a base type `ok_type` whose value exists now.
    fn readable(&self, vrs: &[u32], ok_type: impl Fn(Base) -> bool) -> bool {
        vrs.iter().all(|vr| {
            var(*vr)
                .is_some_and(|v| ok_type(v.base) && (v.is_value() || self.r.outputs_available()))
        })
    }

    fn check_values(&self, vrs: &[u32], values: &[f64]) {
        for (vr, x) in vrs.iter().zip(values) {
            let v = var(*vr).unwrap();
            if let Some(Some(want)) = self.r.values.get(vr) {
                // Compared as numbers: an input of -0.0 reads back as +0.0 after a step.
                if want != x {
                    self.fail(format!("{} = {x:e}, expected {want:e}", v.name));
                }
            } else if !v.is_value() && !self.r.extreme && !x.is_finite() {
                self.fail(format!("{} = {x} is not finite", v.name));
            }
        }
    }

    fn do_step(&mut self, current: CurrentSel, step: StepSel) {
        let r = &self.r;
        let dt = r.value("solver_step");
        let now = r.time;
        let c = match current {
            CurrentSel::Exact => now,
            CurrentSel::Rounded => now + now.abs() * 1e-15,
            CurrentSel::Off => now + 1e-3 * now.abs().max(1.0),
            CurrentSel::Past => now - 1.0 / 64.0 * now.abs().max(1.0),
            CurrentSel::Nan => f64::NAN,
        };
        let h = match step {
            StepSel::Grid(k) => k as f64 / 64.0,
            StepSel::Zero => 0.0,
            StepSel::Negative => -1.0 / 64.0,
            StepSel::Nan => f64::NAN,
            StepSel::Inf => f64::INFINITY,
            StepSel::Huge(i) => [1e12, 1e300, f64::MAX][i as usize],
            // A blow-up with a solver step beyond RK4's stability limit; else far too many steps.
            StepSel::Big => {
                if dt >= 1.0 {
                    500.0
                } else {
                    1e12
                }
            }
        };
        let before = if self.r.st == St::StepComplete {
            Some(self.inst.get_real(real_outputs()))
        } else {
            None
        };
        let got = self.inst.do_step(c, h);
        // FMI 2.0: the master's point must be the FMU's time (within the documented relative
        // tolerance 1e-9), the step positive, the end not past a defined stop time; the FMU refuses
        // a step of more than 1e7 solver steps instead of running for hours.
        let tolerance = 1e-9 * now.abs().max(h.abs()).max(1.0);
        let t_end = c + h;
        let valid = h.is_finite()
            && h > 0.0
            && c.is_finite()
            && (c - now).abs() <= tolerance
            && r.stop
                .map_or(true, |stop| t_end <= stop + 1e-9 * stop.abs().max(1.0))
            && (t_end - now) / dt <= 1e7;
        let ok = allowed(F::DoStep, self.r.st) && valid;
        // An input derivative that would carry its input out of the declared range by t_end makes
        // the FMU discard the step; an input whose value the reference lost (None) may do so too.
        let leaves_range = self.r.rates.iter().enumerate().any(|(i, rate)| {
            let vr = i as u32 + 1;
            *rate != 0.0
                && match (self.r.values.get(&vr).copied().flatten(), var(vr)) {
                    (Some(v), Some(spec)) => {
                        !(spec.min..=spec.max).contains(&(v + rate * (t_end - now)))
                    }
                    _ => true,
                }
        });
        let may_discard = ok
            && (dt >= 1.0
                || self.r.extreme
                || leaves_range
                || self.r.rates.iter().any(|x| x.abs() > 0.4));
        let call = format!("DoStep({c:e}, {h:e})");
        if may_discard && got == DISCARD {
            self.expect(&call, got, DISCARD);
            self.r.st = St::StepFailed;
            self.r.terminated = true;
            let after = self.inst.get_real(real_outputs());
            let before = before.unwrap();
            if after.0 != OK
                || after
                    .1
                    .iter()
                    .zip(&before.1)
                    .any(|(a, b)| a.to_bits() != b.to_bits())
            {
                self.fail(format!(
                    "a discarded step changed the outputs: {before:?} -> {after:?}"
                ));
            }
            self.trace
                .push("  (outputs of the last good point kept)".into());
            return;
        }
        self.expect(&call, got, ok_or_error(ok));
        if ok {
            self.r.time = t_end;
            self.r.last_ok = t_end;
            for (i, rate) in self.r.rates.iter().enumerate() {
                if *rate != 0.0 {
                    self.r.values.insert(i as u32 + 1, None);
                }
            }
            let (s, out) = self.inst.get_real(real_outputs());
            self.inst.take_log();
            if s != OK || out.iter().any(|x| !x.is_finite()) {
                self.fail(format!("outputs after an OK step: {s} {out:?}"));
            }
        }
    }

    fn status(&mut self, which: u8, kind: i32) {
        let inst = self.inst;
        let f = &inst.fmu.f;
        let st = self.r.st;
        let allowed = allowed(F::Status, st);
        let (name, got, want) = match which {
            0 => {
                let mut v: c_int = -1;
                // SAFETY: one writable value.
                let s = unsafe { (f.fmi2GetStatus)(inst.c, kind, &mut v) };
                // fmi2DoStepStatus and fmi2PendingStatus concern asynchronous steps: none here.
                ("GetStatus", s, ERROR)
            }
            1 => {
                let (s, v) = inst.real_status(kind);
                let ok = allowed && kind == LAST_SUCCESSFUL_TIME;
                if ok && v.to_bits() != self.r.last_ok.to_bits() {
                    self.fail(format!(
                        "fmi2LastSuccessfulTime = {v}, expected {}",
                        self.r.last_ok
                    ));
                }
                ("GetRealStatus", s, ok_or_error(ok))
            }
            2 => {
                let mut v: c_int = -1;
                // SAFETY: one writable value.
                let s = unsafe { (f.fmi2GetIntegerStatus)(inst.c, kind, &mut v) };
                ("GetIntegerStatus", s, ERROR)
            }
            3 => {
                let (s, v) = inst.boolean_status(kind);
                let ok = allowed && kind == TERMINATED;
                if ok && v != self.r.terminated as c_int {
                    self.fail(format!(
                        "fmi2Terminated = {v}, expected {}",
                        self.r.terminated
                    ));
                }
                ("GetBooleanStatus", s, ok_or_error(ok))
            }
            _ => {
                let mut v: *const c_char = null();
                // SAFETY: one writable value.
                let s = unsafe { (f.fmi2GetStringStatus)(inst.c, kind, &mut v) };
                ("GetStringStatus", s, ERROR)
            }
        };
        self.expect(&format!("{name}({kind})"), got, want);
    }

    /// NULL pointers where the FMU must refuse them (and zero-length calls with NULL arrays, which
    /// are fine where the state allows the function).
    fn nulls(&mut self, which: u8) {
        let inst = self.inst;
        let f = &inst.fmu.f;
        let c = inst.c;
        let st = self.r.st;
        let vr = [1u32, 101];
        let mut real = [0.0f64; 2];
        let int = [0 as c_int; 2];
        let handle = self.live.first().map_or(null_mut(), |(h, _)| *h);
        // SAFETY: every non-NULL pointer is valid for its stated length; the NULL ones are what is
        // tested, and the FMU must detect them before any access.
        let (name, got, want) = unsafe {
            match which {
                0 => (
                    "GetReal(vr NULL)",
                    (f.fmi2GetReal)(c, null(), 2, real.as_mut_ptr()),
                    ERROR,
                ),
                1 => (
                    "GetReal(values NULL)",
                    (f.fmi2GetReal)(c, vr.as_ptr(), 2, null_mut()),
                    ERROR,
                ),
                2 => (
                    "SetReal(values NULL)",
                    (f.fmi2SetReal)(c, vr.as_ptr(), 1, null()),
                    ERROR,
                ),
                3 => (
                    "SetInteger(vr NULL)",
                    (f.fmi2SetInteger)(c, null(), 1, int.as_ptr()),
                    ERROR,
                ),
                4 => (
                    "GetBoolean(values NULL)",
                    (f.fmi2GetBoolean)(c, vr.as_ptr(), 1, null_mut()),
                    ERROR,
                ),
                5 => (
                    "SetDebugLogging(categories NULL)",
                    (f.fmi2SetDebugLogging)(c, 1, 3, null()),
                    ERROR,
                ),
                6 => (
                    "GetFMUstate(NULL)",
                    (f.fmi2GetFMUstate)(c, null_mut()),
                    ERROR,
                ),
                7 => (
                    "FreeFMUstate(NULL)",
                    (f.fmi2FreeFMUstate)(c, null_mut()),
                    ERROR,
                ),
                8 => (
                    "SerializedFMUstateSize(size NULL)",
                    (f.fmi2SerializedFMUstateSize)(c, handle, null_mut()),
                    ERROR,
                ),
                9 => {
                    let mut s = null_mut();
                    (
                        "DeSerializeFMUstate(bytes NULL)",
                        (f.fmi2DeSerializeFMUstate)(c, null(), 64, &mut s),
                        ERROR,
                    )
                }
                10 => (
                    "GetRealStatus(value NULL)",
                    (f.fmi2GetRealStatus)(c, LAST_SUCCESSFUL_TIME, null_mut()),
                    ERROR,
                ),
                11 => {
                    let seed = [1.0];
                    (
                        "GetDirectionalDerivative(result NULL)",
                        (f.fmi2GetDirectionalDerivative)(
                            c,
                            vr[1..].as_ptr(),
                            1,
                            vr.as_ptr(),
                            1,
                            seed.as_ptr(),
                            null_mut(),
                        ),
                        ERROR,
                    )
                }
                12 => (
                    "SetRealInputDerivatives(order NULL)",
                    (f.fmi2SetRealInputDerivatives)(c, vr.as_ptr(), 1, null(), real.as_ptr()),
                    ERROR,
                ),
                13 => (
                    "SerializeFMUstate(buffer NULL)",
                    (f.fmi2SerializeFMUstate)(c, handle, null_mut(), 100),
                    ERROR,
                ),
                14 => {
                    let ok = allowed(F::Get, st);
                    (
                        "GetReal(NULL, 0, NULL)",
                        (f.fmi2GetReal)(c, null(), 0, null_mut()),
                        ok_or_error(ok),
                    )
                }
                _ => {
                    let ok = allowed(F::Set, st);
                    (
                        "SetReal(NULL, 0, NULL)",
                        (f.fmi2SetReal)(c, null(), 0, null()),
                        ok_or_error(ok),
                    )
                }
            }
        };
        self.expect(name, got, want);
        // The same with a NULL instance: always an error, never a crash.
        // SAFETY: a NULL component is refused before anything is read.
        let null_instance = unsafe { (f.fmi2DoStep)(null_mut(), 0.0, 0.1, 1) };
        if null_instance != ERROR {
            self.fail(format!("fmi2DoStep(NULL) returned {null_instance}"));
        }
    }
}

static STATS: Mutex<std::collections::BTreeMap<String, u64>> =
    Mutex::new(std::collections::BTreeMap::new());

fn ok_or_error(ok: bool) -> Status {
    if ok {
        OK
    } else {
        ERROR
    }
}

// ---------------------------------------------------------------------------------------------
// The well-formed run compared after fmi2Reset.

/// Every input and parameter value (as read in initialization mode), then the Real outputs after
/// each of four steps, as bits.
fn well_formed_run(inst: &Instance) -> Result<Vec<u64>, String> {
    let check = |what: &str, s: Status| {
        if s == OK {
            Ok(())
        } else {
            Err(format!("{what} returned {s}: {:?}", inst.take_log()))
        }
    };
    check("SetupExperiment", inst.setup(0.0, Some(1.0)))?;
    check("EnterInitializationMode", inst.enter_init())?;
    let mut bits = Vec::new();
    for v in vars().iter().filter(|v| v.is_value()) {
        let x = match v.base {
            Base::Real => inst.get_real(&[v.vr]),
            Base::Boolean => {
                let (s, b) = inst.get_boolean(&[v.vr]);
                (s, vec![b[0] as f64])
            }
            _ => {
                let (s, i) = inst.get_integer(&[v.vr]);
                (s, vec![i[0] as f64])
            }
        };
        check(v.name, x.0)?;
        bits.push(x.1[0].to_bits());
    }
    check("ExitInitializationMode", inst.exit_init())?;
    let mut t = 0.0;
    for _ in 0..4 {
        check("DoStep", inst.do_step(t, 1.0 / 64.0))?;
        t += 1.0 / 64.0;
        let (s, out) = inst.get_real(real_outputs());
        check("GetReal", s)?;
        bits.extend(out.iter().map(|x| x.to_bits()));
    }
    Ok(bits)
}

fn fresh_run(fmu: &Arc<Fmu>) -> &'static [u64] {
    static FRESH: OnceLock<Vec<u64>> = OnceLock::new();
    FRESH.get_or_init(|| well_formed_run(&Instance::new(fmu, "fresh", guid())).unwrap())
}

fn check_sequence(fmu: &Arc<Fmu>, ops: &[Op]) {
    let fresh = fresh_run(fmu);
    let inst = Instance::new(fmu, "attacked%s%n", guid());
    let mut run = Run {
        inst: &inst,
        r: Ref::fresh(),
        live: Vec::new(),
        freed: Vec::new(),
        pool: Vec::new(),
        trace: Vec::new(),
    };
    for op in ops {
        run.run(op);
    }
    let reset = inst.reset();
    run.expect("Reset (final)", reset, OK);
    match well_formed_run(&inst) {
        Ok(bits) if bits == fresh => {}
        Ok(_) => run.fail("a well-formed run after fmi2Reset differs from a fresh one".into()),
        Err(e) => run.fail(format!("a well-formed run after fmi2Reset failed: {e}")),
    }
    // `inst` is freed here with every FMU state it still holds.
}

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases(),
        failure_persistence: None,
        max_shrink_iters: 2000,
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_call_sequences_follow_the_fmi2_state_machine(ops in prop::collection::vec(op(), 1..40)) {
        static FMU: OnceLock<Arc<Fmu>> = OnceLock::new();
        let fmu = FMU.get_or_init(uav_fmu);
        check_sequence(fmu, &ops);
        if std::env::var("FMU_PROPTEST_STATS").is_ok() {
            eprintln!("{:#?}", STATS.lock().unwrap());
        }
    }
}

/// The reference model itself is not vacuous: a sequence that is wrong by the standard is
/// predicted as an error, and the reset check notices a changed parameter.
#[test]
fn the_reference_model_predicts_errors_and_notices_differences() {
    assert!(!allowed(F::DoStep, St::InitMode));
    assert!(!allowed(F::Set, St::Terminated));
    assert!(allowed(F::Get, St::Error));
    let fmu = uav_fmu();
    let fresh = fresh_run(&fmu).to_vec();
    let inst = Instance::new(&fmu, "changed", guid());
    assert_eq!(inst.set_real(&[vr_of("gust_amplitude")], &[3.0]), OK);
    let changed = well_formed_run(&inst).unwrap();
    assert_ne!(changed, fresh);
    let var = var(vr_of("solver_step")).unwrap();
    assert!(!var.accepts(0.0) && var.accepts(10.0) && !var.accepts(10.5));
}

// ---------------------------------------------------------------------------------------------
// Forged FMU states: a serialized state whose payload is changed and whose checksum is then
// recomputed passes the frame checks, so only the FMU's validation of every value stands between
// it and the model. Whatever it holds, the FMU must refuse it or run it without a panic, and the
// instance must stay usable.

#[derive(Debug, Clone)]
enum Forge {
    Xor(f64, u8),
    F64(f64, u8),
    U64(f64, u8),
}

fn forge() -> impl Strategy<Value = Forge> {
    prop_oneof![
        (0.0..1.0f64, 1..=255u8).prop_map(|(p, x)| Forge::Xor(p, x)),
        (0.0..1.0f64, 0..8u8).prop_map(|(p, k)| Forge::F64(p, k)),
        (0.0..1.0f64, 0..6u8).prop_map(|(p, k)| Forge::U64(p, k)),
    ]
}

/// A serialized state of the default case after a few steps, with its payload's offset and length.
fn victim(fmu: &Arc<Fmu>) -> &'static (Vec<u8>, usize, usize) {
    static V: OnceLock<(Vec<u8>, usize, usize)> = OnceLock::new();
    V.get_or_init(|| {
        let inst = Instance::new(fmu, "victim", guid());
        assert_eq!(inst.setup(0.0, None), OK);
        assert_eq!(inst.enter_init(), OK);
        assert_eq!(inst.exit_init(), OK);
        assert_eq!(inst.do_step(0.0, 0.05), OK);
        let mut s = null_mut();
        assert_eq!(inst.get_fmu_state(&mut s), OK);
        let (status, bytes) = inst.serialize(s);
        assert_eq!(status, OK);
        let guid_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
        let start = 16 + guid_len + 8;
        let len = u64::from_le_bytes(bytes[start - 8..start].try_into().unwrap()) as usize;
        assert_eq!(start + len + 4, bytes.len(), "the documented layout");
        (bytes, start, len)
    })
}

fn check_forgery(fmu: &Arc<Fmu>, forgeries: &[Forge]) {
    let (original, start, len) = victim(fmu);
    let mut bytes = original.clone();
    for f in forgeries {
        let at = |p: f64, width: usize| start + ((p * (len - width) as f64) as usize);
        match *f {
            Forge::Xor(p, x) => bytes[at(p, 1)] ^= x,
            Forge::F64(p, k) => {
                let v = [
                    f64::NAN,
                    f64::INFINITY,
                    -1e300,
                    1e300,
                    -1.0,
                    0.0,
                    f64::MIN_POSITIVE,
                    2000.0,
                ][k as usize];
                let i = at(p, 8);
                bytes[i..i + 8].copy_from_slice(&v.to_le_bytes());
            }
            Forge::U64(p, k) => {
                let v = [0u64, 1, 7, u32::MAX as u64, u64::MAX, 1 << 40][k as usize];
                let i = at(p, 8);
                bytes[i..i + 8].copy_from_slice(&v.to_le_bytes());
            }
        }
    }
    let crc = crc32fast::hash(&bytes[*start..start + len]);
    let n = bytes.len();
    bytes[n - 4..].copy_from_slice(&crc.to_le_bytes());

    let inst = Instance::new(fmu, "forged", guid());
    let fresh = fresh_run(fmu);
    let mut trace = Vec::new();
    let mut check = |what: &str, s: Status, allowed: &[Status]| {
        let log = inst.take_log();
        trace.push(format!("{what} -> {s}"));
        assert!(
            allowed.contains(&s)
                && !log
                    .iter()
                    .any(|r| r.status == FATAL || r.message.contains("panic")),
            "{what} returned {s}: {log:?}\n{trace:?}\nforgeries {forgeries:?}"
        );
    };
    let mut state = null_mut();
    let s = inst.deserialize(&bytes, &mut state);
    check("DeSerializeFMUstate", s, &[OK, ERROR]);
    if s == OK {
        check("SetFMUstate", inst.set_fmu_state(state), &[OK]);
        let (s, _) = inst.get_real(real_outputs());
        check("GetReal", s, &[OK, ERROR]);
        let (s, t) = inst.real_status(LAST_SUCCESSFUL_TIME);
        check("GetRealStatus", s, &[OK, ERROR]);
        let t = if s == OK { t } else { 0.0 };
        check("DoStep", inst.do_step(t, 0.05), &[OK, ERROR, DISCARD]);
        let (s, _) = inst.output_derivatives(&real_outputs()[..2], &[1, 1]);
        check("GetRealOutputDerivatives", s, &[OK, ERROR]);
        let mut again = null_mut();
        check("GetFMUstate", inst.get_fmu_state(&mut again), &[OK]);
        let (s, round) = inst.serialize(again);
        check("SerializeFMUstate", s, &[OK]);
        let mut back = null_mut();
        check(
            "DeSerializeFMUstate (round trip)",
            inst.deserialize(&round, &mut back),
            &[OK],
        );
        check("Terminate", inst.terminate(), &[OK, ERROR]);
    }
    check("Reset", inst.reset(), &[OK]);
    assert_eq!(
        well_formed_run(&inst).as_deref(),
        Ok(fresh),
        "a well-formed run after a forged state and fmi2Reset; forgeries {forgeries:?}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases() / 5,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn forged_states_with_valid_checksums_are_refused_or_run_without_a_panic(
        forgeries in prop::collection::vec(forge(), 1..4)
    ) {
        static FMU: OnceLock<Arc<Fmu>> = OnceLock::new();
        let fmu = FMU.get_or_init(uav_fmu);
        check_forgery(fmu, &forgeries);
    }
}
