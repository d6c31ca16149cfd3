//! Stability margins of the cascade's loops, from their linearisation about hover
//! (docs/flight-control.md §4.1): each loop's open-loop frequency response L(jω), broken at the
//! loop's own error, with the inner loops closed, the sample-and-hold and the one sample of
//! computational delay, and the motor lag; the gain crossover, the phase margin and the gain
//! margin read from it.
//!
//! The plant is the free UAV at hover, small angles, no tether (the tether adds a restoring force
//! and damping that the margins leave out): roll rate ω̇ = M/I_xx; horizontal acceleration a = g θ;
//! vertical acceleration δT/m; thrusts and torques follow the rotor speed commands through the
//! motors' first-order lag 1/(τ_m s + 1). Sampling at T_s: a command computed at t_k is held from
//! t_{k+1} (z⁻¹ · ZOH, ZOH(s) = (1 − e^{−sT})/(sT), as a continuous factor); the discrete PIDs of
//! [`crate::law::pid`]: C(z) = K_p + K_i T/(z − 1) + K_d (1 − α)(1 − z⁻¹)/(T (1 − α z⁻¹)).

use crate::law::pid::{low_pass_coefficient, PidGains};
use crate::settings::Settings;
use nalgebra::Complex;
use tether_model::numerics::math;

type C = Complex<f64>;

/// r e^{jθ} on the portable sine and cosine (num-complex's `from_polar`, `exp`, `norm` and `arg`
/// call the platform's libm: numerics::math says why that is avoided in the FMU's library).
fn polar(r: f64, theta: f64) -> C {
    let (s, c) = math::sin_cos(theta);
    C::new(r * c, r * s)
}

/// e^z = e^{Re z} e^{j Im z}.
fn exp(z: C) -> C {
    polar(math::exp(z.re), z.im)
}

/// |z| and ∠z (rad).
fn norm_arg(z: C) -> (f64, f64) {
    (math::hypot(z.re, z.im), math::atan2(z.im, z.re))
}

/// The margins of one loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Margins {
    /// The gain-crossover frequency (rad/s), where |L| = 1 (the last one below Nyquist).
    pub crossover: f64,
    /// The phase margin (degrees): 180° + ∠L at the crossover.
    pub phase_margin: f64,
    /// The gain margin (dB): −20 log |L| where ∠L = −180° (the first such frequency);
    /// infinite if the phase never reaches −180° below Nyquist.
    pub gain_margin: f64,
}

/// The margins of the five loops at `settings` for a UAV of inertia `inertia_xx` (kg·m²) with
/// motors of time constant `motor_time_constant` (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopMargins {
    /// Roll (and pitch) rate.
    pub rate: Margins,
    /// Roll (and pitch) attitude.
    pub attitude: Margins,
    /// Horizontal velocity.
    pub horizontal_velocity: Margins,
    /// Horizontal position.
    pub horizontal_position: Margins,
    /// Vertical velocity.
    pub vertical_velocity: Margins,
    /// Vertical position.
    pub vertical_position: Margins,
}

struct Model {
    s: Settings,
    inertia: f64,
    tau: f64,
}

impl Model {
    fn z(&self, w: f64) -> C {
        polar(1.0, w * self.s.sample_period)
    }

    /// z⁻¹ · ZOH · motor lag: from a command computed at a sample to what the rotors make.
    fn actuation(&self, w: f64) -> C {
        let t = self.s.sample_period;
        let jw = C::new(0.0, w);
        let zoh = (C::new(1.0, 0.0) - exp(-jw * t)) / (jw * t);
        self.z(w).inv() * zoh / (jw * self.tau + 1.0)
    }

    /// The PID's proportional-integral part and its whole C(z).
    fn pid(&self, g: &PidGains, cutoff: f64, w: f64) -> (C, C) {
        let t = self.s.sample_period;
        let a = low_pass_coefficient(cutoff, t);
        let z = self.z(w);
        let pi = C::new(g.proportional, 0.0) + g.integral * t / (z - 1.0);
        let d = g.derivative * (1.0 - a) * (C::new(1.0, 0.0) - z.inv())
            / (t * (C::new(1.0, 0.0) - a * z.inv()));
        (pi, pi + d)
    }

    /// Roll-rate loop: L_r and the closed loop from the rate setpoint to the rate.
    fn rate(&self, w: f64) -> (C, C) {
        let jw = C::new(0.0, w);
        let plant = self.actuation(w) / (jw * self.inertia);
        let (pi, c) = self.pid(&self.s.rate[0], self.s.rate_derivative_cutoff, w);
        (c * plant, pi * plant / (c * plant + 1.0))
    }

    /// Attitude loop (P on the angle, the rate loop closed): L_a and its closed loop.
    fn attitude(&self, w: f64) -> (C, C) {
        let jw = C::new(0.0, w);
        let l = self.rate(w).1 * self.s.attitude_gain[0] / jw;
        (l, l / (l + 1.0))
    }

    /// A velocity PID around `plant` (from the acceleration command to the velocity): L and the
    /// closed loop from the velocity setpoint.
    fn velocity(&self, g: &PidGains, plant: C, w: f64) -> (C, C) {
        let (pi, c) = self.pid(g, self.s.velocity_derivative_cutoff, w);
        (c * plant, pi * plant / (c * plant + 1.0))
    }

    fn horizontal_velocity(&self, w: f64) -> (C, C) {
        // a = g θ, θ follows θ_sp = a_sp / g through the attitude loop.
        let plant = self.attitude(w).1 / C::new(0.0, w);
        self.velocity(&self.s.velocity[0], plant, w)
    }

    fn vertical_velocity(&self, w: f64) -> (C, C) {
        let plant = self.actuation(w) / C::new(0.0, w);
        self.velocity(&self.s.velocity[1], plant, w)
    }
}

/// The margins of `l` on a logarithmic grid from 1e-3 rad/s to Nyquist, the phase unwrapped
/// along the grid.
fn margins(l: impl Fn(f64) -> C, nyquist: f64) -> Margins {
    let n = 20_000;
    let (lo, hi) = (math::ln(1e-3f64), math::ln(0.999 * nyquist));
    let mut previous: Option<(f64, f64, f64)> = None; // (w, |L|, unwrapped phase in degrees)
    let (mut crossover, mut phase_margin) = (f64::NAN, f64::NAN);
    let mut gain_margin = f64::INFINITY;
    for k in 0..=n {
        let w = math::exp(lo + (hi - lo) * k as f64 / n as f64);
        let v = l(w);
        let (m, arg) = norm_arg(v);
        let raw = arg.to_degrees();
        let phase = match previous {
            None => raw,
            Some((_, _, p)) => raw + 360.0 * ((p - raw) / 360.0).round(),
        };
        if let Some((_, m0, p0)) = previous {
            if m0 >= 1.0 && m < 1.0 {
                crossover = w;
                phase_margin = 180.0 + phase;
            }
            if gain_margin.is_infinite() && p0 > -180.0 && phase <= -180.0 {
                gain_margin = -20.0 * math::log10(m);
            }
        }
        previous = Some((w, m, phase));
    }
    Margins {
        crossover,
        phase_margin,
        gain_margin,
    }
}

/// The margins of every loop (module documentation).
pub fn loop_margins(settings: &Settings, inertia_xx: f64, motor_time_constant: f64) -> LoopMargins {
    let m = Model {
        s: *settings,
        inertia: inertia_xx,
        tau: motor_time_constant,
    };
    let nyquist = std::f64::consts::PI / settings.sample_period;
    let [k_xy, k_z] = settings.position_gain;
    LoopMargins {
        rate: margins(|w| m.rate(w).0, nyquist),
        attitude: margins(|w| m.attitude(w).0, nyquist),
        horizontal_velocity: margins(|w| m.horizontal_velocity(w).0, nyquist),
        horizontal_position: margins(
            |w| m.horizontal_velocity(w).1 * k_xy / C::new(0.0, w),
            nyquist,
        ),
        vertical_velocity: margins(|w| m.vertical_velocity(w).0, nyquist),
        vertical_position: margins(|w| m.vertical_velocity(w).1 * k_z / C::new(0.0, w), nyquist),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pure_integrator_with_a_delay_has_its_textbook_margins() {
        // L = K/(jω) e^{−jωτ}: crossover K, phase margin 90° − Kτ (deg), gain margin at ωτ = π/2:
        // −20 log(2Kτ/π).
        let (k, tau) = (2.0, 0.1);
        let m = margins(
            |w| polar(k / w, -std::f64::consts::FRAC_PI_2 - w * tau),
            1e3,
        );
        assert!((m.crossover - k).abs() < 1e-3 * k, "{m:?}");
        assert!(
            (m.phase_margin - (90.0 - (k * tau).to_degrees())).abs() < 0.05,
            "{m:?}"
        );
        let gm = -20.0 * math::log10(2.0 * k * tau / std::f64::consts::PI);
        assert!((m.gain_margin - gm).abs() < 0.05, "{m:?}");
    }
}
