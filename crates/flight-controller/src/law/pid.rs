//! One axis of a discrete PID (docs/flight-control.md §2), the building block of the velocity and
//! the body-rate loop.
//!
//! At sample k, with error e_k = r_k − y_k and sample period T_s:
//!
//! ```text
//! u_k   = K_p e_k + I_k − K_d D_k
//! D_k   = α D_{k−1} + (1 − α) (y_k − y_{k−1}) / T_s     α = τ/(τ + T_s), τ = 1/(2π f_c)
//! I_k+1 = clamp(I_k + K_i T_s e_k, −I_max, I_max)        unless frozen (anti-windup)
//! ```
//!
//! The derivative acts on the measurement, not on the error, so a setpoint step gives no kick; it
//! is low-passed (first order, cutoff f_c) because the measurement's difference quotient amplifies
//! noise by 1/T_s. The first sample has no previous measurement: D starts at 0. The integrator is
//! limited to ±I_max (its share of the command), and the caller freezes it while the command it
//! feeds is saturated in the direction of the error ([`Pid::integrate`]).

/// The gains of one PID axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PidGains {
    /// K_p (command per unit error).
    pub proportional: f64,
    /// K_i (command per unit error and second).
    pub integral: f64,
    /// K_d (command per unit rate of the measurement).
    pub derivative: f64,
    /// I_max (command units): the integrator stays within ±I_max.
    pub integral_limit: f64,
}

/// The state of one PID axis between samples.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PidState {
    /// I_k, the integral term of the next command.
    pub integral: f64,
    /// D_{k−1}, the low-passed rate of the measurement.
    pub filtered_rate: f64,
    /// y_{k−1}; `None` before the first sample.
    pub previous: Option<f64>,
}

/// The low-pass coefficient α = τ/(τ + T_s) of a cutoff `cutoff_hz` at sample period
/// `sample_period` (both > 0, checked by the settings).
pub fn low_pass_coefficient(cutoff_hz: f64, sample_period: f64) -> f64 {
    let tau = 1.0 / (2.0 * std::f64::consts::PI * cutoff_hz);
    tau / (tau + sample_period)
}

/// One PID axis: its gains and the low-pass coefficient of its derivative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pid {
    /// The gains.
    pub gains: PidGains,
    /// α of the derivative's low-pass ([`low_pass_coefficient`]).
    pub alpha: f64,
    /// T_s (s).
    pub sample_period: f64,
}

impl Pid {
    /// The command u_k of sample k (with the integral term of *this* sample) and its error e_k;
    /// updates the derivative's state. The integrator is updated by [`Pid::integrate`] once the
    /// caller knows whether the command saturated.
    pub fn command(&self, state: &mut PidState, setpoint: f64, measurement: f64) -> (f64, f64) {
        let g = self.gains;
        let error = setpoint - measurement;
        let raw_rate = match state.previous {
            Some(previous) => (measurement - previous) / self.sample_period,
            None => 0.0,
        };
        state.previous = Some(measurement);
        state.filtered_rate = self.alpha * state.filtered_rate + (1.0 - self.alpha) * raw_rate;
        let command = g.proportional * error + state.integral - g.derivative * state.filtered_rate;
        (command, error)
    }

    /// I_{k+1} from I_k and e_k, within ±I_max; held when `saturation` (the sign in which the
    /// caller cut the command: +1 cut from above, −1 from below, 0 not cut) has the sign of the
    /// error, i.e. when integrating would drive the cut command further (anti-windup).
    pub fn integrate(&self, state: &mut PidState, error: f64, saturation: f64) {
        if saturation * error > 0.0 {
            return;
        }
        let g = self.gains;
        let limit = g.integral_limit;
        state.integral =
            (state.integral + g.integral * self.sample_period * error).clamp(-limit, limit);
    }

    /// [`Pid::command`] then [`Pid::integrate`] with the given saturation sign.
    pub fn update(
        &self,
        state: &mut PidState,
        setpoint: f64,
        measurement: f64,
        saturation: f64,
    ) -> f64 {
        let (command, error) = self.command(state, setpoint, measurement);
        self.integrate(state, error, saturation);
        command
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tether_model::numerics::math;

    fn pid(p: f64, i: f64, d: f64, limit: f64) -> Pid {
        Pid {
            gains: PidGains {
                proportional: p,
                integral: i,
                derivative: d,
                integral_limit: limit,
            },
            alpha: low_pass_coefficient(10.0, 0.01),
            sample_period: 0.01,
        }
    }

    #[test]
    fn a_constant_error_ramps_the_integral_by_ki_ts_up_to_its_limit() {
        let c = pid(0.0, 2.0, 0.0, 0.5);
        let mut s = PidState::default();
        for k in 0..10 {
            let u = c.update(&mut s, 1.0, 0.0, 0.0);
            assert!((u - 2.0 * 0.01 * k as f64).abs() < 1e-12, "sample {k}: {u}");
        }
        for _ in 0..100 {
            c.update(&mut s, 1.0, 0.0, 0.0);
        }
        assert_eq!(s.integral, 0.5, "held at the limit");
        c.update(&mut s, 1.0, 0.0, 1.0);
        assert_eq!(s.integral, 0.5, "frozen");
        c.update(&mut s, -1.0, 0.0, 0.0);
        assert!(s.integral < 0.5, "an opposite error unwinds it");
    }

    #[test]
    fn the_derivative_acts_on_the_measurement_low_passed_without_a_first_kick() {
        let c = pid(0.0, 0.0, 1.0, 1.0);
        let mut s = PidState::default();
        assert_eq!(c.update(&mut s, 5.0, 0.0, 0.0), 0.0, "no kick");
        // A setpoint step changes nothing of the derivative term.
        assert_eq!(c.update(&mut s, -5.0, 0.0, 0.0), 0.0);
        // A measurement ramp of 1 per second: the filtered rate tends to 1 with factor α per sample.
        let alpha = c.alpha;
        let mut expected = 0.0;
        for k in 1..=200 {
            let u = c.update(&mut s, 0.0, 0.01 * k as f64, 0.0);
            expected = alpha * expected + (1.0 - alpha);
            assert!((u + expected).abs() < 1e-12, "sample {k}: {u}");
        }
        assert!((expected - 1.0).abs() < 1e-6, "converged to the true rate");
    }

    #[test]
    fn the_low_pass_has_its_cutoff() {
        // |H(e^{jωT})| of the discrete first-order filter at f_c, for T_s ≪ 1/f_c: 1/√2 to 1 %.
        let (fc, ts) = (5.0, 1e-4);
        let a = low_pass_coefficient(fc, ts);
        let w = 2.0 * std::f64::consts::PI * fc * ts;
        let h = (1.0 - a)
            / (math::powi(1.0 - a * math::cos(w), 2) + math::powi(a * math::sin(w), 2)).sqrt();
        assert!((h - std::f64::consts::FRAC_1_SQRT_2).abs() < 0.01, "{h}");
    }
}
