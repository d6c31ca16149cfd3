//! Dormand–Prince 5(4) (Dormand & Prince 1980; Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.5):
//! seven stages, the fifth-order solution propagated, the embedded fourth-order one only for the
//! error estimate, the last stage reused as the first of the next step (FSAL).

use super::Step;
use crate::system::TetherSystem;

const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
#[rustfmt::skip]
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
/// b − b̂: the fifth-order weights (the last row of A) minus the embedded fourth-order ones.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Stage derivatives and the candidate state of one step (allocated once per simulation).
#[derive(Debug, Clone)]
pub(crate) struct Dopri {
    k: [Vec<f64>; 7],
    stage: Vec<f64>,
    /// The candidate state x(t + h) of the last attempt.
    pub candidate: Vec<f64>,
    err: Vec<f64>,
    /// Whether `k[0]` holds f(t, x) of the current point (FSAL after an accepted step).
    first_stage_valid: bool,
}

impl Dopri {
    pub fn new(n: usize) -> Self {
        Dopri {
            k: std::array::from_fn(|_| vec![0.0; n]),
            stage: vec![0.0; n],
            candidate: vec![0.0; n],
            err: vec![0.0; n],
            first_stage_valid: false,
        }
    }

    /// Forgets the stored first stage (the state, time or inputs changed outside a step).
    pub fn invalidate(&mut self) {
        self.first_stage_valid = false;
    }

    /// Attempts a step of `h` from (t, x): writes the fifth-order state into `candidate` and
    /// returns the error norm (≤ 1: accept, then call [`Dopri::accept`]) and the evaluations made.
    pub fn attempt<S: TetherSystem>(&mut self, sys: &mut S, step: &Step<'_>) -> (f64, u64) {
        let Step {
            t,
            x,
            h,
            inputs,
            tol,
        } = *step;
        let mut evaluations = 0;
        if !self.first_stage_valid {
            sys.derivative(t, x, &inputs.at(t), &mut self.k[0]);
            evaluations += 1;
            self.first_stage_valid = true;
        }
        for s in 1..7 {
            let (done, rest) = self.k.split_at_mut(s);
            for (i, (st, xi)) in self.stage.iter_mut().zip(x).enumerate() {
                let mut acc = 0.0;
                for (j, kj) in done.iter().enumerate() {
                    acc += A[s][j] * kj[i];
                }
                *st = xi + h * acc;
            }
            let ts = t + C[s] * h;
            sys.derivative(ts, &self.stage, &inputs.at(ts), &mut rest[0]);
            evaluations += 1;
        }
        // The seventh stage was evaluated at the fifth-order solution itself (FSAL).
        self.candidate.copy_from_slice(&self.stage);
        for (i, e) in self.err.iter_mut().enumerate() {
            *e = h * (0..7).fold(0.0, |acc, j| acc + E[j] * self.k[j][i]);
        }
        (tol.norm(&self.err, x, &self.candidate), evaluations)
    }

    /// The last attempt's end state and the derivatives at both ends (for interpolation).
    pub fn ends(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.candidate, &self.k[0], &self.k[6])
    }

    /// Takes the last attempt: its last stage is the next step's first (FSAL).
    pub fn accept(&mut self, x: &mut [f64]) {
        x.copy_from_slice(&self.candidate);
        self.k.swap(0, 6);
    }
}
