//! Issue 6 through the shared library: input interpolation, output derivatives, directional
//! derivatives and the declared ModelStructure dependencies. Skipped while no tether model of this
//! build initializes.

use crate::common;

use common::uav::*;
use common::*;
use fmi_shell::FmuModel;
use std::ffi::c_void;
use std::ptr::null_mut;
use tethered_uav_fmu::TetheredUav;

const RAMP: f64 = 0.4; // m/s per s

/// Runs 0..`duration` with communication step `h` and wind 5 + RAMP·t, optionally telling the FMU
/// the input's derivative; returns (uav_x, top_tension) at every multiple of `every`.
fn ramp_run(
    case: &Case,
    h: f64,
    with_derivatives: bool,
    duration: f64,
    every: f64,
) -> Vec<[f64; 2]> {
    let fmu = uav_fmu();
    let inst = case.initialized(&fmu, "ramp", 0.0, None);
    let wind = vr("wind_speed");
    let steps = (duration / h).round() as usize;
    let per_sample = (every / h).round() as usize;
    let mut samples = Vec::new();
    for k in 0..steps {
        let t = k as f64 * h;
        assert_eq!(inst.set_real(&[wind], &[case.op.wind_speed + RAMP * t]), OK);
        if with_derivatives {
            assert_eq!(inst.set_input_derivatives(&[wind], &[1], &[RAMP]), OK);
        }
        assert_eq!(inst.do_step(t, h), OK, "{:?}", inst.take_log());
        if (k + 1) % per_sample == 0 {
            let (s, v) = inst.get_real(&[vr("uav_x"), vr("top_tension")]);
            assert_eq!(s, OK);
            samples.push([v[0], v[1]]);
        }
    }
    samples
}

fn max_error(a: &[[f64; 2]], b: &[[f64; 2]], i: usize) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x[i] - y[i]).abs())
        .fold(0.0, f64::max)
}

#[test]
fn input_derivatives_make_coarse_steps_match_the_solver_step_run() {
    let Some(mut case) = runnable_case() else {
        return;
    };
    // the integrator's error well below the interpolation's, which is what this compares: at the
    // default 1e-4 the tolerance alone leaves 1.7e-3 of the top tension between the two grids
    case.params.relative_tolerance = 1e-6;
    let (duration, coarse) = (6.0, 0.5);
    let solver_step = case.params.solver_step;
    let reference = ramp_run(&case, solver_step, true, duration, coarse);
    let with = ramp_run(&case, coarse, true, duration, coarse);
    let without = ramp_run(&case, coarse, false, duration, coarse);
    for (i, name) in ["uav_x", "top_tension"].iter().enumerate() {
        let (e_with, e_without) = (
            max_error(&with, &reference, i),
            max_error(&without, &reference, i),
        );
        eprintln!("{name}: error with derivatives {e_with:e}, without {e_without:e}");
        assert!(e_without > 0.0);
        assert!(
            e_with * 20.0 < e_without,
            "{name}: input derivatives must cut the error at least 20x: {e_with:e} vs {e_without:e}"
        );
    }
}

#[test]
fn output_derivatives_match_central_differences_of_the_trajectory() {
    for case in runnable_cases() {
        output_derivatives_match(&case);
    }
}

fn output_derivatives_match(case: &Case) {
    let fmu = uav_fmu();
    let inst = case.initialized(&fmu, "dy", 0.0, None);
    let outs = real_outputs();
    let vrs: Vec<u32> = outs.iter().map(|(v, _)| *v).collect();
    let delta = 1e-4;
    // Into the gust, where everything moves.
    let t = 2.0;
    let mut now = 0.0;
    while now < t - delta - 1e-12 {
        let h = (0.05f64).min(t - delta - now);
        assert_eq!(inst.do_step(now, h), OK);
        now += h;
    }
    let minus = outputs_of(&inst);
    assert_eq!(inst.do_step(now, delta), OK);
    let (s, derivative) = inst.output_derivatives(&vrs, &vec![1; vrs.len()]);
    assert_eq!(s, OK, "{:?}", inst.take_log());
    assert_eq!(inst.do_step(now + delta, delta), OK);
    let plus = outputs_of(&inst);
    for (k, (_, name)) in outs.iter().enumerate() {
        let central = (plus[k] - minus[k]) / (2.0 * delta);
        let scale = central.abs().max(derivative[k].abs()).max(1e-3);
        assert!(
            (derivative[k] - central).abs() <= 1e-4 * scale,
            "{:?} {name}: d/dt = {:e}, central difference {central:e}",
            case.params.tether_model,
            derivative[k]
        );
    }
    assert_eq!(
        inst.output_derivatives(&vrs[..1], &[2]).0,
        ERROR,
        "order 2 is not provided"
    );
    assert_eq!(inst.output_derivatives(&[vr("wind_speed")], &[1]).0, ERROR);
}

/// Outputs at the current state with input `j` moved by `d` (no step in between).
fn outputs_with_input(inst: &Instance, base: &[f64; 7], j: usize, d: f64) -> Vec<f64> {
    let mut u = *base;
    u[j] += d;
    assert_eq!(inst.set_real(&inputs(), &u), OK);
    outputs_of(inst)
}

#[test]
fn directional_derivatives_match_finite_differences_and_declared_dependencies() {
    let mut cases = runnable_cases();
    cases.push(rigid_body_case());
    let mut nonzero = Vec::new();
    for case in &cases {
        nonzero.extend(directional_derivatives_match(case));
    }
    if cases.len() == 3 {
        // Every declared feed-through is real in at least one of the three models.
        for v in TetheredUav::variables() {
            for d in &v.output_dependencies {
                assert!(
                    nonzero.contains(&(v.name, d.name)),
                    "{} is declared to depend on {} but does not in any model",
                    v.name,
                    d.name
                );
            }
        }
    }
}

/// Checks one case; returns the (output, input) pairs with a non-zero derivative.
fn directional_derivatives_match(case: &Case) -> Vec<(&'static str, &'static str)> {
    let mut nonzero = Vec::new();
    let fmu = uav_fmu();
    let inst = case.initialized(&fmu, "jac", 0.0, None);
    let mut t = 0.0;
    for _ in 0..20 {
        assert_eq!(inst.do_step(t, 0.1), OK);
        t += 0.1;
    }
    let mut saved: *mut c_void = null_mut();
    assert_eq!(inst.get_fmu_state(&mut saved), OK);
    let outs = real_outputs();
    let out_vrs: Vec<u32> = outs.iter().map(|(v, _)| *v).collect();
    let (_, base_vec) = inst.get_real(&inputs());
    let base: [f64; 7] = base_vec.try_into().unwrap();
    let table = TetheredUav::variables();
    let input_names = [
        "wind_speed",
        "rotor_speed_1",
        "rotor_speed_2",
        "rotor_speed_3",
        "rotor_speed_4",
        "vertical_wind_speed",
        "wind_direction",
    ];
    for (j, input) in input_names.iter().enumerate() {
        let (s, analytic) = inst.directional_derivative(&out_vrs, &[inputs()[j]], &[1.0]);
        assert_eq!(s, OK, "{:?}", inst.take_log());
        let eps = 1e-4 * base[j].abs().max(1.0);
        let yp = outputs_with_input(&inst, &base, j, eps);
        let ym = outputs_with_input(&inst, &base, j, -eps);
        assert_eq!(inst.set_fmu_state(saved), OK);
        for (k, (_, name)) in outs.iter().enumerate() {
            let fd = (yp[k] - ym[k]) / (2.0 * eps);
            let scale = fd.abs().max(analytic[k].abs());
            // plus the round-off of both differences (|y| ε / eps each): a derivative that is zero
            // in exact arithmetic (the quadratic drag of a vertical wind on a horizontal segment,
            // at W = 0) is noise of that size in both
            let roundoff = 8.0 * f64::EPSILON * yp[k].abs().max(ym[k].abs()) / eps;
            assert!(
                (analytic[k] - fd).abs() <= 1e-6 * scale.max(1e-9) + roundoff,
                "{:?} {:?} d{name}/d{input}: directional {:e}, finite difference {fd:e}",
                case.params.tether_model,
                case.params.uav_dynamics,
                analytic[k]
            );
            let declared = table
                .iter()
                .find(|v| v.name == *name)
                .unwrap()
                .output_dependencies
                .iter()
                .any(|d| d.name == *input);
            if analytic[k] != 0.0 {
                nonzero.push((*name, *input));
            }
            if !declared {
                assert_eq!(
                    analytic[k], 0.0,
                    "{name} is declared independent of {input}"
                );
                assert_eq!(yp[k], ym[k], "{name} is declared independent of {input}");
            }
        }
    }
    // Feed-through every model has: lift on every input, wind on the drag and total wind.
    let (_, dlift) = inst.directional_derivative(&[vr("lift")], &inputs(), &[1.0; 7]);
    assert!(dlift[0] != 0.0);
    let (_, dwind) =
        inst.directional_derivative(&[vr("total_wind_speed")], &[vr("wind_speed")], &[2.0]);
    assert!((dwind[0] - 2.0).abs() < 1e-9, "{dwind:?}");
    // Unknowns must be outputs, knowns inputs.
    assert_eq!(
        inst.directional_derivative(&[vr("wind_speed")], &[vr("wind_speed")], &[1.0])
            .0,
        ERROR
    );
    assert_eq!(
        inst.directional_derivative(&[vr("lift")], &[vr("uav_mass")], &[1.0])
            .0,
        ERROR
    );
    nonzero
}

/// An input derivative that would carry its input out of the declared range within the step makes
/// the FMU discard the step (a shorter one may be fine); the same derivative over a step that stays
/// in range is accepted.
#[test]
fn input_derivative_leaving_the_range_discards_the_step() {
    let case = runnable_case().unwrap();
    let fmu = uav_fmu();
    let rotor = vr("rotor_speed_1");
    // 482 rad/s falling at 1000 rad/s²: below 0 (the lower bound) after 0.482 s.
    let short = case.initialized(&fmu, "short", 0.0, None);
    assert_eq!(short.set_input_derivatives(&[rotor], &[1], &[-1000.0]), OK);
    assert_eq!(short.do_step(0.0, 0.1), OK, "{:?}", short.take_log());
    let long = case.initialized(&fmu, "long", 0.0, None);
    assert_eq!(long.set_input_derivatives(&[rotor], &[1], &[-1000.0]), OK);
    assert_eq!(long.do_step(0.0, 1.0), DISCARD);
    let log = long.take_log();
    assert!(
        log.iter()
            .any(|r| r.message.contains("rotor_speed_1") && r.message.contains("out of range")),
        "{log:?}"
    );
}

/// Input derivatives (before initialization): order 1 for inputs only, finite values only.
#[test]
fn input_derivatives_accept_order_1_for_inputs_only_and_finite_values() {
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "derivs", guid());
    let u = inputs();
    assert_eq!(
        inst.set_input_derivatives(&u, &[1; 7], &[0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
        OK
    );
    assert_eq!(inst.set_input_derivatives(&[u[0]], &[2], &[0.1]), ERROR);
    assert!(inst.logged("order 2") && inst.logged("order 1 only"));
    assert_eq!(
        inst.set_input_derivatives(&[u[0]], &[1], &[f64::NAN]),
        ERROR
    );
    assert_eq!(
        inst.set_input_derivatives(&[vr("cable_length")], &[1], &[1.0]),
        ERROR
    );
    assert!(inst.logged("cable_length is not an input"));
}

/// An input rate beyond 1e6 times the input's scale per second is refused, naming the input, its
/// value and the accepted range (a rate of 1e300 gave NaN output derivatives); a rate inside that
/// range is accepted, and the output derivatives stay linear in it all the way to its bound: the
/// input part of the probe is evaluated near the inputs' values, not 1e2 m/s away from them.
#[test]
fn input_rates_beyond_the_range_are_refused_and_output_derivatives_stay_linear_up_to_it() {
    let Some(case) = runnable_case() else { return };
    let fmu = uav_fmu();
    let inst = case.initialized(&fmu, "rates", 0.0, None);
    let wind = vr("wind_speed");
    assert_eq!(inst.set_input_derivatives(&[wind], &[1], &[1e300]), ERROR);
    let log = inst.take_log();
    let refusal = log
        .iter()
        .find(|r| r.message.contains("input derivative of wind_speed = 1e300"))
        .unwrap_or_else(|| panic!("{log:?}"));
    let (min, max) = match TetheredUav::variables()
        .iter()
        .find(|v| v.name == "wind_speed")
    {
        Some(v) => match v.kind {
            fmi_shell::variables::VariableType::Real { min, max, .. } => (min, max),
            _ => unreachable!("wind_speed is Real"),
        },
        None => panic!("no wind_speed"),
    };
    let largest = fmi_shell::variables::largest_input_rate(min, max);
    assert!(
        refusal
            .message
            .contains(&number_text::number(largest).to_string()),
        "{}",
        refusal.message
    );
    let outs = real_outputs();
    let vrs: Vec<u32> = outs.iter().map(|(v, _)| *v).collect();
    let derivatives_at = |rate: f64| {
        assert_eq!(inst.set_input_derivatives(&[wind], &[1], &[rate]), OK);
        let (s, d) = inst.output_derivatives(&vrs, &vec![1; vrs.len()]);
        assert_eq!(s, OK, "{:?}", inst.take_log());
        d
    };
    let at_rest = derivatives_at(0.0);
    let slow = derivatives_at(1.0);
    // The named fix: the bound itself is accepted.
    let fastest = derivatives_at(largest);
    for (k, (_, name)) in outs.iter().enumerate() {
        let per_unit_rate = slow[k] - at_rest[k];
        let predicted = at_rest[k] + largest * per_unit_rate;
        assert!(fastest[k].is_finite(), "{name}: {}", fastest[k]);
        assert!(
            (fastest[k] - predicted).abs() <= 1e-3 * predicted.abs().max(largest * 1e-6),
            "{name}: d/dt at the largest rate {:e}, linear prediction {predicted:e}",
            fastest[k]
        );
    }
}
