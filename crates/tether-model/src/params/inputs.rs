//! The table of every input (the FMU's input variables, settable on the command line), and the
//! check of an operating point against it.

use super::error::ParamError;
use super::presets::OperatingPoint;

/// The declared range of the mean wind input V̄ (m/s), of the vertical wind and of the gust
/// amplitude: the quadratic drag laws of eqs (6), (7) and (14) hold for incompressible flow, i.e.
/// below Mach 0.3 ≈ 100 m/s (docs/model.md §9.8).
pub const WIND_SPEED_RANGE: (f64, f64) = (-100.0, 100.0);

/// The declared range of each rotor speed Ω_i (rad/s): 0 to 3000 rad/s (28 600 rpm), above the
/// fastest electric multirotor motors and 6 times the paper's hover speed; what a given cable can
/// carry is checked at initialization (the static strain, docs/model.md §9.5), not declared.
pub const ROTOR_SPEED_RANGE: (f64, f64) = (0.0, 3000.0);

/// The description of one input: a real, continuous variable of causality input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputSpec {
    /// Name, as the FMU and the command line spell it.
    pub name: &'static str,
    /// Unit as written in modelDescription.xml.
    pub unit: &'static str,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// Start value: the paper's base case (V̄ = 5 m/s, Ω_i = 482 rad/s) and no vertical wind.
    pub default: f64,
    /// One-line description.
    pub description: &'static str,
}

impl InputSpec {
    /// The allowed range as text, as [`crate::ParamSpec::allowed`] writes it.
    pub fn allowed(&self) -> String {
        format!(
            ">= {} and <= {}",
            number_text::number(self.min),
            number_text::number(self.max)
        )
    }

    /// Checks a value against the range (finite, `min ..= max`).
    pub fn check(&self, value: f64) -> Result<(), ParamError> {
        if value.is_finite() && (self.min..=self.max).contains(&value) {
            Ok(())
        } else {
            Err(ParamError::new(self.name, value, self.allowed()))
        }
    }
}

const fn rotor(name: &'static str, description: &'static str) -> InputSpec {
    InputSpec {
        name,
        unit: "rad/s",
        min: ROTOR_SPEED_RANGE.0,
        max: ROTOR_SPEED_RANGE.1,
        default: 482.0,
        description,
    }
}

/// The number of inputs.
pub const INPUT_COUNT: usize = 7;

/// The table of all inputs, in the order of `Inputs::to_array` and of the FMU's value references.
pub const INPUTS: [InputSpec; INPUT_COUNT] = [
    InputSpec {
        name: "wind_speed",
        unit: "m/s",
        min: WIND_SPEED_RANGE.0,
        max: WIND_SPEED_RANGE.1,
        default: 5.0,
        description: "Mean horizontal wind at wind_reference_height, before the gust and the turbulence are added (V bar)",
    },
    rotor("rotor_speed_1", "Speed of rotor 1 (Omega_1, eq 16)"),
    rotor("rotor_speed_2", "Speed of rotor 2 (Omega_2, eq 16)"),
    rotor("rotor_speed_3", "Speed of rotor 3 (Omega_3, eq 16)"),
    rotor("rotor_speed_4", "Speed of rotor 4 (Omega_4, eq 16)"),
    InputSpec {
        name: "vertical_wind_speed",
        unit: "m/s",
        min: WIND_SPEED_RANGE.0,
        max: WIND_SPEED_RANGE.1,
        default: 0.0,
        description: "Vertical wind added to the field at every height (up positive; docs/model.md section 14.4)",
    },
    InputSpec {
        name: "wind_direction",
        unit: "rad",
        min: WIND_DIRECTION_RANGE.0,
        max: WIND_DIRECTION_RANGE.1,
        default: 0.0,
        description: "Horizontal direction the mean wind, gust and shear blow towards, from +x towards +z (0 = along x, the paper; the gust turned further by gust_direction); other than 0 only with uav_dynamics = rigid_body (docs/model.md section 17.1)",
    },
];

/// The declared range of `wind_direction` (rad): ±1000 rad, any number of turns a master may wind
/// up (the direction enters only through its cosine and sine).
pub const WIND_DIRECTION_RANGE: (f64, f64) = (-1000.0, 1000.0);

/// The index in [`INPUTS`] of `wind_direction`.
pub const WIND_DIRECTION_INDEX: usize = 6;

/// The index in [`INPUTS`] of the mean wind input `wind_speed`.
pub const WIND_SPEED_INDEX: usize = 0;

/// The indices in [`INPUTS`] of the four rotor speeds.
pub const ROTOR_SPEED_INDICES: [usize; 4] = [1, 2, 3, 4];

/// Looks an input up by name: its index in [`INPUTS`] and its description.
pub fn input_spec(name: &str) -> Option<(usize, &'static InputSpec)> {
    INPUTS.iter().enumerate().find(|(_, s)| s.name == name)
}

/// Checks an operating point against the ranges of [`INPUTS`].
pub fn validate_operating_point(op: &OperatingPoint) -> Result<(), ParamError> {
    INPUTS[WIND_SPEED_INDEX].check(op.wind_speed)?;
    for (&i, &omega) in ROTOR_SPEED_INDICES.iter().zip(&op.rotor_speeds) {
        INPUTS[i].check(omega)?;
    }
    Ok(())
}
