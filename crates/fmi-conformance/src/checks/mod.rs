//! Model-independent whole-FMU checks: every FMU of the workspace passes the same ones, written
//! once here against an [`FmuUnderTest`] descriptor built from the FMU's own variable table.
//!
//! An FMU's test file is a few lines:
//!
//! ```ignore
//! fn fmu_under_test() -> fmi_conformance::checks::FmuUnderTest { /* library, GUID, table, ... */ }
//! fmi_conformance::whole_fmu_checks!(fmu_under_test);
//! fmi_conformance::whole_fmu_fuzzing!(fmu_under_test);
//! ```
//!
//! [`whole_fmu_checks!`](crate::whole_fmu_checks) expands to one `#[test]` per check (the heap
//! check runs in a child process of the test binary, alone), [`crate::whole_fmu_fuzzing!`] to the
//! three tests of the property-based attack [`crate::fuzz`], which also needs the model's rules
//! ([`FmuUnderTest::fuzzing`]). The checks
//! read the FMU's capabilities and variables from the descriptor and assume nothing else about the
//! model, except that its default start values initialize and that any positive multiple of
//! [`FmuUnderTest::step`] is a step that works.

mod api;
mod fmi3_front;
mod heap;
mod lifecycle;
mod state_table;
mod values;

pub use api::*;
pub use fmi3_front::*;
pub use heap::*;
pub use lifecycle::*;
pub use state_table::*;
pub use values::*;

use fmi_host::{Fmu, Front, Host, OK};
use fmi_shell::variables::{Causality, Variability, Variable, VariableType};
use fmi_shell::ModelInfo;
use std::path::PathBuf;
use std::sync::Arc;

/// The base type of a variable, with its start value and range.
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    /// `fmi2Real`; `min_exclusive`: `min` itself is refused.
    Real {
        start: Option<f64>,
        min: f64,
        max: f64,
        min_exclusive: bool,
    },
    /// `fmi2Integer`.
    Integer {
        start: Option<i32>,
        min: i32,
        max: i32,
    },
    /// `fmi2Boolean`.
    Boolean { start: Option<bool> },
    /// A selector: an `fmi2Integer` whose values `first`, `first` + 1, … name the items.
    Selector {
        start: Option<i32>,
        first: i32,
        items: Vec<&'static str>,
    },
}

/// One variable of the FMU as the checks see it.
#[derive(Debug, Clone, PartialEq)]
pub struct VariableInfo {
    pub name: String,
    pub value_reference: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub kind: Kind,
}

impl VariableInfo {
    pub fn is_real(&self) -> bool {
        matches!(self.kind, Kind::Real { .. })
    }
    pub fn is_integer(&self) -> bool {
        matches!(self.kind, Kind::Integer { .. } | Kind::Selector { .. })
    }
    pub fn is_boolean(&self) -> bool {
        matches!(self.kind, Kind::Boolean { .. })
    }
    /// Settable before and during initialization: parameters and inputs (FMI 2.0.4, 2.2.7).
    pub fn settable_before_init(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }
    /// Settable at communication points: inputs and tunable parameters.
    pub fn settable_in_step_mode(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
    /// The start value as f64 (Booleans 0/1), if the variable has one.
    pub fn start(&self) -> Option<f64> {
        match &self.kind {
            Kind::Real { start, .. } => *start,
            Kind::Integer { start, .. } | Kind::Selector { start, .. } => start.map(f64::from),
            Kind::Boolean { start } => start.map(|b| f64::from(u8::from(b))),
        }
    }
    /// The declared range as f64: Booleans 0 ..= 1, selectors the first item's value ..= the last's.
    pub fn range(&self) -> (f64, f64) {
        match &self.kind {
            Kind::Real { min, max, .. } => (*min, *max),
            Kind::Integer { min, max, .. } => (f64::from(*min), f64::from(*max)),
            Kind::Selector { items, first, .. } => (
                f64::from(*first),
                f64::from(*first) + items.len() as f64 - 1.0,
            ),
            Kind::Boolean { .. } => (0.0, 1.0),
        }
    }
    /// Whether `value` is legal for the variable's type and range (a whole number for the
    /// Integer-based types, 0 or 1 for Booleans).
    pub fn accepts(&self, value: f64) -> bool {
        let (min, max) = self.range();
        let above_min = match self.kind {
            Kind::Real {
                min_exclusive: true,
                ..
            } => value > min,
            _ => value >= min,
        };
        let whole = self.is_real() || value.fract() == 0.0;
        value.is_finite() && whole && above_min && value <= max
    }
    /// A legal value other than the start value (None when the type has only one).
    pub fn other_value(&self) -> Option<f64> {
        let start = self.start()?;
        match &self.kind {
            Kind::Real { min, max, .. } => {
                let v = if max.is_finite() && *max > start {
                    start + (max - start) / 4.0
                } else if min.is_finite() && *min < start {
                    start - (start - min) / 4.0
                } else {
                    start + 1.0
                };
                (v != start).then_some(v)
            }
            Kind::Integer { min, max, .. } => {
                let s = start as i32;
                if s < *max {
                    Some(f64::from(s + 1))
                } else if s > *min {
                    Some(f64::from(s - 1))
                } else {
                    None
                }
            }
            Kind::Selector { items, first, .. } => {
                let first = f64::from(*first);
                (items.len() >= 2).then_some(if start == first { first + 1.0 } else { first })
            }
            Kind::Boolean { .. } => Some(1.0 - start),
        }
    }
}

/// A call must never end in fmi2Fatal or a panic caught at the C boundary (a panic inside the FMU
/// is a bug whatever the arguments).
pub fn assert_no_panic(status: fmi_host::Status, log: &[fmi_host::LogRecord], context: &str) {
    assert_ne!(status, fmi_host::FATAL, "{context}: fmi2Fatal {log:?}");
    assert!(
        !log.iter().any(|r| r.message.contains("panic")),
        "{context}: a panic inside the FMU: {log:?}"
    );
}

/// Converts rows of a model's variable table (the single source of truth) to the checks' list.
pub fn variables_of<K>(table: &[Variable<K>]) -> Vec<VariableInfo> {
    variables_where(table, |_| true)
}

/// The rows of a model's FMI 3.0 table that the shared checks drive: all but the FMI 3.0-only
/// structural parameters and arrays (UInt64, Float64 with a `<Dimension>`), which the FMI 3.0
/// tests of each FMU cover.
pub fn scalar_variables_of<K>(table: &[Variable<K>]) -> Vec<VariableInfo> {
    variables_where(table, |v| {
        !matches!(
            v.kind,
            VariableType::UInt64 { .. } | VariableType::RealArray { .. }
        )
    })
}

fn variables_where<K>(
    table: &[Variable<K>],
    keep: impl Fn(&Variable<K>) -> bool,
) -> Vec<VariableInfo> {
    table
        .iter()
        .filter(|v| keep(v))
        .map(|v| VariableInfo {
            name: v.name.to_string(),
            value_reference: v.value_reference,
            causality: v.causality,
            variability: v.variability,
            kind: match &v.kind {
                VariableType::Real {
                    min,
                    max,
                    min_exclusive,
                    start,
                    ..
                } => Kind::Real {
                    start: *start,
                    min: *min,
                    max: *max,
                    min_exclusive: *min_exclusive,
                },
                VariableType::Integer { min, max, start } => Kind::Integer {
                    start: *start,
                    min: *min,
                    max: *max,
                },
                VariableType::Boolean { start } => Kind::Boolean { start: *start },
                VariableType::Selector {
                    items,
                    first,
                    start,
                    ..
                } => Kind::Selector {
                    start: *start,
                    first: *first,
                    items: items.iter().map(|(n, _)| *n).collect(),
                },
                VariableType::UInt64 { .. } | VariableType::RealArray { .. } => {
                    unreachable!("{}: FMI 3.0 rows are not in an FMI 2.0 table", v.name)
                }
            },
        })
        .collect()
}

/// What the FMU declares it can do (`CoSimulation` attributes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Capabilities {
    pub can_interpolate_inputs: bool,
    pub provides_directional_derivative: bool,
    pub max_output_derivative_order: u32,
}

impl Capabilities {
    /// The capabilities of a model's [`ModelInfo`].
    pub fn of(info: &ModelInfo) -> Capabilities {
        Capabilities {
            can_interpolate_inputs: info.can_interpolate_inputs,
            provides_directional_derivative: info.provides_directional_derivative,
            max_output_derivative_order: info.max_output_derivative_order,
        }
    }
}

/// Settings written to an instance (before it enters Initialization Mode) to provoke a failure;
/// through [`Host`], so that one preparation serves the FMI 2.0 and the FMI 3.0 front.
pub type Prepare = fn(&dyn Host);

/// A way to make `fmi2DoStep` return `fmi2Discard` (a numerical failure): `prepare` the instance
/// before initialization, then one step of `step` from the start time is discarded.
#[derive(Debug, Clone, Copy)]
pub struct Discard {
    pub prepare: Prepare,
    pub step: f64,
}

/// Everything the checks need to know about one FMU.
#[derive(Debug, Clone)]
pub struct FmuUnderTest {
    /// The FMU's shared library.
    pub library: PathBuf,
    /// The GUID of its model description (FMI 3.0: the instantiation token).
    pub guid: String,
    /// Every variable, in table order.
    pub variables: Vec<VariableInfo>,
    pub capabilities: Capabilities,
    /// A communication step that works from the default initial state (s).
    pub step: f64,
    /// How to provoke `fmi2Discard`; `None` for an FMU without a numerical-failure path.
    pub discard: Option<Discard>,
    /// Settings that make `fmi2ExitInitializationMode` fail (state `error`); `None` if nothing
    /// does.
    pub init_error: Option<Prepare>,
    /// The model's rules for the fuzzer ([`crate::fuzz`]).
    pub fuzzing: crate::fuzz::Fuzzing,
    /// Inputs (and tunable parameters) the deterministic checks keep at their start values: those
    /// the model in its default configuration accepts only there (TetheredUAV's `wind_direction`
    /// and `gust_direction`, which the planar model refuses other than 0; the fuzzer's rules say
    /// what other values do).
    pub held_inputs: &'static [&'static str],
}

impl FmuUnderTest {
    /// Loads the library (its FMI 2.0 functions).
    pub fn load(&self) -> Arc<Fmu> {
        Fmu::load(&self.library).unwrap()
    }
    /// Loads the library through the front `F`.
    pub fn load_front<F: Front>(&self) -> Arc<F> {
        F::load(&self.library).unwrap()
    }
    /// A new instance (with logger) of `fmu`.
    pub fn instance<F: Front>(&self, fmu: &Arc<F>, name: &str) -> F::Instance {
        F::instantiate(fmu, name, &self.guid)
    }
    /// A new instance initialized at time 0 with the default start values.
    pub fn initialized<F: Front>(&self, fmu: &Arc<F>, name: &str) -> F::Instance {
        let inst = self.instance(fmu, name);
        assert_eq!(inst.enter_init_at(0.0, None), OK);
        assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());
        inst
    }
    /// The variable `name`.
    pub fn var(&self, name: &str) -> &VariableInfo {
        self.variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }
    /// Variables with the given causality.
    pub fn with_causality(&self, c: Causality) -> impl Iterator<Item = &VariableInfo> {
        self.variables.iter().filter(move |v| v.causality == c)
    }
    /// A value reference that is no variable.
    pub fn unknown_vr(&self) -> u32 {
        self.variables
            .iter()
            .map(|v| v.value_reference)
            .max()
            .unwrap_or(0)
            + 1000
    }
    /// The Real outputs' and the Boolean/Integer outputs' value references.
    fn outputs(&self) -> (Vec<u32>, Vec<u32>, Vec<u32>) {
        let pick = |f: fn(&VariableInfo) -> bool| -> Vec<u32> {
            self.with_causality(Causality::Output)
                .filter(|v| f(v))
                .map(|v| v.value_reference)
                .collect()
        };
        (
            pick(VariableInfo::is_real),
            pick(VariableInfo::is_integer),
            pick(VariableInfo::is_boolean),
        )
    }
    /// Every output of an instance now, as bits (Reals by `to_bits`).
    pub fn output_bits<H: Host>(&self, inst: &H) -> Vec<u64> {
        let (reals, ints, bools) = self.outputs();
        let (s, r) = inst.get_real(&reals);
        assert_eq!(s, OK, "{:?}", inst.take_log());
        let (s, i) = inst.get_integer(&ints);
        assert_eq!(s, OK, "{:?}", inst.take_log());
        let (s, b) = inst.get_boolean(&bools);
        assert_eq!(s, OK, "{:?}", inst.take_log());
        r.iter()
            .map(|x| x.to_bits())
            .chain(i.iter().chain(&b).map(|&x| x as u64))
            .collect()
    }
    /// `steps` steps of [`FmuUnderTest::step`] from the instance's last successful time: the
    /// outputs (bits) after each.
    pub fn run<H: Host>(&self, inst: &H, steps: usize) -> Vec<Vec<u64>> {
        let (status, mut t) = inst.current_time();
        assert_eq!(status, OK);
        (0..steps)
            .map(|_| {
                assert_eq!(inst.do_step(t, self.step), OK, "{:?}", inst.take_log());
                t += self.step;
                self.output_bits(inst)
            })
            .collect()
    }
    /// Sets every Real input to a legal value depending on `k` (k = 0: the start values; the
    /// model's [`Fuzzing::input_value`](crate::fuzz::Fuzzing::input_value) where it has one) and
    /// asserts it was accepted.
    pub fn set_inputs<H: Host>(&self, inst: &H, k: usize) {
        for v in self.with_causality(Causality::Input) {
            if self.held_inputs.contains(&v.name.as_str()) {
                continue;
            }
            if let (Kind::Real { min, max, .. }, Some(start)) = (&v.kind, v.start()) {
                let scale = start.abs().max(1.0) * 0.01 * k as f64;
                let up = start + scale;
                let value = (self.fuzzing.input_value)(v, k).unwrap_or(if up <= *max {
                    up
                } else {
                    (start - scale).max(*min)
                });
                assert_eq!(
                    inst.set_real(&[v.value_reference], &[value]),
                    OK,
                    "{}",
                    v.name
                );
            }
        }
    }
}

/// The checks that run on either front (`fmi_host::Front`), where FMI 2.0 and FMI 3.0 agree.
#[macro_export]
#[doc(hidden)]
macro_rules! shared_fmu_checks {
    ($fut:path, $front:ty) => {
        $crate::shared_fmu_checks!(@each $fut, $front;
            out_of_range_and_mistyped_values_are_refused_named_and_change_nothing,
            reset_returns_to_the_start_values_and_reruns_identically,
            fmu_states_before_initialization_save_restore_and_serialize,
            fmu_states_after_steps_continue_bit_for_bit_across_instances,
            corrupted_and_foreign_fmu_states_are_refused,
            an_instance_that_reported_an_error_is_freed_and_others_are_untouched,
            instances_on_several_threads_equal_their_single_threaded_runs,
        );
    };
    (@each $fut:path, $front:ty; $($check:ident),* $(,)?) => {
        $(
            #[test]
            fn $check() {
                $crate::checks::$check::<$front>(&$fut());
            }
        )*
    };
}

/// One `#[test]` per whole-FMU check, each calling `$fut()` for the FMU's descriptor.
#[macro_export]
macro_rules! whole_fmu_checks {
    ($fut:path) => {
        $crate::shared_fmu_checks!($fut, $crate::fmi_host::Fmu);
        $crate::whole_fmu_checks!(@each $fut;
            all_34_functions_are_exported_and_report_the_version,
            bad_instantiations_are_refused_and_a_good_one_works_afterwards,
            resource_locations_in_every_spelling_and_null_are_accepted,
            null_instance_and_null_arrays_return_error_without_crashing,
            log_messages_reach_the_logger_as_text_with_percent_signs,
            debug_logging_categories_switch_event_messages,
            every_function_in_every_state_follows_the_fmi2_state_table,
            illegal_call_sequences_name_function_and_state_and_change_nothing,
            set_and_get_follow_causality_and_variability_in_every_state,
            declared_capabilities_are_honoured,
        );
    };
    (@each $fut:path; $($check:ident),* $(,)?) => {
        /// The heap measurement runs alone, in a child process (nothing else may allocate).
        #[test]
        fn heap_growth_over_many_lifecycles_is_bounded() {
            let path = concat!(module_path!(), "::heap_growth_measured_alone");
            // libtest names tests by their path without the crate name.
            $crate::checks::run_alone(path.split_once("::").unwrap().1);
        }
        #[test]
        #[ignore = "run alone in a child process by heap_growth_over_many_lifecycles_is_bounded"]
        fn heap_growth_measured_alone() {
            $crate::checks::heap_growth_over_many_lifecycles_is_bounded(&$fut());
        }
        $(
            #[test]
            fn $check() {
                $crate::checks::$check(&$fut());
            }
        )*
    };
}

/// The whole-FMU checks of the FMI 3.0 front: the shared ones ([`crate::shared_fmu_checks`]) on
/// [`fmi_host::fmi3::Fmu3`], with `$fut()` describing the FMU by its FMI 3.0 token and
/// [`scalar_variables_of`] its FMI 3.0 table, and the FMI 3.0 front's own
/// (`fmi3_*` in [`crate::checks`]).
#[macro_export]
macro_rules! whole_fmu_checks_fmi3 {
    ($fut:path) => {
        $crate::shared_fmu_checks!($fut, $crate::fmi_host::fmi3::Fmu3);
        $crate::whole_fmu_checks_fmi3!(@each $fut;
            fmi3_null_instance_and_null_arrays_return_error_without_crashing,
            fmi3_illegal_call_sequences_name_function_and_state_and_change_nothing,
        );
    };
    (@each $fut:path; $($check:ident),* $(,)?) => {
        $(
            #[test]
            fn $check() {
                $crate::checks::$check(&$fut());
            }
        )*
    };
}
