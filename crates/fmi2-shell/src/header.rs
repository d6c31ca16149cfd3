//! The C header of the exported functions, generated with cbindgen from the `exports/` templates and
//! [`crate::types`] (cbindgen reads source files; the templates are what every FMU compiles).
//! For FMU crates' build scripts (feature `header`).

use std::path::{Path, PathBuf};

/// Writes the header of the exports to `output`. `config` is the FMU's cbindgen.toml (guard, title).
pub fn write_header(config: &Path, output: &Path) -> Result<(), String> {
    let config = cbindgen::Config::from_file(config)
        .map_err(|e| format!("cannot read {}: {e}", config.display()))?;
    let mut builder = cbindgen::Builder::new().with_config(config);
    for file in sources() {
        builder = builder.with_src(file);
    }
    let bindings = builder
        .generate()
        .map_err(|e| format!("cbindgen failed to generate the header: {e}"))?;
    bindings.write_to_file(output);
    Ok(())
}

/// The source files the header is made of, for `cargo:rerun-if-changed`.
pub fn sources() -> Vec<PathBuf> {
    let shell = Path::new(env!("CARGO_MANIFEST_DIR"));
    ["lifecycle", "access", "co_simulation", "fmu_state"]
        .iter()
        .map(|m| shell.join("exports").join(format!("{m}.rs")))
        .chain([shell.join("src/types.rs")])
        .collect()
}
