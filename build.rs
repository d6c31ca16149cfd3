//! Generates the C header of the exported FMI 2.0 functions into `OUT_DIR/TetheredUAV.h` with
//! cbindgen. The committed copy in `include/` is compared with it by `tests/fmu_generated_files.rs`
//! (which rewrites it with `UPDATE_GENERATED=1`).

fn main() {
    println!("cargo:rerun-if-changed=src/fmi2");
    println!("cargo:rerun-if-changed=cbindgen.toml");
    let crate_dir = std::env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR");
    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR");
    let config = cbindgen::Config::from_file(format!("{crate_dir}/cbindgen.toml"))
        .expect("cbindgen.toml is readable");
    match cbindgen::Builder::new()
        .with_crate(&crate_dir)
        .with_config(config)
        .generate()
    {
        Ok(bindings) => {
            bindings.write_to_file(format!("{out_dir}/TetheredUAV.h"));
        }
        Err(e) => panic!("cbindgen failed to generate the header: {e}"),
    }
}
