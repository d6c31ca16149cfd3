//! Checks of the planar models with lagging motors (docs/model.md §16.8, Appendix A.10: C200–C203).

use super::MOTORS;
use crate::integrators::chain::ChainJacobian;
use crate::integrators::dense::DenseJacobian;
use crate::numerics::math;
use crate::params::{IntegratorKind, OperatingPoint, Parameters, Preset, TetherKind};
use crate::rotor::MotorLag;
use crate::system::TetherSystem;
use crate::{build_simulation, AnyTether, InputSignal, Inputs};

/// The suspended case (Table 1 at 555 rad/s, the cable clear of the ground) on `tether`.
fn suspended(tether: TetherKind) -> (Parameters, OperatingPoint) {
    let (p, op) = Preset::Suspended.build();
    (
        Parameters {
            tether_model: tether,
            ..p
        },
        op,
    )
}

fn commands(op: &OperatingPoint, speeds: [f64; 4]) -> Inputs {
    Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: speeds,
        ..Default::default()
    }
}

/// The step response Ω(t) = cmd + (Ω0 − cmd) e^{−t/τ}, rotor by rotor, against what `p` on `op`
/// gives at `times`: the largest error relative to the step |cmd − Ω0|.
fn step_error(p: &Parameters, op: &OperatingPoint, speeds: [f64; 4], times: &[f64]) -> f64 {
    let mut sim = build_simulation(p, op, 0.0).unwrap();
    let u = InputSignal::constant(commands(op, speeds));
    let tau = p.motor_time_constant;
    let mut worst = 0.0f64;
    for &t in times {
        sim.advance(t, &u).unwrap();
        let out = sim.outputs(&u);
        for (i, &command) in speeds.iter().enumerate() {
            let start = op.rotor_speeds[i];
            let expect = command + (start - command) * math::exp(-t / tau);
            let error = (out.rotor_speed_actual[i] - expect).abs() / (command - start).abs();
            worst = worst.max(error);
        }
    }
    worst
}

const TIMES: [f64; 5] = [0.005, 0.02, 0.05, 0.1, 0.2];

/// C200: a command step gives the exponential with the given time constant to 1e-9 of the step,
/// on the lumped and the Galerkin tether, with eq (16) and blade-element rotors (RK4 at τ/200,
/// whose error on the lag is (h/τ)⁴/120 per unit time, 1e-11 here): each rotor its own step. The
/// lag adds 8 state values (the angles and the speeds), and τ = 0 builds the planar model alone.
#[test]
fn c200_a_command_step_is_the_exponential() {
    let speeds = [575.0, 540.0, 560.0, 555.5];
    for tether in [TetherKind::Lumped, TetherKind::Galerkin] {
        for rotor_model in [
            crate::params::RotorModel::MomentumEq16,
            crate::params::RotorModel::BladeElement,
        ] {
            let (p0, op) = suspended(tether);
            let instantaneous = Parameters {
                integrator: IntegratorKind::Rk4,
                solver_step: 0.00025,
                rotor_model,
                ..p0
            };
            let lagging = Parameters {
                motor_time_constant: 0.05,
                ..instantaneous.clone()
            };
            let plain = AnyTether::new(&instantaneous, &op).unwrap();
            assert!(matches!(
                plain,
                AnyTether::Lumped(_) | AnyTether::Galerkin(_)
            ));
            let lagged = AnyTether::new(&lagging, &op).unwrap();
            assert_eq!(lagged.state_len(), plain.state_len() + 8);
            let error = step_error(&lagging, &op, speeds, &TIMES);
            eprintln!("C200 {tether:?} {rotor_model:?}: largest error {error:.2e} of the step");
            assert!(error < 1e-9, "{tether:?} {rotor_model:?}: {error:e}");
        }
    }
}

/// C201: every integrator each planar model accepts integrates the motor states: the adaptive
/// ones converge on the step response as the tolerance tightens (at `relative_tolerance` 1e-8
/// within 1e-4 of the step and at least 10 times closer than at 1e-6; measured 1.6e-8 for
/// Dopri5, 7e-7 for ESDIRK, 1.6e-5–3e-5 for the second-order TR-BDF2 and BDF2, the same with the
/// chain's and the dense Jacobian), RK4 at 0.5 ms is within 1e-9; the lumped chain's implicit integrators run on their chain Jacobian closed by the motors
/// (the automatic integrator stays BDF2).
#[test]
fn c201_every_integrator_handles_the_motor_states() {
    let speeds = [575.0, 540.0, 560.0, 555.5];
    for tether in [TetherKind::Lumped, TetherKind::Galerkin] {
        let (p0, op) = suspended(tether);
        for kind in [
            IntegratorKind::Automatic,
            IntegratorKind::Rk4,
            IntegratorKind::Dopri5,
            IntegratorKind::TrBdf2,
            IntegratorKind::Esdirk,
            IntegratorKind::Bdf2,
        ] {
            if kind == IntegratorKind::TrBdf2 && tether == TetherKind::Galerkin {
                continue; // refused on the Galerkin model, lag or none
            }
            let at = |rtol: f64| {
                let p = Parameters {
                    integrator: kind,
                    relative_tolerance: rtol,
                    solver_step: 0.0005,
                    motor_time_constant: 0.03,
                    ..p0.clone()
                };
                let sim = build_simulation(&p, &op, 0.0).unwrap();
                if tether == TetherKind::Lumped && kind == IntegratorKind::Automatic {
                    assert_eq!(sim.method(), crate::integrators::Method::Bdf2);
                }
                step_error(&p, &op, speeds, &TIMES)
            };
            let (loose, tight) = (at(1e-6), at(1e-8));
            eprintln!("C201 {tether:?} {kind:?}: error {loose:.2e} at 1e-6, {tight:.2e} at 1e-8");
            if kind == IntegratorKind::Rk4 {
                assert!(tight < 1e-9, "{tether:?}: {tight:e}");
            } else {
                assert!(tight < 1e-4, "{tether:?} {kind:?}: {tight:e}");
                assert!(
                    tight < 0.1 * loose,
                    "{tether:?} {kind:?}: {loose:e} {tight:e}"
                );
            }
        }
    }
}

/// C202: the lumped chain's Newton matrix with the motors' border is the whole system's: a solve
/// of M y = b by the chain's O(N) elimination (module docs of `integrators::chain`) equals the
/// dense LU of M from forward differences of every column of f, to 1e-6 relative (the two
/// Jacobians differ by their difference steps), with the motors mid-lag; the Jacobian's values
/// (the FMU state's part) restore to the same solve bit for bit.
#[test]
fn c202_the_chain_jacobian_carries_the_motors() {
    let (p0, op) = suspended(TetherKind::Lumped);
    let p = Parameters {
        motor_time_constant: 0.03,
        lumped_segments: 6,
        ..p0
    };
    let mut sys = AnyTether::new(&p, &op).unwrap();
    let n = sys.chain_nodes().unwrap();
    assert_eq!(sys.chain_motors(), MOTORS);
    let mut x = vec![0.0; sys.state_len()];
    sys.initial_state(&mut x);
    let half = x.len() / 2;
    for j in 0..MOTORS {
        x[half + 2 * n + j] = 520.0 + 10.0 * j as f64; // mid-lag, below the commands
    }
    let inputs = InputSignal::constant(commands(&op, [555.0, 560.0, 565.0, 570.0]));
    let mut chain = ChainJacobian::new(n, MOTORS);
    let evaluations = chain.evaluate(&mut sys, 0.0, &x, &inputs);
    assert_eq!(
        evaluations,
        2 + MOTORS as u64,
        "own Jacobian, f, one per motor"
    );
    let mut dense = DenseJacobian::new(half);
    dense.evaluate(&mut sys, 0.0, &x, &inputs);
    let hg = 0.01;
    assert!(chain.factor(hg) && dense.factor(hg));
    let b: Vec<f64> = (0..half).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
    let (mut by_chain, mut by_dense) = (b.clone(), b.clone());
    chain.solve(&mut by_chain);
    dense.solve(&mut by_dense);
    let scale = by_dense.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for (i, (c, d)) in by_chain.iter().zip(&by_dense).enumerate() {
        assert!((c - d).abs() <= 1e-6 * scale, "{i}: {c} vs {d}");
    }
    // the speeds' part of the solve is b_Ω/(1 + hγ/τ): the lag's own rate
    for j in 0..MOTORS {
        let k = 2 * n + j;
        let expect = b[k] / (1.0 + hg / p.motor_time_constant);
        assert!((by_chain[k] - expect).abs() < 1e-6 * expect.abs(), "{j}");
    }
    let mut restored = ChainJacobian::new(n, MOTORS);
    assert!(restored.set_values(&chain.values()));
    assert!(!restored.set_values(&chain.values()[1..]));
    assert!(restored.factor(hg));
    let mut again = b.clone();
    restored.solve(&mut again);
    assert_eq!(again, by_chain);
}

/// C203: with `motor_max_acceleration` α the speed ramps at α while the lag asks for more
/// (|cmd − Ω| > α τ), then follows the exponential: the lumped and the Galerkin model give
/// [`MotorLag::advance`]'s exact course, the ramp Ω0 + α t to 1e-9 of the step and the whole
/// course to 1e-6 (RK4 meets the kink inside a step).
#[test]
fn c203_the_acceleration_limit_gives_a_ramp_of_the_stated_slope() {
    for tether in [TetherKind::Lumped, TetherKind::Galerkin] {
        let (p0, op) = suspended(tether);
        let p = Parameters {
            integrator: IntegratorKind::Rk4,
            solver_step: 0.00025,
            motor_time_constant: 0.03,
            motor_max_acceleration: 1000.0,
            ..p0
        };
        let lag = MotorLag::from_params(&p);
        let command = [615.0, 495.0, 555.0 + 40.0, 555.0 - 20.0];
        let mut sim = build_simulation(&p, &op, 0.0).unwrap();
        let u = InputSignal::constant(commands(&op, command));
        // rotor 1: 60 rad/s up, ramps for (60 − 30)/1000 = 0.03 s; rotor 4: 20 rad/s, never
        for (t, on_ramp) in [(0.01, true), (0.025, true), (0.05, false), (0.15, false)] {
            sim.advance(t, &u).unwrap();
            let out = sim.outputs(&u);
            for (i, &cmd) in command.iter().enumerate() {
                let start = op.rotor_speeds[i];
                let step = (cmd - start).abs();
                let exact = lag.advance(start, cmd, t);
                let error = (out.rotor_speed_actual[i] - exact).abs() / step;
                let ramping = step - 1000.0 * t > 30.0;
                if on_ramp && ramping {
                    let ramp = start + (cmd - start).signum() * 1000.0 * t;
                    assert!(
                        (out.rotor_speed_actual[i] - ramp).abs() <= 1e-9 * step,
                        "{tether:?} rotor {}, t = {t}: {} vs the ramp {ramp}",
                        i + 1,
                        out.rotor_speed_actual[i]
                    );
                }
                assert!(
                    error < 1e-6,
                    "{tether:?} rotor {}, t = {t}: {error:e}",
                    i + 1
                );
            }
        }
    }
}

/// A lagging motor's RK4 step beyond its real-axis stability is refused naming `solver_step`,
/// with fixes that each build; the adaptive integrators are not held to it.
#[test]
fn rk4_beyond_the_motor_stability_is_refused() {
    let (p0, op) = suspended(TetherKind::Lumped);
    let p = Parameters {
        integrator: IntegratorKind::Rk4,
        solver_step: 0.0025,
        motor_time_constant: 0.0005,
        ..p0
    };
    let e = AnyTether::new(&p, &op).map(|_| ()).unwrap_err();
    let crate::ModelError::Parameter(pe) = &e else {
        panic!("{e}")
    };
    assert_eq!(pe.name, "solver_step", "{e}");
    assert!(pe.allowed.contains("motor_time_constant"), "{e}");
    assert_eq!(pe.fixes.len(), 3, "{e}");
    for fix in &pe.fixes {
        let (mut q, mut o) = (p.clone(), op);
        fix.apply(&mut q, &mut o).unwrap();
        AnyTether::new(&q, &o).unwrap_or_else(|e| panic!("{fix}: {e}"));
    }
}
