//! The entry point of the 3-D cable kernel ([`Cable3::evaluate`]): the AVX2 build of
//! [`Cable3::evaluate_impl`] when the CPU has AVX2, else the portable build — the planar kernel's
//! dispatch (`lumped/forces/dispatch.rs`, docs/model.md §17.6). Both builds perform the same
//! operations in the same order (no fused multiply-add), so they agree bit for bit.

use super::cable::Cable3;
use crate::lumped::forces::{avx2_available, CableConstants};
use crate::params::Parameters;

/// Evaluates the cable (see [`Cable3::evaluate`]).
pub(super) fn evaluate(cable: &mut Cable3, c: &CableConstants, p: &Parameters) {
    #[cfg(target_arch = "x86_64")]
    if avx2() {
        // SAFETY: `avx2()` is true only when the CPU has AVX2, the one requirement of
        // `evaluate_avx2`.
        unsafe { evaluate_avx2(cable, c, p) };
        return;
    }
    cable.evaluate_impl(c, p)
}

/// Whether this CPU has AVX2, detected once.
fn avx2() -> bool {
    static AVX2: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *AVX2.get_or_init(avx2_available)
}

/// [`Cable3::evaluate_impl`] compiled for AVX2 (four nodes per instruction).
///
/// # Safety
/// The CPU must support AVX2 (checked by [`avx2_available`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn evaluate_avx2(cable: &mut Cable3, c: &CableConstants, p: &Parameters) {
    cable.evaluate_impl(c, p)
}
