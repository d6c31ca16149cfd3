//! CPU time per RK4 step of the lumped-mass tether (Table 1 cases, the paper's gust, default dt).
//!
//! `cargo bench -p tether-model --bench lumped` prints one line per case: the CPU time of the integrating thread
//! ([`common::time_of`]; wall-clock time where the OS does not give it) divided by the number of
//! RK4 steps. Each step is four evaluations of the right-hand side. The checksum (the sum of node
//! 1's x at the 2400 communication points, printed to all 17 digits) identifies the trajectory: a
//! change that is meant to leave the physics bit for bit unchanged must leave it unchanged.
//!
//! Each case runs [`REPEATS`] times with the uniform-wind fast path of the force kernel (the
//! default) and as many times without it (the uniform wind written into the per-node arrays, as a
//! sheared field is; docs/model.md §14.7), alternately, and reports the fastest run of each: the
//! second line per case (`per-node wind arrays`) is the cost the fast path saves, measured side by
//! side in one run.
//!
//! Then the same cases on the 3-D kernel (`uav_dynamics` = rigid_body, docs/model.md §17): the
//! rigid-body UAV on the 3-D lumped tether under RK4 at the same dt, one line per case starting
//! with `spatial` (the whole system: cable, body, rotors), each followed by the cable alone under
//! RK4 at the same dt, a line starting with `spatial-line` (its top held at the static attachment
//! point: what MoorDyn's internal line step computes). `validation/moordyn/run.sh` sets both
//! beside MoorDyn's per-step time (issue 25's like-for-like comparison).

mod common;

use tether_model::lumped::LumpedSystem;
use tether_model::spatial::{LineAlone, SpatialSystem};
use tether_model::{
    InputSignal, Inputs, IntegratorKind, Parameters, Preset, Simulation, UavDynamics,
};

/// Runs per variant and case; the fastest counts (the others met a busy machine).
const REPEATS: usize = 5;

/// One 120 s run: (CPU seconds, wall seconds, clock name, checksum), or the error text.
fn run(
    p: &Parameters,
    op: &tether_model::OperatingPoint,
    fast_path: bool,
) -> Result<(common::Timing, f64), String> {
    let t_end = 120.0;
    let input = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    });
    let mut system = LumpedSystem::new(p, op).map_err(|e| format!("cannot build: {e}"))?;
    system.set_uniform_fast_path(fast_path);
    let mut sim = Simulation::new(system, 0.0);
    let mut checksum = 0.0;
    let mut failure = None;
    let timing = common::time_of(|| {
        for k in 1..=2400 {
            if let Err(e) = sim.advance(k as f64 * t_end / 2400.0, &input) {
                failure = Some(format!("failed: {e}"));
                break;
            }
            checksum += sim.state()[0];
        }
    });
    failure.map_or(Ok((timing, checksum)), Err)
}

/// One 120 s RK4 run of the rigid body on the 3-D cable: (timing, checksum of node 1's x).
fn run_spatial(
    p: &Parameters,
    op: &tether_model::OperatingPoint,
) -> Result<(common::Timing, f64), String> {
    let t_end = 120.0;
    let input = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    });
    let p = Parameters {
        uav_dynamics: UavDynamics::RigidBody,
        ..p.clone()
    };
    let system = SpatialSystem::new(&p, op).map_err(|e| format!("cannot build: {e}"))?;
    let mut sim = Simulation::new(system, 0.0);
    let mut checksum = 0.0;
    let mut failure = None;
    let timing = common::time_of(|| {
        for k in 1..=2400 {
            if let Err(e) = sim.advance(k as f64 * t_end / 2400.0, &input) {
                failure = Some(format!("failed: {e}"));
                break;
            }
            checksum += sim.state()[0];
        }
    });
    failure.map_or(Ok((timing, checksum)), Err)
}

/// 120 s of the rigid body's 3-D cable alone under RK4 at the same dt ([`LineAlone`]: node N
/// held at the static attachment point, the paper's gust at the nodes): MoorDyn's line step, like
/// for like. (timing, checksum of node 1's x).
fn run_line_alone(
    p: &Parameters,
    op: &tether_model::OperatingPoint,
) -> Result<(common::Timing, f64), String> {
    let mut line = LineAlone::new(p, op).map_err(|e| format!("cannot build: {e}"))?;
    let (h, steps) = (p.solver_step, (120.0 / p.solver_step).round() as usize);
    let every = steps / 2400;
    let mut checksum = 0.0;
    let timing = common::time_of(|| {
        for k in 0..steps {
            line.step(k as f64 * h, h);
            if (k + 1) % every == 0 {
                checksum += line.state()[0];
            }
        }
    });
    if line.state().iter().all(|v| v.is_finite()) {
        Ok((timing, checksum))
    } else {
        Err("the line alone diverged".into())
    }
}

/// The fastest of [`REPEATS`] runs of `run`, or its error.
fn fastest(
    run: impl Fn() -> Result<(common::Timing, f64), String>,
) -> Result<(common::Timing, f64), String> {
    let mut best: Option<(common::Timing, f64)> = None;
    for _ in 0..REPEATS {
        let (timing, checksum) = run()?;
        if !best.is_some_and(|(b, _)| timing.seconds >= b.seconds) {
            best = Some((timing, checksum));
        }
    }
    Ok(best.expect("REPEATS > 0"))
}

/// The 3-D kernel's lines: the fastest of [`REPEATS`] runs per case, the whole system
/// (`spatial`) and the cable alone (`spatial-line`) side by side.
fn spatial_lines(cases: &[(Preset, &str)], t_end: f64) {
    for &(preset, label) in cases {
        for segments in [20, 50] {
            let (p, op) = preset.build();
            let p = Parameters {
                lumped_segments: segments,
                integrator: IntegratorKind::Rk4,
                ..p
            };
            let steps = (t_end / p.solver_step).round();
            for (kind, what, result) in [
                ("spatial", "whole system", fastest(|| run_spatial(&p, &op))),
                (
                    "spatial-line",
                    "cable alone",
                    fastest(|| run_line_alone(&p, &op)),
                ),
            ] {
                match result {
                    Ok((timing, checksum)) => println!(
                        "{kind} {label} N={segments} dt={}: {:.3} us/step {} ({:.3} us wall), {} steps, {what}, checksum {checksum:.16e}",
                        p.solver_step,
                        1e6 * timing.seconds / steps,
                        timing.clock,
                        1e6 * timing.wall / steps,
                        steps
                    ),
                    Err(e) => println!("{kind} {label} N={segments}: {e}"),
                }
            }
        }
    }
}

fn main() {
    let t_end = 120.0;
    let cases = [
        (Preset::Suspended, "suspended (555 rad/s)"),
        (Preset::PaperBase, "paper-base (482 rad/s, on the ground)"),
    ];
    if std::env::args().any(|a| a == "spatial") {
        spatial_lines(&cases, t_end);
        return;
    }
    for &(preset, label) in &cases {
        for segments in [20, 50] {
            let (p, op) = preset.build();
            let p = Parameters {
                lumped_segments: segments,
                integrator: IntegratorKind::Rk4,
                ..p
            };
            let steps = (t_end / p.solver_step).round();
            let mut best: [Option<(common::Timing, f64)>; 2] = [None, None];
            let mut error = None;
            'repeats: for _ in 0..REPEATS {
                for (variant, fast_path) in [(0, true), (1, false)] {
                    match run(&p, &op, fast_path) {
                        Ok((timing, checksum)) => {
                            if !best[variant].is_some_and(|(b, _)| timing.seconds >= b.seconds) {
                                best[variant] = Some((timing, checksum));
                            }
                        }
                        Err(e) => {
                            error = Some(e);
                            break 'repeats;
                        }
                    }
                }
            }
            if let Some(e) = error {
                println!("lumped {label} N={segments}: {e}");
                continue;
            }
            let [Some((fast, checksum)), Some((arrays, arrays_checksum))] = best else {
                continue;
            };
            println!(
                "lumped {label} N={segments} dt={}: {:.3} us/step {} ({:.3} us wall), {} steps, checksum {checksum:.16e}",
                p.solver_step,
                1e6 * fast.seconds / steps,
                fast.clock,
                1e6 * fast.wall / steps,
                steps
            );
            println!(
                "  per-node wind arrays (fast path off): {:.3} us/step {} ({:+.1} %), checksum {arrays_checksum:.16e}{}",
                1e6 * arrays.seconds / steps,
                arrays.clock,
                100.0 * (arrays.seconds / fast.seconds - 1.0),
                if arrays_checksum.to_bits() == checksum.to_bits() {
                    " (the same bits)"
                } else {
                    " (DIFFERENT BITS)"
                }
            );
        }
    }
    spatial_lines(&cases, t_end);
}
