//! The snapping regime of the accuracy contract (docs/model.md §7.15): a cable segment's force is
//! EA·strain + damping while taut and zero while slack (§6.2), a kink that the error estimates
//! of the rule by rate (none) and of BDF2 (a smooth solution) do not see, and a sharp gust flings
//! the UAV so that the cable snaps slack and taut some 300 times in 2 s, the tension at 2 s then
//! moving by 0.1 % for a 1e-5 change of the gust's amplitude. A step that changes which segments
//! carry force, or one in a sharp gust, starts the regime; for [`SNAP_HOLD`] after the last such
//! step the simulation runs RK4 under step doubling, at RK4's stable step at most and with the
//! tolerance divided by [`SNAP_TIGHTENING`], the error test holding the axial forces.
//!
//! The base case never snaps (no segment changes state in 20 s, RK4 at 1 ms) and its 6 s gust is
//! not sharp: its steps are those of before, plus one force evaluation per segment per step.

use super::{attempt_budget, InputSignal, Simulation, VALIDITY_CHECK_INTERVAL};
use crate::integrators::Tolerance;
use crate::numerics::math;
use crate::system::{ModelError, TetherSystem};

/// How long the snapping regime lasts after the last snap or sharp-gust step (s): the cable
/// snaps in bursts some 0.1 s apart after the sharp gust, and a BDF2 step between two bursts
/// cost 4–7 % of the tension at 2 s (measured with 0.1 s and 1 s: 1 s holds it).
pub(crate) const SNAP_HOLD: f64 = 1.0;

/// The tolerance in the snapping regime is `relative_tolerance` / this. Measured on the sharp
/// gust (T at 2 s against RK4 at 2.5e-5 s): /10 left 0.2–4 % at communication steps from 0.5 s
/// to 0.5 ms, /100 within 0.34 %, /1000 within 0.05 % at 1.5× the cost.
pub(crate) const SNAP_TIGHTENING: f64 = 100.0;

/// The step factor's bounds under step doubling: one odd estimate moves the step by at most this.
const FACTOR_RANGE: (f64, f64) = (0.2, 5.0);

impl<S: TetherSystem> Simulation<S> {
    /// Whether the snapping regime holds the current call (docs/model.md §7.15).
    pub(super) fn snapping(&self) -> bool {
        self.contract && self.time < self.snapping_until
    }

    /// Whether the gust of the parameters is sharp, blowing within (`t0`, `t1`): its resolution,
    /// 1/[`crate::validity::GUST_MIN_STEPS`] of its period (§7.9), is no longer than RK4's
    /// stable step or `solver_step`, so its forcing changes at the explicit methods' own scale
    /// (the 0.05 s gust: 2.5 ms; the paper's 6 s gust is not sharp).
    pub(super) fn sharp_gust_blows(&self, t0: f64, t1: f64) -> bool {
        let p = self.system.parameters();
        if !crate::integrators::forcing::gust_blows(p, t0, t1) {
            return false;
        }
        match self.system.explicit_stable_step() {
            Some(s) => p.gust_period / crate::validity::GUST_MIN_STEPS <= s.max(p.solver_step),
            None => false,
        }
    }

    /// A call to `t_end` in the snapping regime: [`Simulation::advance_through_kinks`], the
    /// state restored on failure and any multistep history dropped.
    pub(super) fn advance_snapping(
        &mut self,
        t_end: f64,
        inputs: &InputSignal,
    ) -> Result<(), ModelError> {
        let start = self.time;
        let kept = self.snapping_until;
        self.saved.copy_from_slice(&self.state);
        let (per_call, per_interval) = self.attempt_limits;
        let budget = attempt_budget(t_end - start, per_call, per_interval);
        let result = self
            .advance_through_kinks(t_end, inputs, (0, budget))
            .and_then(|()| self.system.check_state(t_end, &self.state));
        if result.is_err() {
            self.restore(start);
            self.snapping_until = kept;
        }
        self.restart_from_current_state();
        result
    }

    /// From the current state to `t_end` with RK4 steps under step doubling: a step of h is
    /// compared with two of h/2, their difference over 15 (Richardson, RK4's order 4) is the
    /// error estimate, measured by the contract's tolerance tightened by [`SNAP_TIGHTENING`] with
    /// the axial forces (§7.15); the two half steps are kept. Steps are at most RK4's stable step
    /// (beyond it the estimate of an unstable step is not its error). Every accepted step that
    /// snaps a segment or lies in a sharp gust extends the regime. The domain is checked every
    /// step (its cheap part) and every [`VALIDITY_CHECK_INTERVAL`]; `attempts` (made, allowed)
    /// is the call's attempt budget (§7.4), shared with the adaptive steps before. On failure
    /// the caller restores the state.
    pub(super) fn advance_through_kinks(
        &mut self,
        t_end: f64,
        inputs: &InputSignal,
        attempts: (u64, u64),
    ) -> Result<(), ModelError> {
        let (mut made, budget) = attempts;
        let start = self.time;
        let p = self.system.parameters();
        let tol = Tolerance {
            rtol: p.relative_tolerance / SNAP_TIGHTENING,
            atol: p.relative_tolerance / SNAP_TIGHTENING,
            forces: true,
        };
        let largest = self
            .system
            .explicit_stable_step()
            .unwrap_or(f64::INFINITY)
            .min(p.solver_step);
        let n = self.state.len();
        let (mut x0, mut full, mut err) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let min_step = self.smallest_adaptive_step(t_end);
        let mut next_check = self.time + VALIDITY_CHECK_INTERVAL;
        let mut h = largest;
        while self.time < t_end {
            made += 1;
            if made > budget {
                return Err(ModelError::OutOfDomain {
                    time: self.time,
                    reason: format!(
                        "the {} integrator made {budget} attempts (the last ones RK4 steps of the \
                         snapping regime, a cable segment snapping slack or taut) without reaching \
                         t = {t_end} s from t = {start} s (its step is {h:e} s): the state changes \
                         faster than it can follow. The step is refused and the state restored",
                        self.method.name()
                    ),
                });
            }
            let remaining = t_end - self.time;
            let lands = h * 1.01 >= remaining;
            let h_try = if lands { remaining } else { h };
            let t0 = self.time;
            x0.copy_from_slice(&self.state);
            self.rk4_step(h_try, inputs);
            full.copy_from_slice(&self.state);
            self.state.copy_from_slice(&x0);
            self.rk4_step(0.5 * h_try, inputs);
            self.time = t0 + 0.5 * h_try;
            self.rk4_step(0.5 * h_try, inputs);
            self.time = t0;
            // the full step and the first half share k1 only in principle: 12 evaluations
            self.stats.evaluations += 12;
            for ((e, a), b) in err.iter_mut().zip(&self.state).zip(&full) {
                *e = (a - b) / 15.0;
            }
            let norm = tol.norm(&err, &x0, &self.state);
            let norm = tol.with_force_error(norm, &self.system, &self.state, &err);
            let finite = self.state.iter().fold(true, |ok, v| ok & v.is_finite());
            let factor = if norm == 0.0 {
                FACTOR_RANGE.1
            } else if norm.is_finite() {
                (0.9 * math::powf(norm, -0.2)).clamp(FACTOR_RANGE.0, FACTOR_RANGE.1)
            } else {
                FACTOR_RANGE.0
            };
            if norm <= 1.0 && finite {
                self.system.project(&mut self.state);
                let t1 = if lands { t_end } else { t0 + h_try };
                if self.system.crossed_kink(&x0, &self.state) || self.sharp_gust_blows(t0, t1) {
                    self.snapping_until = t1 + SNAP_HOLD;
                }
                self.time = t1;
                self.stats.accepted_steps += 1;
                if self.time >= next_check && self.time < t_end {
                    self.system.check_state(self.time, &self.state)?;
                    next_check = self.time + VALIDITY_CHECK_INTERVAL;
                } else {
                    self.system.check_every_step(self.time, &self.state)?;
                }
                h = (h_try * factor).min(largest);
            } else {
                self.state.copy_from_slice(&x0);
                self.stats.rejected_steps += 1;
                h = h_try * factor.min(0.9);
                if h < min_step {
                    return Err(ModelError::OutOfDomain {
                        time: self.time,
                        reason: format!(
                            "the RK4 step of the snapping regime (a cable segment snapping slack \
                             or taut) fell below {min_step:e} s, the local error staying above \
                             the tolerance: the state changes faster than it can follow"
                        ),
                    });
                }
            }
        }
        Ok(())
    }
}
