//! `fmi2Get*`/`fmi2Set*` and the derivative functions: value-reference lookup, causality and
//! variability rules, range checks, then dispatch to the model through the table's key.
//!
//! A set call is all or nothing: every value is checked before the first one is written, and a
//! value the model refuses by those set before it in the same call rolls the call back, so a
//! rejected call leaves every previous value in place.

use crate::fmi2::types::{fmi2Status, fmi2ValueReference};
use crate::instance::{CallError, CallResult, Description, Instance, Standard};
use crate::machine_state::MachineState;
use crate::model_interface::FmuModel;
use crate::variables::{
    largest_input_rate, Causality, Variability, Variable, VariableType,
    INPUT_RATE_SCALES_PER_SECOND,
};
use crate::words::with_article;
use number_text::number;
use std::sync::Arc;

/// The base type a function reads or writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Access {
    /// `fmi2*Real`.
    Real,
    /// `fmi2*Integer` (also selectors).
    Integer,
    /// `fmi2*Boolean`.
    Boolean,
    /// `fmi2*String`.
    String,
}

impl Access {
    fn matches(self, kind: &VariableType) -> bool {
        match self {
            Access::Real => kind.is_real(),
            Access::Integer => kind.is_integer(),
            Access::Boolean => kind.is_boolean(),
            Access::String => false,
        }
    }
}

/// Finds the variable of base type `access` with value reference `vr`. A refusal is worded for
/// `standard` ([`crate::words`]) and, when `vr` is a variable of another type, names it, its type
/// and the functions that serve it.
pub fn lookup<K>(
    table: &[Variable<K>],
    vr: fmi2ValueReference,
    access: Access,
    standard: Standard,
) -> Result<&Variable<K>, CallError> {
    table
        .iter()
        .find(|v| v.value_reference == vr && access.matches(&v.kind))
        .ok_or_else(|| not_of_type(table, vr, standard.type_word(access), standard))
}

/// "value reference 218 is not a Float64 variable of this FMU: it is tether_model, an Int32
/// (fmi3GetInt32 / fmi3SetInt32)", or "… of this FMU" alone for an unknown value reference.
pub fn not_of_type<K>(
    table: &[Variable<K>],
    vr: fmi2ValueReference,
    type_word: &str,
    standard: Standard,
) -> CallError {
    let other = table.iter().find(|v| {
        v.value_reference == vr && !(standard == Standard::Fmi2 && v.kind.is_fmi3_only())
    });
    let what = match other {
        Some(v) => format!(
            ": it is {}, {} ({})",
            v.name,
            with_article(standard.kind_word(&v.kind)),
            standard.accessors(&v.kind)
        ),
        None => String::new(),
    };
    CallError::error(format!(
        "value reference {vr} is not {} variable of this FMU{what}",
        with_article(type_word)
    ))
}

impl<M: FmuModel> Instance<M> {
    /// The shared table, so that rows can be held while the model is borrowed mutably.
    fn table(&self) -> Arc<Description<M::Key>> {
        self.description.clone()
    }

    /// Checks that `variable` may be set in the current state (FMI 2.0 section 4.2.4 and the
    /// causality/variability rules).
    pub(crate) fn check_settable(&self, variable: &Variable<M::Key>) -> Result<(), CallError> {
        let state = self.state();
        let before_init = matches!(
            state,
            MachineState::Instantiated | MachineState::InitializationMode
        );
        let ok = match variable.causality {
            Causality::Input => true,
            Causality::Parameter => before_init || variable.variability == Variability::Tunable,
            Causality::StructuralParameter => matches!(
                state,
                MachineState::Instantiated | MachineState::ConfigurationMode
            ),
            Causality::Output | Causality::CalculatedParameter => false,
        };
        if ok {
            Ok(())
        } else {
            let why = match variable.causality {
                Causality::Output => "it is an output".to_string(),
                Causality::CalculatedParameter => "it is a calculated parameter".to_string(),
                Causality::StructuralParameter => format!(
                    "it is a structural parameter, settable only before fmi3EnterInitializationMode (in Instantiated or Configuration Mode), and the instance is in state '{}'",
                    state.name()
                ),
                _ => format!(
                    "it is a fixed parameter and the instance is in state '{}'",
                    state.name()
                ),
            };
            Err(CallError::error(format!(
                "{} (value reference {}) cannot be set: {why}",
                variable.name, variable.value_reference
            )))
        }
    }

    /// fmi2OK, or the model's warning about values it gave provisionally (as an fmi2Warning
    /// "error", which the boundary logs and returns without changing the state).
    pub(crate) fn provisional_warning(&mut self) -> CallResult {
        match self.core.model.take_warning() {
            None => Ok(fmi2Status::fmi2OK),
            Some(message) => Err(CallError {
                status: fmi2Status::fmi2Warning,
                message,
            }),
        }
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[fmi2ValueReference], values: &mut [f64]) -> CallResult {
        // a warning left by a call that failed before the shell took it is not this call's
        let _ = self.core.model.take_warning();
        let table = self.table();
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            let v = lookup(&table.variables, *vr, Access::Real, self.standard)?;
            *out = self.core.model.get_real(v.key).map_err(CallError::error)?;
        }
        self.provisional_warning()
    }

    /// `fmi2GetInteger` (also selectors).
    pub fn get_integer(&mut self, vrs: &[fmi2ValueReference], values: &mut [i32]) -> CallResult {
        // a warning left by a call that failed before the shell took it is not this call's
        let _ = self.core.model.take_warning();
        let table = self.table();
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            let v = lookup(&table.variables, *vr, Access::Integer, self.standard)?;
            *out = self
                .core
                .model
                .get_integer(v.key)
                .map_err(CallError::error)?;
        }
        self.provisional_warning()
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[fmi2ValueReference], values: &mut [i32]) -> CallResult {
        // a warning left by a call that failed before the shell took it is not this call's
        let _ = self.core.model.take_warning();
        let table = self.table();
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            let v = lookup(&table.variables, *vr, Access::Boolean, self.standard)?;
            *out = self
                .core
                .model
                .get_boolean(v.key)
                .map_err(CallError::error)? as i32;
        }
        self.provisional_warning()
    }

    /// `fmi2SetReal`: all values checked (settable, finite, in range) before any is written.
    pub fn set_real(&mut self, vrs: &[fmi2ValueReference], values: &[f64]) -> CallResult {
        let table = self.table();
        let mut checked = Vec::with_capacity(vrs.len());
        for (vr, value) in vrs.iter().zip(values) {
            let v = lookup(&table.variables, *vr, Access::Real, self.standard)?;
            self.check_settable(v)?;
            v.check_real(*value).map_err(CallError::error)?;
            checked.push((v, *value));
        }
        self.hand_to_model(checked, M::set_real)
    }

    /// `fmi2SetInteger` (also selectors).
    pub fn set_integer(&mut self, vrs: &[fmi2ValueReference], values: &[i32]) -> CallResult {
        let table = self.table();
        let mut checked = Vec::with_capacity(vrs.len());
        for (vr, value) in vrs.iter().zip(values) {
            let v = lookup(&table.variables, *vr, Access::Integer, self.standard)?;
            self.check_settable(v)?;
            v.check_integer(*value).map_err(CallError::error)?;
            checked.push((v, *value));
        }
        self.hand_to_model(checked, M::set_integer)
    }

    /// `fmi2SetBoolean`: any value other than fmi2False (0) or fmi2True (1) is refused.
    pub fn set_boolean(&mut self, vrs: &[fmi2ValueReference], values: &[i32]) -> CallResult {
        let table = self.table();
        let mut checked = Vec::with_capacity(vrs.len());
        for (vr, value) in vrs.iter().zip(values) {
            let v = lookup(&table.variables, *vr, Access::Boolean, self.standard)?;
            self.check_settable(v)?;
            if *value != 0 && *value != 1 {
                return Err(CallError::error(format!(
                    "{} = {value} is not a Boolean: allowed {}",
                    v.name,
                    v.allowed_range()
                )));
            }
            checked.push((v, *value == 1));
        }
        self.hand_to_model(checked, M::set_boolean)
    }

    /// Hands checked values to the model one by one. The model may refuse a value by those set
    /// before it (a tunable gust turned before the amplitude that allows it, a fixed parameter
    /// after a warm start); the call then changes nothing: a call that sets a parameter next to
    /// other values works on a copy kept for the roll-back. An input alone is never refused after
    /// its checks, so a master's input sets of every step cost no copy.
    fn hand_to_model<T: Copy>(
        &mut self,
        checked: Vec<(&Variable<M::Key>, T)>,
        set: fn(&mut M, M::Key, T) -> Result<(), String>,
    ) -> CallResult {
        let needs_roll_back = checked.len() > 1
            && checked
                .iter()
                .any(|(v, _)| v.causality == Causality::Parameter);
        let before = needs_roll_back.then(|| self.core.model.clone());
        for (v, value) in checked {
            if let Err(message) = set(&mut self.core.model, v.key, value) {
                if let Some(model) = before {
                    self.core.model = model;
                }
                return Err(CallError::error(message));
            }
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetString`/`fmi2SetString`: the FMU has no String variable, so every value reference is
    /// unknown (an empty call succeeds).
    pub fn string_access(&self, vrs: &[fmi2ValueReference]) -> CallResult {
        match vrs.first() {
            None => Ok(fmi2Status::fmi2OK),
            Some(vr) => Err(CallError::error(format!(
                "value reference {vr} is not a String variable of this FMU (it has none)"
            ))),
        }
    }

    /// `fmi2SetRealInputDerivatives`: order 1 for Real inputs, finite values.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[fmi2ValueReference],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        if !M::info().can_interpolate_inputs {
            return Err(CallError::error(format!(
                "{} cannot interpolate inputs (canInterpolateInputs = false): set the inputs at each communication point instead",
                M::info().model_identifier
            )));
        }
        let table = self.table();
        let mut checked = Vec::with_capacity(vrs.len());
        for ((vr, order), value) in vrs.iter().zip(orders).zip(values) {
            let v = lookup(&table.variables, *vr, Access::Real, self.standard)?;
            if v.causality != Causality::Input {
                return Err(CallError::error(format!(
                    "{} is not an input: input derivatives are for inputs only",
                    v.name
                )));
            }
            if *order != 1 {
                return Err(CallError::error(format!(
                    "input derivative of order {order} for {}: this FMU interpolates inputs linearly (order 1 only)",
                    v.name
                )));
            }
            if !value.is_finite() {
                return Err(CallError::error(format!(
                    "input derivative of {} = {value} is not finite",
                    v.name
                )));
            }
            if let VariableType::Real { min, max, .. } = v.kind {
                let largest = largest_input_rate(min, max);
                if value.abs() > largest {
                    return Err(CallError::error(format!(
                        "input derivative of {} = {} is outside [{}, {}] per second ({} times the input's scale per second): set a rate within that range, or set the input at each communication point instead",
                        v.name,
                        number(*value),
                        number(-largest),
                        number(largest),
                        number(INPUT_RATE_SCALES_PER_SECOND)
                    )));
                }
            }
            checked.push((v, *value));
        }
        for (v, value) in checked {
            self.core
                .model
                .set_input_derivative(v.key, value)
                .map_err(CallError::error)?;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetRealOutputDerivatives`: orders 1 ..= `maxOutputDerivativeOrder` for Real outputs.
    pub fn get_output_derivatives(
        &mut self,
        vrs: &[fmi2ValueReference],
        orders: &[i32],
        values: &mut [f64],
    ) -> CallResult {
        let max = M::info().max_output_derivative_order as i32;
        if max == 0 {
            return Err(CallError::error(format!(
                "{} provides no output derivatives (maxOutputDerivativeOrder = 0)",
                M::info().model_identifier
            )));
        }
        let table = self.table();
        for ((vr, order), out) in vrs.iter().zip(orders).zip(values.iter_mut()) {
            let v = lookup(&table.variables, *vr, Access::Real, self.standard)?;
            if v.causality != Causality::Output {
                return Err(CallError::error(format!(
                    "{} is not an output: output derivatives are for outputs only",
                    v.name
                )));
            }
            if *order < 1 || *order > max {
                return Err(CallError::error(format!(
                    "output derivative of order {order} for {}: orders 1 ..= {max} are provided",
                    v.name
                )));
            }
            *out = self
                .core
                .model
                .output_derivative(v.key)
                .map_err(CallError::error)?;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetDirectionalDerivative`: unknowns are Real outputs, knowns Real inputs.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[fmi2ValueReference],
        knowns: &[fmi2ValueReference],
        seed: &[f64],
        result: &mut [f64],
    ) -> CallResult {
        if !M::info().provides_directional_derivative {
            return Err(CallError::error(format!(
                "{} provides no directional derivatives (providesDirectionalDerivative = false)",
                M::info().model_identifier
            )));
        }
        let table = self.table();
        let mut unknown_keys = Vec::with_capacity(unknowns.len());
        for vr in unknowns {
            let v = lookup(&table.variables, *vr, Access::Real, self.standard)?;
            if v.causality != Causality::Output {
                return Err(CallError::error(format!(
                    "directional derivative of {}: unknowns must be Real outputs",
                    v.name
                )));
            }
            unknown_keys.push(v.key);
        }
        let mut known_keys = Vec::with_capacity(knowns.len());
        for vr in knowns {
            let v = lookup(&table.variables, *vr, Access::Real, self.standard)?;
            if v.causality != Causality::Input {
                return Err(CallError::error(format!(
                    "directional derivative with respect to {}: knowns must be Real inputs",
                    v.name
                )));
            }
            known_keys.push(v.key);
        }
        if let Some(s) = seed.iter().find(|s| !s.is_finite()) {
            return Err(CallError::error(format!("seed value {s} is not finite")));
        }
        self.core
            .model
            .directional_derivative(&unknown_keys, &known_keys, seed, result)
            .map_err(CallError::error)?;
        Ok(fmi2Status::fmi2OK)
    }
}
