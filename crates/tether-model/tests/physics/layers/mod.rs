//! The crate's top-level modules are layered: the `crate::`/`super::` paths of the library code in
//! `src/**/*.rs` form no cycle between top-level modules, and every such path leads to a module of
//! the same or an earlier layer of the table in `src/lib.rs` (the table is declared there once and
//! read here). Test code (`#[cfg(test)]` items and the files of `#[cfg(test)] mod x;`) and comments
//! (doc links included) are not dependencies of the library and are left out.
//!
//! Run: `cargo test -p tether-model --test physics layers::`.

mod source_text;

use source_text::{
    dependencies, module_path, read_sources, root_reexports, strip_comments_and_strings,
    without_test_items,
};
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// A source file: its path relative to `src/` with `/` separators, and its text.
type Source = (String, String);

/// Edges between top-level modules: module → (module it names → the first file naming it).
type Graph = BTreeMap<String, BTreeMap<String, String>>;

/// The top-level modules declared in `lib.rs` (`pub mod x;`, `mod x;`).
fn declared_modules(lib_code: &str) -> BTreeSet<String> {
    lib_code
        .split(';')
        .filter_map(|s| {
            // the statement's last line: attributes and earlier items end on lines above it
            let s = s.trim().lines().last().unwrap_or("").trim();
            let s = s.strip_prefix("pub ").unwrap_or(s);
            s.strip_prefix("mod ").map(|m| m.trim().to_owned())
        })
        .filter(|m| !m.contains('{'))
        .collect()
}

/// The graph between top-level modules of the library code of `sources` (lib.rs among them).
fn module_graph(sources: &[Source]) -> Graph {
    let lib = sources
        .iter()
        .find(|(p, _)| p == "lib.rs")
        .map(|(_, t)| strip_comments_and_strings(t))
        .expect("lib.rs");
    let modules = declared_modules(&lib);
    let reexports = root_reexports(&lib);
    let mut stripped = Vec::new();
    let mut test_only: Vec<String> = Vec::new();
    for (path, text) in sources {
        let (code, tests) = without_test_items(&strip_comments_and_strings(text), path);
        test_only.extend(tests);
        stripped.push((path.clone(), code));
    }
    let is_test_file = |path: &str| {
        test_only
            .iter()
            .any(|t| path == format!("{t}.rs") || path.starts_with(&format!("{t}/")))
    };
    let mut graph: Graph = modules
        .iter()
        .map(|m| (m.clone(), BTreeMap::new()))
        .collect();
    for (path, code) in &stripped {
        if path == "lib.rs" || is_test_file(path) {
            continue;
        }
        let own = module_path(path)[0].clone();
        for dep in dependencies(code, path, &modules, &reexports) {
            graph
                .entry(own.clone())
                .or_default()
                .entry(dep)
                .or_insert_with(|| path.clone());
        }
    }
    graph
}

/// A cycle of `graph` as the modules along it (first = last), `None` if it has none.
fn find_cycle(graph: &Graph) -> Option<Vec<String>> {
    fn visit(
        node: &str,
        graph: &Graph,
        state: &mut BTreeMap<String, u8>,
        stack: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        state.insert(node.to_owned(), 1);
        stack.push(node.to_owned());
        for next in graph.get(node).into_iter().flat_map(|e| e.keys()) {
            match state.get(next.as_str()).copied().unwrap_or(0) {
                1 => {
                    let from = stack.iter().position(|m| m == next).unwrap();
                    let mut cycle = stack[from..].to_vec();
                    cycle.push(next.clone());
                    return Some(cycle);
                }
                0 => {
                    if let Some(c) = visit(next, graph, state, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(node.to_owned(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for node in graph.keys() {
        if state.get(node.as_str()).copied().unwrap_or(0) == 0 {
            let mut stack = Vec::new();
            if let Some(c) = visit(node, graph, &mut state, &mut stack) {
                return Some(c);
            }
        }
    }
    None
}

/// The layer table of lib.rs's doc: lines `//! N. name: [`a`], [`b`] …`, layer N = line order.
fn declared_layers(lib_text: &str) -> Vec<(String, Vec<String>)> {
    let mut layers = Vec::new();
    for line in lib_text.lines() {
        let Some(doc) = line.strip_prefix("//!") else {
            continue;
        };
        let doc = doc.trim();
        let Some((number, rest)) = doc.split_once(". ") else {
            continue;
        };
        if number.is_empty() || !number.chars().all(|c| c.is_ascii_digit()) {
            continue;
        }
        let Some((name, list)) = rest.split_once(':') else {
            continue;
        };
        let list = list.split(" — ").next().unwrap_or(list);
        let modules: Vec<String> = list
            .split("[`")
            .skip(1)
            .filter_map(|s| s.split_once("`]").map(|(m, _)| m.to_owned()))
            .collect();
        layers.push((name.trim().to_owned(), modules));
    }
    layers
}

/// Every breach of `layers` by `graph`: a module in no layer or in two, and an edge to a module of
/// a later layer.
fn layer_violations(graph: &Graph, layers: &[(String, Vec<String>)]) -> Vec<String> {
    let mut level = BTreeMap::new();
    let mut problems = Vec::new();
    for (k, (_, modules)) in layers.iter().enumerate() {
        for m in modules {
            if level.insert(m.clone(), k).is_some() {
                problems.push(format!("module `{m}` is in two layers"));
            }
        }
    }
    for (module, edges) in graph {
        let Some(&from) = level.get(module) else {
            problems.push(format!(
                "module `{module}` is in no layer of lib.rs's table"
            ));
            continue;
        };
        for (target, file) in edges {
            if let Some(&to) = level.get(target) {
                if to > from {
                    problems.push(format!(
                        "`{module}` (layer {} {}) uses `{target}` (layer {} {}) in src/{file}; \
                         a module may use only its own or earlier layers",
                        from + 1,
                        layers[from].0,
                        to + 1,
                        layers[to].0
                    ));
                }
            }
        }
    }
    problems
}

fn crate_sources() -> Vec<Source> {
    let mut sources = Vec::new();
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    read_sources(&src, "", &mut sources);
    sources
}

#[test]
fn top_level_modules_form_no_cycle() {
    let graph = module_graph(&crate_sources());
    // the scan sees the edges a model certainly has
    assert!(graph["lumped"].contains_key("params"), "{graph:?}");
    assert!(graph["tether"].contains_key("galerkin"), "{graph:?}");
    assert!(graph["tether"].contains_key("spatial"), "{graph:?}");
    assert!(graph["spatial"].contains_key("lumped"), "{graph:?}");
    assert!(graph["spatial"].contains_key("uav"), "{graph:?}");
    if let Some(cycle) = find_cycle(&graph) {
        let steps: Vec<String> = cycle
            .windows(2)
            .map(|w| format!("{} -> {} (src/{})", w[0], w[1], graph[&w[0]][&w[1]]))
            .collect();
        panic!(
            "the top-level modules form a cycle: {}\n{}",
            cycle.join(" -> "),
            steps.join("\n")
        );
    }
}

#[test]
fn modules_use_only_their_own_or_earlier_layers() {
    let sources = crate_sources();
    let lib = &sources.iter().find(|(p, _)| p == "lib.rs").unwrap().1;
    let layers = declared_layers(lib);
    assert!(
        layers.len() >= 5,
        "lib.rs's layer table not found: {layers:?}"
    );
    let problems = layer_violations(&module_graph(&sources), &layers);
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

fn planted(files: &[(&str, &str)]) -> Vec<Source> {
    files
        .iter()
        .map(|(p, t)| (p.to_string(), t.to_string()))
        .collect()
}

#[test]
fn a_planted_cycle_is_found_and_named() {
    let sources = planted(&[
        (
            "lib.rs",
            "//! A crate.\n#![deny(missing_docs)]\n\npub mod a;\npub mod b;\npub mod c;\npub use c::Thing;\n",
        ),
        // each edge by another form, so the cycle is found only if all three are read: a group,
        // a root re-export from a nested file, `super::` from a top-level module's file
        ("a.rs", "use crate::{b::X, other};\n"),
        ("b/mod.rs", "mod inner;\n"),
        ("b/inner.rs", "fn f() -> crate::Thing { todo!() }\n"),
        ("c.rs", "pub struct Thing;\nuse super::a;\n"),
    ]);
    let graph = module_graph(&sources);
    let cycle = find_cycle(&graph).expect("the planted cycle a -> b -> c -> a");
    assert_eq!(cycle.len(), 4, "{cycle:?}");
    assert_eq!(cycle.first(), cycle.last());
    let mut members = cycle[..3].to_vec();
    members.sort();
    assert_eq!(members, ["a", "b", "c"]);
}

#[test]
fn test_code_comments_and_strings_are_no_dependencies() {
    let sources = planted(&[
        ("lib.rs", "pub mod a;\npub mod b;\n"),
        (
            "a/mod.rs",
            "//! see [`crate::b::X`]\n\
             #[cfg(test)]\nmod tests;\n\
             #[cfg(test)]\n#[allow(unused)]\nmod more { use crate::b::Y; }\n\
             const S: &str = \"crate::b::Z\"; /* crate::b */\n",
        ),
        ("a/tests.rs", "use crate::b::W;\n"),
        ("b.rs", "use crate::a::V;\n"),
    ]);
    let graph = module_graph(&sources);
    assert!(find_cycle(&graph).is_none(), "{graph:?}");
    assert!(graph["a"].is_empty(), "{graph:?}");
    assert!(graph["b"].contains_key("a"), "{graph:?}");
}

#[test]
fn a_planted_upward_use_breaks_the_layers() {
    let lib = "//! 1. low: [`a`]\n//! 2. high: [`b`], [`c`]\npub mod a;\npub mod b;\npub mod c;\n";
    let sources = planted(&[
        ("lib.rs", lib),
        ("a.rs", "use crate::b::X;\n"),
        ("b.rs", "use crate::c::Y;\n"),
        ("c.rs", ""),
    ]);
    let graph = module_graph(&sources);
    assert!(find_cycle(&graph).is_none());
    let layers = declared_layers(lib);
    assert_eq!(layers.len(), 2);
    let problems = layer_violations(&graph, &layers);
    assert_eq!(problems.len(), 1, "{problems:?}");
    assert!(problems[0].contains("`a` (layer 1 low) uses `b` (layer 2 high)"));
}
