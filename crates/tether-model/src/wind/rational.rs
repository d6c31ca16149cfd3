//! Rational turbulence filters of order up to three, sampled exactly on a time grid
//! (docs/model.md §14.6): the von Kármán approximations of MIL-HDBK-1797.
//!
//! A filter H(p) = N(p) / D(p) in the dimensionless p = (L/V) s becomes the controllable canonical
//! state space x' = A x + B ξ, y = C x (time in units of τ = L/V). On the grid Δ the state obeys
//! x_{k+1} = Φ x_k + G n_k with Φ = e^{AΔ/τ}, P the stationary covariance (A P + P Aᵀ + B Bᵀ = 0)
//! and G Gᵀ = P − Φ P Φᵀ: the samples have exactly the filter's autocovariance, whatever Δ. C is
//! scaled so that C P Cᵀ = 1: the requested σ is the variance exactly, and the approximation's
//! error is in the spectrum's shape only (§14.6 states it).
//!
//! Only `+ − × ÷` and the pure-Rust `libm` are used (our own Taylor series, Gaussian elimination
//! and Cholesky factor, no library linear algebra), so the coefficients are the same bits on every
//! platform, like the rest of the turbulence.

// Small dense matrices written as their formulas (P[i][j], Σ_k A[i][k] …): indices read better
// than iterator chains here.
#![allow(clippy::needless_range_loop)]

/// The largest filter order.
pub const MAX_ORDER: usize = 3;

type Matrix = [[f64; MAX_ORDER]; MAX_ORDER];

/// A rational spectrum shape N(p)/D(p), p = (L/V) s, coefficients in ascending powers, D(0) = 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RationalShape {
    /// N's coefficients n_0, n_1, … (degree below D's).
    pub numerator: &'static [f64],
    /// D's coefficients 1, d_1, …, d_n (n = the order, at most [`MAX_ORDER`]).
    pub denominator: &'static [f64],
}

/// MIL-HDBK-1797's approximation of the von Kármán longitudinal filter, p = (L_u/V) s:
/// (1 + 0.25 p) / (1 + 1.357 p + 0.1987 p²).
pub const VON_KARMAN_U: RationalShape = RationalShape {
    numerator: &[1.0, 0.25],
    denominator: &[1.0, 1.357, 0.1987],
};

/// MIL-HDBK-1797's approximation of the von Kármán vertical filter, p = (L_w/V) s:
/// (1 + 2.7478 p + 0.3398 p²) / (1 + 2.9958 p + 1.9754 p² + 0.1539 p³).
pub const VON_KARMAN_W: RationalShape = RationalShape {
    numerator: &[1.0, 2.7478, 0.3398],
    denominator: &[1.0, 2.9958, 1.9754, 0.1539],
};

impl RationalShape {
    /// The filter's order n.
    pub fn order(&self) -> usize {
        self.denominator.len() - 1
    }

    /// |N(i x)/D(i x)|² at the dimensionless angular frequency x = ω L/V (not normalised).
    pub fn gain_squared(&self, x: f64) -> f64 {
        let eval = |c: &[f64]| {
            // Σ c_k (i x)^k as (re, im)
            let (mut re, mut im, mut power) = (0.0, 0.0, 1.0);
            for (k, &ck) in c.iter().enumerate() {
                match k % 4 {
                    0 => re += ck * power,
                    1 => im += ck * power,
                    2 => re -= ck * power,
                    _ => im -= ck * power,
                }
                power *= x;
            }
            re * re + im * im
        };
        eval(self.numerator) / eval(self.denominator)
    }
}

/// The exact discrete form of one [`RationalShape`] at one τ = L/V and sample period Δ.
#[derive(Debug, Clone, PartialEq)]
pub struct DiscreteRational {
    /// The order n (the first n rows and columns are used).
    pub order: usize,
    /// Φ = e^{AΔ/τ}.
    pub phi: Matrix,
    /// G, lower triangular, G Gᵀ = P − Φ P Φᵀ.
    pub g: Matrix,
    /// Cholesky factor of P (draws the first state).
    pub p_chol: Matrix,
    /// C, scaled to C P Cᵀ = 1.
    pub c: [f64; MAX_ORDER],
    /// P itself (for the tests: the unit variance).
    pub p: Matrix,
}

impl DiscreteRational {
    /// The discrete filter of `shape` with τ = `tau` (s) on the grid `dt` (s).
    pub fn new(shape: &RationalShape, tau: f64, dt: f64) -> Self {
        let n = shape.order();
        assert!((1..=MAX_ORDER).contains(&n) && shape.numerator.len() <= n);
        let lead = shape.denominator[n];
        // Controllable canonical form of D(p)/d_n monic: x_k' = x_{k+1}, x_n' = −Σ d_k/d_n x_{k+1} + ξ.
        let mut a = [[0.0; MAX_ORDER]; MAX_ORDER];
        for (i, row) in a.iter_mut().enumerate().take(n - 1) {
            row[i + 1] = 1.0;
        }
        for k in 0..n {
            a[n - 1][k] = -shape.denominator[k] / lead;
        }
        let mut c = [0.0; MAX_ORDER];
        for (k, &nk) in shape.numerator.iter().enumerate() {
            c[k] = nk / lead;
        }
        let p = lyapunov(&a, n);
        let mut scaled = [[0.0; MAX_ORDER]; MAX_ORDER];
        for i in 0..n {
            for j in 0..n {
                scaled[i][j] = a[i][j] * (dt / tau);
            }
        }
        let phi = expm(&scaled, n);
        let php = mul(&mul(&phi, &p, n), &transpose(&phi), n);
        let mut q = [[0.0; MAX_ORDER]; MAX_ORDER];
        for i in 0..n {
            for j in 0..n {
                q[i][j] = p[i][j] - php[i][j];
            }
        }
        let variance = quadratic(&c, &p, n);
        let scale = 1.0 / libm::sqrt(variance);
        c.iter_mut().for_each(|v| *v *= scale);
        DiscreteRational {
            order: n,
            phi,
            g: cholesky(&q, n),
            p_chol: cholesky(&p, n),
            c,
            p,
        }
    }

    /// The output variance C P Cᵀ (1 by construction).
    pub fn output_variance(&self) -> f64 {
        quadratic(&self.c, &self.p, self.order)
    }
}

fn quadratic(c: &[f64; MAX_ORDER], p: &Matrix, n: usize) -> f64 {
    let mut s = 0.0;
    for i in 0..n {
        for j in 0..n {
            s += c[i] * p[i][j] * c[j];
        }
    }
    s
}

fn mul(x: &Matrix, y: &Matrix, n: usize) -> Matrix {
    let mut out = [[0.0; MAX_ORDER]; MAX_ORDER];
    for i in 0..n {
        for j in 0..n {
            let mut s = 0.0;
            for k in 0..n {
                s += x[i][k] * y[k][j];
            }
            out[i][j] = s;
        }
    }
    out
}

fn transpose(x: &Matrix) -> Matrix {
    let mut out = [[0.0; MAX_ORDER]; MAX_ORDER];
    for (i, row) in x.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            out[j][i] = *v;
        }
    }
    out
}

/// e^M by scaling (to a norm ≤ 1/2) and squaring of an 18-term Taylor series: far below 1e-16
/// truncation error at that norm.
fn expm(m: &Matrix, n: usize) -> Matrix {
    let norm = m
        .iter()
        .take(n)
        .map(|row| row.iter().take(n).map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let mut squarings = 0;
    let mut factor = 1.0;
    while norm * factor > 0.5 {
        factor *= 0.5;
        squarings += 1;
    }
    let mut small = *m;
    small.iter_mut().flatten().for_each(|v| *v *= factor);
    let mut identity = [[0.0; MAX_ORDER]; MAX_ORDER];
    for (i, row) in identity.iter_mut().enumerate().take(n) {
        row[i] = 1.0;
    }
    let (mut sum, mut term) = (identity, identity);
    for k in 1..=18 {
        term = mul(&term, &small, n);
        term.iter_mut().flatten().for_each(|v| *v /= k as f64);
        for i in 0..n {
            for j in 0..n {
                sum[i][j] += term[i][j];
            }
        }
    }
    for _ in 0..squarings {
        sum = mul(&sum, &sum, n);
    }
    sum
}

/// The stationary covariance P of x' = A x + B ξ, B = e_n: A P + P Aᵀ + B Bᵀ = 0, solved as the
/// n² × n² linear system by Gaussian elimination with partial pivoting, then symmetrised.
fn lyapunov(a: &Matrix, n: usize) -> Matrix {
    const N2: usize = MAX_ORDER * MAX_ORDER;
    let m = n * n;
    let mut system = [[0.0; N2 + 1]; N2];
    // unknown P[i][j] at index i n + j; equation (i, j): Σ_k A[i][k] P[k][j] + P[i][k] A[j][k]
    for i in 0..n {
        for j in 0..n {
            let row = &mut system[i * n + j];
            for k in 0..n {
                row[k * n + j] += a[i][k];
                row[i * n + k] += a[j][k];
            }
            row[m] = if i == n - 1 && j == n - 1 { -1.0 } else { 0.0 };
        }
    }
    for col in 0..m {
        let pivot = (col..m)
            .max_by(|&x, &y| system[x][col].abs().total_cmp(&system[y][col].abs()))
            .unwrap_or(col);
        system.swap(col, pivot);
        for r in col + 1..m {
            let f = system[r][col] / system[col][col];
            for k in col..=m {
                system[r][k] -= f * system[col][k];
            }
        }
    }
    let mut x = [0.0; N2];
    for r in (0..m).rev() {
        let mut s = system[r][m];
        for k in r + 1..m {
            s -= system[r][k] * x[k];
        }
        x[r] = s / system[r][r];
    }
    let mut p = [[0.0; MAX_ORDER]; MAX_ORDER];
    for i in 0..n {
        for j in 0..n {
            p[i][j] = 0.5 * (x[i * n + j] + x[j * n + i]);
        }
    }
    p
}

/// Lower-triangular L with L Lᵀ = M; a pivot that rounding made negative counts as zero (the
/// noise covariance of a short Δ is nearly singular: B Bᵀ Δ has rank one).
fn cholesky(m: &Matrix, n: usize) -> Matrix {
    let mut l = [[0.0; MAX_ORDER]; MAX_ORDER];
    for j in 0..n {
        let mut d = m[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        let ljj = libm::sqrt(d.max(0.0));
        l[j][j] = ljj;
        for i in j + 1..n {
            let mut s = m[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            l[i][j] = if ljj > 0.0 { s / ljj } else { 0.0 };
        }
    }
    l
}

/// The exact von Kármán one-sided spectra (MIL-HDBK-1797) of unit variance, as functions of the
/// dimensionless x = ω L/V, per unit x: Φ_u = (2/π) / (1 + (a x)²)^{5/6} and
/// Φ_w = (1/π) (1 + (8/3)(a x)²) / (1 + (a x)²)^{11/6}, a = 1.339.
pub fn von_karman_exact(vertical: bool, x: f64) -> f64 {
    let ax2 = (1.339 * x) * (1.339 * x);
    if vertical {
        (1.0 + 8.0 / 3.0 * ax2) / libm::pow(1.0 + ax2, 11.0 / 6.0) / core::f64::consts::PI
    } else {
        2.0 / core::f64::consts::PI / libm::pow(1.0 + ax2, 5.0 / 6.0)
    }
}

/// The approximation's unit-variance one-sided spectrum per unit x = ω L/V: |H(ix)|² / (π C P Cᵀ),
/// since unit-intensity white noise through H has the variance C P Cᵀ = (1/π) ∫₀^∞ |H(ix)|² dx.
pub fn approximation_spectrum(shape: &RationalShape, x: f64) -> f64 {
    let unscaled = DiscreteRational::new(shape, 1.0, 1.0);
    let n = shape.order();
    let lead = shape.denominator[n];
    let mut c = [0.0; MAX_ORDER];
    for (k, &nk) in shape.numerator.iter().enumerate() {
        c[k] = nk / lead;
    }
    let variance = quadratic(&c, &unscaled.p, n);
    shape.gain_squared(x) / (core::f64::consts::PI * variance)
}

/// x = L n: a state drawn with the covariance L Lᵀ from the noise streams `first` … of channel `j`.
pub(super) fn rational_draw(
    f: &DiscreteRational,
    l: &[[f64; 3]; 3],
    n: &[Vec<f64>],
    first: usize,
    j: usize,
    x: &mut [f64],
) {
    for (i, xi) in x.iter_mut().enumerate().take(f.order) {
        *xi = (0..=i).map(|k| l[i][k] * n[first + k][j]).sum();
    }
}

/// x ← Φ x + G n, with the noise streams `first` … of channel `j`.
pub(super) fn rational_step(
    f: &DiscreteRational,
    n: &[Vec<f64>],
    first: usize,
    j: usize,
    x: &mut [f64],
) {
    let old = [
        x[0],
        x.get(1).copied().unwrap_or(0.0),
        x.get(2).copied().unwrap_or(0.0),
    ];
    for (i, xi) in x.iter_mut().enumerate().take(f.order) {
        let mut s = 0.0;
        for (k, o) in old.iter().enumerate().take(f.order) {
            s += f.phi[i][k] * o;
        }
        for k in 0..=i {
            s += f.g[i][k] * n[first + k][j];
        }
        *xi = s;
    }
}
