//! Writes `TetherController.fmu`: `modelDescription.xml`, `binaries/linux64/TetherController.so`
//! and `documentation/index.html` (the shell's [`fmi2_shell::package`]).
//!
//! Usage: `package_controller_fmu <path of the built cdylib> <output .fmu>` (run by
//! `scripts/build-fmu.sh`).

use tether_controller::documentation::documentation_html;
use tether_controller::TetherControllerFmu;

fn main() {
    fmi2_shell::package::package_main::<TetherControllerFmu>(&documentation_html());
}
