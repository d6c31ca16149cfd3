//! The exact discrete Dryden filters (docs/model.md §14.3): the longitudinal first-order filter
//! H_u(s) and the vertical second-order filter H_w(s) of MIL-HDBK-1797, sampled exactly on the
//! turbulence grid (x_{k+1} = Φ x_k + G n_k, G Gᵀ = P − Φ P Φᵀ), apart from the generator of
//! [`super::turbulence`] that runs them over blocks and heights.

/// The exact discrete Dryden filters of one (σ, L, V, Δ).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct DiscreteDryden {
    /// x_u ← a_u x_u + b_u n.
    pub(super) a_u: f64,
    pub(super) b_u: f64,
    /// x_w ← Φ x_w + G n (G lower triangular).
    pub(super) phi_w: [[f64; 2]; 2],
    pub(super) g_w: [[f64; 2]; 2],
    /// Cholesky factor of the stationary covariance P of x_w.
    pub(super) p_w: [[f64; 2]; 2],
    /// w' = σ_w (√3 x_w1 + (1 − √3) x_w2): unit variance for unit σ_w.
    pub(super) c_w: [f64; 2],
}

fn cholesky2(m: [[f64; 2]; 2]) -> [[f64; 2]; 2] {
    let l11 = libm::sqrt(m[0][0].max(0.0));
    let l21 = if l11 > 0.0 { m[1][0] / l11 } else { 0.0 };
    let l22 = libm::sqrt((m[1][1] - l21 * l21).max(0.0));
    [[l11, 0.0], [l21, l22]]
}

impl DiscreteDryden {
    /// `tau_u` = L_u / V, `tau_w` = L_w / V, `dt` = Δ.
    pub(super) fn new(tau_u: f64, tau_w: f64, dt: f64) -> Self {
        // First order, unit variance: x' = −x/τ + √(2/τ) ξ.
        let a_u = libm::exp(-dt / tau_u);
        let b_u = libm::sqrt(1.0 - a_u * a_u);
        // Second order: x1' = (ξ − x1)/τ, x2' = (x1 − x2)/τ with noise intensity τ, whose
        // stationary covariance is P = [[1/2, 1/4], [1/4, 1/4]] and whose output √3 x1 + (1 − √3) x2
        // = (1 + √3 τ d/dt) x2 has unit variance and Dryden's vertical spectrum.
        let r = dt / tau_w;
        let e = libm::exp(-r);
        let phi = [[e, 0.0], [r * e, e]];
        let p = [[0.5, 0.25], [0.25, 0.25]];
        // Q = P − Φ P Φᵀ
        let mut php = [[0.0; 2]; 2];
        for (i, row) in php.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                let mut s = 0.0;
                for a in 0..2 {
                    for b in 0..2 {
                        s += phi[i][a] * p[a][b] * phi[j][b];
                    }
                }
                *v = s;
            }
        }
        let q = [
            [p[0][0] - php[0][0], p[0][1] - php[0][1]],
            [p[1][0] - php[1][0], p[1][1] - php[1][1]],
        ];
        let sqrt3 = libm::sqrt(3.0);
        DiscreteDryden {
            a_u,
            b_u,
            phi_w: phi,
            g_w: cholesky2(q),
            p_w: cholesky2(p),
            c_w: [sqrt3, 1.0 - sqrt3],
        }
    }
}
