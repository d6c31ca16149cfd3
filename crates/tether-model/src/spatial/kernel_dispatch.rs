//! The entry point of the 3-D cable kernel ([`Cable3::evaluate`]): [`Cable3::evaluate_impl`]
//! compiled portable and for AVX2, the build chosen for this CPU at run time by `multiversion`'s
//! dispatch (which checks the CPU itself) — the planar kernel's dispatch
//! (`lumped/forces/dispatch.rs`, docs/model.md §17.6). Both builds perform the same operations in
//! the same order (no fused multiply-add), so they agree bit for bit.

use super::cable::Cable3;
use crate::lumped::forces::CableConstants;
use crate::params::Parameters;
use multiversion::multiversion;

/// Evaluates the cable (see [`Cable3::evaluate`]).
#[multiversion(targets("x86_64+avx2"))]
pub(super) fn evaluate(cable: &mut Cable3, c: &CableConstants, p: &Parameters) {
    cable.evaluate_impl(c, p)
}

/// Loads the free nodes (see [`Cable3::load_free_nodes`]).
#[multiversion(targets("x86_64+avx2"))]
pub(super) fn load_free_nodes(cable: &mut Cable3, positions: &[f64], velocities: &[f64]) {
    cable.load_free_nodes_impl(positions, velocities)
}

/// The free nodes' accelerations (see [`Cable3::free_accelerations`]).
#[multiversion(targets("x86_64+avx2"))]
pub(super) fn free_accelerations(cable: &Cable3, inverse_mass: f64, out: &mut [f64]) {
    cable.free_accelerations_impl(inverse_mass, out)
}
