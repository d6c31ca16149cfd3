//! Checks of docs/model.md §14 (C60–C66).

use super::turbulence::Turbulence;
use super::*;
use crate::numerics::math;
use crate::{build_simulation, InputSignal, OperatingPoint, Preset, TetherKind, TetherSystem};

fn at_rest(op: &OperatingPoint) -> Inputs {
    Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    }
}

/// C60: the profile is the power law (or the log law), 1 at the reference height, 0 at and below
/// the ground (power) or the roughness length (log), and exactly 1 everywhere with α = 0.
#[test]
fn profiles_follow_their_laws() {
    let mut p = Parameters {
        wind_shear_exponent: 0.2,
        wind_reference_height: 10.0,
        ..Parameters::default()
    };
    let power = ShearProfile::of(&p);
    assert_eq!(power.factor(10.0), 1.0);
    assert!((power.factor(200.0) - math::powf(20f64, 0.2)).abs() < 1e-15);
    assert_eq!(power.factor(0.0), 0.0);
    assert_eq!(power.factor(-3.0), 0.0);
    p.wind_profile = WindProfile::Log;
    let log = ShearProfile::of(&p);
    assert!((log.factor(10.0) - 1.0).abs() < 1e-15);
    let expect = math::ln(100.0f64 / 0.03) / math::ln(10.0f64 / 0.03);
    assert!((log.factor(100.0) - expect).abs() < 1e-14);
    assert_eq!(log.factor(0.01), 0.0);
    assert_eq!(
        ShearProfile::of(&Parameters::default()),
        ShearProfile::Uniform
    );
    // the log law needs z0 < z_ref, and says so
    p.wind_reference_height = 5.0;
    p.wind_roughness_length = 8.0;
    let e = p.validate().unwrap_err();
    assert_eq!(e.name, "wind_roughness_length");
    assert!(e.to_string().contains("wind_reference_height"), "{e}");
}

/// C61: with shear, the lumped model starts at rest in the sheared wind: the wind at the UAV is
/// the power law at its static height to 1e-9, the state derivative is zero to the static
/// solver's tolerance, and the sheared static UAV flies higher than the uniform one — and the same
/// with the log law.
#[test]
fn sheared_statics_are_at_rest_in_the_profile() {
    let (p0, op) = Preset::Suspended.build();
    for (profile, exponent) in [(WindProfile::Power, 0.14), (WindProfile::Log, 0.0)] {
        let p = Parameters {
            wind_profile: profile,
            wind_shear_exponent: exponent,
            ..p0.clone()
        };
        let mut sim = build_simulation(&p, &op, 0.0).unwrap();
        let u = at_rest(&op);
        let x = sim.state().to_vec();
        let out = sim.system_mut().outputs(0.0, &x, &u);
        let expect = ShearProfile::of(&p).factor(out.uav_y) * op.wind_speed;
        assert!(
            (out.total_wind_speed - expect).abs() < 1e-9,
            "{profile:?}: {} vs {expect}",
            out.total_wind_speed
        );
        assert!(
            out.total_wind_speed > 1.3 * op.wind_speed,
            "{profile:?}: the UAV is high up"
        );
        // at rest: the gust is off at t = 0, so ẋ = 0 up to the solver's residual / node mass
        let mut dx = vec![0.0; x.len()];
        sim.system_mut().derivative(0.0, &x, &u, &mut dx);
        let worst = dx.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(worst < 1e-6, "{profile:?}: largest |ẋ| at rest {worst}");
        let uniform = build_simulation(&p0, &op, 0.0).unwrap();
        let (sheared, uniform) = (sim.system().statics(), uniform.system().statics());
        // more wind aloft: more rotor lift (eq 16 grows with V) lifts the UAV, and the lower cable
        // (below z_ref) sees less drag than in the uniform wind
        assert!(
            sheared.uav_y > uniform.uav_y + 5.0,
            "{profile:?}: sheared UAV at {} m, uniform at {} m",
            sheared.uav_y,
            uniform.uav_y
        );
    }
}

/// C62: 5 seeds × 1200 s: σ of the longitudinal wind at the reference height is I·V̄ within the
/// band ±12 % (3 standard errors of the estimate for τ = L/V = 15 s, see docs/validation.md),
/// its mean V̄ within ±0.25 σ, and σ_w = ratio · σ_u within ±12 %.
#[test]
fn turbulence_has_the_requested_intensity() {
    let (v, intensity) = (10.0, 0.15);
    let mut sum = [0.0; 2];
    let mut sum_sq = [0.0; 2];
    let mut count = 0.0;
    for seed in 1..=5 {
        let p = Parameters {
            turbulence_intensity: intensity,
            turbulence_seed: seed,
            turbulence_length_scale: 150.0,
            gust_amplitude: 0.0,
            ..Parameters::default()
        };
        let mut field = WindField::new(&p, v);
        let u = Inputs {
            wind_speed: v,
            ..Default::default()
        };
        // sampled off the turbulence grid (0.0173 s), as an integrator would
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
    let sigma = [
        (sum_sq[0] / count - mean[0] * mean[0]).sqrt(),
        (sum_sq[1] / count - mean[1] * mean[1]).sqrt(),
    ];
    let target = intensity * v;
    eprintln!(
        "C62: sigma_u/(I V) = {:.4}, sigma_w/(0.5 I V) = {:.4}, mean u = {:.4} m/s, mean w = {:.4} m/s",
        sigma[0] / target,
        sigma[1] / (0.5 * target),
        mean[0],
        mean[1]
    );
    assert!(
        (sigma[0] / target - 1.0).abs() < 0.12,
        "σ_u {} vs {target}",
        sigma[0]
    );
    assert!(
        (mean[0] - v).abs() < 0.25 * target,
        "mean {} vs {v}",
        mean[0]
    );
    assert!(
        (sigma[1] / (0.5 * target) - 1.0).abs() < 0.12,
        "σ_w {}",
        sigma[1]
    );
    assert!(mean[1].abs() < 0.25 * target, "mean w {}", mean[1]);
}

/// Welch's estimate (Hann window, half overlap) of the cross-spectral density of x and y
/// (one-sided, per Hz), averaged over the segments; returns (S_xx, S_yy, S_xy re, S_xy im).
pub(super) fn welch(x: &[f64], y: &[f64], segment: usize, dt: f64) -> Vec<[f64; 4]> {
    let window: Vec<f64> = (0..segment)
        .map(|i| 0.5 - 0.5 * math::cos(2.0 * std::f64::consts::PI * i as f64 / segment as f64))
        .collect();
    let norm: f64 = window.iter().map(|w| w * w).sum::<f64>();
    let bins = segment / 2;
    let mut out = vec![[0.0; 4]; bins];
    let mut segments = 0.0;
    let mut start = 0;
    while start + segment <= x.len() {
        let (xs, ys) = (&x[start..start + segment], &y[start..start + segment]);
        for (b, o) in out.iter_mut().enumerate().skip(1) {
            let (mut xr, mut xi, mut yr, mut yi) = (0.0, 0.0, 0.0, 0.0);
            for i in 0..segment {
                let phase = -2.0 * std::f64::consts::PI * (b * i) as f64 / segment as f64;
                let (s, c) = math::sin_cos(phase);
                xr += window[i] * xs[i] * c;
                xi += window[i] * xs[i] * s;
                yr += window[i] * ys[i] * c;
                yi += window[i] * ys[i] * s;
            }
            let scale = 2.0 * dt / norm;
            o[0] += scale * (xr * xr + xi * xi);
            o[1] += scale * (yr * yr + yi * yi);
            o[2] += scale * (xr * yr + xi * yi);
            o[3] += scale * (xi * yr - xr * yi);
        }
        segments += 1.0;
        start += segment / 2;
    }
    for o in &mut out {
        o.iter_mut().for_each(|v| *v /= segments);
    }
    out
}

/// C63–C64: the point spectra of the samples against the exact spectra of the sampled Dryden
/// filters (the first-order one: σ² (1 − a²) Δ / |1 − a e^{−iωΔ}|², one-sided ×2) in six
/// frequency bands within ±15 %, and the coherence between two channels against exp(−2Δz/L)
/// (the squared coherence) within ±0.08, over 8 seeds.
#[test]
fn spectra_and_coherence_match_the_model() {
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
        spectrum: crate::params::TurbulenceSpectrum::Dryden,
    };
    let (segment, n) = (256, 256 * 40);
    let mut acc = vec![[0.0; 4]; segment / 2];
    for seed in 0..8 {
        let mut turb = Turbulence::new(&TurbulenceSpec { seed, ..spec });
        let heights = turb.channel_heights();
        assert_eq!(heights.len(), 9, "Δz = L/4");
        let a: Vec<f64> = (0..n).map(|k| turb.sample(k, 2)[0]).collect();
        let b: Vec<f64> = (0..n).map(|k| turb.sample(k, 4)[0]).collect();
        for (o, e) in acc
            .iter_mut()
            .zip(welch(&a, &b, segment, spec.sample_period))
        {
            for c in 0..4 {
                o[c] += e[c] / 8.0;
            }
        }
    }
    let dt = spec.sample_period;
    let rho_a = math::exp(-dt * spec.convection_speed / spec.length_scale);
    let target = |f: f64| {
        let w = 2.0 * std::f64::consts::PI * f * dt;
        2.0 * (1.0 - rho_a * rho_a) * dt / (1.0 + rho_a * rho_a - 2.0 * rho_a * math::cos(w))
    };
    let separation = 10.0; // channels 2 and 4 at Δz = 5 m
    let coherence = math::exp(-2.0 * separation / spec.length_scale);
    let df = 1.0 / (segment as f64 * dt);
    for band in [(2, 4), (4, 8), (8, 16), (16, 32), (32, 64), (64, 127)] {
        let (mut est, mut want, mut sxy, mut sxx, mut syy) = (0.0, 0.0, [0.0; 2], 0.0, 0.0);
        for (b, o) in acc.iter().enumerate().take(band.1).skip(band.0) {
            est += o[0];
            want += target(b as f64 * df);
            sxx += o[0];
            syy += o[1];
            sxy[0] += o[2];
            sxy[1] += o[3];
        }
        assert!(
            (est / want - 1.0).abs() < 0.15,
            "band {band:?}: PSD {est} vs {want}"
        );
        let gamma2 = (sxy[0] * sxy[0] + sxy[1] * sxy[1]) / (sxx * syy);
        eprintln!(
            "C64: bins {band:?}: PSD/target = {:.4}, coherence² = {gamma2:.4} (model {coherence:.4})",
            est / want
        );
        assert!(
            (gamma2 - coherence).abs() < 0.08,
            "band {band:?}: coherence² {gamma2} vs {coherence}"
        );
    }
}

/// C65: the turbulent run reproduces bit for bit: a clone taken at 10 s (an FMU state) and a fresh
/// simulation given only the time and state vector (a deserialized FMU state) both continue to
/// 20 s with the bits of the original, and a different seed does not; with either spectrum.
#[test]
fn turbulent_runs_replay_from_states() {
    for spectrum in [
        crate::params::TurbulenceSpectrum::Dryden,
        crate::params::TurbulenceSpectrum::VonKarman,
    ] {
        replay_from_states(spectrum);
    }
}

fn replay_from_states(spectrum: crate::params::TurbulenceSpectrum) {
    let (mut p, op) = Preset::Suspended.build();
    p.turbulence_spectrum = spectrum;
    p.turbulence_intensity = 0.2;
    p.wind_shear_exponent = 0.14;
    p.gust_amplitude = 0.0;
    // The wind's replay, on the fixed step: the adaptive integrators' own state and their
    // dependence on the communication grid (within the tolerance) are checks C48 and C53.
    p.integrator = crate::params::IntegratorKind::Rk4;
    let u = InputSignal::constant(Inputs {
        vertical_wind_speed: 0.3,
        ..at_rest(&op)
    });
    let mut sim = build_simulation(&p, &op, 0.0).unwrap();
    sim.advance(10.0, &u).unwrap();
    let mut saved = sim.clone();
    let (t_saved, x_saved) = (sim.time(), sim.state().to_vec());
    for k in 1..=100 {
        sim.advance(10.0 + 0.1 * k as f64, &u).unwrap();
    }
    saved.advance(20.0, &u).unwrap();
    let mut fresh = build_simulation(&p, &op, 0.0).unwrap();
    fresh.set_state(t_saved, &x_saved).unwrap();
    fresh.advance(20.0, &u).unwrap();
    let bits =
        |s: &crate::TetherSimulation| s.state().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&saved), bits(&fresh));
    // The original went in communication steps of 0.1 s: it read the same bits of wind (the
    // turbulence rounds its time, see `Turbulence::at`), but the integrator's last step of each
    // call is `remaining`, not exactly `solver_step`, so the states agree to round-off only.
    let worst = sim
        .state()
        .iter()
        .zip(fresh.state())
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(
        worst < 1e-9,
        "communication steps of 0.1 s vs one of 10 s: {worst}"
    );
    p.turbulence_seed = 2;
    let mut other = build_simulation(&p, &op, 0.0).unwrap();
    other.set_state(t_saved, &x_saved).unwrap();
    other.advance(20.0, &u).unwrap();
    assert_ne!(bits(&other), bits(&fresh));
}

/// C66: the Galerkin model flies in the same field: sheared statics at rest with the wind at the
/// UAV equal to the profile at its height, and the vertical wind changes the motion.
#[test]
fn galerkin_sees_the_field() {
    let (p0, op) = Preset::Suspended.build();
    let p = Parameters {
        tether_model: TetherKind::Galerkin,
        galerkin_modes: 8,
        wind_shear_exponent: 0.14,
        ..p0
    };
    let mut sim = build_simulation(&p, &op, 0.0).unwrap();
    let u = at_rest(&op);
    let x = sim.state().to_vec();
    let out = sim.system_mut().outputs(0.0, &x, &u);
    let expect = ShearProfile::of(&p).factor(out.uav_y) * op.wind_speed;
    assert!(
        (out.total_wind_speed - expect).abs() < 1e-9,
        "{} vs {expect}",
        out.total_wind_speed
    );
    let mut dx = vec![0.0; x.len()];
    sim.system_mut().derivative(0.0, &x, &u, &mut dx);
    let worst = dx.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(worst < 1e-6, "largest |ẋ| at rest {worst}");
    let updraft = Inputs {
        vertical_wind_speed: 1.0,
        ..u
    };
    sim.system_mut().derivative(0.0, &x, &updraft, &mut dx);
    assert!(
        dx.iter().any(|v| v.abs() > 1e-3),
        "the updraft moves the cable"
    );
}

/// C67: turbulence settings that cannot work are refused with the parameter, its value, the
/// allowed range and the fix; the fix then builds.
#[test]
fn bad_turbulence_settings_are_named() {
    let (mut p, mut op) = Preset::Suspended.build();
    p.turbulence_intensity = 0.1;
    p.turbulence_length_scale = 3.0;
    let e = crate::AnyTether::new(&p, &op).unwrap_err().to_string();
    assert!(
        e.contains("turbulence_sample_period") && e.contains("3.0000e-2"),
        "{e}"
    );
    p.turbulence_sample_period = 0.01;
    crate::AnyTether::new(&p, &op).unwrap();
    op.wind_speed = 0.0;
    let e = crate::AnyTether::new(&p, &op).unwrap_err().to_string();
    assert!(
        e.contains("turbulence_intensity") && e.contains("wind_speed"),
        "{e}"
    );
    p.turbulence_intensity = 0.0;
    crate::AnyTether::new(&p, &op).unwrap();
}

/// C80: the lumped kernel's uniform-wind fast path (docs/model.md §14.7) gives the bits of the
/// per-node wind arrays: Table 1 as printed (on the ground), the paper's gust and a vertical wind,
/// 30 s of RK4, every state value and output the same bits with the fast path on and off.
#[test]
fn uniform_fast_path_gives_the_same_bits() {
    use crate::lumped::LumpedSystem;
    use crate::Simulation;
    let (mut p, op) = Preset::PaperBase.build();
    p.integrator = crate::params::IntegratorKind::Rk4;
    p.gust_start = 1.0;
    let u = InputSignal::constant(Inputs {
        vertical_wind_speed: 0.5,
        ..at_rest(&op)
    });
    let runs: Vec<(Vec<u64>, Vec<u64>)> = [true, false]
        .into_iter()
        .map(|fast_path| {
            let mut system = LumpedSystem::new(&p, &op).unwrap();
            system.set_uniform_fast_path(fast_path);
            let mut sim = Simulation::new(system, 0.0);
            sim.advance(30.0, &u).unwrap();
            let out = crate::output_array(&sim.outputs(&u));
            (
                sim.state().iter().map(|v| v.to_bits()).collect(),
                out.iter().map(|v| v.to_bits()).collect(),
            )
        })
        .collect();
    assert_eq!(runs[0], runs[1]);
    let moved = (0..runs[0].0.len())
        .any(|i| f64::from_bits(runs[0].0[i]) != 0.0 && i >= runs[0].0.len() / 2);
    assert!(moved, "the gust moves the nodes");
}
