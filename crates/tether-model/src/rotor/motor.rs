//! The motor: the rotor speed follows its command with a first-order lag, optionally limited in
//! acceleration (docs/model.md §16.5):
//!
//! ```text
//! ω̇ = clamp((ω_cmd − ω)/τ, −α_max, α_max)
//! ```
//!
//! τ = 0 is today's instantaneous rotor speed (ω = ω_cmd, or a ramp at α_max when limited).
//! [`MotorLag::advance`] is the exact solution over a step with a constant command (a ramp at the
//! limit while the lag asks for more, then the exponential), so a caller can take it in place of
//! integrating [`MotorLag::derivative`].

use crate::numerics::math;
use crate::params::{ParamError, Parameters};

/// A motor's speed response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorLag {
    /// Time constant τ ≥ 0 (s), `motor_time_constant`; 0 = instantaneous.
    pub time_constant: f64,
    /// Acceleration limit α_max > 0 (rad/s²), `motor_max_acceleration`; infinite = none.
    pub max_acceleration: f64,
}

impl MotorLag {
    /// The instantaneous motor (today's model).
    pub const INSTANTANEOUS: MotorLag = MotorLag {
        time_constant: 0.0,
        max_acceleration: f64::INFINITY,
    };

    /// The motors the parameters describe: `motor_time_constant` τ and `motor_max_acceleration`
    /// α_max, 0 read as no limit (docs/model.md §16.5). Every model whose rotor speeds are states
    /// (the rigid body, the planar models with lagging motors, §16.8) takes its law from here.
    pub fn from_params(p: &Parameters) -> MotorLag {
        MotorLag {
            time_constant: p.motor_time_constant,
            max_acceleration: if p.motor_max_acceleration > 0.0 {
                p.motor_max_acceleration
            } else {
                f64::INFINITY
            },
        }
    }

    /// Whether the motors lag (τ > 0), so that their speeds are states of the model.
    pub fn lags(&self) -> bool {
        self.time_constant > 0.0
    }

    /// Refuses a negative or non-finite time constant and a non-positive acceleration limit.
    pub fn validate(&self) -> Result<(), ParamError> {
        if !(self.time_constant.is_finite() && self.time_constant >= 0.0) {
            return Err(ParamError {
                name: "motor_time_constant",
                value: self.time_constant,
                allowed: ">= 0 s (0 = instantaneous rotor speed)".into(),
                fixes: Vec::new(),
            });
        }
        if self.max_acceleration.is_nan() || self.max_acceleration <= 0.0 {
            return Err(ParamError {
                name: "motor_max_acceleration",
                value: self.max_acceleration,
                allowed: "> 0 rad/s2 (infinite = no limit)".into(),
                fixes: Vec::new(),
            });
        }
        Ok(())
    }

    /// ω̇ for a motor with τ > 0 (with τ = 0 the speed is not a state: use [`MotorLag::advance`]).
    pub fn derivative(&self, omega: f64, command: f64) -> f64 {
        ((command - omega) / self.time_constant)
            .clamp(-self.max_acceleration, self.max_acceleration)
    }

    /// The speed after `dt` ≥ 0 seconds with the command held, exactly.
    pub fn advance(&self, omega: f64, command: f64, dt: f64) -> f64 {
        let error = command - omega;
        let a = self.max_acceleration;
        // The ramp lasts until the lag's own rate |error|/τ falls to the limit: |error| = a τ.
        let ramp_error = if a.is_finite() {
            a * self.time_constant
        } else {
            f64::INFINITY
        };
        let (error, dt) = if error.abs() > ramp_error {
            let ramp_time = (error.abs() - ramp_error) / a;
            if dt <= ramp_time {
                return omega + error.signum() * a * dt;
            }
            (error.signum() * ramp_error, dt - ramp_time)
        } else {
            (error, dt)
        };
        if self.time_constant == 0.0 {
            command
        } else {
            command - error * math::exp(-dt / self.time_constant)
        }
    }
}
