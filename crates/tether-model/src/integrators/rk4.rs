//! The classical fourth-order Runge–Kutta method with a fixed step (docs/model.md §7): the
//! default integrator, stable for ω_max·Δt below [`crate::numerics::RK4_STABILITY_LIMIT`].

use crate::numerics::rk4_combinations::{combine, stage_state};
use crate::signals::InputSignal;
use crate::system::TetherSystem;

/// RK4's four stage derivatives and its stage state (allocated once per simulation).
#[derive(Debug, Clone)]
pub(crate) struct Rk4 {
    k: [Vec<f64>; 4],
    stage: Vec<f64>,
}

impl Rk4 {
    /// Scratch space for a state of `n` values.
    pub fn new(n: usize) -> Self {
        Rk4 {
            k: std::array::from_fn(|_| vec![0.0; n]),
            stage: vec![0.0; n],
        }
    }

    /// Advances `x` from `t` by one step of `h`, the inputs following `inputs` (u at t, t + h/2 and
    /// t + h).
    pub fn step<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &mut [f64],
        h: f64,
        inputs: &InputSignal,
    ) {
        let [k1, k2, k3, k4] = &mut self.k;
        let stage = &mut self.stage;
        let u0 = inputs.at(t);
        let um = inputs.at(t + 0.5 * h);
        let u1 = inputs.at(t + h);
        {
            let x: &[f64] = x;
            sys.derivative(t, x, &u0, k1);
            stage_state(stage, x, 0.5 * h, k1);
            sys.derivative(t + 0.5 * h, stage, &um, k2);
            stage_state(stage, x, 0.5 * h, k2);
            sys.derivative(t + 0.5 * h, stage, &um, k3);
            stage_state(stage, x, h, k3);
            sys.derivative(t + h, stage, &u1, k4);
        }
        combine(x, h / 6.0, [k1, k2, k3, k4]);
    }
}
