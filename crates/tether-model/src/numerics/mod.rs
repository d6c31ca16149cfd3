//! Numerical building blocks that know nothing of tethers: the block-tridiagonal matrix of a chain,
//! the Dormand–Prince table, the stability limit of classical RK4 and the transcendental functions
//! that give the same bits on every platform ([`math`]).

pub(crate) mod dormand_prince;
pub mod math;
pub mod tridiagonal;

pub use tridiagonal::Tridiagonal;

/// Largest ω_max·Δt accepted at construction (classical RK4 is stable for ω Δt < 2√2 on the
/// imaginary axis).
pub const RK4_STABILITY_LIMIT: f64 = 2.8;
