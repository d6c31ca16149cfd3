//! The FMI 2.0 Co-Simulation shell over [`crate::model`].
//!
//! Structured like the Modelica Reference-FMUs: a model implements the one small interface
//! [`FmuModel`] ([`model_interface`]); everything generic is written once:
//!
//! - [`types`]: the C types of the FMI 2.0 headers;
//! - [`variables`], [`units`], [`model_description`]: variable-table rows and the generated
//!   `modelDescription.xml` with its GUID;
//! - [`state_machine`]: which call is legal in which state;
//! - [`logging`]: the master's logger callback;
//! - [`instance`], [`access`], [`fmu_state`]: the lifecycle, variable access and FMU states of an
//!   instance; [`serialization`] the portable state format; [`resource`] the resource URI;
//! - [`boundary`]: the single entry helper (panic boundary, null checks, state check) that every
//!   function of [`exports`] goes through;
//! - [`tethered_uav`]: the tethered UAV's variable table and its [`FmuModel`] implementation.
//!
//! There is no global mutable state: everything lives in the instance, so instances are independent
//! and can run on different threads at once (the variable table and GUID are immutable, built once).

pub mod access;
pub mod boundary;
pub mod exports;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod model_description;
pub mod model_interface;
pub mod resource;
pub mod serialization;
pub mod state_machine;
pub mod tethered_uav;
pub mod types;
pub mod units;
pub mod variables;

pub use model_interface::{FmuModel, ModelInfo, StepFailure};
pub use tethered_uav::{variable_table, variables_markdown, TetheredUav};

/// The `modelDescription.xml` of the tethered-UAV FMU.
pub fn tethered_uav_model_description() -> String {
    model_description::model_description::<TetheredUav>()
}

#[cfg(test)]
mod boundary_tests;
