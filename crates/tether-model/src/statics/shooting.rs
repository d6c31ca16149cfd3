//! The static problem solved the other way round, as the tests' check of the top-down solution:
//! forward shooting from the anchor with Newton on the two top equations (docs/model.md §3.2).

use super::ode::Y;
use super::query::integrate_forward_raw;
use super::rhs::{tolerance, top_state, Rhs};
use crate::numerics::math;
use crate::params::{OperatingPoint, Parameters};
use crate::system::ModelError;

/// The result of [`shoot_forward`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShootingResult {
    /// Anchor tension P(0) (N).
    pub bottom_tension: f64,
    /// Anchor angle θ0(0) (rad).
    pub bottom_angle: f64,
    /// UAV position reached (m).
    pub uav_position: [f64; 2],
    /// |P(l) e1(l) − (UAV force balance)| at the solution (N).
    pub residual: f64,
    /// Newton iterations used.
    pub iterations: usize,
}

/// The equivalent forward shooting: guess (P(0), θ0(0)), integrate from the anchor, and Newton on
/// the two top equations P(l) cos θ0(l) = F_x, P(l) sin θ0(l) = F_y (docs/model.md §3.2).
pub fn shoot_forward(
    p: &Parameters,
    op: &OperatingPoint,
    guess: [f64; 2],
) -> Result<ShootingResult, ModelError> {
    let top = top_state(p, op)?;
    let rhs = Rhs::new(p, op.wind_speed, top.tension + p.cable_weight());
    let tol = tolerance(p, top.tension);
    let l = p.cable_length;
    let residual = |x: [f64; 2]| -> Result<([f64; 2], Y), ModelError> {
        let y = integrate_forward_raw(&rhs, &tol, l, x[0], x[1])?;
        Ok((
            [
                y[0] * math::cos(y[1]) - top.force[0],
                y[0] * math::sin(y[1]) - top.force[1],
            ],
            y,
        ))
    };
    let mut x = guess;
    let (mut r, mut y) = residual(x)?;
    for it in 0..60 {
        let norm = math::hypot(r[0], r[1]);
        if norm <= 1e-11 * top.tension.max(1.0) {
            return Ok(ShootingResult {
                bottom_tension: x[0],
                bottom_angle: x[1],
                uav_position: [y[2], y[3]],
                residual: norm,
                iterations: it,
            });
        }
        let hp = 1e-6 * x[0].abs().max(1e-3);
        let ha = 1e-7;
        let (rp, _) = residual([x[0] + hp, x[1]])?;
        let (ra, _) = residual([x[0], x[1] + ha])?;
        let j = [
            [(rp[0] - r[0]) / hp, (ra[0] - r[0]) / ha],
            [(rp[1] - r[1]) / hp, (ra[1] - r[1]) / ha],
        ];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if det == 0.0 || !det.is_finite() {
            break;
        }
        let dx = [
            (j[1][1] * r[0] - j[0][1] * r[1]) / det,
            (-j[1][0] * r[0] + j[0][0] * r[1]) / det,
        ];
        // Damped step: halve until the residual decreases and the tension stays positive.
        let mut lambda = 1.0;
        let mut accepted = false;
        for _ in 0..30 {
            let trial = [x[0] - lambda * dx[0], x[1] - lambda * dx[1]];
            if trial[0] > 0.0 {
                if let Ok((rt, yt)) = residual(trial) {
                    if math::hypot(rt[0], rt[1]) < norm {
                        x = trial;
                        r = rt;
                        y = yt;
                        accepted = true;
                        break;
                    }
                }
            }
            lambda *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    let norm = math::hypot(r[0], r[1]);
    if norm <= 1e-8 * top.tension.max(1.0) {
        return Ok(ShootingResult {
            bottom_tension: x[0],
            bottom_angle: x[1],
            uav_position: [y[2], y[3]],
            residual: norm,
            iterations: 60,
        });
    }
    Err(ModelError::NoEquilibrium(format!(
        "forward shooting did not converge (residual {norm:.3e} N)"
    )))
}
