//! What describes one parameter: its type, unit, range and accessors.

use super::error::ParamError;
use super::Parameters;
use std::fmt;

/// The type of a parameter's value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ParamKind {
    /// A real number with an SI unit.
    Real {
        /// Unit as written in modelDescription.xml (e.g. "m", "kg/m", "Pa").
        unit: &'static str,
    },
    /// An integer.
    Integer,
    /// A Boolean (carried as 0.0 / 1.0).
    Boolean,
    /// A selector: a choice among named items (name, description), numbered from `first` — one
    /// concept with one name in every crate (the shell's `VariableType::Selector`). The model
    /// descriptions declare it as an Integer (`fmi2Integer`, FMI 3.0 `Int32`) with `min` = `first`,
    /// `max` the last item and each value's meaning in the description, not as an Enumeration:
    /// Ecos and libcosim set Integers and drop FMI 2.0 Enumerations at load (docs/model.md §12).
    Selector {
        /// The selector's type name (`TetherModel`), for the documentation.
        type_name: &'static str,
        /// The items in order of their value, starting at `first`.
        items: &'static [(&'static str, &'static str)],
        /// The value of the first item: 1, or 0 where item 0 means "automatic" (`integrator`).
        first: i64,
    },
}

/// The description of one parameter. Values travel as `f64` (integers, Booleans and selector
/// values are exact in it).
#[derive(Clone, Copy)]
pub struct ParamSpec {
    /// Name, as the FMU and the command line spell it.
    pub name: &'static str,
    /// The paper's symbol and equation, or "" when the paper has none.
    pub symbol: &'static str,
    /// Type and unit.
    pub kind: ParamKind,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// Whether `min` itself is excluded.
    pub min_exclusive: bool,
    /// Whether it may change during the simulation (FMI variability "tunable").
    pub tunable: bool,
    /// One-line description.
    pub description: &'static str,
    /// Reads the value.
    pub get: fn(&Parameters) -> f64,
    /// Writes the value (unchecked; call [`ParamSpec::check`] first).
    pub set: fn(&mut Parameters, f64),
}

impl fmt::Debug for ParamSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ParamSpec")
            .field("name", &self.name)
            .finish()
    }
}

impl ParamSpec {
    /// The allowed range as text, e.g. "> 0", "0 ..= 1e6" or one of the selector item names.
    pub fn allowed(&self) -> String {
        match self.kind {
            ParamKind::Boolean => "0 (false) or 1 (true)".to_string(),
            ParamKind::Selector { items, first, .. } => items
                .iter()
                .enumerate()
                .map(|(i, (n, _))| format!("{} ({n})", i as i64 + first))
                .collect::<Vec<_>>()
                .join(", "),
            _ => {
                let lo = if self.min_exclusive { ">" } else { ">=" };
                let (min, max) = (number_text::number(self.min), number_text::number(self.max));
                if self.max.is_infinite() {
                    format!("{lo} {min}")
                } else {
                    format!("{lo} {min} and <= {max}")
                }
            }
        }
    }

    /// Checks a value against the range and the type (finite; integral for integers and selectors).
    pub fn check(&self, value: f64) -> Result<(), ParamError> {
        let above_min = if self.min_exclusive {
            value > self.min
        } else {
            value >= self.min
        };
        let integral = match self.kind {
            ParamKind::Real { .. } => true,
            _ => value.fract() == 0.0,
        };
        if value.is_finite() && above_min && value <= self.max && integral {
            Ok(())
        } else {
            Err(ParamError::new(self.name, value, self.allowed()))
        }
    }

    /// Checks and writes the value.
    pub fn apply(&self, params: &mut Parameters, value: f64) -> Result<(), ParamError> {
        self.check(value)?;
        (self.set)(params, value);
        Ok(())
    }
}

#[cfg(test)]
impl ParamSpec {
    /// A value in range that differs from the parameter's value in `params`.
    pub(crate) fn another_valid_value(&self, params: &Parameters) -> f64 {
        let v = (self.get)(params);
        [v + 1.0, v - 1.0, 0.5 * v, self.max]
            .into_iter()
            .find(|&c| c != v && self.check(c).is_ok())
            .unwrap_or_else(|| panic!("{}: no other valid value near {v}", self.name))
    }
}
