//! Reading the library's sources for the layer check: the files under `src/`, their text without
//! comments and strings, without test items, and the `crate::`/`super::` paths each one names.

use super::Source;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

pub(super) fn read_sources(dir: &Path, prefix: &str, out: &mut Vec<Source>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if path.is_dir() {
            read_sources(&path, &format!("{prefix}{name}/"), out);
        } else if name.ends_with(".rs") {
            let text = std::fs::read_to_string(&path).expect("source file");
            out.push((format!("{prefix}{name}"), text));
        }
    }
}

/// The code of `text` without comments (line, block and doc comments) and string literals, so
/// that a path in a doc link or a message is not taken for a dependency.
pub(super) fn strip_comments_and_strings(text: &str) -> String {
    let b: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < b.len() {
        let next = b.get(i + 1).copied();
        if b[i] == '/' && next == Some('/') {
            while i < b.len() && b[i] != '\n' {
                i += 1;
            }
        } else if b[i] == '/' && next == Some('*') {
            let mut depth = 0;
            while i < b.len() {
                if b[i] == '/' && b.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if b[i] == '*' && b.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if b[i] == '"' {
            i += 1;
            while i < b.len() && b[i] != '"' {
                i += if b[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
            out.push_str("\"\"");
        } else if b[i] == '\'' && next.is_some() && b.get(i + 2) == Some(&'\'') {
            // a char literal such as '"' or '{' (lifetimes have no closing quote two further on)
            out.push_str("' '");
            i += 3;
        } else if b[i] == '\'' && next == Some('\\') {
            // an escaped char literal: '\n', '\'', '\u{..}'
            i += 3;
            while i < b.len() && b[i] != '\'' {
                i += 1;
            }
            i += 1;
            out.push_str("' '");
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    out
}

/// The end (exclusive) of the item starting at `start`: its matching `}` when a `{` comes before
/// the first `;`, else that `;`.
fn item_end(code: &[char], start: usize) -> usize {
    let mut i = start;
    while i < code.len() && code[i] != '{' && code[i] != ';' {
        i += 1;
    }
    if i < code.len() && code[i] == '{' {
        let mut depth = 0;
        while i < code.len() {
            match code[i] {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        return i + 1;
                    }
                }
                _ => {}
            }
            i += 1;
        }
    }
    (i + 1).min(code.len())
}

/// The module path of a file (`lumped/mod.rs` → [lumped], `lumped/forces.rs` → [lumped, forces]).
pub(super) fn module_path(file: &str) -> Vec<String> {
    let stem = file.trim_end_matches(".rs");
    let mut parts: Vec<String> = stem.split('/').map(str::to_owned).collect();
    if matches!(parts.last().map(String::as_str), Some("mod" | "lib")) {
        parts.pop();
    }
    parts
}

/// The directory (relative to `src/`, with a trailing `/` unless empty) that holds the files of
/// the modules `file` declares with `mod name;`.
fn child_dir(file: &str) -> String {
    let mp = module_path(file);
    if mp.is_empty() {
        String::new()
    } else {
        format!("{}/", mp.join("/"))
    }
}

/// The library code of `code` (comments already stripped) without its `#[cfg(test)]` items, and
/// the file prefixes of the modules it declares test-only (`#[cfg(test)] mod tests;`).
pub(super) fn without_test_items(code: &str, file: &str) -> (String, Vec<String>) {
    let chars: Vec<char> = code.chars().collect();
    let marker: Vec<char> = "#[cfg(test)]".chars().collect();
    let mut out = String::new();
    let mut test_files = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        if chars[i..].starts_with(&marker) {
            let mut j = i + marker.len();
            // further attributes of the same item
            loop {
                while j < chars.len() && chars[j].is_whitespace() {
                    j += 1;
                }
                if chars[j..].starts_with(&['#', '[']) {
                    while j < chars.len() && chars[j] != ']' {
                        j += 1;
                    }
                    j += 1;
                } else {
                    break;
                }
            }
            let end = item_end(&chars, j);
            let item: String = chars[j..end].iter().collect();
            let words: Vec<&str> = item
                .split(|c: char| !(c.is_alphanumeric() || c == '_'))
                .filter(|w| !w.is_empty())
                .collect();
            if let Some(k) = words.iter().position(|w| *w == "mod") {
                if item.trim_end().ends_with(';') {
                    test_files.push(format!("{}{}", child_dir(file), words[k + 1]));
                }
            }
            i = end;
        } else {
            out.push(chars[i]);
            i += 1;
        }
    }
    (out, test_files)
}

/// The top-level module each name re-exported at the crate root comes from (`pub use
/// simulation::Simulation;` → Simulation: simulation), so `crate::Simulation` counts as a use of
/// `simulation`.
pub(super) fn root_reexports(lib_code: &str) -> BTreeMap<String, String> {
    let mut map = BTreeMap::new();
    for stmt in lib_code.split(';') {
        let stmt = stmt.trim();
        let Some(rest) = stmt.strip_prefix("pub use ") else {
            continue;
        };
        let rest = rest
            .trim_start_matches("crate::")
            .trim_start_matches("self::");
        let Some((module, names)) = rest.split_once("::") else {
            continue;
        };
        for name in names.trim_matches(|c| c == '{' || c == '}').split(',') {
            let name = name.trim();
            let name = name.rsplit("::").next().unwrap_or(name);
            let name = name.rsplit(" as ").next().unwrap_or(name).trim();
            if !name.is_empty() {
                map.insert(name.to_owned(), module.trim().to_owned());
            }
        }
    }
    map
}

fn identifier_at(chars: &[char], mut i: usize) -> (String, usize) {
    let start = i;
    while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
        i += 1;
    }
    (chars[start..i].iter().collect(), i)
}

/// The first segments of the paths in the group starting at `chars[i] == '{'` (top level only).
fn group_heads(chars: &[char], i: usize) -> Vec<String> {
    let end = item_end(chars, i);
    let inner: String = chars[i + 1..end.saturating_sub(1)].iter().collect();
    let mut heads = Vec::new();
    let mut depth = 0;
    let mut current = String::new();
    for c in inner.chars().chain(std::iter::once(',')) {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                let head = current.trim().split("::").next().unwrap_or("").trim();
                if !head.is_empty() {
                    heads.push(head.to_owned());
                }
                current.clear();
                continue;
            }
            _ => {}
        }
        current.push(c);
    }
    heads
}

/// The top-level modules the library code of `file` names outside its own.
pub(super) fn dependencies(
    code: &str,
    file: &str,
    modules: &BTreeSet<String>,
    reexports: &BTreeMap<String, String>,
) -> BTreeSet<String> {
    let chars: Vec<char> = code.chars().collect();
    let own = module_path(file);
    let mut found = BTreeSet::new();
    let mut resolve = |head: &str| {
        let target = if modules.contains(head) {
            Some(head.to_owned())
        } else {
            reexports.get(head).cloned()
        };
        if let Some(t) = target {
            if own.first() != Some(&t) {
                found.insert(t);
            }
        }
    };
    let mut i = 0;
    while i < chars.len() {
        let at_word_start = i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '_');
        if !at_word_start {
            i += 1;
            continue;
        }
        let (word, after) = identifier_at(&chars, i);
        if word != "crate" && word != "super" {
            i = after.max(i + 1);
            continue;
        }
        // `super::super::…` climbs from the file's module; reaching the root names a module
        let mut depth = own.len();
        let mut j = i;
        let mut at_root = false;
        loop {
            let (w, end) = identifier_at(&chars, j);
            if w == "crate" {
                depth = 0;
            } else if w == "super" {
                depth = depth.saturating_sub(1);
            } else {
                break;
            }
            if !chars[end..].starts_with(&[':', ':']) {
                at_root = false;
                j = end;
                break;
            }
            j = end + 2;
            at_root = depth == 0;
        }
        if at_root {
            if chars.get(j) == Some(&'{') {
                for head in group_heads(&chars, j) {
                    resolve(&head);
                }
            } else {
                let (head, _) = identifier_at(&chars, j);
                resolve(&head);
            }
        }
        i = j.max(i + 1);
    }
    found
}
