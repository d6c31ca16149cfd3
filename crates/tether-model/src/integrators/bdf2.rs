//! Variable-step BDF2 (docs/model.md §7.13): one implicit stage per step, where TR-BDF2 solves two
//! and ESDIRK4(3) five. Where the communication points pin the step (0.05 s exchanges with a
//! cable whose accuracy would allow longer steps), the cost of a step is the cost of its implicit
//! stages, so the one-stage multistep method is the cheapest of the L-stable ones.
//!
//! With ω = h/h_n the ratio of the step to the previous one (Hairer & Wanner II §III.5):
//!
//! ```text
//! x_{n+1} = (1+ω)²/(1+2ω) x_n − ω²/(1+2ω) x_{n−1} + h (1+ω)/(1+2ω) f(t_{n+1}, x_{n+1})
//! ```
//!
//! second order, A- and L-stable, zero-stable for ω < 1 + √2; the controller lets the step grow
//! by at most [`MAX_GROWTH`] per step. The stage is solved by the Newton iteration of TR-BDF2 on the
//! same Jacobian ([`super::newton`]), from the predictor
//! x̃ = x_n + h f_n + ω² (x_{n−1} − x_n + h_n f_n) (the quadratic through x_{n−1}, x_n with slope
//! f_n at t_n). The local error is Milne's estimate (1+ω)/(2+3ω) · (x_{n+1} − x̃) (the two errors'
//! leading terms are −ω²(1+ω)²/(6(1+2ω)) h_n³ x‴ and ω²(1+ω)/6 h_n³ x‴), not filtered.
//!
//! The history (x_{n−1}, h_n, f_n) is part of the integrator's state and of the FMU state. It
//! carries across communication points. Where there is no history (the first step, a state set
//! from outside, a tunable parameter changed), where the step would grow by more than
//! [`OMEGA_MAX`], and after a BDF2 attempt that was rejected, the step is a TR-BDF2 step, which
//! starts from x_n alone. The last rule is for kinks of the solution, above all an input that
//! steps at a communication point: across one the history makes BDF2 first order, and its error
//! estimate, seeing the kink, would cut the step by orders of magnitude before the history had
//! moved past it. It rests on the accept/reject decision every adaptive method makes, not on a
//! comparison of input values, which masters round differently.

use super::newton::Failure;
use super::trbdf2::TrBdf2;
use super::{IntegrationStats, Step};
use crate::system::TetherSystem;

/// Largest ratio of one step to the previous one that a BDF2 step takes; beyond it the step is a
/// TR-BDF2 step. Variable-step BDF2 is zero-stable for ratios below 1 + √2 ≈ 2.414 (Grigorieff
/// 1983). It lies above [`MAX_GROWTH`] and away from the ratios the landing makes exactly (2 after
/// a communication step cut in two halves), so that a ratio the master's rounding of the
/// communication points moves by an ulp never switches the method (it did at 2: 6e-4 of the top
/// tension between t = k·h and t += h).
pub(crate) const OMEGA_MAX: f64 = 2.2;

/// The step controller's largest growth factor under BDF2 (docs/model.md §7.4).
pub(crate) const MAX_GROWTH: f64 = 2.0;

/// A stage whose Newton iteration contracted slower than this has the Jacobian evaluated anew
/// before the next step. An aged matrix otherwise ends in a stage that fails after
/// [`super::newton`]'s eight iterations and is then re-evaluated anyway. With the lumped chain's
/// own Jacobian (one evaluation of f, docs/model.md §7.14) a refresh is cheap: on the N = 200 row
/// (docs/integrators.md §5)
/// 0.01 takes 1.23 Newton iterations per step (59 Jacobians), 0.1 1.44 (44); with the 13
/// evaluations of finite differences 0.1 was the best. Only a measured rate counts: a stage that
/// stops after one iteration measures none (a rate of 0, refreshing after every second
/// iteration, resets the carried rate so often that it takes 1.56).
const REFRESH_RATE: f64 = 0.01;

/// The coefficients (a1, a2, β) of x_{n+1} = a1 x_n + a2 x_{n−1} + hβ f_{n+1} for ω = h/h_n.
pub(crate) fn coefficients(omega: f64) -> (f64, f64, f64) {
    let d = 1.0 + 2.0 * omega;
    (
        (1.0 + omega) * (1.0 + omega) / d,
        -omega * omega / d,
        (1.0 + omega) / d,
    )
}

/// Milne's factor: the local error is this times (corrector − predictor).
pub(crate) fn error_factor(omega: f64) -> f64 {
    (1.0 + omega) / (2.0 + 3.0 * omega)
}

/// The method's past, what it needs beyond x_n.
#[derive(Debug, Clone, PartialEq)]
struct History {
    /// h_n, the last accepted step (0: no history).
    step: f64,
    /// x_{n−1}.
    previous: Vec<f64>,
    /// f_n = f(t_n, x_n) as the last step's stage equation gave it.
    derivative: Vec<f64>,
}

/// Workspace of BDF2.
#[derive(Debug, Clone)]
pub(crate) struct Bdf2 {
    /// The starting step, whose Newton workspace (Jacobian, factorization, rate memory) the BDF2
    /// steps share.
    pub start: TrBdf2,
    history: History,
    /// The history at the start of the current call, restored when the call fails.
    saved: History,
    /// Whether the last attempt was a BDF2 step (else a TR-BDF2 one).
    multistep: bool,
    /// Whether the starting step's K_1 is f_n of the history (set when it is needed only).
    first_stage_in_history: bool,
    /// Whether the last attempt was a rejected BDF2 step: the retry is a TR-BDF2 step. Cleared by
    /// an accepted step and at every call's start, so it is not part of the FMU state.
    retry_one_step: bool,
    /// The last attempt's predictor x̃.
    predicted: Vec<f64>,
    /// f(t_{n+1}, x_{n+1}) of the last attempt's stage.
    stage_derivative: Vec<f64>,
}

impl Bdf2 {
    pub fn new<S: TetherSystem>(system: &S) -> Self {
        let len = system.state_len();
        let history = History {
            step: 0.0,
            previous: vec![0.0; len],
            derivative: vec![0.0; len],
        };
        Bdf2 {
            start: TrBdf2::new(system),
            saved: history.clone(),
            history,
            multistep: false,
            first_stage_in_history: false,
            retry_one_step: false,
            predicted: vec![0.0; len],
            stage_derivative: vec![0.0; len],
        }
    }

    /// Attempts a step of `h` from (t, x): a BDF2 step when the history allows it, else a TR-BDF2
    /// step. Returns the error norm (≤ 1: accept with [`Bdf2::accept`]) or why the stage
    /// could not be solved.
    pub fn attempt<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        step: &Step<'_>,
        stats: &mut IntegrationStats,
    ) -> Result<f64, Failure> {
        let Step {
            t,
            x,
            h,
            inputs,
            tol,
        } = *step;
        let omega = h / self.history.step;
        self.multistep = !self.retry_one_step && self.history.step > 0.0 && omega <= OMEGA_MAX;
        if !self.multistep {
            if self.first_stage_in_history {
                // a TR-BDF2 step after BDF2 steps of this call starts from the same f_n
                self.start.steps.set_first_stage(&self.history.derivative);
                self.first_stage_in_history = false;
            }
            return self.start.attempt(sys, step, stats);
        }
        let (a1, a2, beta) = coefficients(omega);
        let hd = h * beta;
        let (hn, omega2) = (self.history.step, omega * omega);
        let History {
            previous,
            derivative,
            ..
        } = &self.history;
        let implicit = &mut self.start.steps.implicit;
        // one pass: the predictor and the stage's constant part B = a1 x_n + a2 x_{n−1}
        for (((p, b), (xi, pi)), di) in self
            .predicted
            .iter_mut()
            .zip(implicit.base.iter_mut())
            .zip(x.iter().zip(previous))
            .zip(derivative)
        {
            *p = xi + h * di + omega2 * (pi - xi + hn * di);
            *b = a1 * xi + a2 * pi;
        }
        let (predicted, k) = (&self.predicted, &mut self.stage_derivative);
        implicit.solve_stages(sys, t, x, inputs, stats, |implicit, sys, stats| {
            implicit.factor_for(hd, stats)?;
            let n2 = implicit.half();
            implicit.candidate[n2..].copy_from_slice(&predicted[n2..]);
            implicit.newton(sys, t + h, hd, inputs, tol, stats, k)
        })?;
        if implicit.last_rate > REFRESH_RATE {
            // the matrix has aged: evaluate it anew before the next step rather than after a
            // stage that fails on it
            implicit.jacobian_valid = false;
        }
        // Milne's estimate, not filtered: the stiff components sit on their slow manifold, where
        // the extrapolation predicts them as well as the rest (the filter's solve would cost a
        // sixth of the step and changes neither the steps nor the accuracy measurably,
        // docs/model.md §7.13)
        let c = error_factor(omega);
        // four partial sums, so that the loop vectorises (one sum is bound by its latency)
        let mut sums = [0.0; 4];
        let (z, p) = (&implicit.candidate[..], &predicted[..]);
        let lanes = x.len() / 4 * 4;
        for ((zc, pc), xc) in z[..lanes]
            .chunks_exact(4)
            .zip(p[..lanes].chunks_exact(4))
            .zip(x[..lanes].chunks_exact(4))
        {
            for l in 0..4 {
                let q = c * (zc[l] - pc[l]) / tol.weight(xc[l], zc[l]);
                sums[l] += q * q;
            }
        }
        for i in lanes..x.len() {
            let q = c * (z[i] - p[i]) / tol.weight(x[i], z[i]);
            sums[0] += q * q;
        }
        let sum = (sums[0] + sums[1]) + (sums[2] + sums[3]);
        let mut err = (sum / x.len().max(1) as f64).sqrt();
        if tol.forces {
            for ((e, zi), pi) in implicit.err.iter_mut().zip(z).zip(p) {
                *e = c * (zi - pi);
            }
            err = tol.with_force_error(err, sys, z, &implicit.err);
        }
        // NaN (a non-finite candidate) counts as rejected too
        self.retry_one_step = err.is_nan() || err > 1.0;
        Ok(err)
    }

    /// The candidate state x(t + h) of the last attempt.
    pub fn candidate(&self) -> &[f64] {
        self.start.steps.candidate()
    }

    /// The last attempt's end state and the derivatives at both ends (for interpolation).
    pub fn ends(&self) -> (&[f64], &[f64], &[f64]) {
        if self.multistep {
            (
                self.start.steps.candidate(),
                &self.history.derivative,
                &self.stage_derivative,
            )
        } else {
            self.start.steps.ends()
        }
    }

    /// Takes the last attempt of `h`: x_n becomes x_{n−1}, the candidate x_n.
    pub fn accept(&mut self, x: &mut [f64], h: f64) {
        self.retry_one_step = false;
        self.history.previous.copy_from_slice(x);
        self.history.step = h;
        if self.multistep {
            x.copy_from_slice(self.start.steps.candidate());
            // the old f_n is not needed again; the next attempt overwrites the stage's
            std::mem::swap(&mut self.history.derivative, &mut self.stage_derivative);
            self.start.steps.invalidate();
            self.first_stage_in_history = true;
            self.start.steps.implicit.accepted();
        } else {
            self.start.steps.accept(x);
            self.history
                .derivative
                .copy_from_slice(self.start.steps.first_stage());
        }
    }

    /// Forgets the first stage of a TR-BDF2 step (the inputs may change at a communication point);
    /// the history stays.
    pub fn invalidate(&mut self) {
        self.start.steps.invalidate();
        self.first_stage_in_history = false;
        self.retry_one_step = false;
    }

    /// Forgets the history too (the state was set from outside, or f changed: a tunable
    /// parameter).
    pub fn forget_history(&mut self) {
        self.invalidate();
        self.history.step = 0.0;
    }

    /// Whether a history is held (a BDF2 step may follow).
    pub fn has_history(&self) -> bool {
        self.history.step > 0.0
    }

    /// Keeps the history of the start of a call, for [`Bdf2::restore_saved`].
    pub fn save(&mut self) {
        self.saved.clone_from(&self.history);
    }

    /// Returns to the history saved at the start of the call.
    pub fn restore_saved(&mut self) {
        self.history.clone_from(&self.saved);
        self.invalidate();
    }

    /// The history's part of the FMU state: h_n, x_{n−1}, f_n.
    pub fn history_values(&self) -> Vec<f64> {
        let mut v = vec![self.history.step];
        v.extend(&self.history.previous);
        v.extend(&self.history.derivative);
        v
    }

    /// The number of values of [`Bdf2::history_values`].
    pub fn history_len(&self) -> usize {
        1 + 2 * self.history.previous.len()
    }

    /// Restores [`Bdf2::history_values`].
    pub fn set_history_values(&mut self, v: &[f64]) -> Result<(), &'static str> {
        if v.len() != self.history_len() {
            return Err("wrong length of the BDF2 history for this tether model");
        }
        if v[0] < 0.0 {
            return Err("negative previous step of the BDF2 history");
        }
        let n = self.history.previous.len();
        self.history.step = v[0];
        self.history.previous.copy_from_slice(&v[1..1 + n]);
        self.history.derivative.copy_from_slice(&v[1 + n..]);
        self.invalidate();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The coefficients reproduce every quadratic exactly (second order) for any step ratio, and
    /// Milne's factor is the ratio of the corrector's to the two errors' difference on a cubic.
    #[test]
    fn bdf2_coefficients_are_exact_for_quadratics_and_milne_factor_fits_cubics() {
        for omega in [0.1, 0.5, 1.0, 1.7, MAX_GROWTH, OMEGA_MAX] {
            let (a1, a2, beta) = coefficients(omega);
            // t_{n−1} = −1, t_n = 0, t_{n+1} = ω
            for (y, dy) in [
                (
                    &(|_t: f64| 1.0) as &dyn Fn(f64) -> f64,
                    &(|_t: f64| 0.0) as &dyn Fn(f64) -> f64,
                ),
                (&|t| t, &|_t| 1.0),
                (&|t| t * t, &|t| 2.0 * t),
            ] {
                let residual = y(omega) - a1 * y(0.0) - a2 * y(-1.0) - omega * beta * dy(omega);
                assert!(residual.abs() < 1e-14, "ω = {omega}: {residual:e}");
            }
            // y = t³/6: the corrector solved with the exact f, the predictor with the exact f_n
            let y = |t: f64| t * t * t / 6.0;
            let corrector = a1 * y(0.0) + a2 * y(-1.0) + omega * beta * omega * omega / 2.0;
            let predictor = y(0.0) + omega * 0.0 + omega * omega * (y(-1.0) - y(0.0));
            let local_error = y(omega) - corrector;
            let estimate = error_factor(omega) * (corrector - predictor);
            assert!(
                (local_error + estimate).abs() < 1e-14 * local_error.abs().max(1.0),
                "ω = {omega}: error {local_error:e}, estimate {estimate:e}"
            );
            assert!(local_error.abs() > 1e-3, "a cubic has a local error");
        }
    }
}
