//! The FMI 3.0 `modelDescription.xml` of a model, from the same [`ModelInfo`] and variable table as
//! the FMI 2.0 one ([`crate::fmi2::model_description`]; the shared parts are [`crate::model_description`]), extended by the model's FMI 3.0-only rows
//! ([`FmuModel::fmi3_variables`]). What differs from FMI 2.0: one element per type (`Float64`,
//! `Int32`, `UInt64`, `Boolean`) instead of `ScalarVariable`, arrays with `<Dimension>`, the
//! `structuralParameter` causality, `ModelStructure` by value reference, `instantiationToken` for
//! `guid`, and the capability flags of FMI 3.0 Co-Simulation (docs/model.md §13).
//!
//! A unit is declared through a type, `<Float64Type name="m" unit="m"/>` and `declaredType="m"` on
//! the variable, not as a `unit` attribute on the variable: both are valid FMI 3.0, but fmi-sim
//! 0.7.0's parser refuses the attribute on `<Float64>` (docs/model.md §13.4). Each type is named
//! after its unit, the one fact the variable table holds about it.

use crate::instance::Standard;
use crate::model_description::{
    default_experiment, log_categories, token_of, unit_definitions, units_used, xml_escape,
    xml_real, ZERO_TOKEN,
};
use crate::model_interface::{FmuModel, ModelInfo};
use crate::variables::{Causality, Dependency, Variable, VariableType};
use std::fmt::Write;

/// The value reference of `time`, the independent variable FMI 3.0 requires in every description
/// (no row of a variable table may use it); `fmi3GetFloat64` reads it as the instance's time.
pub const TIME_VALUE_REFERENCE: u32 = 0;

/// The value reference of the variable called `name` (dependencies and dimensions name variables).
pub fn value_reference_of<K>(variables: &[Variable<K>], name: &str) -> u32 {
    variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("reference to unknown variable '{name}'"))
        .value_reference
}

fn unknown_element<K>(
    tag: &str,
    variables: &[Variable<K>],
    vr: u32,
    deps: &[Dependency],
) -> String {
    let mut pairs: Vec<(u32, &str)> = deps
        .iter()
        .map(|d| (value_reference_of(variables, d.name), d.kind))
        .collect();
    pairs.sort();
    if pairs.is_empty() {
        return format!("    <{tag} valueReference=\"{vr}\" dependencies=\"\"/>\n");
    }
    let refs: Vec<String> = pairs.iter().map(|(r, _)| r.to_string()).collect();
    let kinds: Vec<&str> = pairs.iter().map(|(_, k)| *k).collect();
    format!(
        "    <{tag} valueReference=\"{vr}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>\n",
        refs.join(" "),
        kinds.join(" ")
    )
}

/// The element of one variable: `<Float64 …/>`, `<Int32 …/>` (selectors too, as in FMI 2.0:
/// docs/model.md §12.1), `<UInt64 …/>`, `<Boolean …/>`, or a `Float64` with a `<Dimension>`.
fn variable_element<K>(variables: &[Variable<K>], v: &Variable<K>) -> String {
    let tag = match &v.kind {
        VariableType::Real { .. } | VariableType::RealArray { .. } => "Float64",
        VariableType::Integer { .. } | VariableType::Selector { .. } => "Int32",
        VariableType::UInt64 { .. } => "UInt64",
        VariableType::Boolean { .. } => "Boolean",
    };
    let mut s = format!(
        "    <{tag} name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        xml_escape(v.name),
        v.value_reference,
        xml_escape(&v.declared_description()),
        v.causality.as_str(),
        v.variability.as_str()
    );
    if let Some(initial) = v.initial {
        let _ = write!(s, " initial=\"{}\"", initial.as_str());
    }
    let mut dimension = None;
    match &v.kind {
        VariableType::Real {
            unit,
            min,
            max,
            start,
            ..
        } => {
            if let Some(u) = unit {
                let _ = write!(s, " declaredType=\"{}\"", xml_escape(u));
            }
            if min.is_finite() {
                let _ = write!(s, " min=\"{}\"", xml_real(*min));
            }
            if max.is_finite() {
                let _ = write!(s, " max=\"{}\"", xml_real(*max));
            }
            if let Some(x) = start {
                let _ = write!(s, " start=\"{}\"", xml_real(*x));
            }
        }
        VariableType::RealArray { unit, dimension: d } => {
            if let Some(u) = unit {
                let _ = write!(s, " declaredType=\"{}\"", xml_escape(u));
            }
            dimension = Some(value_reference_of(variables, d));
        }
        VariableType::Integer { min, max, start } => {
            let _ = write!(s, " min=\"{min}\" max=\"{max}\"");
            if let Some(x) = start {
                let _ = write!(s, " start=\"{x}\"");
            }
        }
        VariableType::Selector {
            items,
            first,
            start,
            ..
        } => {
            let last = first + items.len() as i32 - 1;
            let _ = write!(s, " min=\"{first}\" max=\"{last}\"");
            if let Some(x) = start {
                let _ = write!(s, " start=\"{x}\"");
            }
        }
        VariableType::UInt64 { min, max, start } => {
            let _ = write!(s, " min=\"{min}\" max=\"{max}\"");
            if let Some(x) = start {
                let _ = write!(s, " start=\"{x}\"");
            }
        }
        VariableType::Boolean { start } => {
            if let Some(x) = start {
                let _ = write!(s, " start=\"{x}\"");
            }
        }
    }
    match dimension {
        Some(vr) => {
            let _ = write!(
                s,
                ">\n      <Dimension valueReference=\"{vr}\"/>\n    </{tag}>\n"
            );
        }
        None => s.push_str("/>\n"),
    }
    s
}

fn description_with_token<K>(info: &ModelInfo, variables: &[Variable<K>], token: &str) -> String {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"{token}\" description=\"{}\" version=\"{}\" generationTool=\"tethered-uav-fmu {}\" variableNamingConvention=\"flat\">",
        xml_escape(info.model_name),
        xml_escape(info.description),
        xml_escape(info.version),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivatives=\"{}\" providesAdjointDerivatives=\"{}\" providesPerElementDependencies=\"false\" canHandleVariableCommunicationStepSize=\"true\" maxOutputDerivativeOrder=\"{}\" providesIntermediateUpdate=\"false\" mightReturnEarlyFromDoStep=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\" hasEventMode=\"false\" providesEvaluateDiscreteStates=\"false\"/>",
        info.model_identifier,
        info.provides_directional_derivative,
        info.provides_directional_derivative,
        info.max_output_derivative_order,
    );
    // FMI 3.0 declares `time`, in seconds, in every description.
    let mut units = units_used(variables);
    units.insert("s");
    x.push_str(&unit_definitions(&units));
    x.push_str("  <TypeDefinitions>\n");
    for unit in &units {
        let _ = writeln!(
            x,
            "    <Float64Type name=\"{0}\" unit=\"{0}\"/>",
            xml_escape(unit)
        );
    }
    x.push_str("  </TypeDefinitions>\n");
    x.push_str(&log_categories(Standard::Fmi3));
    x.push_str(&default_experiment(info));
    x.push_str("  <ModelVariables>\n");
    assert!(
        variables
            .iter()
            .all(|v| v.value_reference != TIME_VALUE_REFERENCE),
        "value reference {TIME_VALUE_REFERENCE} is time's in FMI 3.0"
    );
    let _ = writeln!(
        x,
        "    <Float64 name=\"time\" valueReference=\"{TIME_VALUE_REFERENCE}\" description=\"Simulation time\" causality=\"independent\" variability=\"continuous\" declaredType=\"s\"/>"
    );
    for v in variables {
        x.push_str(&variable_element(variables, v));
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    for v in variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
    {
        x.push_str(&unknown_element(
            "Output",
            variables,
            v.value_reference,
            &v.output_dependencies,
        ));
    }
    for v in variables.iter().filter(|v| v.is_initial_unknown()) {
        x.push_str(&unknown_element(
            "InitialUnknown",
            variables,
            v.value_reference,
            &v.initial_dependencies,
        ));
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// The `instantiationToken` of a description: SHA-256 of the description written with a zero
/// token, as `{8-4-4-4-12}` hex (the FMI 2.0 GUID's rule, so each token names one interface).
pub fn instantiation_token<K>(info: &ModelInfo, variables: &[Variable<K>]) -> String {
    token_of(&description_with_token(info, variables, ZERO_TOKEN))
}

/// The complete FMI 3.0 `modelDescription.xml` of model `M`.
pub fn model_description<M: FmuModel>() -> String {
    let variables = M::fmi3_variables();
    let token = instantiation_token(M::info(), &variables);
    description_with_token(M::info(), &variables, &token)
}
