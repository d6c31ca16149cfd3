//! What a refusal offers instead: alternative fixes, each a set of parameter and input settings
//! that together make the configuration work. Errors carry them as data (masters and tests apply
//! them without reading the message) and render them into the message's English.

use super::error::ParamError;
use super::inputs::{
    input_spec, INPUTS, ROTOR_SPEED_INDICES, WIND_DIRECTION_INDEX, WIND_SPEED_INDEX,
};
use super::presets::OperatingPoint;
use super::spec::ParamKind;
use super::table::param_spec;
use super::Parameters;
use std::fmt;

/// The name a [`Setting`] uses for all four rotor speeds at once (`rotor_speed_1` ..
/// `rotor_speed_4` set to the same value).
pub const ALL_ROTOR_SPEEDS: &str = "rotor_speeds";

/// How a setting's value is meant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    /// Exactly this value.
    Equal,
    /// This value or less: the value is the largest that works (rounded down, so itself accepted).
    AtMost,
    /// This value or more: the value is the smallest that works (rounded up, so itself accepted).
    AtLeast,
}

/// One setting of a fix: the parameter or input `name` (or [`ALL_ROTOR_SPEEDS`]) set to `value`.
/// Applying a fix sets `value` itself, which for a bound is the bound (accepted, as promised).
#[derive(Debug, Clone, PartialEq)]
pub struct Setting {
    /// A parameter of [`crate::PARAMETERS`], an input of [`INPUTS`] or [`ALL_ROTOR_SPEEDS`].
    pub name: &'static str,
    /// Whether `value` is exact or a bound.
    pub relation: Relation,
    /// The value in the FMU's encoding (Booleans 0/1, selectors their number).
    pub value: f64,
}

impl Setting {
    /// `name = value`.
    pub fn equal(name: &'static str, value: f64) -> Setting {
        Setting {
            name,
            relation: Relation::Equal,
            value,
        }
    }

    /// `name <= bound`, the bound rounded down to the digits a message prints
    /// ([`number_text::upper_limit`]), so that the printed and the applied value agree and work.
    pub fn at_most(name: &'static str, bound: f64) -> Setting {
        Setting {
            name,
            relation: Relation::AtMost,
            value: printed(number_text::upper_limit(bound), bound),
        }
    }

    /// `name >= bound`, the bound rounded up ([`number_text::lower_limit`]).
    pub fn at_least(name: &'static str, bound: f64) -> Setting {
        Setting {
            name,
            relation: Relation::AtLeast,
            value: printed(number_text::lower_limit(bound), bound),
        }
    }

    /// The FMU variables the setting writes: the four rotor inputs for [`ALL_ROTOR_SPEEDS`], else
    /// `name`.
    pub fn variables(&self) -> Vec<&'static str> {
        if self.name == ALL_ROTOR_SPEEDS {
            ROTOR_SPEED_INDICES
                .iter()
                .map(|&i| INPUTS[i].name)
                .collect()
        } else {
            vec![self.name]
        }
    }

    /// The value as the FMU's variable takes it and the command line's `--set` accepts it: a
    /// number, `true`/`false`, or a selector item's name.
    pub fn value_text(&self) -> String {
        match param_spec(self.name).map(|s| s.kind) {
            Some(ParamKind::Boolean) => (self.value != 0.0).to_string(),
            Some(ParamKind::Selector { items, first, .. }) => {
                match items.get((self.value as i64 - first) as usize) {
                    Some((item, _)) => item.to_string(),
                    None => number_text::number(self.value),
                }
            }
            _ => number_text::number(self.value),
        }
    }

    /// The unit printed after the value ("" for none).
    fn unit(&self) -> &'static str {
        if self.name == ALL_ROTOR_SPEEDS {
            return "rad/s each";
        }
        let unit = match (param_spec(self.name), input_spec(self.name)) {
            (Some(spec), _) => match spec.kind {
                ParamKind::Real { unit } => unit,
                _ => "",
            },
            (None, Some((_, input))) => input.unit,
            (None, None) => "",
        };
        if unit == "1" {
            ""
        } else {
            unit
        }
    }
}

/// The value the text `text` prints (the rounded bound); `fallback` if it does not parse.
fn printed(text: String, fallback: f64) -> f64 {
    text.parse().unwrap_or(fallback)
}

impl fmt::Display for Setting {
    /// `solver_step <= 0.0012 s`, `rotor_speeds >= 549 rad/s each`, `integrator = 0 (automatic)`,
    /// `ground_contact = true`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let op = match self.relation {
            Relation::Equal => "=",
            Relation::AtMost => "<=",
            Relation::AtLeast => ">=",
        };
        let value = match param_spec(self.name).map(|s| s.kind) {
            Some(ParamKind::Selector { .. }) => {
                format!(
                    "{} ({})",
                    number_text::number(self.value),
                    self.value_text()
                )
            }
            _ => self.value_text(),
        };
        write!(f, "{} {op} {value}", self.name)?;
        match self.unit() {
            "" => Ok(()),
            unit => write!(f, " {unit}"),
        }
    }
}

/// One fix: settings that together make the refused configuration work, and why (may be empty).
#[derive(Debug, Clone, PartialEq)]
pub struct Fix {
    /// The settings, all to be applied.
    pub settings: Vec<Setting>,
    /// Why it works or what it means, printed after the settings (e.g. "(the ground then carries
    /// that part)"); empty for none.
    pub note: String,
}

impl Fix {
    /// A fix of one setting.
    pub fn set(setting: Setting) -> Fix {
        Fix::all(vec![setting])
    }

    /// A fix of several settings, all applied together.
    pub fn all(settings: Vec<Setting>) -> Fix {
        Fix {
            settings,
            note: String::new(),
        }
    }

    /// The same fix with a note saying why it works.
    pub fn because(mut self, note: impl Into<String>) -> Fix {
        self.note = note.into();
        self
    }

    /// Whether the fix sets the parameter or input `name`.
    pub fn sets(&self, name: &str) -> bool {
        self.settings
            .iter()
            .any(|s| s.name == name || s.variables().contains(&name))
    }

    /// Applies every setting to `p` and `op`, each checked against its range: the configuration a
    /// master or a test tries next. On error `p` and `op` may be partly changed.
    pub fn apply(&self, p: &mut Parameters, op: &mut OperatingPoint) -> Result<(), ParamError> {
        for setting in &self.settings {
            for name in setting.variables() {
                if let Some(spec) = param_spec(name) {
                    spec.apply(p, setting.value)?;
                    continue;
                }
                let Some((index, input)) = input_spec(name) else {
                    return Err(ParamError::new(
                        setting.name,
                        setting.value,
                        "a parameter or an input".into(),
                    ));
                };
                input.check(setting.value)?;
                match ROTOR_SPEED_INDICES.iter().position(|&i| i == index) {
                    Some(k) => op.rotor_speeds[k] = setting.value,
                    None if index == WIND_SPEED_INDEX => op.wind_speed = setting.value,
                    None if index == WIND_DIRECTION_INDEX => op.wind_direction = setting.value,
                    None => {
                        return Err(ParamError::new(
                            setting.name,
                            setting.value,
                            "an input of the operating point (wind_speed, rotor_speed_i, wind_direction)"
                                .into(),
                        ))
                    }
                }
            }
        }
        Ok(())
    }
}

impl fmt::Display for Fix {
    /// `set lumped_segments = 160 and solver_step <= 0.0005 s (note)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let settings: Vec<String> = self.settings.iter().map(Setting::to_string).collect();
        write!(f, "set {}", settings.join(" and "))?;
        if !self.note.is_empty() {
            write!(f, " {}", self.note)?;
        }
        Ok(())
    }
}

/// Alternative fixes as English: `set a = 1, or set b <= 2 s`.
pub fn fixes_text(fixes: &[Fix]) -> String {
    fixes
        .iter()
        .map(Fix::to_string)
        .collect::<Vec<_>>()
        .join(", or ")
}

/// A refusal of a configuration that no single range explains (a static state the model cannot
/// represent): why, and the alternative fixes.
#[derive(Debug, Clone, PartialEq)]
pub struct Refusal {
    /// Why the configuration is refused.
    pub reason: String,
    /// Alternative fixes, each of which makes the configuration work (may be empty: then the
    /// reason says what would be needed).
    pub fixes: Vec<Fix>,
}

impl Refusal {
    /// A refusal for `reason` offering `fixes`.
    pub fn new(reason: impl Into<String>, fixes: Vec<Fix>) -> Refusal {
        Refusal {
            reason: reason.into(),
            fixes,
        }
    }
}

impl From<String> for Refusal {
    /// A refusal without fixes.
    fn from(reason: String) -> Refusal {
        Refusal::new(reason, Vec::new())
    }
}

impl fmt::Display for Refusal {
    /// The reason, then `; set …, or set …`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.reason)?;
        if !self.fixes.is_empty() {
            write!(f, "; {}", fixes_text(&self.fixes))?;
        }
        Ok(())
    }
}
