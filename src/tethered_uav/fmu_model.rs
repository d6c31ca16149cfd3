//! [`TetheredUav`] as an [`FmuModel`]: the lifecycle (initialization, steps), the variables'
//! getters and setters by key, and the entry points of the derivatives and the FMU state, whose
//! bodies are [`super::derivatives`]' and [`super::state`]'s.

use super::{
    check_inputs, operating_point, start_inputs, static_resolution_warning, TetheredUav, INFO,
    MAX_SOLVER_STEPS_PER_CALL,
};
use crate::variables::{build_table, UavKey};
use crate::variables_fmi3::{build_fmi3_table, DEFAULT_CABLE_POINTS};
use fmi_shell::model_interface::{FmuModel, ModelInfo, StepFailure};
use fmi_shell::serialization::{ByteReader, ByteWriter};
use fmi_shell::variables::{key_error, Variable};
use number_text::number;
use std::path::PathBuf;
use tether_model::rotor::RotorEvents;
use tether_model::simulation::VALIDITY_CHECK_INTERVAL;
use tether_model::{Inputs, ModelError, Parameters, TetherSystem, PARAMETERS};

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
            rotor_events: RotorEvents::default(),
            reports: Vec::new(),
        })
    }

    fn enter_initialization(&mut self, start_time: f64) {
        self.initializing = true;
        self.start_time = start_time;
        self.simulation = None;
        self.outputs = None;
        self.rotor_events = RotorEvents::default();
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        self.initializing = false;
        // After a warm start (a running state restored in initialization mode) the restored
        // motion continues: its fixed parameters cannot have changed (set_parameter refuses
        // that), the inputs and tunable parameters set since act on it.
        let _ = self.warning.take(); // a provisional read's warning is not this call's
        self.ensure_built()?;
        self.initialized = true;
        self.note_rotor_events();
        self.warning = static_resolution_warning(&self.params, &operating_point(&self.inputs));
        Ok(())
    }

    fn do_step(&mut self, t_end: f64) -> Result<(), StepFailure> {
        if self.simulation.is_none() {
            return Err(StepFailure::Error("the model is not initialized".into()));
        }
        // Built by exit_initialization: this only pairs it with the inputs over the step.
        let (sim, signal) = self.ensure_built().map_err(StepFailure::Error)?;
        // RK4's work is bounded up front by its fixed steps. An adaptive integrator's step is set
        // by accuracy, not by solver_step, and what bounds its work is the validity check every
        // VALIDITY_CHECK_INTERVAL of simulated time (docs/model.md §7.3), so that is what is
        // counted: a day in one communication step runs, 1e12 s is refused saying why.
        let span = t_end - sim.time();
        let (count, unit) = if sim.method() == tether_model::integrators::Method::Rk4 {
            let solver_step = sim.system().parameters().solver_step;
            (
                span / solver_step,
                format!(
                    "RK4 solver steps of solver_step = {} s (integrator = 1)",
                    number(solver_step)
                ),
            )
        } else {
            (
                span / VALIDITY_CHECK_INTERVAL,
                format!(
                    "checks of the validity domain, one per {VALIDITY_CHECK_INTERVAL} s of \
                     simulated time whatever step the {} integrator takes",
                    sim.method().name()
                ),
            )
        };
        if count.is_nan() || count > MAX_SOLVER_STEPS_PER_CALL {
            return Err(StepFailure::Error(format!(
                "a step to t = {} s would take {} {unit}; at most {} per DoStep call: split it \
                 into several communication steps",
                number(t_end),
                number(count),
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
                self.note_rotor_events();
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

    fn take_reports(&mut self) -> Vec<String> {
        std::mem::take(&mut self.reports)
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
        self.output_derivative_of(key)
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[UavKey],
        knowns: &[UavKey],
        seed: &[f64],
        result: &mut [f64],
    ) -> Result<(), String> {
        self.directional(unknowns, knowns, seed, result)
    }

    /// The layout of [`TetheredUav::write_state`].
    fn serialize(&self, out: &mut ByteWriter) {
        self.write_state(out)
    }

    fn check_structural(&self, restored: &Self) -> Result<(), String> {
        if restored.cable_points != self.cable_points {
            return Err(format!(
                "the state has cable_points = {}, this instance cable_points = {}: the structural \
                 parameter cable_points (the length of cable_x, cable_y) is fixed after \
                 initialization. Restore it in an instance with cable_points = {} (set it before \
                 fmi3ExitInitializationMode), or before initialization",
                restored.cable_points, self.cable_points, restored.cable_points
            ));
        }
        Ok(())
    }

    fn deserialize(input: &mut ByteReader<'_>) -> Result<Self, String> {
        TetheredUav::read_state(input)
    }
}
