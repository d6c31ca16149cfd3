//! The tethered UAV's variable table: the single source of truth for every FMU variable.
//!
//! Value references: inputs 1…, outputs 101… (in [`tether_model::OUTPUTS`] order), parameters 201…
//! (in [`tether_model::PARAMETERS`] order), calculated parameters (the static equilibrium) 301….
//! Inputs are read from [`tether_model::INPUTS`] (name, unit, range, start, description), outputs
//! from `OUTPUTS` (name, unit or Boolean, description, feed-through) and parameters from
//! `PARAMETERS` (name, unit, range, tunable) with start values from `Parameters::default()`, so
//! nothing about an input, an output or a parameter is written twice.

pub use fmi_shell::variables::describe;
use fmi_shell::variables::{
    markdown_table, Causality, Dependency, Initial, Variability, Variable, VariableType,
};
use tether_model::{OutputKind, ParamKind, Parameters, StaticSummary, INPUTS, OUTPUTS, PARAMETERS};

/// How the model reads and writes a variable of the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UavKey {
    /// Input `i` of [`tether_model::Inputs::to_array`].
    Input(usize),
    /// Output `i` of [`tether_model::OUTPUTS`] (and of [`tether_model::output_array`]).
    Output(usize),
    /// Parameter `i` of [`PARAMETERS`].
    Parameter(usize),
    /// Field `i` of [`STATICS`].
    Static(usize),
    /// FMI 3.0 only: the structural parameter `cable_points` ([`crate::variables_fmi3`]).
    CablePoints,
    /// FMI 3.0 only: coordinate `i` (0: x, 1: y) of the cable shape, an array output.
    CableShape(usize),
}

/// A field of the static equilibrium exposed as a calculated parameter.
pub struct StaticSpec {
    /// Variable name.
    pub name: &'static str,
    /// Unit (`None` for the Boolean `static_physical`).
    pub unit: Option<&'static str>,
    /// Description.
    pub description: &'static str,
    /// Reads the field (Booleans as 0/1).
    pub get: fn(&StaticSummary) -> f64,
}

macro_rules! statik {
    ($name:literal, $field:ident, $unit:expr, $desc:literal) => {
        StaticSpec {
            name: $name,
            unit: $unit,
            description: $desc,
            get: |s| s.$field,
        }
    };
}

/// The static equilibrium (at the start inputs) as calculated parameters.
#[rustfmt::skip]
pub const STATICS: [StaticSpec; 11] = [
    statik!("static_top_tension", top_tension, Some("N"), "Static top tension P(l)"),
    statik!("static_top_angle", top_angle, Some("rad"), "Static top angle theta0(l) above +x"),
    statik!("static_bottom_tension", bottom_tension, Some("N"), "Static bottom tension P(0)"),
    statik!("static_bottom_angle", bottom_angle, Some("rad"), "Static anchor angle theta0(0) above +x"),
    statik!("static_uav_x", uav_x, Some("m"), "Static UAV position x_l"),
    statik!("static_uav_y", uav_y, Some("m"), "Static UAV height y_l"),
    statik!("static_lowest_height", lowest_height, Some("m"), "Static height of the lowest cable point"),
    statik!("static_lowest_s", lowest_s, Some("m"), "Arc length of the static lowest cable point"),
    statik!("static_on_ground_length", on_ground_length, Some("m"), "Static cable length resting on the ground"),
    StaticSpec { name: "static_physical", unit: None, description: "Whether the static state is physical (cable and UAV not below the anchor)", get: |s| if s.physical { 1.0 } else { 0.0 } },
    statik!("static_uav_z", uav_z, Some("m"), "Static UAV position z_l across the paper's plane (0 unless uav_dynamics = rigid_body with wind_direction other than 0)"),
];

/// Parameters the static equilibrium cannot depend on beyond [`NOT_AT_REST`]: the time-dependent
/// gust (the outputs at the start time do, through the total wind).
const NOT_IN_STATICS: &[&str] = &[
    "gust_amplitude",
    "gust_period",
    "gust_start",
    "gust_mode",
    "gust_direction",
];

/// Parameters that act only on motion or on whether initialization is allowed, never on the values
/// at the static equilibrium: the step, the gate for unphysical statics, and the damping terms
/// (every velocity is zero at rest). Neither the initial outputs nor the statics depend on them.
pub(crate) const NOT_AT_REST: &[&str] = &[
    "solver_step",
    "allow_unphysical_statics",
    "lumped_axial_damping",
    "ground_damping",
];

fn dependent(names: impl IntoIterator<Item = &'static str>) -> Vec<Dependency> {
    names
        .into_iter()
        .map(|name| Dependency {
            name,
            kind: "dependent",
        })
        .collect()
}

fn parameter_variable(index: usize, defaults: &Parameters) -> Variable<UavKey> {
    let spec = &PARAMETERS[index];
    let start = (spec.get)(defaults);
    let kind = match spec.kind {
        ParamKind::Real { unit } => VariableType::Real {
            unit: (unit != "1" && !unit.is_empty()).then_some(unit),
            min: spec.min,
            max: spec.max,
            min_exclusive: spec.min_exclusive,
            start: Some(start),
        },
        ParamKind::Integer => VariableType::Integer {
            min: spec.min as i32,
            max: spec.max as i32,
            start: Some(start as i32),
        },
        ParamKind::Boolean => VariableType::Boolean {
            start: Some(start != 0.0),
        },
        ParamKind::Selector {
            type_name,
            items,
            first,
        } => VariableType::Selector {
            type_name,
            items,
            first: first as i32,
            start: Some(start as i32),
        },
    };
    let description = if spec.symbol.is_empty() {
        spec.description.to_string()
    } else {
        format!("{} [{}]", spec.description, spec.symbol)
    };
    Variable {
        value_reference: 201 + index as u32,
        name: spec.name,
        description,
        causality: Causality::Parameter,
        variability: if spec.tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        },
        initial: None,
        kind,
        output_dependencies: Vec::new(),
        initial_dependencies: Vec::new(),
        key: UavKey::Parameter(index),
    }
}

/// Builds the variable table. Everyone reaches it through one door, [`fmi_shell::FmuModel::variables`]
/// (`TetheredUav::variables()`): the FMU builds it once per instance, library users (tests, the
/// command line) when they need it. No static caches it: a heap-allocated static of a shared library
/// leaks every time a master unloads it.
pub fn build_table() -> Vec<Variable<UavKey>> {
    let defaults = Parameters::default();
    let every_known: Vec<&'static str> = INPUTS
        .iter()
        .map(|input| input.name)
        .chain(PARAMETERS.iter().map(|p| p.name))
        .filter(|n| !NOT_AT_REST.contains(n))
        .collect();
    let static_knowns: Vec<&'static str> = every_known
        .iter()
        .copied()
        .filter(|n| !NOT_IN_STATICS.contains(n))
        .collect();
    let mut table = Vec::new();
    for (i, input) in INPUTS.iter().enumerate() {
        table.push(Variable {
            value_reference: 1 + i as u32,
            name: input.name,
            description: input.description.to_string(),
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            kind: VariableType::Real {
                unit: Some(input.unit),
                min: input.min,
                max: input.max,
                min_exclusive: false,
                start: Some(input.default),
            },
            output_dependencies: Vec::new(),
            initial_dependencies: Vec::new(),
            key: UavKey::Input(i),
        });
    }
    for (i, out) in OUTPUTS.iter().enumerate() {
        let (variability, kind) = match out.kind {
            OutputKind::Boolean => (Variability::Discrete, VariableType::Boolean { start: None }),
            OutputKind::Real { unit } => (
                Variability::Continuous,
                VariableType::Real {
                    // a dimensionless output ("1": the quaternion, the inflow ratio) has no unit
                    unit: (unit != "1").then_some(unit),
                    min: f64::NEG_INFINITY,
                    max: f64::INFINITY,
                    min_exclusive: false,
                    start: None,
                },
            ),
        };
        table.push(Variable {
            value_reference: 101 + i as u32,
            name: out.name,
            description: out.description.to_string(),
            causality: Causality::Output,
            variability,
            initial: Some(Initial::Calculated),
            kind,
            output_dependencies: dependent(out.feedthrough.iter().copied()),
            initial_dependencies: dependent(every_known.iter().copied()),
            key: UavKey::Output(i),
        });
    }
    for i in 0..PARAMETERS.len() {
        table.push(parameter_variable(i, &defaults));
    }
    for (i, s) in STATICS.iter().enumerate() {
        table.push(Variable {
            value_reference: 301 + i as u32,
            name: s.name,
            description: s.description.to_string(),
            causality: Causality::CalculatedParameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Calculated),
            kind: match s.unit {
                None => VariableType::Boolean { start: None },
                Some(unit) => VariableType::Real {
                    unit: Some(unit),
                    min: f64::NEG_INFINITY,
                    max: f64::INFINITY,
                    min_exclusive: false,
                    start: None,
                },
            },
            output_dependencies: Vec::new(),
            initial_dependencies: dependent(static_knowns.iter().copied()),
            key: UavKey::Static(i),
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

    /// The initial unknowns leave out [`NOT_AT_REST`]: changing any of those parameters must leave
    /// the initial outputs and the static state unchanged to the last bit, in both tether models.
    #[test]
    fn initial_unknowns_do_not_depend_on_what_they_leave_out() {
        use tether_model::{
            build_simulation, output_array, InputSignal, Inputs, OperatingPoint, Parameters,
            TetherKind, TetherSystem,
        };
        let galerkin = Parameters {
            tether_model: TetherKind::Galerkin,
            ..Parameters::default()
        };
        let cases = [
            (Parameters::default(), OperatingPoint::default()),
            (
                galerkin,
                OperatingPoint {
                    wind_speed: 5.0,
                    rotor_speeds: [555.0; 4],
                    wind_direction: 0.0,
                },
            ),
        ];
        let at_rest = |p: &Parameters, op: &OperatingPoint| {
            let mut sim = build_simulation(p, op, 0.0).unwrap();
            let u = InputSignal::constant(Inputs {
                wind_speed: op.wind_speed,
                rotor_speeds: op.rotor_speeds,
                ..Default::default()
            });
            (
                output_array(&sim.outputs(&u)).map(f64::to_bits),
                *sim.system().statics(),
            )
        };
        for (params, op) in &cases {
            let reference = at_rest(params, op);
            for name in NOT_AT_REST {
                let spec = tether_model::params::param_spec(name).unwrap();
                let mut changed = params.clone();
                let v = (spec.get)(params);
                let new = match spec.kind {
                    tether_model::ParamKind::Boolean => 1.0 - v,
                    _ => 0.5 * v,
                };
                spec.apply(&mut changed, new).unwrap();
                assert_eq!(
                    at_rest(&changed, op),
                    reference,
                    "{name} changed the state at rest"
                );
            }
        }
    }
}
