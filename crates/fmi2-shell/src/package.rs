//! Writes a `.fmu` archive: `modelDescription.xml`, `binaries/linux64/<modelIdentifier>.so` and
//! `documentation/index.html`, exactly these three entries, with forward slashes.

use crate::model_description::model_description;
use crate::model_interface::FmuModel;
use std::io::Write;
use std::path::Path;
use zip::write::SimpleFileOptions;

/// Packages the shared library at `library` (built from the crate that exports `M`) with `M`'s
/// generated model description and the given documentation page into the archive `output`.
pub fn write_fmu<M: FmuModel>(
    library: &Path,
    documentation_html: &str,
    output: &Path,
) -> Result<(), String> {
    let binary =
        std::fs::read(library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;
    if let Some(dir) = output.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let file = std::fs::File::create(output)
        .map_err(|e| format!("cannot create {}: {e}", output.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let description = model_description::<M>();
    let binary_entry = format!("binaries/linux64/{}.so", M::info().model_identifier);
    let entries: [(&str, &[u8]); 3] = [
        ("modelDescription.xml", description.as_bytes()),
        (binary_entry.as_str(), &binary),
        ("documentation/index.html", documentation_html.as_bytes()),
    ];
    for (name, bytes) in entries {
        zip.start_file(name, options)
            .and_then(|()| zip.write_all(bytes).map_err(Into::into))
            .map_err(|e| format!("cannot write {name} into {}: {e}", output.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("cannot finish {}: {e}", output.display()))?;
    Ok(())
}

/// The `main` of an FMU crate's packaging binary: `<program> <built cdylib> <output .fmu>`.
/// Exits 2 on a usage error and 1 when packaging fails.
pub fn package_main<M: FmuModel>(documentation_html: &str) {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        eprintln!(
            "usage: {} <built shared library> <{}.fmu>",
            args.first().map(String::as_str).unwrap_or("package"),
            M::info().model_identifier
        );
        std::process::exit(2);
    }
    if let Err(e) = write_fmu::<M>(Path::new(&args[1]), documentation_html, Path::new(&args[2])) {
        eprintln!("{}: {e}", args[0]);
        std::process::exit(1);
    }
}
