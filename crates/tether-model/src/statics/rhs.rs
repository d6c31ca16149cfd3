//! The right-hand side of the static cable ODEs of docs/model.md §3 and the top state the UAV's
//! force balance (eqs 12–13 with u = 0) gives them.

use super::ode::{OdeError, Tolerance, Y};
use crate::loads::uav_loads;
use crate::numerics::math;
use crate::params::{OperatingPoint, Parameters};
use crate::system::ModelError;
use crate::wind::ShearProfile;

/// Relative tolerance of the static integration.
pub const STATIC_RTOL: f64 = 1e-12;

/// The constants of the static right-hand side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Rhs {
    /// ρ g (N/m).
    pub(super) rho_g: f64,
    /// ½ ρ_f C_dn d V̄|V̄| (N/m).
    pub(super) normal_drag: f64,
    /// ½ ρ_f C_dt d (N·s²/m³).
    pub(super) tangential_drag_coefficient: f64,
    /// V̄ (m/s): the wind at every height, or with shear at the reference height.
    pub(super) wind: f64,
    /// Tension below which the cable is declared slack (N).
    pub(super) tension_floor: f64,
    /// The shear profile (docs/model.md §14.2).
    pub(super) profile: ShearProfile,
    /// Height of the raw origin (the UAV) above the anchor, for the profile (m).
    pub(super) uav_height: f64,
    /// ½ ρ_f C_dn d (N·s²/m³), for the wind at each height.
    pub(super) normal_drag_coefficient: f64,
}

impl Rhs {
    pub(super) fn new(p: &Parameters, wind: f64, tension_scale: f64) -> Self {
        Rhs {
            rho_g: p.cable_linear_density * p.gravity,
            normal_drag: 0.5
                * p.air_density
                * p.cable_normal_drag_coefficient
                * p.cable_diameter
                * wind
                * wind.abs(),
            tangential_drag_coefficient: 0.5
                * p.air_density
                * p.cable_tangential_drag_coefficient
                * p.cable_diameter,
            wind,
            tension_floor: 1e-9 * tension_scale,
            profile: ShearProfile::Uniform,
            uav_height: 0.0,
            normal_drag_coefficient: 0.5
                * p.air_density
                * p.cable_normal_drag_coefficient
                * p.cable_diameter,
        }
    }

    /// (dP/ds, K) at tension `p`, angle `theta` and raw height `raw_y` (below the UAV).
    pub(super) fn slopes(&self, p: f64, theta: f64, raw_y: f64) -> (f64, f64) {
        let (s, c) = math::sin_cos(theta);
        let (wind, normal_drag) = match self.profile {
            ShearProfile::Uniform => (self.wind, self.normal_drag),
            profile => {
                let v = profile.factor(self.uav_height + raw_y) * self.wind;
                (v, self.normal_drag_coefficient * v * v.abs())
            }
        };
        let vt = wind * c;
        let ft = self.tangential_drag_coefficient * vt * vt.abs();
        let dp = self.rho_g * s - ft;
        let k = (self.rho_g * c + normal_drag * s * s.abs()) / p;
        (dp, k)
    }

    pub(super) fn eval(&self, y: &Y) -> Result<Y, String> {
        let (p, theta) = (y[0], y[1]);
        if p.is_nan() || p <= self.tension_floor || !theta.is_finite() {
            return Err(format!(
                "the cable tension vanishes (P = {p:.3e} N): the UAV cannot hold the cable up"
            ));
        }
        let (dp, k) = self.slopes(p, theta, y[3]);
        let (s, c) = math::sin_cos(theta);
        Ok([dp, k, c, s])
    }
}

pub(super) fn ode_error(e: OdeError, length: f64) -> ModelError {
    match e {
        OdeError::Rhs { s, reason } => {
            ModelError::NoEquilibrium(format!("{reason} (at s = {s:.3} m of l = {length} m)"))
        }
        OdeError::StepTooSmall { s } => ModelError::NoEquilibrium(format!(
            "the static integration stalled at s = {s:.3} m of l = {length} m"
        )),
    }
}

/// The top state: the UAV force balance (eqs 12–13 with u = 0) gives P(l) and θ0(l).
pub(super) struct Top {
    pub(super) lift: f64,
    pub(super) drag: f64,
    pub(super) force: [f64; 2],
    pub(super) tension: f64,
    pub(super) angle: f64,
}

pub(super) fn top_state(p: &Parameters, op: &OperatingPoint) -> Result<Top, ModelError> {
    top_state_in(p, op, op.wind_speed)
}

/// [`top_state`] in the wind `wind` at the UAV.
pub(super) fn top_state_in(
    p: &Parameters,
    op: &OperatingPoint,
    wind: f64,
) -> Result<Top, ModelError> {
    let loads = uav_loads(p, wind, &op.rotor_speeds, [0.0, 0.0]);
    let [fx, fy] = loads.force;
    let tension = math::hypot(fx, fy);
    if tension.is_nan() || tension <= 0.0 || !tension.is_finite() {
        return Err(ModelError::NoEquilibrium(format!(
            "the UAV loads balance exactly (lift {:.4} N, drag {:.4} N, weight {:.4} N): the cable \
             carries no tension at the UAV",
            loads.lift,
            loads.drag,
            p.uav_weight()
        )));
    }
    Ok(Top {
        lift: loads.lift,
        drag: loads.drag,
        force: loads.force,
        tension,
        angle: math::atan2(fy, fx),
    })
}

pub(super) fn tolerance(p: &Parameters, tension: f64) -> Tolerance {
    Tolerance {
        rtol: STATIC_RTOL,
        scale: [tension, 1.0, p.cable_length, p.cable_length],
    }
}
