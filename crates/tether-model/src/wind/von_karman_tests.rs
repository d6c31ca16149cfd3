//! Checks of the von Kármán spectrum (docs/model.md §14.6, C77–C79).

use super::rational::{
    approximation_spectrum, von_karman_exact, DiscreteRational, RationalShape, VON_KARMAN_U,
    VON_KARMAN_W,
};
use super::tests::welch;
use super::turbulence::{Turbulence, TurbulenceSpec};
use super::*;
use crate::numerics::math;
use crate::params::TurbulenceSpectrum;
use std::f64::consts::PI;

const SQRT_3: f64 = 1.732_050_807_568_877_2;

/// The approximation's stated error (docs/model.md §14.6): the unit-variance spectrum over the
/// exact one for ω L/V ≤ 10, longitudinal and vertical (L = L_w for the vertical).
const U_BAND: (f64, f64) = (0.998, 1.061);
const W_BAND: (f64, f64) = (0.992, 1.055);

/// C77: the generic exact discretisation reproduces Dryden's (the first-order filter's Φ and G, the
/// second-order filter's lag-one autocorrelation (1 − r/2) e^{−r}), every filter has unit output
/// variance, and MIL-HDBK-1797's approximations stay within the stated band of the exact von
/// Kármán spectra up to ω L/V = 10 and fall below it above (the band is not wider than stated).
#[test]
fn von_karman_approximation_has_the_stated_error() {
    let (tau, dt) = (7.5, 0.05);
    let first = DiscreteRational::new(
        &RationalShape {
            numerator: &[1.0],
            denominator: &[1.0, 1.0],
        },
        tau,
        dt,
    );
    let a = math::exp(-dt / tau);
    assert!((first.phi[0][0] - a).abs() < 1e-15);
    // the canonical state has variance 1/2; the output C x has unit variance
    assert!((first.g[0][0] * first.c[0] - (1.0 - a * a).sqrt()).abs() < 1e-12);
    let second = DiscreteRational::new(
        &RationalShape {
            numerator: &[1.0, SQRT_3],
            denominator: &[1.0, 2.0, 1.0],
        },
        tau,
        dt,
    );
    // C Φ P Cᵀ: the autocovariance at lag Δ
    let mut lag = 0.0;
    for i in 0..2 {
        for j in 0..2 {
            let phi_p: f64 = (0..2).map(|k| second.phi[i][k] * second.p[k][j]).sum();
            lag += second.c[i] * phi_p * second.c[j];
        }
    }
    let r = dt / tau;
    assert!(
        (lag - (1.0 - 0.5 * r) * math::exp(-r)).abs() < 1e-12,
        "{lag} vs {}",
        (1.0 - 0.5 * r) * math::exp(-r)
    );
    for (shape, band, vertical) in [(VON_KARMAN_U, U_BAND, false), (VON_KARMAN_W, W_BAND, true)] {
        let f = DiscreteRational::new(&shape, tau, dt);
        assert!((f.output_variance() - 1.0).abs() < 1e-12);
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for k in 0..=400 {
            let x = math::powf(10f64, -3.0 + 4.0 * k as f64 / 400.0);
            let ratio = approximation_spectrum(&shape, x) / von_karman_exact(vertical, x);
            lo = lo.min(ratio);
            hi = hi.max(ratio);
        }
        eprintln!(
            "C77: vertical {vertical}: approximation / exact for x <= 10: {lo:.4} .. {hi:.4}"
        );
        assert!(lo >= band.0 && hi <= band.1, "{lo} .. {hi} vs {band:?}");
        assert!(hi > band.1 - 0.01, "the stated band is tight");
        let at_30 = approximation_spectrum(&shape, 30.0) / von_karman_exact(vertical, 30.0);
        assert!(
            at_30 < 0.95,
            "above x = 10 the approximation falls off: {at_30}"
        );
    }
}

/// C78: 5 seeds × 1 200 s of von Kármán turbulence at V̄ = 10 m/s, I = 0.15, L_u = 150 m, read
/// off the grid at z_ref: σ_u and σ_w within ±12 % of I V̄ and 0.5 I V̄ (the bands of C62).
#[test]
fn von_karman_turbulence_has_the_requested_intensity() {
    let (v, intensity) = (10.0, 0.15);
    let (mut sum, mut sum_sq, mut count) = ([0.0; 2], [0.0; 2], 0.0);
    for seed in 1..=5 {
        let p = Parameters {
            turbulence_intensity: intensity,
            turbulence_seed: seed,
            turbulence_spectrum: TurbulenceSpectrum::VonKarman,
            gust_amplitude: 0.0,
            ..Parameters::default()
        };
        let mut field = WindField::new(&p, v);
        let u = Inputs {
            wind_speed: v,
            ..Default::default()
        };
        for k in 0..(1200.0 / 0.0173) as usize {
            let w = field.at(&p, &u, k as f64 * 0.0173, p.wind_reference_height);
            for c in 0..2 {
                sum[c] += w[c];
                sum_sq[c] += w[c] * w[c];
            }
            count += 1.0;
        }
    }
    let mean = [sum[0] / count, sum[1] / count];
    let sigma = [0, 1].map(|c| (sum_sq[c] / count - mean[c] * mean[c]).sqrt());
    let target = intensity * v;
    eprintln!(
        "C78: sigma_u/(I V) = {:.4}, sigma_w/(0.5 I V) = {:.4}, mean u = {:.4} m/s, mean w = {:.4} m/s",
        sigma[0] / target,
        sigma[1] / (0.5 * target),
        mean[0],
        mean[1]
    );
    assert!((sigma[0] / target - 1.0).abs() < 0.12, "σ_u {}", sigma[0]);
    assert!(
        (sigma[1] / (0.5 * target) - 1.0).abs() < 0.12,
        "σ_w {}",
        sigma[1]
    );
    assert!((mean[0] - v).abs() < 0.25 * target, "mean u {}", mean[0]);
    assert!(mean[1].abs() < 0.25 * target, "mean w {}", mean[1]);
}

/// C79: the point spectra of von Kármán samples (8 seeds × 1 024 s, Welch as C64) in octave bands
/// up to ω L/V = 10 against the **exact** von Kármán spectra, within the approximation's stated
/// band widened by the estimator's ±15 %; for the longitudinal component Dryden's exact spectrum
/// lies outside that band in some band (the check tells the two apart). The same seed gives the
/// same bits twice.
#[test]
fn von_karman_spectra_match_the_exact_spectra() {
    let spec = TurbulenceSpec {
        seed: 0,
        sigma_u: 1.0,
        sigma_w: 1.0,
        sigma_v: 1.0,
        lateral: true,
        length_scale: 20.0,
        convection_speed: 10.0,
        sample_period: 0.1,
        top_height: 40.0,
        spectrum: TurbulenceSpectrum::VonKarman,
    };
    let (segment, n) = (256, 256 * 40);
    let mut acc = vec![[0.0; 4]; segment / 2];
    for seed in 0..8 {
        let mut turb = Turbulence::new(&TurbulenceSpec { seed, ..spec });
        let u: Vec<f64> = (0..n).map(|k| turb.sample(k, 2)[0]).collect();
        let w: Vec<f64> = (0..n).map(|k| turb.sample(k, 2)[1]).collect();
        if seed == 0 {
            let mut again = Turbulence::new(&TurbulenceSpec { seed, ..spec });
            assert_eq!(again.sample(5000, 2), turb.sample(5000, 2));
        }
        for (o, e) in acc
            .iter_mut()
            .zip(welch(&u, &w, segment, spec.sample_period))
        {
            for c in 0..2 {
                o[c] += e[c] / 8.0;
            }
        }
    }
    let df = 1.0 / (segment as f64 * spec.sample_period);
    let tau_u = spec.length_scale / spec.convection_speed;
    // per Hz: Φ(f) = 2π τ Φ_x(2π f τ)
    let checks = [
        (0, tau_u, U_BAND, vec![(2, 4), (4, 8), (8, 16), (16, 21)]),
        (
            1,
            0.5 * tau_u,
            W_BAND,
            vec![(2, 4), (4, 8), (8, 16), (16, 32), (32, 41)],
        ),
    ];
    for (component, tau, band, bins) in checks {
        let vertical = component == 1;
        let mut dryden_outside = false;
        for (lo, hi) in bins {
            let (mut est, mut exact, mut dryden) = (0.0, 0.0, 0.0);
            for (b, o) in acc.iter().enumerate().take(hi).skip(lo) {
                let f = b as f64 * df;
                let target = |s| {
                    target_spectrum(
                        s,
                        vertical,
                        1.0,
                        spec.length_scale,
                        spec.convection_speed,
                        f,
                    )
                };
                est += o[component];
                exact += target(TurbulenceSpectrum::VonKarman);
                dryden += target(TurbulenceSpectrum::Dryden);
                // the target is the exact von Kármán spectrum in physical units
                let direct = 2.0 * PI * tau * von_karman_exact(vertical, 2.0 * PI * f * tau);
                assert!((target(TurbulenceSpectrum::VonKarman) - direct).abs() <= 1e-12 * direct);
            }
            let ratio = est / exact;
            eprintln!("C79: component {component}, bins {lo}..{hi}: PSD / exact von Kármán = {ratio:.4} (Dryden / von Kármán {:.3})", dryden / exact);
            assert!(
                ratio > band.0 - 0.15 && ratio < band.1 + 0.15,
                "component {component}, bins {lo}..{hi}: {ratio}"
            );
            let d = dryden / exact;
            dryden_outside |= d < band.0 - 0.15 || d > band.1 + 0.15;
        }
        // The vertical spectra of Dryden and von Kármán differ by less than 19 % below
        // ω L_w/V = 10, inside the estimator's band: C77 checks that filter deterministically.
        assert!(
            vertical || dryden_outside,
            "component {component}: the bands cannot tell Dryden from von Kármán"
        );
    }
}
