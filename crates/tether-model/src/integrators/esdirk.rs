//! ESDIRK4(3)6L[2]SA (Kennedy & Carpenter, *Additive Runge–Kutta schemes for
//! convection–diffusion–reaction equations*, Appl. Numer. Math. 44, 2003, the implicit part of
//! ARK4(3)6L[2]SA; docs/model.md §7.11): six stages, the first explicit, five implicit with the
//! same diagonal coefficient γ = 1/4, so one Newton matrix I − hγJ serves the whole step. Fourth
//! order, L-stable and stiffly accurate (b is the last row of A, so x(t + h) is the last stage);
//! the embedded third-order weights b̂ give the error estimate, filtered by (I − hγJ)⁻¹ as
//! TR-BDF2's. The stages are solved by the Newton iteration TR-BDF2 uses ([`super::newton`]),
//! on the chain's block-tridiagonal Jacobian for the lumped model and a dense one for the
//! Galerkin modes.

use super::newton::{Failure, ImplicitStages};
use super::stiff::StiffStages;
use super::{IntegrationStats, Step};
use crate::system::TetherSystem;

/// Stages.
const S: usize = 6;
/// The diagonal coefficient γ of every implicit stage.
pub(crate) const GAMMA: f64 = 0.25;
/// Nodes c_i (the row sums of A).
pub(crate) const C: [f64; S] = [0.0, 0.5, 83.0 / 250.0, 31.0 / 50.0, 17.0 / 20.0, 1.0];
/// The strictly lower part of A (the diagonal is γ after the first stage); its last row is b.
#[rustfmt::skip]
pub(crate) const A: [[f64; S - 1]; S] = [
    [0.0; 5],
    [0.25, 0.0, 0.0, 0.0, 0.0],
    [8611.0 / 62500.0, -1743.0 / 31250.0, 0.0, 0.0, 0.0],
    [5012029.0 / 34652500.0, -654441.0 / 2922500.0, 174375.0 / 388108.0, 0.0, 0.0],
    [15267082809.0 / 155376265600.0, -71443401.0 / 120774400.0, 730878875.0 / 902184768.0,
        2285395.0 / 8070912.0, 0.0],
    [82889.0 / 524892.0, 0.0, 15625.0 / 83664.0, 69875.0 / 102672.0, -2260.0 / 8211.0],
];
/// The embedded third-order weights b̂.
#[rustfmt::skip]
pub(crate) const B_HAT: [f64; S] = [
    4586570599.0 / 29645900160.0, 0.0, 178811875.0 / 945068544.0, 814220225.0 / 1159782912.0,
    -3700637.0 / 11593932.0, 61727.0 / 225920.0,
];

/// The full weights b (the last row of A with γ), for the order conditions and the estimate.
pub(crate) fn weights() -> [f64; S] {
    std::array::from_fn(|j| if j < S - 1 { A[S - 1][j] } else { GAMMA })
}

/// Workspace of ESDIRK4(3) on a state of positions and velocities.
#[derive(Debug, Clone)]
pub(crate) struct Esdirk {
    /// Its six stages and the Newton workspace shared with TR-BDF2.
    pub steps: StiffStages<S>,
    /// b − b̂.
    error_weights: [f64; S],
}

impl Esdirk {
    pub fn new<Sys: TetherSystem>(system: &Sys) -> Self {
        let b = weights();
        Esdirk {
            steps: StiffStages::new(system),
            error_weights: std::array::from_fn(|j| b[j] - B_HAT[j]),
        }
    }

    /// Attempts a step of `h` from (t, x): the filtered error norm (≤ 1: accept with
    /// [`StiffStages::accept`]) or why the stages could not be solved; counts its work in `stats`.
    pub fn attempt<Sys: TetherSystem>(
        &mut self,
        sys: &mut Sys,
        step: &Step<'_>,
        stats: &mut IntegrationStats,
    ) -> Result<f64, Failure> {
        let Step { h, .. } = *step;
        self.steps.attempt(
            sys,
            step,
            stats,
            h * GAMMA,
            &self.error_weights,
            &mut |implicit, k, sys, stats| Self::stages(implicit, k, sys, step, stats),
        )
    }

    /// Solves the five implicit stages; on success `candidate` = x(t + h) (the last stage).
    fn stages<Sys: TetherSystem>(
        implicit: &mut ImplicitStages,
        k: &mut [Vec<f64>; S],
        sys: &mut Sys,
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
        let hg = h * GAMMA;
        implicit.factor_for(hg, stats)?;
        let n2 = implicit.half();
        for s in 1..S {
            let (done, rest) = k.split_at_mut(s);
            // Z_s = x + h Σ_{j<s} a_sj K_j + hγ K_s
            for (i, b) in implicit.base.iter_mut().enumerate() {
                *b = x[i] + h * (0..s).fold(0.0, |acc, j| acc + A[s][j] * done[j][i]);
            }
            // predictor: K_s ≈ K_{s−1}, so V ≈ B_v + hγ a_{s−1}
            let previous = &done[s - 1];
            for i in 0..n2 {
                implicit.candidate[n2 + i] = implicit.base[n2 + i] + hg * previous[n2 + i];
            }
            implicit.newton(sys, t + C[s] * h, hg, inputs, tol, stats, &mut rest[0])?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::math;

    /// The full A with its diagonal.
    fn a(i: usize, j: usize) -> f64 {
        match (i, j) {
            (0, _) => 0.0,
            _ if j == i => GAMMA,
            _ if j < i => A[i][j],
            _ => 0.0,
        }
    }

    /// The eight order conditions up to order 4 (Butcher's trees), as residuals of weights `b`.
    fn order_residuals(b: &[f64; S]) -> [f64; 8] {
        let dot = |u: &dyn Fn(usize) -> f64| (0..S).map(|i| b[i] * u(i)).sum::<f64>();
        let ac = |i: usize| (0..S).map(|j| a(i, j) * C[j]).sum::<f64>();
        let ac2 = |i: usize| (0..S).map(|j| a(i, j) * C[j] * C[j]).sum::<f64>();
        let aac = |i: usize| (0..S).map(|j| a(i, j) * ac(j)).sum::<f64>();
        [
            dot(&|_| 1.0) - 1.0,
            dot(&|i| C[i]) - 1.0 / 2.0,
            dot(&|i| C[i] * C[i]) - 1.0 / 3.0,
            dot(&ac) - 1.0 / 6.0,
            dot(&|i| math::powi(C[i], 3)) - 1.0 / 4.0,
            dot(&|i| C[i] * ac(i)) - 1.0 / 8.0,
            dot(&ac2) - 1.0 / 12.0,
            dot(&aac) - 1.0 / 24.0,
        ]
    }

    /// C83: the transcribed coefficients are consistent (c = row sums of A), b satisfies the
    /// conditions of order 4 and b̂ those of order 3 but not of order 4 (so b − b̂ measures the
    /// third-order error), and the method is stiffly accurate with an explicit first stage.
    #[test]
    fn esdirk_coefficients_satisfy_the_order_conditions() {
        for (i, ci) in C.iter().enumerate() {
            let row: f64 = (0..S).map(|j| a(i, j)).sum();
            assert!((row - ci).abs() < 1e-15, "row {i}: {row} against c = {ci}");
        }
        let b = weights();
        for (k, r) in order_residuals(&b).iter().enumerate() {
            assert!(r.abs() < 1e-15, "b, condition {k}: {r:e}");
        }
        let embedded = order_residuals(&B_HAT);
        for (k, r) in embedded[..4].iter().enumerate() {
            assert!(r.abs() < 1e-15, "b̂, condition {k}: {r:e}");
        }
        assert!(embedded[4..].iter().any(|r| r.abs() > 1e-4), "{embedded:?}");
        assert_eq!(C[S - 1], 1.0);
        assert!(A[0].iter().all(|&v| v == 0.0));
    }

    /// The stability function R(z) = Y_S of y' = z y over one step (complex z as (re, im)):
    /// Y_i = (1 + z Σ_{j<i} a_ij Y_j) / (1 − z a_ii), exact for a lower-triangular A.
    fn stability(z: (f64, f64)) -> (f64, f64) {
        let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
        let div = |a: (f64, f64), b: (f64, f64)| {
            let d = b.0 * b.0 + b.1 * b.1;
            ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
        };
        let mut y = [(0.0, 0.0); S];
        for i in 0..S {
            let sum = (0..i).fold((0.0, 0.0), |s, j| {
                let t = mul(z, y[j]);
                (s.0 + a(i, j) * t.0, s.1 + a(i, j) * t.1)
            });
            let den = (1.0 - z.0 * a(i, i), -z.1 * a(i, i));
            y[i] = div((1.0 + sum.0, sum.1), den);
        }
        y[S - 1]
    }

    /// C83: L-stability: |R| ≤ 1 on the imaginary axis (A-stable: R is analytic in the left half
    /// plane, its only poles at 1/γ > 0) and R(z) → 0 as z → −∞, while near 0 R(z) follows e^z.
    #[test]
    fn esdirk_is_l_stable() {
        for k in 0..=400 {
            let y = math::powf(10f64, -2.0 + 8.0 * k as f64 / 400.0);
            let r = stability((0.0, y));
            let modulus = (r.0 * r.0 + r.1 * r.1).sqrt();
            assert!(modulus <= 1.0 + 1e-12, "|R({y}i)| = {modulus}");
        }
        let far = stability((-1e8, 0.0));
        assert!(far.0.abs() < 1e-6 && far.1 == 0.0, "{far:?}");
        let near = stability((-0.1, 0.0));
        assert!((near.0 - math::exp(-0.1f64)).abs() < 1e-6, "{near:?}");
    }
}
