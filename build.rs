//! Generates the C header of the exported FMI 2.0 functions into `OUT_DIR/TetheredUAV.h` with
//! cbindgen, from the shell's export templates ([`fmi2_shell::header`]). The committed copy in
//! `include/` is compared with it by `tests/fmu_generated_files.rs` (which rewrites it with
//! `UPDATE_GENERATED=1`).

fn main() {
    fmi2_shell::header::build_script("TetheredUAV.h");
}
