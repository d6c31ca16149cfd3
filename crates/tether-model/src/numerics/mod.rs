//! Numerical building blocks that know nothing of tethers: the block-tridiagonal matrices of a chain
//! (planar, and in 3-D bordered by a body), the Dormand–Prince table, the stability limit of
//! classical RK4 and its vector updates ([`rk4_combinations`]), the transcendental functions that give the same bits on every platform
//! ([`math`]).

pub mod bordered;
pub(crate) mod dormand_prince;
pub mod math;
pub(crate) mod rk4_combinations;
pub mod tridiagonal;

pub use bordered::Bordered;
pub use tridiagonal::Tridiagonal;

/// Largest ω_max·Δt accepted at construction (classical RK4 is stable for ω Δt < 2√2 on the
/// imaginary axis).
pub const RK4_STABILITY_LIMIT: f64 = 2.8;
