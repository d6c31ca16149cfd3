//! The lumped model's validity domain (docs/model.md §7.3, §9.9): what
//! [`TetherSystem::check_state`] and [`TetherSystem::check_every_step`] refuse.

use super::{LumpedSystem, MAX_STRAIN};
use crate::numerics::math;
use crate::system::{ModelError, TetherSystem};

impl LumpedSystem {
    /// [`TetherSystem::check_every_step`]: the UAV above the ground.
    pub(super) fn uav_above_ground(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
        let n = self.cable.constants.segments;
        if x.len() != self.state_len() {
            return Ok(()); // check_state names the wrong length
        }
        // The UAV rides on the top node, which the penalty ground would throw back up like a
        // spring: a landing is outside the model (docs/model.md §9.9), so a step that reaches the
        // ground is discarded. Checked at every fixed step: a bounce can be shorter than the
        // checks every 0.05 s.
        let uav = self.node_position(x, n);
        if self.params.ground_contact && uav[1] < 0.0 {
            let vy = x[2 * n + 2 * (n - 1) + 1];
            return Err(ModelError::OutOfDomain {
                time: t,
                reason: format!(
                    "the UAV reached the ground (y = {} m, vertical speed {} m/s): the lumped \
                     model has no landing; keep the rotor speeds high enough to hover",
                    number_text::approx(uav[1]),
                    number_text::approx(vy)
                ),
            });
        }
        Ok(())
    }

    /// [`TetherSystem::check_state`]: finite, no segment stretched beyond [`MAX_STRAIN`], no node
    /// far below the ground, and [`Self::uav_above_ground`].
    pub(super) fn inside_domain(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
        let out = |reason: String| Err(ModelError::OutOfDomain { time: t, reason });
        if x.len() != self.state_len() {
            return out(format!(
                "state has {} values, expected {}",
                x.len(),
                self.state_len()
            ));
        }
        // The check runs after every accepted adaptive step, where its early exits and a root
        // per segment were a tenth of the step's cost: one pass without exits over squared
        // lengths first (it vectorises), the search for the first offender only when it fails.
        if !x.iter().fold(true, |ok, v| ok & v.is_finite()) {
            let k = x.iter().position(|v| !v.is_finite()).unwrap_or_default();
            return out(format!("state value {k} is not finite"));
        }
        let n = self.cable.constants.segments;
        let l = self.params.cable_length;
        let l0 = self.cable.constants.segment_length;
        self.uav_above_ground(t, x)?;
        let longest = l0 * (1.0 + MAX_STRAIN);
        let longest_squared = longest * longest;
        let lowest = if self.params.ground_contact {
            -0.05 * l
        } else {
            f64::NEG_INFINITY
        };
        let positions = &x[..2 * n];
        let outside =
            |dx: f64, dy: f64, y: f64| (dx * dx + dy * dy > longest_squared) | (y < lowest);
        let mut any = outside(positions[0], positions[1], positions[1]);
        for (lower, upper) in positions
            .chunks_exact(2)
            .zip(positions[2..].chunks_exact(2))
        {
            any |= outside(upper[0] - lower[0], upper[1] - lower[1], upper[1]);
        }
        if !any {
            return Ok(());
        }
        let mut previous = [0.0, 0.0];
        for i in 1..=n {
            let r = self.node_position(x, i);
            let (dx, dy) = (r[0] - previous[0], r[1] - previous[1]);
            if dx * dx + dy * dy > longest_squared {
                let len = math::hypot(dx, dy);
                return out(format!(
                    "segment {i} is stretched by {:.1} % (more than {:.0} %)",
                    100.0 * (len / l0 - 1.0),
                    100.0 * MAX_STRAIN
                ));
            }
            if r[1] < lowest {
                return out(format!("node {i} is {:.3} m below the ground", -r[1]));
            }
            previous = r;
        }
        Ok(())
    }
}
