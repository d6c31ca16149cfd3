//! Prints the probe's FMI 2.0 GUID and FMI 3.0 instantiation token, one a line: what
//! tests/cross/harness.c needs to instantiate it (scripts/test-cross.sh).

fn main() {
    println!("{}", boundary_probe::guid());
    println!("{}", boundary_probe::token());
}
