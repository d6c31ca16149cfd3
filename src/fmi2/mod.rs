//! The FMI 2.0 Co-Simulation FMU of the tethered UAV: [`crate::model`] behind the generic shell of
//! the workspace crate `fmi2-shell`.
//!
//! - [`tethered_uav`]: the tethered UAV's variable table and its [`FmuModel`] implementation;
//! - [`exports`]: the 34 C entry points, the shell's one template instantiated for [`TetheredUav`].
//!
//! The shell's modules are re-exported here under their names (`fmi2::instance`, `fmi2::types`, …)
//! so the tests and tools of this crate reach them in one place.

pub use fmi2_shell::{
    access, boundary, documentation, fmu_state, instance, logging, model_description,
    model_interface, resource, serialization, state_machine, types, units, variables,
};
pub use fmi2_shell::{FmuModel, ModelInfo, StepFailure};

pub mod tethered_uav;

/// The model the exported C functions serve.
pub(crate) type Model = TetheredUav;

#[path = "../../crates/fmi2-shell/exports/mod.rs"]
pub mod exports;

pub use tethered_uav::{variable_table, variables_markdown, TetheredUav};

/// The `modelDescription.xml` of the tethered-UAV FMU.
pub fn tethered_uav_model_description() -> String {
    model_description::model_description::<TetheredUav>()
}
