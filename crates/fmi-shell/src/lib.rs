//! # fmi-shell
//!
//! The generic FMI 2.0 and FMI 3.0 Co-Simulation shell of the tethered-uav-fmu workspace:
//! everything an FMU needs except its model. Structured like the Modelica Reference-FMUs: a model
//! implements the one small interface [`FmuModel`] ([`model_interface`]); everything generic is
//! written once here, in a core both standards share and one module per standard:
//!
//! - the core: [`variables`] and [`units`] (variable-table rows), [`model_description`] (what
//!   both `modelDescription.xml` writers share: units, log categories, default experiment, the
//!   GUID/token hash), [`machine_state`] (the instance's states), [`logging`] (the master's
//!   logger), [`instance`] and [`fmu_state`] (lifecycle and FMU states of an instance),
//!   [`serialization`] (the portable state format), [`resource`] (the resource URI),
//!   [`boundary`] (the single entry helper every exported function goes through: panic boundary,
//!   null checks, state check), [`export_source`] (the exported functions' source),
//!   [`package`] (the `.fmu` archive), [`documentation`] (its HTML page) and [`header`] (feature
//!   `header`, for build scripts: the cbindgen C headers);
//! - [`words`]: each standard's names of types and functions, for the messages of the shared code;
//! - [`fmi2`]: the FMI 2.0 types, state table, variable access and `modelDescription.xml`;
//! - [`fmi3`]: the FMI 3.0 types, state table (with Configuration Mode), lifecycle, variable
//!   access and `modelDescription.xml`.
//!
//! The crate exports no C symbol itself. The `#[no_mangle]` functions are source that each FMU
//! crate's build script writes into its `OUT_DIR` for its own model type ([`export_source`], from
//! the templates in `templates/` and the tables of the FMI 3.0 functions that differ only in a
//! type or a reason) and that the crate `include!`s once, so two FMUs built from the workspace
//! never clash and share every line of the shell; cbindgen reads the same file for the header.
//!
//! There is no global mutable state: everything lives in the instance, so instances are independent
//! and can run on different threads at once (the variable table and GUID are immutable, built once).

#![deny(missing_docs)]

pub mod boundary;
pub mod documentation;
pub mod export_source;
pub mod fmi2;
pub mod fmi3;
pub mod fmu_state;
#[cfg(feature = "header")]
pub mod header;
pub mod instance;
pub mod logging;
pub mod machine_state;
pub mod model_description;
pub mod model_interface;
pub mod package;
pub mod resource;
pub mod serialization;
pub mod units;
pub mod variables;
pub mod words;

pub use model_interface::{FmuModel, ModelInfo, StepFailure};

#[cfg(test)]
mod boundary_tests;
