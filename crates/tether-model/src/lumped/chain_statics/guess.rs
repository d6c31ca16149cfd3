//! The starting shapes of the static solver (docs/model.md §6.3): the drag-free elastic chain and
//! the continuous cable of docs/model.md §3 integrated down from the UAV.

use crate::lumped::forces::CableConstants;
use crate::numerics::math;
use crate::params::Parameters;

/// The drag-free elastic chain guess for a net UAV load `uav_force` (nodes 1..=N): segment j
/// carries the UAV's horizontal force H and the vertical force V − ρg(l − s_j) at its midpoint s_j
/// (the catenary's tension), points along that force and is stretched by it; with the ground on,
/// segments whose vertical force would point down lie flat on the ground at the penalty depth.
pub(crate) fn catenary_guess(c: &CableConstants, uav_force: [f64; 2]) -> Vec<[f64; 2]> {
    let n = c.segments;
    let w = c.weight_per_length;
    let l = c.segment_length * n as f64;
    let sign = if uav_force[0] < 0.0 { -1.0 } else { 1.0 };
    let h = uav_force[0].abs().max(1e-3 * w * l).max(1e-9);
    let penetration = c
        .ground
        .map_or(0.0, |(k, _)| if k > 0.0 { w / k } else { 0.0 });
    let mut r = [0.0f64, 0.0f64];
    let mut out = Vec::with_capacity(n);
    for j in 0..n {
        let s_mid = (j as f64 + 0.5) * c.segment_length;
        let vertical = uav_force[1] - w * (l - s_mid);
        let on_ground = c.ground.is_some() && vertical < 0.0;
        let (dir, tension) = if on_ground {
            ([sign, 0.0], h)
        } else {
            let t = math::hypot(h, vertical);
            ([sign * h / t, vertical / t], t)
        };
        let len = c.segment_length * (1.0 + tension / c.axial_stiffness);
        r = [r[0] + len * dir[0], r[1] + len * dir[1]];
        out.push(if on_ground { [r[0], -penetration] } else { r });
    }
    out
}

/// The continuous static cable (docs/model.md §3) as a start: the ODEs dP/ds = ρg sin θ,
/// dθ/ds = [ρg cos θ + ½ρ_f C_dn d V|V| sin θ |sin θ|]/P, (x, y)' = (1 + P/EA)(cos θ, sin θ) are
/// integrated by RK4 from the UAV's force balance at s = l down to the anchor, or, with the ground
/// on, down to the touch-down point where sin θ reaches 0 (the rest of the cable is laid flat); then
/// the anchor is moved to the origin. Returns nodes 1..=N, or `None` if the tension vanishes.
pub(crate) fn continuous_guess(
    c: &CableConstants,
    p: &Parameters,
    wind: f64,
    uav_force: [f64; 2],
) -> Option<Vec<[f64; 2]>> {
    let n = c.segments;
    let substeps = 16;
    let h = -c.segment_length / substeps as f64;
    let w = c.weight_per_length;
    let q = 0.5
        * p.air_density
        * p.cable_normal_drag_coefficient
        * p.cable_diameter
        * wind
        * wind.abs();
    let ea = c.axial_stiffness;
    let rhs = |y: [f64; 4]| -> [f64; 4] {
        let (sn, cs) = math::sin_cos(y[1]);
        let stretch = 1.0 + y[0].max(0.0) / ea;
        [
            w * sn,
            (w * cs + q * sn * sn.abs()) / y[0],
            stretch * cs,
            stretch * sn,
        ]
    };
    let mut state = [
        math::hypot(uav_force[0], uav_force[1]),
        math::atan2(uav_force[1], uav_force[0]),
        0.0,
        0.0,
    ];
    let mut nodes = vec![[0.0f64; 2]; n + 1];
    nodes[n] = [0.0, 0.0];
    let mut touchdown: Option<(usize, [f64; 4])> = None;
    'segments: for i in (0..n).rev() {
        for _ in 0..substeps {
            let k1 = rhs(state);
            let add = |a: [f64; 4], k: [f64; 4], f: f64| std::array::from_fn(|j| a[j] + f * k[j]);
            let k2 = rhs(add(state, k1, 0.5 * h));
            let k3 = rhs(add(state, k2, 0.5 * h));
            let k4 = rhs(add(state, k3, h));
            let next: [f64; 4] = std::array::from_fn(|j| {
                state[j] + h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
            });
            if !next.iter().all(|v| v.is_finite()) || next[0] <= 1e-9 * state[0].abs().max(1.0) {
                return None;
            }
            // touch-down: the tangent turns horizontal (sin θ = 0, for either wind direction)
            if c.ground.is_some() && math::sin(next[1]) <= 0.0 && touchdown.is_none() {
                touchdown = Some((i, state));
                break 'segments;
            }
            state = next;
        }
        nodes[i] = [state[2], state[3]];
    }
    if let Some((i, at)) = touchdown {
        // nodes 0..=i lie flat at the touch-down height, spaced by the horizontal tension's stretch
        // the grounded part continues the tangent at touch-down (its horizontal direction)
        let horizontal = (at[0] * math::cos(at[1])).abs();
        let spacing = c.segment_length * (1.0 + horizontal / ea);
        let sign = if math::cos(at[1]) < 0.0 { -1.0 } else { 1.0 };
        // the last integrated point lies between nodes i and i+1: place node i one fraction back
        let s_here = nodes_fraction(&nodes, i, at);
        for k in (0..=i).rev() {
            let back = s_here + (i - k) as f64 * spacing;
            nodes[k] = [at[2] - sign * back, at[3]];
        }
    }
    let origin = nodes[0];
    let depth = c
        .ground
        .map_or(0.0, |(k, _)| if k > 0.0 { w / k } else { 0.0 });
    let out: Vec<[f64; 2]> = nodes[1..]
        .iter()
        .map(|r| {
            let y = r[1] - origin[1];
            [
                r[0] - origin[0],
                if c.ground.is_some() && y <= 1e-12 {
                    -depth
                } else {
                    y
                },
            ]
        })
        .collect();
    Some(out)
}

/// Distance (along the ground) from the touch-down point back to node `i`: the integration
/// stopped inside segment i..i+1, so it is the part of that segment not yet integrated.
fn nodes_fraction(nodes: &[[f64; 2]], i: usize, at: [f64; 4]) -> f64 {
    let upper = nodes[i + 1];
    let done = math::hypot(upper[0] - at[2], upper[1] - at[3]);
    let segment = if i + 2 < nodes.len() {
        math::hypot(nodes[i + 2][0] - upper[0], nodes[i + 2][1] - upper[1])
    } else {
        done
    };
    (segment - done).max(0.0)
}
