//! The BEMT rotor of the paper's UAV: the blade design of a small-UAV propeller of the paper's
//! size, and the collective pitch that makes its hover thrust the paper's eq (16) value k1·Ω²
//! (docs/model.md §16.4).

use super::bemt::{rotor_loads, DiscFlow};
use super::set::{RotorFlow, RotorSet};
use super::{RotorGeometry, BLADE_PITCH_RANGE};
use crate::numerics::math;
use crate::params::{OperatingPoint, ParamError, Parameters, RotorModel};

/// The blade of a rotor, without its radius and pitch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BladeDesign {
    /// N_b.
    pub blade_count: u32,
    /// c (m).
    pub blade_chord: f64,
    /// θ_tw (rad).
    pub blade_twist: f64,
    /// a (1/rad).
    pub lift_curve_slope: f64,
    /// C_d0.
    pub profile_drag_coefficient: f64,
}

/// A two-blade 16-inch (0.405 m, the paper's propeller: A = 0.129 m², Table 1) carbon propeller
/// as flown on 5–6 kg multirotors: chord 30 mm at ¾ radius (σ = 0.094 at R = 0.2026 m), −0.3 rad
/// (−17°) linear washout as the linear stand-in for the propeller's helical twist, a = 5.7/rad
/// (2π less 10 % for the Reynolds number ≈ 1.5·10⁵ at ¾ radius) and C_d0 = 0.03 (low-Reynolds
/// section drag). These are representative values, not a measured propeller: only the pitch is
/// calibrated ([`calibrate_pitch`]); the figure of merit they give at hover is 0.63 (docs/model.md §16.4).
pub const SMALL_UAV_BLADE: BladeDesign = BladeDesign {
    blade_count: 2,
    blade_chord: 0.03,
    blade_twist: -0.3,
    lift_curve_slope: 5.7,
    profile_drag_coefficient: 0.03,
};

/// The collective pitch θ_75 at which `geometry` (its own pitch ignored) gives `target_thrust` (N)
/// at rotor speed Ω (rad/s) in air of density ρ with the disc flow `flow`. Thrust increases with
/// the pitch (at a fixed inflow the blade thrust does, and the momentum side is increasing), so
/// bisection over [`BLADE_PITCH_RANGE`] finds it to the last bit of θ (≈ 1e-16 relative in
/// thrust). Refuses a target outside the thrusts the pitch range gives.
pub fn calibrate_pitch(
    geometry: &RotorGeometry,
    rho: f64,
    omega: f64,
    flow: DiscFlow,
    target_thrust: f64,
) -> Result<f64, ParamError> {
    let thrust = |pitch: f64| {
        let g = RotorGeometry {
            blade_pitch: pitch,
            ..*geometry
        };
        rotor_loads(&g, rho, omega, flow).thrust
    };
    let (mut lo, mut hi) = BLADE_PITCH_RANGE;
    let (t_lo, t_hi) = (thrust(lo), thrust(hi));
    if !(target_thrust >= t_lo && target_thrust <= t_hi) {
        return Err(ParamError {
            name: "blade_pitch",
            value: target_thrust,
            allowed: format!(
                "a target thrust (here the value shown, N) between {t_lo:.6} and {t_hi:.6} N, what \
                 blade pitches {lo} ..= {hi} rad give at {omega} rad/s; change blade_chord or \
                 rotor_radius, or the thrust asked for"
            ),
            fixes: Vec::new(),
        });
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid == lo || mid == hi {
            break;
        }
        if thrust(mid) < target_thrust {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let best = if (thrust(lo) - target_thrust).abs() <= (thrust(hi) - target_thrust).abs() {
        lo
    } else {
        hi
    };
    Ok(best)
}

/// The BEMT rotor of the paper's UAV: radius from the propeller area A (R = √(A/π)), the blade of
/// [`SMALL_UAV_BLADE`], and the pitch at which its hover thrust in still air at `hover_speed`
/// (rad/s; the paper's 482 rad/s) equals eq (16)'s k1·Ω² (at V = 0 eq (16) is
/// 2ρA v_h² = k1Ω²).
pub fn paper_hover_rotor(
    params: &Parameters,
    hover_speed: f64,
) -> Result<RotorGeometry, ParamError> {
    let blade = SMALL_UAV_BLADE;
    let mut g = RotorGeometry {
        radius: (params.propeller_area / std::f64::consts::PI).sqrt(),
        blade_count: blade.blade_count,
        blade_chord: blade.blade_chord,
        blade_pitch: 0.0,
        blade_twist: blade.blade_twist,
        lift_curve_slope: blade.lift_curve_slope,
        profile_drag_coefficient: blade.profile_drag_coefficient,
    };
    g.validate()?;
    let target = params.lift_coefficient * hover_speed * hover_speed;
    g.blade_pitch = calibrate_pitch(&g, params.air_density, hover_speed, DiscFlow::HOVER, target)?;
    Ok(g)
}

/// The collective pitch θ_75 at which the blade-element rotor of `p` (its own pitch ignored) gives
/// eq (16)'s thrust per rotor at the static state of `op`'s wind and first rotor speed: the UAV at
/// rest at the trim attitude in the horizontal wind V̄, so the disc, pitched downwind by φ, sees
/// V_c = −V̄ sin φ and V_e = V̄ cos φ (docs/model.md §16.4). `DEFAULT_BLADE_PITCH` is this at the
/// base case (C110). Both thrusts come from [`RotorSet`] (model 1 and model 2 of one interface).
pub fn static_state_pitch(p: &Parameters, op: &OperatingPoint) -> Result<f64, ParamError> {
    let (s, c) = math::sin_cos(p.pitch_angle);
    let (v, omega) = (op.wind_speed, op.rotor_speeds[0]);
    let flow = RotorFlow {
        wind_world: [v, 0.0, 0.0],
        thrust_axis_world: [s, c, 0.0],
        air_body: [v * c, 0.0, -v * s],
    };
    let eq16 = RotorSet::new(&Parameters {
        rotor_model: RotorModel::MomentumEq16,
        ..p.clone()
    })?;
    let target = eq16.loads(0, omega, &flow).thrust;
    let geometry = RotorGeometry::from_params(p);
    let disc = DiscFlow {
        climb_speed: flow.air_body[2],
        edgewise_speed: flow.air_body[0],
    };
    calibrate_pitch(&geometry, p.air_density, omega, disc, target)
}
