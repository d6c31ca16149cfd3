//! Generates the C header of the exported FMI 2.0 functions into `OUT_DIR/TetheredUAV.h` with
//! cbindgen, from the shell's export templates (`fmi2_shell::header`). The committed copy in
//! `include/` is compared with it by `tests/fmu_generated_files.rs` (which rewrites it with
//! `UPDATE_GENERATED=1`).

fn main() {
    println!("cargo:rerun-if-changed=cbindgen.toml");
    for source in fmi2_shell::header::sources() {
        println!("cargo:rerun-if-changed={}", source.display());
    }
    let crate_dir = std::env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR");
    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR");
    if let Err(e) = fmi2_shell::header::write_header(
        std::path::Path::new(&format!("{crate_dir}/cbindgen.toml")),
        std::path::Path::new(&format!("{out_dir}/TetheredUAV.h")),
    ) {
        panic!("{e}");
    }
}
