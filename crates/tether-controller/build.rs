//! Generates the C header of the exported FMI 2.0 functions into `OUT_DIR/TetherController.h` with
//! cbindgen, from the shell's export templates ([`fmi2_shell::header`]). The committed copy in
//! `include/` is compared with it by `tests/generated_files.rs` (`UPDATE_GENERATED=1` rewrites it).

fn main() {
    fmi2_shell::header::build_script("TetherController.h");
}
