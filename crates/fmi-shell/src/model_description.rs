//! What the FMI 2.0 and FMI 3.0 `modelDescription.xml` writers ([`crate::fmi2::model_description`],
//! [`crate::fmi3::model_description`]) have in common, written once: escaping and numbers, the
//! units and their definitions, the log categories, the default experiment and the hash that
//! makes the GUID (FMI 2.0) or `instantiationToken` (FMI 3.0) of a description.

use crate::instance::Standard;
use crate::logging::LOG_CATEGORIES;
use crate::model_interface::ModelInfo;
use crate::units::{base_unit, base_unit_attributes, DISPLAY_UNITS};
use crate::variables::{Variable, VariableType};
use sha2::{Digest, Sha256};
use std::collections::BTreeSet;
use std::fmt::Write;

/// The GUID or token a description is written with to compute its own ([`token_of`]).
pub const ZERO_TOKEN: &str = "{00000000-0000-0000-0000-000000000000}";

/// Escapes text for an XML attribute.
pub fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "&#{};", c as u32);
            }
            c => out.push(c),
        }
    }
    out
}

/// A real number as XML writes it (shortest round-trip form).
pub fn xml_real(v: f64) -> String {
    format!("{v:?}")
}

/// The units of the Real variables and arrays of a table, each once, in name order.
pub fn units_used<K>(variables: &[Variable<K>]) -> BTreeSet<&'static str> {
    variables
        .iter()
        .filter_map(|v| match &v.kind {
            VariableType::Real { unit, .. } | VariableType::RealArray { unit, .. } => *unit,
            _ => None,
        })
        .collect()
}

/// `<UnitDefinitions>` of `units` (the same element in FMI 2.0 and 3.0).
pub fn unit_definitions(units: &BTreeSet<&'static str>) -> String {
    let mut x = String::from("  <UnitDefinitions>\n");
    for unit in units {
        let exps = base_unit(unit)
            .unwrap_or_else(|| panic!("unit '{unit}' is missing from fmi_shell::units::UNITS"));
        let _ = writeln!(
            x,
            "    <Unit name=\"{}\">\n      <BaseUnit {}/>",
            xml_escape(unit),
            base_unit_attributes(exps)
        );
        for (_, name, factor) in DISPLAY_UNITS.iter().filter(|(u, _, _)| u == unit) {
            let _ = writeln!(
                x,
                "      <DisplayUnit name=\"{}\" factor=\"{factor:?}\"/>",
                xml_escape(name)
            );
        }
        x.push_str("    </Unit>\n");
    }
    x.push_str("  </UnitDefinitions>\n");
    x
}

/// `<LogCategories>` of [`LOG_CATEGORIES`], described in the words of `standard`.
pub fn log_categories(standard: Standard) -> String {
    let mut x = String::from("  <LogCategories>\n");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            xml_escape(&desc.replace("{fmi}", standard.prefix()))
        );
    }
    x.push_str("  </LogCategories>\n");
    x
}

/// `<DefaultExperiment>` of the model, with its `tolerance` where it has one.
pub fn default_experiment(info: &ModelInfo) -> String {
    let tolerance = info
        .default_tolerance
        .map(|t| format!(" tolerance=\"{}\"", xml_real(t)))
        .unwrap_or_default();
    format!(
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\"{tolerance} stepSize=\"{}\"/>\n",
        xml_real(info.default_start_time),
        xml_real(info.default_stop_time),
        xml_real(info.default_step_size)
    )
}

/// The GUID or `instantiationToken` of a description written with [`ZERO_TOKEN`]: its SHA-256 as
/// `{8-4-4-4-12}` hex, so that each token names one description.
pub fn token_of(description_with_zero_token: &str) -> String {
    let digest = Sha256::digest(description_with_zero_token.as_bytes());
    let h: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn info(tolerance: Option<f64>) -> ModelInfo {
        ModelInfo {
            model_name: "M",
            model_identifier: "M",
            description: "",
            version: "1",
            default_start_time: 0.0,
            default_stop_time: 10.0,
            default_step_size: 0.01,
            default_tolerance: tolerance,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            provides_directional_derivative: false,
        }
    }

    #[test]
    fn the_default_experiment_declares_the_tolerance_only_where_the_model_has_one() {
        assert_eq!(
            default_experiment(&info(Some(1e-6))),
            "  <DefaultExperiment startTime=\"0.0\" stopTime=\"10.0\" tolerance=\"1e-6\" stepSize=\"0.01\"/>\n"
        );
        assert!(!default_experiment(&info(None)).contains("tolerance"));
    }

    #[test]
    fn a_token_is_a_braced_guid_that_changes_with_the_description() {
        let a = token_of("a");
        assert_eq!(a.len(), 38, "{a}");
        assert!(a.starts_with('{') && a.ends_with('}') && a.matches('-').count() == 4);
        assert_ne!(a, token_of("b"));
    }
}
