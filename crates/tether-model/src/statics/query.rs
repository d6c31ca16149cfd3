//! Queries of a solved static state (docs/model.md §3): the state at any arc length, the lowest
//! point, the forward closure (check C2) and why a state is unphysical.

use super::ode::{integrate, Tolerance, Y};
use super::rhs::{ode_error, Rhs};
use super::StaticSolution;
use crate::numerics::math;
use crate::system::ModelError;

/// The static state at one arc length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticPoint {
    /// Arc length s in the static configuration (m), anchor at 0.
    pub s: f64,
    /// Tension P(s) (N).
    pub tension: f64,
    /// Tangent angle θ0(s) above +x (rad).
    pub angle: f64,
    /// Curvature K(s) = dθ0/ds (1/m).
    pub curvature: f64,
    /// dP/ds (N/m).
    pub tension_slope: f64,
    /// Horizontal position x0(s) relative to the anchor (m).
    pub x: f64,
    /// Height y0(s) relative to the anchor (m).
    pub y: f64,
}

/// The closure of the forward integration from the anchor (docs/model.md check C2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForwardResidual {
    /// P(l)(cos θ0(l), sin θ0(l)) reached from the anchor minus the UAV force balance (N).
    pub force: [f64; 2],
    /// The UAV position reached from the anchor minus the backward solution's (m).
    pub position: [f64; 2],
}

impl ForwardResidual {
    /// The largest absolute component.
    pub fn max_abs(&self) -> f64 {
        self.force
            .iter()
            .chain(&self.position)
            .fold(0.0_f64, |a, v| a.max(v.abs()))
    }
}

impl StaticSolution {
    pub(super) fn point(&self, s: f64, y: &Y) -> StaticPoint {
        let (dp, k) = self.rhs.slopes(y[0], y[1], y[3]);
        StaticPoint {
            s,
            tension: y[0],
            angle: y[1],
            curvature: k,
            tension_slope: dp,
            x: y[2] - self.anchor_raw[0],
            y: y[3] - self.anchor_raw[1],
        }
    }

    pub(super) fn raw_at(&self, s: f64) -> Y {
        let s = s.clamp(0.0, self.length);
        let i = match self
            .node_s
            .binary_search_by(|v| v.partial_cmp(&s).unwrap_or(std::cmp::Ordering::Less))
        {
            Ok(i) => return self.node_y[i],
            Err(i) => i,
        };
        // nearest neighbour among node_s[i-1] and node_s[i]
        let j = if i == 0 {
            0
        } else if i >= self.node_s.len() {
            self.node_s.len() - 1
        } else if (s - self.node_s[i - 1]) <= (self.node_s[i] - s) {
            i - 1
        } else {
            i
        };
        let (s0, y0) = (self.node_s[j], self.node_y[j]);
        let rhs = self.rhs;
        // The solution exists between the nodes, so this cannot fail; fall back to the node if it did.
        integrate(
            |_s, y| rhs.eval(y),
            s0,
            y0,
            s,
            &self.tol,
            (s - s0).abs(),
            |_, _| {},
        )
        .unwrap_or(y0)
    }

    /// The static state at arc length `s` (clamped to [0, l]).
    pub fn at(&self, s: f64) -> StaticPoint {
        let s = s.clamp(0.0, self.length);
        let y = self.raw_at(s);
        self.point(s, &y)
    }

    /// The static state at each of `s` (any order).
    pub fn sample(&self, s: &[f64]) -> Vec<StaticPoint> {
        s.iter().map(|&v| self.at(v)).collect()
    }

    /// The lowest point of the cable (s, y), over the ends and every interior minimum of y0(s).
    pub(super) fn find_lowest_point(&self) -> (f64, f64) {
        let n = self.node_s.len();
        let height = |y: &Y| y[3] - self.anchor_raw[1];
        let mut best = (0.0, height(&self.node_y[0]));
        let top = (self.length, height(&self.node_y[n - 1]));
        if top.1 < best.1 {
            best = top;
        }
        for i in 0..n - 1 {
            let (a, b) = (
                math::sin(self.node_y[i][1]),
                math::sin(self.node_y[i + 1][1]),
            );
            if a < 0.0 && b >= 0.0 {
                // dy/ds = sin θ0 changes from − to +: a minimum in [s_i, s_i+1]; bisect sin θ0.
                let (mut lo, mut hi) = (self.node_s[i], self.node_s[i + 1]);
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if mid <= lo || mid >= hi {
                        break;
                    }
                    if math::sin(self.raw_at(mid)[1]) < 0.0 {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                let s = 0.5 * (lo + hi);
                let h = height(&self.raw_at(s));
                if h < best.1 {
                    best = (s, h);
                }
            }
        }
        best
    }

    /// Integrates forward from the anchor with this solution's (P(0), θ0(0)) and compares the top with
    /// the UAV force balance and the UAV position (docs/model.md check C2).
    pub fn forward_residual(&self) -> Result<ForwardResidual, ModelError> {
        let y = integrate_forward_raw(
            &self.rhs,
            &self.tol,
            self.length,
            self.summary.bottom_tension,
            self.summary.bottom_angle,
        )?;
        let (c, s) = (math::cos(y[1]), math::sin(y[1]));
        Ok(ForwardResidual {
            force: [y[0] * c - self.top_force[0], y[0] * s - self.top_force[1]],
            position: [y[2] - self.summary.uav_x, y[3] - self.summary.uav_y],
        })
    }

    /// Why the state is unphysical (lowest point, UAV height), or `None` when it is physical.
    pub fn unphysical_reason(&self) -> Option<String> {
        if self.summary.physical {
            return None;
        }
        let s = &self.summary;
        Some(format!(
            "the static cable hangs below the anchor: its lowest point is at height {:.2} m \
             (s = {:.1} m) and the UAV is at height {:.2} m (anchor angle {:.2}°)",
            s.lowest_height,
            s.lowest_s,
            s.uav_y,
            s.bottom_angle.to_degrees()
        ))
    }
}

pub(super) fn integrate_forward_raw(
    rhs: &Rhs,
    tol: &Tolerance,
    length: f64,
    p0: f64,
    theta0: f64,
) -> Result<Y, ModelError> {
    integrate(
        |_s, y| rhs.eval(y),
        0.0,
        [p0, theta0, 0.0, 0.0],
        length,
        tol,
        0.0,
        |_, _| {},
    )
    .map_err(|e| ode_error(e, length))
}
