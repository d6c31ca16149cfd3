//! The generic description of one FMU variable: the rows of a model's variable table.
//!
//! A model's table (for the tethered UAV: `TetheredUav::variables()`, [`crate::FmuModel::variables`]) is the single
//! source of truth for value references, names, causality, variability, initial, units, start values,
//! descriptions, `fmi2Get*`/`fmi2Set*` dispatch (the `key`) and the `ModelStructure` dependencies.

use crate::model_description::xml_escape;

/// FMI 2.0 causality (and FMI 3.0's `structuralParameter`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// An independent parameter set by the master.
    Parameter,
    /// A value computed at initialization from the parameters (and the start inputs).
    CalculatedParameter,
    /// Set by the master at communication points.
    Input,
    /// Computed by the FMU.
    Output,
    /// FMI 3.0 only: a parameter that sizes arrays (a `<Dimension>` refers to it), set in
    /// Instantiated or Configuration Mode only.
    StructuralParameter,
}

impl Causality {
    /// The attribute value in `modelDescription.xml`.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::StructuralParameter => "structuralParameter",
        }
    }
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialization, constant afterwards.
    Fixed,
    /// May be changed at communication points.
    Tunable,
    /// Changes only at discrete instants (Booleans and integers that vary).
    Discrete,
    /// Varies continuously in time (Reals only).
    Continuous,
}

impl Variability {
    /// The attribute value in `modelDescription.xml`.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// Computed at initialization.
    Calculated,
}

impl Initial {
    /// The attribute value in `modelDescription.xml`.
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// How many times its scale an input may change per second through `fmi2SetRealInputDerivatives`.
pub const INPUT_RATE_SCALES_PER_SECOND: f64 = 1e6;

/// The largest |rate| an input with range [`min`, `max`] accepts: [`INPUT_RATE_SCALES_PER_SECOND`]
/// times its scale max(1, |min|, |max|) over the finite bounds. A rate beyond it would carry the input
/// across its range in microseconds, which no physical signal does, and only overflows what is
/// computed from it (1e300 gave NaN output derivatives); the shell refuses it, and the host's
/// fuzzer predicts the refusal from the same function.
pub fn largest_input_rate(min: f64, max: f64) -> f64 {
    let scale = [min, max]
        .iter()
        .filter(|b| b.is_finite())
        .fold(1.0_f64, |s, b| s.max(b.abs()));
    INPUT_RATE_SCALES_PER_SECOND * scale
}

/// The base type, with its type-specific attributes.
#[derive(Debug, Clone, PartialEq)]
pub enum VariableType {
    /// `fmi2Real`, accessed with `fmi2GetReal`/`fmi2SetReal`.
    Real {
        /// SI unit (a name defined in `UnitDefinitions`), or `None` for a plain number.
        unit: Option<&'static str>,
        /// Smallest allowed value (`-inf`: none).
        min: f64,
        /// Largest allowed value (`inf`: none).
        max: f64,
        /// Whether `min` itself is excluded (not expressible in XML; enforced on set).
        min_exclusive: bool,
        /// Start value (only for variables with a start).
        start: Option<f64>,
    },
    /// `fmi2Integer`.
    Integer {
        /// Smallest allowed value.
        min: i32,
        /// Largest allowed value.
        max: i32,
        /// Start value.
        start: Option<i32>,
    },
    /// `fmi2Boolean`.
    Boolean {
        /// Start value.
        start: Option<bool>,
    },
    /// FMI 3.0 only: `fmi3UInt64`, the type a `<Dimension>` must refer to.
    UInt64 {
        /// Smallest allowed value.
        min: u64,
        /// Largest allowed value.
        max: u64,
        /// Start value.
        start: Option<u64>,
    },
    /// FMI 3.0 only: a one-dimensional `fmi3Float64` array whose length is the value of the
    /// structural parameter `dimension` (by name).
    RealArray {
        /// SI unit of every element.
        unit: Option<&'static str>,
        /// The name of the [`VariableType::UInt64`] structural parameter that gives the length.
        dimension: &'static str,
    },
    /// A choice among named items, values `first`, `first` + 1, … (the tether-model crate's
    /// `ParamKind::Selector`, the same concept under the same name). Declared in
    /// `modelDescription.xml` as an Integer (`fmi2Integer`, FMI 3.0 `Int32`) with `min` = `first`,
    /// `max` the last item's value and each value's meaning in the description
    /// ([`Variable::declared_description`]), so that Ecos and libcosim, which set Integers, can
    /// set it: they drop an FMI 2.0 Enumeration at load (docs/model.md §12). Read and written
    /// with the Integer functions.
    Selector {
        /// The name of the choice as a type (`TetherModel`), for the documentation.
        type_name: &'static str,
        /// Item names and descriptions, values `first`, `first` + 1, ...
        items: &'static [(&'static str, &'static str)],
        /// The value of the first item: 1, or 0 where item 0 means "automatic" (`integrator`).
        first: i32,
        /// Start value.
        start: Option<i32>,
    },
}

impl VariableType {
    /// Whether the variable is read and written with the `fmi2*Real` functions.
    pub fn is_real(&self) -> bool {
        matches!(self, VariableType::Real { .. })
    }
    /// Whether the variable is read and written with the `fmi2*Integer` functions.
    pub fn is_integer(&self) -> bool {
        matches!(
            self,
            VariableType::Integer { .. } | VariableType::Selector { .. }
        )
    }
    /// Whether the variable is read and written with the `fmi2*Boolean` functions.
    pub fn is_boolean(&self) -> bool {
        matches!(self, VariableType::Boolean { .. })
    }
    /// Whether the variable exists in FMI 3.0 only (FMI 2.0 has neither UInt64 nor arrays).
    pub fn is_fmi3_only(&self) -> bool {
        matches!(
            self,
            VariableType::UInt64 { .. } | VariableType::RealArray { .. }
        )
    }
}

/// A variable an output or initial unknown depends on, by name, with the kind of dependency.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dependency {
    /// Name of the known (an input or a parameter).
    pub name: &'static str,
    /// `dependenciesKind` for FMI 2.0 Co-Simulation: `dependent`, `fixed`, `tunable`, ...
    pub kind: &'static str,
}

/// One row of a model's variable table. `K` is the model's own key for `fmi2Get*`/`fmi2Set*`
/// dispatch.
#[derive(Debug, Clone)]
pub struct Variable<K> {
    /// Value reference, unique over the table.
    pub value_reference: u32,
    /// Variable name.
    pub name: &'static str,
    /// Human-readable description (with the paper's symbol where there is one).
    pub description: String,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute, when it is not the default for the causality/variability.
    pub initial: Option<Initial>,
    /// Base type and type attributes.
    pub kind: VariableType,
    /// For outputs: the inputs they depend on at a communication point (direct feed-through).
    /// Empty: depends on the state only.
    pub output_dependencies: Vec<Dependency>,
    /// For initial unknowns: the knowns (inputs, parameters) their initial value depends on.
    pub initial_dependencies: Vec<Dependency>,
    /// The model's dispatch key.
    pub key: K,
}

impl<K> Variable<K> {
    /// Whether the variable is an initial unknown (listed in `ModelStructure/InitialUnknowns`).
    pub fn is_initial_unknown(&self) -> bool {
        matches!(
            self.causality,
            Causality::Output | Causality::CalculatedParameter
        ) && self.initial != Some(Initial::Exact)
    }

    /// The allowed range of a Real or Integer variable as text, for error messages.
    pub fn allowed_range(&self) -> String {
        match &self.kind {
            VariableType::Real {
                min,
                max,
                min_exclusive,
                ..
            } => {
                let (min_finite, max_finite) = (min.is_finite(), max.is_finite());
                let lo = if *min_exclusive { ">" } else { ">=" };
                let (min, max) = (number_text::number(*min), number_text::number(*max));
                match (min_finite, max_finite) {
                    (true, true) => format!("{lo} {min} and <= {max}"),
                    (true, false) => format!("{lo} {min}"),
                    (false, true) => format!("<= {max}"),
                    (false, false) => "any finite value".to_string(),
                }
            }
            VariableType::Integer { min, max, .. } => format!(">= {min} and <= {max}"),
            VariableType::Selector { items, first, .. } => items
                .iter()
                .enumerate()
                .map(|(i, (n, _))| format!("{} ({n})", i as i32 + first))
                .collect::<Vec<_>>()
                .join(", "),
            VariableType::Boolean { .. } => "fmi2True or fmi2False".to_string(),
            VariableType::UInt64 { min, max, .. } => format!(">= {min} and <= {max}"),
            VariableType::RealArray { .. } => "any finite values".to_string(),
        }
    }

    /// Checks a Real value against the type's range (finite, within min/max).
    pub fn check_real(&self, value: f64) -> Result<(), String> {
        let ok = match &self.kind {
            VariableType::Real {
                min,
                max,
                min_exclusive,
                ..
            } => {
                value.is_finite()
                    && (if *min_exclusive {
                        value > *min
                    } else {
                        value >= *min
                    })
                    && value <= *max
            }
            _ => false,
        };
        if ok {
            Ok(())
        } else {
            Err(self.range_message(&number_text::number(value)))
        }
    }

    /// The description as `modelDescription.xml` and the documentation give it: for a selector,
    /// followed by the meaning of each value (`Tether model. 1 = lumped: lumped-mass segments …;
    /// 2 = galerkin: …`), the only place an Integer declaration can carry it.
    pub fn declared_description(&self) -> String {
        match &self.kind {
            VariableType::Selector { items, first, .. } => {
                let values: Vec<String> = items
                    .iter()
                    .enumerate()
                    .map(|(i, (name, meaning))| format!("{} = {name}: {meaning}", i as i32 + first))
                    .collect();
                format!("{}. {}", self.description, values.join("; "))
            }
            _ => self.description.clone(),
        }
    }

    /// Checks an Integer or selector value against the range.
    pub fn check_integer(&self, value: i32) -> Result<(), String> {
        let ok = match &self.kind {
            VariableType::Integer { min, max, .. } => (*min..=*max).contains(&value),
            VariableType::Selector { items, first, .. } => {
                value >= *first && i64::from(value) < i64::from(*first) + items.len() as i64
            }
            _ => false,
        };
        if ok {
            Ok(())
        } else {
            Err(self.range_message(&format!("{value}")))
        }
    }

    /// Checks a UInt64 value against the range.
    pub fn check_uint64(&self, value: u64) -> Result<(), String> {
        match &self.kind {
            VariableType::UInt64 { min, max, .. } if (*min..=*max).contains(&value) => Ok(()),
            _ => Err(self.range_message(&format!("{value}"))),
        }
    }

    fn range_message(&self, value: &str) -> String {
        format!(
            "{} = {value} is out of range: allowed {}",
            self.name,
            self.allowed_range()
        )
    }
}

/// The error of a model operation handed a key of the wrong kind of variable (`what`: "Integer",
/// "input", ...). The shell checks types and causalities against the table before it calls the
/// model, so this names an internal inconsistency between a table and its model.
pub fn key_error(key: impl std::fmt::Debug, what: &str) -> String {
    format!("internal: {key:?} is not a {what} variable")
}

/// A variable table as Markdown (for READMEs and FMU documentation).
pub fn markdown_table<K>(table: &[Variable<K>]) -> String {
    let mut s = String::from(
        "| name | value reference | causality | variability | type | unit | start | range | description |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for v in table {
        let (ty, unit, start) = describe(&v.kind);
        let range = match v.causality {
            Causality::Parameter | Causality::Input | Causality::StructuralParameter => {
                v.allowed_range()
            }
            _ => String::new(),
        };
        s.push_str(&format!(
            "| `{}` | {} | {} | {} | {ty} | {unit} | {start} | {} | {} |\n",
            v.name,
            v.value_reference,
            v.causality.as_str(),
            v.variability.as_str(),
            range.replace('|', "\\|"),
            v.declared_description().replace('|', "\\|")
        ));
    }
    s
}

/// Type name, unit and start value of a variable as text.
pub fn describe(kind: &VariableType) -> (String, String, String) {
    match kind {
        VariableType::Real { unit, start, .. } => (
            "Real".into(),
            unit.unwrap_or("").into(),
            start.map(|x| format!("{x}")).unwrap_or_default(),
        ),
        VariableType::Integer { start, .. } => (
            "Integer".into(),
            String::new(),
            start.map(|x| x.to_string()).unwrap_or_default(),
        ),
        VariableType::Boolean { start } => (
            "Boolean".into(),
            String::new(),
            start.map(|x| x.to_string()).unwrap_or_default(),
        ),
        VariableType::UInt64 { start, .. } => (
            "UInt64".into(),
            String::new(),
            start.map(|x| x.to_string()).unwrap_or_default(),
        ),
        VariableType::RealArray { unit, dimension } => (
            format!("Float64[{dimension}]"),
            unit.unwrap_or("").into(),
            String::new(),
        ),
        VariableType::Selector {
            type_name,
            items,
            first,
            start,
        } => (
            format!("Integer (selector `{type_name}`)"),
            String::new(),
            start
                .and_then(|x| {
                    let index = usize::try_from(x - first).ok()?;
                    items.get(index).map(|(n, _)| format!("{x} ({n})"))
                })
                .unwrap_or_default(),
        ),
    }
}

/// A variable table as the rows of an HTML table (name, value reference, causality, variability,
/// type, unit, start, range, description), escaped.
pub fn html_table_rows<K>(table: &[Variable<K>]) -> String {
    let mut rows = String::new();
    for v in table {
        let (ty, unit, start) = describe(&v.kind);
        let range = match v.causality {
            Causality::Parameter | Causality::Input | Causality::StructuralParameter => {
                v.allowed_range()
            }
            _ => String::new(),
        };
        rows.push_str("<tr>");
        for cell in [
            format!("<code>{}</code>", xml_escape(v.name)),
            v.value_reference.to_string(),
            v.causality.as_str().to_string(),
            v.variability.as_str().to_string(),
            xml_escape(&ty),
            xml_escape(&unit),
            xml_escape(&start),
            xml_escape(&range),
            xml_escape(&v.declared_description()),
        ] {
            rows.push_str(&format!("<td>{cell}</td>"));
        }
        rows.push_str("</tr>\n");
    }
    rows
}
