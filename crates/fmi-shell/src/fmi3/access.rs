//! FMI 3.0 variable access on the shared [`Instance`]: the typed getters and setters with their
//! `nValues` (arrays count all their elements), the UInt64 structural parameters that size the
//! arrays, variable dependencies and adjoint derivatives. Scalars go through the FMI 2.0 access
//! code ([`crate::fmi2::access`]), so range checks, settability and all-or-nothing sets are shared.

use crate::fmi2::access::{lookup, not_of_type, Access};
use crate::fmi2::types::fmi2Status;
use crate::fmi3::model_description::TIME_VALUE_REFERENCE;
use crate::fmi3::types::{fmi3DependencyKind, fmi3Dependent, fmi3Fixed, fmi3Tunable};
use crate::instance::{CallError, CallResult, Instance, Standard};
use crate::machine_state::MachineState;
use crate::model_interface::FmuModel;
use crate::variables::{Causality, Dependency, Variable, VariableType};
use crate::words::{values, with_article};

fn count_mismatch(function: &str, n_values: usize, needed: usize) -> CallError {
    CallError::error(format!(
        "nValues = {n_values}, but the value references given to {function} hold {} (arrays count every element)",
        values(needed)
    ))
}

/// The FMI 3.0 kind of a dependency of `ModelStructure` (the table's `dependenciesKind` word).
fn dependency_kind(d: &Dependency) -> fmi3DependencyKind {
    match d.kind {
        "fixed" => fmi3Fixed,
        "tunable" => fmi3Tunable,
        _ => fmi3Dependent,
    }
}

impl<M: FmuModel> Instance<M> {
    /// In Configuration Mode only the structural parameters may be read or written.
    fn check_configuration_mode(&self, variable: &Variable<M::Key>) -> Result<(), CallError> {
        if self.state() == MachineState::ConfigurationMode
            && variable.causality != Causality::StructuralParameter
        {
            return Err(CallError::error(format!(
                "{} (value reference {}) cannot be accessed in configuration mode: only structural parameters can (call fmi3ExitConfigurationMode first)",
                variable.name, variable.value_reference
            )));
        }
        Ok(())
    }

    /// The rows of `vrs` that the FMI 3.0 function `access` serves, checked for the state.
    fn rows(&self, vrs: &[u32], access: Access) -> Result<Vec<Variable<M::Key>>, CallError> {
        let table = self.description.clone();
        vrs.iter()
            .map(|vr| {
                let row = lookup(&table.variables, *vr, access, Standard::Fmi3)?;
                self.check_configuration_mode(row)?;
                Ok(row.clone())
            })
            .collect()
    }

    /// The current length of an array output: the value of its structural parameter.
    fn array_length(&mut self, dimension: &str) -> Result<usize, CallError> {
        let table = self.description.clone();
        let row = table
            .variables
            .iter()
            .find(|v| v.name == dimension)
            .ok_or_else(|| CallError::error(format!("internal: no dimension '{dimension}'")))?;
        let n = self
            .core
            .model
            .get_uint64(row.key)
            .map_err(CallError::error)?;
        usize::try_from(n).map_err(|_| CallError::error(format!("{dimension} = {n} is too large")))
    }

    /// The Float64 rows of `vrs` (`None` for the independent variable `time`), each with the
    /// number of values it holds (an array its current length), and their sum.
    #[allow(clippy::type_complexity)]
    fn float64_rows(
        &mut self,
        vrs: &[u32],
    ) -> Result<(Vec<(Option<Variable<M::Key>>, usize)>, usize), CallError> {
        let table = self.description.clone();
        let mut rows = Vec::with_capacity(vrs.len());
        let mut needed = 0usize;
        for vr in vrs {
            if *vr == TIME_VALUE_REFERENCE {
                needed += 1;
                rows.push((None, 1));
                continue;
            }
            let row = table
                .variables
                .iter()
                .find(|v| {
                    v.value_reference == *vr
                        && matches!(
                            v.kind,
                            VariableType::Real { .. } | VariableType::RealArray { .. }
                        )
                })
                .ok_or_else(|| not_of_type(&table.variables, *vr, "Float64", Standard::Fmi3))?;
            self.check_configuration_mode(row)?;
            let length = match &row.kind {
                VariableType::RealArray { dimension, .. } => self.array_length(dimension)?,
                _ => 1,
            };
            needed += length;
            rows.push((Some(row.clone()), length));
        }
        Ok((rows, needed))
    }

    /// `fmi3GetFloat64`: scalars and arrays, `values` holding exactly `nValues` elements.
    pub fn get_float64(&mut self, vrs: &[u32], values: &mut [f64]) -> CallResult {
        let _ = self.core.model.take_warning();
        let (rows, needed) = self.float64_rows(vrs)?;
        if needed != values.len() {
            return Err(count_mismatch("fmi3GetFloat64", values.len(), needed));
        }
        let mut at = 0;
        for (row, length) in rows {
            let Some(row) = row else {
                values[at] = self.core.time;
                at += 1;
                continue;
            };
            match row.kind {
                VariableType::RealArray { .. } => {
                    let array = self
                        .core
                        .model
                        .get_real_array(row.key)
                        .map_err(CallError::error)?;
                    if array.len() != length {
                        return Err(CallError::error(format!(
                            "internal: {} has {} values, its dimension says {length}",
                            row.name,
                            array.len()
                        )));
                    }
                    values[at..at + length].copy_from_slice(&array);
                }
                _ => {
                    values[at] = self
                        .core
                        .model
                        .get_real(row.key)
                        .map_err(CallError::error)?
                }
            }
            at += length;
        }
        self.provisional_warning()
    }

    /// `fmi3SetFloat64`: `nValues` counts every element of an array as `fmi3GetFloat64` does;
    /// no array is settable (the cable shape is an output), so such a call is refused naming it.
    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        let (rows, needed) = self.float64_rows(vrs)?;
        if values.len() != needed {
            return Err(count_mismatch("fmi3SetFloat64", values.len(), needed));
        }
        for (row, _) in &rows {
            match row {
                Some(row) => self.check_settable(row)?,
                None => {
                    return Err(CallError::error(format!(
                        "value reference {TIME_VALUE_REFERENCE} is the independent variable time: \
                         it cannot be set (the master sets time with fmi3DoStep)"
                    )))
                }
            }
        }
        self.set_real(vrs, values)
    }

    /// `fmi3GetInt32` (Integers and selectors).
    pub fn get_int32(&mut self, vrs: &[u32], values: &mut [i32]) -> CallResult {
        if values.len() != vrs.len() {
            return Err(count_mismatch("fmi3GetInt32", values.len(), vrs.len()));
        }
        self.rows(vrs, Access::Integer)?;
        self.get_integer(vrs, values)
    }

    /// `fmi3SetInt32` (Integers and selectors).
    pub fn set_int32(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        if values.len() != vrs.len() {
            return Err(count_mismatch("fmi3SetInt32", values.len(), vrs.len()));
        }
        self.rows(vrs, Access::Integer)?;
        self.set_integer(vrs, values)
    }

    /// `fmi3GetBoolean`: one byte per value, 1 for true.
    pub fn get_boolean_bytes(&mut self, vrs: &[u32], values: &mut [u8]) -> CallResult {
        if values.len() != vrs.len() {
            return Err(count_mismatch("fmi3GetBoolean", values.len(), vrs.len()));
        }
        self.rows(vrs, Access::Boolean)?;
        let mut ints = vec![0i32; vrs.len()];
        let read = self.get_boolean(vrs, &mut ints);
        if matches!(&read, Err(e) if e.status != fmi2Status::fmi2Warning) {
            return read;
        }
        for (out, v) in values.iter_mut().zip(ints) {
            *out = u8::from(v != 0);
        }
        read
    }

    /// `fmi3SetBoolean`: any nonzero byte is true (C's `bool` has no other value).
    pub fn set_boolean_bytes(&mut self, vrs: &[u32], values: &[u8]) -> CallResult {
        if values.len() != vrs.len() {
            return Err(count_mismatch("fmi3SetBoolean", values.len(), vrs.len()));
        }
        self.rows(vrs, Access::Boolean)?;
        let ints: Vec<i32> = values.iter().map(|b| i32::from(*b != 0)).collect();
        self.set_boolean(vrs, &ints)
    }

    fn uint64_row(&self, vr: u32) -> Result<Variable<M::Key>, CallError> {
        let table = self.description.clone();
        let row = table
            .variables
            .iter()
            .find(|v| v.value_reference == vr && matches!(v.kind, VariableType::UInt64 { .. }))
            .ok_or_else(|| not_of_type(&table.variables, vr, "UInt64", Standard::Fmi3))?;
        self.check_configuration_mode(row)?;
        Ok(row.clone())
    }

    /// `fmi3GetUInt64` (the structural parameters).
    pub fn get_uint64(&mut self, vrs: &[u32], values: &mut [u64]) -> CallResult {
        if values.len() != vrs.len() {
            return Err(count_mismatch("fmi3GetUInt64", values.len(), vrs.len()));
        }
        let rows: Vec<_> = vrs
            .iter()
            .map(|vr| self.uint64_row(*vr))
            .collect::<Result<_, _>>()?;
        for (row, out) in rows.iter().zip(values.iter_mut()) {
            *out = self
                .core
                .model
                .get_uint64(row.key)
                .map_err(CallError::error)?;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi3SetUInt64`: structural parameters, before initialization, all values checked first.
    pub fn set_uint64(&mut self, vrs: &[u32], values: &[u64]) -> CallResult {
        if values.len() != vrs.len() {
            return Err(count_mismatch("fmi3SetUInt64", values.len(), vrs.len()));
        }
        let mut checked = Vec::with_capacity(vrs.len());
        for (vr, value) in vrs.iter().zip(values) {
            let row = self.uint64_row(*vr)?;
            let state = self.state();
            if !matches!(
                state,
                MachineState::Instantiated | MachineState::ConfigurationMode
            ) {
                return Err(CallError::error(format!(
                    "{} (value reference {vr}) cannot be set: it is a structural parameter, settable only before fmi3EnterInitializationMode (in Instantiated or Configuration Mode), and the instance is in state '{}'",
                    row.name,
                    state.name()
                )));
            }
            row.check_uint64(*value).map_err(CallError::error)?;
            checked.push((row, *value));
        }
        for (row, value) in checked {
            self.core
                .model
                .set_uint64(row.key, value)
                .map_err(CallError::error)?;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// Any typed access of a type the FMU has no variable of (Float32, the other integer types,
    /// String, Binary, Clock): an empty call succeeds, any value reference is unknown.
    pub fn no_variable_of_type(&self, vrs: &[u32], type_name: &str) -> CallResult {
        match vrs.first() {
            None => Ok(fmi2Status::fmi2OK),
            Some(vr) => Err(CallError::error(format!(
                "value reference {vr} is not {} variable of this FMU (it has none)",
                with_article(type_name)
            ))),
        }
    }

    /// The dependencies of the unknown `vr` in the current mode: the initial unknowns' in
    /// Initialization Mode, the outputs' otherwise (`ModelStructure`), as (value reference, kind).
    pub fn variable_dependencies(
        &self,
        vr: u32,
    ) -> Result<Vec<(u32, fmi3DependencyKind)>, CallError> {
        let table = self.description.clone();
        let row = table
            .variables
            .iter()
            .find(|v| v.value_reference == vr)
            .ok_or_else(|| {
                CallError::error(format!(
                    "value reference {vr} is not a variable of this FMU"
                ))
            })?;
        let deps = if self.state() == MachineState::InitializationMode && row.is_initial_unknown() {
            &row.initial_dependencies
        } else if row.causality == Causality::Output {
            &row.output_dependencies
        } else {
            return Err(CallError::error(format!(
                "{} (value reference {vr}) is not an unknown of ModelStructure in state '{}'",
                row.name,
                self.state().name()
            )));
        };
        deps.iter()
            .map(|d| {
                let known = table
                    .variables
                    .iter()
                    .find(|v| v.name == d.name)
                    .ok_or_else(|| {
                        CallError::error(format!("internal: no variable '{}'", d.name))
                    })?;
                Ok((known.value_reference, dependency_kind(d)))
            })
            .collect()
    }

    /// `fmi3GetDirectionalDerivative`: `nSeed = nKnowns`, `nSensitivity = nUnknowns` (scalars).
    pub fn counted_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        if seed.len() != knowns.len() || sensitivity.len() != unknowns.len() {
            return Err(CallError::error(format!(
                "fmi3GetDirectionalDerivative: nSeed = {} must equal nKnowns = {} and nSensitivity = {} must equal nUnknowns = {} (every unknown and known is a scalar)",
                seed.len(),
                knowns.len(),
                sensitivity.len(),
                unknowns.len()
            )));
        }
        self.directional_derivative(unknowns, knowns, seed, sensitivity)
    }

    /// `fmi3GetAdjointDerivative`: sensitivity_j = Σ_i seed_i ∂unknown_i/∂known_j, from one
    /// directional derivative per known (`nSeed = nUnknowns`, `nSensitivity = nKnowns`).
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        if seed.len() != unknowns.len() || sensitivity.len() != knowns.len() {
            return Err(CallError::error(format!(
                "fmi3GetAdjointDerivative: nSeed = {} must equal nUnknowns = {} and nSensitivity = {} must equal nKnowns = {} (every unknown and known is a scalar)",
                seed.len(),
                unknowns.len(),
                sensitivity.len(),
                knowns.len()
            )));
        }
        if let Some(s) = seed.iter().find(|s| !s.is_finite()) {
            return Err(CallError::error(format!("seed value {s} is not finite")));
        }
        let mut column = vec![0.0; unknowns.len()];
        for (known, out) in knowns.iter().zip(sensitivity.iter_mut()) {
            self.directional_derivative(
                unknowns,
                std::slice::from_ref(known),
                &[1.0],
                &mut column,
            )?;
            *out = column.iter().zip(seed).map(|(c, s)| c * s).sum();
        }
        Ok(fmi2Status::fmi2OK)
    }
}
