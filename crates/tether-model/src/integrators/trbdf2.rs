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

use super::chain::ChainJacobian;
use super::{IntegrationStats, Tolerance};
use crate::simulation::InputSignal;
use crate::system::TetherSystem;

const GAMMA: f64 = 2.0 - std::f64::consts::SQRT_2;
pub(crate) const D: f64 = GAMMA / 2.0;
const W: f64 = std::f64::consts::SQRT_2 / 4.0;
const E: [f64; 3] = [W - (1.0 - W) / 3.0, W - (3.0 * W + 1.0) / 3.0, D - D / 3.0];

/// Most Newton iterations per stage before the attempt counts as not converged.
const MAX_NEWTON_ITERATIONS: usize = 8;
/// The iteration has converged when the estimated remaining error is below this fraction of the
/// local-error tolerance (Hairer & Wanner's κ).
const NEWTON_KAPPA: f64 = 0.03;

/// Why an attempt failed before its error could be estimated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Failure {
    /// The Newton iteration diverged or was too slow.
    Newton,
    /// The Newton matrix is singular.
    Singular,
}

/// Workspace of TR-BDF2 on a chain of `n` nodes.
#[derive(Debug, Clone)]
pub(crate) struct TrBdf2 {
    nodes: usize,
    pub jacobian: ChainJacobian,
    /// Whether `jacobian` holds a Jacobian (of some earlier point).
    pub jacobian_valid: bool,
    /// Whether it was evaluated at the current step's start point (a failure cannot be blamed on
    /// its age).
    jacobian_fresh: bool,
    k: [Vec<f64>; 3],
    base: Vec<f64>,
    /// The candidate state x(t + h) of the last attempt.
    pub candidate: Vec<f64>,
    residual: Vec<f64>,
    err: Vec<f64>,
    scratch: Vec<f64>,
    first_stage_valid: bool,
    /// The Newton iteration's last estimate of θ/(1 − θ), θ its contraction rate (Hairer &
    /// Wanner II §IV.8): lets a stage whose first correction is already small enough stop after
    /// one iteration, as the iteration has been contracting that fast.
    pub newton_eta: f64,
}

impl TrBdf2 {
    pub fn new(nodes: usize) -> Self {
        let len = 4 * nodes;
        TrBdf2 {
            nodes,
            jacobian: ChainJacobian::new(nodes),
            jacobian_valid: false,
            jacobian_fresh: false,
            k: std::array::from_fn(|_| vec![0.0; len]),
            base: vec![0.0; len],
            candidate: vec![0.0; len],
            residual: vec![0.0; len],
            err: vec![0.0; len],
            scratch: vec![0.0; 2 * nodes],
            first_stage_valid: false,
            newton_eta: 1.0,
        }
    }

    /// Forgets the stored first stage (state, time or inputs changed outside a step).
    pub fn invalidate(&mut self) {
        self.first_stage_valid = false;
    }

    /// Attempts a step of `h` from (t, x). Returns the filtered error norm (≤ 1: accept with
    /// [`TrBdf2::accept`]) or why the stages could not be solved; counts its work in `stats`.
    #[allow(clippy::too_many_arguments)]
    pub fn attempt<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        h: f64,
        inputs: &InputSignal,
        tol: &Tolerance,
        stats: &mut IntegrationStats,
    ) -> Result<f64, Failure> {
        if !self.first_stage_valid {
            sys.derivative(t, x, &inputs.at(t), &mut self.k[0]);
            stats.evaluations += 1;
            self.first_stage_valid = true;
        }
        loop {
            if !self.jacobian_valid {
                stats.evaluations += self.jacobian.evaluate(sys, t, x, inputs);
                stats.jacobians += 1;
                self.newton_eta = 1.0;
                if !self.jacobian.is_finite() {
                    // the state is beyond what f can evaluate: a shorter step may not reach it
                    return Err(Failure::Singular);
                }
                self.jacobian_valid = true;
                self.jacobian_fresh = true;
            }
            match self.stages(sys, t, x, h, inputs, tol, stats) {
                Ok(()) => break,
                // A stale Jacobian may be the reason: evaluate it here and try once more.
                Err(Failure::Newton) if !self.jacobian_fresh => self.jacobian_valid = false,
                Err(e) => return Err(e),
            }
        }
        // error estimate, filtered by (I − h d J)⁻¹
        let n2 = 2 * self.nodes;
        for (i, e) in self.err.iter_mut().enumerate() {
            *e = h * (E[0] * self.k[0][i] + E[1] * self.k[1][i] + E[2] * self.k[2][i]);
        }
        let hd = h * D;
        // (I − hd J)(y_r, y_v) = (e_r, e_v) with J = [[0, I], [A_r, A_v]]:
        // M y_v = e_v + hd A_r e_r, y_r = e_r + hd y_v
        let (er, ev) = self.err.split_at_mut(n2);
        self.jacobian.positions.apply(er, &mut self.scratch);
        for (v, a) in ev.iter_mut().zip(&self.scratch) {
            *v += hd * a;
        }
        self.jacobian.solve(ev);
        for (r, v) in er.iter_mut().zip(ev.iter()) {
            *r += hd * v;
        }
        Ok(tol.norm(&self.err, x, &self.candidate))
    }

    /// Solves both implicit stages; on success `candidate` = x(t + h) and k holds the stages.
    #[allow(clippy::too_many_arguments)]
    fn stages<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        h: f64,
        inputs: &InputSignal,
        tol: &Tolerance,
        stats: &mut IntegrationStats,
    ) -> Result<(), Failure> {
        let hd = h * D;
        match self.jacobian.factor_near(hd) {
            None => return Err(Failure::Singular),
            Some(made) => stats.factorizations += u64::from(made),
        }
        // stage 2 (trapezoidal rule to t + γh): Z = x + h d K1 + hd K2
        for (b, (xi, k1)) in self.base.iter_mut().zip(x.iter().zip(&self.k[0])) {
            *b = xi + hd * k1;
        }
        // predictor: the explicit Euler velocity at t + γh
        let n2 = 2 * self.nodes;
        for i in 0..n2 {
            self.candidate[n2 + i] = x[n2 + i] + GAMMA * h * self.k[0][n2 + i];
        }
        self.newton(sys, t + GAMMA * h, hd, inputs, tol, stats, 1)?;
        // stage 3 (BDF2 to t + h): Z = x + h w (K1 + K2) + hd K3
        for (i, b) in self.base.iter_mut().enumerate() {
            *b = x[i] + h * W * (self.k[0][i] + self.k[1][i]);
        }
        // predictor: the velocity extrapolated linearly through the first two stages
        for i in 0..n2 {
            let slope = (self.candidate[n2 + i] - x[n2 + i]) / GAMMA;
            self.candidate[n2 + i] = x[n2 + i] + slope;
        }
        self.newton(sys, t + h, hd, inputs, tol, stats, 2)
    }

    /// Simplified Newton for Z = base + hd f(t_s, Z), the velocities of `candidate` as the first
    /// guess; on success `candidate` = Z and `k[stage]` = (Z − base)/hd.
    #[allow(clippy::too_many_arguments)]
    fn newton<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        ts: f64,
        hd: f64,
        inputs: &InputSignal,
        tol: &Tolerance,
        stats: &mut IntegrationStats,
        stage: usize,
    ) -> Result<(), Failure> {
        let n2 = 2 * self.nodes;
        let u = inputs.at(ts);
        let mut previous = f64::INFINITY;
        // Hairer & Wanner's carry-over, so that a fast-contracting iteration need not prove
        // itself again at every stage; kept above 1e-3 so that one lucky stage cannot make the
        // next stop on a large first correction.
        let mut eta = self.newton_eta.max(1e-3).powf(0.8);
        for iteration in 0..MAX_NEWTON_ITERATIONS {
            let (r, v) = self.candidate.split_at_mut(n2);
            for ((ri, vi), bi) in r.iter_mut().zip(v.iter()).zip(&self.base[..n2]) {
                *ri = bi + hd * vi;
            }
            sys.derivative(ts, &self.candidate, &u, &mut self.residual);
            stats.evaluations += 1;
            stats.newton_iterations += 1;
            // G(V) = V − B_v − hd a(R, V); the Newton correction solves M Δ = −G
            let correction = &mut self.residual[n2..];
            for ((g, vi), bi) in correction
                .iter_mut()
                .zip(&self.candidate[n2..])
                .zip(&self.base[n2..])
            {
                *g = bi + hd * *g - vi;
            }
            if correction.iter().any(|g| !g.is_finite()) {
                return Err(Failure::Newton);
            }
            self.jacobian.solve(correction);
            let size = tol.norm(correction, &self.candidate[n2..], &self.candidate[n2..]);
            for (vi, d) in self.candidate[n2..].iter_mut().zip(correction.iter()) {
                *vi += d;
            }
            if iteration > 0 {
                let rate = size / previous;
                if rate >= 0.95 {
                    return Err(Failure::Newton);
                }
                eta = rate / (1.0 - rate);
            }
            // the remaining error is about η times the last correction
            let converged = eta * size <= NEWTON_KAPPA;
            previous = size;
            if converged || size == 0.0 {
                self.newton_eta = eta;
                let (r, v) = self.candidate.split_at_mut(n2);
                for ((ri, vi), bi) in r.iter_mut().zip(v.iter()).zip(&self.base[..n2]) {
                    *ri = bi + hd * vi;
                }
                let k = &mut self.k[stage];
                for i in 0..n2 {
                    k[i] = self.candidate[n2 + i];
                    k[n2 + i] = (self.candidate[n2 + i] - self.base[n2 + i]) / hd;
                }
                return Ok(());
            }
        }
        Err(Failure::Newton)
    }

    /// The last attempt's end state and the derivatives at both ends (for interpolation).
    pub fn ends(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.candidate, &self.k[0], &self.k[2])
    }

    /// Takes the last attempt: the state is its last stage, whose derivative starts the next step
    /// (the method is stiffly accurate); the Jacobian is kept but no longer fresh.
    pub fn accept(&mut self, x: &mut [f64]) {
        x.copy_from_slice(&self.candidate);
        self.k.swap(0, 2);
        self.jacobian_fresh = false;
    }
}
