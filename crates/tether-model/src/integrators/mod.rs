//! The integrators, fixed-step RK4 and the adaptive ones, and the rule that picks one
//! (docs/model.md §7.4–§7.7).
//!
//! [`crate::Simulation`] runs the loop (landing on every communication point, validity checks,
//! restoring the state on failure); this module supplies one step of RK4, one attempted step of
//! each adaptive method with its error estimate, and the step-size controller.
//!
//! - [`rk4`]: the classical fourth-order Runge–Kutta method at the fixed `solver_step`;
//! - [`dopri`]: Dormand–Prince 5(4), explicit, for the non-stiff Galerkin model;
//! - [`trbdf2`]: TR-BDF2, implicit and L-stable, for the stiff lumped chain, with a simplified
//!   Newton iteration on the chain's block-tridiagonal Jacobian ([`chain`]), O(N) per iteration;
//! - [`esdirk`]: ESDIRK4(3)6L[2]SA, implicit, L-stable and of fourth order, with the same Newton
//!   iteration ([`newton`]) on the chain's Jacobian or on a dense one ([`dense`]) for the Galerkin
//!   modes;
//! - [`bdf2`]: variable-step BDF2, one implicit stage per step on the same Jacobians, started by a
//!   TR-BDF2 step.

pub(crate) mod bdf2;
pub(crate) mod bordered;
#[cfg(test)]
mod bordered_tests;
pub mod chain;
pub(crate) mod dense;
pub(crate) mod dopri;
pub(crate) mod esdirk;
pub(crate) mod forcing;
pub(crate) mod newton;
pub(crate) mod rk4;
pub(crate) mod stiff;
pub(crate) mod trbdf2;
pub(crate) mod workspace;

use super::params::{IntegratorKind, Parameters};
use super::system::TetherSystem;
use crate::numerics::math;
use crate::signals::InputSignal;

/// The integrator a simulation actually runs (automatic resolved).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Classical RK4 at the fixed step `solver_step`.
    Rk4,
    /// Dormand–Prince 5(4) with error control.
    Dopri5,
    /// TR-BDF2 with error control, Newton on the block-tridiagonal chain Jacobian.
    TrBdf2,
    /// ESDIRK4(3)6L[2]SA with error control, Newton on the chain's or a dense Jacobian.
    Esdirk,
    /// Variable-step BDF2 with error control, started by TR-BDF2, Newton on the chain's Jacobian.
    Bdf2,
}

impl Method {
    /// The automatic rule (docs/model.md §7.7, from the measurements of docs/integrators.md §3
    /// and §4): a chain of point masses (the lumped model) is stiff — its axial modes and ground
    /// contact are far faster than anything a user looks at — and gets the implicit BDF2, one
    /// Newton solve per step, the cheapest there wherever the communication points pin the step;
    /// the Galerkin
    /// model, whose explicit step is pinned by the stability of its fastest structural mode, gets
    /// the fourth-order L-stable ESDIRK on its dense Jacobian, whose step only accuracy sets
    /// (3× less CPU than Dormand–Prince). The rigid body on the 3-D chain (a chain bordered by the
    /// body, docs/model.md §7.16) is the same stiff chain and gets BDF2 as well.
    pub fn resolve<S: TetherSystem>(kind: IntegratorKind, system: &S) -> Method {
        match kind {
            IntegratorKind::Rk4 => Method::Rk4,
            IntegratorKind::Dopri5 => Method::Dopri5,
            IntegratorKind::TrBdf2 => Method::TrBdf2,
            IntegratorKind::Esdirk => Method::Esdirk,
            IntegratorKind::Bdf2 => Method::Bdf2,
            IntegratorKind::Automatic => {
                // A turbulent field is linear between its samples (§14.3): a kink every sample
                // period, which the step lands on under the accuracy contract (§7.15). BDF2's
                // history spans the kinks and its error, 1.1 % of the peak tension under 15 %
                // turbulence at 0.05 s exchanges, is not what its estimate sees; the one-step
                // ESDIRK4(3) restarts at each sample and stays within 0.15 %.
                let turbulent = system.parameters().turbulence_intensity > 0.0;
                // Second order, BDF2's step shrinks as rtol^(1/3): at rtol = 1e-12 a touchdown's
                // contact bounce took steps of 1.5e-6 s and exhausted the attempt budget, where
                // the fourth-order ESDIRK runs (docs/model.md §7.7).
                let tight = system.parameters().relative_tolerance < TIGHT_TOLERANCE;
                if (system.chain_nodes().is_some() || system.bordered_chain().is_some())
                    && !turbulent
                    && !tight
                {
                    Method::Bdf2
                } else {
                    Method::Esdirk
                }
            }
        }
    }

    /// The order of the error estimate's leading term minus one (q in h_new = h · err^(−1/(q+1))).
    pub(crate) fn estimate_order(self) -> f64 {
        match self {
            Method::Rk4 => 4.0,
            Method::Dopri5 => 4.0,
            Method::TrBdf2 | Method::Bdf2 => 2.0,
            Method::Esdirk => 3.0,
        }
    }

    /// The command-line and documentation name.
    pub fn name(self) -> &'static str {
        match self {
            Method::Rk4 => "rk4",
            Method::Dopri5 => "dopri5",
            Method::TrBdf2 => "trbdf2",
            Method::Esdirk => "esdirk",
            Method::Bdf2 => "bdf2",
        }
    }
}

/// Below this `relative_tolerance` the automatic rule takes ESDIRK4(3) for the lumped chain too
/// (docs/model.md §7.7): BDF2's second-order steps become too short for the attempt budget.
pub const TIGHT_TOLERANCE: f64 = 1e-8;

/// Local-error tolerance: component i is accepted when |err_i| ≤ atol + rtol · max(|x_i|, |x̃_i|);
/// `atol` is the same number as `rtol` in the component's own unit (m, m/s, modal amplitude), so a
/// state value near zero is held to an absolute error of rtol.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Tolerance {
    pub rtol: f64,
    pub atol: f64,
    /// The accuracy contract (docs/model.md §7.15): the error test also holds the axial forces
    /// the state error makes ([`TetherSystem::axial_force_error`]) to the tolerance.
    pub forces: bool,
}

impl Tolerance {
    pub fn of(p: &Parameters) -> Self {
        Tolerance {
            rtol: p.relative_tolerance,
            atol: p.relative_tolerance,
            forces: false,
        }
    }

    /// `self` with the axial forces in the error test ([`Tolerance::forces`]).
    pub fn with_forces(self, forces: bool) -> Self {
        Tolerance { forces, ..self }
    }

    /// The error norm `state_norm` of a step raised to the axial forces' one where the contract
    /// asks for it: `err` is the step's error estimate and `x` its end state.
    pub fn with_force_error<S: TetherSystem>(
        &self,
        state_norm: f64,
        sys: &S,
        x: &[f64],
        err: &[f64],
    ) -> f64 {
        if !self.forces {
            return state_norm;
        }
        match sys.axial_force_error(x, err, self.rtol) {
            // NaN stays NaN (rejected), as max would not keep it
            Some(force_norm) if !state_norm.is_nan() => state_norm.max(force_norm),
            _ => state_norm,
        }
    }

    /// The root mean square of err_i / (atol + rtol · max(|a_i|, |b_i|)): ≤ 1 means accepted.
    pub fn norm(&self, err: &[f64], a: &[f64], b: &[f64]) -> f64 {
        let sum = err.iter().zip(a).zip(b).fold(0.0, |s, ((e, a), b)| {
            let r = e / self.weight(*a, *b);
            s + r * r
        });
        (sum / err.len().max(1) as f64).sqrt()
    }

    /// The scale atol + rtol · max(|a|, |b|) an error in a value between a and b is measured by.
    #[inline]
    pub fn weight(&self, a: f64, b: f64) -> f64 {
        self.atol + self.rtol * a.abs().max(b.abs())
    }
}

/// What one attempted step is asked: from (t, x), a step of h, under these inputs and tolerance.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Step<'a> {
    pub t: f64,
    pub x: &'a [f64],
    pub h: f64,
    pub inputs: &'a InputSignal,
    pub tol: &'a Tolerance,
}

/// Counters of one simulation's integration, for benchmarks and the work–precision table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct IntegrationStats {
    /// Accepted steps.
    pub accepted_steps: u64,
    /// Rejected step attempts (error too large or Newton not converged).
    pub rejected_steps: u64,
    /// Evaluations of the right-hand side f(t, x, u), Jacobian columns included.
    pub evaluations: u64,
    /// Jacobian evaluations (TR-BDF2, ESDIRK).
    pub jacobians: u64,
    /// Factorizations of the Newton matrix (TR-BDF2, ESDIRK).
    pub factorizations: u64,
    /// Newton iterations, each one evaluation of f and one solve of the Newton matrix (TR-BDF2, ESDIRK).
    pub newton_iterations: u64,
}

/// Weight β of the previous error in the PI step-size controller (Hairer, Nørsett & Wanner I,
/// §IV.2; DOPRI5's default): it damps the oscillation of the step between accepted and rejected
/// where stability, not accuracy, limits the step.
const PI_BETA: f64 = 0.04;

/// The step-size controller: the factor to multiply h by after an attempt with error norm `err`
/// (≤ 1 accepted), `previous` the error norm of the last accepted step:
/// h_new = h · 0.9 · err^(−1/(q+1) + 0.75 β) · previous^β, kept within [0.2, 5] so that one odd
/// estimate cannot collapse or explode the step (BDF2: within [0.2, 2], its zero-stable ratios).
pub(crate) fn step_factor(err: f64, previous: f64, method: Method) -> f64 {
    if !err.is_finite() {
        return 0.2;
    }
    let exponent = -1.0 / (method.estimate_order() + 1.0) + 0.75 * PI_BETA;
    let largest = if method == Method::Bdf2 {
        bdf2::MAX_GROWTH
    } else {
        5.0
    };
    (0.9 * math::powf(err.max(1e-10), exponent) * math::powf(previous.max(1e-4), PI_BETA))
        .clamp(0.2, largest)
}

#[cfg(test)]
mod tests;
