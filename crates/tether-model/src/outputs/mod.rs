//! The model's outputs, described once.
//!
//! [`OUTPUTS`] is the one table that describes each field of [`Outputs`] (name, unit or Boolean,
//! description with the paper's symbol, direct feed-through), in the style of the parameter table
//! [`crate::PARAMETERS`]. The FMU's output variables, the command line's CSV columns and units, and
//! the tests all read it, so nothing about an output is written twice.

use crate::signals::Inputs;
use crate::system::Outputs;
use std::fmt;

mod planar;
pub(crate) use planar::fill_planar_vehicle;

/// The type of an output's value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputKind {
    /// A real number with its SI unit as modelDescription.xml writes it (e.g. "N", "m/s").
    Real {
        /// The unit.
        unit: &'static str,
    },
    /// A Boolean, carried as 0.0 / 1.0 by [`OutputSpec::get`] and [`output_array`].
    Boolean,
}

/// The description of one output.
#[derive(Clone, Copy)]
pub struct OutputSpec {
    /// Name, as the FMU's output variable and the CSV column spell it: the field of [`Outputs`].
    pub name: &'static str,
    /// Real with its unit, or Boolean.
    pub kind: OutputKind,
    /// One-line description with the paper's symbol and equation where it has one.
    pub description: &'static str,
    /// Direct feed-through: the inputs ([`Inputs::NAMES`]) the output depends on at one instant
    /// with the state held fixed. Empty: a function of time and state alone.
    pub feedthrough: &'static [&'static str],
    /// Reads the value (Booleans as 0.0 / 1.0).
    pub get: fn(&Outputs) -> f64,
}

impl fmt::Debug for OutputSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("OutputSpec")
            .field("name", &self.name)
            .finish()
    }
}

impl OutputSpec {
    /// The unit of a Real output, `None` for a Boolean.
    pub fn unit(&self) -> Option<&'static str> {
        match self.kind {
            OutputKind::Real { unit } => Some(unit),
            OutputKind::Boolean => None,
        }
    }

    /// Whether the output is a Boolean.
    pub fn is_boolean(&self) -> bool {
        self.kind == OutputKind::Boolean
    }
}

/// Every input: the outputs that go through the rotor lift F_L (eq 16) and the wind.
const ALL_INPUTS: &[&str] = &Inputs::NAMES;
/// The horizontal wind only: the outputs that go through the total wind V(t) = V̄ + gust (eq 26).
const WIND: &[&str] = &["wind_speed"];
/// The vertical wind only.
const VERTICAL_WIND: &[&str] = &["vertical_wind_speed"];
/// Every wind input: the outputs that go through the air's velocity relative to the UAV in 3-D.
const ALL_WINDS: &[&str] = &["wind_speed", "vertical_wind_speed", "wind_direction"];
/// The horizontal wind and its direction: the horizontal wind vector.
const HORIZONTAL_WIND: &[&str] = &["wind_speed", "wind_direction"];
/// The four rotor speeds.
const ROTORS: &[&str] = &[
    "rotor_speed_1",
    "rotor_speed_2",
    "rotor_speed_3",
    "rotor_speed_4",
];
/// Rotor i's speed and every wind: its thrust by eq (16) in the wind at the UAV.
const ROTOR_IN_WIND: [&[&str]; 4] = [
    &[
        "wind_speed",
        "rotor_speed_1",
        "vertical_wind_speed",
        "wind_direction",
    ],
    &[
        "wind_speed",
        "rotor_speed_2",
        "vertical_wind_speed",
        "wind_direction",
    ],
    &[
        "wind_speed",
        "rotor_speed_3",
        "vertical_wind_speed",
        "wind_direction",
    ],
    &[
        "wind_speed",
        "rotor_speed_4",
        "vertical_wind_speed",
        "wind_direction",
    ],
];
/// Rotor i's speed alone.
const ROTOR: [&[&str]; 4] = [
    &["rotor_speed_1"],
    &["rotor_speed_2"],
    &["rotor_speed_3"],
    &["rotor_speed_4"],
];
/// No input: functions of the state alone.
const NONE: &[&str] = &[];

macro_rules! real {
    ($name:ident, $unit:expr, $feedthrough:expr, $desc:expr) => {
        OutputSpec {
            name: stringify!($name),
            kind: OutputKind::Real { unit: $unit },
            description: $desc,
            feedthrough: $feedthrough,
            get: |o| o.$name,
        }
    };
}

/// One entry of a per-rotor array of [`Outputs`]: `name_k` for rotor k = `index` + 1.
macro_rules! rotor {
    ($field:ident, $index:literal, $number:literal, $unit:expr, $feedthrough:expr, $desc:expr) => {
        OutputSpec {
            name: concat!(stringify!($field), "_", $number),
            kind: OutputKind::Real { unit: $unit },
            description: $desc,
            feedthrough: $feedthrough,
            get: |o| o.$field[$index],
        }
    };
}

macro_rules! boolean {
    ($name:ident, $feedthrough:expr, $desc:expr) => {
        OutputSpec {
            name: stringify!($name),
            kind: OutputKind::Boolean,
            description: $desc,
            feedthrough: $feedthrough,
            get: |o| if o.$name { 1.0 } else { 0.0 },
        }
    };
}

/// The table of all outputs, in the order the FMU lists them (value references 101…) and the CSV
/// writes them.
#[rustfmt::skip]
pub const OUTPUTS: &[OutputSpec] = &[
    real!(top_tension, "N", ALL_INPUTS, "Cable force on the UAV |T(l)| (force method)"),
    real!(bottom_tension, "N", ALL_INPUTS, "Cable force on the anchor |T(0)|"),
    real!(uav_tangential_displacement, "m", NONE, "UAV displacement along the static top tangent, u1(l)"),
    real!(uav_normal_displacement, "m", NONE, "UAV displacement along the static top normal, u2(l)"),
    real!(uav_x, "m", NONE, "UAV horizontal position relative to the anchor (downwind positive)"),
    real!(uav_y, "m", NONE, "UAV height relative to the anchor"),
    real!(uav_vx, "m/s", NONE, "UAV horizontal velocity"),
    real!(uav_vy, "m/s", NONE, "UAV vertical velocity"),
    real!(lift, "N", ALL_INPUTS, "Total rotor lift F_L (eq 16)"),
    real!(uav_drag, "N", ALL_WINDS, "Signed UAV drag F_D along the body axis (eq 14)"),
    real!(total_wind_speed, "m/s", WIND, "Horizontal wind at the UAV: wind_speed times the shear profile at its height, plus the gust (eq 26) and the turbulence (docs/model.md section 14)"),
    real!(cable_on_ground_length, "m", NONE, "Length of cable resting on the ground (0 for Galerkin)"),
    real!(cable_lowest_height, "m", NONE, "Height of the lowest cable point relative to the anchor"),
    boolean!(cable_slack, NONE, "Whether some part of the cable carries no tension"),
    real!(min_axial_force, "N", NONE, "Smallest axial force along the cable"),
    real!(uav_vertical_wind, "m/s", VERTICAL_WIND, "Vertical wind at the UAV: vertical_wind_speed plus the vertical turbulence (up positive)"),
    real!(uav_z, "m", NONE, "UAV position across the paper's plane, along z = x cross y (world frame, docs/vehicle-interface.md)"),
    real!(uav_vz, "m/s", NONE, "UAV velocity along z"),
    real!(uav_qw, "1", NONE, "UAV attitude quaternion (body FRD to navigation NED = (x, z, -y)), scalar part"),
    real!(uav_qx, "1", NONE, "UAV attitude quaternion, x part"),
    real!(uav_qy, "1", NONE, "UAV attitude quaternion, y part"),
    real!(uav_qz, "1", NONE, "UAV attitude quaternion, z part"),
    real!(uav_roll, "rad", NONE, "UAV roll (Z-Y-X Tait-Bryan angles of the attitude)"),
    real!(uav_pitch, "rad", NONE, "UAV pitch (the trim: -pitch_angle)"),
    real!(uav_yaw, "rad", NONE, "UAV yaw, from +x towards +z"),
    real!(uav_roll_rate, "rad/s", NONE, "UAV body rate p about body x"),
    real!(uav_pitch_rate, "rad/s", NONE, "UAV body rate q about body y"),
    real!(uav_yaw_rate, "rad/s", NONE, "UAV body rate r about body z"),
    real!(uav_ax, "m/s2", ALL_INPUTS, "UAV acceleration along x"),
    real!(uav_ay, "m/s2", ALL_INPUTS, "UAV acceleration along y"),
    real!(uav_az, "m/s2", ALL_INPUTS, "UAV acceleration along z"),
    real!(top_tension_x, "N", ALL_INPUTS, "Cable force on the UAV along x (force method)"),
    real!(top_tension_y, "N", ALL_INPUTS, "Cable force on the UAV along y"),
    real!(top_tension_z, "N", ALL_INPUTS, "Cable force on the UAV along z"),
    real!(wind_x, "m/s", HORIZONTAL_WIND, "Wind at the UAV along x"),
    real!(wind_y, "m/s", VERTICAL_WIND, "Wind at the UAV along y (= uav_vertical_wind)"),
    real!(wind_z, "m/s", HORIZONTAL_WIND, "Wind at the UAV along z"),
    rotor!(rotor_thrust, 0, 1, "N", ROTOR_IN_WIND[0], "Thrust of rotor 1 (front right), eq (16) in the wind at the UAV"),
    rotor!(rotor_thrust, 1, 2, "N", ROTOR_IN_WIND[1], "Thrust of rotor 2 (rear left)"),
    rotor!(rotor_thrust, 2, 3, "N", ROTOR_IN_WIND[2], "Thrust of rotor 3 (front left)"),
    rotor!(rotor_thrust, 3, 4, "N", ROTOR_IN_WIND[3], "Thrust of rotor 4 (rear right)"),
    rotor!(rotor_torque, 0, 1, "N.m", ROTOR[0], "Aerodynamic torque of rotor 1, yaw_torque_coefficient*Omega_1^2"),
    rotor!(rotor_torque, 1, 2, "N.m", ROTOR[1], "Aerodynamic torque of rotor 2"),
    rotor!(rotor_torque, 2, 3, "N.m", ROTOR[2], "Aerodynamic torque of rotor 3"),
    rotor!(rotor_torque, 3, 4, "N.m", ROTOR[3], "Aerodynamic torque of rotor 4"),
    rotor!(rotor_inflow_ratio, 0, 1, "1", NONE, "Inflow ratio of rotor 1 (eq 16: the hover value v_h/(Omega R), R = sqrt(propeller_area/pi))"),
    rotor!(rotor_inflow_ratio, 1, 2, "1", NONE, "Inflow ratio of rotor 2"),
    rotor!(rotor_inflow_ratio, 2, 3, "1", NONE, "Inflow ratio of rotor 3"),
    rotor!(rotor_inflow_ratio, 3, 4, "1", NONE, "Inflow ratio of rotor 4"),
    rotor!(rotor_h_force, 0, 1, "N", NONE, "In-plane H-force of rotor 1 (0 with eq 16)"),
    rotor!(rotor_h_force, 1, 2, "N", NONE, "In-plane H-force of rotor 2"),
    rotor!(rotor_h_force, 2, 3, "N", NONE, "In-plane H-force of rotor 3"),
    rotor!(rotor_h_force, 3, 4, "N", NONE, "In-plane H-force of rotor 4"),
    rotor!(rotor_speed_actual, 0, 1, "rad/s", ROTOR[0], "Actual speed of rotor 1: the input without motor lag, the motor's state with motor_time_constant > 0"),
    rotor!(rotor_speed_actual, 1, 2, "rad/s", ROTOR[1], "Actual speed of rotor 2"),
    rotor!(rotor_speed_actual, 2, 3, "rad/s", ROTOR[2], "Actual speed of rotor 3"),
    rotor!(rotor_speed_actual, 3, 4, "rad/s", ROTOR[3], "Actual speed of rotor 4"),
    real!(aerodynamic_power, "W", ROTORS, "Aerodynamic power of the four rotors, sum of Q_i*Omega_i"),
];

/// Number of outputs in [`OUTPUTS`] and [`output_array`].
pub const OUTPUT_COUNT: usize = OUTPUTS.len();

/// The index of an output in [`OUTPUTS`] by its name.
pub fn output_index(name: &str) -> Option<usize> {
    OUTPUTS.iter().position(|o| o.name == name)
}

/// The outputs as an array in [`OUTPUTS`] order, Booleans as 0/1.
pub fn output_array(o: &Outputs) -> [f64; OUTPUT_COUNT] {
    std::array::from_fn(|i| (OUTPUTS[i].get)(o))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{build_simulation, InputSignal, OperatingPoint, Parameters, TetherKind};

    use crate::{TetherSimulation, TetherSystem};

    #[test]
    fn names_are_unique_and_found_by_name() {
        for (i, spec) in OUTPUTS.iter().enumerate() {
            assert_eq!(output_index(spec.name), Some(i), "{} twice", spec.name);
        }
        assert_eq!(output_index("no_such_output"), None);
    }

    #[test]
    fn the_boolean_row_reads_the_boolean_field() {
        let slack = Outputs {
            cable_slack: true,
            ..Outputs::default()
        };
        let taut = output_array(&Outputs::default());
        for (spec, (s, t)) in OUTPUTS.iter().zip(output_array(&slack).iter().zip(taut)) {
            assert_eq!(spec.is_boolean(), *s != t, "{}", spec.name);
        }
    }

    /// Every model a little into a gust, so that the cable moves, the UAV drag is not zero and
    /// both the wind and the rotor speeds act on the outputs: both planar tether models and the
    /// rigid body on the 3-D cable in a wind from 0.3 rad (so that every wind component is
    /// non-zero), with unequal rotors (so that it turns).
    fn moving_models() -> Vec<(TetherSimulation, Inputs)> {
        let suspended = OperatingPoint {
            wind_speed: 5.0,
            rotor_speeds: [555.0; 4],
            wind_direction: 0.0,
        };
        let planar = [TetherKind::Lumped, TetherKind::Galerkin].map(|tether_model| {
            (
                Parameters {
                    tether_model,
                    gust_period: 2.0,
                    ..Parameters::default()
                },
                suspended,
            )
        });
        let rigid = (
            Parameters {
                uav_dynamics: crate::UavDynamics::RigidBody,
                gust_period: 2.0,
                ..Parameters::default()
            },
            OperatingPoint {
                wind_direction: 0.3,
                rotor_speeds: [556.0, 554.0, 555.0, 555.5],
                ..suspended
            },
        );
        planar
            .into_iter()
            .chain([rigid])
            .map(|(p, op)| {
                let u = Inputs {
                    wind_speed: op.wind_speed,
                    rotor_speeds: op.rotor_speeds,
                    wind_direction: op.wind_direction,
                    ..Default::default()
                };
                let mut sim = build_simulation(&p, &op, 0.0).unwrap();
                sim.advance(0.5, &InputSignal::constant(u)).unwrap();
                (sim, u)
            })
            .collect()
    }

    /// With the state held fixed, an output changes with an input only where the table declares
    /// feed-through (the FMU's `ModelStructure/Outputs` rests on it), and every declared
    /// feed-through is real in at least one tether model.
    #[test]
    fn feedthrough_is_what_the_models_do() {
        let mut seen = vec![[false; Inputs::COUNT]; OUTPUT_COUNT];
        for (mut sim, u) in moving_models() {
            let (t, x) = (sim.time(), sim.state().to_vec());
            let base = output_array(&sim.system_mut().outputs(t, &x, &u));
            for (j, input) in Inputs::NAMES.iter().enumerate() {
                let mut moved = u.to_array();
                moved[j] += 1.0;
                let y = output_array(&sim.system_mut().outputs(t, &x, &Inputs::from_array(moved)));
                for (i, spec) in OUTPUTS.iter().enumerate() {
                    let changed = y[i].to_bits() != base[i].to_bits();
                    assert!(
                        !changed || spec.feedthrough.contains(input),
                        "{} changes with {input} but declares no feed-through from it",
                        spec.name
                    );
                    seen[i][j] |= changed;
                }
            }
        }
        for (spec, seen) in OUTPUTS.iter().zip(&seen) {
            for input in spec.feedthrough {
                let j = Inputs::NAMES.iter().position(|n| n == input);
                let j = j.unwrap_or_else(|| panic!("{}: {input} is no input", spec.name));
                assert!(
                    seen[j],
                    "{} declares feed-through from {input} but no model has it",
                    spec.name
                );
            }
        }
    }
}
