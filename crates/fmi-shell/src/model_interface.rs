//! The one small interface a model implements to become an FMI 2.0 and FMI 3.0 Co-Simulation FMU.
//!
//! Everything generic (state machine, argument and null checks, logging, FMU states, serialization,
//! the C entry points) is written once in [`crate::instance`] and [`crate::boundary`]; a
//! model only describes itself ([`ModelInfo`], its variable table) and implements the few operations
//! below, in the style of the Modelica Reference-FMUs' `model.c`.

use crate::serialization::{ByteReader, ByteWriter};
use crate::variables::Variable;
use std::path::PathBuf;

/// Static facts about a model that go into `modelDescription.xml`.
#[derive(Debug, Clone)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: &'static str,
    /// `modelIdentifier`: the shared library's file name without extension.
    pub model_identifier: &'static str,
    /// `description`.
    pub description: &'static str,
    /// `version` of the model.
    pub version: &'static str,
    /// Default experiment start time (s).
    pub default_start_time: f64,
    /// Default experiment stop time (s).
    pub default_stop_time: f64,
    /// Default experiment communication step (s).
    pub default_step_size: f64,
    /// Default experiment `tolerance`: the model's default relative tolerance, where it has one.
    pub default_tolerance: Option<f64>,
    /// `canInterpolateInputs` (order-1 input derivatives).
    pub can_interpolate_inputs: bool,
    /// `maxOutputDerivativeOrder`.
    pub max_output_derivative_order: u32,
    /// `providesDirectionalDerivative`.
    pub provides_directional_derivative: bool,
}

/// Why a step failed.
#[derive(Debug, Clone, PartialEq)]
pub enum StepFailure {
    /// Numerical failure: the state of the last good communication point is kept (`fmi2Discard`).
    Discard(String),
    /// The request itself was wrong (`fmi2Error`).
    Error(String),
}

/// A model the generic shell can run behind both its FMI 2.0 and its FMI 3.0 entry points.
///
/// Snapshots for `fmi2GetFMUstate` are owned clones of the model (`Clone`), so they hold no pointer
/// into the instance and stay valid after any restore.
///
/// Ten methods are required. The other seven serve Integer and Boolean variables and the optional
/// capabilities of [`ModelInfo`]; their defaults refuse with an "internal" error. The shell never
/// lets a call reach them unless the model declares what they serve: access goes only to variables
/// of the table with the right base type and causality, and the derivative functions are refused
/// before the model when `canInterpolateInputs`, `maxOutputDerivativeOrder` or
/// `providesDirectionalDerivative` does not declare them. A model overrides exactly what it declares.
pub trait FmuModel: Clone + Send + Sized + 'static {
    /// The model's dispatch key stored in each variable-table row.
    type Key: Copy + std::fmt::Debug + Send + Sync + 'static;

    /// Static facts for the model description.
    fn info() -> &'static ModelInfo;
    /// Builds the variable table, in `ModelVariables` order. The shell builds it once per instance
    /// (with the GUID, [`crate::fmi2::model_description::guid_of`]) instead of caching it in a
    /// static: a heap-allocated static of a shared library leaks every time a master unloads it.
    fn variables() -> Vec<Variable<Self::Key>>;

    /// A fresh instance with every variable at its start value. `resources` is the parsed
    /// `fmuResourceLocation` (or `None`).
    fn instantiate(resources: Option<PathBuf>) -> Result<Self, String>;
    /// Called at `fmi2EnterInitializationMode` with the experiment's start time.
    fn enter_initialization(&mut self, start_time: f64);
    /// Computes the initial state (`fmi2ExitInitializationMode`).
    fn exit_initialization(&mut self) -> Result<(), String>;
    /// Advances from the current communication point to `t_end`, landing on it exactly.
    fn do_step(&mut self, t_end: f64) -> Result<(), StepFailure>;

    /// Reads a Real variable. May compute the initial state on demand in initialization mode.
    fn get_real(&mut self, key: Self::Key) -> Result<f64, String>;
    /// Writes a Real variable. The shell has checked causality, state and range already.
    fn set_real(&mut self, key: Self::Key, value: f64) -> Result<(), String>;
    /// The warning of the getters just called, taken (cleared): a value the model could only
    /// give provisionally, e.g. an output in initialization mode before the inputs that make the
    /// configuration valid are set (docs/model.md §9.12). The shell returns fmi2Warning with it
    /// after writing every value. None by default.
    fn take_warning(&mut self) -> Option<String> {
        None
    }
    /// What the model found during the initialization or the step just completed that the
    /// master should see although the call succeeded (e.g. a rotor that stalls), taken
    /// (cleared): the shell logs each message under `logStatusWarning` with status fmi2Warning
    /// and still returns fmi2OK. None by default.
    fn take_reports(&mut self) -> Vec<String> {
        Vec::new()
    }

    /// Reads an Integer variable (selectors included) (only called for such rows of the table).
    fn get_integer(&mut self, key: Self::Key) -> Result<i32, String> {
        Err(unreachable_call("get_integer", key))
    }
    /// Writes an Integer variable (selectors included) (range checked by the shell; only called for
    /// settable such rows).
    fn set_integer(&mut self, key: Self::Key, _value: i32) -> Result<(), String> {
        Err(unreachable_call("set_integer", key))
    }
    /// Reads a Boolean variable (only called for Boolean rows).
    fn get_boolean(&mut self, key: Self::Key) -> Result<bool, String> {
        Err(unreachable_call("get_boolean", key))
    }
    /// Writes a Boolean variable (only called for settable Boolean rows).
    fn set_boolean(&mut self, key: Self::Key, _value: bool) -> Result<(), String> {
        Err(unreachable_call("set_boolean", key))
    }

    /// Sets the first time derivative of a Real input for the next step (only called when
    /// [`ModelInfo::can_interpolate_inputs`]).
    fn set_input_derivative(&mut self, key: Self::Key, _value: f64) -> Result<(), String> {
        Err(unreachable_call("set_input_derivative", key))
    }
    /// The first time derivative of a Real output at the current communication point (only called
    /// when [`ModelInfo::max_output_derivative_order`] is at least 1).
    fn output_derivative(&mut self, key: Self::Key) -> Result<f64, String> {
        Err(unreachable_call("output_derivative", key))
    }
    /// Directional derivative Σ_j ∂unknown_i/∂known_j · seed_j for each unknown, at the current point
    /// (only called when [`ModelInfo::provides_directional_derivative`]).
    fn directional_derivative(
        &mut self,
        unknowns: &[Self::Key],
        _knowns: &[Self::Key],
        _seed: &[f64],
        _result: &mut [f64],
    ) -> Result<(), String> {
        Err(unreachable_call("directional_derivative", unknowns))
    }

    /// The FMI 3.0 variable table: [`FmuModel::variables`] followed by the rows FMI 2.0 cannot
    /// declare (UInt64 structural parameters, arrays), which must come last so that the value
    /// references and order of the shared rows are the same in both descriptions.
    fn fmi3_variables() -> Vec<Variable<Self::Key>> {
        Self::variables()
    }
    /// Reads a UInt64 structural parameter (FMI 3.0 only; only called for such rows).
    fn get_uint64(&mut self, key: Self::Key) -> Result<u64, String> {
        Err(unreachable_call("get_uint64", key))
    }
    /// Writes a UInt64 structural parameter (range checked by the shell; only before
    /// initialization).
    fn set_uint64(&mut self, key: Self::Key, _value: u64) -> Result<(), String> {
        Err(unreachable_call("set_uint64", key))
    }
    /// Reads a Float64 array output (FMI 3.0 only), as many values as its dimension says.
    fn get_real_array(&mut self, key: Self::Key) -> Result<Vec<f64>, String> {
        Err(unreachable_call("get_real_array", key))
    }

    /// Writes the model's part of a serialized FMU state (explicit little-endian values).
    fn serialize(&self, out: &mut ByteWriter);
    /// Rebuilds a model from [`FmuModel::serialize`]'s bytes; must reject any inconsistent content.
    fn deserialize(input: &mut ByteReader<'_>) -> Result<Self, String>;
    /// Refuses an FMU state `restored` that would change a structural parameter of this instance
    /// (one fixed once initialization is over, such as an array's dimension) when the instance is
    /// past initialization: the master's arrays are sized by it. The message names the parameter,
    /// both values and the fix. Nothing is refused by default.
    fn check_structural(&self, _restored: &Self) -> Result<(), String> {
        Ok(())
    }
}

/// The message of a default method: reaching it means the shell let through a call the model
/// does not serve, a bug of the shell or of the model's declarations, reported instead of panicking.
/// It names the model's method, not an API function: the same default serves both standards.
fn unreachable_call(method: &str, key: impl std::fmt::Debug) -> String {
    format!("internal: the shell called FmuModel::{method} for {key:?}, which the model does not implement")
}
