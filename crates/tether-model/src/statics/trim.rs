//! The rotor-speed trim on the static equilibrium (docs/model.md §3) and the fix it offers when a
//! static state is unphysical.

use super::ode::integrate;
use super::rhs::{ode_error, tolerance, top_state, Rhs};
use super::StaticSolution;
use crate::numerics::math;
use crate::params::{
    Fix, OperatingPoint, Parameters, Refusal, Setting, TetherKind, ALL_ROTOR_SPEEDS,
};
use crate::system::ModelError;

/// Elevation of a tangent angle above the horizontal, in (−π/2, π/2]: θ for a downwind cable,
/// π − θ when the wind (and the cable) points towards −x.
fn elevation(theta: f64) -> f64 {
    math::atan2(math::sin(theta), math::cos(theta).abs())
}

/// The equal rotor speed Ω (rad/s, all four rotors) that makes the anchor angle θ0(0) equal to
/// `anchor_angle_rad` at the operating point's mean wind. 0 is the touch-down limit: below it the
/// cable leaves the anchor downwards. Table 1: 548.42 rad/s for 0.
///
/// The angle is the elevation of the anchor tangent above the horizontal (θ0(0) itself for a
/// downwind cable; π − θ0(0) when the mean wind is negative). It must lie in (−90°, 90°). Errors
/// when no speed up to 1e5 rad/s reaches it.
pub fn trim_rotor_speed(
    p: &Parameters,
    op: &OperatingPoint,
    anchor_angle_rad: f64,
) -> Result<f64, ModelError> {
    let target = anchor_angle_rad;
    if !target.is_finite() || target.abs() >= std::f64::consts::FRAC_PI_2 {
        return Err(ModelError::NoEquilibrium(format!(
            "the trim anchor angle must lie in (-90°, 90°), got {:.3}°",
            target.to_degrees()
        )));
    }
    // g(Ω) = elevation(θ0(0)) − target; no equilibrium counts as "too low".
    let g = |omega: f64| -> f64 {
        let o = OperatingPoint {
            wind_speed: op.wind_speed,
            rotor_speeds: [omega; 4],
            wind_direction: 0.0,
        };
        match StaticSolution::solve_anchor_angle(p, &o) {
            Ok(theta) => elevation(theta) - target,
            Err(_) => f64::NEG_INFINITY,
        }
    };
    let hover = (p.uav_weight() / (4.0 * p.lift_coefficient)).sqrt();
    let mean = op.rotor_speeds.iter().sum::<f64>() / 4.0;
    let start = if mean > 0.0 { mean } else { hover.max(1.0) };
    let (mut lo, mut hi) = (start, start);
    let (mut g_lo, mut g_hi) = (g(lo), g(hi));
    const MAX_SPEED: f64 = 1e5;
    while g_hi < 0.0 {
        lo = hi;
        g_lo = g_hi;
        hi *= 1.25;
        if hi > MAX_SPEED {
            return Err(ModelError::NoEquilibrium(format!(
                "no rotor speed up to {MAX_SPEED} rad/s gives the anchor angle {:.3}°",
                target.to_degrees()
            )));
        }
        g_hi = g(hi);
    }
    while g_lo > 0.0 {
        hi = lo;
        g_hi = g_lo;
        lo /= 1.25;
        if lo < 1e-6 {
            return Err(ModelError::NoEquilibrium(format!(
                "even a vanishing rotor speed gives an anchor angle above {:.3}°",
                target.to_degrees()
            )));
        }
        g_lo = g(lo);
    }
    // Regula falsi (Illinois) with bisection where g is not finite.
    let mut side = 0;
    for _ in 0..200 {
        if hi - lo <= 1e-12 * hi {
            break;
        }
        let mid = if g_lo.is_finite() && g_hi.is_finite() && g_hi != g_lo {
            let m = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
            if m > lo && m < hi {
                m
            } else {
                0.5 * (lo + hi)
            }
        } else {
            0.5 * (lo + hi)
        };
        let gm = g(mid);
        if gm == 0.0 {
            return Ok(mid);
        }
        if gm < 0.0 {
            lo = mid;
            g_lo = gm;
            if side == -1 && g_hi.is_finite() {
                g_hi *= 0.5;
            }
            side = -1;
        } else {
            hi = mid;
            g_hi = gm;
            if side == 1 && g_lo.is_finite() {
                g_lo *= 0.5;
            }
            side = 1;
        }
    }
    Ok(if g_lo.is_finite() && g_hi.is_finite() && g_hi != g_lo {
        (lo * g_hi - hi * g_lo) / (g_hi - g_lo)
    } else {
        0.5 * (lo + hi)
    })
}

impl StaticSolution {
    /// θ0(0) only, without keeping nodes or locating the lowest point (for the trim).
    fn solve_anchor_angle(p: &Parameters, op: &OperatingPoint) -> Result<f64, ModelError> {
        let top = top_state(p, op)?;
        let rhs = Rhs::new(p, op.wind_speed, top.tension + p.cable_weight());
        let tol = tolerance(p, top.tension);
        let y = integrate(
            |_s, y| rhs.eval(y),
            p.cable_length,
            [top.tension, top.angle, 0.0, 0.0],
            0.0,
            &tol,
            0.0,
            |_, _| {},
        )
        .map_err(|e| ode_error(e, p.cable_length))?;
        Ok(y[1])
    }
}

/// The smallest equal rotor speed that makes the static state physical (the touch-down trim,
/// rounded up to a whole rad/s), if it exists within the declared rotor-speed range (a fix must be
/// a value the FMU accepts).
pub fn minimum_physical_rotor_speed(p: &Parameters, op: &OperatingPoint) -> Option<f64> {
    trim_rotor_speed(p, op, 0.0)
        .ok()
        .map(|w| w.ceil())
        .filter(|&w| w <= crate::params::ROTOR_SPEED_RANGE.1)
}

/// The message of [`ModelError::Unphysical`] for a model that cannot represent `sol`: why, and what
/// to change.
///
/// The trim speed is named only where the statics at it are physical (checked): in a strongly
/// sheared wind the trim found along the uniform wind's branch can leave the cable below the
/// anchor, and the lumped model is then the fix.
pub fn unphysical_message(p: &Parameters, op: &OperatingPoint, sol: &StaticSolution) -> Refusal {
    let why = sol.unphysical_reason().unwrap_or_default();
    let rotors = trim_fix(p, op, |s| s.summary.physical);
    let unlifted = match rotors {
        Some(_) => String::new(),
        None => format!(
            "; no equal rotor speed up to {} rad/s lifts it",
            number_text::number(crate::params::ROTOR_SPEED_RANGE.1)
        ),
    };
    let lumped = lumped_fix();
    let unphysical = Fix::set(Setting::equal("allow_unphysical_statics", 1.0))
        .because("for a paper-fidelity study");
    Refusal::new(
        format!("{why}; the Galerkin model has no ground{unlifted}"),
        [rotors, Some(lumped), Some(unphysical)]
            .into_iter()
            .flatten()
            .collect(),
    )
}

/// The touch-down trim's rotor speed as a fix, where the statics at it solve and `accept` the
/// solution (checked: in a strongly sheared wind the trim of the uniform wind can miss).
fn trim_fix(
    p: &Parameters,
    op: &OperatingPoint,
    accept: impl Fn(&StaticSolution) -> bool,
) -> Option<Fix> {
    let holds = |w: f64| {
        let mut at = *op;
        at.rotor_speeds = [w; 4];
        StaticSolution::solve(p, &at).is_ok_and(|s| accept(&s))
    };
    minimum_physical_rotor_speed(p, op)
        .filter(|&w| holds(w))
        .map(|w| {
            Fix::set(Setting::at_least(ALL_ROTOR_SPEEDS, w)).because(format!(
                "(the trim to anchor angle 0 at wind {} m/s)",
                number_text::approx(op.wind_speed)
            ))
        })
}

/// The lumped model as a fix for what the Galerkin model cannot hold.
fn lumped_fix() -> Fix {
    Fix::set(Setting::equal(
        "tether_model",
        TetherKind::Lumped as i64 as f64,
    ))
    .because("(which models the cable on the ground)")
}

/// The refusal of the Galerkin model when its statics have no equilibrium (`reason`: the tension
/// vanishes along the cable, docs/model.md §3.2): the rotor speed of the touch-down trim, at which
/// the continuous cable is fully suspended, if one in range exists, and the lumped model, which
/// lays the part the rotors cannot hold on the ground.
///
/// The trim speed is named only where the statics have an equilibrium at it (checked): in a
/// strongly sheared wind the trim found in the uniform wind can leave the sheared iteration as
/// unsettled as before, and the lumped model is then the fix.
pub fn no_equilibrium_message(p: &Parameters, op: &OperatingPoint, reason: &str) -> Refusal {
    let rotors = trim_fix(p, op, |_| true);
    let lumped = lumped_fix();
    Refusal::new(
        format!("no static equilibrium of the Galerkin model: {reason}"),
        [rotors, Some(lumped)].into_iter().flatten().collect(),
    )
}
