//! Gauss–Legendre quadrature.

use crate::numerics::math;

/// The `n`-point Gauss–Legendre rule on [−1, 1]: (nodes ascending, weights).
///
/// Newton on P_n from Tricomi's initial guesses; exact for polynomials of degree 2n − 1.
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    assert!(n >= 1, "at least one quadrature point");
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    let nf = n as f64;
    for i in 0..n.div_ceil(2) {
        // i-th largest root
        let mut z = math::cos(std::f64::consts::PI * (i as f64 + 0.75) / (nf + 0.5));
        let mut dp = 1.0;
        for _ in 0..100 {
            // P_n(z) and P_n'(z) by the three-term recurrence
            let (mut p0, mut p1) = (1.0, z);
            for j in 2..=n {
                let jf = j as f64;
                let p2 = ((2.0 * jf - 1.0) * z * p1 - (jf - 1.0) * p0) / jf;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 1 { z } else { p1 };
            let pm = if n == 1 { 1.0 } else { p0 };
            dp = nf * (z * pn - pm) / (z * z - 1.0);
            let dz = pn / dp;
            z -= dz;
            if dz.abs() <= 1e-16 {
                break;
            }
        }
        let wi = 2.0 / ((1.0 - z * z) * dp * dp);
        x[n - 1 - i] = z;
        x[i] = -z;
        w[n - 1 - i] = wi;
        w[i] = wi;
    }
    if n % 2 == 1 {
        x[n / 2] = 0.0;
    }
    (x, w)
}

/// The `n`-point Gauss–Legendre rule on [a, b].
pub fn gauss_legendre_on(n: usize, a: f64, b: f64) -> (Vec<f64>, Vec<f64>) {
    let (x, w) = gauss_legendre(n);
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    (
        x.iter().map(|&t| m + h * t).collect(),
        w.iter().map(|&v| h * v).collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_polynomials_exactly() {
        for n in [1, 2, 3, 7, 64, 96, 128] {
            let (x, w) = gauss_legendre(n);
            assert!((w.iter().sum::<f64>() - 2.0).abs() < 1e-13, "n = {n}");
            for deg in 0..(2 * n).min(40) {
                let exact = if deg % 2 == 1 {
                    0.0
                } else {
                    2.0 / (deg as f64 + 1.0)
                };
                let q: f64 = x
                    .iter()
                    .zip(&w)
                    .map(|(&t, &v)| v * math::powi(t, deg as i32))
                    .sum();
                assert!(
                    (q - exact).abs() < 1e-13,
                    "n = {n}, degree {deg}: {q} vs {exact}"
                );
            }
            assert!(x.windows(2).all(|p| p[0] < p[1]));
        }
    }

    #[test]
    fn integrates_sines_on_an_interval() {
        let (x, w) = gauss_legendre_on(96, 0.0, 200.0);
        let q: f64 = x
            .iter()
            .zip(&w)
            .map(|(&s, &v)| v * math::sin(3.0 * s / 200.0))
            .sum();
        let exact = 200.0 / 3.0 * (1.0 - math::cos(3f64));
        assert!((q - exact).abs() < 1e-12 * exact);
    }
}
