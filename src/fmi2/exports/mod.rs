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

mod access;
mod co_simulation;
mod fmu_state;
mod lifecycle;

pub use access::*;
pub use co_simulation::*;
pub use fmu_state::*;
pub use lifecycle::*;

use super::instance::{CallError, CallResult};
use super::tethered_uav::TetheredUav;
use super::types::fmi2Status;
use super::types::{fmi2StatusKind, StatusKind};

/// The model these entry points serve.
pub(crate) type Model = TetheredUav;

pub(crate) fn status_kind(kind: fmi2StatusKind) -> Result<StatusKind, CallError> {
    StatusKind::from_raw(kind)
        .ok_or_else(|| CallError::error(format!("status kind {kind} is not defined by FMI 2.0")))
}

pub(crate) fn ok() -> CallResult {
    Ok(fmi2Status::fmi2OK)
}
