//! README.md states the FMU's defaults in one table (between `<!-- defaults:begin -->` and
//! `<!-- defaults:end -->`): the inputs, the outputs, the integrator `integrator = 0` (automatic)
//! picks for each model and the default `relative_tolerance`. This test reads that table and
//! compares it with the variable table the FMU exports and with the physics' own defaults, so the
//! README cannot drift from the code. Its prose may not count the inputs or outputs differently.

use fmi_shell::variables::{Causality, VariableType};
use fmi_shell::FmuModel;
use std::collections::BTreeSet;
use tether_model::params::DEFAULT_RELATIVE_TOLERANCE;
use tether_model::{build_simulation, OperatingPoint, Parameters, Preset, TetherKind};
use tethered_uav_fmu::TetheredUav;

fn readme() -> String {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/README.md");
    std::fs::read_to_string(path).expect("README.md is readable")
}

/// The rows of the README's defaults table: (first cell, second cell).
fn defaults_table(readme: &str) -> Vec<(String, String)> {
    let begin = "<!-- defaults:begin -->";
    let end = "<!-- defaults:end -->";
    let start = readme
        .find(begin)
        .expect("README.md has <!-- defaults:begin -->")
        + begin.len();
    let stop = readme[start..]
        .find(end)
        .expect("README.md has <!-- defaults:end -->")
        + start;
    readme[start..stop]
        .lines()
        .filter(|l| l.starts_with('|') && !l.starts_with("| ---") && !l.starts_with("|---"))
        .skip(1) // the header row
        .map(|l| {
            let cells: Vec<&str> = l.trim_matches('|').split('|').map(str::trim).collect();
            assert_eq!(cells.len(), 2, "two cells in the defaults row {l:?}");
            (cells[0].to_string(), cells[1].to_string())
        })
        .collect()
}

/// The value of the row whose first cell is `key`.
fn row<'a>(rows: &'a [(String, String)], key: &str) -> &'a str {
    rows.iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
        .unwrap_or_else(|| panic!("README.md's defaults table has no row {key:?}: {rows:?}"))
}

/// The names in backticks of a cell.
fn backticked(cell: &str) -> Vec<&str> {
    cell.split('`').skip(1).step_by(2).collect()
}

/// The FMU's variable names of one causality.
fn names_of(causality: Causality) -> BTreeSet<&'static str> {
    TetheredUav::variables()
        .into_iter()
        .filter(|v| v.causality == causality)
        .map(|v| v.name)
        .collect()
}

/// "6: `a`, `b`, …": the count, and the named variables equal the FMU's.
fn assert_count_and_names(rows: &[(String, String)], key: &str, causality: Causality) {
    let cell = row(rows, key);
    let expected = names_of(causality);
    let count: usize = cell
        .split(':')
        .next()
        .and_then(|n| n.trim().parse().ok())
        .unwrap_or_else(|| panic!("the {key} row starts with their number and a colon: {cell:?}"));
    assert_eq!(count, expected.len(), "README's number of {key}");
    let named: BTreeSet<&str> = backticked(cell).into_iter().collect();
    assert_eq!(named, expected, "README's {key} against the variable table");
}

#[test]
fn readme_counts_and_names_the_inputs_and_outputs_of_the_variable_table() {
    let rows = defaults_table(&readme());
    assert_count_and_names(&rows, "inputs", Causality::Input);
    assert_count_and_names(&rows, "outputs", Causality::Output);
}

/// Prose such as "five inputs" or "sixteen outputs" anywhere in the README says the table's
/// number.
#[test]
fn readme_prose_counts_the_inputs_and_outputs_as_the_table_does() {
    const WORDS: &str = "zero one two three four five six seven eight nine ten eleven twelve \
        thirteen fourteen fifteen sixteen seventeen eighteen nineteen twenty";
    let text = readme().to_lowercase();
    let words: Vec<&str> = text
        .split(|c: char| !c.is_alphanumeric())
        .filter(|w| !w.is_empty())
        .collect();
    for (noun, causality) in [("inputs", Causality::Input), ("outputs", Causality::Output)] {
        let expected = names_of(causality).len();
        for pair in words.windows(3) {
            // "six inputs" or "six continuous inputs"
            let number = pair[0];
            if pair[1] != noun && (pair[1], pair[2]) != ("continuous", noun) {
                continue;
            }
            // Numbers in words only: digits before "outputs" are table cells ("482 | outputs").
            let value = WORDS.split_whitespace().position(|w| w == number);
            if let Some(value) = value {
                assert_eq!(
                    value, expected,
                    "README.md says \"{number} … {noun}\"; the FMU has {expected} {noun}"
                );
            }
        }
    }
}

/// The selector item name (`bdf2`, `esdirk`, …) of the integrator a simulation runs.
fn method_name(params: &Parameters, op: &OperatingPoint) -> String {
    let sim = build_simulation(params, op, 0.0).expect("the default case builds");
    format!("{:?}", sim.method()).to_lowercase()
}

#[test]
fn readme_names_the_integrator_the_automatic_rule_picks_for_each_model() {
    let rows = defaults_table(&readme());
    let lumped = Parameters::default();
    assert_eq!(lumped.tether_model, TetherKind::Lumped, "the default model");
    let lumped_method = method_name(&lumped, &OperatingPoint::default());
    // The Galerkin model refuses Table 1's static state (the cable below the anchor): the
    // suspended case (555 rad/s) is the one it runs.
    let (mut galerkin, op) = Preset::Suspended.build();
    galerkin.tether_model = TetherKind::Galerkin;
    let galerkin_method = method_name(&galerkin, &op);
    for (key, method) in [
        ("automatic integrator, lumped", lumped_method),
        ("automatic integrator, Galerkin", galerkin_method),
    ] {
        let cell = row(&rows, key);
        assert_eq!(
            backticked(cell).first().copied(),
            Some(method.as_str()),
            "README's {key:?} row {cell:?}: the code picks `{method}`"
        );
    }
}

#[test]
fn readme_states_the_default_relative_tolerance() {
    let rows = defaults_table(&readme());
    let cell = row(&rows, "`relative_tolerance`");
    let stated: f64 = cell
        .split_whitespace()
        .next()
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("the relative_tolerance row starts with a number: {cell:?}"));
    assert_eq!(
        stated, DEFAULT_RELATIVE_TOLERANCE,
        "README against the physics"
    );
    assert_eq!(Parameters::default().relative_tolerance, stated);
    let start = TetheredUav::variables()
        .iter()
        .find(|v| v.name == "relative_tolerance")
        .map(|v| match v.kind {
            VariableType::Real { start, .. } => start,
            _ => None,
        })
        .expect("the FMU has relative_tolerance");
    assert_eq!(start, Some(stated), "README against the FMU's start value");
    let table = TetheredUav::variables();
    let integrator = table
        .iter()
        .find(|v| v.name == "integrator")
        .expect("the FMU has integrator");
    let automatic = match integrator.kind {
        VariableType::Selector {
            items,
            first,
            start: Some(start),
            ..
        } => items[(start - first) as usize].0,
        _ => panic!("integrator is a selector with a start"),
    };
    assert_eq!(automatic, "automatic", "the FMU's default integrator");
}

/// The paths in backticks of the first cells of README's "Project layout" table.
fn layout_paths(readme: &str) -> Vec<String> {
    let start = readme
        .find("## Project layout")
        .expect("README.md has a Project layout section");
    readme[start..]
        .lines()
        .skip(1)
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .skip(2) // the header and the rule
        .flat_map(|l| {
            let first = l.trim_matches('|').split('|').next().unwrap_or("");
            backticked(first)
                .into_iter()
                .map(str::to_string)
                .collect::<Vec<_>>()
        })
        .collect()
}

/// C195 (issue 24): the layout table lists every crate of the workspace (the `members` of the root
/// Cargo.toml) and every top-level folder a clone holds (hidden ones and what `.gitignore` leaves
/// out of a clone aside, `.ci` included), so the table cannot fall behind the tree.
#[test]
fn c195_readme_layout_lists_every_crate_and_top_level_folder() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let paths = layout_paths(&readme());
    let listed = |dir: &str| paths.iter().any(|p| p.starts_with(&format!("{dir}/")));
    let manifest = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    let members = manifest
        .split("members = [")
        .nth(1)
        .and_then(|m| m.split(']').next())
        .expect("the root Cargo.toml lists its members");
    let crates: Vec<&str> = members
        .split(',')
        .map(|m| m.trim().trim_matches('"'))
        .filter(|m| !m.is_empty() && *m != ".")
        .collect();
    assert!(crates.len() >= 9, "{crates:?}");
    for member in &crates {
        assert!(
            listed(member),
            "README's layout table omits the crate {member}: {paths:?}"
        );
    }
    let ignored = ["target", "out", "__pycache__"];
    let mut folders = 0;
    for entry in std::fs::read_dir(root).unwrap() {
        let entry = entry.unwrap();
        let name = entry.file_name().to_string_lossy().into_owned();
        let hidden = name.starts_with('.') && name != ".ci";
        if !entry.path().is_dir() || hidden || ignored.contains(&name.as_str()) {
            continue;
        }
        folders += 1;
        assert!(
            listed(&name),
            "README's layout table omits the folder {name}/: {paths:?}"
        );
    }
    assert!(folders >= 10, "{folders} top-level folders");
}
