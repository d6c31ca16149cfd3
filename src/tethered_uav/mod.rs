//! The tethered UAV as an FMU: [`TetheredUav`] implements [`fmi_shell::FmuModel`] over
//! [`tether_model::build_simulation`] / [`TetherSimulation`].
//!
//! - The static equilibrium is computed from the parameters and the inputs set by
//!   `fmi2ExitInitializationMode` (or earlier, on demand, when an output or calculated parameter is
//!   read in initialization mode; any later change of a parameter or input recomputes it).
//! - Inputs are interpolated linearly within a step with the derivatives of
//!   `fmi2SetRealInputDerivatives`: u(t) = u(t0) + u'(t0)(t − t0). After the step the inputs hold
//!   u(t0 + h) and the derivatives stay until the master sets new ones.
//! - Output derivatives come from the model's own state derivative
//!   ([`tether_model::Simulation::output_derivatives`]).
//! - Directional derivatives ∂outputs/∂inputs at the current state are a Richardson-extrapolated
//!   central difference of the output map with the state held fixed (error O(h⁴), h = 10⁻³·max(1, |u|)).
//!
//! By concern: this module holds the instance (its parameters, inputs and simulation, built on
//! demand and rebuilt when a value changes; the provisional values of initialization; the rotor
//! reports); [`fmu_model`] the [`fmi_shell::FmuModel`] lifecycle and the getters and setters by
//! key; `derivatives` the output and directional derivatives; `state` the FMU state's layout.

mod derivatives;
mod fmu_model;
mod state;

use crate::variables::{build_table, STATICS};
use fmi_shell::fmi2::model_description::guid_of;
use fmi_shell::model_interface::ModelInfo;
use number_text::number;
use std::sync::OnceLock;
use tether_model::{
    build_simulation, output_array, rotor::RotorEvents, InputSignal, Inputs, OperatingPoint,
    ParamSpec, Parameters, RotorModel, TetherSimulation, TetherSystem, OUTPUT_COUNT, PARAMETERS,
};

/// The facts of the tethered-UAV FMU for its model description.
pub static INFO: ModelInfo = ModelInfo {
    model_name: "TetheredUAV",
    model_identifier: "TetheredUAV",
    description:
        "Tethered quadrotor UAV in transient wind: lumped-mass or Galerkin tether, 1-cos gust",
    version: env!("CARGO_PKG_VERSION"),
    default_start_time: 0.0,
    default_stop_time: 120.0,
    default_step_size: 0.01,
    // the default of relative_tolerance, which the adaptive integrators use (the master's
    // fmi2SetupExperiment tolerance is not taken over: the parameter is the one setting)
    default_tolerance: Some(tether_model::params::DEFAULT_RELATIVE_TOLERANCE),
    can_interpolate_inputs: true,
    max_output_derivative_order: 1,
    provides_directional_derivative: true,
};

/// The most steps of `solver_step` one `fmi2DoStep` may span (seconds to minutes of CPU time), so that a
/// huge communication step is refused instead of hanging the master.
pub const MAX_SOLVER_STEPS_PER_CALL: f64 = 1e7;

/// One tethered-UAV model instance: parameters, inputs and (once built) the simulation.
#[derive(Debug, Clone)]
pub struct TetheredUav {
    params: Parameters,
    inputs: Inputs,
    input_rates: Inputs,
    start_time: f64,
    initialized: bool,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode: the only time values
    /// may be given provisionally ([`TetheredUav::provisional`]).
    initializing: bool,
    /// The simulation with the operating point its static equilibrium was computed at.
    simulation: Option<(TetherSimulation, OperatingPoint)>,
    outputs: Option<[f64; OUTPUT_COUNT]>,
    /// FMI 3.0's structural parameter `cable_points` (the length of `cable_x`, `cable_y`).
    cable_points: u64,
    /// Why the values the getters just gave are provisional (taken by the shell, which returns
    /// fmi2Warning with it); not part of the FMU state.
    warning: Option<String>,
    /// Which rotor conditions (stall, windmill) this run has reported (docs/model.md §16.7): each
    /// once per rotor and run; part of the FMU state, so a restored state reports what the run had
    /// not reported at its time.
    rotor_events: RotorEvents,
    /// The reports of the call in progress, taken by the shell, which logs them.
    reports: Vec<String>,
}

fn operating_point(u: &Inputs) -> OperatingPoint {
    OperatingPoint {
        wind_speed: u.wind_speed,
        rotor_speeds: u.rotor_speeds,
        wind_direction: u.wind_direction,
    }
}

/// The warning about the lumped static state's discretisation error above 1 % (docs/model.md
/// §6.3.3), for the planar lumped model; `None` for the others or when resolved.
fn static_resolution_warning(p: &Parameters, op: &tether_model::OperatingPoint) -> Option<String> {
    if p.tether_model != tether_model::TetherKind::Lumped
        || p.uav_dynamics != tether_model::params::UavDynamics::PointMass
    {
        return None;
    }
    tether_model::lumped::resolution::static_resolution(p, op)?.warning()
}

fn start_inputs() -> Inputs {
    Inputs::defaults()
}

impl TetheredUav {
    /// Builds the simulation from the parameters and current inputs if it is not built yet, and
    /// returns it with the inputs from its current time t0 on: u(t) = u(t0) + u'(t0)(t − t0).
    fn ensure_built(&mut self) -> Result<(&mut TetherSimulation, InputSignal), String> {
        if self.simulation.is_none() {
            let op = operating_point(&self.inputs);
            let sim =
                build_simulation(&self.params, &op, self.start_time).map_err(|e| e.to_string())?;
            self.simulation = Some((sim, op));
        }
        let sim = &mut self.simulation.as_mut().expect("just built").0;
        let signal = InputSignal {
            t0: sim.time(),
            value: self.inputs,
            rate: self.input_rates,
        };
        Ok((sim, signal))
    }

    fn invalidate(&mut self) {
        self.outputs = None;
        if !self.initialized {
            self.simulation = None;
        }
    }

    fn output_values(&mut self) -> Result<[f64; OUTPUT_COUNT], String> {
        if let Some(o) = self.outputs {
            return Ok(o);
        }
        if let Some(provisional) = self.provisional()? {
            let signal = InputSignal {
                t0: self.start_time,
                value: self.inputs,
                rate: self.input_rates,
            };
            return Ok(provisional.map_or([0.0; OUTPUT_COUNT], |mut sim| {
                output_array(&sim.outputs(&signal))
            }));
        }
        let (sim, signal) = self.ensure_built()?;
        let o = output_array(&sim.outputs(&signal));
        self.outputs = Some(o);
        Ok(o)
    }

    fn static_value(&mut self, index: usize) -> Result<f64, String> {
        if let Some(provisional) = self.provisional()? {
            return Ok(provisional.map_or(0.0, |sim| (STATICS[index].get)(sim.system().statics())));
        }
        let (sim, _) = self.ensure_built()?;
        Ok((STATICS[index].get)(sim.system().statics()))
    }

    /// In initialization mode, before the configuration set so far can be built (libcosim reads
    /// every variable before it sets the inputs' start values, docs/model.md §9.12): `Some` with
    /// the simulation of the same configuration with the unphysical-statics gate lifted, or
    /// `Some(None)` if even that has no static state (the values are then 0), and the warning
    /// recorded for the shell. `None` when the configuration builds (or the instance runs): the
    /// caller uses the real simulation; a running instance's error stays an error.
    #[allow(clippy::option_option)]
    fn provisional(&mut self) -> Result<Option<Option<TetherSimulation>>, String> {
        let provisional_allowed = self.initializing && !self.initialized;
        let refusal = match self.ensure_built() {
            Ok(_) => return Ok(None),
            Err(e) if !provisional_allowed => return Err(e),
            Err(e) => e,
        };
        let lifted = Parameters {
            allow_unphysical_statics: true,
            ..self.params.clone()
        };
        let op = operating_point(&self.inputs);
        let sim = build_simulation(&lifted, &op, self.start_time).ok();
        let how = if sim.is_some() {
            "computed with allow_unphysical_statics = 1"
        } else {
            "0, as no static state exists for it"
        };
        self.warning = Some(format!(
            "the values read are provisional ({how}): the configuration set so far is refused: \
             {refusal}. ExitInitializationMode refuses it unless the inputs and parameters set \
             before it make it valid (a master that reads before it sets the inputs' start \
             values, as libcosim does, sets them next)"
        ));
        Ok(Some(sim))
    }

    fn set_parameter(&mut self, index: usize, value: f64) -> Result<(), String> {
        let spec = &PARAMETERS[index];
        let mut changed = self.params.clone();
        spec.apply(&mut changed, value).map_err(|e| e.to_string())?;
        // A value set again changes nothing, so it restarts nothing (a master that sets every
        // parameter again, or a warm start's fixed values, keeps the integrator's history).
        if changed == self.params {
            return Ok(());
        }
        // The shell takes a fixed parameter only before initialization, so one arriving while
        // initialized comes after a warm start (docs/model.md §9.11): it must equal the value the
        // restored motion runs with.
        if let Some((sim, _)) = self.simulation.as_ref().filter(|_| self.initialized) {
            let running = (spec.get)(sim.system().parameters());
            let wanted = (spec.get)(&changed);
            if !spec.tunable && wanted != running {
                return Err(fixed_parameter_after_warm_start(spec, wanted, running));
            }
        }
        // Before initialization parameters may pass through combinations on the way to the final
        // one (checked at fmi2ExitInitializationMode); a tunable change during the run must keep
        // the gust resolved by the solver step on its own. A fixed parameter changes only in
        // initialization mode (also after a warm start from a restored state, when the instance
        // is already initialized) and is checked at its exit.
        if self.initialized && spec.tunable {
            tether_model::validity::check_gust_resolution(&changed).map_err(|e| e.to_string())?;
            // ... and a turned gust on the rigid body only (docs/model.md §15.5)
            changed
                .validate_gust_direction()
                .map_err(|e| e.to_string())?;
        }
        self.params = changed;
        if let Some((sim, _)) = self.simulation.as_mut().filter(|_| self.initialized) {
            sim.system_mut().set_tunable(&self.params);
            sim.restart_from_current_state();
        }
        self.invalidate();
        Ok(())
    }

    /// Notes the rotor conditions at the current communication point (docs/model.md §16.7): a
    /// blade-element rotor that stalls or windmills is reported once per rotor and run, with the
    /// category, the time and the rotor (1…4), through the logger. Eq (16)'s rotors have neither
    /// condition, so nothing is evaluated for them.
    fn note_rotor_events(&mut self) {
        if self.params.rotor_model != RotorModel::BladeElement {
            return;
        }
        let Ok((sim, signal)) = self.ensure_built() else {
            return;
        };
        let t = sim.time();
        let loads = sim.rotor_loads(&signal);
        for (i, l) in loads.iter().enumerate() {
            for event in self.rotor_events.note(t, i, l).into_iter().flatten() {
                self.reports
                    .push(format!("{}: {}", event.category, event.message));
            }
        }
    }

    /// The outputs at the current state for inputs `u` (state and time held fixed).
    fn outputs_at(&mut self, u: &Inputs) -> Result<[f64; OUTPUT_COUNT], String> {
        let (sim, _) = self.ensure_built()?;
        let (t, x) = (sim.time(), sim.state().to_vec());
        Ok(output_array(&sim.system_mut().outputs(t, &x, u)))
    }
}

/// The GUID of the tethered-UAV model description (cached for library users such as tests and the
/// command line; the FMU entry points compute their own per instance).
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| guid_of(&INFO, &build_table()))
}

/// The refusal of setting the fixed parameter `spec` to `wanted` after a warm start whose
/// restored simulation runs with `running` (docs/model.md §9.11): the restored motion belongs to
/// the old value, so the new one could not apply to it. The set is refused and changes nothing,
/// so both ways out the message names work from where the instance stands.
fn fixed_parameter_after_warm_start(spec: &ParamSpec, wanted: f64, running: f64) -> String {
    format!(
        "{name} = {wanted} cannot be set now: SetFMUState restored a running state with {name} = \
         {running}, and the restored motion belongs to that value (nothing changed). \
         ExitInitializationMode continues the restored motion with {name} = {running}; to start \
         from the static state with {name} = {wanted}, call Reset (or restore a state saved \
         before initialization) and set it before ExitInitializationMode",
        name = spec.name,
        wanted = number(wanted),
        running = number(running),
    )
}

/// Checks every input against its declared range ([`tether_model::INPUTS`]).
fn check_inputs(inputs: &Inputs) -> Result<(), String> {
    for (input, v) in tether_model::INPUTS.iter().zip(inputs.to_array()) {
        if !(input.min..=input.max).contains(&v) {
            return Err(format!(
                "{} = {} {} is outside [{}, {}]",
                input.name,
                number(v),
                input.unit,
                number(input.min),
                number(input.max)
            ));
        }
    }
    Ok(())
}
