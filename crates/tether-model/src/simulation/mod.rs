//! Time integration of any [`TetherSystem`], landing exactly on any requested time: fixed-step
//! RK4 or one of the adaptive integrators of [`crate::integrators`] (docs/model.md §7).

mod adaptive;
mod kinks;

use super::integrators::rk4::Rk4;
use super::integrators::workspace::Workspace;
use super::integrators::{IntegrationStats, Method};
use super::outputs::{output_array, OUTPUTS, OUTPUT_COUNT};

pub use crate::signals::InputSignal;
use crate::system::{ModelError, Outputs, TetherSystem};

/// The longest stretch of simulated time (s) [`Simulation::advance`] integrates without checking
/// the model's validity domain ([`TetherSystem::check_state`]): a state that leaves the domain for
/// longer than this is caught even inside one long communication step. The check only reads the
/// state, so results that stay inside the domain are unchanged to the bit.
pub const VALIDITY_CHECK_INTERVAL: f64 = 0.05;

/// Attempts an adaptive integrator may always make in one call of [`Simulation::advance`].
pub const ADAPTIVE_ATTEMPTS_PER_CALL: u64 = 10_000;

/// Attempts it may make in addition per [`VALIDITY_CHECK_INTERVAL`] of the call's span: an average
/// step of 5e-6 s, ten times below the shortest the forcing imposes (1/20 of the shortest gust
/// period accepted, 1 ms: docs/model.md §7.9).
pub const ADAPTIVE_ATTEMPTS_PER_INTERVAL: u64 = 10_000;

/// The attempts an adaptive call over `span` seconds may make before it is refused. RK4's work is
/// bounded up front by the number of its fixed steps; an adaptive step may instead shrink to the
/// scale of whatever the state does, and a state that changes fast but finitely (a restored state
/// whose cable moves at hundreds of m/s) made a 0.05 s step crawl for more than ten minutes.
pub fn adaptive_attempt_budget(span: f64) -> u64 {
    attempt_budget(
        span,
        ADAPTIVE_ATTEMPTS_PER_CALL,
        ADAPTIVE_ATTEMPTS_PER_INTERVAL,
    )
}

fn attempt_budget(span: f64, per_call: u64, per_interval: u64) -> u64 {
    let intervals = (span / VALIDITY_CHECK_INTERVAL).ceil().max(0.0);
    per_call.saturating_add((intervals.min(1e15) as u64).saturating_mul(per_interval))
}

/// The largest relative change of an input that the output-derivative probe may make
/// ([`Simulation::output_derivatives`]).
pub const INPUT_PROBE: f64 = 1e-6;

/// The probe step for the input part of an output derivative: `h`, unless some input rate would then
/// move its input by more than [`INPUT_PROBE`]·(1 + |u|).
fn input_probe_step(inputs: &InputSignal, t: f64, h: f64) -> f64 {
    let (u, r) = (inputs.at(t).to_array(), inputs.rate.to_array());
    u.iter().zip(r.iter()).fold(h, |step, (u, r)| {
        let bound = INPUT_PROBE * (1.0 + u.abs());
        if r.abs() * step > bound {
            bound / r.abs()
        } else {
            step
        }
    })
}

/// A tether model with its state, time and the integrator's state and scratch space.
#[derive(Debug, Clone)]
pub struct Simulation<S: TetherSystem> {
    system: S,
    time: f64,
    /// The experiment's start time: the origin of the wind's time grid (docs/model.md §14.3).
    start_time: f64,
    state: Vec<f64>,
    saved: Vec<f64>,
    rk4: Rk4,
    /// The adaptive methods' interpolated state at a validity check inside a step.
    stage: Vec<f64>,
    method: Method,
    /// Whether the accuracy contract holds the step (docs/model.md §7.15): `integrator =
    /// automatic`. A named integrator keeps the state norm alone, its documented behaviour.
    contract: bool,
    /// The adaptive integrators' next step size (s): the controller's proposal after the last
    /// accepted step, part of the FMU state.
    next_step: f64,
    /// The error norm of the last accepted adaptive step (the PI controller's memory).
    last_error: f64,
    /// Under the accuracy contract: the end of the snapping regime (s), the last snap of a cable
    /// segment or sharp-gust step plus [`kinks::SNAP_HOLD`] (docs/model.md §7.15); −f64::MAX
    /// (finite, for the FMU state) before any. Part of the integrator's state.
    snapping_until: f64,
    workspace: Workspace,
    stats: IntegrationStats,
    /// [`ADAPTIVE_ATTEMPTS_PER_CALL`] and [`ADAPTIVE_ATTEMPTS_PER_INTERVAL`] (lowered by tests only).
    attempt_limits: (u64, u64),
}

impl<S: TetherSystem> Simulation<S> {
    /// Starts `system` in its static equilibrium at `start_time`.
    pub fn new(mut system: S, start_time: f64) -> Self {
        system.set_time_origin(start_time);
        let n = system.state_len();
        let mut state = vec![0.0; n];
        system.initial_state(&mut state);
        let method = Method::resolve(system.parameters().integrator, &system);
        let workspace = Workspace::new(method, &system);
        let contract = system.parameters().integrator == crate::params::IntegratorKind::Automatic;
        Simulation {
            next_step: system.parameters().solver_step,
            last_error: 1.0,
            snapping_until: -f64::MAX,
            system,
            time: start_time,
            start_time,
            saved: state.clone(),
            state,
            rk4: Rk4::new(n),
            stage: vec![0.0; n],
            method,
            contract,
            workspace,
            stats: IntegrationStats::default(),
            attempt_limits: (ADAPTIVE_ATTEMPTS_PER_CALL, ADAPTIVE_ATTEMPTS_PER_INTERVAL),
        }
    }

    /// The integrator this simulation runs (`integrator = automatic` resolved, docs/model.md §7.7).
    pub fn method(&self) -> Method {
        self.method
    }

    /// Lowers the attempt budget of [`adaptive_attempt_budget`], so a test reaches it quickly.
    #[cfg(test)]
    pub(crate) fn limit_attempts(&mut self, per_call: u64, per_interval: u64) {
        self.attempt_limits = (per_call, per_interval);
    }

    /// Steps, rejections and evaluations of f so far.
    pub fn stats(&self) -> IntegrationStats {
        self.stats
    }

    /// The integrator's own state, part of the FMU state: the next step size of the adaptive
    /// integrators and, for TR-BDF2, whether a Jacobian is held, the hγ its Newton matrix was
    /// factored for, the Newton iteration's rate memory and the Jacobian's values (results after a
    /// restore then match those of the original run bit for bit). Empty for RK4.
    pub fn integrator_state(&self) -> Vec<f64> {
        match self.method {
            Method::Rk4 => Vec::new(),
            Method::Dopri5 => vec![self.next_step, self.last_error, self.snapping_until],
            Method::TrBdf2 | Method::Esdirk | Method::Bdf2 => {
                let mut v = vec![self.next_step, self.last_error, self.snapping_until];
                v.extend(
                    self.workspace
                        .implicit()
                        .expect("built with the method")
                        .state_values(),
                );
                if let Some(b) = self.workspace.bdf2() {
                    v.extend(b.history_values());
                }
                v
            }
        }
    }

    /// Restores [`Simulation::integrator_state`], checking its length and values.
    pub fn set_integrator_state(&mut self, v: &[f64]) -> Result<(), ModelError> {
        let bad = |why: &str| Err(ModelError::BadState(format!("integrator state: {why}")));
        if v.iter().any(|x| !x.is_finite()) {
            return bad("non-finite value");
        }
        match self.method {
            Method::Rk4 if v.is_empty() => Ok(()),
            Method::Dopri5 if v.len() == 3 && v[0] > 0.0 && v[1] >= 0.0 => {
                self.next_step = v[0];
                self.last_error = v[1];
                self.snapping_until = v[2];
                Ok(())
            }
            Method::TrBdf2 | Method::Esdirk | Method::Bdf2
                if v.len() >= 3 && v[0] > 0.0 && v[1] >= 0.0 =>
            {
                let history = self.workspace.bdf2().map_or(0, |b| b.history_len());
                if v.len() < 3 + history {
                    return bad("too few values for the BDF2 history");
                }
                let (stages, past) = v[3..].split_at(v.len() - 3 - history);
                if let Some(b) = self.workspace.bdf2_mut() {
                    b.set_history_values(past).or_else(bad)?;
                }
                self.workspace
                    .implicit_mut()
                    .expect("built with the method")
                    .set_state_values(stages)
                    .or_else(bad)?;
                self.next_step = v[0];
                self.last_error = v[1];
                self.snapping_until = v[2];
                Ok(())
            }
            _ => bad(&format!(
                "{} values do not fit the {} integrator",
                v.len(),
                self.method.name()
            )),
        }
    }

    /// Forgets what the integrator derived from the current time, state or parameters.
    fn invalidate_stages(&mut self) {
        self.workspace.invalidate();
    }

    /// The tether model.
    pub fn system(&self) -> &S {
        &self.system
    }

    /// The tether model, mutable (for tunable parameters).
    pub fn system_mut(&mut self) -> &mut S {
        self.invalidate_stages();
        &mut self.system
    }

    /// Tells the integrator that f changed at the current time (a tunable parameter): a multistep
    /// method starts anew from the current state (its history is of the former f).
    pub fn restart_from_current_state(&mut self) {
        self.invalidate_stages();
        if let Some(b) = self.workspace.bdf2_mut() {
            b.forget_history();
        }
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
        crate::validity::check_turbulence_horizon(
            time - self.start_time,
            self.system.parameters(),
        )?;
        self.system.check_restored(state)?;
        self.time = time;
        self.state.copy_from_slice(state);
        self.invalidate_stages();
        if let Some(b) = self.workspace.bdf2_mut() {
            // the history belongs to the trajectory that led to the old state
            b.forget_history();
        }
        Ok(())
    }

    /// One classical RK4 step of length `h` from the current time. Allocates nothing.
    fn rk4_step(&mut self, h: f64, inputs: &InputSignal) {
        self.rk4
            .step(&mut self.system, self.time, &mut self.state, h, inputs);
    }

    /// Integrates to `t_end` with steps of `solver_step`, the last one shortened so the time lands on
    /// `t_end` exactly. On a non-finite state or one outside the model's validity domain (checked at
    /// `t_end` and at least every [`VALIDITY_CHECK_INTERVAL`] on the way), the state and time of the
    /// call's start are restored and the error returned.
    pub fn advance(&mut self, t_end: f64, inputs: &InputSignal) -> Result<(), ModelError> {
        if t_end.is_nan() || t_end < self.time || !t_end.is_finite() {
            return Err(ModelError::BadState(format!(
                "cannot advance from t = {} s to t = {t_end} s",
                self.time
            )));
        }
        crate::validity::check_time_resolution(t_end, self.system.parameters().solver_step)?;
        crate::validity::check_turbulence_horizon(
            t_end - self.start_time,
            self.system.parameters(),
        )?;
        // Inputs the model cannot represent (a planar model's wind_direction ≠ 0): refused at the
        // step where they appear. The inputs are linear over the call, so both ends suffice.
        self.system.check_inputs(self.time, &inputs.at(self.time))?;
        self.system.check_inputs(t_end, &inputs.at(t_end))?;
        // bounds that depend on the inputs (the turbulence grid against the mean wind, §14.3),
        // checked where the inputs are, not only at initialization
        for t in [self.time, t_end] {
            crate::wind::check_turbulence_grid(self.system.parameters(), inputs.at(t).wind_speed)
                .map_err(|e| ModelError::OutOfDomain {
                time: t,
                reason: format!(
                    "wind_speed = {} m/s at t = {t} s: {e}",
                    inputs.at(t).wind_speed
                ),
            })?;
        }
        match self.method {
            Method::Rk4 => self.advance_fixed(t_end, inputs, self.system.parameters().solver_step),
            _ if t_end - self.time < self.smallest_adaptive_step(t_end) => {
                // a span below the smallest step the adaptive control may take (h = 5e-324 from
                // a master): one RK4 step of it, stable and exact to rounding there
                self.advance_one_rk4_step(t_end, inputs, false)
            }
            _ if self.snapping() => self.advance_snapping(t_end, inputs),
            _ if self.explicit_by_rate(t_end) => {
                // the accuracy contract's rule by rate (docs/model.md §7.15): a communication
                // step no longer than RK4's stable step is one RK4 step, four evaluations of f
                // and no Newton iteration, unless it snaps a segment slack or taut
                self.advance_one_rk4_step(t_end, inputs, true)
            }
            Method::Dopri5 | Method::TrBdf2 | Method::Esdirk | Method::Bdf2 => {
                self.advance_adaptive(t_end, inputs)
            }
        }
    }

    /// An adaptive integrator's call to `t_end` as one RK4 step of the whole span. The multistep
    /// history does not span it and is dropped; it is saved first only if there is one (a run of
    /// such calls then copies nothing), and a failed call drops it again after the restore.
    /// With `kinks`, a step that snaps a segment slack or taut is integrated again under step
    /// doubling ([`Simulation::advance_through_kinks`]).
    fn advance_one_rk4_step(
        &mut self,
        t_end: f64,
        inputs: &InputSignal,
        kinks: bool,
    ) -> Result<(), ModelError> {
        let had_history = match self.workspace.bdf2_mut() {
            Some(b) if b.has_history() => {
                b.save();
                true
            }
            _ => false,
        };
        let start = self.time;
        let mut result = self.advance_fixed(t_end, inputs, t_end - self.time);
        let snaps = kinks
            && result.is_ok()
            && (self.sharp_gust_blows(start, t_end)
                || self.system.crossed_kink(&self.saved, &self.state));
        if snaps {
            // a segment snapped or a sharp gust blows: the step again, in the snapping regime
            // (docs/model.md §7.15); `saved` holds the state at `start` (advance_fixed)
            self.restore(start);
            self.snapping_until = t_end + kinks::SNAP_HOLD;
            result = self.advance_snapping(t_end, inputs);
        }
        if result.is_ok() || !had_history {
            self.restart_from_current_state();
        }
        result
    }

    /// The smallest step the adaptive control takes on a call to `t_end` (docs/model.md §7.4):
    /// 1e-12 of the larger of the elapsed time and 1 s, and no less than 8 units in the last
    /// place of the time (a step the clock resolves to within 1/8 of itself). The state moves by
    /// the step itself; the clock, which only places the inputs and the wind, rounds to its own
    /// resolution, so late in absolute time (1.2e-7 s at 1e9 s) the floor is that resolution,
    /// not 1e-12·|t| (1e-3 s there, and 64 units, 1.4e-5 s, were still longer than the RK4 steps
    /// of the snapping regime as a slack segment snaps taut under turbulence: a run started at
    /// 1e9 s failed where the same run from 0 went on).
    pub(crate) fn smallest_adaptive_step(&self, t_end: f64) -> f64 {
        let elapsed = (self.time - self.start_time)
            .abs()
            .max((t_end - self.start_time).abs());
        let clock = 8.0 * f64::EPSILON * self.time.abs().max(t_end.abs());
        (1e-12 * elapsed.max(1.0)).max(clock)
    }

    /// Whether the call to `t_end` is an RK4 step under the accuracy contract's rule by rate
    /// (docs/model.md §7.15): the contract holds (`integrator = automatic`), the model knows its
    /// RK4 stability limit, and the span is no longer than that limit and than `solver_step`.
    fn explicit_by_rate(&self, t_end: f64) -> bool {
        if !self.contract {
            return false;
        }
        let span = t_end - self.time;
        let limit = match self.system.explicit_stable_step() {
            Some(stable) => stable.min(self.system.parameters().solver_step),
            None => return false,
        };
        span > 0.0 && span <= limit
    }

    /// [`Simulation::advance`] with RK4 at the fixed step `dt` (`solver_step`, or the whole span
    /// under the rule by rate).
    fn advance_fixed(
        &mut self,
        t_end: f64,
        inputs: &InputSignal,
        dt: f64,
    ) -> Result<(), ModelError> {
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
            self.system.project(&mut self.state);
            self.stats.accepted_steps += 1;
            self.stats.evaluations += 4;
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
            // whatever the communication step (not only when it lasts until t_end); its cheap
            // part at every step.
            let checked = if steps % check_every == 0 && self.time < t_end {
                self.system.check_state(self.time, &self.state)
            } else {
                self.system.check_every_step(self.time, &self.state)
            };
            if let Err(e) = checked {
                self.restore(start);
                return Err(e);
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
        self.invalidate_stages();
        if let Some(b) = self.workspace.bdf2_mut() {
            b.restore_saved();
        }
    }

    /// Outputs at the current time and state, with the inputs of `inputs` at that time.
    pub fn outputs(&mut self, inputs: &InputSignal) -> Outputs {
        let u = inputs.at(self.time);
        self.system.outputs(self.time, &self.state, &u)
    }

    /// The rotors' loads at the current time and state ([`TetherSystem::rotor_loads`]).
    pub fn rotor_loads(&mut self, inputs: &InputSignal) -> [crate::rotor::RotorLoads; 4] {
        let u = inputs.at(self.time);
        self.system.rotor_loads(self.time, &self.state, &u)
    }

    /// Time derivatives of the outputs at the current point, along the model's own state derivative
    /// ẋ = f(t, x, u) and the input rates: a central difference of the output map in the direction
    /// (ẋ, 1, u̇) with a step relative to the solver step. Booleans are reported as 0.
    ///
    /// When an input rate is so large that this step would carry the input by more than
    /// [`INPUT_PROBE`] of its magnitude (a rate of 1e300 would evaluate the model at an input of
    /// 1e294), the input part is differenced on its own with a step scaled down to that bound, and
    /// the two parts are added: the result stays the directional derivative, evaluated where the
    /// model is valid. It may still overflow to ±∞ for an absurd rate; the caller refuses that.
    pub fn output_derivatives(&mut self, inputs: &InputSignal) -> [f64; OUTPUT_COUNT] {
        let t = self.time;
        let n = self.state.len();
        let mut f = vec![0.0; n];
        let u = inputs.at(t);
        self.system.derivative(t, &self.state, &u, &mut f);
        let h = self.system.parameters().solver_step * 1e-3;
        let h_input = input_probe_step(inputs, t, h);
        let plus: Vec<f64> = (0..n).map(|i| self.state[i] + h * f[i]).collect();
        let minus: Vec<f64> = (0..n).map(|i| self.state[i] - h * f[i]).collect();
        let boolean_as_zero = |d: [f64; OUTPUT_COUNT]| {
            std::array::from_fn(|i| if OUTPUTS[i].is_boolean() { 0.0 } else { d[i] })
        };
        if h_input == h {
            let yp = output_array(&self.system.outputs(t + h, &plus, &inputs.at(t + h)));
            let ym = output_array(&self.system.outputs(t - h, &minus, &inputs.at(t - h)));
            return boolean_as_zero(std::array::from_fn(|i| (yp[i] - ym[i]) / (2.0 * h)));
        }
        // The state and time part with the inputs held at u, the input part on its own.
        let yp = output_array(&self.system.outputs(t + h, &plus, &u));
        let ym = output_array(&self.system.outputs(t - h, &minus, &u));
        let up = output_array(&self.system.outputs(t, &self.state, &inputs.at(t + h_input)));
        let um = output_array(&self.system.outputs(t, &self.state, &inputs.at(t - h_input)));
        boolean_as_zero(std::array::from_fn(|i| {
            (yp[i] - ym[i]) / (2.0 * h) + (up[i] - um[i]) / (2.0 * h_input)
        }))
    }
}
