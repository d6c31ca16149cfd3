//! Static equilibrium of the discrete cable, including the part resting on the ground.
//!
//! The unknowns are the positions of the free nodes 1..=N; the equations are the force balances of
//! [`super::forces::node_forces`] at zero velocity in the mean wind, i.e. exactly the dynamic
//! right-hand side, so the model starts at rest with no start-up transient. The start is the
//! drag-free elastic chain of the UAV's net load (with the segments whose vertical force would point
//! down laid on the ground when the ground is on). Newton's method first solves the smooth problem
//! in which segments may also carry compression (the tension-only law has a kink at zero strain that
//! stalls Newton when some tensions are small); if no segment is compressed there, that is the
//! answer, and in any case it starts Newton on the real tension-only problem, with a banded
//! finite-difference Jacobian (each node only sees its neighbours: three colours × two coordinates
//! give the whole block-tridiagonal matrix in six residual evaluations), a block-tridiagonal solve,
//! a backtracking line search and, when a step does not reduce the residual, Levenberg–Marquardt
//! regularisation. If the direct solve fails, the cable drag is switched on gradually (continuation).
//! Shooting down the chain is not used: through the grounded part every node multiplies an error of
//! the UAV height by about k_g L0²/T, so it is hopelessly ill-conditioned with a stiff ground.

mod globalised;
mod guess;
mod newton;

use super::forces::CableConstants;
use crate::loads::uav_loads;
use crate::numerics::math;
use crate::params::Parameters;
use crate::wind::ShearProfile;
use guess::{catenary_guess, continuous_guess};
use newton::{newton, Residual};

/// mean wind V̄_ref over the shear profile, and the rotor speeds whose lift depends on the wind at
/// the UAV's height (docs/model.md §14.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct StaticWind {
    /// V̄_ref (m/s).
    pub mean: f64,
    /// The profile f(z).
    pub profile: ShearProfile,
    /// Ω_1..Ω_4 (rad/s).
    pub rotor_speeds: [f64; 4],
}

impl StaticWind {
    /// The mean wind at height `z` (m/s).
    pub fn at(&self, z: f64) -> f64 {
        match self.profile {
            ShearProfile::Uniform => self.mean,
            profile => profile.factor(z) * self.mean,
        }
    }

    /// The height at which the profile is 1: the reference height, or any height when uniform.
    fn at_reference(&self) -> f64 {
        match self.profile {
            ShearProfile::Uniform => 0.0,
            ShearProfile::Power {
                reference_height, ..
            }
            | ShearProfile::Log {
                reference_height, ..
            } => reference_height,
        }
    }

    /// The UAV's net load at rest at height `z`.
    fn uav_force(&self, p: &Parameters, z: f64) -> [f64; 2] {
        uav_loads(p, self.at(z), &self.rotor_speeds, [0.0, 0.0]).force
    }
}

/// The converged static node positions (nodes 0..=N, node 0 the anchor at the origin).
#[derive(Debug, Clone)]
pub(crate) struct StaticShape {
    /// Node positions (m).
    pub positions: Vec<[f64; 2]>,
    /// Largest remaining force imbalance over the nodes (N).
    pub residual: f64,
}

/// Solves the static equilibrium in the mean wind `static_wind`.
pub(crate) fn solve_statics(
    c: &CableConstants,
    p: &Parameters,
    static_wind: &StaticWind,
) -> Result<StaticShape, String> {
    solve_statics_with(c, p, static_wind, true)
}

/// [`solve_statics`]' Newton path alone, without the globalised stage 3: `None` where that stage
/// would be needed. What the discretisation estimate of an initialization uses (docs/model.md
/// §6.3.3), so that an instance's start never pays for the continuations a second time.
pub(crate) fn solve_statics_by_newton(
    c: &CableConstants,
    p: &Parameters,
    static_wind: &StaticWind,
) -> Option<StaticShape> {
    solve_statics_with(c, p, static_wind, false).ok()
}

fn solve_statics_with(
    c: &CableConstants,
    p: &Parameters,
    static_wind: &StaticWind,
    globalise: bool,
) -> Result<StaticShape, String> {
    // the guesses take the wind at the reference height (the Newton iteration then sees the profile)
    let wind = static_wind.mean;
    let uav_force = static_wind.uav_force(p, static_wind.at_reference());
    let scale = math::hypot(uav_force[0], uav_force[1])
        .max(c.weight_per_length * c.segment_length * c.segments as f64)
        .max(1e-3);
    // 1e-11 of the loads, but not below the round-off of the segment forces EA·ε·|r|/L0.
    let roundoff = 4.0 * f64::EPSILON * c.axial_stiffness * c.segments as f64;
    let tolerance = 1e-11 * scale.max(1.0) + roundoff;
    let stiffness_scale = c.axial_stiffness / c.segment_length;
    let guess =
        continuous_guess(c, p, wind, uav_force).unwrap_or_else(|| catenary_guess(c, uav_force));
    let finish = |positions: Vec<[f64; 2]>, residual: f64| {
        let mut all = Vec::with_capacity(positions.len() + 1);
        all.push([0.0, 0.0]);
        all.extend(positions);
        StaticShape {
            positions: all,
            residual,
        }
    };
    // 1. The smooth problem: segments may carry compression. If no segment ends up compressed,
    //    this is also the solution of the tension-only cable; otherwise it is a good start.
    let mut smooth_constants = c.clone();
    smooth_constants.bilateral = true;
    let mut smooth = Residual::new(&smooth_constants, p, static_wind);
    let smooth_solution = newton(&mut smooth, guess.clone(), tolerance, stiffness_scale);
    let mut direct = Residual::new(c, p, static_wind);
    if let Some((z, _)) = &smooth_solution {
        if let Some((z, res)) = newton(&mut direct, z.clone(), tolerance, stiffness_scale) {
            return Ok(finish(z, res));
        }
    }
    // 2. The tension-only cable from the chain guess.
    if let Some((z, res)) = newton(&mut direct, guess.clone(), tolerance, stiffness_scale) {
        return Ok(finish(z, res));
    }
    // Continuation in the cable drag: 0 → full, each solution the next start.
    let mut z = guess.clone();
    let steps = 8;
    for k in 0..=steps {
        let mut scaled = p.clone();
        scaled.cable_normal_drag_coefficient *= k as f64 / steps as f64;
        scaled.cable_tangential_drag_coefficient *= k as f64 / steps as f64;
        let mut res = Residual::new(c, &scaled, static_wind);
        match newton(&mut res, z.clone(), tolerance, stiffness_scale) {
            Some((zk, r)) => {
                z = zk;
                if k == steps {
                    return Ok(finish(z, r));
                }
            }
            None => break,
        }
    }
    if !globalise {
        return Err("the Newton path did not converge".into());
    }
    globalised_statics(c, p, static_wind, &guess, scale, tolerance).map(|(z, res)| finish(z, res))
}

/// Stage 3 of [`solve_statics`], when the Newton path fails (docs/model.md §6.3.2): ΨTC with the
/// closed-form Jacobian from the guess; with shear, when that finds the UAV on the ground, the
/// shear homotopy from the uniform wind's equilibrium (the branch a hovering UAV follows); then the
/// homotopy from a soft cable in still air.
fn globalised_statics(
    c: &CableConstants,
    p: &Parameters,
    static_wind: &StaticWind,
    guess: &[[f64; 2]],
    scale: f64,
    tolerance: f64,
) -> Result<(Vec<[f64; 2]>, f64), String> {
    let tolerance_of = |q: &CableConstants| {
        1e-11 * scale.max(1.0) + 4.0 * f64::EPSILON * q.axial_stiffness * q.segments as f64
    };
    let hovers = |z: &[[f64; 2]]| z.last().is_some_and(|r| r[1] > 0.0);
    let mut direct = Residual::new(c, p, static_wind);
    let found = globalised::pseudo_transient(&mut direct, guess.to_vec(), tolerance);
    let sheared = static_wind.profile != ShearProfile::Uniform;
    if sheared && !found.as_ref().is_some_and(|(z, _)| hovers(z)) {
        let uniform = StaticWind {
            profile: ShearProfile::Uniform,
            ..*static_wind
        };
        let mut flat = p.clone();
        flat.wind_shear_exponent = 0.0;
        if let Ok(shape) = solve_statics(c, &flat, &uniform) {
            let start = shape.positions[1..].to_vec();
            let path = globalised::Homotopy::Shear;
            if let Some((z, res)) =
                globalised::continuation(c, p, static_wind, path, Some(start), tolerance_of)
            {
                if hovers(&z) || found.is_none() {
                    return Ok((z, res));
                }
            }
        }
    }
    if let Some(found) = found {
        return Ok(found);
    }
    let path = globalised::Homotopy::SoftAndStill { loads: scale };
    if let Some(found) = globalised::continuation(c, p, static_wind, path, None, tolerance_of) {
        return Ok(found);
    }
    // a stiff cable whose drag dominates: from a soft one in the same wind (docs/model.md §6.3.2)
    let path = globalised::Homotopy::SoftInWind { loads: scale };
    if let Some(found) = globalised::continuation(c, p, static_wind, path, None, tolerance_of) {
        return Ok(found);
    }
    let uav_force = static_wind.uav_force(p, static_wind.at_reference());
    Err(format!(
        "Newton's method on the {} node positions did not converge (net UAV load ({:.4}, {:.4}) N)",
        c.segments, uav_force[0], uav_force[1]
    ))
}

#[cfg(test)]
mod tests;
