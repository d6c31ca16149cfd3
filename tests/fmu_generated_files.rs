//! The committed generated files equal what the code generates:
//! `modelDescription/modelDescription.xml`, `include/TetheredUAV.h` (cbindgen, from build.rs) and the
//! variable list in `README.md` between `<!-- variables:begin -->` and `<!-- variables:end -->`.
//!
//! To regenerate them after a change, run
//! `UPDATE_GENERATED=1 cargo test --test fmu_generated_files` and commit the result.

use std::path::PathBuf;
use tethered_uav_fmu::fmi2::{tethered_uav_model_description, variables_markdown};

const BEGIN: &str = "<!-- variables:begin -->";
const END: &str = "<!-- variables:end -->";

fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn updating() -> bool {
    std::env::var("UPDATE_GENERATED").is_ok_and(|v| v == "1")
}

/// Compares `path` with `generated`; with UPDATE_GENERATED=1 rewrites it instead.
fn check_current(path: &str, generated: &str) {
    let file = repo(path);
    if updating() {
        std::fs::create_dir_all(file.parent().unwrap()).unwrap();
        std::fs::write(&file, generated).unwrap();
        return;
    }
    let committed = std::fs::read_to_string(&file).unwrap_or_default();
    assert!(
        committed == generated,
        "{path} is out of date: run `UPDATE_GENERATED=1 cargo test --test fmu_generated_files`"
    );
}

#[test]
fn model_description_is_current() {
    check_current(
        "modelDescription/modelDescription.xml",
        &tethered_uav_model_description(),
    );
}

#[test]
fn c_header_is_current() {
    let generated = include_str!(concat!(env!("OUT_DIR"), "/TetheredUAV.h"));
    check_current("include/TetheredUAV.h", generated);
}

/// The 34 functions of the FMI 2.0 common and Co-Simulation API.
const FMI2_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

#[test]
fn header_declares_all_34_functions() {
    let header = include_str!(concat!(env!("OUT_DIR"), "/TetheredUAV.h"));
    for name in FMI2_FUNCTIONS {
        assert_eq!(
            header.matches(&format!("{name}(")).count(),
            1,
            "{name} must be declared exactly once"
        );
    }
    let declared = header.matches(" fmi2").count() + header.matches("*fmi2").count();
    assert!(declared >= 34);
}

#[test]
fn readme_contains_the_variable_list() {
    let readme_path = repo("README.md");
    let readme = std::fs::read_to_string(&readme_path).unwrap();
    let section = format!("{BEGIN}\n{}{END}", variables_markdown());
    if updating() {
        let updated = match (readme.find(BEGIN), readme.find(END)) {
            (Some(b), Some(e)) if b < e => {
                format!("{}{section}{}", &readme[..b], &readme[e + END.len()..])
            }
            _ => format!("{}\n\n## FMU variables\n\n{section}\n", readme.trim_end()),
        };
        std::fs::write(&readme_path, updated).unwrap();
        return;
    }
    assert!(
        readme.contains(&section),
        "README.md's variable list is out of date: run `UPDATE_GENERATED=1 cargo test --test fmu_generated_files`"
    );
}

#[test]
fn guid_changes_with_the_description() {
    use tethered_uav_fmu::fmi2::model_description::guid_of;
    use tethered_uav_fmu::fmi2::{FmuModel, TetheredUav};
    let info = TetheredUav::info();
    let vars = TetheredUav::variables();
    let guid = tethered_uav_fmu::fmi2::tethered_uav::guid();
    assert_eq!(guid, guid_of(info, &vars));
    assert!(tethered_uav_model_description().contains(&format!("guid=\"{guid}\"")));
    let mut changed = vars.to_vec();
    changed[0].description.push('!');
    assert_ne!(guid_of(info, &changed), guid);
    let mut other = info.clone();
    other.default_stop_time = 60.0;
    assert_ne!(guid_of(&other, &vars), guid);
}
