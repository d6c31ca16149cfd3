//! The controller's variable table: the single source of truth for every FMU variable.
//!
//! Value references: inputs from 1 ([`INPUTS`] order), outputs from 101 ([`REAL_OUTPUTS`] order,
//! then `saturated`), parameters from 201 (`controlled_variable`, then [`PARAMETERS`] order). Each
//! Real parameter is one row of [`PARAMETERS`] (name, unit, range, variability, description, how it
//! reads and writes [`Settings`]), with its start value from `Settings::default()`.

use crate::law::{Command, ControlledVariable, Measurements, Settings};
use fmi_shell::variables::{
    markdown_table, Causality, Dependency, Initial, Variability, Variable, VariableType,
};

/// How the model reads and writes a variable of the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ControllerKey {
    /// Input `i` of [`INPUTS`].
    Input(usize),
    /// Real output `i` of [`REAL_OUTPUTS`].
    Output(usize),
    /// The Boolean output `saturated`.
    Saturated,
    /// The selector parameter `controlled_variable`.
    ControlledVariable,
    /// Real parameter `i` of [`PARAMETERS`].
    Parameter(usize),
}

/// One Real input: name, unit, start, min, max, description, and where it goes.
pub struct InputSpec {
    /// Variable name.
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// Start value.
    pub start: f64,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// Description.
    pub description: &'static str,
    /// The field of [`Measurements`].
    pub field: fn(&mut Measurements) -> &mut f64,
}

/// The inputs.
#[rustfmt::skip]
pub const INPUTS: [InputSpec; 4] = [
    InputSpec { name: "uav_height", unit: "m", start: 0.0, min: -1e5, max: 1e5, description: "Measured UAV height relative to the anchor (connect TetheredUAV.uav_y)", field: |m| &mut m.uav_height },
    InputSpec { name: "top_tension", unit: "N", start: 0.0, min: -1e9, max: 1e9, description: "Measured cable force on the UAV (connect TetheredUAV.top_tension)", field: |m| &mut m.top_tension },
    InputSpec { name: "height_setpoint", unit: "m", start: 40.0, min: -1e5, max: 1e5, description: "Height to hold when controlled_variable = height", field: |m| &mut m.height_setpoint },
    InputSpec { name: "tension_setpoint", unit: "N", start: 20.0, min: -1e9, max: 1e9, description: "Top tension to hold when controlled_variable = tension", field: |m| &mut m.tension_setpoint },
];

/// The measurements at the inputs' start values.
pub fn start_measurements() -> Measurements {
    let mut m = Measurements {
        uav_height: 0.0,
        top_tension: 0.0,
        height_setpoint: 0.0,
        tension_setpoint: 0.0,
    };
    for spec in &INPUTS {
        *(spec.field)(&mut m) = spec.start;
    }
    m
}

/// One Real output: name, unit, description, how it reads a [`Command`], and the parameters its
/// value before the first sample depends on.
pub struct OutputSpec {
    /// Variable name.
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// Description.
    pub description: &'static str,
    /// Reads the value.
    pub get: fn(&Command) -> f64,
    /// Whether the initial value depends on the rotor parameters (the rotor speeds do; the errors
    /// and the integral are zero before the first sample).
    pub depends_on_rotor_parameters: bool,
}

/// The Real outputs (the Boolean `saturated` follows them).
#[rustfmt::skip]
pub const REAL_OUTPUTS: [OutputSpec; 7] = [
    OutputSpec { name: "rotor_speed_1", unit: "rad/s", description: "Commanded speed of rotor 1 (connect TetheredUAV.rotor_speed_1)", get: |c| c.rotor_speeds[0], depends_on_rotor_parameters: true },
    OutputSpec { name: "rotor_speed_2", unit: "rad/s", description: "Commanded speed of rotor 2", get: |c| c.rotor_speeds[1], depends_on_rotor_parameters: true },
    OutputSpec { name: "rotor_speed_3", unit: "rad/s", description: "Commanded speed of rotor 3", get: |c| c.rotor_speeds[2], depends_on_rotor_parameters: true },
    OutputSpec { name: "rotor_speed_4", unit: "rad/s", description: "Commanded speed of rotor 4", get: |c| c.rotor_speeds[3], depends_on_rotor_parameters: true },
    OutputSpec { name: "height_error", unit: "m", description: "height_setpoint - uav_height at the sample of the command in force (0 before the first)", get: |c| c.height_error, depends_on_rotor_parameters: false },
    OutputSpec { name: "tension_error", unit: "N", description: "tension_setpoint - top_tension at the sample of the command in force (0 before the first)", get: |c| c.tension_error, depends_on_rotor_parameters: false },
    OutputSpec { name: "integral_action", unit: "rad/s", description: "Integral term I_k of the command in force", get: |c| c.integral_action, depends_on_rotor_parameters: false },
];

/// One Real parameter of [`Settings`].
pub struct ParameterSpec {
    /// Variable name.
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// Smallest allowed value.
    pub min: f64,
    /// Whether `min` itself is excluded.
    pub min_exclusive: bool,
    /// Largest allowed value.
    pub max: f64,
    /// Whether it may change between communication points.
    pub tunable: bool,
    /// Description (with the symbol of [`crate::law`]).
    pub description: &'static str,
    /// The field of [`Settings`].
    pub field: fn(&mut Settings) -> &mut f64,
}

const GAIN_MAX: f64 = 1e9;

/// The Real parameters.
#[rustfmt::skip]
pub const PARAMETERS: [ParameterSpec; 14] = [
    ParameterSpec { name: "height_proportional_gain", unit: "rad/(s.m)", min: 0.0, min_exclusive: false, max: GAIN_MAX, tunable: true, description: "Rotor speed per metre of height error [K_p]", field: |s| &mut s.height_gains.proportional },
    ParameterSpec { name: "height_integral_gain", unit: "rad/(s2.m)", min: 0.0, min_exclusive: false, max: GAIN_MAX, tunable: true, description: "Rotor speed per metre-second of integrated height error [K_i]", field: |s| &mut s.height_gains.integral },
    ParameterSpec { name: "height_rate_gain", unit: "rad/m", min: 0.0, min_exclusive: false, max: GAIN_MAX, tunable: true, description: "Rotor speed per m/s of measured climb rate, subtracted (rate damping) [K_d]", field: |s| &mut s.height_gains.rate },
    ParameterSpec { name: "tension_proportional_gain", unit: "rad/(s.N)", min: 0.0, min_exclusive: false, max: GAIN_MAX, tunable: true, description: "Rotor speed per newton of tension error [K_p]", field: |s| &mut s.tension_gains.proportional },
    ParameterSpec { name: "tension_integral_gain", unit: "rad/(s2.N)", min: 0.0, min_exclusive: false, max: GAIN_MAX, tunable: true, description: "Rotor speed per newton-second of integrated tension error [K_i]", field: |s| &mut s.tension_gains.integral },
    ParameterSpec { name: "tension_rate_gain", unit: "rad/N", min: 0.0, min_exclusive: false, max: GAIN_MAX, tunable: true, description: "Rotor speed per N/s of measured tension rate, subtracted [K_d]", field: |s| &mut s.tension_gains.rate },
    ParameterSpec { name: "hover_rotor_speed", unit: "rad/s", min: 0.0, min_exclusive: false, max: 1e5, tunable: false, description: "Feed-forward rotor speed: the command at zero error and integral [Omega_hover]", field: |s| &mut s.hover_rotor_speed },
    ParameterSpec { name: "rotor_speed_min", unit: "rad/s", min: 0.0, min_exclusive: false, max: 1e5, tunable: false, description: "Lowest rotor speed commanded [Omega_min]", field: |s| &mut s.rotor_speed_min },
    ParameterSpec { name: "rotor_speed_max", unit: "rad/s", min: 0.0, min_exclusive: false, max: 1e5, tunable: false, description: "Highest rotor speed commanded [Omega_max]", field: |s| &mut s.rotor_speed_max },
    ParameterSpec { name: "sample_period", unit: "s", min: 0.0, min_exclusive: true, max: 1e3, tunable: false, description: "Sample period; a command is applied one sample after its sample [T_s]", field: |s| &mut s.sample_period },
    ParameterSpec { name: "rotor_speed_offset_1", unit: "rad/s", min: -1e5, min_exclusive: false, max: 1e5, tunable: false, description: "Added to the common command for rotor 1 (0: four equal speeds)", field: |s| &mut s.rotor_speed_offsets[0] },
    ParameterSpec { name: "rotor_speed_offset_2", unit: "rad/s", min: -1e5, min_exclusive: false, max: 1e5, tunable: false, description: "Added to the common command for rotor 2", field: |s| &mut s.rotor_speed_offsets[1] },
    ParameterSpec { name: "rotor_speed_offset_3", unit: "rad/s", min: -1e5, min_exclusive: false, max: 1e5, tunable: false, description: "Added to the common command for rotor 3", field: |s| &mut s.rotor_speed_offsets[2] },
    ParameterSpec { name: "rotor_speed_offset_4", unit: "rad/s", min: -1e5, min_exclusive: false, max: 1e5, tunable: false, description: "Added to the common command for rotor 4", field: |s| &mut s.rotor_speed_offsets[3] },
];

/// Every Real parameter in value-reference order.
pub fn real_parameters() -> impl Iterator<Item = &'static ParameterSpec> {
    PARAMETERS.iter()
}

/// Items of the `ControlledVariable` selector, numbered from 1.
pub const CONTROLLED_VARIABLE_ITEMS: &[(&str, &str)] = &[
    ("height", "hold uav_height at height_setpoint"),
    ("tension", "hold top_tension at tension_setpoint"),
];

/// The selector value of a [`ControlledVariable`].
pub fn controlled_variable_value(c: ControlledVariable) -> i32 {
    match c {
        ControlledVariable::Height => 1,
        ControlledVariable::Tension => 2,
    }
}

/// The [`ControlledVariable`] of a selector value (checked by the shell against the items).
pub fn controlled_variable_of(value: i32) -> Option<ControlledVariable> {
    match value {
        1 => Some(ControlledVariable::Height),
        2 => Some(ControlledVariable::Tension),
        _ => None,
    }
}

/// The parameters the rotor speeds before the first sample depend on.
const ROTOR_PARAMETERS: &[&str] = &[
    "hover_rotor_speed",
    "rotor_speed_min",
    "rotor_speed_max",
    "rotor_speed_offset_1",
    "rotor_speed_offset_2",
    "rotor_speed_offset_3",
    "rotor_speed_offset_4",
];

fn real(unit: &'static str, min: f64, max: f64, start: Option<f64>) -> VariableType {
    VariableType::Real {
        unit: Some(unit),
        min,
        max,
        min_exclusive: false,
        start,
    }
}

fn output(
    value_reference: u32,
    name: &'static str,
    description: &str,
    kind: VariableType,
    key: ControllerKey,
    initial_dependencies: &[&'static str],
) -> Variable<ControllerKey> {
    Variable {
        value_reference,
        name,
        description: description.to_string(),
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: Some(Initial::Calculated),
        kind,
        // No direct feed-through: the outputs are the command of an earlier sample.
        output_dependencies: Vec::new(),
        initial_dependencies: initial_dependencies
            .iter()
            .map(|&name| Dependency {
                name,
                kind: "dependent",
            })
            .collect(),
        key,
    }
}

/// Builds the variable table, reached through [`fmi_shell::FmuModel::variables`] (the one door; no
/// static caches it, since a heap-allocated static of a shared library leaks at every unload).
pub fn build_table() -> Vec<Variable<ControllerKey>> {
    let mut defaults = Settings::default();
    let mut table = Vec::new();
    for (i, spec) in INPUTS.iter().enumerate() {
        table.push(Variable {
            value_reference: 1 + i as u32,
            name: spec.name,
            description: spec.description.to_string(),
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            kind: real(spec.unit, spec.min, spec.max, Some(spec.start)),
            output_dependencies: Vec::new(),
            initial_dependencies: Vec::new(),
            key: ControllerKey::Input(i),
        });
    }
    for (i, spec) in REAL_OUTPUTS.iter().enumerate() {
        let deps = if spec.depends_on_rotor_parameters {
            ROTOR_PARAMETERS
        } else {
            &[]
        };
        let kind = real(spec.unit, f64::NEG_INFINITY, f64::INFINITY, None);
        table.push(output(
            101 + i as u32,
            spec.name,
            spec.description,
            kind,
            ControllerKey::Output(i),
            deps,
        ));
    }
    table.push(output(
        101 + REAL_OUTPUTS.len() as u32,
        "saturated",
        "Whether a rotor speed of the command in force is clamped to a rotor limit",
        VariableType::Boolean { start: None },
        ControllerKey::Saturated,
        ROTOR_PARAMETERS,
    ));
    table.push(Variable {
        value_reference: 201,
        name: "controlled_variable",
        description: "Which measurement is held at its setpoint".to_string(),
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: VariableType::Selector {
            type_name: "ControlledVariable",
            items: CONTROLLED_VARIABLE_ITEMS,
            first: 1,
            start: Some(controlled_variable_value(defaults.controlled)),
        },
        output_dependencies: Vec::new(),
        initial_dependencies: Vec::new(),
        key: ControllerKey::ControlledVariable,
    });
    for (i, spec) in real_parameters().enumerate() {
        let start = *(spec.field)(&mut defaults);
        table.push(Variable {
            value_reference: 202 + i as u32,
            name: spec.name,
            description: spec.description.to_string(),
            causality: Causality::Parameter,
            variability: if spec.tunable {
                Variability::Tunable
            } else {
                Variability::Fixed
            },
            initial: None,
            kind: VariableType::Real {
                unit: Some(spec.unit),
                min: spec.min,
                max: spec.max,
                min_exclusive: spec.min_exclusive,
                start: Some(start),
            },
            output_dependencies: Vec::new(),
            initial_dependencies: Vec::new(),
            key: ControllerKey::Parameter(i),
        });
    }
    table
}

/// The variable list as a Markdown table (for the README and the FMU's documentation).
pub fn variables_markdown() -> String {
    markdown_table(&build_table())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_and_names_are_unique() {
        let table = build_table();
        let mut vrs: Vec<u32> = table.iter().map(|v| v.value_reference).collect();
        let mut names: Vec<&str> = table.iter().map(|v| v.name).collect();
        vrs.sort_unstable();
        names.sort_unstable();
        vrs.dedup();
        names.dedup();
        assert_eq!(vrs.len(), table.len());
        assert_eq!(names.len(), table.len());
    }

    #[test]
    fn every_parameter_row_writes_its_own_field() {
        for (i, spec) in real_parameters().enumerate() {
            let mut s = Settings::default();
            *(spec.field)(&mut s) = 12345.0;
            for (j, other) in real_parameters().enumerate() {
                let v = *(other.field)(&mut s);
                assert_eq!(v == 12345.0, i == j, "{} wrote {}", spec.name, other.name);
            }
        }
    }

    #[test]
    fn rotor_parameter_dependencies_name_real_parameters() {
        for name in ROTOR_PARAMETERS {
            assert!(real_parameters().any(|p| p.name == *name), "{name}");
        }
    }
}
