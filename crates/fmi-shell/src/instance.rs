//! One FMU instance, generic over the model: the lifecycle part of the shell (instantiate, setup,
//! initialization, stepping, status, reset). Variable access is in [`crate::fmi2::access`], FMU
//! states in [`crate::fmu_state`]; the C entry points in the `exports` templates call these
//! through [`crate::boundary`].

use crate::fmi2::types::{fmi2Status, StatusKind};
use crate::logging::{Category, Logger};
use crate::machine_state::MachineState;
use crate::model_interface::{FmuModel, StepFailure};
use crate::variables::Variable;
use number_text::number;
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

/// Marks live instances, so that a stale or foreign pointer is refused rather than used.
pub(crate) const INSTANCE_MAGIC: u64 = 0x544f_4e49_4d46_4932; // "2IFMINOT"

/// Relative tolerance on the master's communication point against the instance's time.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// The result of a call that did not succeed: the status to return and the message to log.
#[derive(Debug, Clone, PartialEq)]
pub struct CallError {
    /// `fmi2Error`, `fmi2Discard` or `fmi2Fatal`.
    pub status: fmi2Status,
    /// What went wrong, for the log.
    pub message: String,
}

impl CallError {
    /// An `fmi2Error`.
    pub fn error(message: impl Into<String>) -> Self {
        CallError {
            status: fmi2Status::fmi2Error,
            message: message.into(),
        }
    }
}

/// The result of a shell operation.
pub type CallResult = Result<fmi2Status, CallError>;

/// Everything an FMU state snapshot holds: the machine state, the times and the model. Owned values
/// only, so a snapshot stays valid whatever happens to the instance.
#[derive(Debug, Clone)]
pub struct Core<M: FmuModel> {
    /// State-machine state.
    pub state: MachineState,
    /// Start time of the experiment.
    pub start_time: f64,
    /// Stop time, if the master defined one.
    pub stop_time: Option<f64>,
    /// Current communication point.
    pub time: f64,
    /// The last communication point reached successfully.
    pub last_successful_time: f64,
    /// Whether the instance asks the master to stop (after a discarded step).
    pub terminated: bool,
    /// The model.
    pub model: M,
}

impl<M: FmuModel> Core<M> {
    fn fresh(model: M) -> Self {
        Core {
            state: MachineState::Instantiated,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            last_successful_time: 0.0,
            terminated: false,
            model,
        }
    }
}

/// A model's variable table with the GUID of its description, built once per instance.
#[derive(Debug)]
pub struct Description<K> {
    /// The variable table.
    pub variables: Vec<Variable<K>>,
    /// The GUID of the model description.
    pub guid: String,
}

impl<K> Description<K> {
    /// Builds the table of model `M` and its GUID.
    pub fn of<M: FmuModel<Key = K>>() -> Self {
        let variables = M::variables();
        let guid = crate::fmi2::model_description::guid_of(M::info(), &variables);
        Description { variables, guid }
    }
}

/// The FMI standard whose instantiation function created an instance: its calls come through that
/// standard's functions only (both fronts share one library and one instance type, so without the
/// tag an FMI 2.0 handle passed to an `fmi3*` function would be served, with the wrong table).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    /// Created by `fmi2Instantiate`.
    Fmi2,
    /// Created by `fmi3InstantiateCoSimulation`.
    Fmi3,
}

impl Standard {
    /// The standard's name and the function that creates its instances, for messages.
    pub fn describe(self) -> &'static str {
        match self {
            Standard::Fmi2 => "an FMI 2.0 instance (from fmi2Instantiate)",
            Standard::Fmi3 => "an FMI 3.0 instance (from fmi3InstantiateCoSimulation)",
        }
    }
    /// The prefix of the functions of the standard.
    pub fn prefix(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmi2",
            Standard::Fmi3 => "fmi3",
        }
    }
}

/// One instance of the FMU of model `M`.
pub struct Instance<M: FmuModel> {
    pub(crate) magic: u64,
    /// The standard it was created by (FMI 2.0 unless [`Instance::for_standard`] says otherwise).
    pub(crate) standard: Standard,
    /// The variable table and GUID (shared, immutable).
    pub description: Arc<Description<M::Key>>,
    /// The master's logger and the debug-logging settings.
    pub logger: Logger,
    pub(crate) resources: Option<PathBuf>,
    /// The snapshotable part.
    pub core: Core<M>,
    /// FMU states handed to the master, keyed by their address (freed with the instance).
    pub(crate) snapshots: HashMap<usize, Box<crate::fmu_state::Snapshot>>,
}

impl<M: FmuModel> Instance<M> {
    /// A fresh instance of `model` (the checks of `fmi2Instantiate` are done by the caller).
    pub fn new(
        description: Arc<Description<M::Key>>,
        logger: Logger,
        resources: Option<PathBuf>,
        model: M,
    ) -> Self {
        Instance {
            magic: INSTANCE_MAGIC,
            standard: Standard::Fmi2,
            description,
            logger,
            resources,
            core: Core::fresh(model),
            snapshots: HashMap::new(),
        }
    }

    /// The instance tagged as created by `standard`'s instantiation function.
    pub fn for_standard(mut self, standard: Standard) -> Self {
        self.standard = standard;
        self
    }

    /// The standard the instance was created by.
    pub fn standard(&self) -> Standard {
        self.standard
    }

    /// The current state-machine state.
    pub fn state(&self) -> MachineState {
        self.core.state
    }

    /// Logs a lifecycle event (only with debug logging on).
    pub fn event(&self, message: &str) {
        self.logger
            .log(fmi2Status::fmi2OK, Category::Events, message);
    }

    /// Logs the model's reports of the call just completed ([`FmuModel::take_reports`]): always
    /// (a warning category), the call itself having succeeded.
    fn log_reports(&mut self) {
        for message in self.core.model.take_reports() {
            self.logger
                .log(fmi2Status::fmi2Warning, Category::StatusWarning, &message);
        }
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        start_time: f64,
        stop_time_defined: bool,
        stop_time: f64,
    ) -> CallResult {
        if !start_time.is_finite() {
            return Err(CallError::error(format!(
                "startTime = {} is not finite",
                number(start_time)
            )));
        }
        let stop = if stop_time_defined {
            if !(stop_time.is_finite() && stop_time >= start_time) {
                return Err(CallError::error(format!(
                    "stopTime = {} must be finite and >= startTime = {}",
                    number(stop_time),
                    number(start_time)
                )));
            }
            Some(stop_time)
        } else {
            None
        };
        self.core.start_time = start_time;
        self.core.stop_time = stop;
        self.core.time = start_time;
        self.core.last_successful_time = start_time;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization(&mut self) -> CallResult {
        self.core.model.enter_initialization(self.core.start_time);
        self.core.state = MachineState::InitializationMode;
        self.event("entered initialization mode");
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2ExitInitializationMode`: the model computes its initial state; a failure is an error
    /// of the instance (state `Error`; `fmi2Reset` starts over); a warning the model leaves about
    /// the initialized configuration is returned as fmi2Warning (the instance runs).
    pub fn exit_initialization(&mut self) -> CallResult {
        match self.core.model.exit_initialization() {
            Ok(()) => {
                self.core.state = MachineState::StepComplete;
                self.core.time = self.core.start_time;
                self.core.last_successful_time = self.core.start_time;
                self.event(&format!(
                    "initialized at t = {} s",
                    number(self.core.start_time)
                ));
                self.log_reports();
                // A warning about the initialized configuration (e.g. the discretisation error of
                // the static state): fmi2Warning, the instance runs.
                match self.core.model.take_warning() {
                    None => Ok(fmi2Status::fmi2OK),
                    Some(message) => Err(CallError {
                        status: fmi2Status::fmi2Warning,
                        message,
                    }),
                }
            }
            Err(message) => {
                self.core.state = MachineState::Error;
                Err(CallError::error(message))
            }
        }
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> CallResult {
        self.core.state = MachineState::Terminated;
        self.event("terminated");
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2Reset`: back to a freshly instantiated model; FMU states handed out stay valid.
    pub fn reset(&mut self) -> CallResult {
        let model = M::instantiate(self.resources.clone()).map_err(CallError::error)?;
        self.core = Core::fresh(model);
        self.event("reset");
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2DoStep` from `current` (within [`TIME_TOLERANCE`] of the instance's time) by `step`.
    pub fn do_step(&mut self, current: f64, step: f64) -> CallResult {
        if !(step.is_finite() && step > 0.0) {
            return Err(CallError::error(format!(
                "communicationStepSize = {} must be finite and > 0",
                number(step)
            )));
        }
        let time = self.core.time;
        let tolerance = TIME_TOLERANCE * time.abs().max(step).max(1.0);
        if !current.is_finite() || (current - time).abs() > tolerance {
            return Err(CallError::error(format!(
                "currentCommunicationPoint = {} s does not match the instance's time {} s",
                number(current),
                number(time)
            )));
        }
        let t_end = current + step;
        if let Some(stop) = self.core.stop_time {
            if t_end > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return Err(CallError::error(format!(
                    "step to t = {} s passes stopTime = {} s",
                    number(t_end),
                    number(stop)
                )));
            }
        }
        match self.core.model.do_step(t_end) {
            Ok(()) => {
                self.core.time = t_end;
                self.core.last_successful_time = t_end;
                self.log_reports();
                Ok(fmi2Status::fmi2OK)
            }
            Err(StepFailure::Discard(message)) => {
                self.core.state = MachineState::StepFailed;
                self.core.terminated = true;
                Err(CallError {
                    status: fmi2Status::fmi2Discard,
                    message: format!(
                        "step from t = {current} s to {t_end} s discarded, state kept at t = {time} s: {message}"
                    ),
                })
            }
            Err(StepFailure::Error(message)) => Err(CallError::error(message)),
        }
    }

    /// `fmi2GetStatus`: no asynchronous steps, so every kind is refused.
    pub fn status(&self, kind: StatusKind) -> Result<fmi2Status, CallError> {
        Err(CallError::error(format!(
            "status kind {kind:?} is not provided (steps are never asynchronous)"
        )))
    }

    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
    pub fn real_status(&self, kind: StatusKind) -> Result<f64, CallError> {
        match kind {
            StatusKind::LastSuccessfulTime => Ok(self.core.last_successful_time),
            _ => Err(CallError::error(format!(
                "fmi2GetRealStatus provides fmi2LastSuccessfulTime only, not {kind:?}"
            ))),
        }
    }

    /// `fmi2GetBooleanStatus`: `fmi2Terminated`.
    pub fn boolean_status(&self, kind: StatusKind) -> Result<bool, CallError> {
        match kind {
            StatusKind::Terminated => Ok(self.core.terminated),
            _ => Err(CallError::error(format!(
                "fmi2GetBooleanStatus provides fmi2Terminated only, not {kind:?}"
            ))),
        }
    }
}
