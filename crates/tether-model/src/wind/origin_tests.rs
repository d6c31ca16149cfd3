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
/// 1e-6 m rather than bit for bit, and limits the adaptive integrators' steps there (§14.3).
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
