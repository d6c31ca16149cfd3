//! The integration tests of the `tuav` command line, one test binary (one link) for all of them:
//! each module was a binary of its own (`tests/cli_<module>.rs`). Run one module with
//! `cargo test --release -p tuav --test cli <module>::`.

#![allow(clippy::disallowed_methods)] // checks of the command line on this machine, never inside an FMU (clippy.toml)

#[path = "../cli_common/mod.rs"]
mod cli_common;

mod amplitude_map;
mod errors;
mod set;
mod simulate;
mod sweep;
mod turbulence;
