//! The accuracy contract of the default integrator (docs/model.md §7.15, Appendix A.16): what a
//! master reads at every communication point stays within 0.5 % of the peak top tension of a
//! converged run, whatever the communication step [C161], and the contract is what makes it so:
//! the same integrator without the axial forces in its error test (`integrator = bdf2` named)
//! breaks it at a co-simulation rate [C162]; a sharp gust that snaps the cable keeps its tension
//! within 1 % [C165].

use tether_model::studies::{constant_inputs, run_sampled, PointwiseError, Sample};
use tether_model::{IntegratorKind, Parameters, Preset};

/// The paper's base case (N = 20, 482 rad/s, the 6 m/s gust), sampled every 0.5 s to `t_end`
/// with communication steps `h`.
fn base_case(p: &Parameters, t_end: f64, h: f64) -> Vec<Sample> {
    let op = Preset::PaperBase.build().1;
    let every = (0.5 / h).round() as usize;
    run_sampled(p, &op, &constant_inputs(&op), t_end, h, every)
        .unwrap()
        .0
}

fn reference(t_end: f64) -> Vec<Sample> {
    let fine = Parameters {
        integrator: IntegratorKind::Rk4,
        solver_step: 1e-4,
        ..Preset::PaperBase.build().0
    };
    base_case(&fine, t_end, 0.5)
}

/// C161: at h = 0.5, 0.05 and 0.001 s (20 s; the last over the gust's first 5 s, where the
/// error is largest, to keep the suite lean) the default stays within 0.5 % of the peak at every
/// sample, and the UAV within 1 cm and 1 cm/s.
#[test]
fn c161_default_meets_the_contract_at_every_communication_step() {
    let p = Preset::PaperBase.build().0;
    assert_eq!(p.integrator, IntegratorKind::Automatic);
    let full = reference(20.0);
    for (h, t_end) in [(0.5, 20.0), (0.05, 20.0), (0.001, 5.0)] {
        let samples = base_case(&p, t_end, h);
        let e = PointwiseError::of(&samples, &full[..samples.len()]);
        let peak = full.iter().map(|s| s.tensions[0]).fold(0.0, f64::max);
        println!("h = {h}: {e:?}, peak {peak}");
        assert!(
            e.tension <= 5e-3 * peak,
            "h = {h}: tension off by {} N at t = {} s, {:.3} % of the peak {peak} N",
            e.tension,
            e.tension_time,
            100.0 * e.tension / peak
        );
        assert!(e.position < 0.01 && e.velocity < 0.01, "h = {h}: {e:?}");
    }
}

/// C162: at h = 0.05 s the state norm alone (`integrator = bdf2`, the same method without the
/// contract) misses the tension by more than the contract allows: the axial forces' term is what
/// holds it.
#[test]
fn c162_without_the_force_term_the_same_method_breaks_the_contract() {
    let p = Parameters {
        integrator: IntegratorKind::Bdf2,
        ..Preset::PaperBase.build().0
    };
    let full = reference(20.0);
    let samples = base_case(&p, 20.0, 0.05);
    let e = PointwiseError::of(&samples, &full);
    let peak = full.iter().map(|s| s.tensions[0]).fold(0.0, f64::max);
    assert!(e.tension > 5e-3 * peak, "{e:?}");
}

/// C164 (issue 29 item 6): the edges of the communication step with the adaptive default. A span
/// below its smallest step (h = 5e-324 s at t = 0) is one RK4 step and changes nothing beyond
/// rounding; a day in one call runs; a mean wind raised mid-run past the turbulence grid's bound
/// turbulence_sample_period ≤ L_u / (20 |V|) is refused naming it, with the state restored.
#[test]
fn c164_tiny_and_huge_steps_run_and_input_dependent_bounds_are_checked_mid_run() {
    let (p, op) = Preset::PaperBase.build();
    let inputs = constant_inputs(&op)(0.0);
    let mut sim = tether_model::build_simulation(&p, &op, 0.0).unwrap();
    let x0 = sim.state().to_vec();
    sim.advance(5e-324, &inputs).unwrap();
    assert_eq!(sim.time(), 5e-324);
    let moved = sim
        .state()
        .iter()
        .zip(&x0)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(moved < 1e-12, "{moved}");
    sim.advance(86_400.0, &inputs).unwrap();
    assert_eq!(sim.time(), 86_400.0);

    let turbulent = Parameters {
        turbulence_intensity: 0.1,
        // a coarse grid, so that the bound (7.5 m/s) is inside the wind's range
        turbulence_sample_period: 1.0,
        gust_amplitude: 0.0,
        ..p
    };
    let mut sim = tether_model::build_simulation(&turbulent, &op, 0.0).unwrap();
    sim.advance(1.0, &inputs).unwrap();
    let bound = turbulent.turbulence_length_scale / (20.0 * turbulent.turbulence_sample_period);
    let mut strong = inputs;
    strong.value.wind_speed = 1.5 * bound;
    let err = sim.advance(2.0, &strong).unwrap_err().to_string();
    assert!(err.contains("turbulence_sample_period"), "{err}");
    assert_eq!(sim.time(), 1.0);
    strong.value.wind_speed = 0.9 * bound;
    sim.advance(2.0, &strong).unwrap();
}

/// C165 (issue 30 item 1): the sharp gust (100 m/s over 0.05 s), whose cable snaps slack and taut
/// some 300 times in 2 s, keeps `top_tension` and `bottom_tension` at 2 s within 1 % (of the
/// converged top tension) of a converged run (RK4 at 2.5e-5 s, computed here) at communication
/// steps of 0.01 and 0.0005 s, where the rule by rate
/// and BDF2 alone missed it by 3.5 % and 10 %: the snapping regime (docs/model.md §7.15). The
/// same run with `integrator = bdf2` named (no contract) misses it, so the check can fail.
#[test]
fn c165_sharp_gust_tension_within_one_percent_at_fine_and_coarse_steps() {
    let (base, op) = Preset::PaperBase.build();
    let gust = Parameters {
        gust_amplitude: 100.0,
        gust_period: 0.05,
        ..base
    };
    // both tensions at 2 s: `top_tension` and `bottom_tension`
    let tensions_at_2s = |p: &Parameters, h: f64| {
        let every = (2.0 / h).round() as usize;
        let (s, _) = run_sampled(p, &op, &constant_inputs(&op), 2.0, h, every).unwrap();
        let last = s.last().unwrap();
        assert!((last.time - 2.0).abs() < 1e-9);
        last.tensions
    };
    let tension_at_2s = |p: &Parameters, h: f64| tensions_at_2s(p, h)[0];
    let fine = Parameters {
        integrator: IntegratorKind::Rk4,
        solver_step: 2.5e-5,
        ..gust.clone()
    };
    let converged = tensions_at_2s(&fine, 0.01);
    assert!(converged[0] > 40.0 && converged[0] < 48.0, "{converged:?}");
    for h in [0.01, 0.0005] {
        let t = tensions_at_2s(&gust, h);
        println!("h = {h}: {t:?} N against {converged:?} N");
        // each tension within 1 % of the converged top tension (the contract's scale, the
        // peak it is stated against)
        for (k, name) in ["top_tension", "bottom_tension"].iter().enumerate() {
            assert!(
                (t[k] - converged[k]).abs() <= 1e-2 * converged[0],
                "h = {h}: {name}(2 s) = {} N against the converged {} N, {:.2} % of {} N off",
                t[k],
                converged[k],
                100.0 * (t[k] - converged[k]).abs() / converged[0],
                converged[0]
            );
        }
    }
    let converged = converged[0];
    let named = Parameters {
        integrator: IntegratorKind::Bdf2,
        ..gust
    };
    let t = tension_at_2s(&named, 0.01);
    assert!(
        (t - converged).abs() > 1e-2 * converged,
        "{t} vs {converged}"
    );
}
