//! The words of each standard's API, for the messages of the code both fronts share
//! (docs/model.md Appendix A.18): a message answers in the words of the function that was called,
//! so an FMI 3.0 master reads `Float64`, `Int32` and `fmi3SetFloat64`, never FMI 2.0's `Real`,
//! `Integer` or an `fmi2*` function, and an FMI 2.0 master the reverse.

use crate::fmi2::access::Access;
use crate::instance::Standard;
use crate::variables::VariableType;

impl Standard {
    /// The name of a base type in this standard: `Real`/`Integer` in FMI 2.0, `Float64`/`Int32`
    /// in FMI 3.0 (the selectors are Integers, `Int32`, in both descriptions).
    pub fn type_word(self, access: Access) -> &'static str {
        match (self, access) {
            (Standard::Fmi2, Access::Real) => "Real",
            (Standard::Fmi2, Access::Integer) => "Integer",
            (Standard::Fmi3, Access::Real) => "Float64",
            (Standard::Fmi3, Access::Integer) => "Int32",
            (_, Access::Boolean) => "Boolean",
            (_, Access::String) => "String",
        }
    }

    /// The type word of a variable-table row: [`Standard::type_word`] of its access, `UInt64` for a
    /// structural parameter and `Float64 array` for an array (both FMI 3.0 only).
    pub fn kind_word(self, kind: &VariableType) -> &'static str {
        match kind {
            VariableType::UInt64 { .. } => "UInt64",
            VariableType::RealArray { .. } => "Float64 array",
            k if k.is_integer() => self.type_word(Access::Integer),
            k if k.is_boolean() => self.type_word(Access::Boolean),
            _ => self.type_word(Access::Real),
        }
    }

    /// The getter and the setter of a row's type, e.g. `fmi3GetInt32 / fmi3SetInt32`.
    pub fn accessors(self, kind: &VariableType) -> String {
        let word = match kind {
            VariableType::RealArray { .. } => "Float64",
            k => self.kind_word(k),
        };
        let p = self.prefix();
        format!("{p}Get{word} / {p}Set{word}")
    }
}

/// `word` with its indefinite article: "an Int32", "an Integer", "a Float64", "a UInt64" (said
/// "you-int").
pub fn with_article(word: &str) -> String {
    let vowel = !word.starts_with("UInt")
        && word
            .chars()
            .next()
            .is_some_and(|c| "AEIOUaeiou".contains(c));
    format!("{} {word}", if vowel { "an" } else { "a" })
}

/// "1 value", "21 values".
pub fn values(n: usize) -> String {
    if n == 1 {
        "1 value".to_string()
    } else {
        format!("{n} values")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_standard_names_its_own_types_with_the_right_article() {
        assert_eq!(Standard::Fmi3.type_word(Access::Real), "Float64");
        assert_eq!(Standard::Fmi2.type_word(Access::Real), "Real");
        assert_eq!(
            with_article(Standard::Fmi3.type_word(Access::Integer)),
            "an Int32"
        );
        assert_eq!(
            with_article(Standard::Fmi2.type_word(Access::Integer)),
            "an Integer"
        );
        assert_eq!(with_article("Float64"), "a Float64");
        assert_eq!(with_article("UInt64"), "a UInt64");
        assert_eq!(values(1), "1 value");
        assert_eq!(values(21), "21 values");
    }
}
