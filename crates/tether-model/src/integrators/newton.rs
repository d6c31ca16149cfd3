//! What every implicit stage of the ESDIRK methods (TR-BDF2 §7.6, ESDIRK4(3) §7.11) shares: the
//! Jacobian, the Newton matrix I − hγJ factored once for all stages of a step, the simplified
//! Newton iteration that solves one stage Z = B + hγ f(t_s, Z), Shampine's filter of the error
//! estimate, and the part of the FMU state they carry.
//!
//! Both tether models are second order with x = (r, v) and ṙ = v exactly, so a stage is solved
//! for its velocities alone: with R = B_r + hγ V the residual is G(V) = V − B_v − hγ a(R, V) and its
//! Newton matrix M = I − hγ ∂a/∂v − (hγ)² ∂a/∂r, block-tridiagonal for the lumped chain
//! ([`ChainJacobian`]), dense for the Galerkin modes ([`DenseJacobian`]).

use super::bordered::BorderedJacobian;
use super::chain::{ChainJacobian, REFACTOR_RATIO};
use super::dense::DenseJacobian;
use super::{IntegrationStats, Tolerance};
use crate::numerics::math;
use crate::signals::InputSignal;
use crate::system::TetherSystem;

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

/// The Jacobian of the accelerations, by the structure the model offers.
#[derive(Debug, Clone)]
pub(crate) enum StageJacobian {
    /// A chain of point masses: 2×2 blocks, O(N) (docs/model.md §7.6).
    Chain(ChainJacobian),
    /// No structure: dense, LU (docs/model.md §7.11).
    Dense(DenseJacobian),
    /// A 3-D chain bordered by a body: 3×3 blocks and the body's, O(N) (docs/model.md §7.16);
    /// boxed, so that the enum stays the size of the others.
    Bordered(Box<BorderedJacobian>),
}

impl StageJacobian {
    /// The chain's Jacobian when the model is a chain, else the dense one over `half` positions.
    pub fn for_system<S: TetherSystem>(system: &S) -> Self {
        match system.chain_nodes() {
            Some(nodes) => StageJacobian::Chain(ChainJacobian::new(nodes, system.chain_motors())),
            None => match system.bordered_chain() {
                Some((nodes, border)) => {
                    StageJacobian::Bordered(Box::new(BorderedJacobian::new(nodes, border)))
                }
                None => StageJacobian::Dense(DenseJacobian::new(system.state_len() / 2)),
            },
        }
    }

    fn evaluate<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        inputs: &InputSignal,
    ) -> u64 {
        match self {
            StageJacobian::Chain(j) => j.evaluate(sys, t, x, inputs),
            StageJacobian::Dense(j) => j.evaluate(sys, t, x, inputs),
            StageJacobian::Bordered(j) => j.evaluate(sys, t, x, inputs),
        }
    }

    fn is_finite(&self) -> bool {
        match self {
            StageJacobian::Chain(j) => j.is_finite(),
            StageJacobian::Dense(j) => j.is_finite(),
            StageJacobian::Bordered(j) => j.is_finite(),
        }
    }

    /// Makes the factorization fit for hγ: keeps the present one when it was made for an hγ
    /// within [`REFACTOR_RATIO`] of this one (a simplified Newton iteration converges to the
    /// same solution with a slightly different matrix, only more slowly), else factors anew.
    /// Returns whether a factorization was made, or `None` when the matrix is singular.
    fn factor_near(&mut self, hg: f64) -> Option<bool> {
        if (hg / self.factored_for() - 1.0).abs() <= REFACTOR_RATIO {
            return Some(false);
        }
        self.factor(hg).then_some(true)
    }

    fn factor(&mut self, hg: f64) -> bool {
        match self {
            StageJacobian::Chain(j) => j.factor(hg),
            StageJacobian::Dense(j) => j.factor(hg),
            StageJacobian::Bordered(j) => j.factor(hg),
        }
    }

    /// The hγ the present factorization was made for (NaN: none).
    pub fn factored_for(&self) -> f64 {
        match self {
            StageJacobian::Chain(j) => j.factored_for(),
            StageJacobian::Dense(j) => j.factored_for(),
            StageJacobian::Bordered(j) => j.factored_for(),
        }
    }

    fn solve(&mut self, b: &mut [f64]) {
        match self {
            StageJacobian::Chain(j) => j.solve(b),
            StageJacobian::Dense(j) => j.solve(b),
            StageJacobian::Bordered(j) => j.solve(b),
        }
    }

    fn apply_positions(&self, x: &[f64], y: &mut [f64]) {
        match self {
            StageJacobian::Chain(j) => j.apply_positions(x, y),
            StageJacobian::Dense(j) => j.apply_positions(x, y),
            StageJacobian::Bordered(j) => j.positions.apply(x, y),
        }
    }

    fn values(&self) -> Vec<f64> {
        match self {
            StageJacobian::Chain(j) => j.values(),
            StageJacobian::Dense(j) => j.values(),
            StageJacobian::Bordered(j) => j.values(),
        }
    }

    fn set_values(&mut self, v: &[f64]) -> bool {
        match self {
            StageJacobian::Chain(j) => j.set_values(v),
            StageJacobian::Dense(j) => j.set_values(v),
            StageJacobian::Bordered(j) => j.set_values(v),
        }
    }
}

/// The Newton workspace of one implicit integrator over a state of `2 · half` values.
#[derive(Debug, Clone)]
pub(crate) struct ImplicitStages {
    half: usize,
    pub jacobian: StageJacobian,
    /// Whether `jacobian` holds a Jacobian (of some earlier point).
    pub jacobian_valid: bool,
    /// Whether it was evaluated at the current step's start point (a failure cannot be blamed on
    /// its age).
    jacobian_fresh: bool,
    /// B of the stage being solved.
    pub base: Vec<f64>,
    /// The stage's iterate; after the last stage, the candidate state x(t + h) of the attempt.
    pub candidate: Vec<f64>,
    residual: Vec<f64>,
    /// The error estimate h Σ (b_i − b̂_i) K_i, filtered in place.
    pub err: Vec<f64>,
    scratch: Vec<f64>,
    /// The Newton iteration's last estimate of θ/(1 − θ), θ its contraction rate (Hairer &
    /// Wanner II §IV.8): lets a stage whose first correction is already small enough stop after
    /// one iteration, as the iteration has been contracting that fast.
    pub newton_eta: f64,
    /// The contraction rate the last stage measured (NaN when it stopped after one iteration).
    pub last_rate: f64,
}

impl ImplicitStages {
    pub fn new(jacobian: StageJacobian, len: usize) -> Self {
        ImplicitStages {
            half: len / 2,
            jacobian,
            jacobian_valid: false,
            jacobian_fresh: false,
            base: vec![0.0; len],
            candidate: vec![0.0; len],
            residual: vec![0.0; len],
            err: vec![0.0; len],
            scratch: vec![0.0; len / 2],
            newton_eta: 1.0,
            last_rate: f64::NAN,
        }
    }

    /// The number of positions (= velocities) in the state.
    pub fn half(&self) -> usize {
        self.half
    }

    /// Runs `stages` (which solves every implicit stage of one attempt) with a Jacobian, evaluating
    /// it at (t, x) first when none is held, and once more when `stages` fails with a Jacobian of
    /// an earlier point: its age may be the reason.
    #[allow(clippy::too_many_arguments)]
    pub fn solve_stages<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        inputs: &InputSignal,
        stats: &mut IntegrationStats,
        mut stages: impl FnMut(&mut Self, &mut S, &mut IntegrationStats) -> Result<(), Failure>,
    ) -> Result<(), Failure> {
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
            match stages(self, sys, stats) {
                Ok(()) => return Ok(()),
                Err(Failure::Newton) if !self.jacobian_fresh => self.jacobian_valid = false,
                Err(e) => return Err(e),
            }
        }
    }

    /// Makes the Newton matrix fit for hγ (kept within the refactor ratio, docs/model.md §7.10).
    pub fn factor_for(&mut self, hg: f64, stats: &mut IntegrationStats) -> Result<(), Failure> {
        match self.jacobian.factor_near(hg) {
            None => Err(Failure::Singular),
            Some(made) => {
                stats.factorizations += u64::from(made);
                Ok(())
            }
        }
    }

    /// Simplified Newton for Z = base + hd f(ts, Z), the velocities of `candidate` as the first
    /// guess; on success `candidate` = Z and `k` = f(Z) as the stage equation gives it,
    /// (Z_v, (Z_v − B_v)/hd).
    #[allow(clippy::too_many_arguments)]
    pub fn newton<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        ts: f64,
        hd: f64,
        inputs: &InputSignal,
        tol: &Tolerance,
        stats: &mut IntegrationStats,
        k: &mut [f64],
    ) -> Result<(), Failure> {
        let n2 = self.half;
        let u = inputs.at(ts);
        let mut previous = f64::INFINITY;
        // Hairer & Wanner's carry-over, so that a fast-contracting iteration need not prove
        // itself again at every stage; kept above 1e-3 so that one lucky stage cannot make the
        // next stop on a large first correction.
        let mut eta = math::powf(self.newton_eta.max(1e-3), 0.8);
        self.last_rate = f64::NAN;
        let (r, v) = self.candidate.split_at_mut(n2);
        for ((ri, vi), bi) in r.iter_mut().zip(v.iter()).zip(&self.base[..n2]) {
            *ri = bi + hd * vi;
        }
        for iteration in 0..MAX_NEWTON_ITERATIONS {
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
            self.jacobian.solve(correction);
            // one pass: the correction's norm against the iterate before it, the update, and the
            // positions R = B_r + hd V of the next f; the norm's sum in four partial sums, so
            // that the loop vectorises (one sum is bound by its latency)
            let (r, v) = self.candidate.split_at_mut(n2);
            let mut sums = [0.0; 4];
            let lanes = n2 / 4 * 4;
            let base_r = &self.base[..n2];
            for (((rc, vc), dc), bc) in r[..lanes]
                .chunks_exact_mut(4)
                .zip(v[..lanes].chunks_exact_mut(4))
                .zip(correction[..lanes].chunks_exact(4))
                .zip(base_r[..lanes].chunks_exact(4))
            {
                for l in 0..4 {
                    let q = dc[l] / tol.weight(vc[l], vc[l]);
                    sums[l] += q * q;
                    vc[l] += dc[l];
                    rc[l] = bc[l] + hd * vc[l];
                }
            }
            for i in lanes..n2 {
                let q = correction[i] / tol.weight(v[i], v[i]);
                sums[0] += q * q;
                v[i] += correction[i];
                r[i] = base_r[i] + hd * v[i];
            }
            let sum = (sums[0] + sums[1]) + (sums[2] + sums[3]);
            let size = (sum / n2.max(1) as f64).sqrt();
            if !size.is_finite() {
                // f overflowed, or the solve did: the iterate is garbage, the attempt fails
                return Err(Failure::Newton);
            }
            if iteration > 0 {
                let rate = size / previous;
                if rate >= 0.95 {
                    return Err(Failure::Newton);
                }
                eta = rate / (1.0 - rate);
                self.last_rate = rate;
            }
            // the remaining error is about η times the last correction
            let converged = eta * size <= NEWTON_KAPPA;
            previous = size;
            if converged || size == 0.0 {
                self.newton_eta = eta;
                for i in 0..n2 {
                    k[i] = self.candidate[n2 + i];
                    k[n2 + i] = (self.candidate[n2 + i] - self.base[n2 + i]) / hd;
                }
                return Ok(());
            }
        }
        Err(Failure::Newton)
    }

    /// Filters `err` by (I − hd J)⁻¹ (Shampine's filter: the stiff components the method already
    /// damps do not force small steps) and returns its norm against x and `candidate`.
    pub fn filtered_error_norm(&mut self, hd: f64, x: &[f64], tol: &Tolerance) -> f64 {
        let n2 = self.half;
        // (I − hd J)(y_r, y_v) = (e_r, e_v) with J = [[0, I], [A_r, A_v]]:
        // M y_v = e_v + hd A_r e_r, y_r = e_r + hd y_v
        let (er, ev) = self.err.split_at_mut(n2);
        self.jacobian.apply_positions(er, &mut self.scratch);
        for (v, a) in ev.iter_mut().zip(&self.scratch) {
            *v += hd * a;
        }
        self.jacobian.solve(ev);
        for (r, v) in er.iter_mut().zip(ev.iter()) {
            *r += hd * v;
        }
        tol.norm(&self.err, x, &self.candidate)
    }

    /// After an accepted step: the Jacobian is kept, no longer fresh.
    pub fn accepted(&mut self) {
        self.jacobian_fresh = false;
    }

    /// The part of the FMU state after the step controller's two values: whether a Jacobian is
    /// held, the hγ its Newton matrix was factored for (0: none; it may differ from the next
    /// step's), the Newton rate memory and the Jacobian's values.
    pub fn state_values(&self) -> Vec<f64> {
        let factored_for = self.jacobian.factored_for();
        let mut v = vec![
            f64::from(u8::from(self.jacobian_valid)),
            if self.jacobian_valid && factored_for.is_finite() {
                factored_for
            } else {
                0.0
            },
            self.newton_eta,
        ];
        if self.jacobian_valid {
            v.extend(self.jacobian.values());
        } else {
            // nothing to keep (and what the buffers hold may be a failed evaluation's)
            v.extend(std::iter::repeat(0.0).take(self.jacobian.values().len()));
        }
        v
    }

    /// Restores [`ImplicitStages::state_values`], refactoring for the saved hγ so that a restored
    /// run reuses the same matrix as the original (docs/model.md §7.10, C53).
    pub fn set_state_values(&mut self, v: &[f64]) -> Result<(), &'static str> {
        if v.len() < 3 || !(v[0] == 0.0 || v[0] == 1.0) || v[1] < 0.0 || v[2] < 0.0 {
            return Err("Jacobian flag, factored hγ or Newton rate out of range");
        }
        if !self.jacobian.set_values(&v[3..]) {
            return Err("wrong length for this tether model");
        }
        self.jacobian_valid = v[0] == 1.0;
        if self.jacobian_valid && v[1] > 0.0 && !self.jacobian.factor(v[1]) {
            return Err("its Newton matrix is singular");
        }
        self.newton_eta = v[2];
        Ok(())
    }
}
