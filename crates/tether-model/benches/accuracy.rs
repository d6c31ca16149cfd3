//! The accuracy contract at every communication step (docs/model.md §7.15, issue 30 item 2): for
//! each case and each communication step h, the pointwise error of what a master reads (top and
//! bottom tension, UAV position and velocity) against a converged reference, and the CPU time,
//! for the default integrator and for fixed-step RK4 at its stable step (halved until it meets
//! the contract, so the table shows the cheapest RK4 that does).
//!
//! `cargo bench -p tether-model --bench accuracy` prints a Markdown table (README's speed section
//! and docs/integrators.md §6 quote it). CPU time is the thread's ([`common::time_of`]), the least
//! of up to five repetitions within half a second. Under `cargo test` (no `--bench`) it runs one
//! shortened case as a smoke test. `ACCURACY_CASES=<text>` keeps the cases whose name holds it.

mod common;

use tether_model::numerics::math;
use tether_model::studies::{constant_inputs, run_sampled, PointwiseError, Sample};
use tether_model::{InputSignal, Inputs, IntegratorKind, OperatingPoint, Parameters, Preset};

/// The contract: tensions within this fraction of the reference's peak top tension (the sharp
/// gust's target of issue 30 is 1 %, [`Case::limit`]).
const CONTRACT: f64 = 5e-3;
/// The communication steps of the issue (s).
const STEPS: [f64; 7] = [10.0, 1.0, 0.5, 0.05, 0.01, 0.001, 0.0005];

struct Case {
    name: &'static str,
    params: Parameters,
    op: OperatingPoint,
    /// The inputs over the step starting at t (a prescribed rotor-speed law for the closed loop).
    inputs: fn(&OperatingPoint, f64) -> InputSignal,
    t_end: f64,
    /// The samples compared (s): every multiple of this that is a communication point.
    sample: f64,
    rk4_step: f64,
    reference_step: f64,
    /// The tension error the case must stay within, relative to the peak.
    limit: f64,
}

fn constant(op: &OperatingPoint, t: f64) -> InputSignal {
    constant_inputs(op)(t)
}

/// The closed loop's rotor speeds without its controller (docs/integrators.md §2): the hover
/// speed ±5 rad/s, a sinusoid held over each communication step, as a controller's output is.
fn rotor_law(op: &OperatingPoint, t: f64) -> InputSignal {
    let omega = op.rotor_speeds[0] + 5.0 * math::sin(0.5 * t);
    InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: [omega; 4],
        wind_direction: op.wind_direction,
        ..Default::default()
    })
}

fn cases(shorten: bool) -> Vec<Case> {
    let (base, base_op) = Preset::PaperBase.build();
    let suspended_op = Preset::Suspended.build().1;
    let t = |full: f64| if shorten { full.min(2.0) } else { full };
    let mut v = vec![Case {
        name: "base case N = 20",
        params: base.clone(),
        op: base_op,
        inputs: constant,
        t_end: t(20.0),
        sample: 0.5,
        rk4_step: 2.5e-3,
        reference_step: 2.5e-5,
        limit: CONTRACT,
    }];
    if shorten {
        return v;
    }
    v.push(Case {
        name: "base case N = 200",
        params: Parameters {
            lumped_segments: 200,
            ..base.clone()
        },
        op: base_op,
        inputs: constant,
        t_end: 20.0,
        sample: 0.5,
        rk4_step: 8.7e-4,
        reference_step: 1.0875e-4,
        limit: CONTRACT,
    });
    v.push(Case {
        name: "sharp gust (100 m/s over 0.05 s), tension at 2 s, 1 %",
        params: Parameters {
            gust_amplitude: 100.0,
            gust_period: 0.05,
            ..base.clone()
        },
        op: base_op,
        inputs: constant,
        t_end: 2.0,
        sample: 2.0,
        rk4_step: 2.5e-3,
        reference_step: 2.5e-5,
        limit: 1e-2,
    });
    v.push(Case {
        name: "closed loop (rotor speeds 482 ± 5 rad/s held per step, gust at 5 s)",
        params: Parameters {
            gust_start: 5.0,
            ..base.clone()
        },
        op: base_op,
        inputs: rotor_law,
        t_end: 20.0,
        sample: 0.5,
        rk4_step: 2.5e-3,
        reference_step: 2.5e-5,
        limit: CONTRACT,
    });
    v.push(Case {
        name: "turbulent (15 %, log profile, 555 rad/s)",
        params: Parameters {
            wind_profile: tether_model::params::WindProfile::Log,
            turbulence_intensity: 0.15,
            turbulence_seed: 7,
            gust_amplitude: 0.0,
            ..base
        },
        op: suspended_op,
        inputs: constant,
        t_end: 20.0,
        sample: 0.5,
        rk4_step: 2.5e-3,
        reference_step: 2.5e-5,
        limit: CONTRACT,
    });
    v
}

/// The samples of `case` at communication step `h` (those at multiples of max(h, sample)), with
/// the least CPU time of up to five repetitions.
fn run(case: &Case, p: &Parameters, h: f64, repeat: bool) -> (Vec<Sample>, f64) {
    let every = (case.sample.max(h) / h).round() as usize;
    let op = case.op;
    let inputs = |t: f64| (case.inputs)(&op, t);
    let (mut best, mut spent, mut result) = (f64::INFINITY, 0.0, None);
    let mut clock = "";
    for _ in 0..5 {
        let timing = common::time_of(|| {
            result = Some(
                run_sampled(p, &case.op, &inputs, case.t_end, h, every)
                    .unwrap()
                    .0,
            )
        });
        best = best.min(timing.seconds);
        spent += timing.seconds;
        clock = timing.clock;
        if !repeat || spent > 0.5 {
            break;
        }
    }
    CLOCK.with(|c| c.set(clock));
    (result.unwrap(), best)
}

thread_local! {
    /// The clock the CPU figures were read from ("CPU", or "wall-clock" where the OS gives none).
    static CLOCK: std::cell::Cell<&'static str> = const { std::cell::Cell::new("") };
}

/// The reference's samples at the times of `samples`.
fn error(reference: &[Sample], samples: &[Sample]) -> PointwiseError {
    PointwiseError::of(samples, reference)
}

fn main() {
    let bench = std::env::args().any(|a| a == "--bench");
    println!("| case | h (s) | default: tension error (% of peak) | position error (m) | velocity error (m/s) | default CPU | cheapest RK4 meeting the limit (step) | its error (%) | its CPU | default / RK4 CPU | contract met |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    // `ACCURACY_CASES=gust` runs the cases whose name contains it (side-by-side measurements)
    let only = std::env::var("ACCURACY_CASES").unwrap_or_default();
    for case in cases(!bench)
        .into_iter()
        .filter(|c| c.name.contains(only.as_str()))
    {
        let fine = Parameters {
            integrator: IntegratorKind::Rk4,
            solver_step: case.reference_step,
            ..case.params.clone()
        };
        let steps: Vec<f64> = if bench {
            STEPS.to_vec()
        } else {
            vec![0.5, 0.05]
        };
        for &h in steps.iter().filter(|&&h| h <= case.t_end) {
            // the reference at the same communication step: the closed loop's inputs are held
            // over each step, so each h is its own problem
            let (reference, _) = run(&case, &fine, h, false);
            let (samples, cpu) = run(&case, &case.params, h, bench);
            let e = error(&reference, &samples);
            let mut rk4_step = case.rk4_step;
            let (rk4_error, rk4_cpu) = loop {
                let q = Parameters {
                    integrator: IntegratorKind::Rk4,
                    solver_step: rk4_step,
                    ..case.params.clone()
                };
                let (s, c) = run(&case, &q, h, bench);
                let r = error(&reference, &s);
                if r.relative_tension() <= case.limit || rk4_step < case.rk4_step / 40.0 {
                    break (r, c);
                }
                rk4_step /= 2.0;
            };
            let met = e.relative_tension() <= case.limit;
            println!(
                "| {} | {h} | {:.3} % (at {} s) | {:.1e} | {:.1e} | {:.4} s | {rk4_step:.3e} s | {:.3} % | {rk4_cpu:.4} s | {:.2} | {} |",
                case.name,
                100.0 * e.relative_tension(),
                e.tension_time,
                e.position,
                e.velocity,
                cpu,
                100.0 * rk4_error.relative_tension(),
                cpu / rk4_cpu,
                if met { "yes" } else { "**no**" }
            );
        }
    }
    println!(
        "(times: {} time of the integrating thread)",
        CLOCK.with(|c| c.get())
    );
}
