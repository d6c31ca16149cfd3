//! Writes the `.fmu` archive: `modelDescription.xml`, `binaries/linux64/TetheredUAV.so` and
//! `documentation/index.html`, exactly these three entries, with forward slashes.
//!
//! Usage: `package_fmu <path of the built cdylib> <output .fmu>` (run by `scripts/build-fmu.sh`).

use std::io::Write;
use tethered_uav_fmu::fmi2::tethered_uav::documentation_html;
use tethered_uav_fmu::fmi2::tethered_uav_model_description;
use zip::write::SimpleFileOptions;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        eprintln!("usage: package_fmu <libtethered_uav_fmu.so> <TetheredUAV.fmu>");
        std::process::exit(2);
    }
    if let Err(e) = package(&args[1], &args[2]) {
        eprintln!("package_fmu: {e}");
        std::process::exit(1);
    }
}

fn package(library: &str, output: &str) -> Result<(), Box<dyn std::error::Error>> {
    let binary = std::fs::read(library).map_err(|e| format!("cannot read {library}: {e}"))?;
    if let Some(dir) = std::path::Path::new(output).parent() {
        std::fs::create_dir_all(dir)?;
    }
    let file = std::fs::File::create(output).map_err(|e| format!("cannot create {output}: {e}"))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let entries: [(&str, Vec<u8>); 3] = [
        (
            "modelDescription.xml",
            tethered_uav_model_description().into_bytes(),
        ),
        ("binaries/linux64/TetheredUAV.so", binary),
        (
            "documentation/index.html",
            documentation_html().into_bytes(),
        ),
    ];
    for (name, bytes) in entries {
        zip.start_file(name, options)?;
        zip.write_all(&bytes)?;
    }
    zip.finish()?;
    Ok(())
}
