//! The tethered UAV as an FMU: [`TetheredUav`] implements [`FmuModel`] over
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

use crate::variables::{build_table, UavKey, STATICS};
use crate::variables_fmi3::{build_fmi3_table, DEFAULT_CABLE_POINTS, MAX_CABLE_POINTS};
use fmi_shell::fmi2::model_description::guid_of;
use fmi_shell::model_interface::{FmuModel, ModelInfo, StepFailure};
use fmi_shell::serialization::{ByteReader, ByteWriter};
use fmi_shell::variables::{key_error, Variable};
use number_text::number;
use std::path::PathBuf;
use std::sync::OnceLock;
use tether_model::{
    build_simulation, output_array, InputSignal, Inputs, ModelError, OperatingPoint, Parameters,
    TetherSimulation, TetherSystem, OUTPUTS, OUTPUT_COUNT, PARAMETERS,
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
}

fn operating_point(u: &Inputs) -> OperatingPoint {
    OperatingPoint {
        wind_speed: u.wind_speed,
        rotor_speeds: u.rotor_speeds,
        wind_direction: u.wind_direction,
    }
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
        let mut changed = self.params.clone();
        PARAMETERS[index]
            .apply(&mut changed, value)
            .map_err(|e| e.to_string())?;
        // Before initialization parameters may pass through combinations on the way to the final
        // one (checked at fmi2ExitInitializationMode); a tunable change during the run must keep
        // the gust resolved by the solver step on its own. A fixed parameter changes only in
        // initialization mode (also after a warm start from a restored state, when the instance
        // is already initialized) and is checked at its exit.
        if self.initialized && PARAMETERS[index].tunable {
            tether_model::validity::check_gust_resolution(&changed).map_err(|e| e.to_string())?;
        }
        self.params = changed;
        if let Some((sim, _)) = self.simulation.as_mut().filter(|_| self.initialized) {
            sim.system_mut().set_tunable(&self.params);
            sim.restart_from_current_state();
        }
        self.invalidate();
        Ok(())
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

/// The refusal of a fixed parameter that differs between the restored simulation `running` and
/// the values set since (`set`), naming the first such parameter; `None` when none differs.
fn changed_fixed_parameter(running: &Parameters, set: &Parameters) -> Option<String> {
    let spec = PARAMETERS
        .iter()
        .find(|spec| !spec.tunable && (spec.get)(running) != (spec.get)(set))?;
    Some(format!(
        "{} = {} was set after SetFMUState restored a running state with {} = {}: the restored \
         motion belongs to the old value, so the new one cannot apply to it. To start from the \
         static state with the new value, call Reset (or restore a state saved before \
         initialization) and set it before ExitInitializationMode; to continue the restored \
         motion, set {} back to {}",
        spec.name,
        number((spec.get)(set)),
        spec.name,
        number((spec.get)(running)),
        spec.name,
        number((spec.get)(running)),
    ))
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

impl FmuModel for TetheredUav {
    type Key = UavKey;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> Vec<Variable<UavKey>> {
        build_table()
    }

    fn instantiate(_resources: Option<PathBuf>) -> Result<Self, String> {
        Ok(TetheredUav {
            params: Parameters::default(),
            inputs: start_inputs(),
            input_rates: Inputs::default(),
            start_time: 0.0,
            initialized: false,
            initializing: false,
            simulation: None,
            outputs: None,
            cable_points: DEFAULT_CABLE_POINTS,
            warning: None,
        })
    }

    fn enter_initialization(&mut self, start_time: f64) {
        self.initializing = true;
        self.start_time = start_time;
        self.simulation = None;
        self.outputs = None;
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        self.initializing = false;
        // After a warm start (a running state restored in initialization mode) the restored
        // motion belongs to the fixed parameters it was computed with: a changed one would
        // silently not apply, so it is refused with the way that does apply it.
        if let Some((sim, _)) = self.simulation.as_ref().filter(|_| self.initialized) {
            if let Some(message) = changed_fixed_parameter(sim.system().parameters(), &self.params)
            {
                return Err(message);
            }
        }
        self.ensure_built()?;
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, t_end: f64) -> Result<(), StepFailure> {
        if self.simulation.is_none() {
            return Err(StepFailure::Error("the model is not initialized".into()));
        }
        // Built by exit_initialization: this only pairs it with the inputs over the step.
        let (sim, signal) = self.ensure_built().map_err(StepFailure::Error)?;
        let solver_step = sim.system().parameters().solver_step;
        let solver_steps = (t_end - sim.time()) / solver_step;
        if solver_steps.is_nan() || solver_steps > MAX_SOLVER_STEPS_PER_CALL {
            return Err(StepFailure::Error(format!(
                "a step to t = {} s would take {} solver steps of {} s; at most {} per DoStep call (split it into several communication steps)",
                number(t_end),
                number(solver_steps),
                number(solver_step),
                number(MAX_SOLVER_STEPS_PER_CALL)
            )));
        }
        // Input interpolation must not carry an input outside its declared range during the step:
        // the step is refused (a shorter one may be fine), the state untouched.
        if let Err(e) = check_inputs(&signal.at(t_end)) {
            return Err(StepFailure::Discard(format!(
                "the input derivatives would take the inputs out of range by t = {t_end} s: {e}"
            )));
        }
        let advanced = sim.advance(t_end, &signal);
        self.outputs = None;
        match advanced {
            Ok(()) => {
                self.inputs = signal.at(t_end);
                Ok(())
            }
            Err(e @ (ModelError::NonFinite { .. } | ModelError::OutOfDomain { .. })) => {
                Err(StepFailure::Discard(e.to_string()))
            }
            Err(e) => Err(StepFailure::Error(e.to_string())),
        }
    }

    fn get_real(&mut self, key: UavKey) -> Result<f64, String> {
        match key {
            UavKey::Input(i) => Ok(self.inputs.to_array()[i]),
            UavKey::Output(i) => Ok(self.output_values()?[i]),
            UavKey::Parameter(i) => Ok((PARAMETERS[i].get)(&self.params)),
            UavKey::Static(i) => self.static_value(i),
            UavKey::CablePoints | UavKey::CableShape(_) => Err(key_error(key, "scalar Real")),
        }
    }

    fn take_warning(&mut self) -> Option<String> {
        self.warning.take()
    }

    fn set_real(&mut self, key: UavKey, value: f64) -> Result<(), String> {
        match key {
            UavKey::Input(i) => {
                let mut u = self.inputs.to_array();
                u[i] = value;
                self.inputs = Inputs::from_array(u);
                self.invalidate();
                Ok(())
            }
            UavKey::Parameter(i) => self.set_parameter(i, value),
            _ => Err(key_error(key, "settable Real")),
        }
    }

    fn get_integer(&mut self, key: UavKey) -> Result<i32, String> {
        match key {
            UavKey::Parameter(i) => Ok((PARAMETERS[i].get)(&self.params) as i32),
            _ => Err(key_error(key, "Integer")),
        }
    }

    fn set_integer(&mut self, key: UavKey, value: i32) -> Result<(), String> {
        match key {
            UavKey::Parameter(i) => self.set_parameter(i, value as f64),
            _ => Err(key_error(key, "Integer")),
        }
    }

    fn get_boolean(&mut self, key: UavKey) -> Result<bool, String> {
        match key {
            UavKey::Output(i) => Ok(self.output_values()?[i] != 0.0),
            UavKey::Parameter(i) => Ok((PARAMETERS[i].get)(&self.params) != 0.0),
            UavKey::Static(i) => Ok(self.static_value(i)? != 0.0),
            _ => Err(key_error(key, "Boolean")),
        }
    }

    fn set_boolean(&mut self, key: UavKey, value: bool) -> Result<(), String> {
        match key {
            UavKey::Parameter(i) => self.set_parameter(i, if value { 1.0 } else { 0.0 }),
            _ => Err(key_error(key, "Boolean")),
        }
    }

    fn fmi3_variables() -> Vec<Variable<UavKey>> {
        build_fmi3_table()
    }

    fn get_uint64(&mut self, key: UavKey) -> Result<u64, String> {
        match key {
            UavKey::CablePoints => Ok(self.cable_points),
            _ => Err(key_error(key, "UInt64")),
        }
    }

    fn set_uint64(&mut self, key: UavKey, value: u64) -> Result<(), String> {
        match key {
            UavKey::CablePoints => {
                self.cable_points = value;
                Ok(())
            }
            _ => Err(key_error(key, "UInt64")),
        }
    }

    fn get_real_array(&mut self, key: UavKey) -> Result<Vec<f64>, String> {
        let UavKey::CableShape(axis) = key else {
            return Err(key_error(key, "array"));
        };
        let points = self.cable_points as usize;
        if let Some(provisional) = self.provisional()? {
            return Ok(provisional.map_or(vec![0.0; points], |sim| {
                let shape = sim.system().cable_shape(sim.state(), points);
                shape.iter().map(|p| p[axis]).collect()
            }));
        }
        let (sim, _) = self.ensure_built()?;
        let shape = sim.system().cable_shape_3d(sim.state(), points);
        Ok(shape.iter().map(|p| p[axis]).collect())
    }

    fn set_input_derivative(&mut self, key: UavKey, value: f64) -> Result<(), String> {
        let UavKey::Input(i) = key else {
            return Err(key_error(key, "input"));
        };
        let mut r = self.input_rates.to_array();
        r[i] = value;
        self.input_rates = Inputs::from_array(r);
        self.outputs = None;
        Ok(())
    }

    fn output_derivative(&mut self, key: UavKey) -> Result<f64, String> {
        let UavKey::Output(i) = key else {
            return Err(key_error(key, "output"));
        };
        let (sim, signal) = self.ensure_built()?;
        let derivative = sim.output_derivatives(&signal)[i];
        if derivative.is_finite() {
            return Ok(derivative);
        }
        // Unreachable with the shell's bound on input rates; refused rather than returned.
        Err(format!(
            "the derivative of {} is not finite ({derivative}) with the input rates {:?}: set smaller input derivatives",
            OUTPUTS[i].name,
            self.input_rates.to_array()
        ))
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[UavKey],
        knowns: &[UavKey],
        seed: &[f64],
        result: &mut [f64],
    ) -> Result<(), String> {
        let (_, signal) = self.ensure_built()?;
        let u0 = signal.at(signal.t0).to_array();
        let mut columns = Vec::with_capacity(knowns.len());
        for known in knowns {
            let UavKey::Input(j) = *known else {
                return Err(key_error(*known, "input"));
            };
            let h = 1e-3 * u0[j].abs().max(1.0);
            let mut central = |h: f64| -> Result<[f64; OUTPUT_COUNT], String> {
                let (mut up, mut um) = (u0, u0);
                up[j] += h;
                um[j] -= h;
                let yp = self.outputs_at(&Inputs::from_array(up))?;
                let ym = self.outputs_at(&Inputs::from_array(um))?;
                Ok(std::array::from_fn(|i| (yp[i] - ym[i]) / (2.0 * h)))
            };
            let coarse = central(h)?;
            let fine = central(0.5 * h)?;
            let column: [f64; OUTPUT_COUNT] =
                std::array::from_fn(|i| (4.0 * fine[i] - coarse[i]) / 3.0);
            columns.push(column);
        }
        for (out, unknown) in result.iter_mut().zip(unknowns) {
            let UavKey::Output(i) = *unknown else {
                return Err(key_error(*unknown, "output"));
            };
            *out = columns.iter().zip(seed).map(|(c, s)| c[i] * s).sum::<f64>();
        }
        Ok(())
    }

    /// Layout (little-endian, after the shell's header and fields): u32 parameter count, one f64 per
    /// [`PARAMETERS`] entry; the f64 inputs ([`Inputs::COUNT`]); their f64 derivatives; f64 start
    /// time; bool initialized; bool initializing; bool has-simulation, and if so: 6 f64
    /// operating point (wind, 4 rotor speeds, wind direction) of the static
    /// equilibrium, f64 time, u64 state length and the f64 state, u64 length and the f64 integrator
    /// state ([`TetherSimulation::integrator_state`]: step size, error memory, Jacobian); then u64
    /// `cable_points` (FMI 3.0's structural parameter). Deserialization recomputes the static
    /// equilibrium from the parameters and operating point and then sets the state, checking every
    /// value. The turbulence (docs/model.md §14.3) is a pure function of its seed, the parameters
    /// and the time, all of which are here: the restored instance regenerates the same wind from
    /// them.
    fn serialize(&self, out: &mut ByteWriter) {
        out.u32(PARAMETERS.len() as u32);
        for spec in PARAMETERS {
            out.f64((spec.get)(&self.params));
        }
        for v in self.inputs.to_array() {
            out.f64(v);
        }
        for v in self.input_rates.to_array() {
            out.f64(v);
        }
        out.f64(self.start_time);
        out.bool(self.initialized);
        out.bool(self.initializing);
        out.bool(self.simulation.is_some());
        if let Some((sim, op)) = &self.simulation {
            out.f64(op.wind_speed);
            for v in op.rotor_speeds {
                out.f64(v);
            }
            out.f64(op.wind_direction);
            out.f64(sim.time());
            out.f64_slice(sim.state());
            out.f64_slice(&sim.integrator_state());
        }
        out.u64(self.cable_points);
    }

    fn deserialize(input: &mut ByteReader<'_>) -> Result<Self, String> {
        let count = input.u32()? as usize;
        if count != PARAMETERS.len() {
            return Err(format!(
                "serialized FMU state has {count} parameters, this FMU has {}",
                PARAMETERS.len()
            ));
        }
        let mut params = Parameters::default();
        for spec in PARAMETERS {
            let v = input.f64()?;
            spec.apply(&mut params, v)
                .map_err(|e| format!("serialized FMU state corrupted: {e}"))?;
        }
        let mut read_inputs = |what: &str| -> Result<[f64; Inputs::COUNT], String> {
            let mut a = [0.0; Inputs::COUNT];
            for x in &mut a {
                *x = input.finite_f64(what)?;
            }
            Ok(a)
        };
        let inputs = Inputs::from_array(read_inputs("input")?);
        check_inputs(&inputs).map_err(|e| format!("serialized FMU state corrupted: {e}"))?;
        let input_rates = Inputs::from_array(read_inputs("input derivative")?);
        let start_time = input.finite_f64("start time")?;
        let initialized = input.bool()?;
        let initializing = input.bool()?;
        let simulation = if input.bool()? {
            let mut op = [0.0; 6];
            for x in &mut op {
                *x = input.finite_f64("operating point")?;
            }
            let op = OperatingPoint {
                wind_speed: op[0],
                rotor_speeds: [op[1], op[2], op[3], op[4]],
                wind_direction: op[5],
            };
            let time = input.finite_f64("time")?;
            let state = input.f64_vec()?;
            let mut sim = build_simulation(&params, &op, start_time)
                .map_err(|e| format!("serialized FMU state: {e}"))?;
            sim.set_state(time, &state)
                .map_err(|e| format!("serialized FMU state: {e}"))?;
            let integrator = input.f64_vec()?;
            sim.set_integrator_state(&integrator)
                .map_err(|e| format!("serialized FMU state: {e}"))?;
            Some((sim, op))
        } else {
            None
        };
        let cable_points = input.u64()?;
        if !(2..=MAX_CABLE_POINTS).contains(&cable_points) {
            return Err(format!(
                "serialized FMU state corrupted: cable_points = {cable_points}"
            ));
        }
        if initialized && simulation.is_none() {
            return Err("serialized FMU state corrupted: initialized without a simulation".into());
        }
        Ok(TetheredUav {
            params,
            inputs,
            input_rates,
            start_time,
            initialized,
            initializing,
            simulation,
            outputs: None,
            cable_points,
            warning: None,
        })
    }
}
