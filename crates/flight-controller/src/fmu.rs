//! The controller as an FMU: [`FlightControllerFmu`] implements [`FmuModel`] over
//! [`crate::controller::Controller`]; the FMI part stays thin.
//!
//! - Inputs and parameters are range-checked by the shell at `fmi2SetReal` (a NaN, an infinity or
//!   a value outside the declared range, e.g. a setpoint beyond ±100 km, is refused with
//!   `fmi2Error`, naming the variable, the value and the range, and changes nothing: the FMI 2.0
//!   standard leaves the status of such a call to the FMU, and `fmi2Error` is what the shell
//!   returns for every bad argument).
//! - The attitude is four inputs set one by one, so its unit norm can only be checked when it is
//!   used: `fmi2DoStep` refuses (`fmi2Error`, nothing changed, the instance usable with a
//!   corrected input) a quaternion off the unit sphere by more than
//!   [`crate::law::frames::QUATERNION_NORM_TOLERANCE`].
//! - The settings are checked together at `fmi2ExitInitializationMode`; the gains are tunable (a
//!   new value applies from the next sample on).
//! - Inputs are held between communication points (no interpolation: a sampled controller reads
//!   its inputs at the sample instants); the outputs change only inside `fmi2DoStep`.

use crate::controller::{Command, Controller, Measurements};
use crate::law::pid::PidState;
use crate::settings::Settings;
use crate::variables::{build_table, start_measurements, ControllerKey, INPUTS};
use crate::variables::{integrator_start_of, integrator_start_value};
use crate::variables::{PARAMETERS, REAL_OUTPUTS};
use fmi_shell::fmi2::model_description::guid_of;
use fmi_shell::model_interface::{FmuModel, ModelInfo, StepFailure};
use fmi_shell::serialization::{ByteReader, ByteWriter};
use fmi_shell::variables::{key_error, Variable};
use number_text::number;
use std::path::PathBuf;
use std::sync::OnceLock;

/// The facts of the controller FMU for its model description.
pub static INFO: ModelInfo = ModelInfo {
    model_name: "FlightController",
    model_identifier: "FlightController",
    description: "Cascaded multirotor position controller for the rigid-body tethered UAV: position P, velocity PID, thrust vector, quaternion attitude P, body-rate PID, quad-X mixer; four rotor speeds",
    version: env!("CARGO_PKG_VERSION"),
    default_start_time: 0.0,
    default_stop_time: 60.0,
    default_step_size: 0.01,
    default_tolerance: None,
    can_interpolate_inputs: false,
    max_output_derivative_order: 0,
    provides_directional_derivative: false,
};

/// The most samples one `fmi2DoStep` may take (about a second of CPU time), so that a huge
/// communication step or a tiny sample period is refused instead of hanging the master.
pub const MAX_SAMPLES_PER_CALL: f64 = 1e6;

/// The GUID of the controller's model description.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| guid_of(&INFO, &build_table()))
}

/// One controller instance.
#[derive(Debug, Clone)]
pub struct FlightControllerFmu {
    settings: Settings,
    measurements: Measurements,
    start_time: f64,
    /// `Some` from `fmi2ExitInitializationMode` on.
    controller: Option<Controller>,
}

impl FlightControllerFmu {
    /// The command in force: before initialization ends, the one the current settings start with.
    fn command(&self) -> Command {
        match &self.controller {
            Some(c) => c.output,
            None => Command::initial(&self.settings),
        }
    }
}

impl FmuModel for FlightControllerFmu {
    type Key = ControllerKey;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> Vec<Variable<ControllerKey>> {
        build_table()
    }

    fn instantiate(_resources: Option<PathBuf>) -> Result<Self, String> {
        Ok(FlightControllerFmu {
            settings: Settings::default(),
            measurements: start_measurements(),
            start_time: 0.0,
            controller: None,
        })
    }

    fn enter_initialization(&mut self, start_time: f64) {
        self.start_time = start_time;
        self.controller = None;
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        let controller =
            Controller::new(self.settings, self.start_time).map_err(|e| e.to_string())?;
        self.controller = Some(controller);
        Ok(())
    }

    fn do_step(&mut self, t_end: f64) -> Result<(), StepFailure> {
        let measurements = self.measurements;
        let Some(controller) = self.controller.as_mut() else {
            return Err(StepFailure::Error(
                "the controller is not initialized".into(),
            ));
        };
        let period = controller.settings.sample_period;
        let samples = (t_end - controller.sample_time(controller.next_sample)) / period;
        if samples.is_nan() || samples > MAX_SAMPLES_PER_CALL {
            return Err(StepFailure::Error(format!(
                "a step to t = {} s would take {} samples of {} s; at most {} per DoStep call (split it into several communication steps)",
                number(t_end),
                number(samples),
                number(period),
                number(MAX_SAMPLES_PER_CALL)
            )));
        }
        controller
            .advance(t_end, &measurements)
            .map_err(StepFailure::Error)
    }

    fn get_real(&mut self, key: ControllerKey) -> Result<f64, String> {
        match key {
            ControllerKey::Input(i) => Ok(*(INPUTS[i].field)(&mut self.measurements)),
            ControllerKey::Output(i) => Ok((REAL_OUTPUTS[i].get)(&self.command())),
            ControllerKey::Parameter(i) => Ok(*(PARAMETERS[i].field)(&mut self.settings)),
            _ => Err(key_error(key, "Real")),
        }
    }

    fn set_real(&mut self, key: ControllerKey, value: f64) -> Result<(), String> {
        match key {
            ControllerKey::Input(i) => *(INPUTS[i].field)(&mut self.measurements) = value,
            ControllerKey::Parameter(i) => {
                *(PARAMETERS[i].field)(&mut self.settings) = value;
                // A tunable gain reaches a running controller at its next sample (the shell lets
                // only tunable parameters through after initialization).
                if let Some(c) = self.controller.as_mut() {
                    c.settings = self.settings;
                }
            }
            _ => return Err(key_error(key, "settable Real")),
        }
        Ok(())
    }

    fn get_integer(&mut self, key: ControllerKey) -> Result<i32, String> {
        match key {
            ControllerKey::IntegratorStart => {
                Ok(integrator_start_value(self.settings.bumpless_start))
            }
            _ => Err(key_error(key, "Integer")),
        }
    }

    fn set_integer(&mut self, key: ControllerKey, value: i32) -> Result<(), String> {
        match key {
            ControllerKey::IntegratorStart => {
                self.settings.bumpless_start = integrator_start_of(value).ok_or_else(|| {
                    format!(
                        "integrator_start = {value} is out of range: allowed 1 (command), 2 (zero)"
                    )
                })?;
                Ok(())
            }
            _ => Err(key_error(key, "Integer")),
        }
    }

    fn get_boolean(&mut self, key: ControllerKey) -> Result<bool, String> {
        match key {
            ControllerKey::Saturated => Ok(self.command().saturated),
            _ => Err(key_error(key, "Boolean")),
        }
    }

    /// Layout (little-endian, after the shell's header): u32 `integrator_start`, u32 count and one
    /// f64 per [`PARAMETERS`] row, one f64 per [`INPUTS`] row, f64 start time, bool has-controller and, if so: u64 next
    /// sample, the six PID states (f64 integral, f64 filtered rate, bool + f64 previous), bool +
    /// u64 + command pending, and the command in force.
    fn serialize(&self, out: &mut ByteWriter) {
        let (mut settings, mut measurements) = (self.settings, self.measurements);
        out.u32(integrator_start_value(settings.bumpless_start) as u32);
        out.u32(PARAMETERS.len() as u32);
        for spec in &PARAMETERS {
            out.f64(*(spec.field)(&mut settings));
        }
        for spec in &INPUTS {
            out.f64(*(spec.field)(&mut measurements));
        }
        out.f64(self.start_time);
        out.bool(self.controller.is_some());
        if let Some(c) = &self.controller {
            out.u64(c.next_sample);
            for state in c.velocity.iter().chain(&c.rate) {
                out.f64(state.integral);
                out.f64(state.filtered_rate);
                out.bool(state.previous.is_some());
                out.f64(state.previous.unwrap_or(0.0));
            }
            out.bool(c.pending.is_some());
            let (k, pending) = c.pending.unwrap_or((0, c.output));
            out.u64(k);
            write_command(out, &pending);
            write_command(out, &c.output);
        }
    }

    fn deserialize(input: &mut ByteReader<'_>) -> Result<Self, String> {
        let corrupted = |e: String| format!("serialized FMU state corrupted: {e}");
        let settings = read_settings(input).map_err(corrupted)?;
        let mut measurements = start_measurements();
        for spec in &INPUTS {
            let v = input.finite_f64(spec.name)?;
            if !(spec.min..=spec.max).contains(&v) {
                return Err(corrupted(format!(
                    "{} = {v} is outside [{}, {}]",
                    spec.name, spec.min, spec.max
                )));
            }
            *(spec.field)(&mut measurements) = v;
        }
        let start_time = input.finite_f64("start time")?;
        let controller = if input.bool()? {
            let mut c =
                Controller::new(settings, start_time).map_err(|e| corrupted(e.to_string()))?;
            c.next_sample = input.u64()?;
            for state in c.velocity.iter_mut().chain(c.rate.iter_mut()) {
                *state = read_pid_state(input)?;
            }
            let has_pending = input.bool()?;
            let k = input.u64()?;
            let pending = read_command(input, &settings).map_err(corrupted)?;
            c.output = read_command(input, &settings).map_err(corrupted)?;
            if has_pending && k.checked_add(1) != Some(c.next_sample) {
                return Err(corrupted(format!(
                    "pending sample {k} does not precede the next sample {}",
                    c.next_sample
                )));
            }
            c.pending = has_pending.then_some((k, pending));
            Some(c)
        } else {
            None
        };
        Ok(FlightControllerFmu {
            settings,
            measurements,
            start_time,
            controller,
        })
    }
}

fn read_settings(input: &mut ByteReader<'_>) -> Result<Settings, String> {
    let start = input.u32()?;
    let mut settings = Settings {
        bumpless_start: integrator_start_of(start as i32)
            .ok_or_else(|| format!("integrator_start = {start}"))?,
        ..Settings::default()
    };
    let count = input.u32()? as usize;
    if count != PARAMETERS.len() {
        return Err(format!(
            "{count} parameters, this FMU has {}",
            PARAMETERS.len()
        ));
    }
    for spec in &PARAMETERS {
        let v = input.finite_f64(spec.name)?;
        let low_ok = if spec.min_exclusive {
            v > spec.min
        } else {
            v >= spec.min
        };
        if !low_ok || v > spec.max {
            return Err(format!("{} = {v} is out of range", spec.name));
        }
        *(spec.field)(&mut settings) = v;
    }
    Ok(settings)
}

fn read_pid_state(input: &mut ByteReader<'_>) -> Result<PidState, String> {
    let integral = input.finite_f64("integral")?;
    let filtered_rate = input.finite_f64("filtered rate")?;
    let has_previous = input.bool()?;
    let previous = input.finite_f64("previous measurement")?;
    Ok(PidState {
        integral,
        filtered_rate,
        previous: has_previous.then_some(previous),
    })
}

fn write_command(out: &mut ByteWriter, c: &Command) {
    for v in c.rotor_speeds {
        out.f64(v);
    }
    out.f64(c.collective_thrust);
    out.f64(c.tilt_setpoint);
    out.bool(c.saturated);
}

fn read_command(input: &mut ByteReader<'_>, settings: &Settings) -> Result<Command, String> {
    let mut rotor_speeds = [0.0; 4];
    let [w_min, w_max] = settings.rotor_speed_range;
    for v in &mut rotor_speeds {
        *v = input.finite_f64("rotor speed")?;
        if !(w_min..=w_max).contains(v) {
            return Err(format!("rotor speed {v} rad/s is outside the rotor limits"));
        }
    }
    Ok(Command {
        rotor_speeds,
        collective_thrust: input.finite_f64("collective thrust")?,
        tilt_setpoint: input.finite_f64("tilt setpoint")?,
        saturated: input.bool()?,
    })
}
