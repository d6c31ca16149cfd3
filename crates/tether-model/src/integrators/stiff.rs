//! One attempted step of a stiffly accurate ESDIRK whose first stage is explicit (TR-BDF2 §7.6,
//! ESDIRK4(3) §7.11): the stage derivatives K_1..K_S, K_1 = f(t, x) carried over from the last
//! stage of the accepted step before (stiff accuracy: x(t + h) is the last stage), the error
//! estimate h Σ (b_i − b̂_i) K_i filtered by (I − hγJ)⁻¹, and the Newton workspace
//! ([`ImplicitStages`]). Each method supplies only how its implicit stages are set up.

use super::newton::{Failure, ImplicitStages, StageJacobian};
use super::{IntegrationStats, Step};
use crate::system::TetherSystem;

/// The stages of an S-stage method and its Newton workspace.
#[derive(Debug, Clone)]
pub(crate) struct StiffStages<const S: usize> {
    /// The Jacobian, Newton matrix and iteration (shared by both implicit methods).
    pub implicit: ImplicitStages,
    k: [Vec<f64>; S],
    /// Whether `k[0]` holds f(t, x) of the current point.
    first_stage_valid: bool,
}

/// Sets up and solves the implicit stages 2..S of one attempt, writing K_2..K_S.
pub(crate) type Stages<'a, const S: usize, Sys> = &'a mut dyn FnMut(
    &mut ImplicitStages,
    &mut [Vec<f64>; S],
    &mut Sys,
    &mut IntegrationStats,
) -> Result<(), Failure>;

impl<const S: usize> StiffStages<S> {
    pub fn new<Sys: TetherSystem>(system: &Sys) -> Self {
        let len = system.state_len();
        StiffStages {
            implicit: ImplicitStages::new(StageJacobian::for_system(system), len),
            k: std::array::from_fn(|_| vec![0.0; len]),
            first_stage_valid: false,
        }
    }

    /// Forgets the stored first stage (state, time or inputs changed outside a step).
    pub fn invalidate(&mut self) {
        self.first_stage_valid = false;
    }

    /// K_1 = f(t, x) of the current point (valid after an accepted step).
    pub fn first_stage(&self) -> &[f64] {
        &self.k[0]
    }

    /// Sets K_1 = f(t, x) of the current point (from a step of another method that ended there).
    pub fn set_first_stage(&mut self, f: &[f64]) {
        self.k[0].copy_from_slice(f);
        self.first_stage_valid = true;
    }

    /// The candidate state x(t + h) of the last attempt.
    pub fn candidate(&self) -> &[f64] {
        &self.implicit.candidate
    }

    /// Attempts a step of `h` from (t, x): K_1, then `stages` (with a Jacobian, re-evaluated once
    /// if an old one fails), then the error norm filtered with `hg` = hγ (≤ 1: accept with
    /// [`StiffStages::accept`]); counts its work in `stats`.
    pub fn attempt<Sys: TetherSystem>(
        &mut self,
        sys: &mut Sys,
        step: &Step<'_>,
        stats: &mut IntegrationStats,
        hg: f64,
        error_weights: &[f64; S],
        stages: Stages<'_, S, Sys>,
    ) -> Result<f64, Failure> {
        let Step {
            t,
            x,
            h,
            inputs,
            tol,
        } = *step;
        if !self.first_stage_valid {
            sys.derivative(t, x, &inputs.at(t), &mut self.k[0]);
            stats.evaluations += 1;
            self.first_stage_valid = true;
        }
        let k = &mut self.k;
        self.implicit
            .solve_stages(sys, t, x, inputs, stats, |implicit, sys, stats| {
                stages(implicit, k, sys, stats)
            })?;
        for (i, e) in self.implicit.err.iter_mut().enumerate() {
            *e = h * (0..S).fold(0.0, |acc, j| acc + error_weights[j] * self.k[j][i]);
        }
        let norm = self.implicit.filtered_error_norm(hg, x, tol);
        Ok(tol.with_force_error(norm, sys, &self.implicit.candidate, &self.implicit.err))
    }

    /// The last attempt's end state and the derivatives at both ends (for interpolation).
    pub fn ends(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.implicit.candidate, &self.k[0], &self.k[S - 1])
    }

    /// Takes the last attempt: the state is its last stage, whose derivative starts the next step;
    /// the Jacobian is kept but no longer fresh.
    pub fn accept(&mut self, x: &mut [f64]) {
        x.copy_from_slice(&self.implicit.candidate);
        self.k.swap(0, S - 1);
        self.implicit.accepted();
    }
}
