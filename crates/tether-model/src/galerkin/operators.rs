//! The constant parts of the Galerkin equations (docs/model.md §5.2), precomputed once.
//!
//! With L1(s) = [U'_k, −K U_k] and L2(s) = [K U_k, U'_k] (2n-vectors), e1 = L1·q, e2 = L2·q,
//! ε = e1 + ½(e1² + e2²) and N = P + EA ε, the weak form is
//!
//! ```text
//! M q̈ = Q_g − F_int(q) + Q_drag(q, q̇, t) + Q_uav(q̇, t),   F_int = ∫ N [(1 + e1) L1 + e2 L2] ds
//! ```
//!
//! M, Q_g and the linear stiffness K1 are constant. F_int is a cubic polynomial in q with the
//! coefficients c0, K1, T2, T3 of [`CubicOperators`]; the time stepping evaluates it by the same
//! Gauss–Legendre rule as the drag (exact for it up to the quadrature error of the static fields),
//! which costs O(n_q · n) instead of O(n⁴), and the tests check the two against each other.

use super::modes::Modes;
use crate::numerics::math;
use crate::statics::StaticSolution;

/// The static fields and mode values at a set of points along the cable, structure-of-arrays.
#[derive(Debug, Clone, PartialEq)]
pub struct PointData {
    /// Number of points.
    pub len: usize,
    /// Arc lengths s (m).
    pub s: Vec<f64>,
    /// Quadrature weights (m); 0 for plain sample points.
    pub w: Vec<f64>,
    /// Static tension P(s) (N).
    pub p: Vec<f64>,
    /// Curvature K(s) (1/m).
    pub k: Vec<f64>,
    /// sin θ0(s).
    pub sin0: Vec<f64>,
    /// cos θ0(s).
    pub cos0: Vec<f64>,
    /// Static position x0(s) (m).
    pub x0: Vec<f64>,
    /// Static height y0(s) (m).
    pub y0: Vec<f64>,
    /// U_k(s), mode-major: `u[k * len + i]`.
    pub u: Vec<f64>,
    /// U_k'(s), mode-major.
    pub us: Vec<f64>,
}

impl PointData {
    /// Samples the static solution and the modes at `s` (weights `w`, same length).
    pub fn new(sol: &StaticSolution, modes: &Modes, s: &[f64], w: &[f64]) -> Self {
        let len = s.len();
        let pts = sol.sample(s);
        let n = modes.len();
        let mut u = vec![0.0; n * len];
        let mut us = vec![0.0; n * len];
        for k in 0..n {
            for (i, &si) in s.iter().enumerate() {
                u[k * len + i] = modes.value(k, si);
                us[k * len + i] = modes.slope(k, si);
            }
        }
        PointData {
            len,
            s: s.to_vec(),
            w: w.to_vec(),
            p: pts.iter().map(|p| p.tension).collect(),
            k: pts.iter().map(|p| p.curvature).collect(),
            sin0: pts.iter().map(|p| math::sin(p.angle)).collect(),
            cos0: pts.iter().map(|p| math::cos(p.angle)).collect(),
            x0: pts.iter().map(|p| p.x).collect(),
            y0: pts.iter().map(|p| p.y).collect(),
            u,
            us,
        }
    }

    /// L1 and L2 (each of length 2n) at point `i`.
    pub fn l_vectors(&self, n: usize, i: usize) -> (Vec<f64>, Vec<f64>) {
        let mut l1 = vec![0.0; 2 * n];
        let mut l2 = vec![0.0; 2 * n];
        let k = self.k[i];
        for j in 0..n {
            let (u, us) = (self.u[j * self.len + i], self.us[j * self.len + i]);
            l1[j] = us;
            l1[n + j] = -k * u;
            l2[j] = k * u;
            l2[n + j] = us;
        }
        (l1, l2)
    }
}

/// Row-major dense matrix helpers for the small operators.
pub fn mat_vec(a: &[f64], dim: usize, x: &[f64], y: &mut [f64]) {
    for (i, yi) in y.iter_mut().enumerate().take(dim) {
        *yi = a[i * dim..(i + 1) * dim]
            .iter()
            .zip(x)
            .map(|(a, b)| a * b)
            .sum();
    }
}

/// The constant operators of the weak form.
#[derive(Debug, Clone, PartialEq)]
pub struct Operators {
    /// Modes per direction n.
    pub n: usize,
    /// One n×n block of M (row-major): ∫ρ U_j U_k ds + m U_j(l) U_k(l). M = blockdiag(block, block).
    pub mass_block: Vec<f64>,
    /// Its inverse (row-major).
    pub mass_block_inv: Vec<f64>,
    /// Q_g (2n): tangential −∫ρg sin θ0 U_j − mg sin θ0(l) U_j(l), normal with cos θ0.
    pub gravity: Vec<f64>,
    /// K1 (2n × 2n, row-major): ∫[(P + EA) L1 L1ᵀ + P L2 L2ᵀ] ds.
    pub stiffness: Vec<f64>,
    /// c0 (2n): ∫ P L1 ds, the prestress.
    pub prestress: Vec<f64>,
    /// U_k(l) = sin β_k (n).
    pub tip: Vec<f64>,
}

impl Operators {
    /// Builds M, Q_g, K1 and c0 by the quadrature `quad`.
    pub fn new(
        quad: &PointData,
        modes: &Modes,
        rho: f64,
        ea: f64,
        uav_mass: f64,
        gravity: f64,
        top_angle: f64,
    ) -> Result<Self, String> {
        let n = modes.len();
        let d = 2 * n;
        let tip: Vec<f64> = (0..n).map(|k| modes.tip(k)).collect();
        let mut mass = vec![0.0; n * n];
        for j in 0..n {
            for k in j..n {
                let mut acc = 0.0;
                for i in 0..quad.len {
                    acc += quad.w[i] * rho * quad.u[j * quad.len + i] * quad.u[k * quad.len + i];
                }
                let v = acc + uav_mass * tip[j] * tip[k];
                mass[j * n + k] = v;
                mass[k * n + j] = v;
            }
        }
        let mass_inv = invert_spd(&mass, n)?;
        let (st, ct) = math::sin_cos(top_angle);
        let mut qg = vec![0.0; d];
        for j in 0..n {
            let (mut a, mut b) = (0.0, 0.0);
            for i in 0..quad.len {
                let wu = quad.w[i] * rho * gravity * quad.u[j * quad.len + i];
                a += wu * quad.sin0[i];
                b += wu * quad.cos0[i];
            }
            qg[j] = -a - uav_mass * gravity * st * tip[j];
            qg[n + j] = -b - uav_mass * gravity * ct * tip[j];
        }
        let mut k1 = vec![0.0; d * d];
        let mut c0 = vec![0.0; d];
        for i in 0..quad.len {
            let (l1, l2) = quad.l_vectors(n, i);
            let (w, p) = (quad.w[i], quad.p[i]);
            for a in 0..d {
                c0[a] += w * p * l1[a];
                for b in a..d {
                    k1[a * d + b] += w * ((p + ea) * l1[a] * l1[b] + p * l2[a] * l2[b]);
                }
            }
        }
        for a in 0..d {
            for b in 0..a {
                k1[a * d + b] = k1[b * d + a];
            }
        }
        Ok(Operators {
            n,
            mass_block: mass,
            mass_block_inv: mass_inv,
            gravity: qg,
            stiffness: k1,
            prestress: c0,
            tip,
        })
    }

    /// The full 2n × 2n mass matrix (row-major).
    pub fn mass_matrix(&self) -> Vec<f64> {
        let (n, d) = (self.n, 2 * self.n);
        let mut m = vec![0.0; d * d];
        for j in 0..n {
            for k in 0..n {
                m[j * d + k] = self.mass_block[j * n + k];
                m[(n + j) * d + n + k] = self.mass_block[j * n + k];
            }
        }
        m
    }
}

/// Inverse of a small symmetric positive definite matrix by Cholesky (nalgebra).
fn invert_spd(a: &[f64], n: usize) -> Result<Vec<f64>, String> {
    let m = nalgebra::DMatrix::from_row_slice(n, n, a);
    let chol = nalgebra::Cholesky::new(m)
        .ok_or_else(|| "the Galerkin mass matrix is not positive definite".to_string())?;
    let inv = chol.inverse();
    let mut out = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            // symmetrise against round-off
            out[i * n + j] = 0.5 * (inv[(i, j)] + inv[(j, i)]);
        }
    }
    Ok(out)
}

/// The exact cubic-polynomial coefficients of F_int (docs/model.md §5.2):
///
/// * c0 = ∫ P L1 ds,
/// * K1 = ∫[(P + EA) L1L1ᵀ + P L2L2ᵀ] ds,
/// * T2_ijk = ∫EA[(3/2 L1j L1k + ½ L2j L2k) L1i + L1j L2k L2i] ds,
/// * T3_ijkl = ½∫EA (L1j L1k + L2j L2k)(L1l L1i + L2l L2i) ds,
///
/// so F_int,i = c0_i + K1_ij q_j + T2_ijk q_j q_k + T3_ijkl q_j q_k q_l. T3 has (2n)⁴ entries, so
/// this is built on demand (tests, analyses), not for the time stepping.
#[derive(Debug, Clone, PartialEq)]
pub struct CubicOperators {
    /// 2n.
    pub dim: usize,
    /// c0 (dim).
    pub c0: Vec<f64>,
    /// K1 (dim², row-major).
    pub k1: Vec<f64>,
    /// T2 (dim³, index ((i·dim + j)·dim + k)).
    pub t2: Vec<f64>,
    /// T3 (dim⁴, index (((i·dim + j)·dim + k)·dim + l)).
    pub t3: Vec<f64>,
}

impl CubicOperators {
    /// Builds the coefficients by the quadrature `quad`.
    pub fn new(quad: &PointData, n: usize, ea: f64) -> Self {
        let d = 2 * n;
        let mut c0 = vec![0.0; d];
        let mut k1 = vec![0.0; d * d];
        let mut t2 = vec![0.0; d * d * d];
        let mut t3 = vec![0.0; d * d * d * d];
        for pt in 0..quad.len {
            let (l1, l2) = quad.l_vectors(n, pt);
            let (w, p) = (quad.w[pt], quad.p[pt]);
            for i in 0..d {
                c0[i] += w * p * l1[i];
                for j in 0..d {
                    k1[i * d + j] += w * ((p + ea) * l1[i] * l1[j] + p * l2[i] * l2[j]);
                    for k in 0..d {
                        t2[(i * d + j) * d + k] += w
                            * ea
                            * ((1.5 * l1[j] * l1[k] + 0.5 * l2[j] * l2[k]) * l1[i]
                                + l1[j] * l2[k] * l2[i]);
                        let a = l1[j] * l1[k] + l2[j] * l2[k];
                        for l in 0..d {
                            t3[((i * d + j) * d + k) * d + l] +=
                                w * 0.5 * ea * a * (l1[l] * l1[i] + l2[l] * l2[i]);
                        }
                    }
                }
            }
        }
        CubicOperators {
            dim: d,
            c0,
            k1,
            t2,
            t3,
        }
    }

    /// F_int(q) from the polynomial.
    pub fn internal_force(&self, q: &[f64]) -> Vec<f64> {
        let d = self.dim;
        (0..d)
            .map(|i| {
                let mut f = self.c0[i];
                for j in 0..d {
                    f += self.k1[i * d + j] * q[j];
                    for k in 0..d {
                        let qjk = q[j] * q[k];
                        f += self.t2[(i * d + j) * d + k] * qjk;
                        let row =
                            &self.t3[((i * d + j) * d + k) * d..((i * d + j) * d + k + 1) * d];
                        f += qjk * row.iter().zip(q).map(|(t, ql)| t * ql).sum::<f64>();
                    }
                }
                f
            })
            .collect()
    }
}
