//! The model-independent whole-FMU checks of `fmi2_host::checks` (the same ones every FMU of the
//! workspace passes), for TetheredUAV. Its model-specific behaviour (physics, its Discard and
//! initialization-failure paths in detail, input and output derivatives) is tested in the other
//! `tests/fmu_*.rs` files.

mod common;

use common::uav::vr;
use common::{checks, Instance, OK};

/// RK4 far beyond its stability limit: a 500 s step from these settings is discarded.
fn unstable_solver(inst: &Instance) {
    assert_eq!(inst.set_real(&[vr("solver_step")], &[10.0]), OK);
}

/// The Galerkin model at the paper's Table 1 rotor speeds cannot lift its cable: initialization
/// fails (state error).
fn galerkin_at_table_1(inst: &Instance) {
    assert_eq!(inst.set_integer(&[vr("tether_model")], &[2]), OK);
}

fn tethered_uav() -> checks::FmuUnderTest {
    checks::FmuUnderTest {
        library: common::library_path(),
        guid: common::uav::guid().to_string(),
        variables: checks::variables_of(tethered_uav_fmu::fmi2::variable_table()),
        capabilities: checks::Capabilities::of(&tethered_uav_fmu::fmi2::tethered_uav::INFO),
        step: 0.05,
        discard: Some(checks::Discard {
            prepare: unstable_solver,
            step: 500.0,
        }),
        init_error: Some(galerkin_at_table_1),
    }
}

fmi2_host::whole_fmu_checks!(tethered_uav);
