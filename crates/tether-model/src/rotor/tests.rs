//! Checks of the BEMT rotor, its calibration and the motor (docs/model.md §16, Appendix A.10:
//! C114, C115).

use super::bemt::{axial_closed_form, blade_element_thrust};
use super::inflow::WorkingState;
use super::*;
use crate::numerics::math;
use crate::params::{OperatingPoint, Parameters};

/// The paper's hover speed, 482 rad/s (Table 1).
fn hover_speed() -> f64 {
    OperatingPoint::default().rotor_speeds[0]
}

fn paper_rotor() -> RotorGeometry {
    paper_hover_rotor(&Parameters::default(), hover_speed()).unwrap()
}

fn rho() -> f64 {
    Parameters::default().air_density
}

fn axial(climb_speed: f64) -> DiscFlow {
    DiscFlow {
        climb_speed,
        edgewise_speed: 0.0,
    }
}

/// Issue 26's closed form typed out again from the geometry's fields: λ, then T.
fn closed_form_thrust(g: &RotorGeometry, rho: f64, omega: f64, climb_speed: f64) -> f64 {
    let sigma = g.blade_count as f64 * g.blade_chord / (std::f64::consts::PI * g.radius);
    let sa = sigma * g.lift_curve_slope;
    let lc = climb_speed / (omega * g.radius);
    let lambda = -(sa / 16.0 - lc / 2.0)
        + (math::powi(sa / 16.0 - lc / 2.0, 2) + sa * g.blade_pitch / 12.0).sqrt();
    let ct = sa / 2.0 * (g.blade_pitch / 3.0 - lambda / 2.0);
    rho * std::f64::consts::PI * math::powi(g.radius, 2) * math::powi(omega * g.radius, 2) * ct
}

#[test]
fn hover_thrust_is_calibrated_to_eq_16_and_the_pitch_to_its_inverse() {
    let p = Parameters::default();
    let g = paper_rotor();
    let omega = hover_speed();
    let target = p.lift_coefficient * omega * omega; // 14.2508 N (docs/model.md §2.1)
    let t = rotor_loads(&g, p.air_density, omega, DiscFlow::HOVER).thrust;
    assert!((t - target).abs() <= 1e-9 * target, "{t} vs {target}");
    // Independent: at hover λ = λ_h = √(C_T/2), so θ_75 = 3(2 C_T/(σa) + λ_h/2).
    let ct = target / (p.air_density * g.disc_area() * math::powi(omega * g.radius, 2));
    let sa = g.solidity() * g.lift_curve_slope;
    let pitch = 3.0 * (2.0 * ct / sa + 0.5 * (ct / 2.0).sqrt());
    assert!(
        (g.blade_pitch - pitch).abs() < 1e-9,
        "{} vs {pitch}",
        g.blade_pitch
    );
    assert!((0.15..0.25).contains(&g.blade_pitch), "{}", g.blade_pitch);
    g.validate().unwrap();
}

#[test]
fn calibration_refuses_an_unreachable_thrust() {
    let g = paper_rotor();
    let e = calibrate_pitch(&g, rho(), hover_speed(), DiscFlow::HOVER, 1e4).unwrap_err();
    assert_eq!(e.name, "blade_pitch");
    assert!(e.allowed.contains("between"), "{e}");
}

#[test]
fn the_closed_form_in_climb_hover_and_mild_updraft() {
    let g = paper_rotor();
    let omega = hover_speed();
    for &vc in &[0.0, 0.5, 1.0, 2.0, 5.0, 10.0, -1.0, -2.0] {
        let t = rotor_loads(&g, rho(), omega, axial(vc)).thrust;
        let expected = closed_form_thrust(&g, rho(), omega, vc);
        assert!(
            (t - expected).abs() <= 1e-12 * expected.abs(),
            "V_c = {vc}: {t} vs {expected}"
        );
    }
}

#[test]
fn an_updraft_raises_the_thrust_and_a_downdraft_lowers_it() {
    let g = paper_rotor();
    let omega = hover_speed();
    let hover = rotor_loads(&g, rho(), omega, DiscFlow::HOVER).thrust;
    let mut previous = hover;
    for w in [1.0, 2.0] {
        // An updraft W through the hovering rotor is a descent V_c = −W relative to the air.
        let up = rotor_loads(&g, rho(), omega, axial(-w)).thrust;
        let down = rotor_loads(&g, rho(), omega, axial(w)).thrust;
        assert!(up > previous, "updraft {w}: {up} <= {previous}");
        assert!(down < hover, "downdraft {w}: {down} >= {hover}");
        let expected = closed_form_thrust(&g, rho(), omega, -w);
        assert!((up - expected).abs() <= 1e-9 * expected, "updraft {w}");
        previous = up;
    }
}

#[test]
fn a_fast_axial_climb_tends_to_the_blade_element_value() {
    // With λ_c ≫ λ_h the induced inflow vanishes: C_T → (σa/2)(θ_75/3 − λ_c/2); the deviation
    // is the induced term (σa/4)λ_i with λ_i ≈ |C_T|/(2λ_c).
    let g = paper_rotor();
    let omega = hover_speed();
    let tip = omega * g.radius;
    let mut previous = f64::INFINITY;
    for lc in [0.5, 1.0, 2.0, 5.0, 10.0, 100.0] {
        let ct = rotor_loads(&g, rho(), omega, axial(lc * tip)).thrust_coefficient;
        let blade = blade_element_thrust(&g, lc, 0.0);
        let deviation = ((ct - blade) / blade).abs();
        assert!(deviation < previous, "λ_c = {lc}: {deviation}");
        previous = deviation;
    }
    assert!(previous < 1e-3, "{previous}");
}

#[test]
fn hover_figure_of_merit_is_that_of_a_small_rotor() {
    // FM = C_T^{3/2} / (√2 C_Q). Small UAV propellers and micro rotors measure 0.4–0.7 (Leishman
    // 2006, ch. 2 and the small-rotor tests it cites); this rotor gives 0.63.
    let g = paper_rotor();
    let l = rotor_loads(&g, rho(), hover_speed(), DiscFlow::HOVER);
    let fm = math::powf(l.thrust_coefficient, 1.5) / (2f64.sqrt() * l.torque_coefficient);
    assert!((0.4..=0.7).contains(&fm), "FM = {fm}");
    assert!((fm - 0.63).abs() < 0.01, "FM = {fm}");
    // At hover the torque is λ C_T + σ C_d0/8 (issue 26), the power Q Ω.
    let (lambda, ct) = axial_closed_form(&g, 0.0);
    let cq = lambda * ct + g.solidity() * g.profile_drag_coefficient / 8.0;
    assert!((l.torque_coefficient - cq).abs() < 1e-15);
    assert_eq!(l.power, l.torque * hover_speed());
}

/// Thrust and torque at climb speed V_c and edgewise speed V_e.
fn loads_at(g: &RotorGeometry, vc: f64, ve: f64) -> (f64, f64, WorkingState) {
    let l = rotor_loads(
        g,
        rho(),
        hover_speed(),
        DiscFlow {
            climb_speed: vc,
            edgewise_speed: ve,
        },
    );
    (l.thrust, l.torque, l.state)
}

#[test]
fn c114_thrust_and_torque_are_continuous_through_every_working_state() {
    // (a) At each state boundary, located by bisection on V_c to the last bit, the loads on its two
    // sides agree to 1e-9 of their hover values: a jump can only hide there (inside a state the
    // loads are smooth functions). (b) Over the whole descent range, neighbours 1e-6 apart in λ_c
    // differ by no more than a bounded slope allows (|ΔT|/T_hover ≤ 1000 Δλ_c; the steepest, the
    // torque deep in the windmill state, is ≈ 120): no jump anywhere.
    // (Relative to the hover values, because the torque passes through 0 in the windmill state.)
    let g = paper_rotor();
    let tip = hover_speed() * g.radius;
    let (t_hover, q_hover, _) = loads_at(&g, 0.0, 0.0);
    for ve in [0.0, 1.0] {
        let (mut boundaries, mut previous) = (0, loads_at(&g, 0.0, ve));
        let steps = 400_000; // λ_c from 0 to −0.4 ≈ −6 λ_h: normal, vortex ring, windmill
        for k in 1..=steps {
            let lc = -0.4 * k as f64 / steps as f64;
            let now = loads_at(&g, lc * tip, ve);
            for (a, b, scale, what) in [
                (previous.0, now.0, t_hover, "thrust"),
                (previous.1, now.1, q_hover, "torque"),
            ] {
                let step = ((b - a) / scale).abs();
                assert!(
                    step <= 1000.0 * 1e-6,
                    "{what} at λ_c = {lc}, V_e = {ve}: {step}"
                );
            }
            if now.2 != previous.2 {
                boundaries += 1;
                let (mut hi, mut lo) = ((lc + 0.4 / steps as f64) * tip, lc * tip);
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if mid == lo || mid == hi {
                        break;
                    }
                    if loads_at(&g, mid, ve).2 == previous.2 {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                let (a, b) = (loads_at(&g, hi, ve), loads_at(&g, lo, ve));
                assert_ne!(a.2, b.2);
                assert!((a.0 - b.0).abs() <= 1e-9 * t_hover, "thrust jump at {lo}");
                assert!((a.1 - b.1).abs() <= 1e-9 * q_hover, "torque jump at {lo}");
            }
            previous = now;
        }
        assert_eq!(
            boundaries, 2,
            "normal → vortex ring → windmill at V_e = {ve}"
        );
        assert_eq!(previous.2, WorkingState::Windmill);
    }
}

#[test]
fn the_vortex_ring_state_lowers_the_thrust_below_the_momentum_continuation() {
    // In the vortex ring the induced velocity is above the normal-state continuation (Leishman's
    // measured curve), so the blade sees more inflow and gives less thrust than the closed form.
    let g = paper_rotor();
    let vh = (rotor_loads(&g, rho(), hover_speed(), DiscFlow::HOVER).thrust
        / (2.0 * rho() * g.disc_area()))
    .sqrt();
    let (t, _, state) = loads_at(&g, -1.2 * vh, 0.0);
    assert_eq!(state, WorkingState::VortexRing);
    assert!(t < closed_form_thrust(&g, rho(), hover_speed(), -1.2 * vh));
}

#[test]
fn edgewise_flow_gives_translational_lift_and_an_h_force() {
    // Independent: Glauert's λ = λ_c + C_T/(2√(μ² + λ²)) by damped fixed-point iteration with the
    // blade-element C_T, against the module's Newton solution.
    let g = paper_rotor();
    let omega = hover_speed();
    let tip = omega * g.radius;
    let hover = rotor_loads(&g, rho(), omega, DiscFlow::HOVER);
    let mut previous = hover.thrust;
    for ve in [1.0, 2.0, 4.0, 8.0] {
        let l = rotor_loads(
            &g,
            rho(),
            omega,
            DiscFlow {
                climb_speed: 0.0,
                edgewise_speed: ve,
            },
        );
        let mu = ve / tip;
        let mut lambda = 0.05;
        for _ in 0..2000 {
            let ct = blade_element_thrust(&g, lambda, mu);
            lambda = 0.5 * lambda + 0.5 * ct / (2.0 * math::hypot(lambda, mu));
        }
        assert!((l.inflow_ratio - lambda).abs() < 1e-12, "V_e = {ve}");
        assert!(l.thrust > previous, "translational lift at V_e = {ve}");
        previous = l.thrust;
        // C_H = σ C_d0 μ/4 + (σa/4) λ μ θ_½ (Johnson 1980, ch. 5, without flapping).
        let sigma = g.solidity();
        let ch = sigma * g.profile_drag_coefficient * mu / 4.0
            + sigma * g.lift_curve_slope / 4.0 * lambda * mu * g.half_radius_pitch();
        assert!((l.h_force_coefficient - ch).abs() < 1e-14);
        assert!(l.h_force > 0.0);
    }
    assert_eq!(hover.h_force, 0.0);
}

#[test]
fn no_nan_for_any_finite_input() {
    let g = paper_rotor();
    let magnitudes = [0.0, 1e-300, 1e-10, 1e-3, 1.0, 7.0, 100.0, 1e4, 1e100];
    for &omega in &magnitudes {
        for &vc in &magnitudes {
            for &ve in &magnitudes {
                for (s_omega, s_vc) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                    let flow = DiscFlow {
                        climb_speed: s_vc * vc,
                        edgewise_speed: ve,
                    };
                    let l = rotor_loads(&g, rho(), s_omega * omega, flow);
                    for v in [l.thrust, l.torque, l.h_force, l.power, l.inflow_ratio] {
                        assert!(v.is_finite(), "Ω = {omega}, V_c = {vc}, V_e = {ve}: {l:?}");
                    }
                }
            }
        }
    }
}

#[test]
fn bad_geometry_is_refused_with_the_parameter_and_its_range() {
    let g = paper_rotor();
    let cases: [(RotorGeometry, &str); 4] = [
        (RotorGeometry { radius: 0.0, ..g }, "rotor_radius"),
        (
            RotorGeometry {
                blade_chord: 0.4,
                ..g
            },
            "blade_chord",
        ),
        (
            RotorGeometry {
                blade_pitch: 0.7,
                ..g
            },
            "blade_pitch",
        ),
        (
            RotorGeometry {
                lift_curve_slope: -1.0,
                ..g
            },
            "lift_curve_slope",
        ),
    ];
    for (bad, name) in cases {
        let e = bad.validate().unwrap_err();
        assert_eq!(e.name, name);
        assert!(!e.allowed.is_empty());
    }
    let e = RotorGeometry {
        blade_chord: 0.4,
        ..g
    }
    .validate()
    .unwrap_err();
    assert!(e.to_string().contains("solidity"), "{e}");
}

#[test]
fn c115_motor_step_is_the_exponential() {
    let m = MotorLag {
        time_constant: 0.05,
        max_acceleration: f64::INFINITY,
    };
    m.validate().unwrap();
    let (w0, cmd, dt) = (400.0, 520.0, 0.0025);
    let mut w = w0;
    for k in 1..=400 {
        w = m.advance(w, cmd, dt);
        let t = k as f64 * dt;
        let exact = cmd + (w0 - cmd) * math::exp(-t / m.time_constant);
        assert!((w - exact).abs() <= 1e-9 * exact, "t = {t}: {w} vs {exact}");
    }
    // The derivative, integrated by RK4 at a fine step, gives the same curve.
    let (mut v, h) = (w0, 1e-4);
    for _ in 0..2000 {
        let k1 = m.derivative(v, cmd);
        let k2 = m.derivative(v + 0.5 * h * k1, cmd);
        let k3 = m.derivative(v + 0.5 * h * k2, cmd);
        let k4 = m.derivative(v + h * k3, cmd);
        v += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    let exact = cmd + (w0 - cmd) * math::exp(-0.2 / m.time_constant);
    assert!((v - exact).abs() <= 1e-9 * exact, "{v} vs {exact}");
}

#[test]
fn c115_motor_acceleration_limit_ramps_then_lags() {
    let m = MotorLag {
        time_constant: 0.05,
        max_acceleration: 1000.0,
    };
    let (w0, cmd) = (300.0, 520.0);
    // The exact solution: a ramp at 1000 rad/s² until the error is a τ = 50 rad/s (at 0.17 s),
    // then the exponential.
    let exact = |t: f64| {
        let t1 = (cmd - w0 - 50.0) / 1000.0;
        if t <= t1 {
            w0 + 1000.0 * t
        } else {
            cmd - 50.0 * math::exp(-(t - t1) / m.time_constant)
        }
    };
    let mut w = w0;
    for k in 1..=200 {
        w = m.advance(w, cmd, 0.0025);
        let t = k as f64 * 0.0025;
        assert!(
            (w - exact(t)).abs() <= 1e-9 * cmd,
            "t = {t}: {w} vs {}",
            exact(t)
        );
    }
    // The limited derivative agrees (it is continuous: RK4 at a fine step).
    let (mut v, h) = (w0, 1e-5);
    for _ in 0..30_000 {
        let k1 = m.derivative(v, cmd);
        let k2 = m.derivative(v + 0.5 * h * k1, cmd);
        let k3 = m.derivative(v + 0.5 * h * k2, cmd);
        let k4 = m.derivative(v + h * k3, cmd);
        v += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    assert!((v - exact(0.3)).abs() <= 1e-6, "{v} vs {}", exact(0.3));
}

#[test]
fn instantaneous_motor_and_bad_motor_parameters() {
    assert_eq!(MotorLag::INSTANTANEOUS.advance(300.0, 482.0, 0.0025), 482.0);
    let ramp = MotorLag {
        time_constant: 0.0,
        max_acceleration: 2000.0,
    };
    assert_eq!(ramp.advance(300.0, 482.0, 0.01), 320.0);
    assert_eq!(ramp.advance(300.0, 482.0, 1.0), 482.0);
    let e = MotorLag {
        time_constant: -0.1,
        max_acceleration: f64::INFINITY,
    }
    .validate()
    .unwrap_err();
    assert_eq!(e.name, "motor_time_constant");
    let e = MotorLag {
        time_constant: 0.1,
        max_acceleration: 0.0,
    }
    .validate()
    .unwrap_err();
    assert_eq!(e.name, "motor_max_acceleration");
}

#[test]
fn calibration_at_the_base_case_wind_meets_eq_16_there() {
    // Issue 26 calibrates at the base case's static state: V̄ = 5 m/s through a disc pitched
    // downwind by φ = 5°. The rotor moves at −V̄ relative to the air, so V_c = −V̄ sin φ and
    // V_e = V̄ cos φ; eq (16) per rotor, 2ρA v_h √(V² + v_h² − 2V v_h sin φ), typed out here.
    let p = Parameters::default();
    let (v, phi, omega) = (
        OperatingPoint::default().wind_speed,
        p.pitch_angle,
        hover_speed(),
    );
    let vh = (p.lift_coefficient * omega * omega / (2.0 * p.air_density * p.propeller_area)).sqrt();
    let eq16 = 2.0
        * p.air_density
        * p.propeller_area
        * vh
        * (v * v + vh * vh - 2.0 * v * vh * math::sin(phi)).sqrt();
    let flow = DiscFlow {
        climb_speed: -v * math::sin(phi),
        edgewise_speed: v * math::cos(phi),
    };
    let hover = paper_rotor();
    let pitch = calibrate_pitch(&hover, p.air_density, omega, flow, eq16).unwrap();
    let g = RotorGeometry {
        blade_pitch: pitch,
        ..hover
    };
    let t = rotor_loads(&g, p.air_density, omega, flow).thrust;
    assert!((t - eq16).abs() <= 1e-9 * eq16, "{t} vs {eq16}");
    // Eq (16)'s lift grows faster with the wind than the BEMT rotor's: a higher pitch.
    assert!(
        pitch > hover.blade_pitch,
        "{pitch} vs {}",
        hover.blade_pitch
    );
}
