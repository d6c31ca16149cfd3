//! Check C69 of docs/model.md: the Newton iterations and factorizations of the implicit
//! integrators stay few on the closed loop's cable.

use super::*;

/// C69: TR-BDF2's Newton iteration does little more than it must. With the contraction estimate
/// carried from stage to stage (Hairer & Wanner), a stage whose first correction is already small
/// stops there; with the matrix kept while hγ moves by less than 5 %, steps that land on a
/// communication point do not refactor it. On the closed loop's cable (N = 20, 0.01 s exchanges,
/// one step each, 60 s) that is under 1.5 iterations per stage and a handful of factorizations; each
/// stage converging to the same solution, the result stays within the tolerance of RK4 at a
/// small step.
///
/// BDF2 (the default on the chain, at the default tolerance) has one stage per step, solved from
/// its extrapolated predictor: under 1.2 iterations per step on the same run (1.0 measured).
#[test]
fn newton_iterations_and_factorizations_stay_few() {
    for (integrator, rtol, stages_per_step) in [
        (IntegratorKind::TrBdf2, 1e-6, 2),
        (IntegratorKind::Bdf2, DEFAULT_RELATIVE_TOLERANCE, 1),
    ] {
        newton_work_on_the_closed_loop_cable(integrator, rtol, stages_per_step);
    }
}

fn newton_work_on_the_closed_loop_cable(
    integrator: IntegratorKind,
    rtol: f64,
    stages_per_step: u64,
) {
    let (mut p, op) = Preset::Suspended.build();
    p.lumped_segments = 20;
    p.integrator = integrator;
    p.relative_tolerance = rtol;
    let run = |p: &Parameters| {
        let mut sim = build_simulation(p, &op, 0.0).unwrap();
        let mut uav_y = Vec::new();
        for k in 1..=6000 {
            sim.advance(k as f64 * 0.01, &inputs(&op)).unwrap();
            uav_y.push(sim.outputs(&inputs(&op)).uav_y);
        }
        (uav_y, sim.stats())
    };
    let (adaptive, stats) = run(&p);
    assert!((6000..6010).contains(&stats.accepted_steps), "{stats:?}");
    // Without the carried estimate a stage stopped after one iteration only if its first
    // correction was below 3e-5 of the tolerance, so nearly every stage took two or more (2.0
    // per stage on this run); now 1.23.
    let stages = stages_per_step * (stats.accepted_steps + stats.rejected_steps);
    let (per_stage, factorizations) = if integrator == IntegratorKind::Bdf2 {
        (1.2, 10)
    } else {
        (1.5, 5)
    };
    assert!(
        (stats.newton_iterations as f64) < per_stage * stages as f64,
        "{integrator:?} {stats:?}"
    );
    assert!(
        stats.factorizations <= factorizations,
        "{integrator:?} {stats:?}"
    );
    let reference = run(&Parameters {
        integrator: IntegratorKind::Rk4,
        solver_step: 2.5e-4,
        ..p.clone()
    })
    .0;
    let worst = adaptive
        .iter()
        .zip(&reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let motion = reference
        .iter()
        .fold(0.0_f64, |m, y| m.max((y - reference[0]).abs()));
    assert!(motion > 0.1, "the gust moves the UAV: {motion}");
    assert!(
        worst < 1e-3 * motion,
        "{integrator:?}: {worst:e} against a motion of {motion}"
    );
}
