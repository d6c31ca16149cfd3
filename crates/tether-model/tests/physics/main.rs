//! The integration tests of the physics, one test binary (one link) for all of them: each module
//! was a binary of its own (`tests/<module>.rs`). Run one module with
//! `cargo test --release -p tether-model --test physics <module>::`.
//!
//! `tests/golden_trajectories.rs` stays a binary of its own: it is the bit-for-bit gate that every
//! change runs by name (`cargo test --release -p tether-model --test golden_trajectories`), and
//! `UPDATE_GENERATED=1` on that command rewrites its golden file and nothing else.

mod accuracy_contract;
mod configuration_space;
mod galerkin_checks;
mod galerkin_rest;
mod integrator_accuracy;
mod layers;
mod lumped_vs_galerkin;
mod message_numbers;
mod parameter_ranges;
mod range_ends;
mod rotor_planar;
