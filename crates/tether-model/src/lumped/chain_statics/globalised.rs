//! The globalised static solver (docs/model.md §6.3.2), tried only when the Newton path of
//! [`super::newton`] fails, so the configurations that path solves keep their bits.
//!
//! Two things make the plain iteration fail inside the declared ranges. Its finite-difference
//! Jacobian steps the nodes by about 1e-4 m, which for a stiff cable (steel, EA ≈ 1e6 N) is more
//! than the stretch of a grounded segment (L0 H/EA ≈ 3e-5 m): the difference crosses the kink of
//! the tension-only law and the matrix is wrong. And its full Newton steps, with a line search on
//! ‖R‖₂, have no guarantee of progress from a start far from the solution (a strong shear, a thick
//! cable in the wind). So here:
//!
//! * the Jacobian is the dynamics' closed form ([`crate::lumped::jacobian::chain_jacobian`],
//!   times the node masses), exact for a taut or slack segment at any stiffness, plus the
//!   dependence of each node's drag and of the UAV's loads on the wind at its own height (one
//!   extra residual evaluation with every height shifted, the shear's only contribution);
//! * the step is pseudo-transient continuation (ΨTC, Kelley & Keyes 1998): (J − μ D) δ = −R with
//!   D the per-node stiffness scale, i.e. an implicit Euler step of the overdamped flow
//!   D ż = R(z), which every stable equilibrium attracts; μ falls as steps succeed (Newton's
//!   quadratic convergence at the end) and rises when one fails;
//! * if even that fails, a homotopy from a configuration it reaches — a soft cable in still air
//!   without shear — to the requested one, in steps that halve when one fails.

use super::guess::{catenary_guess, continuous_guess};
use super::newton::{norm_inf, solve_block_tridiagonal, Residual};
use super::StaticWind;
use crate::lumped::forces::CableConstants;
use crate::lumped::jacobian::chain_jacobian;
use crate::numerics::math;
use crate::numerics::Tridiagonal;
use crate::params::Parameters;
use crate::wind::ShearProfile;

/// Iterations of one ΨTC solve before it gives up.
const MAX_ITERATIONS: usize = 400;

/// Halvings of a step along its direction before μ is raised.
const BACKTRACKS: usize = 6;

/// The force Jacobian ∂R/∂z of the free nodes at `z`, after `residual.eval(z, r)`, as 2×2 blocks
/// (lower, diagonal, upper) of the block-tridiagonal matrix.
fn jacobian(
    residual: &mut Residual<'_>,
    z: &[[f64; 2]],
    r: &[[f64; 2]],
    blocks: &mut (Tridiagonal, Tridiagonal),
    shifted: &mut [[f64; 2]],
) {
    let n = z.len();
    let c = residual.constants;
    // `eval(z)` left the segment data of z in the scratch.
    chain_jacobian(
        c,
        residual.params,
        &residual.scratch,
        &residual.wind.rotor_speeds,
        &mut blocks.0,
        &mut blocks.1,
    );
    let positions = &mut blocks.0;
    // chain_jacobian is ∂a/∂r: back to forces, row by row.
    for k in 0..n {
        let m = c.mass(k + 1);
        for b in [
            &mut positions.lower[k],
            &mut positions.diagonal[k],
            &mut positions.upper[k],
        ] {
            *b = b.map(|v| v * m);
        }
    }
    if residual.wind.profile != ShearProfile::Uniform {
        // Each node's drag (and the UAV's loads at the top node) depends on the wind at its own
        // height only: one evaluation with every height shifted gives the whole column ∂/∂y
        // through the wind, at fixed geometry.
        let top = z.iter().fold(1.0f64, |m, v| m.max(v[1].abs()));
        let h = 1e-7 * top;
        residual.height_shift = h;
        residual.eval(z, shifted);
        residual.height_shift = 0.0;
        for k in 0..n {
            positions.diagonal[k][1] += (shifted[k][0] - r[k][0]) / h;
            positions.diagonal[k][3] += (shifted[k][1] - r[k][1]) / h;
        }
        // restore the scratch's segment data for z (the caller does not need it, but keep the
        // evaluator's state that of the current iterate)
        residual.eval(z, shifted);
    }
}

/// ΨTC from `start` on `residual`; the free-node positions and the final residual, or `None`.
pub(super) fn pseudo_transient(
    residual: &mut Residual<'_>,
    start: Vec<[f64; 2]>,
    tolerance: f64,
) -> Option<(Vec<[f64; 2]>, f64)> {
    let n = start.len();
    let mut z = start;
    let mut r = vec![[0.0; 2]; n];
    let mut trial_r = vec![[0.0; 2]; n];
    let mut trial = vec![[0.0; 2]; n];
    let mut shifted = vec![[0.0; 2]; n];
    let mut blocks = (Tridiagonal::new(n), Tridiagonal::new(n));
    let length = residual.constants.segment_length * n as f64;
    residual.eval(&z, &mut r);
    // μ in units of the per-node stiffness: 1 is a step of the overdamped flow of about the
    // stiffness's own time, 1e-12 is Newton.
    let mut mu = 0.0;
    for _ in 0..MAX_ITERATIONS {
        let rn = norm_inf(&r);
        if std::env::var_os("LUMPED_DEBUG").is_some() {
            eprintln!("ptc |R| = {rn:e} mu = {mu:e}");
        }
        if !rn.is_finite() {
            return None;
        }
        if rn <= tolerance {
            return Some((z, rn));
        }
        jacobian(residual, &z, &r, &mut blocks, &mut shifted);
        let positions = &blocks.0;
        // D: each node's own stiffness (largest diagonal entry), floored so that a node between
        // two slack segments still moves with the flow.
        let floor = 1e-9 * residual.constants.axial_stiffness / residual.constants.segment_length;
        let scale: Vec<f64> = positions
            .diagonal
            .iter()
            .map(|b| b.iter().fold(floor, |m, v| m.max(v.abs())))
            .collect();
        // the merit: the residual in displacements, ‖D⁻¹R‖₂ (the rows' stiffnesses differ by decades)
        let merit = |r: &[[f64; 2]]| -> f64 {
            r.iter()
                .zip(&scale)
                .map(|(v, s)| math::powi(v[0] / s, 2) + math::powi(v[1] / s, 2))
                .sum::<f64>()
                .sqrt()
        };
        let base = merit(&r);
        let mut accepted = false;
        for _ in 0..40 {
            let lower: Vec<[[f64; 2]; 2]> = positions.lower.iter().map(mat).collect();
            let upper: Vec<[[f64; 2]; 2]> = positions.upper.iter().map(mat).collect();
            let mut diag: Vec<[[f64; 2]; 2]> = positions.diagonal.iter().map(mat).collect();
            for (d, s) in diag.iter_mut().zip(&scale) {
                d[0][0] -= mu * s;
                d[1][1] -= mu * s;
            }
            let mut step: Vec<[f64; 2]> = r.iter().map(|v| [-v[0], -v[1]]).collect();
            if solve_block_tridiagonal(&lower, &mut diag, &upper, &mut step) {
                // no step longer than a fifth of the cable: stay in the start's basin
                let longest = step
                    .iter()
                    .fold(0.0f64, |m, v| m.max(math::hypot(v[0], v[1])));
                let mut alpha = (0.2 * length / longest).min(1.0);
                for _ in 0..BACKTRACKS {
                    for i in 0..n {
                        trial[i] = [z[i][0] + alpha * step[i][0], z[i][1] + alpha * step[i][1]];
                    }
                    residual.eval(&trial, &mut trial_r);
                    let tn = merit(&trial_r);
                    if tn.is_finite() && tn < (1.0 - 1e-4 * alpha) * base {
                        accepted = true;
                        break;
                    }
                    alpha *= 0.5;
                }
                if accepted {
                    break;
                }
            }
            mu = (mu * 8.0).max(1e-10);
            if mu > 1e12 {
                break;
            }
        }
        if !accepted {
            residual.eval(&z, &mut r);
            return None;
        }
        std::mem::swap(&mut z, &mut trial);
        std::mem::swap(&mut r, &mut trial_r);
        mu *= 0.25;
        if mu < 1e-14 {
            mu = 0.0;
        }
    }
    None
}

fn mat(b: &[f64; 4]) -> [[f64; 2]; 2] {
    [[b[0], b[1]], [b[2], b[3]]]
}

/// The path of a homotopy from a configuration the solver reaches (t = 0) to the requested one
/// (t = 1).
#[derive(Debug, Clone, Copy)]
pub(super) enum Homotopy {
    /// From a soft cable (EA no more than 1000 times the loads `loads`, N) in still air without
    /// shear: EA moves on a log scale, the wind and the shear exponent linearly.
    SoftAndStill { loads: f64 },
    /// From the uniform wind (the shear exponent 0) to the requested shear, linearly: the branch
    /// of equilibria that a UAV hovering in a uniform wind follows as the shear grows.
    Shear,
    /// From a soft cable (as [`Homotopy::SoftAndStill`]) in the requested wind, EA alone on a log
    /// scale: for a stiff cable whose drag dominates the loads (d = 1 m: EA = 1.5e9 N and some
    /// 3.6 kN of drag on 200 m against a UAV lifting 30 N), where the still air of
    /// [`Homotopy::SoftAndStill`] is degenerate (the lift does not carry the cable there, and the
    /// part on the frictionless ground has no horizontal stiffness).
    SoftInWind { loads: f64 },
}

fn blend(p: &Parameters, wind: &StaticWind, path: Homotopy, t: f64) -> (Parameters, StaticWind) {
    let mut q = p.clone();
    let mut w = *wind;
    if let Homotopy::SoftAndStill { loads } = path {
        let ea = p.axial_stiffness();
        let soft = ea.min(1e3 * loads.max(1e-9));
        let ea_t = soft * math::powf(ea / soft, t);
        q.cable_elastic_modulus = p.cable_elastic_modulus * ea_t / ea;
        w.mean = wind.mean * t;
    }
    if let Homotopy::SoftInWind { loads } = path {
        let ea = p.axial_stiffness();
        let soft = ea.min(1e3 * loads.max(1e-9));
        q.cable_elastic_modulus = p.cable_elastic_modulus * soft * math::powf(ea / soft, t) / ea;
        return (q, w);
    }
    q.wind_shear_exponent = p.wind_shear_exponent * t;
    if let ShearProfile::Power {
        reference_height,
        exponent,
    } = wind.profile
    {
        w.profile = ShearProfile::Power {
            reference_height,
            exponent: exponent * t,
        };
    }
    (q, w)
}

/// Continuation along `path` from its t = 0 configuration, solved by ΨTC from `start` (or, when
/// `None`, from the continuous cable of that configuration), to the requested one; the steps in t
/// halve when one fails (down to 1/4096) and double when one succeeds.
pub(super) fn continuation(
    c: &CableConstants,
    p: &Parameters,
    wind: &StaticWind,
    path: Homotopy,
    start: Option<Vec<[f64; 2]>>,
    tolerance: impl Fn(&CableConstants) -> f64,
) -> Option<(Vec<[f64; 2]>, f64)> {
    let at = |t: f64| {
        let (q, w) = blend(p, wind, path, t);
        let mut qc = c.clone();
        qc.axial_stiffness = q.axial_stiffness();
        (q, w, qc)
    };
    let solve_at = |t: f64, from: Vec<[f64; 2]>| {
        let (q, w, qc) = at(t);
        let mut residual = Residual::new(&qc, &q, &w);
        pseudo_transient(&mut residual, from, tolerance(&qc))
    };
    let (q, w, qc) = at(0.0);
    let start = start.unwrap_or_else(|| {
        let force = w.uav_force(&q, w.at_reference());
        continuous_guess(&qc, &q, w.mean, force).unwrap_or_else(|| catenary_guess(&qc, force))
    });
    let (mut z, mut res) = solve_at(0.0, start)?;
    let (mut t, mut dt) = (0.0f64, 0.125f64);
    while t < 1.0 {
        let next = (t + dt).min(1.0);
        match solve_at(next, z.clone()) {
            Some((zn, rn)) => {
                (z, res, t) = (zn, rn, next);
                dt = (2.0 * dt).min(0.5);
            }
            None => {
                dt *= 0.5;
                if dt < 1.0 / 4096.0 {
                    return None;
                }
            }
        }
    }
    Some((z, res))
}
