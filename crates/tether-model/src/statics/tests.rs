//! Checks C1–C3 and C5 of docs/model.md (Appendix A; §3) and the Table 1 numbers of issue 2
//! (§3.3–§3.5).

use super::*;
use crate::numerics::math;
use crate::params::Preset;

fn base() -> (Parameters, OperatingPoint) {
    Preset::PaperBase.build()
}

fn tunnel() -> (Parameters, OperatingPoint) {
    Preset::PaperTunnel.build()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn table_1_equilibrium_matches_the_spec() {
    let (p, op) = base();
    let sol = StaticSolution::solve(&p, &op).unwrap();
    let s = sol.summary();
    assert!(
        close(s.top_tension, 13.387, 5e-4),
        "P(l) = {}",
        s.top_tension
    );
    assert!(
        close(s.top_angle.to_degrees(), 58.45, 5e-3),
        "θ(l) = {}",
        s.top_angle.to_degrees()
    );
    assert!(
        close(s.bottom_tension, 15.930, 5e-4),
        "P(0) = {}",
        s.bottom_tension
    );
    assert!(
        close(s.bottom_angle.to_degrees(), -51.36, 5e-3),
        "θ(0) = {}",
        s.bottom_angle.to_degrees()
    );
    assert!(close(s.uav_x, 161.29, 5e-3), "x_l = {}", s.uav_x);
    assert!(close(s.uav_y, -20.74, 5e-3), "y_l = {}", s.uav_y);
    // C5: the validity flags
    assert!(
        close(s.lowest_height, -62.93, 5e-3),
        "y_min = {}",
        s.lowest_height
    );
    assert!(close(s.lowest_s, 117.0, 0.05), "s_min = {}", s.lowest_s);
    assert!(!s.physical);
    assert!(!sol.is_physical());
    let why = sol.unphysical_reason().unwrap();
    assert!(why.contains("-62.93") && why.contains("-20.74"), "{why}");
    // the lowest point is a minimum of y0: θ0 = 0 there, and the neighbours are higher
    let at = sol.at(s.lowest_s);
    assert!(at.angle.abs() < 1e-9, "{}", at.angle);
    assert!(sol.at(s.lowest_s - 1.0).y > at.y && sol.at(s.lowest_s + 1.0).y > at.y);
}

#[test]
fn tunnel_equilibrium_is_physical() {
    let (p, op) = tunnel();
    let sol = StaticSolution::solve(&p, &op).unwrap();
    let s = sol.summary();
    assert!(close(s.top_tension, 21.415, 5e-4), "{}", s.top_tension);
    assert!(
        close(s.top_angle.to_degrees(), 70.91, 5e-3),
        "{}",
        s.top_angle.to_degrees()
    );
    assert!(
        close(s.bottom_tension, 11.930, 5e-4),
        "{}",
        s.bottom_tension
    );
    assert!(
        close(s.bottom_angle.to_degrees(), 47.84, 5e-3),
        "{}",
        s.bottom_angle.to_degrees()
    );
    assert!(
        close(s.uav_x, 6.64, 5e-3) && close(s.uav_y, 12.22, 5e-3),
        "{s:?}"
    );
    assert!(s.physical, "C5: no flag for the tunnel at V̄ = 5");
    assert_eq!(s.lowest_height, 0.0);
    assert!(sol.unphysical_reason().is_none());
}

#[test]
fn tunnel_at_zero_wind_dips_below_the_anchor() {
    let (p, mut op) = tunnel();
    op.wind_speed = 0.0;
    let s = *StaticSolution::solve(&p, &op).unwrap().summary();
    assert!(close(s.top_tension, 10.03, 5e-3), "{}", s.top_tension);
    assert!(close(s.bottom_tension, 5.41, 5e-3), "{}", s.bottom_tension);
    assert!(
        close(s.bottom_angle.to_degrees(), -23.4, 0.05),
        "{}",
        s.bottom_angle.to_degrees()
    );
    assert!(close(s.lowest_height, -0.57, 5e-3), "{}", s.lowest_height);
    assert!(!s.physical);
}

#[test]
fn c1_top_force_balance() {
    for (p, op) in [base(), tunnel()] {
        let sol = StaticSolution::solve(&p, &op).unwrap();
        let s = sol.summary();
        let (sp, cp) = math::sin_cos(p.pitch_angle);
        let fl = sol.lift();
        let fd = sol.uav_drag();
        let mg = p.uav_weight();
        let r1 = s.top_tension * math::cos(s.top_angle) - (fl * sp + fd * cp);
        let r2 = s.top_tension * math::sin(s.top_angle) - (fl * cp - fd * sp - mg);
        assert!(r1.abs() < 1e-10 && r2.abs() < 1e-10, "{r1} {r2}");
        // and the reported top state is the first node of the solution
        let top = sol.at(p.cable_length);
        assert_eq!(top.tension, s.top_tension);
        assert!(close(top.x, s.uav_x, 1e-12) && close(top.y, s.uav_y, 1e-12));
        let bottom = sol.at(0.0);
        assert_eq!([bottom.x, bottom.y], [0.0, 0.0]);
        assert_eq!(bottom.tension, s.bottom_tension);
    }
}

#[test]
fn c2_forward_shooting_closes() {
    let mut cases = vec![base(), tunnel()];
    let (p, mut op) = base();
    op.wind_speed = 0.0;
    cases.push((p, op));
    let (p, mut op) = tunnel();
    op.wind_speed = 0.0;
    cases.push((p, op));
    let (mut p, op) = base();
    p.cable_length = 120.0;
    cases.push((p, op));
    for (p, op) in cases {
        let sol = StaticSolution::solve(&p, &op).unwrap();
        let r = sol.forward_residual().unwrap();
        assert!(
            r.max_abs() < 1e-7,
            "l = {}, V = {}: {r:?}",
            p.cable_length,
            op.wind_speed
        );
        // Newton shooting from a perturbed guess finds the same anchor state.
        let s = sol.summary();
        let shot =
            shoot_forward(&p, &op, [s.bottom_tension * 1.05, s.bottom_angle + 0.05]).unwrap();
        assert!(
            close(shot.bottom_tension, s.bottom_tension, 1e-7),
            "{shot:?} vs {s:?}"
        );
        assert!(close(shot.bottom_angle, s.bottom_angle, 1e-8));
        assert!(
            close(shot.uav_position[0], s.uav_x, 1e-6)
                && close(shot.uav_position[1], s.uav_y, 1e-6)
        );
    }
}

#[test]
fn c3_catenary_identities() {
    for (p, op) in [base(), tunnel()] {
        let sol = StaticSolution::solve(&p, &op).unwrap();
        let s = sol.summary();
        let rho_g = p.cable_linear_density * p.gravity;
        // P(0) = P(l) − ρ g y_l, and along the cable P(s) = P(l) − ρg (y_l − y0(s))
        assert!(close(
            s.bottom_tension,
            s.top_tension - rho_g * s.uav_y,
            1e-8 * s.bottom_tension
        ));
        for k in 0..=20 {
            let pt = sol.at(p.cable_length * k as f64 / 20.0);
            let expect = s.top_tension - rho_g * (s.uav_y - pt.y);
            assert!(
                close(pt.tension, expect, 1e-8 * expect),
                "s = {}: {} vs {expect}",
                pt.s,
                pt.tension
            );
        }
    }
    // with C_dn = 0, the horizontal tension P cos θ0 is constant
    for (mut p, op) in [base(), tunnel()] {
        p.cable_normal_drag_coefficient = 0.0;
        let sol = StaticSolution::solve(&p, &op).unwrap();
        let h0 = sol.summary().top_tension * math::cos(sol.summary().top_angle);
        for k in 0..=20 {
            let pt = sol.at(p.cable_length * k as f64 / 20.0);
            let h = pt.tension * math::cos(pt.angle);
            assert!(close(h, h0, 1e-8 * h0.abs()), "s = {}: {h} vs {h0}", pt.s);
        }
    }
}

#[test]
fn dense_evaluation_is_consistent_with_the_ode() {
    let (p, op) = base();
    let sol = StaticSolution::solve(&p, &op).unwrap();
    // central differences of x0, y0, θ0 reproduce cos θ0, sin θ0 and K
    for s in [3.0, 50.0, 117.0, 160.0, 199.0] {
        let h = 1e-3;
        let (a, b, c) = (sol.at(s - h), sol.at(s), sol.at(s + h));
        assert!(close((c.x - a.x) / (2.0 * h), math::cos(b.angle), 1e-7));
        assert!(close((c.y - a.y) / (2.0 * h), math::sin(b.angle), 1e-7));
        assert!(close((c.angle - a.angle) / (2.0 * h), b.curvature, 1e-7));
        assert!(close(
            (c.tension - a.tension) / (2.0 * h),
            b.tension_slope,
            1e-7
        ));
    }
    assert!(sol.node_arc_lengths().len() > 10);
}

#[test]
fn trim_to_touch_down_gives_548_42() {
    let (p, op) = base();
    let omega = trim_rotor_speed(&p, &op, 0.0).unwrap();
    assert!(close(omega, 548.42, 5e-3), "Ω = {omega}");
    let trimmed = OperatingPoint {
        rotor_speeds: [omega; 4],
        ..op
    };
    let sol = StaticSolution::solve(&p, &trimmed).unwrap();
    let s = sol.summary();
    assert!(s.bottom_angle.abs() < 1e-9, "{}", s.bottom_angle);
    assert!(close(sol.lift(), 85.23, 5e-3), "{}", sol.lift());
    assert!(
        close(s.top_tension, 29.17, 5e-3) && close(s.top_angle.to_degrees(), 73.16, 5e-3),
        "{s:?}"
    );
    assert!(close(s.bottom_tension, 13.60, 5e-3));
    assert!(
        close(s.uav_x, 136.34, 5e-3) && close(s.uav_y, 126.99, 5e-3),
        "{s:?}"
    );
    assert!(s.physical, "the touch-down limit is physical");
    assert_eq!(minimum_physical_rotor_speed(&p, &op), Some(549.0));
    // θ0(0) = 20°
    let omega20 = trim_rotor_speed(&p, &op, 20f64.to_radians()).unwrap();
    assert!(close(omega20, 572.11, 5e-3), "{omega20}");
    let s20 = *StaticSolution::solve(
        &p,
        &OperatingPoint {
            rotor_speeds: [omega20; 4],
            ..op
        },
    )
    .unwrap()
    .summary();
    assert!(
        close(s20.top_tension, 35.47, 5e-3)
            && close(s20.uav_x, 117.11, 5e-3)
            && close(s20.uav_y, 152.55, 5e-3),
        "{s20:?}"
    );
}

#[test]
fn trim_rejects_impossible_angles() {
    let (p, op) = base();
    assert!(trim_rotor_speed(&p, &op, 2.0).is_err());
    assert!(trim_rotor_speed(&p, &op, f64::NAN).is_err());
}

#[test]
fn paper_l_trend_of_bottom_tension() {
    // docs/model.md §3.5: P(0) = 9.36, 12.29, 15.93, 19.87 N for l = 120, 160, 200, 240 m; P(l)
    // does not change
    for (l, expect) in [
        (120.0, 9.36),
        (160.0, 12.29),
        (200.0, 15.93),
        (240.0, 19.87),
    ] {
        let (mut p, op) = base();
        p.cable_length = l;
        let s = *StaticSolution::solve(&p, &op).unwrap().summary();
        assert!(
            close(s.bottom_tension, expect, 5e-3),
            "l = {l}: {}",
            s.bottom_tension
        );
        assert!(close(s.top_tension, 13.387, 5e-4));
    }
}

#[test]
fn too_little_lift_hangs_the_uav_below_the_anchor() {
    let (p, mut op) = base();
    op.rotor_speeds = [300.0; 4];
    op.wind_speed = 0.0;
    // lift 22 N < weight 57 N: the anchor holds the UAV up; an equilibrium, but unphysical
    let s = *StaticSolution::solve(&p, &op).unwrap().summary();
    assert!(s.uav_y < -190.0 && !s.physical, "{s:?}");
}

#[test]
fn vanishing_tension_is_no_equilibrium() {
    // UAV pulls straight up with 1 N more than its weight: 8 m below it the cable weight has used
    // the tension up, and the cable would fold.
    let (mut p, mut op) = base();
    p.pitch_angle = 0.0;
    op.wind_speed = 0.0;
    let omega = ((p.uav_weight() + 1.0) / (4.0 * p.lift_coefficient)).sqrt();
    op.rotor_speeds = [omega; 4];
    match StaticSolution::solve(&p, &op) {
        Err(ModelError::NoEquilibrium(m)) => assert!(m.contains("tension vanishes"), "{m}"),
        other => panic!("expected NoEquilibrium, got {other:?}"),
    }
}

#[test]
fn mirrored_wind_mirrors_the_statics() {
    let (p, op) = base();
    let mut pm = p.clone();
    pm.pitch_angle = -p.pitch_angle;
    let opm = OperatingPoint {
        wind_speed: -op.wind_speed,
        ..op
    };
    let a = *StaticSolution::solve(&p, &op).unwrap().summary();
    let b = *StaticSolution::solve(&pm, &opm).unwrap().summary();
    assert!(close(a.uav_x, -b.uav_x, 1e-8) && close(a.uav_y, b.uav_y, 1e-8));
    assert!(
        close(a.top_tension, b.top_tension, 1e-10)
            && close(a.bottom_tension, b.bottom_tension, 1e-8)
    );
    assert!(close(a.lowest_height, b.lowest_height, 1e-8));
    let trim_a = trim_rotor_speed(&p, &op, 0.0).unwrap();
    let trim_b = trim_rotor_speed(&pm, &opm, 0.0).unwrap();
    assert!(close(trim_a, trim_b, 1e-6));
}
