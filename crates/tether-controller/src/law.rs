//! The control law, free of FMI: a sampled PI controller with rate damping and anti-windup that
//! sets the four rotor speeds of the tethered UAV from its height (or its top tension).
//!
//! At each sample instant `t_k = start + k·T_s` ([`Settings::sample_period`]) it reads the held
//! measurement `y_k` and setpoint `r_k`, and computes, with `e_k = r_k − y_k`,
//!
//! ```text
//! u_k   = Ω_hover + K_p·e_k + I_k − K_d·(y_k − y_{k−1})/T_s        (y_{−1} = y_0: no kick)
//! Ω_i,k = clamp(u_k + offset_i, Ω_min, Ω_max)                       i = 1..4
//! I_k+1 = I_k + K_i·T_s·e_k   unless a rotor is clamped and e_k drives it further (anti-windup)
//! ```
//!
//! The rate term acts on the measurement, not on the error, so a setpoint step gives no kick. The
//! command computed at `t_k` is applied from `t_{k+1}` on (one sample of computational delay, as in a
//! flight computer that computes during the sample): the outputs at any time depend only on the
//! controller's state, never directly on its inputs, so the result of a co-simulation does not
//! depend on the order in which a master exchanges the values at a communication point.
//!
//! Why rate damping: the tethered UAV of Table 1 has a lightly damped swing mode (period ≈ 40 s, the
//! UAV and its cable pivoting about the anchor). A pure PI (`K_d = 0`) cannot damp it: on the
//! paper's gust, `K_p` = 1…20 rad/s/m with `K_i` = 0.05…5 rad/s²/m leaves the height oscillating by
//! 0.5–25 m a minute after the gust, worse than open loop for the larger gains. `K_d = 0` is still a
//! valid setting.

/// Which measurement the controller regulates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ControlledVariable {
    /// The UAV height `uav_height` against `height_setpoint`.
    Height,
    /// The top tension `top_tension` against `tension_setpoint`.
    Tension,
}

/// Gains of one controlled variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// Proportional gain `K_p` (rotor speed per unit error).
    pub proportional: f64,
    /// Integral gain `K_i` (rotor speed per unit integrated error).
    pub integral: f64,
    /// Rate gain `K_d` (rotor speed per unit rate of the measurement).
    pub rate: f64,
}

/// Everything the controller is configured with (the FMU's parameters).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Which measurement is regulated.
    pub controlled: ControlledVariable,
    /// Gains on the height error (rad/s per m, rad/s² per m, rad per m).
    pub height_gains: Gains,
    /// Gains on the tension error (rad/s per N, rad/s² per N, rad per N).
    pub tension_gains: Gains,
    /// Feed-forward rotor speed `Ω_hover` (rad/s): the command with zero error and integral.
    pub hover_rotor_speed: f64,
    /// Lowest rotor speed `Ω_min` (rad/s).
    pub rotor_speed_min: f64,
    /// Highest rotor speed `Ω_max` (rad/s).
    pub rotor_speed_max: f64,
    /// Sample period `T_s` (s).
    pub sample_period: f64,
    /// Per-rotor offsets added to the common command (rad/s); zero gives four equal speeds.
    pub rotor_speed_offsets: [f64; 4],
}

impl Default for Settings {
    /// Height gains tuned on the Table 1 base case (lumped tether, 5 m/s wind, the paper's 6 m/s,
    /// 6 s gust) at `T_s` = 0.01 s; tension gains the best of a coarse scan on the same case, which
    /// cut the peak tension but leave the swing lightly damped; see `docs/closed-loop.md`.
    fn default() -> Self {
        Settings {
            controlled: ControlledVariable::Height,
            height_gains: Gains {
                proportional: 40.0,
                integral: 4.0,
                rate: 60.0,
            },
            tension_gains: Gains {
                proportional: 5.0,
                integral: 2.0,
                rate: 1.0,
            },
            hover_rotor_speed: 482.0,
            rotor_speed_min: 100.0,
            rotor_speed_max: 1000.0,
            sample_period: 0.01,
            rotor_speed_offsets: [0.0; 4],
        }
    }
}

impl Settings {
    /// Checks the relations between settings that single ranges cannot express; the message names
    /// the parameters and their values.
    pub fn check(&self) -> Result<(), String> {
        if self.rotor_speed_min > self.rotor_speed_max {
            return Err(format!(
                "rotor_speed_min = {} rad/s is above rotor_speed_max = {} rad/s: allowed rotor_speed_min <= rotor_speed_max",
                self.rotor_speed_min, self.rotor_speed_max
            ));
        }
        if !(self.rotor_speed_min..=self.rotor_speed_max).contains(&self.hover_rotor_speed) {
            return Err(format!(
                "hover_rotor_speed = {} rad/s is outside [rotor_speed_min, rotor_speed_max] = [{}, {}] rad/s",
                self.hover_rotor_speed, self.rotor_speed_min, self.rotor_speed_max
            ));
        }
        Ok(())
    }

    fn gains(&self) -> Gains {
        match self.controlled {
            ControlledVariable::Height => self.height_gains,
            ControlledVariable::Tension => self.tension_gains,
        }
    }
}

/// The values the controller reads at a sample instant (the FMU's inputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurements {
    /// UAV height relative to the anchor (m).
    pub uav_height: f64,
    /// Cable force on the UAV (N).
    pub top_tension: f64,
    /// Height to hold (m).
    pub height_setpoint: f64,
    /// Top tension to hold (N).
    pub tension_setpoint: f64,
}

/// What the controller puts out (the FMU's outputs), all from the same sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// The four rotor speeds (rad/s), within the rotor limits.
    pub rotor_speeds: [f64; 4],
    /// `height_setpoint − uav_height` at the sample (m).
    pub height_error: f64,
    /// `tension_setpoint − top_tension` at the sample (N).
    pub tension_error: f64,
    /// The integral term `I_k` of the command (rad/s).
    pub integral_action: f64,
    /// Whether any rotor speed was clamped to a limit.
    pub saturated: bool,
}

impl Command {
    /// The command before the first sample: the hover speed plus the offsets, clamped.
    pub fn initial(settings: &Settings) -> Command {
        let (rotor_speeds, saturated) = clamp_rotors(settings, settings.hover_rotor_speed);
        Command {
            rotor_speeds,
            height_error: 0.0,
            tension_error: 0.0,
            integral_action: 0.0,
            saturated: saturated != Saturation::None,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Saturation {
    None,
    High,
    Low,
    Both,
}

fn clamp_rotors(settings: &Settings, command: f64) -> ([f64; 4], Saturation) {
    let (mut high, mut low) = (false, false);
    let speeds = settings.rotor_speed_offsets.map(|offset| {
        let wanted = command + offset;
        high |= wanted > settings.rotor_speed_max;
        low |= wanted < settings.rotor_speed_min;
        // Not `clamp`, which panics when min > max: such settings are refused at initialization
        // (`Settings::check`), but a master may still read the outputs of the refused instance.
        wanted
            .max(settings.rotor_speed_min)
            .min(settings.rotor_speed_max)
    });
    let saturation = match (high, low) {
        (false, false) => Saturation::None,
        (true, false) => Saturation::High,
        (false, true) => Saturation::Low,
        (true, true) => Saturation::Both,
    };
    (speeds, saturation)
}

/// The controller's state between samples.
#[derive(Debug, Clone, PartialEq)]
pub struct Controller {
    /// The configuration.
    pub settings: Settings,
    /// Time of sample 0 (s).
    pub start_time: f64,
    /// Index of the next sample to take.
    pub next_sample: u64,
    /// The integral term `I` (rad/s).
    pub integral: f64,
    /// The measurement of the previous sample (for the rate term); `None` before the first.
    pub previous_measurement: Option<f64>,
    /// A command computed at sample `k`, applied at `t_{k+1}`.
    pub pending: Option<(u64, Command)>,
    /// The command in force.
    pub output: Command,
}

impl Controller {
    /// A controller at rest at `start_time`: no sample taken, the initial command in force.
    pub fn new(settings: Settings, start_time: f64) -> Controller {
        Controller {
            settings,
            start_time,
            next_sample: 0,
            integral: 0.0,
            previous_measurement: None,
            pending: None,
            output: Command::initial(&settings),
        }
    }

    /// The time of sample `k`.
    pub fn sample_time(&self, k: u64) -> f64 {
        self.start_time + k as f64 * self.settings.sample_period
    }

    /// Advances to `t_end` with the measurements held since the last communication point: takes
    /// every sample in `[now, t_end)` and applies every command whose time has come by `t_end`.
    pub fn advance(&mut self, t_end: f64, measurements: &Measurements) {
        // Sample instants within a millionth of a sample period of t_end count as reached, so that
        // communication points that are sums of steps still meet the sample grid.
        let tolerance = 1e-6 * self.settings.sample_period;
        loop {
            if let Some((k, command)) = self.pending {
                if self.sample_time(k + 1) <= t_end + tolerance {
                    self.output = command;
                    self.pending = None;
                }
            }
            if self.pending.is_none() && self.sample_time(self.next_sample) < t_end - tolerance {
                let command = self.sample(measurements);
                self.pending = Some((self.next_sample, command));
                self.next_sample += 1;
                continue;
            }
            return;
        }
    }

    /// One sample: the command from the measurements, and the integrator update.
    fn sample(&mut self, m: &Measurements) -> Command {
        let s = self.settings;
        let gains = s.gains();
        let height_error = m.height_setpoint - m.uav_height;
        let tension_error = m.tension_setpoint - m.top_tension;
        let (error, measured) = match s.controlled {
            ControlledVariable::Height => (height_error, m.uav_height),
            ControlledVariable::Tension => (tension_error, m.top_tension),
        };
        let rate = (measured - self.previous_measurement.unwrap_or(measured)) / s.sample_period;
        self.previous_measurement = Some(measured);
        let integral_action = self.integral;
        let unclamped =
            s.hover_rotor_speed + gains.proportional * error + integral_action - gains.rate * rate;
        let (rotor_speeds, saturation) = clamp_rotors(&s, unclamped);
        let winds_up = match saturation {
            Saturation::None => false,
            Saturation::High => error > 0.0,
            Saturation::Low => error < 0.0,
            Saturation::Both => true,
        };
        if !winds_up {
            self.integral += gains.integral * s.sample_period * error;
        }
        Command {
            rotor_speeds,
            height_error,
            tension_error,
            integral_action,
            saturated: saturation != Saturation::None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(height: f64) -> Measurements {
        Measurements {
            uav_height: height,
            top_tension: 10.0,
            height_setpoint: 50.0,
            tension_setpoint: 12.0,
        }
    }

    #[test]
    fn a_command_is_applied_one_sample_after_it_is_computed() {
        let mut c = Controller::new(Settings::default(), 0.0);
        let hover = c.settings.hover_rotor_speed;
        c.advance(0.01, &at(49.0));
        // Sample 0 (error 1 m) is released at t_1 = 0.01: P term only, no integral yet.
        assert_eq!(c.output.rotor_speeds, [hover + 40.0; 4]);
        assert_eq!(c.output.height_error, 1.0);
        c.advance(0.02, &at(49.5));
        // Sample 1: P on 0.5 m, I = 4·0.01·1, rate −60·(0.5/0.01).
        let expected = hover + 40.0 * 0.5 + 0.04 - 60.0 * 50.0;
        let expected = expected.clamp(100.0, 1000.0);
        assert_eq!(c.output.rotor_speeds, [expected; 4]);
    }

    #[test]
    fn half_steps_release_the_command_at_the_next_sample_only() {
        let mut c = Controller::new(Settings::default(), 0.0);
        let initial = c.output;
        c.advance(0.005, &at(49.0));
        assert_eq!(c.output, initial, "nothing is released before t_1");
        c.advance(0.01, &at(0.0));
        assert_eq!(c.output.height_error, 1.0, "the sample at t_0 used y(t_0)");
    }

    #[test]
    fn long_steps_take_every_sample_with_the_held_measurement() {
        let mut a = Controller::new(Settings::default(), 0.0);
        let mut b = a.clone();
        a.advance(0.1, &at(49.0));
        for k in 1..=10 {
            b.advance(k as f64 * 0.01, &at(49.0));
        }
        assert_eq!(a.next_sample, 10);
        assert_eq!(a, b);
    }

    #[test]
    fn the_integrator_stops_while_saturated_in_the_direction_of_the_error() {
        let settings = Settings {
            height_gains: Gains {
                proportional: 1000.0,
                integral: 10.0,
                rate: 0.0,
            },
            ..Settings::default()
        };
        let mut c = Controller::new(settings, 0.0);
        for k in 1..=100 {
            c.advance(k as f64 * 0.01, &at(0.0)); // 50 m below: saturates high
        }
        assert!(c.output.saturated);
        assert_eq!(c.output.rotor_speeds, [settings.rotor_speed_max; 4]);
        assert_eq!(
            c.integral, 0.0,
            "no wind-up while clamped high with a positive error"
        );
        // Above the setpoint the error drives it out of saturation: the integrator runs again.
        c.advance(1.01, &at(50.1));
        assert!(c.integral < 0.0);
    }

    #[test]
    fn a_constant_error_ramps_the_integral_by_ki_ts_per_sample() {
        let settings = Settings {
            height_gains: Gains {
                proportional: 0.0,
                integral: 2.0,
                rate: 0.0,
            },
            ..Settings::default()
        };
        let mut c = Controller::new(settings, 0.0);
        for k in 1..=50 {
            c.advance(k as f64 * 0.01, &at(49.0));
        }
        // Released at t_50: the command of sample 49, whose integral holds samples 0..48.
        let expected = 49.0 * 2.0 * 0.01;
        assert!((c.output.integral_action - expected).abs() < 1e-12);
        assert!((c.output.rotor_speeds[0] - (482.0 + expected)).abs() < 1e-12);
    }

    #[test]
    fn tension_mode_reads_the_tension_and_offsets_split_the_rotors() {
        let settings = Settings {
            controlled: ControlledVariable::Tension,
            rotor_speed_offsets: [-10.0, 0.0, 10.0, 600.0],
            ..Settings::default()
        };
        let mut c = Controller::new(settings, 0.0);
        c.advance(0.01, &at(0.0));
        let u = 482.0 + 5.0 * 2.0; // 2 N below the tension setpoint (no rate at the first sample)
        assert_eq!(c.output.rotor_speeds, [u - 10.0, u, u + 10.0, 1000.0]);
        assert!(c.output.saturated, "rotor 4 is clamped at rotor_speed_max");
    }

    #[test]
    fn inconsistent_limits_are_refused_with_names_and_values() {
        let s = Settings {
            rotor_speed_min: 600.0,
            ..Settings::default()
        };
        let e = s.check().unwrap_err();
        assert!(
            e.contains("hover_rotor_speed = 482") && e.contains("600"),
            "{e}"
        );
        let s = Settings {
            rotor_speed_min: 900.0,
            rotor_speed_max: 800.0,
            ..Settings::default()
        };
        assert!(s.check().unwrap_err().contains("rotor_speed_min = 900"));
        // The outputs of such a refused configuration can still be read, without a panic.
        assert_eq!(Command::initial(&s).rotor_speeds, [800.0; 4]);
        assert!(Settings::default().check().is_ok());
    }
}
