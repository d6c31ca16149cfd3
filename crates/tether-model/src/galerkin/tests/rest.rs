//! Checks C4 and C19 of docs/model.md (§5.5, §5.6): the static state is a rest of the discrete
//! dynamics and its tensions are the statics; the cable position, and the refusals of unphysical
//! statics, unstable steps and non-finite states.

use super::*;
use crate::numerics::math;

#[test]
fn c4_discrete_static_residual() {
    for (p, op) in [base(), tunnel()] {
        for n in [1, 2, 8] {
            let mut p = p.clone();
            p.galerkin_modes = n;
            let mut g = GalerkinSystem::new(&p, &op).unwrap();
            let r = norm(&g.static_residual());
            let qg = norm(g.gravity_force());
            assert!(
                r < 1e-6 * qg,
                "n = {n}: residual {r:.3e} against |Q_g| = {qg:.3e}"
            );
        }
    }
}

#[test]
fn c19_tension_recovery_at_rest() {
    for (mut p, op) in [base(), tunnel()] {
        p.galerkin_modes = 4;
        let mut g = GalerkinSystem::new(&p, &op).unwrap();
        let x = vec![0.0; g.state_len()];
        let u = Inputs {
            wind_speed: op.wind_speed,
            rotor_speeds: op.rotor_speeds,
            ..Default::default()
        };
        let t = p.gust_start - 1.0;
        let o = g.outputs(t, &x, &u);
        let s = *g.statics();
        // exact up to m ü(l) from the static residual (~1e-8 N)
        assert!(
            rel(o.top_tension, s.top_tension) < 1e-8,
            "{} vs {}",
            o.top_tension,
            s.top_tension
        );
        assert!(
            rel(o.bottom_tension, s.bottom_tension) < 1e-5,
            "{} vs {}",
            o.bottom_tension,
            s.bottom_tension
        );
        assert!(rel(g.strain_tension(&x, p.cable_length), s.top_tension) < 1e-12);
        assert!(rel(g.strain_tension(&x, 0.0), s.bottom_tension) < 1e-12);
        // the other outputs at rest
        assert_eq!(
            (o.uav_tangential_displacement, o.uav_normal_displacement),
            (0.0, 0.0)
        );
        assert!((o.uav_x - s.uav_x).abs() < 1e-12 && (o.uav_y - s.uav_y).abs() < 1e-12);
        assert_eq!(
            (o.uav_vx, o.uav_vy, o.cable_on_ground_length),
            (0.0, 0.0, 0.0)
        );
        assert!(
            (o.cable_lowest_height - s.lowest_height).abs() < 1e-9,
            "{} vs {}",
            o.cable_lowest_height,
            s.lowest_height
        );
        assert!(o.min_axial_force > 0.0 && !o.cable_slack);
        assert_eq!(o.total_wind_speed, op.wind_speed);
        assert!(rel(o.lift, g.static_solution().lift()) < 1e-14);
        assert!(rel(o.uav_drag, g.static_solution().uav_drag()) < 1e-14);
        let top = g.cable_position(&x, p.cable_length);
        assert!((top[0] - s.uav_x).abs() < 1e-9 && (top[1] - s.uav_y).abs() < 1e-9);
        assert_eq!(g.cable_displacement(&x, 50.0), [0.0, 0.0]);
        g.check_state(0.0, &x).unwrap();
    }
}

#[test]
fn cable_position_follows_the_modes() {
    let (mut p, op) = base();
    p.galerkin_modes = 3;
    let g = GalerkinSystem::new(&p, &op).unwrap();
    let x = state(3, 7, 0.01, 2.0, 0.0);
    for s in [0.0, 33.0, 117.0, 200.0] {
        let [u1, u2] = g.cable_displacement(&x, s);
        let pt = g.static_solution().at(s);
        let pos = g.cable_position(&x, s);
        let (sn, cs) = math::sin_cos(pt.angle);
        assert!((pos[0] - (pt.x + u1 * cs - u2 * sn)).abs() < 1e-12);
        assert!((pos[1] - (pt.y + u1 * sn + u2 * cs)).abs() < 1e-12);
        if s == 0.0 {
            assert_eq!([u1, u2], [0.0, 0.0]);
        }
    }
    let mut o = g.clone();
    let u = Inputs {
        wind_speed: 5.0,
        rotor_speeds: [482.0; 4],
        ..Default::default()
    };
    let out = o.outputs(0.0, &x, &u);
    let [u1l, u2l] = g.cable_displacement(&x, p.cable_length);
    assert!((out.uav_tangential_displacement - u1l).abs() < 1e-12);
    assert!((out.uav_normal_displacement - u2l).abs() < 1e-12);
}

#[test]
fn unphysical_statics_are_refused_with_the_fix() {
    let (mut p, op) = base();
    p.allow_unphysical_statics = false;
    match GalerkinSystem::new(&p, &op) {
        Err(ModelError::Unphysical(refusal)) => {
            let m = refusal.to_string();
            assert!(m.contains("-62.93") && m.contains("-20.74"), "{m}");
            assert!(m.contains("549 rad/s"), "{m}");
            assert!(m.contains("set tether_model = 1 (lumped)"), "{m}");
        }
        other => panic!("expected Unphysical, got {other:?}"),
    }
    // the trimmed speed builds
    let op2 = OperatingPoint {
        rotor_speeds: [549.0; 4],
        ..op
    };
    assert!(GalerkinSystem::new(&p, &op2).unwrap().statics().physical);
}

#[test]
fn unstable_step_is_a_parameter_error() {
    let (mut p, op) = tunnel();
    p.galerkin_modes = 16;
    // the adaptive integrators choose their own step: no limit on solver_step (docs/model.md §7.4)
    assert!(GalerkinSystem::new(&p, &op).is_ok());
    p.integrator = crate::IntegratorKind::Rk4;
    match GalerkinSystem::new(&p, &op) {
        Err(ModelError::Parameter(e)) => {
            assert_eq!(e.name, "solver_step");
            assert!(e.allowed.contains("<="), "{}", e.allowed);
        }
        other => panic!("expected a solver_step error, got {other:?}"),
    }
    p.solver_step = 0.0015;
    let g = GalerkinSystem::new(&p, &op).unwrap();
    assert!(g.max_angular_frequency() * 0.0015 < RK4_STABILITY_LIMIT);
    assert!(g.max_stable_step() > 0.0015);
}

#[test]
fn check_state_flags_non_finite_and_huge_strain() {
    let (p, op) = tunnel();
    let g = GalerkinSystem::new(&p, &op).unwrap();
    let mut x = vec![0.0; g.state_len()];
    x[1] = f64::NAN;
    assert!(matches!(
        g.check_state(1.0, &x),
        Err(ModelError::OutOfDomain { .. })
    ));
    x[1] = 0.0;
    x[0] = 10.0; // 10 m of tangential stretch on a 14 m cable
    match g.check_state(1.0, &x) {
        Err(ModelError::OutOfDomain { reason, time }) => {
            assert_eq!(time, 1.0);
            assert!(reason.contains("strain"), "{reason}");
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        g.check_state(1.0, &x[..3]),
        Err(ModelError::BadState(_))
    ));
}
