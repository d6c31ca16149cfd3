//! Aerodynamic loads shared by every tether model: the gust (eq 26), rotor lift (eq 16), UAV drag
//! (eqs 14–15) and the Morison normal drag of a cable element (eq 7, `exact` law).
//!
//! Frames (docs/model.md §1): x horizontal downwind, y up. Lift acts along n_L = (sin φ, cos φ),
//! UAV drag along the body axis n_D = (cos φ, −sin φ), weight along −y.

use super::params::{GustMode, Parameters, RotorModel, UavDragProjection};
use super::rotor::{RotorFlow, RotorSet};
use crate::numerics::math;

/// Total horizontal wind V(t) = V̄(t) + gust(t) (docs/model.md §2.4): `mean_wind` is the FMU input
/// `wind_speed`.
pub fn total_wind(p: &Parameters, mean_wind: f64, t: f64) -> f64 {
    mean_wind + gust(p, t)
}

/// The 1 − cos gust of eq (26) on top of the mean wind: V_A/2 (1 − cos 2π(t − t0)/T) during the pulse,
/// 0 outside it (single mode), or repeated with period T from t0 on (periodic mode).
pub fn gust(p: &Parameters, t: f64) -> f64 {
    let tau = t - p.gust_start;
    if tau < 0.0 || p.gust_period <= 0.0 {
        return 0.0;
    }
    let phase = match p.gust_mode {
        GustMode::Single if tau > p.gust_period => return 0.0,
        GustMode::Single => tau / p.gust_period,
        GustMode::Periodic => (tau / p.gust_period).fract(),
    };
    0.5 * p.gust_amplitude * (1.0 - math::cos(2.0 * std::f64::consts::PI * phase))
}

/// Time derivative of [`gust`] (m/s²).
pub fn gust_rate(p: &Parameters, t: f64) -> f64 {
    let tau = t - p.gust_start;
    if tau < 0.0 || p.gust_period <= 0.0 {
        return 0.0;
    }
    let phase = match p.gust_mode {
        GustMode::Single if tau > p.gust_period => return 0.0,
        GustMode::Single => tau / p.gust_period,
        GustMode::Periodic => (tau / p.gust_period).fract(),
    };
    let w = 2.0 * std::f64::consts::PI / p.gust_period;
    0.5 * p.gust_amplitude * w * math::sin(2.0 * std::f64::consts::PI * phase)
}

/// Hover induced velocity of one rotor, v_h = sqrt(k1 Ω² / (2 ρ_f A)) (m/s), eq (16).
pub fn induced_velocity(p: &Parameters, rotor_speed: f64) -> f64 {
    (p.lift_coefficient * rotor_speed * rotor_speed / (2.0 * p.air_density * p.propeller_area))
        .sqrt()
}

/// Lift of one rotor in wind V, eq (16): 2 ρ_f A v_h sqrt(V² + v_h² − 2 V v_h sin φ), with the
/// induced velocity frozen at its hover value v_h (docs/model.md §2.1).
pub fn rotor_lift(p: &Parameters, wind: f64, rotor_speed: f64) -> f64 {
    let vh = induced_velocity(p, rotor_speed);
    let radicand = wind * wind + vh * vh - 2.0 * wind * vh * math::sin(p.pitch_angle);
    2.0 * p.air_density * p.propeller_area * vh * radicand.max(0.0).sqrt()
}

/// Total lift F_L of the four rotors, eq (16).
pub fn total_lift(p: &Parameters, wind: f64, rotor_speeds: &[f64; 4]) -> f64 {
    rotor_speeds.iter().map(|&w| rotor_lift(p, wind, w)).sum()
}

/// Lift of one rotor in the air velocity (V, w) (docs/model.md §14.4): eq (16)'s
/// |(V, 0) − v_h n_L|² = V² + v_h² − 2 V v_h sin φ becomes |(V, w) − v_h n_L|²
/// = V² + w² + v_h² − 2 v_h (V sin φ + w cos φ). Exactly [`rotor_lift`] when w = 0.
pub fn rotor_lift_in(p: &Parameters, wind: [f64; 2], rotor_speed: f64) -> f64 {
    let [v, w] = wind;
    if w == 0.0 {
        return rotor_lift(p, v, rotor_speed);
    }
    let vh = induced_velocity(p, rotor_speed);
    let (s, c) = math::sin_cos(p.pitch_angle);
    let radicand = v * v + w * w + vh * vh - 2.0 * vh * (v * s + w * c);
    2.0 * p.air_density * p.propeller_area * vh * radicand.max(0.0).sqrt()
}

/// The loads on the UAV in the global frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UavLoads {
    /// Lift magnitude F_L (N).
    pub lift: f64,
    /// Signed drag F_D = ½ ρ_f C_D V_D |V_D| along the body axis (N).
    pub drag: f64,
    /// Sum of lift, drag and weight in the global frame (N).
    pub force: [f64; 2],
}

/// Lift, drag (eqs 14–16) and weight on the UAV moving with global velocity `velocity` in the
/// horizontal wind `wind`. One implementation for every tether model.
pub fn uav_loads(
    p: &Parameters,
    wind: f64,
    rotor_speeds: &[f64; 4],
    velocity: [f64; 2],
) -> UavLoads {
    uav_loads_in(p, [wind, 0.0], rotor_speeds, velocity)
}

/// [`uav_loads`] in the wind (horizontal, vertical) `wind` (docs/model.md §14.4): the drag sees the
/// velocity relative to the air, v_y − w in place of v_y, and the lift [`rotor_lift_in`]. The
/// same bits as [`uav_loads`] when the vertical wind is 0.
pub fn uav_loads_in(
    p: &Parameters,
    wind: [f64; 2],
    rotor_speeds: &[f64; 4],
    velocity: [f64; 2],
) -> UavLoads {
    let (s, c) = math::sin_cos(p.pitch_angle);
    let [wind, vertical] = wind;
    let lift: f64 = if p.rotor_model == RotorModel::BladeElement {
        blade_element_lift(p, (s, c), [wind, vertical], rotor_speeds, velocity)
    } else if vertical == 0.0 {
        total_lift(p, wind, rotor_speeds)
    } else {
        rotor_speeds
            .iter()
            .map(|&w| rotor_lift_in(p, [wind, vertical], w))
            .sum()
    };
    let [vx, vy] = velocity;
    let vy = vy - vertical;
    let drag_speed = match p.uav_drag_projection {
        UavDragProjection::Consistent => (wind - vx) * c + vy * s,
        UavDragProjection::Paper => (wind - vx) * c - vy * s,
    };
    let drag = 0.5 * p.air_density * p.uav_drag_area * drag_speed * drag_speed.abs();
    let force = [lift * s + drag * c, lift * c - drag * s - p.uav_weight()];
    UavLoads { lift, drag, force }
}

/// The lift of the four blade-element rotors on the point mass at the trim attitude
/// (docs/model.md §16.6): each rotor sees the air velocity relative to the UAV, (V − v_x, W − v_y),
/// in the trim body axes x_b = (cos φ, −sin φ) (the nose, eq (13)'s n_D), z_b = −n_L (down
/// through the disc); the point mass does not rotate, so no ω × r. Only the thrust acts, along
/// n_L: the paper's UAV drag area C_D stands for the whole vehicle's drag, the rotors' H-force
/// included, which the rigid body (`uav_dynamics` = 2) applies itself.
fn blade_element_lift(
    p: &Parameters,
    (s, c): (f64, f64),
    wind: [f64; 2],
    rotor_speeds: &[f64; 4],
    velocity: [f64; 2],
) -> f64 {
    // (s, c) = sin, cos of the pitch angle, the caller's
    let air = [wind[0] - velocity[0], wind[1] - velocity[1]];
    let flow = RotorFlow {
        wind_world: [wind[0], wind[1], 0.0],
        thrust_axis_world: [s, c, 0.0],
        air_body: [air[0] * c - air[1] * s, 0.0, -air[0] * s - air[1] * c],
    };
    let rotors = RotorSet::new_unchecked(p);
    let mut lift = 0.0;
    let mut last = (f64::NAN, 0.0);
    for (i, &omega) in rotor_speeds.iter().enumerate() {
        // Equal speeds (the usual case) share one blade-element solution.
        if omega != last.0 {
            last = (omega, rotors.thrust(i, omega, &flow));
        }
        lift += last.1;
    }
    lift
}

/// Morison drag per unit length on a cable element with unit tangent `tangent`, in the relative
/// flow `relative_velocity` = wind − element velocity (the `exact` law of docs/model.md §2.3): the
/// normal part w_n of the relative velocity gives ½ ρ_f C_dn d |w_n| w_n, and (if C_dt > 0) the
/// tangential part gives ½ ρ_f C_dt d |w_t| w_t along the tangent (eq 6). Returns the force per
/// unit length (N/m).
pub fn cable_drag_per_length(
    p: &Parameters,
    tangent: [f64; 2],
    relative_velocity: [f64; 2],
) -> [f64; 2] {
    let [tx, ty] = tangent;
    let [wx, wy] = relative_velocity;
    let wt = wx * tx + wy * ty;
    let normal = [wx - wt * tx, wy - wt * ty];
    let wn = (normal[0] * normal[0] + normal[1] * normal[1]).sqrt();
    let kn = 0.5 * p.air_density * p.cable_normal_drag_coefficient * p.cable_diameter * wn;
    let kt =
        0.5 * p.air_density * p.cable_tangential_drag_coefficient * p.cable_diameter * wt.abs();
    [kn * normal[0] + kt * wt * tx, kn * normal[1] + kt * wt * ty]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn lift_matches_spec_values() {
        let p = Parameters::default();
        let om = [482.0; 4];
        // docs/model.md §2.1: v_h = 6.5436 m/s, hover thrust 14.2508 N per rotor.
        assert!(close(induced_velocity(&p, 482.0), 6.5436, 5e-5));
        assert!(close(p.lift_coefficient * 482.0 * 482.0, 14.2508, 5e-5));
        for (v, expect) in [
            (0.0, 57.003),
            (5.0, 68.657),
            (6.0, 73.905),
            (11.0, 107.14),
            (17.0, 153.98),
            (25.0, 220.26),
        ] {
            let fl = total_lift(&p, v, &om);
            assert!(close(fl, expect, 6e-3), "V = {v}: {fl} vs {expect}");
        }
    }

    #[test]
    fn lift_at_zero_wind_is_hover_thrust() {
        let p = Parameters::default();
        for om in [100.0, 482.0, 700.0] {
            let fl = rotor_lift(&p, 0.0, om);
            assert!(close(fl, p.lift_coefficient * om * om, 1e-10 * fl));
        }
    }

    #[test]
    fn rotors_add_separately() {
        let p = Parameters::default();
        let om = [400.0, 450.0, 500.0, 550.0];
        let sum: f64 = om.iter().map(|&w| rotor_lift(&p, 5.0, w)).sum();
        assert_eq!(total_lift(&p, 5.0, &om), sum);
        assert!(rotor_lift(&p, 5.0, 550.0) > rotor_lift(&p, 5.0, 400.0));
    }

    #[test]
    fn uav_drag_at_rest_matches_spec() {
        let p = Parameters::default();
        let l = uav_loads(&p, 5.0, &[482.0; 4], [0.0, 0.0]);
        assert!(close(l.drag, 1.0242, 1e-4), "{}", l.drag);
        // vertical surplus F_L cos φ − F_D sin φ − mg = 11.41 N (docs/model.md §2.2)
        assert!(close(l.force[1], 11.41, 0.01), "{}", l.force[1]);
    }

    /// Vertical wind: an updraft w acts on the UAV as the UAV sinking at w would (drag), and the
    /// generalized eq (16) is the paper's when w = 0 and symmetric in the air velocity's direction
    /// relative to n_L.
    #[test]
    fn vertical_wind_is_relative_velocity() {
        let p = Parameters::default();
        let om = [482.0; 4];
        let updraft = uav_loads_in(&p, [5.0, 1.5], &om, [0.0, 0.0]);
        let sinking = uav_loads_in(&p, [5.0, 0.0], &om, [0.0, -1.5]);
        assert_eq!(updraft.drag, sinking.drag);
        assert_eq!(
            uav_loads_in(&p, [5.0, 0.0], &om, [0.3, 0.2]),
            uav_loads(&p, 5.0, &om, [0.3, 0.2])
        );
        // air velocity along n_L with the speed v_h: the radicand vanishes, no lift
        let vh = induced_velocity(&p, 482.0);
        let (s, c) = math::sin_cos(p.pitch_angle);
        assert!(rotor_lift_in(&p, [vh * s, vh * c], 482.0).abs() < 1e-9);
        // the generalized radicand is |air − v_h n_L|²: a pure updraft of 2 m/s
        let expect = 2.0
            * p.air_density
            * p.propeller_area
            * vh
            * (math::powi(vh * s, 2) + math::powi(2.0 - vh * c, 2)).sqrt();
        assert!(close(rotor_lift_in(&p, [0.0, 2.0], 482.0), expect, 1e-12));
    }

    #[test]
    fn uav_drag_projection_differs_only_in_vertical_velocity_sign() {
        let mut p = Parameters::default();
        let a = uav_loads(&p, 5.0, &[482.0; 4], [1.0, 2.0]);
        p.uav_drag_projection = UavDragProjection::Paper;
        let b = uav_loads(&p, 5.0, &[482.0; 4], [1.0, 2.0]);
        let c = uav_loads(&p, 5.0, &[482.0; 4], [1.0, -2.0]);
        assert_ne!(a.drag, b.drag);
        assert!(close(a.drag, c.drag, 1e-12));
    }

    #[test]
    fn gust_profile_checks_item_20() {
        let p = Parameters {
            gust_start: 3.0,
            ..Parameters::default()
        };
        let (va, t_len) = (p.gust_amplitude, p.gust_period);
        assert_eq!(gust(&p, 2.999), 0.0);
        assert_eq!(gust(&p, 9.001), 0.0);
        assert!(close(gust(&p, 6.0), va, 1e-12));
        // ∫ gust dt = V_A T / 2 by the trapezoid rule on a fine grid (exact for the periodic integrand).
        let n = 6000;
        let h = t_len / n as f64;
        let integral: f64 = (0..n)
            .map(|i| gust(&p, 3.0 + (i as f64 + 0.5) * h) * h)
            .sum();
        assert!(close(integral, va * t_len / 2.0, 1e-9));
        // continuous with zero slope at both ends
        assert!(gust(&p, 3.0 + 1e-6).abs() < 1e-9 && gust(&p, 9.0 - 1e-6).abs() < 1e-9);
        assert!(gust_rate(&p, 3.0).abs() < 1e-12 && gust_rate(&p, 9.0).abs() < 1e-12);
        let d = (gust(&p, 4.0 + 1e-6) - gust(&p, 4.0 - 1e-6)) / 2e-6;
        assert!(close(gust_rate(&p, 4.0), d, 1e-6));
    }

    #[test]
    fn periodic_gust_repeats() {
        let p = Parameters {
            gust_mode: GustMode::Periodic,
            ..Parameters::default()
        };
        for t in [0.7, 2.0, 4.4] {
            assert!(close(gust(&p, t), gust(&p, t + 6.0), 1e-9));
            assert!(close(gust(&p, t), gust(&p, t + 60.0), 1e-9));
        }
    }

    #[test]
    fn cable_drag_is_normal_and_quadratic() {
        let p = Parameters::default();
        let t = [0.6, 0.8];
        let f = cable_drag_per_length(&p, t, [5.0, 0.0]);
        assert!(
            close(f[0] * t[0] + f[1] * t[1], 0.0, 1e-14),
            "no tangential part with C_dt = 0"
        );
        let f2 = cable_drag_per_length(&p, t, [10.0, 0.0]);
        assert!(close(f2[0], 4.0 * f[0], 1e-12) && close(f2[1], 4.0 * f[1], 1e-12));
        // magnitude ½ρ C_dn d (V sin)^2 with sin = 0.8
        let mag = math::hypot(f[0], f[1]);
        assert!(close(
            mag,
            0.5 * 1.29 * 1.2 * 0.0034 * math::powi(5.0f64 * 0.8, 2),
            1e-12
        ));
    }
}
