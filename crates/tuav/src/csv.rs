//! Writing CSV files: a header line, then rows of numbers (shortest exact representation, so a
//! value read back is the value written) or text fields.

use crate::error::CliError;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// One field of a row.
#[derive(Debug, Clone, PartialEq)]
pub enum Field {
    /// A number, in Rust's shortest round-trip form (`1.0`, `1e-7`); NaN is written as `NaN`.
    Number(f64),
    /// Text, quoted when it holds a comma, a quote or a line break.
    Text(String),
}

impl From<f64> for Field {
    fn from(v: f64) -> Self {
        Field::Number(v)
    }
}

impl Field {
    fn write(&self, out: &mut impl Write) -> std::io::Result<()> {
        match self {
            Field::Number(v) => write!(out, "{v:?}"),
            Field::Text(t) if t.contains([',', '"', '\n', '\r']) => {
                write!(out, "\"{}\"", t.replace('"', "\"\""))
            }
            Field::Text(t) => out.write_all(t.as_bytes()),
        }
    }
}

/// A CSV file being written.
pub struct CsvWriter {
    out: BufWriter<File>,
    path: PathBuf,
    columns: usize,
}

impl CsvWriter {
    /// Creates `path` and writes the header.
    pub fn create(path: &Path, header: &[String]) -> Result<Self, CliError> {
        let file = File::create(path).map_err(|e| CliError::io(path, e))?;
        let mut w = CsvWriter {
            out: BufWriter::new(file),
            path: path.to_path_buf(),
            columns: header.len(),
        };
        let fields: Vec<Field> = header.iter().map(|h| Field::Text(h.clone())).collect();
        w.row(&fields)?;
        Ok(w)
    }

    /// Writes one row; it must have as many fields as the header.
    pub fn row(&mut self, fields: &[Field]) -> Result<(), CliError> {
        if fields.len() != self.columns {
            return Err(CliError::Failed(format!(
                "internal error: row of {} fields for {} columns in {}",
                fields.len(),
                self.columns,
                self.path.display()
            )));
        }
        let result = (|| {
            for (i, f) in fields.iter().enumerate() {
                if i > 0 {
                    self.out.write_all(b",")?;
                }
                f.write(&mut self.out)?;
            }
            self.out.write_all(b"\n")
        })();
        result.map_err(|e| CliError::io(&self.path, e))
    }

    /// Writes a row of numbers.
    pub fn numbers(&mut self, values: &[f64]) -> Result<(), CliError> {
        let fields: Vec<Field> = values.iter().map(|&v| Field::Number(v)).collect();
        self.row(&fields)
    }

    /// Flushes the file.
    pub fn finish(mut self) -> Result<(), CliError> {
        self.out.flush().map_err(|e| CliError::io(&self.path, e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_round_trip_numbers_and_quoted_text() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.csv");
        let mut w = CsvWriter::create(&path, &["x".into(), "note".into()]).unwrap();
        w.row(&[Field::Number(0.1 + 0.2), Field::Text("a, \"b\"".into())])
            .unwrap();
        w.row(&[Field::Number(f64::NAN), Field::Text("ok".into())])
            .unwrap();
        assert!(w.numbers(&[1.0]).is_err());
        w.finish().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "x,note");
        assert_eq!(lines[1], "0.30000000000000004,\"a, \"\"b\"\"\"");
        assert_eq!(lines[2], "NaN,ok");
        let back: f64 = lines[1].split(',').next().unwrap().parse().unwrap();
        assert_eq!(back, 0.1 + 0.2);
    }
}
