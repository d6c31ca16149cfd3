//! The controller's variable table: the single source of truth for every FMU variable.
//!
//! Value references: inputs from 1 ([`INPUTS`] order, the names of docs/vehicle-interface.md, "The
//! flight controller's names"), outputs from 101 ([`REAL_OUTPUTS`] order, then `saturated`),
//! parameters from 201 ([`PARAMETERS`] order, then the selector `integrator_start`), each with
//! its start value from `Settings::default()`.

use crate::controller::{Command, Measurements};
use crate::settings::Settings;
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
    /// Real parameter `i` of [`PARAMETERS`].
    Parameter(usize),
    /// The selector `integrator_start`.
    IntegratorStart,
}

/// Items of the `IntegratorStart` selector, numbered from 1.
pub const INTEGRATOR_START_ITEMS: &[(&str, &str)] = &[
    (
        "command",
        "the velocity integrators start at what the command in force makes (bumpless: a UAV in equilibrium stays)",
    ),
    ("zero", "the velocity integrators start at 0"),
];

/// The selector value of [`Settings::bumpless_start`].
pub fn integrator_start_value(bumpless: bool) -> i32 {
    if bumpless {
        1
    } else {
        2
    }
}

/// [`Settings::bumpless_start`] of a selector value (the shell checks the range).
pub fn integrator_start_of(value: i32) -> Option<bool> {
    match value {
        1 => Some(true),
        2 => Some(false),
        _ => None,
    }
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

/// Positions: ±100 km, beyond any tether; speeds ±1000 m/s; body rates ±10⁴ rad/s (a tumbling UAV
/// stays far below); an angle setpoint within one turn either way.
const POSITION: f64 = 1e5;
const SPEED: f64 = 1e3;
const BODY_RATE: f64 = 1e4;
const YAW: f64 = 2.0 * std::f64::consts::PI;

/// The inputs.
#[rustfmt::skip]
pub const INPUTS: [InputSpec; 17] = [
    InputSpec { name: "uav_x", unit: "m", start: 0.0, min: -POSITION, max: POSITION, description: "UAV position x, world frame (downwind; connect TetheredUAV.uav_x)", field: |m| &mut m.position[0] },
    InputSpec { name: "uav_y", unit: "m", start: 0.0, min: -POSITION, max: POSITION, description: "UAV position y, world frame (up)", field: |m| &mut m.position[1] },
    InputSpec { name: "uav_z", unit: "m", start: 0.0, min: -POSITION, max: POSITION, description: "UAV position z, world frame (z = x cross y)", field: |m| &mut m.position[2] },
    InputSpec { name: "uav_vx", unit: "m/s", start: 0.0, min: -SPEED, max: SPEED, description: "UAV velocity x, world frame", field: |m| &mut m.velocity[0] },
    InputSpec { name: "uav_vy", unit: "m/s", start: 0.0, min: -SPEED, max: SPEED, description: "UAV velocity y, world frame", field: |m| &mut m.velocity[1] },
    InputSpec { name: "uav_vz", unit: "m/s", start: 0.0, min: -SPEED, max: SPEED, description: "UAV velocity z, world frame", field: |m| &mut m.velocity[2] },
    InputSpec { name: "uav_qw", unit: "", start: 1.0, min: -1.0, max: 1.0, description: "Attitude quaternion q_w, body FRD to NED = (x, z, -y) of the world; |q| = 1 within 1e-3", field: |m| &mut m.attitude[0] },
    InputSpec { name: "uav_qx", unit: "", start: 0.0, min: -1.0, max: 1.0, description: "Attitude quaternion q_x", field: |m| &mut m.attitude[1] },
    InputSpec { name: "uav_qy", unit: "", start: 0.0, min: -1.0, max: 1.0, description: "Attitude quaternion q_y", field: |m| &mut m.attitude[2] },
    InputSpec { name: "uav_qz", unit: "", start: 0.0, min: -1.0, max: 1.0, description: "Attitude quaternion q_z", field: |m| &mut m.attitude[3] },
    InputSpec { name: "uav_roll_rate", unit: "rad/s", start: 0.0, min: -BODY_RATE, max: BODY_RATE, description: "Body roll rate p (FRD)", field: |m| &mut m.body_rates[0] },
    InputSpec { name: "uav_pitch_rate", unit: "rad/s", start: 0.0, min: -BODY_RATE, max: BODY_RATE, description: "Body pitch rate q (FRD)", field: |m| &mut m.body_rates[1] },
    InputSpec { name: "uav_yaw_rate", unit: "rad/s", start: 0.0, min: -BODY_RATE, max: BODY_RATE, description: "Body yaw rate r (FRD)", field: |m| &mut m.body_rates[2] },
    InputSpec { name: "setpoint_x", unit: "m", start: 0.0, min: -POSITION, max: POSITION, description: "Position setpoint x, world frame", field: |m| &mut m.setpoint[0] },
    InputSpec { name: "setpoint_y", unit: "m", start: 0.0, min: -POSITION, max: POSITION, description: "Position setpoint y (height), world frame", field: |m| &mut m.setpoint[1] },
    InputSpec { name: "setpoint_z", unit: "m", start: 0.0, min: -POSITION, max: POSITION, description: "Position setpoint z, world frame", field: |m| &mut m.setpoint[2] },
    InputSpec { name: "setpoint_yaw", unit: "rad", start: 0.0, min: -YAW, max: YAW, description: "Yaw setpoint (from +x towards +z, the nose direction)", field: |m| &mut m.setpoint_yaw },
];

/// The measurements at the inputs' start values.
pub fn start_measurements() -> Measurements {
    let mut m = Measurements {
        position: [0.0; 3],
        velocity: [0.0; 3],
        attitude: [0.0; 4],
        body_rates: [0.0; 3],
        setpoint: [0.0; 3],
        setpoint_yaw: 0.0,
    };
    for spec in &INPUTS {
        *(spec.field)(&mut m) = spec.start;
    }
    m
}

/// One Real output: name, unit, description, how it reads a [`Command`].
pub struct OutputSpec {
    /// Variable name.
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// Description.
    pub description: &'static str,
    /// Reads the value.
    pub get: fn(&Command) -> f64,
}

/// The Real outputs (the Boolean `saturated` follows them).
#[rustfmt::skip]
pub const REAL_OUTPUTS: [OutputSpec; 6] = [
    OutputSpec { name: "rotor_speed_1", unit: "rad/s", description: "Commanded speed of rotor 1, front right (connect TetheredUAV.rotor_speed_1)", get: |c| c.rotor_speeds[0] },
    OutputSpec { name: "rotor_speed_2", unit: "rad/s", description: "Commanded speed of rotor 2, rear left", get: |c| c.rotor_speeds[1] },
    OutputSpec { name: "rotor_speed_3", unit: "rad/s", description: "Commanded speed of rotor 3, front left", get: |c| c.rotor_speeds[2] },
    OutputSpec { name: "rotor_speed_4", unit: "rad/s", description: "Commanded speed of rotor 4, rear right", get: |c| c.rotor_speeds[3] },
    OutputSpec { name: "collective_thrust", unit: "N", description: "Collective thrust asked of the mixer by the command in force (before its saturation handling)", get: |c| c.collective_thrust },
    OutputSpec { name: "tilt_setpoint", unit: "rad", description: "Tilt of the attitude setpoint of the command in force", get: |c| c.tilt_setpoint },
];

/// One Real parameter of [`Settings`].
pub struct ParameterSpec {
    /// Variable name.
    pub name: &'static str,
    /// SI unit (empty: dimensionless).
    pub unit: &'static str,
    /// Smallest allowed value.
    pub min: f64,
    /// Whether `min` itself is excluded.
    pub min_exclusive: bool,
    /// Largest allowed value.
    pub max: f64,
    /// Whether it may change between communication points.
    pub tunable: bool,
    /// Description (with the symbol of docs/flight-control.md).
    pub description: &'static str,
    /// The field of [`Settings`].
    pub field: fn(&mut Settings) -> &mut f64,
}

const GAIN: f64 = 1e6;

// The vehicle coefficients and the filter cutoffs have positive lower bounds rather than "> 0": a
// denormal k_T or k_Q would make the mixer's matrix numerically singular, a denormal cutoff an
// infinite filter time constant; the bounds are far below any real UAV's (k_T of the paper's is
// 6.1e-5 N.s2).

/// The Real parameters: the gains (tunable, a new value applies from the next sample on), the
/// limits, the vehicle model the law inverts and the sampling (fixed).
#[rustfmt::skip]
pub const PARAMETERS: [ParameterSpec; 39] = [
    ParameterSpec { name: "horizontal_position_gain", unit: "1/s", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Horizontal velocity setpoint per metre of position error [K_xy]", field: |s| &mut s.position_gain[0] },
    ParameterSpec { name: "vertical_position_gain", unit: "1/s", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Vertical velocity setpoint per metre of height error [K_z]", field: |s| &mut s.position_gain[1] },
    ParameterSpec { name: "horizontal_speed_max", unit: "m/s", min: 0.0, min_exclusive: true, max: SPEED, tunable: true, description: "Largest horizontal velocity setpoint [v_xy,max]", field: |s| &mut s.speed_max[0] },
    ParameterSpec { name: "vertical_speed_max", unit: "m/s", min: 0.0, min_exclusive: true, max: SPEED, tunable: true, description: "Largest vertical velocity setpoint [v_z,max]", field: |s| &mut s.speed_max[1] },
    ParameterSpec { name: "horizontal_velocity_proportional_gain", unit: "1/s", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Horizontal acceleration per m/s of velocity error [K_p]", field: |s| &mut s.velocity[0].proportional },
    ParameterSpec { name: "horizontal_velocity_integral_gain", unit: "1/s2", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Horizontal acceleration per metre of integrated velocity error [K_i]", field: |s| &mut s.velocity[0].integral },
    ParameterSpec { name: "horizontal_velocity_derivative_gain", unit: "", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Horizontal acceleration per m/s2 of measured (low-passed) acceleration, subtracted [K_d]", field: |s| &mut s.velocity[0].derivative },
    ParameterSpec { name: "horizontal_velocity_integral_limit", unit: "m/s2", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Limit of the horizontal velocity integrators (room for the tether's steady pull over uav_mass) [I_max]", field: |s| &mut s.velocity[0].integral_limit },
    ParameterSpec { name: "vertical_velocity_proportional_gain", unit: "1/s", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Vertical acceleration per m/s of velocity error [K_p]", field: |s| &mut s.velocity[1].proportional },
    ParameterSpec { name: "vertical_velocity_integral_gain", unit: "1/s2", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Vertical acceleration per metre of integrated velocity error [K_i]", field: |s| &mut s.velocity[1].integral },
    ParameterSpec { name: "vertical_velocity_derivative_gain", unit: "", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Vertical acceleration per m/s2 of measured (low-passed) acceleration, subtracted [K_d]", field: |s| &mut s.velocity[1].derivative },
    ParameterSpec { name: "vertical_velocity_integral_limit", unit: "m/s2", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Limit of the vertical velocity integrator [I_max]", field: |s| &mut s.velocity[1].integral_limit },
    ParameterSpec { name: "velocity_derivative_cutoff", unit: "Hz", min: 1e-3, min_exclusive: false, max: 1e4, tunable: true, description: "Cutoff of the first-order low-pass on the velocity derivative [f_c]", field: |s| &mut s.velocity_derivative_cutoff },
    ParameterSpec { name: "tilt_max", unit: "rad", min: 0.0, min_exclusive: true, max: 1.5, tunable: true, description: "Largest tilt of the attitude setpoint [theta_max]", field: |s| &mut s.tilt_max },
    ParameterSpec { name: "force_feedforward_x", unit: "N", min: -1e5, min_exclusive: false, max: 1e5, tunable: true, description: "Expected external force on the UAV besides gravity, world x (e.g. the tether's static pull; 0: the integrators take it up) [F_ff]", field: |s| &mut s.force_feedforward[0] },
    ParameterSpec { name: "force_feedforward_y", unit: "N", min: -1e5, min_exclusive: false, max: 1e5, tunable: true, description: "Expected external force, world y (up)", field: |s| &mut s.force_feedforward[1] },
    ParameterSpec { name: "force_feedforward_z", unit: "N", min: -1e5, min_exclusive: false, max: 1e5, tunable: true, description: "Expected external force, world z", field: |s| &mut s.force_feedforward[2] },
    ParameterSpec { name: "roll_pitch_attitude_gain", unit: "1/s", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Roll and pitch rate setpoint per radian of attitude error [K_rp]", field: |s| &mut s.attitude_gain[0] },
    ParameterSpec { name: "yaw_attitude_gain", unit: "1/s", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Yaw rate setpoint per radian of yaw error [K_yaw]", field: |s| &mut s.attitude_gain[1] },
    ParameterSpec { name: "roll_pitch_rate_max", unit: "rad/s", min: 0.0, min_exclusive: true, max: BODY_RATE, tunable: true, description: "Largest roll and pitch rate setpoint", field: |s| &mut s.rate_max[0] },
    ParameterSpec { name: "yaw_rate_max", unit: "rad/s", min: 0.0, min_exclusive: true, max: BODY_RATE, tunable: true, description: "Largest yaw rate setpoint", field: |s| &mut s.rate_max[1] },
    ParameterSpec { name: "roll_pitch_rate_proportional_gain", unit: "N.m.s/rad", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Roll and pitch torque per rad/s of rate error [K_p]", field: |s| &mut s.rate[0].proportional },
    ParameterSpec { name: "roll_pitch_rate_integral_gain", unit: "N.m/rad", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Roll and pitch torque per radian of integrated rate error [K_i]", field: |s| &mut s.rate[0].integral },
    ParameterSpec { name: "roll_pitch_rate_derivative_gain", unit: "N.m.s2/rad", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Roll and pitch torque per rad/s2 of measured (low-passed) angular acceleration, subtracted [K_d]", field: |s| &mut s.rate[0].derivative },
    ParameterSpec { name: "roll_pitch_rate_integral_limit", unit: "N.m", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Limit of the roll and pitch rate integrators [I_max]", field: |s| &mut s.rate[0].integral_limit },
    ParameterSpec { name: "yaw_rate_proportional_gain", unit: "N.m.s/rad", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Yaw torque per rad/s of yaw rate error [K_p]", field: |s| &mut s.rate[1].proportional },
    ParameterSpec { name: "yaw_rate_integral_gain", unit: "N.m/rad", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Yaw torque per radian of integrated yaw rate error [K_i]", field: |s| &mut s.rate[1].integral },
    ParameterSpec { name: "yaw_rate_derivative_gain", unit: "N.m.s2/rad", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Yaw torque per rad/s2 of measured (low-passed) yaw acceleration, subtracted [K_d]", field: |s| &mut s.rate[1].derivative },
    ParameterSpec { name: "yaw_rate_integral_limit", unit: "N.m", min: 0.0, min_exclusive: false, max: GAIN, tunable: true, description: "Limit of the yaw rate integrator [I_max]", field: |s| &mut s.rate[1].integral_limit },
    ParameterSpec { name: "rate_derivative_cutoff", unit: "Hz", min: 1e-3, min_exclusive: false, max: 1e4, tunable: true, description: "Cutoff of the first-order low-pass on the rate derivative [f_c]", field: |s| &mut s.rate_derivative_cutoff },
    ParameterSpec { name: "uav_mass", unit: "kg", min: 0.0, min_exclusive: true, max: 1e4, tunable: false, description: "UAV mass the thrust is computed for (TetheredUAV.uav_mass) [m]", field: |s| &mut s.uav_mass },
    ParameterSpec { name: "gravity", unit: "m/s2", min: 0.0, min_exclusive: false, max: 100.0, tunable: false, description: "Gravitational acceleration (TetheredUAV.gravity) [g]", field: |s| &mut s.gravity },
    ParameterSpec { name: "lift_coefficient", unit: "N.s2", min: 1e-9, min_exclusive: false, max: 1.0, tunable: false, description: "Rotor thrust per squared speed, T_i = k_T Omega_i^2 (TetheredUAV.lift_coefficient, k1) [k_T]", field: |s| &mut s.lift_coefficient },
    ParameterSpec { name: "yaw_torque_coefficient", unit: "N.m.s2", min: 1e-12, min_exclusive: false, max: 1.0, tunable: false, description: "Rotor torque per squared speed, Q_i = k_Q Omega_i^2 (TetheredUAV.yaw_torque_coefficient) [k_Q]", field: |s| &mut s.yaw_torque_coefficient },
    ParameterSpec { name: "arm_length", unit: "m", min: 1e-3, min_exclusive: false, max: 10.0, tunable: false, description: "Centre of mass to rotor axis of the quad X (TetheredUAV.arm_length) [L]", field: |s| &mut s.arm_length },
    ParameterSpec { name: "rotor_speed_min", unit: "rad/s", min: 0.0, min_exclusive: false, max: 1e5, tunable: false, description: "Lowest rotor speed commanded [Omega_min]", field: |s| &mut s.rotor_speed_range[0] },
    ParameterSpec { name: "rotor_speed_max", unit: "rad/s", min: 0.0, min_exclusive: false, max: 1e5, tunable: false, description: "Highest rotor speed commanded [Omega_max]", field: |s| &mut s.rotor_speed_range[1] },
    ParameterSpec { name: "initial_rotor_speed", unit: "rad/s", min: 0.0, min_exclusive: false, max: 1e5, tunable: false, description: "Rotor speed put out until the first command is released at t_1 (TetheredUAV's static state uses the rotor speeds it is given)", field: |s| &mut s.initial_rotor_speed },
    ParameterSpec { name: "sample_period", unit: "s", min: 0.0, min_exclusive: true, max: 1e3, tunable: false, description: "Sample period; a command is applied one sample after its sample [T_s]", field: |s| &mut s.sample_period },
];

/// The parameters the outputs before the first sample depend on.
const INITIAL_OUTPUT_PARAMETERS: &[&str] = &[
    "rotor_speed_min",
    "rotor_speed_max",
    "initial_rotor_speed",
    "lift_coefficient",
];

/// `Some(unit)`, or `None` for a dimensionless variable (no `unit` attribute).
fn unit_of(unit: &'static str) -> Option<&'static str> {
    (!unit.is_empty()).then_some(unit)
}

fn output(
    value_reference: u32,
    name: &'static str,
    description: &str,
    kind: VariableType,
    key: ControllerKey,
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
        initial_dependencies: INITIAL_OUTPUT_PARAMETERS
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
            kind: VariableType::Real {
                unit: unit_of(spec.unit),
                min: spec.min,
                max: spec.max,
                min_exclusive: false,
                start: Some(spec.start),
            },
            output_dependencies: Vec::new(),
            initial_dependencies: Vec::new(),
            key: ControllerKey::Input(i),
        });
    }
    for (i, spec) in REAL_OUTPUTS.iter().enumerate() {
        let kind = VariableType::Real {
            unit: unit_of(spec.unit),
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
            min_exclusive: false,
            start: None,
        };
        table.push(output(
            101 + i as u32,
            spec.name,
            spec.description,
            kind,
            ControllerKey::Output(i),
        ));
    }
    table.push(output(
        101 + REAL_OUTPUTS.len() as u32,
        "saturated",
        "Whether a rotor limit cut the wrench of the command in force (roll/pitch scaled, thrust shifted or yaw reduced)",
        VariableType::Boolean { start: None },
        ControllerKey::Saturated,
    ));
    for (i, spec) in PARAMETERS.iter().enumerate() {
        let start = *(spec.field)(&mut defaults);
        table.push(Variable {
            value_reference: 201 + i as u32,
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
                unit: unit_of(spec.unit),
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
    table.push(Variable {
        value_reference: 201 + PARAMETERS.len() as u32,
        name: "integrator_start",
        description: "Where the velocity integrators start at the first sample".to_string(),
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: VariableType::Selector {
            type_name: "IntegratorStart",
            items: INTEGRATOR_START_ITEMS,
            first: 1,
            start: Some(integrator_start_value(defaults.bumpless_start)),
        },
        output_dependencies: Vec::new(),
        initial_dependencies: Vec::new(),
        key: ControllerKey::IntegratorStart,
    });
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
    fn value_references_and_names_are_unique_and_the_inputs_are_the_interface_names() {
        let table = build_table();
        let mut vrs: Vec<u32> = table.iter().map(|v| v.value_reference).collect();
        let mut names: Vec<&str> = table.iter().map(|v| v.name).collect();
        vrs.sort_unstable();
        names.sort_unstable();
        vrs.dedup();
        names.dedup();
        assert_eq!(vrs.len(), table.len());
        assert_eq!(names.len(), table.len());
        // docs/vehicle-interface.md, "The flight controller's names".
        let interface = "uav_x uav_y uav_z uav_vx uav_vy uav_vz uav_qw uav_qx uav_qy uav_qz \
            uav_roll_rate uav_pitch_rate uav_yaw_rate setpoint_x setpoint_y setpoint_z setpoint_yaw";
        let inputs: Vec<&str> = INPUTS.iter().map(|i| i.name).collect();
        assert_eq!(inputs, interface.split_whitespace().collect::<Vec<_>>());
    }

    #[test]
    fn every_row_writes_its_own_field() {
        for (i, spec) in PARAMETERS.iter().enumerate() {
            let mut s = Settings::default();
            *(spec.field)(&mut s) = 12345.0;
            for (j, other) in PARAMETERS.iter().enumerate() {
                let v = *(other.field)(&mut s);
                assert_eq!(v == 12345.0, i == j, "{} wrote {}", spec.name, other.name);
            }
        }
        for (i, spec) in INPUTS.iter().enumerate() {
            let mut m = start_measurements();
            *(spec.field)(&mut m) = 12345.0;
            for (j, other) in INPUTS.iter().enumerate() {
                assert_eq!(*(other.field)(&mut m) == 12345.0, i == j, "{}", spec.name);
            }
        }
    }

    #[test]
    fn the_defaults_are_within_their_declared_ranges() {
        let mut s = Settings::default();
        for spec in &PARAMETERS {
            let v = *(spec.field)(&mut s);
            let low = if spec.min_exclusive {
                v > spec.min
            } else {
                v >= spec.min
            };
            assert!(low && v <= spec.max, "{} = {v}", spec.name);
        }
        for name in INITIAL_OUTPUT_PARAMETERS {
            assert!(PARAMETERS.iter().any(|p| p.name == *name), "{name}");
        }
    }
}
