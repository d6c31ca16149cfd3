//! The spatial system's validity domain: what [`TetherSystem::check_state`] and
//! [`TetherSystem::check_every_step`] refuse (the planar lumped model's, docs/model.md §9.9, and a
//! quaternion that is not of unit length, §15.1).

use super::layout::{quaternion, triple};
use super::SpatialSystem;
use crate::lumped::MAX_STRAIN;
use crate::numerics::math;
use crate::system::{ModelError, TetherSystem};
use crate::uav::rigid_body::checked_attitude;

/// The name refusals of the attitude state give: the four outputs that carry it.
pub(crate) const ATTITUDE_NAME: &str = "uav_qw, uav_qx, uav_qy, uav_qz";

impl SpatialSystem {
    /// [`TetherSystem::check_every_step`]: the UAV above the ground (no landing in the model).
    pub(super) fn uav_above_ground(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
        if x.len() != self.state_len() {
            return Ok(()); // check_state names the wrong length
        }
        let r = triple(x, self.layout.uav_position());
        if self.params.ground_contact && r[1] < 0.0 {
            let v = triple(x, self.layout.uav_velocity());
            return Err(ModelError::OutOfDomain {
                time: t,
                reason: format!(
                    "the UAV reached the ground (y = {} m, vertical speed {} m/s): the lumped \
                     model has no landing; keep the rotor speeds high enough to hover",
                    number_text::approx(r[1]),
                    number_text::approx(v[1])
                ),
            });
        }
        Ok(())
    }

    /// [`TetherSystem::check_state`]: finite, a unit quaternion (to
    /// [`crate::uav::rigid_body::UNIT_TOLERANCE`]), no segment stretched beyond [`MAX_STRAIN`], no
    /// node far below the ground, and [`Self::uav_above_ground`].
    pub(super) fn inside_domain(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
        let out = |reason: String| Err(ModelError::OutOfDomain { time: t, reason });
        if x.len() != self.state_len() {
            return out(format!(
                "state has {} values, expected {}",
                x.len(),
                self.state_len()
            ));
        }
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return out(format!("state value {k} is not finite"));
        }
        checked_attitude(&quaternion(x, self.layout.attitude()), ATTITUDE_NAME)?;
        self.uav_above_ground(t, x)?;
        let n = self.layout.segments;
        let l0 = self.inner.constants.segment_length;
        let lowest = if self.params.ground_contact {
            -0.05 * self.params.cable_length
        } else {
            f64::NEG_INFINITY
        };
        // node by node from the state (no allocation: this runs at every accepted step)
        let node = |i: usize| -> [f64; 3] {
            if i == 0 {
                [0.0; 3]
            } else if i < n {
                triple(x, self.layout.node_position(i))
            } else {
                self.top_node(x)
            }
        };
        let mut lo = node(0);
        for i in 1..=n {
            let hi = node(i);
            let len = (math::powi(hi[0] - lo[0], 2)
                + math::powi(hi[1] - lo[1], 2)
                + math::powi(hi[2] - lo[2], 2))
            .sqrt();
            if len > l0 * (1.0 + MAX_STRAIN) {
                return out(format!(
                    "segment {i} is stretched by {:.1} % (more than {:.0} %)",
                    100.0 * (len / l0 - 1.0),
                    100.0 * MAX_STRAIN
                ));
            }
            if hi[1] < lowest {
                return out(format!("node {i} is {:.3} m below the ground", -hi[1]));
            }
            lo = hi;
        }
        Ok(())
    }
}
