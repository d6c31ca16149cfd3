//! Helpers shared by the `tuav` command-line tests: run the binary, read its CSV files.

#![allow(dead_code)]

use assert_cmd::Command;
use std::path::Path;

/// The `tuav` binary as a command.
pub fn tuav() -> Command {
    Command::cargo_bin("tuav").expect("the tuav binary is built for the tests")
}

/// A CSV file: header and rows of text fields (no quoted commas in the files the tests read).
pub struct Csv {
    /// Column names.
    pub header: Vec<String>,
    /// Rows of fields.
    pub rows: Vec<Vec<String>>,
}

impl Csv {
    /// Reads `path`; panics with the path on a malformed file (every row as long as the header).
    pub fn read(path: &Path) -> Csv {
        let text = std::fs::read_to_string(path)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        let mut lines = text.lines();
        let header: Vec<String> = lines
            .next()
            .unwrap_or_else(|| panic!("{} is empty", path.display()))
            .split(',')
            .map(String::from)
            .collect();
        let rows: Vec<Vec<String>> = lines
            .map(|l| l.split(',').map(String::from).collect::<Vec<_>>())
            .collect();
        for (i, r) in rows.iter().enumerate() {
            assert_eq!(
                r.len(),
                header.len(),
                "{} row {} has {} fields for {} columns",
                path.display(),
                i + 1,
                r.len(),
                header.len()
            );
        }
        Csv { header, rows }
    }

    /// Index of a column; panics when missing.
    pub fn index(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.header))
    }

    /// A column as numbers; panics on a field that is not a number.
    pub fn column(&self, name: &str) -> Vec<f64> {
        let i = self.index(name);
        self.rows
            .iter()
            .map(|r| {
                r[i].parse::<f64>()
                    .unwrap_or_else(|_| panic!("{name}: '{}' is not a number", r[i]))
            })
            .collect()
    }
}

/// Asserts that `path` is a PNG file of some substance.
pub fn assert_png(path: &Path) {
    let bytes =
        std::fs::read(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    assert!(
        bytes.len() > 2000,
        "{} is only {} bytes",
        path.display(),
        bytes.len()
    );
    assert_eq!(
        &bytes[..8],
        b"\x89PNG\r\n\x1a\n",
        "{} is not a PNG",
        path.display()
    );
}

/// The model's outputs in order: their names are the columns after `time` in timeseries.csv.
#[allow(unused_imports)] // not every test binary that includes this module reads it
pub use tether_model::OUTPUTS;
