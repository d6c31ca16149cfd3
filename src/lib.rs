//! # tethered-uav-fmu
//!
//! The `TetheredUAV` FMI 2.0 Co-Simulation FMU: the physics of the `tether-model` crate (the
//! tethered quadrotor of *Vibration Response Analysis of a Tethered Unmanned Aerial Vehicle System
//! under Transient Wind Field*, 2024) behind the generic shell of the `fmi2-shell` crate.
//!
//! - [`variables`]: the variable table, the single source of every FMU variable;
//! - [`TetheredUav`]: the [`fmi2_shell::FmuModel`] implementation over
//!   [`tether_model::TetherSimulation`];
//! - [`documentation_html`]: `documentation/index.html` inside the `.fmu`;
//! - [`exports`]: the 34 C entry points, the shell's one template instantiated for [`TetheredUav`].

#![deny(missing_docs)]

mod documentation;
mod tethered_uav;
pub mod variables;

pub use documentation::documentation_html;
pub use tethered_uav::{guid, TetheredUav, INFO, MAX_SOLVER_STEPS_PER_CALL};
pub use variables::{variable_table, variables_markdown};

/// The model the exported C functions serve.
pub(crate) type Model = TetheredUav;

#[path = "../crates/fmi2-shell/exports/mod.rs"]
pub mod exports;

#[path = "../crates/fmi2-shell/exports3/mod.rs"]
pub mod exports3;

/// The `modelDescription.xml` of the tethered-UAV FMU.
pub fn tethered_uav_model_description() -> String {
    fmi2_shell::model_description::model_description::<TetheredUav>()
}
