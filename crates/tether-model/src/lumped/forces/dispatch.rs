//! The entry points of the force kernel: each runs the build of [`super::kernels`] chosen for this
//! CPU at run time (AVX2 where the CPU has it, by `multiversion`'s dispatch, which checks the CPU
//! itself, so no choice made here can run an instruction the CPU lacks) unless the scratch asks for
//! the portable build (the tests that compare the two).

use super::kernels::{node_forces_impl, state_derivative_impl};
use super::{CableConstants, ForceScratch};
use crate::params::Parameters;
use multiversion::multiversion;

/// Whether this CPU runs the AVX2 build of [`node_forces`] (the tests compare it with the
/// portable build only where it exists).
pub(crate) fn avx2_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Computes the segment states and the net force on every free node 1..=N from the node positions
/// and velocities loaded into `s` (see [`ForceScratch::load_state`]).
///
/// The wind at every node is the scratch's (set before the call), `uav_force` the lift + drag +
/// weight of the UAV (eqs 14–16,
/// from [`crate::loads::uav_loads`]). [`ForceScratch::node_force`] then gives the force on
/// node i.
/// Allocates nothing. The AVX2 build performs the same operations in the same order as the
/// portable one (no fused multiply-add), so the two agree bit for bit.
pub(crate) fn node_forces(
    c: &CableConstants,
    p: &Parameters,
    uav_force: [f64; 2],
    s: &mut ForceScratch,
) {
    if s.avx2 {
        node_forces_dispatched(c, p, uav_force, s)
    } else {
        node_forces_impl(c, p, uav_force, s)
    }
}

/// The state derivative of the cable for the state vector `state` (the model's layout, see
/// [`ForceScratch::load_state`]) into `dx` (same layout: the velocities, then the accelerations
/// force / mass of nodes 1..=N), through [`node_forces`]; `s` keeps the node and segment data.
/// Loading, force assembly and the division by the masses all run in the dispatched build.
pub(crate) fn state_derivative(
    c: &CableConstants,
    p: &Parameters,
    uav_force: [f64; 2],
    state: &[f64],
    dx: &mut [f64],
    s: &mut ForceScratch,
) {
    if s.avx2 {
        state_derivative_dispatched(c, p, uav_force, state, dx, s)
    } else {
        state_derivative_impl(c, p, uav_force, state, dx, s)
    }
}

/// [`state_derivative_impl`] compiled portable and for AVX2, the build chosen for this CPU.
#[multiversion(targets("x86_64+avx2"))]
fn state_derivative_dispatched(
    c: &CableConstants,
    p: &Parameters,
    uav_force: [f64; 2],
    state: &[f64],
    dx: &mut [f64],
    s: &mut ForceScratch,
) {
    state_derivative_impl(c, p, uav_force, state, dx, s)
}

/// [`node_forces_impl`] compiled portable and for AVX2 (four nodes per instruction), the build
/// chosen for this CPU.
#[multiversion(targets("x86_64+avx2"))]
fn node_forces_dispatched(
    c: &CableConstants,
    p: &Parameters,
    uav_force: [f64; 2],
    s: &mut ForceScratch,
) {
    node_forces_impl(c, p, uav_force, s)
}
