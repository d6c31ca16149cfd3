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

/// The whole build script of an FMU crate: writes `OUT_DIR/<header_name>` from the crate's
/// `cbindgen.toml` and tells cargo when to rerun. Panics (fails the build) when cbindgen fails.
pub fn build_script(header_name: &str) {
    println!("cargo:rerun-if-changed=cbindgen.toml");
    for source in sources() {
        println!("cargo:rerun-if-changed={}", source.display());
    }
    let crate_dir = std::env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR");
    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR");
    if let Err(e) = write_header(
        &Path::new(&crate_dir).join("cbindgen.toml"),
        &Path::new(&out_dir).join(header_name),
    ) {
        panic!("{e}");
    }
}
