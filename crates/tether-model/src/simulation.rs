//! Fixed-step RK4 integration of any [`TetherSystem`], landing exactly on any requested time.

use super::outputs::{output_array, OUTPUTS, OUTPUT_COUNT};
use super::system::{Inputs, ModelError, Outputs, TetherSystem};

/// The longest stretch of simulated time (s) [`Simulation::advance`] integrates without checking
/// the model's validity domain ([`TetherSystem::check_state`]): a state that leaves the domain for
/// longer than this is caught even inside one long communication step. The check only reads the
/// state, so results that stay inside the domain are unchanged to the bit.
pub const VALIDITY_CHECK_INTERVAL: f64 = 0.05;

/// Inputs over a communication step: u(t) = value + rate · (t − t0) (FMI input interpolation, order 1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InputSignal {
    /// Time at which `value` holds (s).
    pub t0: f64,
    /// The inputs at `t0`.
    pub value: Inputs,
    /// Their time derivatives (0 for piecewise-constant inputs).
    pub rate: Inputs,
}

impl InputSignal {
    /// Constant inputs.
    pub fn constant(value: Inputs) -> Self {
        InputSignal {
            t0: 0.0,
            value,
            rate: Inputs::default(),
        }
    }

    /// The inputs at time `t`.
    pub fn at(&self, t: f64) -> Inputs {
        let dt = t - self.t0;
        let (v, r) = (self.value.to_array(), self.rate.to_array());
        Inputs::from_array(std::array::from_fn(|i| v[i] + r[i] * dt))
    }
}

/// A tether model with its state, time and RK4 scratch space.
#[derive(Debug, Clone)]
pub struct Simulation<S: TetherSystem> {
    system: S,
    time: f64,
    state: Vec<f64>,
    saved: Vec<f64>,
    k: [Vec<f64>; 4],
    stage: Vec<f64>,
}

impl<S: TetherSystem> Simulation<S> {
    /// Starts `system` in its static equilibrium at `start_time`.
    pub fn new(system: S, start_time: f64) -> Self {
        let n = system.state_len();
        let mut state = vec![0.0; n];
        system.initial_state(&mut state);
        Simulation {
            system,
            time: start_time,
            saved: state.clone(),
            state,
            k: std::array::from_fn(|_| vec![0.0; n]),
            stage: vec![0.0; n],
        }
    }

    /// The tether model.
    pub fn system(&self) -> &S {
        &self.system
    }

    /// The tether model, mutable (for tunable parameters).
    pub fn system_mut(&mut self) -> &mut S {
        &mut self.system
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Current state vector.
    pub fn state(&self) -> &[f64] {
        &self.state
    }

    /// Replaces time and state (for FMU states). The state must have the model's length and be finite.
    pub fn set_state(&mut self, time: f64, state: &[f64]) -> Result<(), ModelError> {
        if state.len() != self.state.len() {
            return Err(ModelError::BadState(format!(
                "expected {} state values, got {}",
                self.state.len(),
                state.len()
            )));
        }
        if !time.is_finite() || state.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::BadState("non-finite value".into()));
        }
        self.time = time;
        self.state.copy_from_slice(state);
        Ok(())
    }

    /// One classical RK4 step of length `h` from the current time. Allocates nothing.
    fn rk4_step(&mut self, h: f64, inputs: &InputSignal) {
        let t = self.time;
        let [k1, k2, k3, k4] = &mut self.k;
        let (x, stage, sys) = (&self.state, &mut self.stage, &mut self.system);
        let u0 = inputs.at(t);
        let um = inputs.at(t + 0.5 * h);
        let u1 = inputs.at(t + h);
        // zip iterators: no bounds checks, so the element loops vectorize
        let axpy = |stage: &mut [f64], a: f64, k: &[f64]| {
            for ((s, xi), ki) in stage.iter_mut().zip(x).zip(k) {
                *s = xi + a * ki;
            }
        };
        sys.derivative(t, x, &u0, k1);
        axpy(stage, 0.5 * h, k1);
        sys.derivative(t + 0.5 * h, stage, &um, k2);
        axpy(stage, 0.5 * h, k2);
        sys.derivative(t + 0.5 * h, stage, &um, k3);
        axpy(stage, h, k3);
        sys.derivative(t + h, stage, &u1, k4);
        let sixth = h / 6.0;
        for ((((xi, a), b), c), d) in self
            .state
            .iter_mut()
            .zip(&*k1)
            .zip(&*k2)
            .zip(&*k3)
            .zip(&*k4)
        {
            *xi += sixth * (a + 2.0 * b + 2.0 * c + d);
        }
    }

    /// Integrates to `t_end` with steps of `solver_step`, the last one shortened so the time lands on
    /// `t_end` exactly. On a non-finite state or one outside the model's validity domain (checked at
    /// `t_end` and at least every [`VALIDITY_CHECK_INTERVAL`] on the way), the state and time of the
    /// call's start are restored and the error returned.
    pub fn advance(&mut self, t_end: f64, inputs: &InputSignal) -> Result<(), ModelError> {
        let dt = self.system.parameters().solver_step;
        if t_end.is_nan() || t_end < self.time || !t_end.is_finite() {
            return Err(ModelError::BadState(format!(
                "cannot advance from t = {} s to t = {t_end} s",
                self.time
            )));
        }
        crate::validity::check_time_resolution(t_end, dt)?;
        let start = self.time;
        self.saved.copy_from_slice(&self.state);
        let check_every = ((VALIDITY_CHECK_INTERVAL / dt).floor() as u64).max(1);
        let mut steps: u64 = 0;
        loop {
            let remaining = t_end - self.time;
            if remaining <= dt * 1e-12 {
                break;
            }
            let h = if remaining > dt * (1.0 + 1e-9) {
                dt
            } else {
                remaining
            };
            self.rk4_step(h, inputs);
            steps += 1;
            self.time = if h == remaining {
                t_end
            } else {
                start + steps as f64 * dt
            };
            // a fold without early exit, so the check vectorises (the state is finite almost always)
            if !self.state.iter().fold(true, |ok, v| ok & v.is_finite()) {
                let err = ModelError::NonFinite { time: self.time };
                self.restore(start);
                return Err(err);
            }
            // The validity domain is checked along the way too, at least every
            // VALIDITY_CHECK_INTERVAL of simulated time, so that an excursion out of it is caught
            // whatever the communication step (not only when it lasts until t_end).
            if steps % check_every == 0 && self.time < t_end {
                if let Err(e) = self.system.check_state(self.time, &self.state) {
                    self.restore(start);
                    return Err(e);
                }
            }
        }
        self.time = t_end;
        if let Err(e) = self.system.check_state(self.time, &self.state) {
            self.restore(start);
            return Err(e);
        }
        Ok(())
    }

    fn restore(&mut self, time: f64) {
        self.state.copy_from_slice(&self.saved);
        self.time = time;
    }

    /// Outputs at the current time and state, with the inputs of `inputs` at that time.
    pub fn outputs(&mut self, inputs: &InputSignal) -> Outputs {
        let u = inputs.at(self.time);
        self.system.outputs(self.time, &self.state, &u)
    }

    /// Time derivatives of the outputs at the current point, along the model's own state derivative
    /// ẋ = f(t, x, u) and the input rates: a central difference of the output map in the direction
    /// (ẋ, 1, u̇) with a step relative to the solver step. Booleans are reported as 0.
    pub fn output_derivatives(&mut self, inputs: &InputSignal) -> [f64; OUTPUT_COUNT] {
        let t = self.time;
        let n = self.state.len();
        let mut f = vec![0.0; n];
        self.system
            .derivative(t, &self.state, &inputs.at(t), &mut f);
        let h = self.system.parameters().solver_step * 1e-3;
        let plus: Vec<f64> = (0..n).map(|i| self.state[i] + h * f[i]).collect();
        let minus: Vec<f64> = (0..n).map(|i| self.state[i] - h * f[i]).collect();
        let yp = output_array(&self.system.outputs(t + h, &plus, &inputs.at(t + h)));
        let ym = output_array(&self.system.outputs(t - h, &minus, &inputs.at(t - h)));
        std::array::from_fn(|i| {
            if OUTPUTS[i].is_boolean() {
                0.0
            } else {
                (yp[i] - ym[i]) / (2.0 * h)
            }
        })
    }
}
