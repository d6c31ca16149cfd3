//! The adaptive integrators' loop of [`Simulation::advance`] (docs/model.md §7.4): steps chosen
//! by the error estimate, landing exactly on the end of the call, the validity checks inside long
//! steps on the step's interpolant, the attempt budget and the restore on failure.

use super::{attempt_budget, InputSignal, Simulation, VALIDITY_CHECK_INTERVAL};
use crate::integrators::newton::Failure;
use crate::integrators::{step_factor, Step, Tolerance};
use crate::system::{ModelError, TetherSystem};

/// Steps at the floor (`smallest_adaptive_step`) one call accepts (docs/model.md §7.4): crossing
/// a jump of the right-hand side takes one or two (a touchdown of Table 1 as printed at 1e-12); a state that
/// needs more keeps changing faster than any step follows and is discarded, as before, instead
/// of crawling through the attempt budget at the floor.
const MAX_FLOOR_STEPS: u32 = 16;

impl<S: TetherSystem> Simulation<S> {
    /// [`Simulation::advance`] with an adaptive integrator: steps chosen by the error estimate,
    /// the last one shortened to land on `t_end` exactly. The domain is checked at the end of
    /// every step and, inside a step longer than [`VALIDITY_CHECK_INTERVAL`], at every multiple
    /// of it on the cubic Hermite interpolant of the step (from both ends' states and
    /// derivatives, which the methods have anyway), so it is checked at least that often.
    pub(super) fn advance_adaptive(
        &mut self,
        t_end: f64,
        inputs: &InputSignal,
    ) -> Result<(), ModelError> {
        let start = self.time;
        let (saved_step, saved_error) = (self.next_step, self.last_error);
        self.saved.copy_from_slice(&self.state);
        if let Some(b) = self.workspace.bdf2_mut() {
            b.save();
        }
        let tol = Tolerance::of(self.system.parameters()).with_forces(self.contract);
        // the inputs may have changed at the communication point: no stage carries over
        self.invalidate_stages();
        // below this the tolerance cannot be met in floating point: the state changes too fast
        let min_step = self.smallest_adaptive_step(t_end);
        let mut checks_done: u64 = 0;
        let (per_call, per_interval) = self.attempt_limits;
        let budget = attempt_budget(t_end - start, per_call, per_interval);
        let mut attempts: u64 = 0;
        // whether the next attempt is at the floor `min_step` after the error test failed, and the
        // floor steps the call has accepted
        let (mut at_floor, mut floor_steps) = (false, 0u32);
        while self.time < t_end {
            attempts += 1;
            if attempts > budget {
                let err = ModelError::OutOfDomain {
                    time: self.time,
                    reason: format!(
                        "the {} integrator made {budget} attempts between t = {start} s and t = {} s \
                         without reaching t = {t_end} s (its step is {:e} s): the state changes \
                         faster than an average step of {:e} s follows. The step is refused and the \
                         state restored; shorter communication steps ({per_call} attempts each at \
                         least) go on where the state allows it",
                        self.method.name(),
                        self.time,
                        self.next_step,
                        VALIDITY_CHECK_INTERVAL / per_interval as f64
                    ),
                };
                self.restore(start);
                (self.next_step, self.last_error) = (saved_step, saved_error);
                return Err(err);
            }
            let remaining = t_end - self.time;
            let mut proposal = crate::integrators::forcing::forcing_step_limit(
                self.system.parameters(),
                self.time,
                self.next_step,
            );
            if self.contract {
                proposal = crate::integrators::forcing::turbulence_landing(
                    self.system.parameters(),
                    self.start_time,
                    self.time,
                    proposal,
                );
            }
            let (h, lands) = if proposal * 1.01 >= remaining {
                (remaining, true)
            } else if 2.0 * proposal > remaining {
                // two similar steps rather than a long one and a sliver
                (0.5 * remaining, false)
            } else {
                (proposal, false)
            };
            let attempt = self.attempt(h, inputs, &tol);
            // At the floor a finite error is accepted: across a jump of the right-hand side (a
            // node touching the penalty ground at speed v_y, whose damping force c_g v_y L0
            // switches on at once) the local error is Δa·h whatever the order, and below
            // the floor no step resolves that in double precision (docs/model.md §7.4).
            let floor_accepts = std::mem::take(&mut at_floor);
            match attempt {
                Ok(err) if err <= 1.0 || (floor_accepts && err.is_finite()) => {
                    let t1 = if lands { t_end } else { self.time + h };
                    loop {
                        let tc = start + (checks_done + 1) as f64 * VALIDITY_CHECK_INTERVAL;
                        if tc >= t1 {
                            break;
                        }
                        checks_done += 1;
                        if tc <= self.time {
                            continue;
                        }
                        self.interpolate((tc - self.time) / h, h);
                        // the interpolant is checked as the accepted state would be: projected
                        self.system.project(&mut self.stage);
                        if let Err(e) = self.system.check_state(tc, &self.stage) {
                            self.restore(start);
                            (self.next_step, self.last_error) = (saved_step, saved_error);
                            return Err(e);
                        }
                    }
                    let snaps = self.contract
                        && (self.sharp_gust_blows(self.time, t1)
                            || self
                                .system
                                .crossed_kink(&self.state, self.workspace.ends().0));
                    if snaps {
                        // a segment snapped slack or taut within the step, or a sharp gust blows:
                        // the estimate assumed a smooth solution, so the step and the rest of the
                        // call are taken in the snapping regime (docs/model.md §7.15)
                        // the attempt is discarded, counted as a rejection
                        self.stats.rejected_steps += 1;
                        self.snapping_until = t1 + super::kinks::SNAP_HOLD;
                        if let Err(e) =
                            self.advance_through_kinks(t_end, inputs, (attempts, budget))
                        {
                            self.restore(start);
                            (self.next_step, self.last_error) = (saved_step, saved_error);
                            return Err(e);
                        }
                        self.restart_from_current_state();
                        self.next_step = self.next_step.min(h);
                        break;
                    }
                    self.accept_attempt(h);
                    self.time = t1;
                    self.stats.accepted_steps += 1;
                    let factor = step_factor(err, self.last_error, self.method);
                    self.last_error = err.max(1e-4);
                    let mut next = h * factor;
                    if floor_accepts {
                        // past the jump the error is smooth again: grow from the floor
                        next = next.max(min_step);
                    }
                    // a step shortened to land says nothing against the longer proposal
                    self.next_step = if lands && factor >= 1.0 {
                        next.max(self.next_step)
                    } else {
                        next
                    };
                    if !self.state.iter().fold(true, |ok, v| ok & v.is_finite()) {
                        let err = ModelError::NonFinite { time: self.time };
                        self.restore(start);
                        (self.next_step, self.last_error) = (saved_step, saved_error);
                        return Err(err);
                    }
                    if self.time < t_end {
                        if let Err(e) = self.system.check_state(self.time, &self.state) {
                            self.restore(start);
                            (self.next_step, self.last_error) = (saved_step, saved_error);
                            return Err(e);
                        }
                    }
                }
                rejected => {
                    self.stats.rejected_steps += 1;
                    let factor = match rejected {
                        Ok(err) => step_factor(err, 1.0, self.method).min(0.9),
                        Err(_) => 0.25,
                    };
                    self.next_step = h * factor;
                    if self.next_step < min_step
                        && floor_steps < MAX_FLOOR_STEPS
                        && matches!(rejected, Ok(err) if err.is_finite())
                    {
                        // the error test failed: the next attempt is at the floor itself, and
                        // accepted; a jump takes one or two, a state that stays there is refused
                        self.next_step = min_step;
                        at_floor = true;
                        floor_steps += 1;
                    } else if self.next_step < min_step {
                        let why = match rejected {
                            Err(Failure::Singular) => "its Newton matrix is singular",
                            Err(Failure::Newton) => "its Newton iteration does not converge",
                            Ok(_) => "the local error stays above the tolerance",
                        };
                        let err = ModelError::OutOfDomain {
                            time: self.time,
                            reason: format!(
                                "the {} step fell below {min_step:e} s ({why}): the state changes \
                                 faster than it can follow",
                                self.method.name()
                            ),
                        };
                        self.restore(start);
                        (self.next_step, self.last_error) = (saved_step, saved_error);
                        return Err(err);
                    }
                }
            }
        }
        if let Err(e) = self.system.check_state(self.time, &self.state) {
            self.restore(start);
            (self.next_step, self.last_error) = (saved_step, saved_error);
            return Err(e);
        }
        Ok(())
    }

    /// One attempted adaptive step of `h`: the error norm, or why the implicit stages failed.
    fn attempt(&mut self, h: f64, inputs: &InputSignal, tol: &Tolerance) -> Result<f64, Failure> {
        let step = Step {
            t: self.time,
            x: &self.state,
            h,
            inputs,
            tol,
        };
        let (err, candidate) = self
            .workspace
            .attempt(&mut self.system, &step, &mut self.stats)?;
        // without an early exit, so that the check vectorises
        Ok(if candidate.iter().fold(true, |ok, v| ok & v.is_finite()) {
            err
        } else {
            f64::INFINITY
        })
    }

    /// The state at θ ∈ [0, 1] of the attempted step of `h` (before it is accepted): the cubic
    /// Hermite interpolant of both ends' states and derivatives, written into `stage`.
    fn interpolate(&mut self, theta: f64, h: f64) {
        let (x1, f0, f1) = self.workspace.ends();
        let (t2, t3) = (theta * theta, theta * theta * theta);
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = (t3 - 2.0 * t2 + theta) * h;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = (t3 - t2) * h;
        for (i, out) in self.stage.iter_mut().enumerate() {
            *out = h00 * self.state[i] + h10 * f0[i] + h01 * x1[i] + h11 * f1[i];
        }
    }

    fn accept_attempt(&mut self, h: f64) {
        self.workspace.accept(&mut self.state, h);
        self.system.project(&mut self.state);
    }
}
