//! The controller as an FMU: [`TetherControllerFmu`] implements [`FmuModel`] over
//! [`crate::law::Controller`].
//!
//! - The settings are checked together at `fmi2ExitInitializationMode` (single ranges by the
//!   shell); the controller starts at the experiment's start time with the initial command.
//! - Inputs are held between communication points (no interpolation: a sampled controller reads
//!   its inputs at the sample instants); the outputs change only inside `fmi2DoStep`.
//! - The gains are tunable: a new value applies from the next sample on.
//! - No input, output or directional derivatives (the model description declares none) and no
//!   settable Boolean: those methods keep the trait's defaults, which the shell never calls.

use crate::law::{Command, Controller, Measurements, Settings};
use crate::variables::{
    build_table, controlled_variable_of, controlled_variable_value, start_measurements,
    ControllerKey, INPUTS, PARAMETERS, REAL_OUTPUTS,
};
use fmi_shell::fmi2::model_description::guid_of;
use fmi_shell::model_interface::{FmuModel, ModelInfo, StepFailure};
use fmi_shell::serialization::{ByteReader, ByteWriter};
use fmi_shell::variables::{key_error, Variable};
use number_text::number;
use std::path::PathBuf;
use std::sync::OnceLock;

/// The facts of the controller FMU for its model description.
pub static INFO: ModelInfo = ModelInfo {
    model_name: "TetherController",
    model_identifier: "TetherController",
    description: "Sampled PI height or top-tension controller with rate damping and anti-windup for the tethered UAV: four rotor speeds",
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
pub const MAX_SAMPLES_PER_CALL: f64 = 1e7;

/// The GUID of the controller's model description.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| guid_of(&INFO, &build_table()))
}

/// One controller instance.
#[derive(Debug, Clone)]
pub struct TetherControllerFmu {
    settings: Settings,
    measurements: Measurements,
    start_time: f64,
    /// `Some` from `fmi2ExitInitializationMode` on.
    controller: Option<Controller>,
}

impl TetherControllerFmu {
    /// The command in force: before initialization ends, the one the current settings start with.
    fn command(&self) -> Command {
        match &self.controller {
            Some(c) => c.output,
            None => Command::initial(&self.settings),
        }
    }
}

impl FmuModel for TetherControllerFmu {
    type Key = ControllerKey;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> Vec<Variable<ControllerKey>> {
        build_table()
    }

    fn instantiate(_resources: Option<PathBuf>) -> Result<Self, String> {
        Ok(TetherControllerFmu {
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
        self.settings.check()?;
        // A warm start (a running state restored in Initialization Mode) brings its controller:
        // it continues (its integral, its pending command, its sample grid) with the gains set
        // since; rebuilding it restarted the integrator. Its fixed settings cannot have changed
        // (the set calls refuse that, docs/model.md §9.11).
        if let Some(running) = self.controller.as_mut() {
            running.settings = self.settings;
            return Ok(());
        }
        self.controller = Some(Controller::new(self.settings, self.start_time));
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
        controller.advance(t_end, &measurements);
        Ok(())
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
                // The shell takes a fixed setting only before initialization, so one arriving
                // with a controller comes after a warm start: it must be the restored one's.
                if let Some(c) = self.controller.as_mut().filter(|_| !PARAMETERS[i].tunable) {
                    let was = *(PARAMETERS[i].field)(&mut c.settings);
                    if was != value {
                        return Err(fixed_after_warm_start(PARAMETERS[i].name, value, was));
                    }
                }
                *(PARAMETERS[i].field)(&mut self.settings) = value;
                // A tunable gain reaches a running controller at its next sample.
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
            ControllerKey::ControlledVariable => {
                Ok(controlled_variable_value(self.settings.controlled))
            }
            _ => Err(key_error(key, "Integer")),
        }
    }

    fn set_integer(&mut self, key: ControllerKey, value: i32) -> Result<(), String> {
        match key {
            ControllerKey::ControlledVariable => {
                let controlled = controlled_variable_of(value).ok_or_else(|| {
                    format!("controlled_variable = {value} is out of range: allowed 1 (height), 2 (tension)")
                })?;
                if let Some(c) = self.controller.as_ref() {
                    if c.settings.controlled != controlled {
                        return Err(fixed_after_warm_start(
                            "controlled_variable",
                            f64::from(value),
                            f64::from(controlled_variable_value(c.settings.controlled)),
                        ));
                    }
                }
                self.settings.controlled = controlled;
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

    /// Layout (little-endian, after the shell's header): the settings (i32 controlled variable,
    /// one f64 per [`PARAMETERS`] row), the four f64 measurements, f64 start time, then bool
    /// has-controller and, if so: u64 next sample, f64 integral, bool + f64 previous measurement,
    /// bool + u64 + command pending, and the command in force.
    fn serialize(&self, out: &mut ByteWriter) {
        let mut settings = self.settings;
        let mut measurements = self.measurements;
        write_settings(out, &mut settings);
        for spec in &INPUTS {
            out.f64(*(spec.field)(&mut measurements));
        }
        out.f64(self.start_time);
        out.bool(self.controller.is_some());
        if let Some(c) = &self.controller {
            out.u64(c.next_sample);
            out.f64(c.integral);
            out.bool(c.previous_measurement.is_some());
            out.f64(c.previous_measurement.unwrap_or(0.0));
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
            settings.check().map_err(corrupted)?;
            let next_sample = input.u64()?;
            let integral = input.finite_f64("integral")?;
            let has_previous = input.bool()?;
            let previous = input.finite_f64("previous measurement")?;
            let has_pending = input.bool()?;
            let k = input.u64()?;
            let pending = read_command(input, &settings).map_err(corrupted)?;
            let output = read_command(input, &settings).map_err(corrupted)?;
            if has_pending && k.checked_add(1) != Some(next_sample) {
                return Err(corrupted(format!(
                    "pending sample {k} does not precede the next sample {next_sample}"
                )));
            }
            Some(Controller {
                settings,
                start_time,
                next_sample,
                integral,
                previous_measurement: has_previous.then_some(previous),
                pending: has_pending.then_some((k, pending)),
                output,
            })
        } else {
            None
        };
        Ok(TetherControllerFmu {
            settings,
            measurements,
            start_time,
            controller,
        })
    }
}

fn write_settings(out: &mut ByteWriter, settings: &mut Settings) {
    out.u32(controlled_variable_value(settings.controlled) as u32);
    out.u32(PARAMETERS.len() as u32);
    for spec in &PARAMETERS {
        out.f64(*(spec.field)(settings));
    }
}

fn read_settings(input: &mut ByteReader<'_>) -> Result<Settings, String> {
    let controlled = input.u32()?;
    let mut settings = Settings {
        controlled: controlled_variable_of(controlled as i32)
            .ok_or_else(|| format!("controlled_variable = {controlled}"))?,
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

fn write_command(out: &mut ByteWriter, c: &Command) {
    for v in c.rotor_speeds {
        out.f64(v);
    }
    out.f64(c.height_error);
    out.f64(c.tension_error);
    out.f64(c.integral_action);
    out.bool(c.saturated);
}

fn read_command(input: &mut ByteReader<'_>, settings: &Settings) -> Result<Command, String> {
    let mut rotor_speeds = [0.0; 4];
    for v in &mut rotor_speeds {
        *v = input.finite_f64("rotor speed")?;
        if !(settings.rotor_speed_min..=settings.rotor_speed_max).contains(v) {
            return Err(format!("rotor speed {v} rad/s is outside the rotor limits"));
        }
    }
    Ok(Command {
        rotor_speeds,
        height_error: input.finite_f64("height error")?,
        tension_error: input.finite_f64("tension error")?,
        integral_action: input.finite_f64("integral action")?,
        saturated: input.bool()?,
    })
}

/// The refusal of setting the fixed setting `name` to `wanted` after a warm start whose restored
/// controller runs with `running` (docs/model.md §9.11): the set changes nothing, so both ways out
/// work from where the instance stands.
fn fixed_after_warm_start(name: &str, wanted: f64, running: f64) -> String {
    format!(
        "{name} = {wanted} cannot be set now: SetFMUState restored a running controller with \
         {name} = {running}, which is fixed once the controller runs (nothing changed). \
         ExitInitializationMode continues the restored controller; to start a controller with \
         {name} = {wanted}, call Reset (or restore a state saved before initialization) and set \
         it before ExitInitializationMode"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn initialized() -> TetherControllerFmu {
        let mut fmu = TetherControllerFmu::instantiate(None).unwrap();
        fmu.enter_initialization(0.0);
        fmu.exit_initialization().unwrap();
        fmu
    }

    /// 10¹² s at the default 0.01 s sample period would loop 10¹⁴ times: refused at once, and the
    /// controller steps on from where it was.
    #[test]
    fn a_step_of_too_many_samples_is_refused_and_changes_nothing() {
        let mut fmu = initialized();
        let Err(StepFailure::Error(message)) = fmu.do_step(1e12) else {
            panic!("a step of 1e14 samples must be refused");
        };
        assert!(message.contains("1e14 samples"), "{message}");
        assert_eq!(fmu.controller.as_ref().unwrap().next_sample, 0);
        assert_eq!(fmu.do_step(0.05), Ok(()));
        assert_eq!(fmu.controller.as_ref().unwrap().next_sample, 5);
    }

    /// A warm start (issue 29 item 6): a running controller restored in Initialization Mode (the
    /// shell replaces the model with the snapshot's) continues at exit instead of starting anew,
    /// so its commands equal those of the run it was saved from; a changed fixed setting is
    /// refused at its set call naming it, and changes nothing.
    #[test]
    fn a_warm_start_continues_the_restored_controller() {
        let mut run = initialized();
        run.measurements.uav_height = 40.0;
        assert_eq!(run.do_step(0.5), Ok(()));
        let snapshot = run.clone();
        assert_eq!(run.do_step(1.0), Ok(()));
        let mut warm = TetherControllerFmu::instantiate(None).unwrap();
        warm.enter_initialization(0.5);
        warm = snapshot.clone();
        warm.exit_initialization().unwrap();
        assert_eq!(warm.do_step(1.0), Ok(()));
        assert_eq!(warm.command(), run.command());
        assert_eq!(
            warm.controller.as_ref().unwrap().integral,
            run.controller.as_ref().unwrap().integral
        );

        let mut changed = snapshot;
        let index = PARAMETERS
            .iter()
            .position(|spec| spec.name == "sample_period")
            .unwrap();
        let was = changed.settings.sample_period;
        let message = changed
            .set_real(ControllerKey::Parameter(index), 0.02)
            .unwrap_err();
        assert!(message.contains("sample_period = 0.02"), "{message}");
        assert_eq!(changed.settings.sample_period, was, "nothing changed");
        let message = changed
            .set_integer(ControllerKey::ControlledVariable, 2)
            .unwrap_err();
        assert!(message.contains("controlled_variable = 2"), "{message}");
        // the same value is no change, and the restored controller continues
        assert_eq!(
            changed.set_real(ControllerKey::Parameter(index), was),
            Ok(())
        );
        changed.exit_initialization().unwrap();
        assert_eq!(changed.do_step(1.0), Ok(()));
        assert_eq!(changed.command(), run.command());
    }
}
