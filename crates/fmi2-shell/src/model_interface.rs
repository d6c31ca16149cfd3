//! The one small interface a model implements to become an FMI 2.0 Co-Simulation FMU.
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

/// A model the generic FMI 2.0 shell can run.
///
/// Snapshots for `fmi2GetFMUstate` are owned clones of the model (`Clone`), so they hold no pointer
/// into the instance and stay valid after any restore.
pub trait FmuModel: Clone + Send + Sized + 'static {
    /// The model's dispatch key stored in each variable-table row.
    type Key: Copy + std::fmt::Debug + Send + Sync + 'static;

    /// Static facts for the model description.
    fn info() -> &'static ModelInfo;
    /// Builds the variable table, in `ModelVariables` order. The shell builds it once per instance
    /// (with the GUID, [`crate::model_description::guid_of`]) instead of caching it in a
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
    /// Reads an Integer or Enumeration variable.
    fn get_integer(&mut self, key: Self::Key) -> Result<i32, String>;
    /// Writes an Integer or Enumeration variable (range checked by the shell).
    fn set_integer(&mut self, key: Self::Key, value: i32) -> Result<(), String>;
    /// Reads a Boolean variable.
    fn get_boolean(&mut self, key: Self::Key) -> Result<bool, String>;
    /// Writes a Boolean variable.
    fn set_boolean(&mut self, key: Self::Key, value: bool) -> Result<(), String>;

    /// Sets the first time derivative of a Real input for the next step.
    fn set_input_derivative(&mut self, key: Self::Key, value: f64) -> Result<(), String>;
    /// The first time derivative of a Real output at the current communication point.
    fn output_derivative(&mut self, key: Self::Key) -> Result<f64, String>;
    /// Directional derivative Σ_j ∂unknown_i/∂known_j · seed_j for each unknown, at the current point.
    fn directional_derivative(
        &mut self,
        unknowns: &[Self::Key],
        knowns: &[Self::Key],
        seed: &[f64],
        result: &mut [f64],
    ) -> Result<(), String>;

    /// Writes the model's part of a serialized FMU state (explicit little-endian values).
    fn serialize(&self, out: &mut ByteWriter);
    /// Rebuilds a model from [`FmuModel::serialize`]'s bytes; must reject any inconsistent content.
    fn deserialize(input: &mut ByteReader<'_>) -> Result<Self, String>;
}
