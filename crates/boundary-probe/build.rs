//! Writes the shell's FMI 2.0 and FMI 3.0 exports for [`Probe`](src/lib.rs) into `OUT_DIR`, as the
//! FMU crates' build scripts do (without their C headers: the probe is never shipped).

fn main() {
    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR");
    if let Err(e) =
        fmi_shell::export_source::write_exports("crate::Probe", std::path::Path::new(&out_dir))
    {
        panic!("{e}");
    }
}
