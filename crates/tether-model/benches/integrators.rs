//! The issue-14 rows: the default (automatic) integrator against today's RK4, each row measured
//! side by side in one run, with the deviation of the extremes (top tension, u1, u2 at the
//! communication points) from RK4 at a small step, and ESDIRK4(3) (`integrator = 4`, docs/model.md
//! §7.11) on the same rows in the same run, so the automatic rule can be judged from one table.
//!
//! `cargo bench -p tether-model --bench integrators` prints a Markdown table (README's speed
//! section and docs/validation.md carry the figures). CPU time is the thread's
//! ([`common::time_of`]), the least of up to ten repetitions within a second of CPU (one for the
//! runs that take longer). Under `cargo test` (no `--bench`) it runs shortened cases as a smoke test.
//!
//! Then the rigid-body rows (issue 25): the base case (Table 1, N = 20, 120 s, the paper's gust,
//! default integrator) as the planar point mass and as the rigid body on the 3-D cable, side by
//! side, with their CPU ratio (the goal: at most 2×), and the integrators' counters (steps,
//! rejections, evaluations of f, Jacobians, factorizations). `cargo bench -p tether-model --bench
//! integrators -- rigid_body` runs these rows alone.

mod common;

use tether_model::lumped::LumpedSystem;
use tether_model::studies::{run_extremes, Extremes};
use tether_model::{IntegratorKind, Parameters, Preset, TetherKind, UavDynamics};

struct Row {
    name: &'static str,
    params: Parameters,
    t_end: f64,
    step: f64,
    /// RK4's step today: the default, or the largest stable one where the default is refused.
    rk4_step: f64,
    /// RK4's step for the accuracy reference.
    reference_step: f64,
    /// Simulated seconds RK4 is timed over (shorter than `t_end` where it would take minutes; its
    /// CPU is then scaled to `t_end`).
    rk4_timed: f64,
}

/// Most repetitions of one measurement, and the CPU they may take together: the least time of
/// the repetitions is the figure, for every integrator alike, so that a run that met a busy
/// neighbour or cold caches (a first run of 8 ms pays for its page faults) does not set it.
const MAX_REPETITIONS: usize = 10;
const REPETITION_BUDGET: f64 = 1.0;

fn run(p: &Parameters, t_end: f64, step: f64) -> (Extremes, f64, &'static str) {
    run_on(p, &Preset::Suspended.build().1, t_end, step)
}

fn run_on(
    p: &Parameters,
    op: &tether_model::OperatingPoint,
    t_end: f64,
    step: f64,
) -> (Extremes, f64, &'static str) {
    let op = *op;
    let repeat = std::env::args().any(|a| a == "--bench");
    let (mut best, mut spent, mut clock) = (f64::INFINITY, 0.0, "");
    let mut result = None;
    for _ in 0..MAX_REPETITIONS {
        let timing = common::time_of(|| result = Some(run_extremes(p, &op, t_end, step).unwrap()));
        best = best.min(timing.seconds);
        spent += timing.seconds;
        clock = timing.clock;
        if !repeat || spent + timing.seconds > REPETITION_BUDGET {
            break;
        }
    }
    (result.unwrap().0, best, clock)
}

fn with(p: &Parameters, integrator: IntegratorKind, step: f64) -> Parameters {
    Parameters {
        integrator,
        solver_step: step,
        ..p.clone()
    }
}

/// The planar point mass and the rigid body on the 3-D cable in the base case, side by side.
fn rigid_body_rows(shorten: f64) {
    let (p, op) = Preset::PaperBase.build();
    let t_end = 120.0 * shorten;
    println!("| base case, N = 20, {t_end} s, 0.05 s steps, default integrator | integrator | CPU | × real time | top tension extremes | steps / rejected / evaluations of f / Jacobians / factorizations |");
    println!("|---|---|---|---|---|---|");
    let mut cpus = Vec::new();
    // The last two rows: the rigid body under ESDIRK4(3) (its automatic integrator before the
    // bordered Jacobian, now on that Jacobian too) and under RK4 at the default solver step, for
    // comparison (not the default).
    for (name, uav_dynamics, integrator) in [
        (
            "point mass (planar)",
            UavDynamics::PointMass,
            IntegratorKind::Automatic,
        ),
        (
            "rigid body (3-D)",
            UavDynamics::RigidBody,
            IntegratorKind::Automatic,
        ),
        (
            "rigid body, integrator = esdirk",
            UavDynamics::RigidBody,
            IntegratorKind::Esdirk,
        ),
        (
            "rigid body, integrator = rk4",
            UavDynamics::RigidBody,
            IntegratorKind::Rk4,
        ),
    ] {
        let q = Parameters {
            uav_dynamics,
            integrator,
            ..p.clone()
        };
        let method = tether_model::build_simulation(&q, &op, 0.0)
            .unwrap()
            .method()
            .name();
        let (extremes, cpu, _) = run_on(&q, &op, t_end, 0.05);
        let stats = run_extremes(&q, &op, t_end, 0.05).unwrap().1;
        println!(
            "| {name} | {method} | {cpu:.4} s | {:.0}× | {:.4} … {:.4} N | {} / {} / {} / {} / {} |",
            t_end / cpu,
            extremes.top_tension.min,
            extremes.top_tension.max,
            stats.accepted_steps,
            stats.rejected_steps,
            stats.evaluations,
            stats.jacobians,
            stats.factorizations,
        );
        cpus.push(cpu);
    }
    println!(
        "rigid body / point mass CPU: {:.2}× (default integrators); esdirk {:.2}×, rk4 {:.2}×",
        cpus[1] / cpus[0],
        cpus[2] / cpus[0],
        cpus[3] / cpus[0]
    );
}

fn main() {
    let bench = std::env::args().any(|a| a == "--bench");
    let shorten = if bench { 1.0 } else { 0.05 };
    if std::env::args().any(|a| a == "rigid_body") {
        rigid_body_rows(shorten);
        return;
    }
    let suspended = Preset::Suspended.build();
    let lumped = |n: usize| Parameters {
        lumped_segments: n,
        ..suspended.0.clone()
    };
    let stable_step = |n: usize| {
        let p = with(&lumped(n), IntegratorKind::Rk4, 1e-6);
        LumpedSystem::new(&p, &suspended.1)
            .unwrap()
            .max_stable_step()
    };
    let rows = [
        Row {
            name: "Galerkin N = 2, 300 s, 1 s steps",
            params: Parameters {
                tether_model: TetherKind::Galerkin,
                ..suspended.0.clone()
            },
            t_end: 300.0,
            step: 1.0,
            rk4_step: 2.5e-3,
            reference_step: 2.5e-4,
            rk4_timed: 300.0,
        },
        Row {
            name: "lumped N = 20, 120 s, 0.05 s steps",
            params: lumped(20),
            t_end: 120.0,
            step: 0.05,
            rk4_step: 2.5e-3,
            reference_step: 2.5e-4,
            rk4_timed: 120.0,
        },
        Row {
            name: "lumped N = 200, 30 s, 0.05 s steps",
            params: lumped(200),
            t_end: 30.0,
            step: 0.05,
            rk4_step: stable_step(200),
            reference_step: 0.5 * stable_step(200),
            rk4_timed: 30.0,
        },
        Row {
            name: "lumped N = 2000, 10 s, 0.05 s steps",
            params: lumped(2000),
            t_end: 10.0,
            step: 0.05,
            rk4_step: stable_step(2000),
            reference_step: 0.0,
            rk4_timed: 0.5,
        },
    ];
    println!(
        "(times: {} time of the integrating thread)",
        run(&rows[0].params, 1.0, 1.0).2
    );
    println!("| case | RK4 step | RK4 CPU | default CPU | CPU ratio | default × real time | deviation from RK4 at its step | deviation from fine RK4 | esdirk CPU | esdirk CPU ratio | esdirk deviation from fine RK4 |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for row in &rows {
        let t_end = (row.t_end * shorten).max(row.step);
        let rk4_t = (row.rk4_timed * shorten).max(row.step).min(t_end);
        let (fast, cpu, _) = run(&row.params, t_end, row.step);
        let (rk4, rk4_cpu, _) = run(
            &with(&row.params, IntegratorKind::Rk4, row.rk4_step),
            rk4_t,
            row.step.min(rk4_t),
        );
        let rk4_cpu = rk4_cpu * t_end / rk4_t;
        let today = if rk4_t == t_end {
            format!("{:.2e}", fast.deviation_from(&rk4).0)
        } else {
            "(RK4 timed over the first {rk4_t} s only)".replace("{rk4_t}", &rk4_t.to_string())
        };
        let esdirk_params = Parameters {
            integrator: IntegratorKind::Esdirk,
            ..row.params.clone()
        };
        let (esdirk, esdirk_cpu, _) = run(&esdirk_params, t_end, row.step);
        let (fine, esdirk_fine) = if row.reference_step > 0.0 {
            let (reference, _, _) = run(
                &with(&row.params, IntegratorKind::Rk4, row.reference_step),
                t_end,
                row.step,
            );
            let (d, output) = fast.deviation_from(&reference);
            let (e, e_output) = esdirk.deviation_from(&reference);
            (
                format!("{d:.2e} ({output})"),
                format!("{e:.2e} ({e_output})"),
            )
        } else {
            ("-".into(), "-".into())
        };
        println!(
            "| {} | {:.3e} s | {:.3} s | {:.4} s | {:.1}× | {:.0}× | {today} | {fine} | {:.4} s | {:.1}× | {esdirk_fine} |",
            row.name,
            row.rk4_step,
            rk4_cpu,
            cpu,
            rk4_cpu / cpu,
            t_end / cpu,
            esdirk_cpu,
            rk4_cpu / esdirk_cpu,
        );
    }
    println!();
    rigid_body_rows(shorten);
    if !bench {
        println!("(smoke run: every case shortened to 5 %; `cargo bench -p tether-model --bench integrators` runs them in full)");
    }
}
