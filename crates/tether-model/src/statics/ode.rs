//! An adaptive Dormand–Prince 5(4) integrator for the four static cable equations.
//!
//! The static problem is tiny (four states), so a fifth-order method at a tight relative tolerance
//! (1e-12 by default) costs a few thousand right-hand sides and reaches the accuracy the checks ask
//! for (forward/backward closure < 1e-7, catenary identities to 1e-8 relative).

/// The state of the static cable ODE: [P, θ0, x, y].
pub type Y = [f64; 4];

use crate::numerics::dormand_prince::{A, C, E};
use crate::numerics::math;

/// Why an integration stopped early.
#[derive(Debug, Clone, PartialEq)]
pub enum OdeError {
    /// The right-hand side refused the state (e.g. the tension vanished), at arc length `s`.
    Rhs {
        /// Arc length (m).
        s: f64,
        /// The reason the right-hand side gave.
        reason: String,
    },
    /// The step size fell below the floor, at arc length `s`.
    StepTooSmall {
        /// Arc length (m).
        s: f64,
    },
}

/// Tolerances: the error of component i is measured against rtol · (scale_i + |y_i|).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Relative tolerance.
    pub rtol: f64,
    /// Typical magnitude of each component (so components that pass through 0 are still controlled).
    pub scale: Y,
}

fn axpy(y: &Y, h: f64, ks: &[Y], a: &[f64]) -> Y {
    let mut out = *y;
    for (k, &ai) in ks.iter().zip(a) {
        if ai != 0.0 {
            for i in 0..4 {
                out[i] += h * ai * k[i];
            }
        }
    }
    out
}

/// One attempted step: returns (y_new, f(y_new), error norm).
fn try_step<F>(
    f: &mut F,
    s: f64,
    y: &Y,
    k1: &Y,
    h: f64,
    tol: &Tolerance,
) -> Result<(Y, Y, f64), OdeError>
where
    F: FnMut(f64, &Y) -> Result<Y, String>,
{
    let mut ks: [Y; 7] = [[0.0; 4]; 7];
    ks[0] = *k1;
    for stage in 0..5 {
        let row = &A[stage + 1][..stage + 1];
        let ys = axpy(y, h, &ks[..row.len()], row);
        let si = s + C[stage + 1] * h;
        ks[stage + 1] = f(si, &ys).map_err(|reason| OdeError::Rhs { s: si, reason })?;
    }
    // The fifth-order weights b are A's last row (FSAL).
    let y_new = axpy(y, h, &ks[..6], &A[6]);
    ks[6] = f(s + h, &y_new).map_err(|reason| OdeError::Rhs { s: s + h, reason })?;
    let mut acc = 0.0;
    for i in 0..4 {
        let mut e = 0.0;
        for (k, &ej) in ks.iter().zip(&E) {
            e += ej * k[i];
        }
        e *= h;
        let sc = tol.rtol * (tol.scale[i] + y[i].abs().max(y_new[i].abs()));
        acc += (e / sc) * (e / sc);
    }
    Ok((y_new, ks[6], (acc / 4.0).sqrt()))
}

/// Integrates y' = f(s, y) from `s0` to `s1` (either direction), calling `on_step(s, y)` after every
/// accepted step (including the last one, at exactly `s1`). `h0` is the first step's magnitude
/// (0 picks one from the interval).
pub fn integrate<F, G>(
    mut f: F,
    s0: f64,
    y0: Y,
    s1: f64,
    tol: &Tolerance,
    h0: f64,
    mut on_step: G,
) -> Result<Y, OdeError>
where
    F: FnMut(f64, &Y) -> Result<Y, String>,
    G: FnMut(f64, &Y),
{
    let span = s1 - s0;
    if span == 0.0 {
        return Ok(y0);
    }
    let dir = span.signum();
    let len = span.abs();
    let mut h = if h0 > 0.0 { h0.min(len) } else { len * 1e-3 };
    let h_min = len * 1e-14;
    let mut s = s0;
    let mut y = y0;
    let mut k1 = f(s, &y).map_err(|reason| OdeError::Rhs { s, reason })?;
    loop {
        let remaining = (s1 - s) * dir;
        if remaining <= 0.0 {
            return Ok(y);
        }
        let last = h >= remaining * (1.0 - 1e-12);
        let step = if last { remaining } else { h };
        let (y_new, k_new, err) = try_step(&mut f, s, &y, &k1, dir * step, tol)?;
        if err <= 1.0 {
            s = if last { s1 } else { s + dir * step };
            y = y_new;
            k1 = k_new;
            on_step(s, &y);
            if last {
                return Ok(y);
            }
            let factor = if err == 0.0 {
                5.0
            } else {
                (0.9 * math::powf(err, -0.2)).clamp(0.2, 5.0)
            };
            h = step * factor;
        } else {
            h = step * (0.9 * math::powf(err, -0.2)).clamp(0.1, 0.9);
            if h < h_min {
                return Err(OdeError::StepTooSmall { s });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_a_rotation_to_high_accuracy() {
        // y = (cos s, sin s, ...): a circle, in both directions.
        let f = |_s: f64, y: &Y| Ok([-y[1], y[0], 1.0, 0.0]);
        let tol = Tolerance {
            rtol: 1e-12,
            scale: [1.0; 4],
        };
        let y = integrate(f, 0.0, [1.0, 0.0, 0.0, 0.0], 10.0, &tol, 0.0, |_, _| {}).unwrap();
        assert!((y[0] - math::cos(10f64)).abs() < 1e-10, "{}", y[0]);
        assert!((y[1] - math::sin(10f64)).abs() < 1e-10);
        assert!((y[2] - 10.0).abs() < 1e-12);
        let back = integrate(f, 10.0, y, 0.0, &tol, 0.0, |_, _| {}).unwrap();
        assert!((back[0] - 1.0).abs() < 1e-10 && back[1].abs() < 1e-10);
    }

    #[test]
    fn reports_a_refusing_right_hand_side() {
        let f = |s: f64, _y: &Y| {
            if s > 0.5 {
                Err("stop".to_string())
            } else {
                Ok([1.0; 4])
            }
        };
        let tol = Tolerance {
            rtol: 1e-10,
            scale: [1.0; 4],
        };
        let e = integrate(f, 0.0, [0.0; 4], 1.0, &tol, 0.0, |_, _| {}).unwrap_err();
        assert!(matches!(e, OdeError::Rhs { .. }));
    }
}
