//! Writes `TetheredUAV.fmu`: `modelDescription.xml`, `binaries/linux64/TetheredUAV.so` and
//! `documentation/index.html` (the shell's [`fmi2_shell::package`]).
//!
//! Usage: `package_fmu <path of the built cdylib> <output .fmu>` (run by `scripts/build-fmu.sh`).

use tethered_uav_fmu::documentation_html;
use tethered_uav_fmu::TetheredUav;

fn main() {
    fmi2_shell::package::package_main::<TetheredUav>(&documentation_html());
}
