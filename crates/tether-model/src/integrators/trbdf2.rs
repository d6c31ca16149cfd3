//! TR-BDF2 (Bank et al. 1985; as an embedded Runge–Kutta pair: Hosea & Shampine, *Analysis and
//! implementation of TR-BDF2*, Appl. Numer. Math. 20, 1996): a trapezoidal stage to t + γh, then a
//! BDF2 stage to t + h, γ = 2 − √2. It is second order, L-stable and stiffly accurate, and both
//! implicit stages have the same diagonal coefficient d = γ/2, so one Newton matrix serves both.
//! As a three-stage ESDIRK:
//!
//! ```text
//! c = (0, γ, 1),  A = [[0, 0, 0], [d, d, 0], [w, w, d]],  b = (w, w, d),  w = √2/4,
//! b̂ = ((1 − w)/3, (3w + 1)/3, d/3)   (third order, for the error estimate only)
//! ```
//!
//! The estimate h Σ (b_i − b̂_i) K_i is filtered by (I − h d J)⁻¹ (Hosea & Shampine §3, after
//! Shampine's filter for implicit methods), which keeps the stiff, already damped components from
//! forcing tiny steps. Stages are solved by a simplified Newton iteration with the chain's
//! block-tridiagonal Jacobian ([`super::chain`]), kept across steps and re-evaluated only when
//! the iteration converges too slowly.

use super::newton::{Failure, ImplicitStages};
use super::stiff::StiffStages;
use super::{IntegrationStats, Step};
use crate::system::TetherSystem;

const GAMMA: f64 = 2.0 - std::f64::consts::SQRT_2;
pub(crate) const D: f64 = GAMMA / 2.0;
const W: f64 = std::f64::consts::SQRT_2 / 4.0;
const E: [f64; 3] = [W - (1.0 - W) / 3.0, W - (3.0 * W + 1.0) / 3.0, D - D / 3.0];

/// Workspace of TR-BDF2.
#[derive(Debug, Clone)]
pub(crate) struct TrBdf2 {
    /// Its three stages and the Newton workspace shared with ESDIRK4(3).
    pub steps: StiffStages<3>,
}

impl TrBdf2 {
    pub fn new<S: TetherSystem>(system: &S) -> Self {
        TrBdf2 {
            steps: StiffStages::new(system),
        }
    }

    /// Attempts a step of `h` from (t, x). Returns the filtered error norm (≤ 1: accept with
    /// [`StiffStages::accept`]) or why the stages could not be solved; counts its work in `stats`.
    pub fn attempt<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        step: &Step<'_>,
        stats: &mut IntegrationStats,
    ) -> Result<f64, Failure> {
        let Step { h, .. } = *step;
        self.steps.attempt(
            sys,
            step,
            stats,
            h * D,
            &E,
            &mut |implicit, k, sys, stats| Self::stages(implicit, k, sys, step, stats),
        )
    }

    /// Solves both implicit stages; on success `candidate` = x(t + h) and k holds the stages.
    fn stages<S: TetherSystem>(
        implicit: &mut ImplicitStages,
        k: &mut [Vec<f64>; 3],
        sys: &mut S,
        step: &Step<'_>,
        stats: &mut IntegrationStats,
    ) -> Result<(), Failure> {
        let Step {
            t,
            x,
            h,
            inputs,
            tol,
        } = *step;
        let hd = h * D;
        implicit.factor_for(hd, stats)?;
        // stage 2 (trapezoidal rule to t + γh): Z = x + h d K1 + hd K2
        for (b, (xi, k1)) in implicit.base.iter_mut().zip(x.iter().zip(&k[0])) {
            *b = xi + hd * k1;
        }
        // predictor: the explicit Euler velocity at t + γh
        let n2 = implicit.half();
        for i in 0..n2 {
            implicit.candidate[n2 + i] = x[n2 + i] + GAMMA * h * k[0][n2 + i];
        }
        let [k0, k1, k2] = k;
        implicit.newton(sys, t + GAMMA * h, hd, inputs, tol, stats, k1)?;
        // stage 3 (BDF2 to t + h): Z = x + h w (K1 + K2) + hd K3
        for (i, b) in implicit.base.iter_mut().enumerate() {
            *b = x[i] + h * W * (k0[i] + k1[i]);
        }
        // predictor: the velocity extrapolated linearly through the first two stages
        for i in 0..n2 {
            let slope = (implicit.candidate[n2 + i] - x[n2 + i]) / GAMMA;
            implicit.candidate[n2 + i] = x[n2 + i] + slope;
        }
        implicit.newton(sys, t + h, hd, inputs, tol, stats, k2)
    }
}
