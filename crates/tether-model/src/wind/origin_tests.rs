//! Checks of the turbulence's time origin (docs/model.md §14.3, C95): wind at any time.

use super::turbulence::{Turbulence, TurbulenceSpec};
use crate::numerics::math;
use crate::params::TurbulenceSpectrum;
use crate::{build_simulation, InputSignal, Inputs, OperatingPoint, Parameters, TetherSystem};

fn spec() -> TurbulenceSpec {
    TurbulenceSpec {
        seed: 5,
        sigma_u: 1.0,
        sigma_w: 0.5,
        sigma_v: 1.0,
        lateral: true,
        length_scale: 20.0,
        convection_speed: 10.0,
        sample_period: 0.05,
        top_height: 40.0,
        spectrum: TurbulenceSpectrum::Dryden,
    }
}

fn std_dev(v: &[f64]) -> f64 {
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    (v.iter().map(|x| math::powi(x - mean, 2)).sum::<f64>() / v.len() as f64).sqrt()
}

/// C95: a grid that starts at the experiment's start time: a run from −600 s has the same
/// statistics before and after 0 (each σ within ±25 %, 300 correlation times each; with the grid
/// at 0 the wind before 0 was frozen, σ = 0); the wind of a start at 1e9 s is, at the times
/// 1e9 + k/8 s that are exact in binary, the bits of a start at 0 at k/8 s, and generating it costs
/// the blocks of the run, not of 1e9 s.
#[test]
fn c95_the_wind_starts_with_the_experiment_at_any_time() {
    let mut early = Turbulence::new(&spec());
    early.set_origin(-600.0);
    let before: Vec<f64> = (0..6000)
        .map(|k| early.at(-600.0 + 0.1 * k as f64, 20.0)[0])
        .collect();
    let after: Vec<f64> = (0..6000)
        .map(|k| early.at(0.1 * k as f64, 20.0)[0])
        .collect();
    let (a, b) = (std_dev(&before), std_dev(&after));
    eprintln!("C95: sigma_u before 0 = {a:.3}, after 0 = {b:.3} (target 1)");
    assert!((a - 1.0).abs() < 0.25 && (b - 1.0).abs() < 0.25, "{a} {b}");
    let mut at_zero = Turbulence::new(&spec());
    let frozen: Vec<f64> = (0..600)
        .map(|k| at_zero.at(-600.0 + k as f64, 20.0)[0])
        .collect();
    assert!(
        std_dev(&frozen) < 1e-12,
        "before the origin the first sample"
    );

    let mut late = Turbulence::new(&spec());
    late.set_origin(1e9);
    let mut zero = Turbulence::new(&spec());
    for k in (0..4000).step_by(7) {
        let s = k as f64 / 8.0;
        let (l, z) = (late.at_3d(1e9 + s, 33.0), zero.at_3d(s, 33.0));
        assert_eq!(l.map(f64::to_bits), z.map(f64::to_bits), "s = {s}");
    }
    assert!(late.generated_blocks() <= zero.generated_blocks());
    assert!(
        late.generated_blocks() < 30,
        "{} blocks",
        late.generated_blocks()
    );
}

/// C95 through the simulation: the paper's base case with turbulence (the gust off: it is set in
/// absolute time) started at 1e9 s runs (it was refused beyond the 8.3-day horizon) and moves the
/// UAV as the same run started at 0 does, shifted: the same wind at the same elapsed times. RK4 at
/// the fixed solver step: the time's own rounding at 1e9 s (1.2e-7 s) keeps the trajectories within
/// 1e-6 m rather than bit for bit (§14.3).
#[test]
fn c95_a_turbulent_run_at_1e9_s_is_the_run_at_0_shifted() {
    let p = Parameters {
        turbulence_intensity: 0.15,
        gust_amplitude: 0.0,
        integrator: crate::IntegratorKind::Rk4,
        ..Parameters::default()
    };
    let op = OperatingPoint::default();
    let u = Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    };
    let mut heights = Vec::new();
    for start in [0.0, 1e9] {
        let mut sim = build_simulation(&p, &op, start).expect("builds");
        let mut track = Vec::new();
        for k in 1..=40 {
            let t_end = start + 0.25 * k as f64;
            sim.advance(t_end, &InputSignal::constant(u))
                .expect("steps");
            let (t, x) = (sim.time(), sim.state().to_vec());
            track.push(sim.system_mut().outputs(t, &x, &u).uav_y);
        }
        heights.push(track);
    }
    let spread = heights[0]
        .iter()
        .fold(0.0f64, |m, y| m.max((y - heights[0][0]).abs()));
    eprintln!("C95: the turbulence moves the UAV by {spread:.3} m in 10 s");
    assert!(spread > 1e-2, "the turbulence moves the UAV: {spread} m");
    for (a, b) in heights[0].iter().zip(&heights[1]) {
        assert!((a - b).abs() < 1e-6, "{a} vs {b}");
    }
}

/// C95 with the default (adaptive) integrator: the suspended case (555 rad/s) under 15 %
/// turbulence, the gust off, started at 1e9 s, runs 60 s as the run started at 0 does, shifted,
/// and with the same work (steps and evaluations within ±20 %). It failed twice before: steps
/// that land on a turbulence sample landed only as near as the clock resolves (1.2e-7 s at
/// 1e9 s), and the rest was taken as a sliver of a step again and again (40 000 attempts in the
/// first 0.05 s); then the smallest step, 1e-12·|t| = 1e-3 s there, was longer than the snapping
/// regime's RK4 steps need as a slack segment snaps taut (docs/model.md §7.4, §14.3).
#[test]
fn c95_the_default_integrator_runs_at_1e9_s_as_at_0() {
    let p = Parameters {
        turbulence_intensity: 0.15,
        gust_amplitude: 0.0,
        ..Parameters::default()
    };
    let op = OperatingPoint {
        rotor_speeds: [555.0; 4],
        ..OperatingPoint::default()
    };
    let u = Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    };
    let mut runs = Vec::new();
    for start in [0.0, 1e9] {
        let mut sim = build_simulation(&p, &op, start).expect("builds");
        let mut track = Vec::new();
        for k in 1..=600 {
            sim.advance(start + 0.1 * k as f64, &InputSignal::constant(u))
                .unwrap_or_else(|e| panic!("start {start} s, step {k}: {e}"));
            let (t, x) = (sim.time(), sim.state().to_vec());
            track.push(sim.system_mut().outputs(t, &x, &u).uav_y);
        }
        runs.push((track, sim.stats(), sim.method()));
    }
    let (zero, late) = (&runs[0], &runs[1]);
    assert_ne!(
        zero.2,
        crate::integrators::Method::Rk4,
        "an adaptive method runs"
    );
    let spread = zero
        .0
        .iter()
        .fold(0.0f64, |m, y| m.max((y - zero.0[0]).abs()));
    assert!(spread > 0.1, "the turbulence moves the UAV: {spread} m");
    let off = zero
        .0
        .iter()
        .zip(&late.0)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    let work = |s: &crate::integrators::IntegrationStats| {
        [
            (s.accepted_steps + s.rejected_steps) as f64,
            s.evaluations as f64,
        ]
    };
    let ratios: Vec<f64> = work(&late.1)
        .iter()
        .zip(work(&zero.1))
        .map(|(l, z)| l / z)
        .collect();
    eprintln!(
        "C95: default integrator from 1e9 s: UAV height within {off:.2e} m of the run from 0 \
         (the turbulence moves it {spread:.2} m); work ratio (steps, evaluations) {ratios:.3?}"
    );
    assert!(off < 1e-3, "{off} m");
    assert!(ratios.iter().all(|r| (0.8..=1.2).contains(r)), "{ratios:?}");
}
