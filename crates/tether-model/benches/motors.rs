//! The motor lag's cost (issue 26, docs/model.md §16.8): the base case (Table 1, the paper's gust,
//! 120 s, lumped tether with N = 20) with `motor_time_constant` = 0 (instantaneous, the planar
//! model alone) and 30 ms (the four actual rotor speeds and their angles as states) side by side
//! in one run, with the default integrator (BDF2 on the chain Jacobian closed by the motors) and
//! with RK4 at the default step; then the suspended case on the Galerkin tether (2+2 modes,
//! ESDIRK on its dense Jacobian), where the base case has no Galerkin static state.
//!
//! `cargo bench -p tether-model --bench motors` prints one line per case: the CPU time of each
//! ([`common::time_of`], the fastest of [`REPEATS`] alternating runs), their ratio and the
//! integration statistics. Under `cargo test` (no `--bench`) it runs 2 s once as a smoke test.

mod common;

use tether_model::{
    build_simulation, InputSignal, Inputs, IntegratorKind, Parameters, Preset, TetherKind,
};

/// Runs per setting; the fastest counts (the others met a busy machine).
const REPEATS: usize = 5;

/// One run of `t_end` s with 0.05 s communication steps: (timing, final uav_y, statistics).
fn run(
    preset: Preset,
    p: &Parameters,
    t_end: f64,
) -> (
    common::Timing,
    f64,
    tether_model::integrators::IntegrationStats,
) {
    let (_, op) = preset.build();
    let input = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    });
    let mut sim = build_simulation(p, &op, 0.0).expect("the case builds");
    let steps = (t_end / 0.05).round() as usize;
    let timing = common::time_of(|| {
        for k in 1..=steps {
            sim.advance(k as f64 * 0.05, &input).expect("the case runs");
        }
    });
    (timing, sim.outputs(&input).uav_y, sim.stats())
}

fn main() {
    let bench = std::env::args().any(|a| a == "--bench");
    let (t_end, repeats) = if bench { (120.0, REPEATS) } else { (2.0, 1) };
    let cases = [
        (
            "base case, lumped",
            Preset::PaperBase,
            TetherKind::Lumped,
            IntegratorKind::Automatic,
        ),
        (
            "base case, lumped",
            Preset::PaperBase,
            TetherKind::Lumped,
            IntegratorKind::Rk4,
        ),
        (
            "suspended, Galerkin",
            Preset::Suspended,
            TetherKind::Galerkin,
            IntegratorKind::Automatic,
        ),
    ];
    for (name, preset, tether_model, integrator) in cases {
        let mut best = [f64::INFINITY; 2];
        let mut heights = [0.0; 2];
        let mut stats = [Default::default(); 2];
        let mut clock = "";
        for _ in 0..repeats {
            for (k, tau) in [0.0, 0.03].into_iter().enumerate() {
                let p = Parameters {
                    tether_model,
                    integrator,
                    motor_time_constant: tau,
                    ..preset.build().0
                };
                let (timing, y, s) = run(preset, &p, t_end);
                best[k] = best[k].min(timing.seconds);
                (heights[k], stats[k]) = (y, s);
                clock = timing.clock;
            }
        }
        let describe = |s: &tether_model::integrators::IntegrationStats| {
            format!(
                "{} steps, {} evaluations, {} Jacobians",
                s.accepted_steps, s.evaluations, s.jacobians
            )
        };
        println!(
            "motors, {name} {t_end} s, integrator {}: tau = 0 {:.1} ms ({}), tau = 30 ms {:.1} ms \
             ({}) {clock}, ratio {:.2} (uav_y at the end {:.4} m and {:.4} m)",
            integrator.name(),
            1e3 * best[0],
            describe(&stats[0]),
            1e3 * best[1],
            describe(&stats[1]),
            best[1] / best[0],
            heights[0],
            heights[1]
        );
    }
}
