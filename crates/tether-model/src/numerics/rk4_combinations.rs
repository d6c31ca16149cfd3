//! The vector updates of classical RK4 (the stage states and the final combination), written once
//! for the integrators' RK4 and the 3-D cable alone (`spatial::LineAlone`), and compiled a second
//! time for AVX2 and chosen at run time (`multiversion`'s dispatch, as the force kernels): at N = 20
//! the portable build's two doubles per instruction made them a fifth of the cable alone's step.
//! Each element is computed by the same operations in the same order in both builds (no fused
//! multiply-add), so the results agree to the bit.

use multiversion::multiversion;

/// `stage` = `x` + `a`·`k`, element by element.
#[multiversion(targets("x86_64+avx2"))]
pub(crate) fn stage_state(stage: &mut [f64], x: &[f64], a: f64, k: &[f64]) {
    for ((s, xi), ki) in stage.iter_mut().zip(x).zip(k) {
        *s = xi + a * ki;
    }
}

/// `x` += `sixth`·(k1 + 2 k2 + 2 k3 + k4), element by element (`sixth` = h/6).
#[multiversion(targets("x86_64+avx2"))]
pub(crate) fn combine(x: &mut [f64], sixth: f64, k: [&[f64]; 4]) {
    let [k1, k2, k3, k4] = k;
    for ((((xi, a), b), c), d) in x.iter_mut().zip(k1).zip(k2).zip(k3).zip(k4) {
        *xi += sixth * (a + 2.0 * b + 2.0 * c + d);
    }
}

#[cfg(test)]
mod tests {
    use super::{combine, stage_state};

    /// The dispatched build gives the scalar formula's bits, element by element.
    #[test]
    fn the_combinations_are_the_scalar_formulas() {
        let x: Vec<f64> = (0..37)
            .map(|i| crate::numerics::math::sin(i as f64 * 0.37) * 1e3)
            .collect();
        let k: Vec<Vec<f64>> = (0..4)
            .map(|j| {
                (0..37)
                    .map(|i| crate::numerics::math::cos((i * 7 + j) as f64 * 0.11))
                    .collect()
            })
            .collect();
        let mut stage = vec![0.0; 37];
        stage_state(&mut stage, &x, 0.00125, &k[0]);
        let mut y = x.clone();
        combine(&mut y, 0.0025 / 6.0, [&k[0], &k[1], &k[2], &k[3]]);
        for i in 0..37 {
            assert_eq!(stage[i].to_bits(), (x[i] + 0.00125 * k[0][i]).to_bits());
            let expected =
                x[i] + 0.0025 / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
            assert_eq!(y[i].to_bits(), expected.to_bits(), "element {i}");
        }
    }
}
