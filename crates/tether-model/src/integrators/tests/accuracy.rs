//! Checks C48 of docs/model.md (§7.5): the error falls with the tolerance and does not depend
//! on the communication grid; a short gust inside one long step is not stepped over (§7.9).

use super::*;

/// C48: tighter tolerance, smaller error: the distance to RK4 at a small step falls by more than
/// a factor 10 from relative_tolerance 1e-4 to 1e-7, for both adaptive integrators.
#[test]
fn error_falls_with_the_tolerance() {
    for (model, method) in [
        (TetherKind::Galerkin, IntegratorKind::Dopri5),
        (TetherKind::Lumped, IntegratorKind::TrBdf2),
        (TetherKind::Galerkin, IntegratorKind::Esdirk),
        (TetherKind::Lumped, IntegratorKind::Esdirk),
    ] {
        let base = Parameters {
            tether_model: model,
            lumped_segments: 10,
            ..Preset::Suspended.build().0
        };
        let reference = final_state(
            &Parameters {
                integrator: IntegratorKind::Rk4,
                solver_step: 2.5e-4,
                ..base.clone()
            },
            8.0,
            1,
        );
        let error = |rtol: f64| {
            let p = Parameters {
                integrator: method,
                relative_tolerance: rtol,
                ..base.clone()
            };
            max_difference(&final_state(&p, 8.0, 1), &reference)
        };
        let (loose, tight) = (error(1e-4), error(1e-7));
        assert!(
            tight * 10.0 < loose,
            "{method:?}: {loose:e} at 1e-4, {tight:e} at 1e-7"
        );
    }
}

/// C48: the result does not depend on how the master splits time beyond the tolerance: one
/// communication step of 8 s and 800 of 0.01 s end within a few tolerances of each other.
#[test]
fn results_do_not_depend_on_the_communication_grid() {
    for model in [TetherKind::Galerkin, TetherKind::Lumped] {
        let p = Parameters {
            tether_model: model,
            ..Preset::Suspended.build().0
        };
        let coarse = final_state(&p, 8.0, 1);
        let fine = final_state(&p, 8.0, 800);
        let scale = coarse.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        let d = max_difference(&coarse, &fine);
        assert!(d > 0.0, "{model:?}: different grids, different steps");
        assert!(d < 1e3 * p.relative_tolerance * scale, "{model:?}: {d:e}");
    }
}

/// docs/model.md §7.9: a short gust after a long rest, crossed in one communication step, moves
/// the cable under every adaptive integrator as it does under RK4 at a small step. Without the
/// forcing's step limit the error control, seeing a cable at rest, steps over the gust.
#[test]
fn a_short_gust_inside_one_long_step_is_not_stepped_over() {
    for (model, integrator) in [
        (TetherKind::Galerkin, IntegratorKind::Dopri5),
        (TetherKind::Lumped, IntegratorKind::Bdf2),
        (TetherKind::Lumped, IntegratorKind::TrBdf2),
        (TetherKind::Galerkin, IntegratorKind::Esdirk),
        (TetherKind::Lumped, IntegratorKind::Esdirk),
    ] {
        let (mut p, op) = Preset::Suspended.build();
        p.tether_model = model;
        p.gust_start = 20.0;
        p.gust_period = 0.5;

        p.gust_amplitude = 8.0;
        let run = |integrator, solver_step| {
            let mut q = p.clone();
            q.integrator = integrator;
            q.solver_step = solver_step;
            let mut sim = build_simulation(&q, &op, 0.0).unwrap();
            let rest = sim.state().to_vec();
            sim.advance(21.0, &inputs(&op)).unwrap();
            let moved: Vec<f64> = sim.state().iter().zip(&rest).map(|(a, b)| a - b).collect();
            moved
        };
        let reference = run(IntegratorKind::Rk4, 2.5e-4);
        let adaptive = run(integrator, 2.5e-3);
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let diff: Vec<f64> = adaptive
            .iter()
            .zip(&reference)
            .map(|(a, b)| a - b)
            .collect();
        assert!(
            norm(&reference) > 1e-3,
            "{model:?}: the gust moves the cable"
        );
        // stepped over, the difference would be the whole motion; followed, it is what the
        // default tolerance leaves after the sharp gust (2–3.4 % at 1e-4, below 1 % at 1e-5:
        // docs/model.md §7.13)
        assert!(
            norm(&diff) < 0.05 * norm(&reference),
            "{model:?} {integrator:?}: |adaptive - rk4| = {:.3e} against a motion of {:.3e}",
            norm(&diff),
            norm(&reference)
        );
    }
}
