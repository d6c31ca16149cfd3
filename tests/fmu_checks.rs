//! The model-independent whole-FMU checks of `fmi2_host::checks` (the same ones every FMU of the
//! workspace passes), for TetheredUAV. Its model-specific behaviour (physics, its Discard and
//! initialization-failure paths in detail, input and output derivatives) is tested in the other
//! `tests/fmu_*.rs` files.

mod common;

use common::uav::vr;
use common::{checks, Instance, OK};

/// [`common::uav::diverging_case`]: the Galerkin model in a 95 m/s headwind gust leaves its validity
/// domain about 5.5 s in, so the step to 8 s is discarded.
fn diverging(inst: &Instance) {
    common::uav::diverging_case().apply(inst);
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
        variables: checks::variables_of(tethered_uav_fmu::variable_table()),
        capabilities: checks::Capabilities::of(&tethered_uav_fmu::INFO),
        step: 0.05,
        discard: Some(checks::Discard {
            prepare: diverging,
            step: common::uav::DIVERGING_STEP,
        }),
        init_error: Some(galerkin_at_table_1),
    }
}

fmi2_host::whole_fmu_checks!(tethered_uav);
