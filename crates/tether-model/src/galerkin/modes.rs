//! The mode shapes of docs/model.md §4: U_k(s) = sin(β_k s/l) with β tan β = ρl/m.
//!
//! Eq (25) of the paper, with its dimensions corrected (docs/model.md §4.1 and §10.7), reads
//! m p² sin(pl/a) = G (p/a) cos(pl/a), i.e. β tan β = μ = ρl/m with β = pl/a. The wave speed a
//! cancels, so both directions share the same β and the same shapes.

use crate::numerics::math;

/// The k-th root (k = 1, 2, ...) of β tan β = μ, in ((k−1)π, (k−1)π + π/2).
///
/// Solved as β sin β − μ cos β = 0 by bisection on the bracket (the function changes sign at its
/// ends for every μ > 0), to full double precision. μ must be positive and finite.
pub fn beta_root(mu: f64, k: usize) -> f64 {
    assert!(k >= 1, "mode numbers start at 1");
    assert!(mu > 0.0 && mu.is_finite(), "μ must be positive and finite");
    let base = (k - 1) as f64 * std::f64::consts::PI;
    let sign = if k % 2 == 1 { 1.0 } else { -1.0 };
    // g(β) = ±(β sin β − μ cos β): g(lo) = −μ < 0 and g(hi) = hi > 0.
    let g = |b: f64| sign * (b * math::sin(b) - mu * math::cos(b));
    let (mut lo, mut hi) = (base, base + std::f64::consts::FRAC_PI_2);
    // Newton from the bracket's better end, falling back to bisection whenever it leaves the bracket.
    let mut x = if k == 1 {
        // β1 ≈ √μ for small μ, ≈ π/2 for large μ
        (mu / (1.0 + mu / 2.0)).sqrt().min(hi * 0.999_999)
    } else {
        0.5 * (lo + hi)
    };
    for _ in 0..200 {
        let gx = g(x);
        if gx == 0.0 {
            return x;
        }
        if gx < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        if hi - lo <= 2.0 * f64::EPSILON * hi {
            break;
        }
        let dg = sign * (math::sin(x) + x * math::cos(x) + mu * math::sin(x));
        let newton = x - gx / dg;
        x = if dg != 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (x - lo).min(hi - x) <= 0.0 {
            x = 0.5 * (lo + hi);
        }
    }
    x
}

/// The first `n` roots of β tan β = μ.
pub fn beta_roots(mu: f64, n: usize) -> Vec<f64> {
    (1..=n).map(|k| beta_root(mu, k)).collect()
}

/// The mode set U_k(s) = sin(β_k s/l), k = 1..n.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    /// β_k.
    pub beta: Vec<f64>,
    /// Cable length l (m).
    pub length: f64,
}

impl Modes {
    /// The first `n` modes for mass ratio μ = ρl/m.
    pub fn new(mu: f64, n: usize, length: f64) -> Self {
        Modes {
            beta: beta_roots(mu, n),
            length,
        }
    }

    /// Number of modes per direction.
    pub fn len(&self) -> usize {
        self.beta.len()
    }

    /// Whether there are no modes.
    pub fn is_empty(&self) -> bool {
        self.beta.is_empty()
    }

    /// U_k(s).
    pub fn value(&self, k: usize, s: f64) -> f64 {
        math::sin(self.beta[k] * s / self.length)
    }

    /// U_k'(s) = (β_k/l) cos(β_k s/l).
    pub fn slope(&self, k: usize, s: f64) -> f64 {
        let b = self.beta[k] / self.length;
        b * math::cos(b * s)
    }

    /// U_k(l) = sin β_k, the UAV's share of mode k.
    pub fn tip(&self, k: usize) -> f64 {
        math::sin(self.beta[k])
    }
}
