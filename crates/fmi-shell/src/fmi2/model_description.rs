//! The FMI 2.0 `modelDescription.xml`, generated from a model's [`ModelInfo`] and variable table,
//! and its GUID (the SHA-256 of the description written with a zero GUID); the parts FMI 3.0
//! shares are [`crate::model_description`]'s.

use crate::instance::Standard;
use crate::model_description::{
    default_experiment, log_categories, token_of, unit_definitions, units_used, xml_escape,
    xml_real, ZERO_TOKEN,
};
use crate::model_interface::{FmuModel, ModelInfo};
use crate::variables::{Causality, Dependency, Variable, VariableType};
use std::fmt::Write;

fn index_of<K>(variables: &[Variable<K>], name: &str) -> usize {
    1 + variables
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("dependency on unknown variable '{name}'"))
}

fn unknown_element<K>(variables: &[Variable<K>], index: usize, deps: &[Dependency]) -> String {
    let mut pairs: Vec<(usize, &str)> = deps
        .iter()
        .map(|d| (index_of(variables, d.name), d.kind))
        .collect();
    pairs.sort();
    let indices: Vec<String> = pairs.iter().map(|(i, _)| i.to_string()).collect();
    let kinds: Vec<&str> = pairs.iter().map(|(_, k)| *k).collect();
    if pairs.is_empty() {
        // Depends on no known: an empty list (and no kinds).
        return format!("      <Unknown index=\"{index}\" dependencies=\"\"/>\n");
    }
    format!(
        "      <Unknown index=\"{index}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>\n",
        indices.join(" "),
        kinds.join(" ")
    )
}

fn scalar_variable<K>(v: &Variable<K>) -> String {
    let mut s = format!(
        "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        xml_escape(v.name),
        v.value_reference,
        xml_escape(&v.declared_description()),
        v.causality.as_str(),
        v.variability.as_str()
    );
    if let Some(initial) = v.initial {
        let _ = write!(s, " initial=\"{}\"", initial.as_str());
    }
    s.push_str(">\n      ");
    match &v.kind {
        VariableType::Real {
            unit,
            min,
            max,
            start,
            ..
        } => {
            s.push_str("<Real");
            if let Some(u) = unit {
                let _ = write!(s, " unit=\"{}\"", xml_escape(u));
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
        VariableType::Integer { min, max, start } => integer_element(&mut s, *min, *max, *start),
        VariableType::Selector {
            items,
            first,
            start,
            ..
        } => integer_element(&mut s, *first, first + items.len() as i32 - 1, *start),
        VariableType::UInt64 { .. } | VariableType::RealArray { .. } => {
            unreachable!(
                "{} is an FMI 3.0 variable: FmuModel::variables() must not list it",
                v.name
            )
        }
        VariableType::Boolean { start } => {
            s.push_str("<Boolean");
            if let Some(x) = start {
                let _ = write!(s, " start=\"{x}\"");
            }
        }
    }
    s.push_str("/>\n    </ScalarVariable>\n");
    s
}

fn integer_element(s: &mut String, min: i32, max: i32, start: Option<i32>) {
    let _ = write!(s, "<Integer min=\"{min}\" max=\"{max}\"");
    if let Some(x) = start {
        let _ = write!(s, " start=\"{x}\"");
    }
}

fn description_with_guid<K>(info: &ModelInfo, variables: &[Variable<K>], guid: &str) -> String {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{guid}\" description=\"{}\" version=\"{}\" generationTool=\"tethered-uav-fmu {}\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">",
        xml_escape(info.model_name),
        xml_escape(info.description),
        xml_escape(info.version),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"{}\" maxOutputDerivativeOrder=\"{}\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"{}\"/>",
        info.model_identifier,
        info.can_interpolate_inputs,
        info.max_output_derivative_order,
        info.provides_directional_derivative
    );
    x.push_str(&unit_definitions(&units_used(variables)));
    x.push_str(&log_categories(Standard::Fmi2));
    x.push_str(&default_experiment(info));
    x.push_str("  <ModelVariables>\n");
    for (i, v) in variables.iter().enumerate() {
        let _ = writeln!(x, "    <!-- index {} -->", i + 1);
        x.push_str(&scalar_variable(v));
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    for (i, v) in variables.iter().enumerate() {
        if v.causality == Causality::Output {
            x.push_str(&unknown_element(variables, i + 1, &v.output_dependencies));
        }
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for (i, v) in variables.iter().enumerate() {
        if v.is_initial_unknown() {
            x.push_str(&unknown_element(variables, i + 1, &v.initial_dependencies));
        }
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// The GUID of a description: SHA-256 of the description with a zero GUID, as `{8-4-4-4-12}` hex.
pub fn guid_of<K>(info: &ModelInfo, variables: &[Variable<K>]) -> String {
    token_of(&description_with_guid(info, variables, ZERO_TOKEN))
}

/// The complete `modelDescription.xml` of model `M`.
pub fn model_description<M: FmuModel>() -> String {
    let variables = M::variables();
    let guid = guid_of(M::info(), &variables);
    description_with_guid(M::info(), &variables, &guid)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::Variability;

    fn selector(start: i32) -> Variable<()> {
        Variable {
            value_reference: 7,
            name: "tether_model",
            description: "Tether model".to_string(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: None,
            kind: VariableType::Selector {
                type_name: "TetherModel",
                items: &[("lumped", "segments & ground"), ("galerkin", "modes")],
                first: 1,
                start: Some(start),
            },
            output_dependencies: Vec::new(),
            initial_dependencies: Vec::new(),
            key: (),
        }
    }

    /// A selector is an Integer every FMI 2.0 master reads (libcosim and Ecos drop Enumerations):
    /// its range is 1..=items, and only the description, escaped, tells what each value means.
    #[test]
    fn a_selector_is_declared_as_an_integer_with_its_values_in_the_description() {
        let xml = scalar_variable(&selector(2));
        assert!(
            xml.contains("<Integer min=\"1\" max=\"2\" start=\"2\"/>"),
            "{xml}"
        );
        assert!(
            xml.contains(
                "description=\"Tether model. 1 = lumped: segments &amp; ground; 2 = galerkin: modes\""
            ),
            "{xml}"
        );
        assert!(
            !xml.contains("Enumeration") && !xml.contains("declaredType"),
            "{xml}"
        );
    }
}
