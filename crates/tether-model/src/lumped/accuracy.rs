//! The axial forces' share of the adaptive integrators' error test (docs/model.md §7.15, the
//! accuracy contract): what a state error does to the segment forces, which the outputs a master
//! reads (top and bottom tension, the least axial force) are made of.
//!
//! A segment's force is EA (l − L0)/L0 + c l̇/L0 (§6.2), so an error δr in its nodes' relative
//! position changes it by (EA/L0) e·δr: at the paper's N = 20, 1.7 kN/m. The state norm holds
//! a node position near 100 m to rtol·100 m, a centimetre at the default rtol = 1e-4, which is
//! 17 N of tension; a master sampling the top tension saw errors of 1–10 % of its peak.

use super::forces::{axial_force, CableConstants};
use crate::numerics::math;

/// The root mean square over the stretched segments of δT_i / (rtol·(1 N + |T_i|)), with δT_i the
/// linearised force change (EA/L0) e·(δr_i − δr_{i−1}) + (c/L0) e·(δv_i − δv_{i−1}) that the
/// state error `err` (positions then velocities, as `x`) makes in segment i of state `x`. A slack
/// segment carries nothing whatever its error and counts as zero (the force law's derivative
/// there). The anchor, node 0, has no error.
pub(crate) fn axial_force_error(c: &CableConstants, x: &[f64], err: &[f64], rtol: f64) -> f64 {
    let n = c.segments;
    let (positions, velocities) = x.split_at(2 * n);
    let (dr, dv) = err.split_at(2 * n);
    let node = |v: &[f64], i: usize| -> [f64; 2] {
        if i == 0 {
            [0.0, 0.0]
        } else {
            [v[2 * (i - 1)], v[2 * (i - 1) + 1]]
        }
    };
    let stiffness = c.axial_stiffness * c.inverse_length;
    let damping = c.axial_damping * c.inverse_length;
    let mut sum = 0.0;
    for i in 1..=n {
        let (a, b) = (node(positions, i - 1), node(positions, i));
        let d = [b[0] - a[0], b[1] - a[1]];
        let length = math::hypot(d[0], d[1]);
        let (va, vb) = (node(velocities, i - 1), node(velocities, i));
        let rate = if length > 0.0 {
            ((vb[0] - va[0]) * d[0] + (vb[1] - va[1]) * d[1]) / length
        } else {
            0.0
        };
        let force = axial_force(c, length, rate);
        if force <= 0.0 {
            continue;
        }
        let e = [d[0] / length, d[1] / length];
        let (ra, rb) = (node(dr, i - 1), node(dr, i));
        let (ua, ub) = (node(dv, i - 1), node(dv, i));
        let stretch = (rb[0] - ra[0]) * e[0] + (rb[1] - ra[1]) * e[1];
        let stretch_rate = (ub[0] - ua[0]) * e[0] + (ub[1] - ua[1]) * e[1];
        let q = (stiffness * stretch + damping * stretch_rate) / (rtol * (1.0 + force));
        sum += q * q;
    }
    (sum / n as f64).sqrt()
}

/// Whether a segment is stretched (l > L0) in one of the states `a`, `b` and not in the other:
/// the step between them crossed the force law's kink at zero strain (§6.2, a segment snapping
/// slack or taut), where an error estimate that assumes a smooth solution does not hold (§7.15).
/// Squared lengths and one pass, as it runs after every step: a twentieth of an evaluation of f
/// at N = 20. (A taut segment whose damping cancels its stiffness also carries nothing; that
/// second kink is left to the error estimate.)
pub(crate) fn tautness_changed(c: &CableConstants, a: &[f64], b: &[f64]) -> bool {
    let n = c.segments;
    let l0_squared = c.segment_length * c.segment_length;
    let stretched = |x: &[f64], i: usize| -> bool {
        // node i − 1 to node i; node 0, the anchor, at the origin
        let (x0, y0) = if i == 1 {
            (0.0, 0.0)
        } else {
            (x[2 * (i - 2)], x[2 * (i - 2) + 1])
        };
        let (dx, dy) = (x[2 * (i - 1)] - x0, x[2 * (i - 1) + 1] - y0);
        dx * dx + dy * dy > l0_squared
    };
    (1..=n).any(|i| stretched(a, i) != stretched(b, i))
}
