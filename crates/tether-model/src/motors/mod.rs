//! # Lagging motors on the planar models (docs/model.md §16.8)
//!
//! With `motor_time_constant` τ > 0 the rotor speed inputs are commands and the four actual speeds
//! Ω_i are states, following the one law of [`MotorLag`] (§16.5, the rigid body's):
//! Ω̇_i = clamp((Ω_cmd,i − Ω_i)/τ, −α_max, α_max). [`WithMotors`] adds them to a planar model
//! (the point mass on the lumped or the Galerkin tether) without touching it: the planar model
//! computes everything from its inputs' rotor speeds, so the wrapper hands it the actual speeds in
//! their place, and every rotor load and output (the lift, `rotor_thrust_i`, `rotor_speed_actual_i`,
//! `aerodynamic_power`) follows the motors.
//!
//! **State layout**, in the second-order form every integrator of this crate takes (x = positions,
//! velocities, d(positions)/dt = velocities; §15.1), as the rigid body's motors (§17.2): the
//! planar model's h positions, the four rotor angles, then its h velocities and the four speeds
//! Ω_i, the angles' rates. Nothing depends on an angle; Ω̇_i depends on Ω_i and its command only,
//! and Ω_i reaches the cable only through the UAV's force, the top node's (lumped) or the tip's
//! (Galerkin) acceleration. So the lumped chain keeps its block-tridiagonal Jacobian, closed by
//! four speeds that touch the top node only ([`TetherSystem::chain_motors`], §7.14), and the
//! Galerkin model's dense Jacobian takes four more columns of each kind.
//!
//! τ = 0 builds the planar model alone (no wrapper, no extra state): its results keep their bits.

#[cfg(test)]
mod tests;

use std::cell::RefCell;

use crate::numerics::Tridiagonal;
use crate::params::Parameters;
use crate::rotor::{MotorLag, RotorLoads};
use crate::signals::Inputs;
use crate::system::{ModelError, Outputs, StaticSummary, TetherSystem};

/// The number of motors (rotors) whose speeds become states.
pub const MOTORS: usize = 4;

/// A planar model with its four motors' actual speeds as states.
#[derive(Debug, Clone)]
pub struct WithMotors<S> {
    inner: S,
    lag: MotorLag,
    /// The speeds at the static state: the initial commands (rad/s).
    initial_speeds: [f64; MOTORS],
    /// The planar model's positions (= velocities) count h.
    half: usize,
    /// The planar model's state and derivative, gathered from and scattered to the full one.
    scratch: Box<Scratch>,
}

#[derive(Debug, Clone)]
struct Scratch {
    x: Vec<f64>,
    dx: Vec<f64>,
    /// Gathered states for the methods that take `&self` (checks, the cable shape, the accuracy
    /// contract's error norm): two, for the ones that compare two states.
    shared: RefCell<[Vec<f64>; 2]>,
}

impl<S: TetherSystem> WithMotors<S> {
    /// The planar model `inner`, built at the operating point whose rotor speeds are
    /// `initial_speeds`, with its motors lagging as `p` says (τ > 0).
    pub fn new(inner: S, initial_speeds: [f64; MOTORS]) -> Self {
        let lag = MotorLag::from_params(inner.parameters());
        debug_assert!(lag.lags(), "WithMotors needs motor_time_constant > 0");
        let len = inner.state_len();
        WithMotors {
            half: len / 2,
            lag,
            initial_speeds,
            scratch: Box::new(Scratch {
                x: vec![0.0; len],
                dx: vec![0.0; len],
                shared: RefCell::new([vec![0.0; len], vec![0.0; len]]),
            }),
            inner,
        }
    }

    /// The planar model.
    pub fn inner(&self) -> &S {
        &self.inner
    }

    /// Offset of motor `i`'s angle in the state.
    pub fn angle_index(&self, i: usize) -> usize {
        self.half + i
    }

    /// Offset of motor `i`'s actual speed Ω_i in the state.
    pub fn speed_index(&self, i: usize) -> usize {
        2 * self.half + MOTORS + i
    }

    fn speeds(&self, x: &[f64]) -> [f64; MOTORS] {
        std::array::from_fn(|i| x[self.speed_index(i)])
    }

    /// The planar model's inputs: the commands replaced by the actual speeds of state `x`.
    fn actual(&self, x: &[f64], u: &Inputs) -> Inputs {
        Inputs {
            rotor_speeds: self.speeds(x),
            ..*u
        }
    }

    /// Copies the planar model's part of the full state `x` into `into` (its own layout).
    fn gather(half: usize, x: &[f64], into: &mut [f64]) {
        let full_half = half + MOTORS;
        into[..half].copy_from_slice(&x[..half]);
        into[half..].copy_from_slice(&x[full_half..full_half + half]);
    }

    /// `f` of the planar model's part of `x`.
    fn with_inner<R>(&self, x: &[f64], f: impl FnOnce(&S, &[f64]) -> R) -> R {
        let mut shared = self.scratch.shared.borrow_mut();
        Self::gather(self.half, x, &mut shared[0]);
        f(&self.inner, &shared[0])
    }

    /// `f` of the planar model's parts of `a` and `b`.
    fn with_inner_pair<R>(
        &self,
        a: &[f64],
        b: &[f64],
        f: impl FnOnce(&S, &[f64], &[f64]) -> R,
    ) -> R {
        let mut shared = self.scratch.shared.borrow_mut();
        let [sa, sb] = &mut *shared;
        Self::gather(self.half, a, sa);
        Self::gather(self.half, b, sb);
        f(&self.inner, sa, sb)
    }

    /// Loads the planar model's part of `x` into the scratch and returns its inputs.
    fn load(&mut self, x: &[f64], u: &Inputs) -> Inputs {
        Self::gather(self.half, x, &mut self.scratch.x);
        self.actual(x, u)
    }
}

impl<S: TetherSystem> TetherSystem for WithMotors<S> {
    fn state_len(&self) -> usize {
        2 * (self.half + MOTORS)
    }

    /// The planar static state with the motors at their initial commands, the angles at 0.
    fn initial_state(&self, x: &mut [f64]) {
        let mut shared = self.scratch.shared.borrow_mut();
        self.inner.initial_state(&mut shared[0]);
        let (h, full_half) = (self.half, self.half + MOTORS);
        x[..h].copy_from_slice(&shared[0][..h]);
        x[full_half..full_half + h].copy_from_slice(&shared[0][h..]);
        for i in 0..MOTORS {
            x[self.angle_index(i)] = 0.0;
            x[self.speed_index(i)] = self.initial_speeds[i];
        }
    }

    fn derivative(&mut self, t: f64, x: &[f64], u: &Inputs, dx: &mut [f64]) {
        let actual = self.load(x, u);
        let scratch = &mut *self.scratch;
        self.inner
            .derivative(t, &scratch.x, &actual, &mut scratch.dx);
        let (h, full_half) = (self.half, self.half + MOTORS);
        dx[..h].copy_from_slice(&scratch.dx[..h]);
        dx[full_half..full_half + h].copy_from_slice(&scratch.dx[h..]);
        for (i, &command) in u.rotor_speeds.iter().enumerate() {
            let speed = x[self.speed_index(i)];
            dx[self.angle_index(i)] = speed;
            dx[self.speed_index(i)] = self.lag.derivative(speed, command);
        }
    }

    fn outputs(&mut self, t: f64, x: &[f64], u: &Inputs) -> Outputs {
        let actual = self.load(x, u);
        self.inner.outputs(t, &self.scratch.x, &actual)
    }

    fn rotor_loads(&mut self, t: f64, x: &[f64], u: &Inputs) -> [RotorLoads; 4] {
        let actual = self.load(x, u);
        self.inner.rotor_loads(t, &self.scratch.x, &actual)
    }

    fn statics(&self) -> &StaticSummary {
        self.inner.statics()
    }

    fn parameters(&self) -> &Parameters {
        self.inner.parameters()
    }

    /// The motor parameters are fixed (not tunable): the law stays the one built.
    fn set_tunable(&mut self, p: &Parameters) {
        self.inner.set_tunable(p);
    }

    fn check_state(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
        if x.len() != self.state_len() {
            return Err(ModelError::BadState(format!(
                "expected {} state values, got {}",
                self.state_len(),
                x.len()
            )));
        }
        if let Some(i) = (0..MOTORS).find(|&i| !x[self.speed_index(i)].is_finite()) {
            return Err(ModelError::OutOfDomain {
                time: t,
                reason: format!("the actual speed of rotor {} is not finite", i + 1),
            });
        }
        self.with_inner(x, |inner, xi| inner.check_state(t, xi))
    }

    fn check_every_step(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
        self.with_inner(x, |inner, xi| inner.check_every_step(t, xi))
    }

    fn check_restored(&self, x: &[f64]) -> Result<(), ModelError> {
        if x.len() != self.state_len() {
            return Ok(()); // the simulation names the wrong length
        }
        self.with_inner(x, |inner, xi| inner.check_restored(xi))
    }

    fn chain_nodes(&self) -> Option<usize> {
        self.inner.chain_nodes()
    }

    /// The four speeds close the chain's halves (with their angles), docs/model.md §16.8.
    fn chain_motors(&self) -> usize {
        if self.inner.chain_nodes().is_some() {
            MOTORS
        } else {
            0
        }
    }

    /// The chain's own Jacobian at the actual speeds; the integrator adds the motors' border
    /// ([`crate::integrators::chain`]).
    fn chain_jacobian(
        &mut self,
        t: f64,
        x: &[f64],
        u: &Inputs,
        positions: &mut Tridiagonal,
        velocities: &mut Tridiagonal,
    ) -> bool {
        let actual = self.load(x, u);
        self.inner
            .chain_jacobian(t, &self.scratch.x, &actual, positions, velocities)
    }

    fn axial_force_error(&self, x: &[f64], err: &[f64], rtol: f64) -> Option<f64> {
        self.with_inner_pair(x, err, |inner, xi, ei| {
            inner.axial_force_error(xi, ei, rtol)
        })
    }

    fn crossed_kink(&self, a: &[f64], b: &[f64]) -> bool {
        self.with_inner_pair(a, b, |inner, ai, bi| inner.crossed_kink(ai, bi))
    }

    /// The planar model's, and no longer than RK4's real-axis limit on the motor's rate 1/τ.
    fn explicit_stable_step(&self) -> Option<f64> {
        let motor = crate::validity::max_motor_step(self.lag.time_constant);
        self.inner.explicit_stable_step().map(|h| h.min(motor))
    }

    fn set_time_origin(&mut self, t0: f64) {
        self.inner.set_time_origin(t0);
    }

    fn cable_position(&self, x: &[f64], s: f64) -> [f64; 2] {
        self.with_inner(x, |inner, xi| inner.cable_position(xi, s))
    }

    fn cable_displacement(&self, x: &[f64], s: f64) -> [f64; 2] {
        self.with_inner(x, |inner, xi| inner.cable_displacement(xi, s))
    }

    fn cable_shape(&self, x: &[f64], points: usize) -> Vec<[f64; 2]> {
        self.with_inner(x, |inner, xi| inner.cable_shape(xi, points))
    }

    fn cable_shape_3d(&self, x: &[f64], points: usize) -> Vec<[f64; 3]> {
        self.with_inner(x, |inner, xi| inner.cable_shape_3d(xi, points))
    }

    fn check_inputs(&self, t: f64, u: &Inputs) -> Result<(), ModelError> {
        self.inner.check_inputs(t, u)
    }
}
