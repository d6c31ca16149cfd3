//! The turbulence generator's own checks: random access against sequential generation, and the
//! filters' variance and correlation.

use super::*;
use crate::numerics::math;

fn spec() -> TurbulenceSpec {
    TurbulenceSpec {
        seed: 11,
        sigma_u: 1.0,
        sigma_w: 0.5,
        sigma_v: 0.0,
        lateral: false,
        length_scale: 50.0,
        convection_speed: 10.0,
        sample_period: 0.1,
        top_height: 200.0,
        spectrum: TurbulenceSpectrum::Dryden,
    }
}

/// Random access gives the bits of sequential generation: a fresh generator asked for a late
/// time first, or after jumping back past its cache, returns the same numbers.
#[test]
fn random_access_reproduces_sequential_generation() {
    let mut sequential = Turbulence::new(&spec());
    let times: Vec<f64> = (0..4000).map(|i| i as f64 * 0.037).collect();
    let values: Vec<[f64; 2]> = times.iter().map(|&t| sequential.at(t, 73.0)).collect();
    let mut jumping = Turbulence::new(&spec());
    for (i, &t) in times.iter().enumerate().rev().step_by(97) {
        assert_eq!(jumping.at(t, 73.0), values[i], "t = {t}");
    }
    // and again after the cache moved far ahead
    jumping.at(1000.0, 10.0);
    assert_eq!(jumping.at(times[5], 73.0), values[5]);
}

/// The exact discretisation: the lag-one correlation of the longitudinal samples is e^{−Δ V/L}
/// and the variance σ² (one long record, within the sampling error of a correlated series).
#[test]
fn samples_have_the_filters_variance_and_correlation() {
    let mut s = spec();
    s.length_scale = 5.0; // τ = 0.5 s: many correlation times in a short record
    let mut turb = Turbulence::new(&s);
    let n = 200_000;
    let u: Vec<f64> = (0..n).map(|k| turb.sample(k, 3)[0]).collect();
    let w: Vec<f64> = (0..n).map(|k| turb.sample(k, 3)[1]).collect();
    let var = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64;
    assert!((var(&u) - 1.0).abs() < 0.03, "var u {}", var(&u));
    assert!((var(&w) - 0.25).abs() < 0.0075, "var w {}", var(&w));
    let lag: f64 = u.windows(2).map(|p| p[0] * p[1]).sum::<f64>() / (n - 1) as f64;
    let expected = math::exp(-0.1f64 * 10.0 / 5.0);
    assert!(
        (lag / var(&u) - expected).abs() < 0.01,
        "{lag} vs {expected}"
    );
}
