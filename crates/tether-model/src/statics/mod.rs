//! The static equilibrium of the continuous cable (docs/model.md §3) and the rotor-speed trim.
//!
//! With u ≡ 0, eqs (9)–(10) at the mean wind V̄ are four first-order ODEs in the arc length s:
//!
//! ```text
//! dP/ds  = ρ g sin θ0 − F_t0,            F_t0 = ½ ρ_f C_dt d (V̄ cos θ0)|V̄ cos θ0|
//! dθ0/ds = K = [ρ g cos θ0 + ½ ρ_f C_dn d V̄|V̄| sin θ0 |sin θ0|] / P
//! dx0/ds = cos θ0,   dy0/ds = sin θ0
//! ```
//!
//! (F_t0 = 0 with the default C_dt = 0; when C_dt > 0 it is in the statics as in the dynamics, so
//! q = 0 stays an equilibrium.) The UAV balance, eqs (12)–(13) with u = 0, gives the top state
//! explicitly: P(l) (cos θ0(l), sin θ0(l)) = F_L n_L + F_D n_D − m g e_y. So the equilibrium is an
//! initial-value problem integrated from s = l down to the anchor (adaptive Dormand–Prince 5(4),
//! rtol 1e-12), followed by the translation that puts the anchor at the origin. No shooting is
//! needed; the tests solve the same problem the other way round as a check (forward shooting).

pub mod ode;
mod query;
mod rhs;
#[cfg(test)]
mod shooting;
mod trim;

pub use query::{ForwardResidual, StaticPoint};
pub use rhs::STATIC_RTOL;
#[cfg(test)]
pub use shooting::{shoot_forward, ShootingResult};
pub use trim::{
    minimum_physical_rotor_speed, no_equilibrium_message, trim_rotor_speed, unphysical_message,
};

use super::params::{OperatingPoint, Parameters};
use super::system::{ModelError, StaticSummary};
use super::wind::ShearProfile;
use ode::{integrate, Tolerance, Y};
use rhs::{ode_error, tolerance, top_state_in, Rhs};

/// The continuous static equilibrium at the mean wind and the operating point's rotor speeds.
///
/// It keeps the accepted integration nodes; [`StaticSolution::at`] re-integrates from the nearest
/// node, so every quantity is available at any s with the integrator's accuracy.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticSolution {
    rhs: Rhs,
    tol: Tolerance,
    length: f64,
    mean_wind: f64,
    rotor_speeds: [f64; 4],
    /// Node arc lengths, ascending, from 0 to l.
    node_s: Vec<f64>,
    /// Node states [P, θ0, X, Y] in raw coordinates (UAV at the origin).
    node_y: Vec<Y>,
    /// Raw coordinates of the anchor (subtracted to put the anchor at the origin).
    anchor_raw: [f64; 2],
    lift: f64,
    uav_drag: f64,
    top_force: [f64; 2],
    summary: StaticSummary,
}

impl StaticSolution {
    /// Solves the static equilibrium of docs/model.md §3 at `op.wind_speed` and `op.rotor_speeds`.
    ///
    /// Errors with [`ModelError::NoEquilibrium`] when the cable tension vanishes somewhere (the UAV
    /// cannot hold the cable) or the loads balance exactly at the UAV. An unphysical state (cable or
    /// UAV below the anchor) is *not* an error here: it is flagged in the summary.
    ///
    /// With a shear profile (docs/model.md §14.2) the wind along the cable and at the UAV depends
    /// on the UAV's height, which the integration yields: the solution is iterated on that height
    /// (starting from the uniform wind's) until it changes by less than 1e-12 l.
    pub fn solve(p: &Parameters, op: &OperatingPoint) -> Result<Self, ModelError> {
        let uniform = Self::solve_at(p, op, ShearProfile::Uniform, 0.0)?;
        let profile = ShearProfile::of(p);
        if profile == ShearProfile::Uniform {
            return Ok(uniform);
        }
        let l = p.cable_length;
        let mut height = uniform.summary.uav_y;
        for _ in 0..200 {
            let sol = Self::solve_at(p, op, profile, height)?;
            let next = sol.summary.uav_y;
            if (next - height).abs() <= 1e-12 * l {
                return Ok(sol);
            }
            height = next;
        }
        Err(ModelError::NoEquilibrium(format!(
            "the sheared static state did not settle on a UAV height (last {height:.6} m): \
             reduce wind_shear_exponent or use tether_model = lumped"
        )))
    }

    /// The static equilibrium with the profile `profile` and the UAV at `uav_height` above the
    /// anchor (for the profile only).
    fn solve_at(
        p: &Parameters,
        op: &OperatingPoint,
        profile: ShearProfile,
        uav_height: f64,
    ) -> Result<Self, ModelError> {
        let wind_at_uav = match profile {
            ShearProfile::Uniform => op.wind_speed,
            profile => profile.factor(uav_height) * op.wind_speed,
        };
        let top = top_state_in(p, op, wind_at_uav)?;
        let l = p.cable_length;
        let mut rhs = Rhs::new(p, op.wind_speed, top.tension + p.cable_weight());
        rhs.profile = profile;
        rhs.uav_height = uav_height;
        let tol = tolerance(p, top.tension);
        let mut node_s = vec![l];
        let y_top: Y = [top.tension, top.angle, 0.0, 0.0];
        let mut node_y = vec![y_top];
        let f = |_s: f64, y: &Y| rhs.eval(y);
        let y_anchor = integrate(f, l, y_top, 0.0, &tol, 0.0, |s, y| {
            node_s.push(s);
            node_y.push(*y);
        })
        .map_err(|e| ode_error(e, l))?;
        node_s.reverse();
        node_y.reverse();
        let anchor_raw = [y_anchor[2], y_anchor[3]];
        let mut sol = StaticSolution {
            rhs,
            tol,
            length: l,
            mean_wind: op.wind_speed,
            rotor_speeds: op.rotor_speeds,
            node_s,
            node_y,
            anchor_raw,
            lift: top.lift,
            uav_drag: top.drag,
            top_force: top.force,
            summary: StaticSummary::default(),
        };
        let (lowest_s, lowest_height) = sol.find_lowest_point();
        let uav_y = -anchor_raw[1];
        let tol_h = 1e-9 * l;
        sol.summary = StaticSummary {
            top_tension: top.tension,
            top_angle: top.angle,
            bottom_tension: y_anchor[0],
            bottom_angle: y_anchor[1],
            uav_x: -anchor_raw[0],
            uav_y,
            uav_z: 0.0,
            lowest_height,
            lowest_s,
            on_ground_length: 0.0,
            physical: lowest_height >= -tol_h && uav_y >= -tol_h,
        };
        Ok(sol)
    }

    /// The summary (tensions, angles, UAV position, lowest point, `physical` flag).
    pub fn summary(&self) -> &StaticSummary {
        &self.summary
    }

    /// Whether the state is physical for a ground anchor (cable and UAV nowhere below the anchor).
    pub fn is_physical(&self) -> bool {
        self.summary.physical
    }

    /// Cable length l (m).
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The mean wind V̄ the equilibrium was computed at (m/s).
    pub fn mean_wind(&self) -> f64 {
        self.mean_wind
    }

    /// The rotor speeds the equilibrium was computed at (rad/s).
    pub fn rotor_speeds(&self) -> [f64; 4] {
        self.rotor_speeds
    }

    /// Total rotor lift F_L at V̄ (N).
    pub fn lift(&self) -> f64 {
        self.lift
    }

    /// UAV drag F_D at rest in V̄ (N).
    pub fn uav_drag(&self) -> f64 {
        self.uav_drag
    }

    /// Lift + drag + weight on the UAV at rest, global frame (N): equals P(l) e1(l).
    pub fn top_force(&self) -> [f64; 2] {
        self.top_force
    }

    /// The integration nodes' arc lengths (ascending, 0 to l).
    pub fn node_arc_lengths(&self) -> &[f64] {
        &self.node_s
    }
}

#[cfg(test)]
mod tests;
