//! The lumped model's outputs (docs/model.md §8): the force-method top tension, the anchor force,
//! the UAV displacement in the static basis, the cable on the ground and its slack.

use super::LumpedSystem;
use crate::loads::cable_drag_per_length;
use crate::numerics::math;
use crate::signals::Inputs;
use crate::system::Outputs;

impl LumpedSystem {
    /// Length of cable resting on the ground ([`ground_length`]).
    fn ground_length(&self) -> f64 {
        if !self.params.ground_contact {
            return 0.0;
        }
        ground_length(
            self.cable.scratch.heights(),
            self.cable.constants.segment_length,
        )
    }

    pub(super) fn evaluate_outputs(
        &mut self,
        t: f64,
        x: &[f64],
        u: &Inputs,
        with_gust: bool,
    ) -> Outputs {
        self.load_wind(t, x, u, with_gust);
        let uav = self.evaluate(x, u);
        let n = self.cable.constants.segments;
        let scratch = &self.cable.scratch;
        let uav_position = scratch.position(n);
        let st = self.cable.static_positions[n];
        let e1 = self.cable.static_tangents[n];
        let d = [uav_position[0] - st[0], uav_position[1] - st[1]];
        let lowest = scratch
            .heights()
            .iter()
            .fold(f64::INFINITY, |m, &y| m.min(y));
        let min_force = scratch
            .axial_forces()
            .iter()
            .fold(f64::INFINITY, |m, &f| m.min(f));
        // Force method (docs/model.md §8.1): the UAV (mass m) rides on the top node (mass
        // m + ρL0/2), so the cable force it feels is m·a_N − F_uav.
        let m = self.params.uav_mass;
        let a_top = [
            scratch.node_force(n)[0] / self.cable.constants.top_mass,
            scratch.node_force(n)[1] / self.cable.constants.top_mass,
        ];
        let uav_velocity = scratch.velocity(n);
        let l0 = self.cable.constants.segment_length;
        let slack = scratch.lengths().iter().any(|&len| len <= l0);
        let top = [m * a_top[0] - uav.force[0], m * a_top[1] - uav.force[1]];
        let bottom = self.anchor_force();
        let uav_wind = scratch.wind(n);
        let mut out = Outputs {
            top_tension: math::hypot(top[0], top[1]),
            bottom_tension: math::hypot(bottom[0], bottom[1]),
            uav_tangential_displacement: d[0] * e1[0] + d[1] * e1[1],
            uav_normal_displacement: -d[0] * e1[1] + d[1] * e1[0],
            uav_x: uav_position[0],
            uav_y: uav_position[1],
            uav_vx: uav_velocity[0],
            uav_vy: uav_velocity[1],
            lift: uav.lift,
            uav_drag: uav.drag,
            total_wind_speed: uav_wind[0],
            cable_on_ground_length: self.ground_length(),
            cable_lowest_height: lowest,
            cable_slack: slack,
            min_axial_force: min_force,
            uav_vertical_wind: uav_wind[1],
            ..Outputs::default()
        };
        crate::outputs::fill_planar_vehicle(&mut out, &self.params, u, uav_wind, a_top, top);
        out
    }

    /// Force of the cable on the anchor after [`Self::evaluate`]: the anchor segment's force plus
    /// the weight and drag of the half segment the anchor node owns (MoorDyn's anchor force); when
    /// that half segment rests on the ground (node 1 grounded) the ground carries its weight.
    fn anchor_force(&self) -> [f64; 2] {
        let scratch = &self.cable.scratch;
        let (force, direction) = (scratch.axial_forces()[0], scratch.direction(0));
        let half = 0.5 * self.cable.constants.segment_length;
        let mut f = [force * direction[0], force * direction[1]];
        let grounded = self.params.ground_contact && scratch.heights()[1] <= 0.0;
        if !grounded {
            f[1] -= self.cable.constants.weight_per_length * half;
        }
        let drag = cable_drag_per_length(&self.params, direction, scratch.wind(0));
        f[0] += drag[0] * half;
        f[1] += drag[1] * half;
        f
    }
}

/// Length of cable resting on the ground, from the heights of nodes 0..=N (node 0, the anchor,
/// counts as grounded) and the segment length `l0`: segments between grounded nodes count fully;
/// in a segment where the cable lifts off, the touch-down point is placed where the parabola
/// y ∝ (s − s_td)² through the next two lifted nodes meets the ground (the cable leaves a
/// frictionless ground tangentially). Shared with the 3-D cable (`spatial`).
pub(crate) fn ground_length(heights: &[f64], l0: f64) -> f64 {
    let n = heights.len() - 1;
    let grounded = |i: usize| i == 0 || heights[i] <= 0.0;
    let mut total = 0.0;
    for j in 0..n {
        match (grounded(j), grounded(j + 1)) {
            (true, true) => total += l0,
            (false, false) => {}
            (lo, _) => {
                // lift-off between j and j+1; the lifted side continues to `far`
                let (near, far) = if lo {
                    (j + 1, (j + 2 <= n).then_some(j + 2))
                } else {
                    (j, j.checked_sub(1))
                };
                let mut fraction = 0.5;
                if let Some(far) = far {
                    let (y1, y2) = (heights[near], heights[far]);
                    if y1 > 0.0 && y2 > y1 {
                        // sqrt(y) linear in s: s_td = s1 - L0 sqrt(y1)/(sqrt(y2) - sqrt(y1))
                        let back = l0 * y1.sqrt() / (y2.sqrt() - y1.sqrt());
                        fraction = (1.0 - back / l0).clamp(0.0, 1.0);
                    }
                }
                total += fraction * l0;
            }
        }
    }
    total
}
