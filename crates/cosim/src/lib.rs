//! # cosim
//!
//! A small co-simulation master for FMI 2.0 and FMI 3.0 Co-Simulation FMUs, on the loader of
//! `fmi-host`:
//!
//! - [`participant`]: an `.fmu` unpacked and its binary loaded ([`Participant`]), the variables a
//!   user sets by `name=value` ([`Setting`]);
//! - [`model_description`]: what the master reads from a `modelDescription.xml`;
//! - [`instance`]: one instance of either standard behind the same calls;
//! - [`system`]: participants and the [`Connection`]s from outputs to inputs, exchanged
//!   Jacobi-wise;
//! - [`closed_loop`]: the tethered UAV with its controller (or alone), stepped at a fixed
//!   communication step, with the results and their summary; the example `closed_loop` is a
//!   command line over it;
//! - [`ssp`]: the system as an SSP 1.0 package: its data model, the writer, the reader and the
//!   runner of an `.ssp`, and the systems the build writes.
//! - [`flight_hold`]: the rigid-body tethered UAV held at its static position by the
//!   `FlightController` through the gust (issue 27).
//!
//! Nothing here depends on the conformance tests (`fmi-conformance`) or on proptest.

#![allow(clippy::disallowed_methods)] // the co-simulation master's analyses never run inside an FMU (clippy.toml)

pub mod closed_loop;
pub mod flight_hold;
pub mod instance;
pub mod model_description;
pub mod participant;
pub mod ssp;
pub mod system;

pub use model_description::{Kind, ModelDescription};
pub use participant::{Participant, Setting};
pub use system::{Connection, Port, System};
