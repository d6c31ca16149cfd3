//! Checks C4, C6–C10 and C19 of docs/model.md (Appendix A; §4–5) and the Table 1 numbers of the
//! modes and frequencies (§4.2, §5.6): the modes here, the operators in [`operators`], the state
//! at rest and the refusals in [`rest`].

use super::*;
use crate::loads::{cable_drag_per_length, total_wind, uav_loads};
use crate::numerics::math;
use crate::params::{CableDragLaw, Preset};

fn base() -> (Parameters, OperatingPoint) {
    let (mut p, op) = Preset::PaperBase.build();
    p.allow_unphysical_statics = true;
    (p, op)
}

fn tunnel() -> (Parameters, OperatingPoint) {
    Preset::PaperTunnel.build()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// A deterministic pseudo-random sequence in [−1, 1).
fn noise(seed: u64, len: usize) -> Vec<f64> {
    let mut s = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (0..len)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        })
        .collect()
}

/// A state with tangential amplitudes `at`, normal `an` and velocities `v`.
fn state(n: usize, seed: u64, at: f64, an: f64, v: f64) -> Vec<f64> {
    let r = noise(seed, 4 * n);
    (0..4 * n)
        .map(|i| {
            let scale = match i / n {
                0 => at,
                1 => an,
                _ => v,
            };
            scale * r[i]
        })
        .collect()
}

#[test]
fn table_1_betas() {
    let (p, _) = base();
    let mu = p.cable_linear_density * p.cable_length / p.uav_mass;
    assert!((mu - 0.431034).abs() < 1e-6);
    let b = beta_roots(mu, 3);
    assert!((b[0] - 0.612910).abs() < 5e-7, "{}", b[0]);
    assert!((b[1] - 3.272551).abs() < 5e-7, "{}", b[1]);
    assert!((b[2] - 6.350951).abs() < 5e-7, "{}", b[2]);
    let (t, _) = tunnel();
    let mu_t = t.cable_linear_density * t.cable_length / t.uav_mass;
    let bt = beta_roots(mu_t, 2);
    assert!((mu_t - 0.226057).abs() < 1e-6);
    assert!(
        (bt[0] - 0.458265).abs() < 5e-7 && (bt[1] - 3.211859).abs() < 5e-7,
        "{bt:?}"
    );
}

#[test]
fn c6_beta_equation() {
    let pi = std::f64::consts::PI;
    let mut mu = 1e-3;
    while mu <= 431.0 {
        for k in 1..=6 {
            let b = beta_root(mu, k);
            let lo = (k - 1) as f64 * pi;
            assert!(b > lo && b < lo + pi / 2.0, "μ = {mu}, k = {k}: {b}");
            let r = b * math::sin(b) - mu * math::cos(b);
            assert!(
                r.abs() < 1e-9 * mu.max(1.0),
                "μ = {mu}, k = {k}: residual {r}"
            );
            assert!(rel(b * math::tan(b), mu) < 1e-9, "μ = {mu}, k = {k}");
        }
        mu *= 1.7;
    }
    // limits: β1 → √μ for a heavy UAV, β_k → (2k − 1)π/2 for a heavy cable
    let small = 1e-6;
    assert!(rel(beta_root(small, 1), small.sqrt()) < 1e-6);
    for k in 1..=4 {
        let b = beta_root(1e9, k);
        assert!((b - (2 * k - 1) as f64 * pi / 2.0).abs() < 1e-6, "{k}: {b}");
    }
}

#[test]
fn table_1_structural_frequencies() {
    let (mut p, op) = base();
    p.galerkin_modes = 2;
    let f = GalerkinSystem::new(&p, &op)
        .unwrap()
        .structural_frequencies();
    for (got, want) in f.iter().zip([0.0415, 0.417, 2.140, 3.135]) {
        assert!(rel(*got, want) < 0.01, "N = 2: {got} vs {want}");
    }
    p.galerkin_modes = 16;
    let f = GalerkinSystem::new(&p, &op)
        .unwrap()
        .structural_frequencies();
    for (got, want) in f
        .iter()
        .zip([0.0165, 0.0263, 0.1211, 0.2012, 0.2783, 0.352])
    {
        assert!(rel(*got, want) < 0.01, "N = 16: {got} vs {want}");
    }
}

#[test]
fn c7_straight_cable_limit() {
    for (mut p, mut op) in [base(), tunnel()] {
        p.gravity = 0.0;
        p.galerkin_modes = 4;
        op.wind_speed = 0.0;
        let g = GalerkinSystem::new(&p, &op).unwrap();
        let sol = g.static_solution();
        let tension = sol.summary().top_tension;
        assert!(rel(tension, sol.lift()) < 1e-14);
        assert!(rel(sol.summary().bottom_tension, tension) < 1e-12);
        let (rho, l, ea) = (p.cable_linear_density, p.cable_length, p.axial_stiffness());
        let at = ((tension + ea) / rho).sqrt();
        let an = (tension / rho).sqrt();
        let two_pi = 2.0 * std::f64::consts::PI;
        let mut expect: Vec<f64> = g
            .modes()
            .beta
            .iter()
            .flat_map(|b| [b * at / l / two_pi, b * an / l / two_pi])
            .collect();
        expect.sort_by(|a, b| a.total_cmp(b));
        let got = g.structural_frequencies();
        for (a, b) in got.iter().zip(&expect) {
            assert!(rel(*a, *b) < 1e-9, "{a} vs {b}");
        }
    }
}

mod operators;
mod rest;
