//! The case to simulate: a preset, `--set name=value` overrides and the tether model.
//!
//! Names are the FMU's: every entry of [`PARAMETERS`] and of [`INPUTS`] (and `rotor_speed` or
//! `rotor_speeds`, the name the models' fixes use, for all four rotors at once). Selectors take
//! their number or their item name (`tether_model=galerkin`), Booleans 0/1 or true/false.

use crate::error::CliError;
use clap::{Args, ValueEnum};
use tether_model::params::inputs::ROTOR_SPEED_INDICES;
use tether_model::params::{input_spec, param_spec, ALL_ROTOR_SPEEDS};
use tether_model::{
    Inputs, OperatingPoint, ParamError, ParamKind, Parameters, Preset, TetherKind, INPUTS,
    PARAMETERS,
};

/// A preset by its command-line name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PresetName {
    /// Table 1 as printed (V̄ = 5 m/s, Ω = 482 rad/s; Galerkin statics unphysical).
    PaperBase,
    /// Table 2 wind tunnel (l = 14 m), Table 1 for the rest.
    PaperTunnel,
    /// Table 1 with Ω = 555 rad/s: the cable is fully suspended.
    Suspended,
}

impl PresetName {
    fn preset(self) -> Result<Preset, CliError> {
        let name = self
            .to_possible_value()
            .map(|v| v.get_name().to_string())
            .unwrap_or_default();
        Preset::from_name(&name).ok_or_else(|| CliError::Usage(format!("unknown preset '{name}'")))
    }
}

/// The tether model by its command-line name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelName {
    /// Lumped-mass segments with ground contact.
    Lumped,
    /// The paper's Galerkin model (`galerkin_modes` per direction, 2 by default).
    Galerkin,
}

/// The arguments every subcommand shares to say which case to run.
#[derive(Debug, Clone, Args)]
pub struct CaseArgs {
    /// Starting point of the parameters and the operating point.
    #[arg(long, value_enum, default_value = "paper-base")]
    pub preset: PresetName,
    /// Override one parameter or input by its FMU name (repeatable), e.g. `--set cable_length=150`.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Tether model (overrides `tether_model` of the preset and of `--set`).
    #[arg(long, value_enum)]
    pub model: Option<ModelName>,
}

/// Parameters and inputs of one run (the inputs constant over it).
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// The physical and numerical parameters.
    pub params: Parameters,
    /// Wind speed and rotor speeds: the inputs the static state is computed at.
    pub op: OperatingPoint,
    /// The vertical wind input `vertical_wind_speed` (m/s, up positive; docs/model.md §14.4).
    pub vertical_wind_speed: f64,
}

/// The names that set all four rotor speeds at once: the command line's own and the one the
/// models' fixes use.
const ALL_ROTORS: [&str; 2] = ["rotor_speed", ALL_ROTOR_SPEEDS];

impl Case {
    /// A case of `params` at the operating point `op` without vertical wind (the input's default).
    pub fn new(params: Parameters, op: OperatingPoint) -> Self {
        Case {
            params,
            op,
            vertical_wind_speed: Inputs::defaults().vertical_wind_speed,
        }
    }

    /// The case the arguments describe, every override checked.
    pub fn from_args(args: &CaseArgs) -> Result<Self, CliError> {
        let (params, op) = args.preset.preset()?.build();
        let mut case = Case::new(params, op);
        for assignment in &args.set {
            let (name, text) = split_assignment(assignment)?;
            let value = parse_value(name, text)?;
            case.set(name, value)?;
        }
        if let Some(model) = args.model {
            case.params.tether_model = match model {
                ModelName::Lumped => TetherKind::Lumped,
                ModelName::Galerkin => TetherKind::Galerkin,
            };
        }
        Ok(case)
    }

    /// The inputs of the run, in [`INPUTS`] order.
    pub fn inputs(&self) -> Inputs {
        Inputs {
            wind_speed: self.op.wind_speed,
            rotor_speeds: self.op.rotor_speeds,
            vertical_wind_speed: self.vertical_wind_speed,
            wind_direction: self.op.wind_direction,
        }
    }

    /// Sets a parameter or an input by name, checking its range; on error nothing changes.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), CliError> {
        let mut inputs = self.inputs().to_array();
        if let Some((i, input)) = input_spec(name) {
            input.check(value).map_err(usage)?;
            inputs[i] = value;
        } else if let Some(&all) = ALL_ROTORS.iter().find(|n| **n == name) {
            // the range of one rotor, named as the user wrote it
            let rotor = &INPUTS[ROTOR_SPEED_INDICES[0]];
            rotor
                .check(value)
                .map_err(|e| usage(ParamError { name: all, ..e }))?;
            for i in ROTOR_SPEED_INDICES {
                inputs[i] = value;
            }
        } else {
            return self
                .params
                .set_by_name(name, value)
                .map_err(|e| CliError::Usage(unknown_hint(name, e)));
        }
        let inputs = Inputs::from_array(inputs);
        self.op = OperatingPoint {
            wind_speed: inputs.wind_speed,
            rotor_speeds: inputs.rotor_speeds,
            wind_direction: inputs.wind_direction,
        };
        self.vertical_wind_speed = inputs.vertical_wind_speed;
        Ok(())
    }
}

fn usage(e: ParamError) -> CliError {
    CliError::Usage(e.to_string())
}

/// The unit of a settable name ("" for integers, Booleans and selectors).
pub fn unit_of(name: &str) -> &'static str {
    if let Some((_, input)) = input_spec(name) {
        return input.unit;
    }
    if ALL_ROTORS.contains(&name) {
        return INPUTS[ROTOR_SPEED_INDICES[0]].unit;
    }
    match param_spec(name).map(|s| s.kind) {
        Some(ParamKind::Real { unit }) => unit,
        _ => "",
    }
}

/// Whether `name` is a settable name.
pub fn is_known_name(name: &str) -> bool {
    input_spec(name).is_some() || ALL_ROTORS.contains(&name) || param_spec(name).is_some()
}

fn unknown_hint(name: &str, message: String) -> String {
    if is_known_name(name) {
        message
    } else {
        format!("{message} (`tuav parameters` lists every name)")
    }
}

/// Splits `name=value`.
pub fn split_assignment(text: &str) -> Result<(&str, &str), CliError> {
    match text.split_once('=') {
        Some((name, value)) if !name.trim().is_empty() && !value.trim().is_empty() => {
            Ok((name.trim(), value.trim()))
        }
        _ => Err(CliError::Usage(format!(
            "'{text}' is not of the form name=value"
        ))),
    }
}

/// Parses a value for `name`: a number, a selector item name, or true/false.
pub fn parse_value(name: &str, text: &str) -> Result<f64, CliError> {
    if !is_known_name(name) {
        return Err(CliError::Usage(format!(
            "unknown parameter '{name}' (`tuav parameters` lists every name)"
        )));
    }
    if let Ok(v) = text.parse::<f64>() {
        return Ok(v);
    }
    let spec = param_spec(name);
    match spec.map(|s| s.kind) {
        Some(ParamKind::Boolean) => match text {
            "true" | "yes" | "on" => return Ok(1.0),
            "false" | "no" | "off" => return Ok(0.0),
            _ => {}
        },
        Some(ParamKind::Selector { items, first, .. }) => {
            if let Some(i) = items.iter().position(|(item, _)| *item == text) {
                return Ok((i as i64 + first) as f64);
            }
        }
        _ => {}
    }
    let allowed = spec
        .map(|s| s.allowed())
        .unwrap_or_else(|| "a number".to_string());
    Err(CliError::Usage(format!(
        "parameter {name} = {text} is not a valid value: allowed {allowed}"
    )))
}

/// Prints every settable name with its unit, allowed range, default and description.
pub fn print_parameter_table() {
    let p = Parameters::default();
    println!(
        "{:<36} {:<8} {:<28} {:>12}  description",
        "name", "unit", "allowed", "default"
    );
    for spec in PARAMETERS {
        let unit = match spec.kind {
            ParamKind::Real { unit } => unit,
            _ => "",
        };
        println!(
            "{:<36} {:<8} {:<28} {:>12}  {}",
            spec.name,
            unit,
            spec.allowed(),
            (spec.get)(&p),
            spec.description
        );
    }
    for input in &INPUTS {
        println!(
            "{:<36} {:<8} {:<28} {:>12}  {} (input)",
            input.name,
            input.unit,
            input.allowed(),
            input.default,
            input.description
        );
    }
    let rotor = &INPUTS[ROTOR_SPEED_INDICES[0]];
    println!(
        "{:<36} {:<8} {:<28} {:>12}  All four rotor speeds at once (also `{ALL_ROTOR_SPEEDS}`)",
        ALL_ROTORS[0],
        rotor.unit,
        rotor.allowed(),
        rotor.default
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(set: &[&str]) -> CaseArgs {
        CaseArgs {
            preset: PresetName::PaperBase,
            set: set.iter().map(|s| s.to_string()).collect(),
            model: None,
        }
    }

    #[test]
    fn presets_map_to_the_library_presets() {
        for (name, preset) in [
            (PresetName::PaperBase, Preset::PaperBase),
            (PresetName::PaperTunnel, Preset::PaperTunnel),
            (PresetName::Suspended, Preset::Suspended),
        ] {
            assert_eq!(name.preset().unwrap(), preset);
        }
    }

    #[test]
    fn set_reaches_parameters_inputs_and_selectors() {
        let c = Case::from_args(&args(&[
            "cable_length=150",
            "wind_speed=7",
            "rotor_speed_3=500",
            "tether_model=galerkin",
            "ground_contact=false",
        ]))
        .unwrap();
        assert_eq!(c.params.cable_length, 150.0);
        assert_eq!(c.op.wind_speed, 7.0);
        assert_eq!(c.op.rotor_speeds, [482.0, 482.0, 500.0, 482.0]);
        assert_eq!(c.params.tether_model, TetherKind::Galerkin);
        assert!(!c.params.ground_contact);
        assert_eq!(unit_of("cable_length"), "m");
        assert_eq!(unit_of("rotor_speed_2"), "rad/s");
        assert_eq!(unit_of("galerkin_modes"), "");
    }

    #[test]
    fn model_flag_wins_over_set() {
        let mut a = args(&["tether_model=galerkin"]);
        a.model = Some(ModelName::Lumped);
        assert_eq!(
            Case::from_args(&a).unwrap().params.tether_model,
            TetherKind::Lumped
        );
    }

    #[test]
    fn errors_name_parameter_value_and_range() {
        let e = Case::from_args(&args(&["cable_length=-3"])).unwrap_err();
        let m = e.to_string();
        assert!(
            m.contains("cable_length") && m.contains("-3") && m.contains("> 0"),
            "{m}"
        );
        assert_eq!(e.exit_code(), 2);
        let m = Case::from_args(&args(&["rotor_speed=-1"]))
            .unwrap_err()
            .to_string();
        assert!(m.contains("rotor_speed = -1") && m.contains(">= 0"), "{m}");
        let m = Case::from_args(&args(&["no_such=1"]))
            .unwrap_err()
            .to_string();
        assert!(m.contains("unknown parameter 'no_such'"), "{m}");
        let m = Case::from_args(&args(&["tether_model=fem"]))
            .unwrap_err()
            .to_string();
        assert!(
            m.contains("tether_model = fem") && m.contains("galerkin"),
            "{m}"
        );
        assert!(Case::from_args(&args(&["cable_length"])).is_err());
    }
}
