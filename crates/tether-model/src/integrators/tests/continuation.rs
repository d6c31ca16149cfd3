//! Checks C53, C88 and C90 of docs/model.md (§7.4): what carries across communication points —
//! the integrator state restores a run bit for bit, BDF2's history is restored after a failed call
//! and dropped with a new state or where the inputs jump, the attempt budget, and the rounding of
//! the communication points.

use super::*;

/// C53: a simulation rebuilt from the state and the integrator state continues bit for bit like
/// the original (what FMU-state serialization relies on), for every adaptive integrator (the
/// automatic rule gives the Galerkin model ESDIRK, the lumped one BDF2, whose history is part of
/// the state; C85: ESDIRK on the chain too, and Dormand–Prince; C87: BDF2 on the modes, TR-BDF2).
#[test]
fn integrator_state_restores_the_run_bit_for_bit() {
    for (model, integrator) in [
        (TetherKind::Galerkin, IntegratorKind::Automatic),
        (TetherKind::Lumped, IntegratorKind::Automatic),
        (TetherKind::Galerkin, IntegratorKind::Dopri5),
        (TetherKind::Lumped, IntegratorKind::Esdirk),
        (TetherKind::Lumped, IntegratorKind::TrBdf2),
        (TetherKind::Galerkin, IntegratorKind::Bdf2),
    ] {
        let (mut p, op) = Preset::Suspended.build();
        p.tether_model = model;
        p.integrator = integrator;
        let mut original = build_simulation(&p, &op, 0.0).unwrap();
        original.advance(4.0, &inputs(&op)).unwrap();
        let saved = original.integrator_state();
        assert!(!saved.is_empty());
        let mut copy = build_simulation(&p, &op, 0.0).unwrap();
        copy.set_state(original.time(), original.state()).unwrap();
        copy.set_integrator_state(&saved).unwrap();
        for k in 1..=10 {
            let t = 4.0 + 0.7 * k as f64;
            original.advance(t, &inputs(&op)).unwrap();
            copy.advance(t, &inputs(&op)).unwrap();
        }
        if (model, integrator) == (TetherKind::Lumped, IntegratorKind::TrBdf2) {
            // the case C69 needs: the factorization kept is not the one the next step would make
            let (next, factored_for) = (saved[0], saved[3]);
            assert!(
                factored_for > 0.0 && factored_for != next * crate::integrators::trbdf2::D,
                "{saved:?}"
            );
        }
        let bits = |s: &[f64]| s.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(original.state()),
            bits(copy.state()),
            "{model:?} {integrator:?}"
        );
        // a state of the wrong shape is refused, naming what is wrong
        let err = copy.set_integrator_state(&saved[..1]).unwrap_err();
        assert!(err.to_string().contains("integrator state"), "{err}");
    }
}

/// docs/model.md §7.4: an adaptive call has a bounded budget of attempts. A restored state that
/// changes fast but finitely made one 0.05 s step of the fuzzer crawl for more than ten minutes;
/// the budget refuses such a call with the state restored, and the named fix, shorter
/// communication steps (each with its own budget), goes on.
#[test]
fn a_state_that_changes_too_fast_exhausts_the_attempt_budget_and_is_restored() {
    let (p, op) = Preset::Suspended.build();
    assert_eq!(p.tether_model, TetherKind::Lumped);
    let mut sim = build_simulation(&p, &op, 0.0).unwrap();
    let mut wild = sim.state().to_vec();
    let half = wild.len() / 2;
    for (k, v) in wild[half..].iter_mut().enumerate() {
        *v += if k % 2 == 0 { 400.0 } else { -400.0 };
    }
    sim.set_state(0.0, &wild).unwrap();
    // about 630 attempts reach t = 0.05 s from this state: a budget of 10 + 100 per 0.05 s does not
    sim.limit_attempts(10, 100);
    let err = sim.advance(0.05, &inputs(&op)).unwrap_err().to_string();
    assert!(err.contains("made 110 attempts"), "{err}");
    let stats = sim.stats();
    assert_eq!(stats.accepted_steps + stats.rejected_steps, 110, "{err}");
    let bits = |s: &[f64]| s.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(sim.state()), bits(&wild), "the state is restored");
    assert_eq!(sim.time(), 0.0);
    let mut t = 0.0;
    while t < 0.05 - 1e-12 {
        t += 0.001;
        sim.advance(t, &inputs(&op))
            .unwrap_or_else(|e| panic!("at {t}: {e}"));
    }
    assert!(sim.state().iter().all(|v| v.is_finite()));
}

/// C88: BDF2's history (x_{n−1}, h_n, f_n) carries across communication points and is part of
/// the integrator state; a call that fails returns it to the call's start with the state, so
/// the run then goes on bit for bit as if the call had not been made; a state set from outside
/// or a tunable parameter set during the run drops it (the next step is a TR-BDF2 step, from x_n
/// alone).
#[test]
fn bdf2_history_is_restored_after_a_failed_call_and_dropped_with_a_new_state() {
    let (mut p, op) = Preset::Suspended.build();
    p.lumped_segments = 20;
    p.integrator = IntegratorKind::Bdf2;
    let mut sim = build_simulation(&p, &op, 0.0).unwrap();
    for k in 1..=20 {
        sim.advance(0.05 * k as f64, &inputs(&op)).unwrap();
    }
    let history_step = |s: &Simulation<_>| {
        let v = s.integrator_state();
        v[v.len() - 1 - 2 * s.state().len()]
    };
    assert!(
        history_step(&sim) > 0.0,
        "BDF2 has a history after 20 calls"
    );
    let mut untouched = sim.clone();
    let before = (sim.state().to_vec(), sim.integrator_state());
    // a budget of no attempt cannot reach the end of a call
    sim.limit_attempts(0, 0);
    assert!(sim.advance(1.5, &inputs(&op)).is_err());
    let bits = |s: &[f64]| s.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(sim.state()), bits(&before.0));
    assert_eq!(bits(&sim.integrator_state()), bits(&before.1));
    sim.limit_attempts(
        crate::simulation::ADAPTIVE_ATTEMPTS_PER_CALL,
        crate::simulation::ADAPTIVE_ATTEMPTS_PER_INTERVAL,
    );
    let mut restarted = sim.clone();
    for k in 21..=40 {
        sim.advance(0.05 * k as f64, &inputs(&op)).unwrap();
        untouched.advance(0.05 * k as f64, &inputs(&op)).unwrap();
    }
    assert_eq!(bits(sim.state()), bits(untouched.state()));
    // a tunable parameter changes f: the history is of the former f
    let mut retuned = restarted.clone();
    assert!(history_step(&retuned) > 0.0);
    retuned.restart_from_current_state();
    assert_eq!(history_step(&retuned), 0.0);
    // the same state set from outside: no history, a different (self-started) but close run
    let (t, x) = (restarted.time(), restarted.state().to_vec());
    restarted.set_state(t, &x).unwrap();
    assert_eq!(history_step(&restarted), 0.0);
    for k in 21..=40 {
        restarted.advance(0.05 * k as f64, &inputs(&op)).unwrap();
    }
    assert_ne!(bits(restarted.state()), bits(untouched.state()));
    let scale = untouched
        .state()
        .iter()
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    let worst = restarted
        .state()
        .iter()
        .zip(untouched.state())
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(worst < 1e3 * p.relative_tolerance * scale, "{worst:e}");
}

/// C90: masters round the communication points differently (t = k·h, t += h, integer
/// nanoseconds); an ulp there must not switch an adaptive method's decisions. On the closed
/// loop's grounded cable (N = 20, 0.01 s exchanges, 60 s) BDF2 once switched between its
/// multistep and its starting step at the ratio 2 that a halved communication step makes
/// exactly, and the two roundings differed by 6e-4 of the top tension; every adaptive method now
/// stays within 1e-6.
#[test]
fn rounding_of_the_communication_points_does_not_switch_the_method() {
    let (mut p, mut op) = Preset::PaperBase.build();
    op.rotor_speeds = [482.0; 4];
    p.gust_start = 5.0;
    for integrator in [IntegratorKind::Automatic, IntegratorKind::TrBdf2] {
        p.integrator = integrator;
        let mut exact = build_simulation(&p, &op, 0.0).unwrap();
        let mut summed = build_simulation(&p, &op, 0.0).unwrap();
        let (mut t, mut worst) = (0.0, 0.0_f64);
        let mut rounded_apart = false;
        for k in 1..=6000 {
            t += 0.01;
            rounded_apart |= t != k as f64 * 0.01;
            exact.advance(k as f64 * 0.01, &inputs(&op)).unwrap();
            summed.advance(t, &inputs(&op)).unwrap();
            let a = exact.outputs(&inputs(&op)).top_tension;
            let b = summed.outputs(&inputs(&op)).top_tension;
            worst = worst.max(((a - b) / a).abs());
        }
        assert!(rounded_apart, "the two grids differ");
        assert!(worst < 1e-6, "{integrator:?}: {worst:e}");
    }
}

/// C91: an input step at a communication point is a kink of the solution, across which BDF2's
/// history would make it first order: its error estimate, seeing the kink, cut the step by orders
/// of magnitude (at t = 1e9 s, where the smallest step is 1e-3 s, the fuzzer's rotor-speed jump
/// from 482 to 555 rad/s ended the call with a domain error). Where the inputs or their rates
/// change, the call starts with a TR-BDF2 step; where they continue, the history carries on.
#[test]
fn bdf2_starts_anew_where_the_inputs_jump() {
    let (mut p, op) = (Parameters::default(), crate::OperatingPoint::default());
    p.integrator = IntegratorKind::Bdf2;
    let jumped = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: [555.0; 4],
        ..Default::default()
    });
    for start in [0.0, 1e9] {
        let mut sim = build_simulation(&p, &op, start).unwrap();
        sim.advance(start + 0.03125, &inputs(&op)).unwrap();
        let before = sim.stats();
        sim.advance(start + 0.046875, &jumped)
            .unwrap_or_else(|e| panic!("start {start}: {e}"));
        let after = sim.stats();
        let attempts = after.accepted_steps + after.rejected_steps
            - before.accepted_steps
            - before.rejected_steps;
        assert!(
            attempts <= 6,
            "start {start}: {attempts} attempts, {after:?}"
        );
    }
}
