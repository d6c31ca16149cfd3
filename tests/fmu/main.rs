//! The integration tests of the TetheredUAV FMU, one test binary (one link) for all of them: each
//! module was a binary of its own (`tests/fmu_<module>.rs`, `tests/fmu/closed_loop.rs`). Run one module
//! with `cargo test --release --test fmu <module>::`, e.g. `simulation::`.
//!
//! `tests/fmu_valgrind.rs` stays a binary of its own: `scripts/valgrind-check.sh` runs that binary
//! under valgrind memcheck, whose start-up and leak report cover the whole executable, so it must
//! hold only the memcheck workloads.

#[path = "../common/mod.rs"]
mod common;

mod c_caller;
mod checks;
mod closed_loop;
mod derivatives;
mod engine_call_orders;
mod flight_hold;
mod fmi3;
mod fmi3_messages;
mod generated_files;
mod hardening;
mod load;
mod motor_lag;
mod package;
mod readme;
mod rotor_events;
mod simulation;
mod standard_headers;
mod standard_headers_fmi3;
mod stated_bounds;
mod validity;
