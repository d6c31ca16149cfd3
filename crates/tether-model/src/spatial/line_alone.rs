//! The 3-D cable alone under RK4 (docs/model.md §17.6): the free nodes of the rigid body's cable
//! with the attachment point held at its static place, the kernel of [`super::cable`] and the
//! wind as the whole system computes it, four evaluations per step. What MoorDyn's internal line
//! step computes (its line between a fixed anchor and a coupled point held still, the wind given
//! at the nodes), so the per-step times compare like for like; the whole system (body, rotors,
//! quaternion) is [`SpatialSystem`] itself.

use super::SpatialSystem;
use crate::numerics::rk4_combinations::{combine, stage_state};
use crate::params::{OperatingPoint, Parameters, UavDynamics};
use crate::signals::Inputs;
use crate::system::{ModelError, TetherSystem};

/// The rigid body's 3-D cable alone: state = the free nodes' positions, then their velocities
/// (world triples, node 1..N−1), node N held at the static attachment point, at rest.
#[derive(Debug, Clone)]
pub struct LineAlone {
    system: SpatialSystem,
    inputs: Inputs,
    /// Node N, the attachment point of the static state (world, m).
    top: [f64; 3],
    x: Vec<f64>,
    k: [Vec<f64>; 4],
    stage: Vec<f64>,
}

impl LineAlone {
    /// The cable of the rigid body (`params` with `uav_dynamics` = rigid_body, whatever it was)
    /// in its static state at `op`, in the constant inputs of `op`.
    pub fn new(params: &Parameters, op: &OperatingPoint) -> Result<Self, ModelError> {
        let p = Parameters {
            uav_dynamics: UavDynamics::RigidBody,
            ..params.clone()
        };
        let system = SpatialSystem::new(&p, op)?;
        let lay = system.layout;
        let free = 3 * lay.free_nodes();
        let mut full = vec![0.0; system.state_len()];
        system.initial_state(&mut full);
        let mut x = vec![0.0; 2 * free];
        x[..free].copy_from_slice(&full[..free]);
        x[free..].copy_from_slice(&full[lay.node_velocity(1)..lay.node_velocity(1) + free]);
        let top = system.inner.static_positions[lay.segments];
        let n = x.len();
        Ok(LineAlone {
            system,
            inputs: Inputs {
                wind_speed: op.wind_speed,
                rotor_speeds: op.rotor_speeds,
                wind_direction: op.wind_direction,
                ..Default::default()
            },
            top,
            x,
            k: std::array::from_fn(|_| vec![0.0; n]),
            stage: vec![0.0; n],
        })
    }

    /// The state: free node positions, then velocities.
    pub fn state(&self) -> &[f64] {
        &self.x
    }

    /// dx/dt at time t: the cable scratch loaded, node N at the static attachment point and at
    /// rest, the wind at the nodes (the gust at t), the kernel, the accelerations.
    fn derivative(&mut self, t: f64, x: &[f64], dx: &mut [f64]) {
        let sys = &mut self.system;
        let n = sys.layout.segments;
        let free = x.len() / 2;
        sys.inner.cable.load_free_nodes(&x[..free], &x[free..]);
        sys.inner.cable.set_node(n, self.top, [0.0; 3]);
        sys.set_winds(t, &self.inputs, self.top[1], true, false);
        let inner = &mut *sys.inner;
        inner.cable.evaluate(&inner.constants, &sys.params);
        dx[..free].copy_from_slice(&x[free..]);
        let inverse_mass = 1.0 / inner.constants.node_mass;
        inner
            .cable
            .free_accelerations(inverse_mass, &mut dx[free..]);
    }

    /// One classical RK4 step of `h` from time `t` (as [`crate::integrators`]' RK4).
    pub fn step(&mut self, t: f64, h: f64) {
        let mut k = std::mem::take(&mut self.k);
        let mut stage = std::mem::take(&mut self.stage);
        let x = std::mem::take(&mut self.x);
        let [k1, k2, k3, k4] = &mut k;
        self.derivative(t, &x, k1);
        stage_state(&mut stage, &x, 0.5 * h, k1);
        self.derivative(t + 0.5 * h, &stage, k2);
        stage_state(&mut stage, &x, 0.5 * h, k2);
        self.derivative(t + 0.5 * h, &stage, k3);
        stage_state(&mut stage, &x, h, k3);
        self.derivative(t + h, &stage, k4);
        let mut x = x;
        combine(&mut x, h / 6.0, [k1, k2, k3, k4]);
        (self.x, self.k, self.stage) = (x, k, stage);
    }
}

#[cfg(test)]
mod tests {
    use super::LineAlone;
    use crate::params::{Parameters, Preset};

    /// C206 (the line alone): held at the static attachment point in the mean wind, the static
    /// cable stays at rest (its forces balance: the nodes move less than 1 mm in 10 s), and under
    /// the gust it moves (more than 1 cm), so the step computes the cable's dynamics.
    #[test]
    fn c206_the_line_alone_rests_in_its_static_state_and_moves_in_the_gust() {
        let (p, op) = Preset::Suspended.build();
        let p = Parameters {
            lumped_segments: 20,
            gust_amplitude: 0.0,
            ..p
        };
        let mut line = LineAlone::new(&p, &op).unwrap();
        let start = line.state().to_vec();
        let h = p.solver_step;
        for k in 0..(10.0 / h) as usize {
            line.step(k as f64 * h, h);
        }
        let free = start.len() / 2;
        let drift = (0..free).fold(0.0f64, |m, i| m.max((line.state()[i] - start[i]).abs()));
        assert!(drift < 1e-3, "the static cable drifts {drift} m");
        let gusty = Parameters {
            lumped_segments: 20,
            ..Preset::Suspended.build().0
        };
        let mut line = LineAlone::new(&gusty, &op).unwrap();
        for k in 0..(10.0 / h) as usize {
            line.step(k as f64 * h, h);
        }
        let moved = (0..free).fold(0.0f64, |m, i| m.max((line.state()[i] - start[i]).abs()));
        assert!(moved > 1e-2, "the gust moves the cable {moved} m");
        assert!(line.state().iter().all(|v| v.is_finite()));
    }
}
