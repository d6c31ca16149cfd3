//! Newton's method on the free node positions of the discrete static cable (docs/model.md §6.3):
//! the force residual, its banded finite-difference Jacobian and the block-tridiagonal solve.

use super::StaticWind;
use crate::lumped::forces::{node_forces, CableConstants, ForceScratch};
use crate::numerics::math;
use crate::params::Parameters;
use crate::wind::ShearProfile;

type Mat2 = [[f64; 2]; 2];

/// Residual evaluator with its scratch space.
pub(super) struct Residual<'a> {
    pub(super) constants: &'a CableConstants,
    pub(super) params: &'a Parameters,
    pub(super) wind: &'a StaticWind,
    pub(super) scratch: ForceScratch,
    /// Added to every node's height where the wind is looked up (0 but in the globalised
    /// solver's difference of the shear, [`super::globalised`]).
    pub(super) height_shift: f64,
}

impl<'a> Residual<'a> {
    pub(super) fn new(
        constants: &'a CableConstants,
        params: &'a Parameters,
        wind: &'a StaticWind,
    ) -> Self {
        let n = constants.segments;
        let mut scratch = ForceScratch::new(n);
        scratch.set_uniform_wind([wind.mean, 0.0]);
        Residual {
            constants,
            params,
            wind,
            scratch,
            height_shift: 0.0,
        }
    }

    /// Forces on nodes 1..=N for free-node positions `z` (node i at z[i-1]), written into `out`.
    pub(super) fn eval(&mut self, z: &[[f64; 2]], out: &mut [[f64; 2]]) {
        for (i, &r) in z.iter().enumerate() {
            self.scratch.set_node(i + 1, r, [0.0, 0.0]);
        }
        // With shear every node sees the wind at its own height, the UAV included: its lift and
        // drag depend on its height, which the Newton iteration solves for with the rest.
        let uav_height = z.last().map_or(0.0, |r| r[1]) + self.height_shift;
        if self.wind.profile != ShearProfile::Uniform {
            let (wx, _) = self.scratch.wind_mut();
            wx[0] = self.wind.at(0.0);
            for (w, r) in wx[1..].iter_mut().zip(z) {
                *w = self.wind.at(r[1] + self.height_shift);
            }
        }
        let uav_force = self.wind.uav_force(self.params, uav_height);
        node_forces(self.constants, self.params, uav_force, &mut self.scratch);
        for (i, f) in out.iter_mut().enumerate() {
            *f = self.scratch.node_force(i + 1);
        }
    }
}

pub(super) fn norm_inf(r: &[[f64; 2]]) -> f64 {
    r.iter().fold(0.0, |m, v| m.max(v[0].abs()).max(v[1].abs()))
}

pub(super) fn norm2(r: &[[f64; 2]]) -> f64 {
    r.iter()
        .map(|v| v[0] * v[0] + v[1] * v[1])
        .sum::<f64>()
        .sqrt()
}

fn inv2(m: &Mat2) -> Option<Mat2> {
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let scale = m[0][0].abs() + m[0][1].abs() + m[1][0].abs() + m[1][1].abs();
    if !det.is_finite() || det.abs() <= 1e-14 * scale * scale || scale == 0.0 {
        return None;
    }
    Some([
        [m[1][1] / det, -m[0][1] / det],
        [-m[1][0] / det, m[0][0] / det],
    ])
}

fn mul(a: &Mat2, b: &Mat2) -> Mat2 {
    [
        [
            a[0][0] * b[0][0] + a[0][1] * b[1][0],
            a[0][0] * b[0][1] + a[0][1] * b[1][1],
        ],
        [
            a[1][0] * b[0][0] + a[1][1] * b[1][0],
            a[1][0] * b[0][1] + a[1][1] * b[1][1],
        ],
    ]
}

fn mulv(a: &Mat2, v: [f64; 2]) -> [f64; 2] {
    [
        a[0][0] * v[0] + a[0][1] * v[1],
        a[1][0] * v[0] + a[1][1] * v[1],
    ]
}

/// Solves the block-tridiagonal system (lower[i], diag[i], upper[i]) x = rhs in place of `rhs`.
pub(super) fn solve_block_tridiagonal(
    lower: &[Mat2],
    diag: &mut [Mat2],
    upper: &[Mat2],
    rhs: &mut [[f64; 2]],
) -> bool {
    let n = diag.len();
    for i in 1..n {
        let Some(inv) = inv2(&diag[i - 1]) else {
            return false;
        };
        let factor = mul(&lower[i], &inv);
        let fu = mul(&factor, &upper[i - 1]);
        let fr = mulv(&factor, rhs[i - 1]);
        for r in 0..2 {
            for col in 0..2 {
                diag[i][r][col] -= fu[r][col];
            }
            rhs[i][r] -= fr[r];
        }
    }
    for i in (0..n).rev() {
        let Some(inv) = inv2(&diag[i]) else {
            return false;
        };
        let mut b = rhs[i];
        if i + 1 < n {
            let u = mulv(&upper[i], rhs[i + 1]);
            b = [b[0] - u[0], b[1] - u[1]];
        }
        rhs[i] = mulv(&inv, b);
    }
    rhs.iter().all(|v| v[0].is_finite() && v[1].is_finite())
}

/// Newton's method on the node positions from `start`; returns the positions of nodes 1..=N and the
/// final residual, or `None` if it does not converge to `tolerance`.
pub(super) fn newton(
    residual: &mut Residual<'_>,
    start: Vec<[f64; 2]>,
    tolerance: f64,
    stiffness_scale: f64,
) -> Option<(Vec<[f64; 2]>, f64)> {
    let n = start.len();
    let mut z = start;
    let mut r = vec![[0.0; 2]; n];
    let mut rp = vec![[0.0; 2]; n];
    let mut trial = vec![[0.0; 2]; n];
    let (mut lower, mut diag, mut upper) = (
        vec![[[0.0; 2]; 2]; n],
        vec![[[0.0; 2]; 2]; n],
        vec![[[0.0; 2]; 2]; n],
    );
    residual.eval(&z, &mut r);
    let mut lambda = 0.0;
    for _ in 0..300 {
        let rn = norm_inf(&r);
        if std::env::var_os("LUMPED_DEBUG").is_some() {
            eprintln!("newton |R| = {rn:e} lambda = {lambda:e}");
        }
        if !rn.is_finite() {
            return None;
        }
        if rn <= tolerance {
            return Some((z, rn));
        }
        // Banded finite-difference Jacobian: d R_j / d z_i for |i - j| <= 1.
        let h = 1e-6
            * (1.0
                + z.iter()
                    .fold(0.0f64, |m, v| m.max(v[0].abs()).max(v[1].abs())))
            .min(1e-3);
        for colour in 0..3 {
            for k in 0..2 {
                trial.copy_from_slice(&z);
                for zi in trial.iter_mut().skip(colour).step_by(3) {
                    zi[k] += h;
                }
                residual.eval(&trial, &mut rp);
                for j in 0..n {
                    let col = [(rp[j][0] - r[j][0]) / h, (rp[j][1] - r[j][1]) / h];
                    // the perturbed node that node j sees: j-1, j or j+1 with index ≡ colour (mod 3)
                    let target = if j % 3 == colour {
                        &mut diag[j]
                    } else if j + 1 < n && (j + 1) % 3 == colour {
                        &mut upper[j]
                    } else if j >= 1 && (j - 1) % 3 == colour {
                        &mut lower[j]
                    } else {
                        continue;
                    };
                    target[0][k] = col[0];
                    target[1][k] = col[1];
                }
            }
        }
        let base = norm2(&r);
        let mut accepted = false;
        for _attempt in 0..8 {
            let mut d = diag.clone();
            for m in d.iter_mut() {
                m[0][0] -= lambda * stiffness_scale;
                m[1][1] -= lambda * stiffness_scale;
            }
            let mut step: Vec<[f64; 2]> = r.iter().map(|v| [-v[0], -v[1]]).collect();
            if !solve_block_tridiagonal(&lower, &mut d, &upper, &mut step) {
                lambda = (lambda * 10.0).max(1e-9);
                continue;
            }
            // Limit the step to a fraction of the cable length to stay near the guess's basin.
            let longest = step
                .iter()
                .fold(0.0f64, |m, v| m.max(math::hypot(v[0], v[1])));
            let cap = 0.2 * residual.constants.segment_length * n as f64;
            let mut alpha = if longest > cap { cap / longest } else { 1.0 };
            for _ in 0..30 {
                for i in 0..n {
                    trial[i] = [z[i][0] + alpha * step[i][0], z[i][1] + alpha * step[i][1]];
                }
                residual.eval(&trial, &mut rp);
                let tn = norm2(&rp);
                if tn.is_finite() && tn < (1.0 - 1e-4 * alpha) * base {
                    accepted = true;
                    break;
                }
                alpha *= 0.5;
            }
            if accepted {
                z.copy_from_slice(&trial);
                r.copy_from_slice(&rp);
                lambda *= 0.1;
                if lambda < 1e-12 {
                    lambda = 0.0;
                }
                break;
            }
            lambda = (lambda * 10.0).max(1e-9);
        }
        if !accepted {
            return None;
        }
    }
    None
}
