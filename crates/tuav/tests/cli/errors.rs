//! Bad arguments: one line on stderr naming the parameter, the value and the allowed range, and
//! exit code 2, before anything is simulated or written.

use crate::cli_common;

use cli_common::tuav;

/// Runs `tuav args`, expects exit code 2 and a one-line message containing every `parts`.
fn refused(args: &[&str], parts: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    let out = tuav()
        .args(args)
        .arg("--out")
        .arg(&out_dir)
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert_eq!(
        stderr.trim_end().lines().count(),
        1,
        "not one line: {stderr}"
    );
    for part in parts {
        assert!(stderr.contains(part), "'{part}' missing from: {stderr}");
    }
    assert!(!out_dir.exists(), "{args:?} wrote files before refusing");
}

#[test]
fn unknown_parameter() {
    refused(
        &["simulate", "--set", "cable_lenght=100"],
        &["unknown parameter 'cable_lenght'"],
    );
}

#[test]
fn value_out_of_range_names_the_range() {
    refused(
        &["simulate", "--set", "cable_diameter=2"],
        &["cable_diameter = 2", "out of range", "> 0 and <= 1"],
    );
    refused(
        &["simulate", "--set", "rotor_speed_2=-5"],
        &["rotor_speed_2 = -5", ">= 0"],
    );
    refused(
        &["simulate", "--set", "galerkin_modes=2.5"],
        &["galerkin_modes = 2.5", ">= 1 and <= 64"],
    );
}

#[test]
fn bad_values_and_enumeration_names() {
    refused(
        &["simulate", "--set", "cable_length=long"],
        &["cable_length = long", "not a valid value"],
    );
    refused(
        &["simulate", "--set", "cable_drag_law=fast"],
        &["cable_drag_law = fast", "paper", "exact"],
    );
    refused(&["simulate", "--set", "cable_length"], &["name=value"]);
}

#[test]
fn bad_grids() {
    refused(
        &["sweep", "--param", "cable_length=-100:100:50"],
        &["cable_length = -100", "> 0"],
    );
    refused(
        &["sweep", "--param", "cable_length=100:280"],
        &["start:stop:step"],
    );
    refused(
        &[
            "sweep",
            "--param",
            "cable_length=1,2",
            "--param",
            "cable_length=3",
        ],
        &["swept twice"],
    );
    refused(
        &["amplitude-map", "--over", "gust_period=0:5:0.5"],
        &["gust_period = 0", "> 0"],
    );
}

#[test]
fn bad_metric_times_and_counts() {
    refused(
        &[
            "sweep",
            "--param",
            "cable_length=100",
            "--metric",
            "top_tension_median",
        ],
        &["unknown metric 'top_tension_median'"],
    );
    refused(&["simulate", "--t-end", "-1"], &["--t-end = -1", "> 0"]);
    refused(
        &[
            "amplitude-map",
            "--over",
            "gust_amplitude=1",
            "--points",
            "1",
        ],
        &["--points = 1", ">= 2"],
    );
}

#[test]
fn missing_and_unknown_arguments_are_usage_errors() {
    let out = tuav().args(["sweep"]).assert().code(2);
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(stderr.contains("--param"), "{stderr}");
    tuav()
        .args(["simulate", "--preset", "moon"])
        .assert()
        .code(2);
    tuav().args(["simulate", "--model", "fem"]).assert().code(2);
}

#[test]
fn oversized_requests_are_refused() {
    refused(
        &[
            "sweep",
            "--param",
            "cable_length=1:1000:0.001",
            "--param",
            "cable_diameter=0.001:0.01:0.0001",
        ],
        &["allowed at most 1000000"],
    );
    refused(
        &["simulate", "--t-end", "1e6", "--output-step", "0.001"],
        &["--output-step = 0.001", "5 million"],
    );
    refused(
        &["sweep", "--param", "cable_length=100", "--jobs", "0"],
        &["--jobs = 0", ">= 1 and <= 256"],
    );
}

/// A case the model refuses once it is built (the Galerkin tether cannot hold Table 1's static
/// state): exit code 2, the fix named, and no output folder left behind.
#[test]
fn a_refused_case_leaves_no_output_folder() {
    refused(
        &["simulate", "--set", "tether_model=galerkin", "--t-end", "1"],
        &["allow_unphysical_statics"],
    );
}

/// C189: a sweep or an amplitude map whose every run is refused (rotor speeds that cannot hold the
/// UAV up, at every point of the grid) reports the model's refusal once, with its fix, and leaves no
/// output folder behind, as `simulate` and `turbulence` do.
#[test]
fn c189_refused_sweeps_and_amplitude_maps_leave_no_output_folder() {
    refused(
        &[
            "sweep",
            "--param",
            "rotor_speeds=100,110",
            "--t-end",
            "1",
            "--transient",
            "0",
        ],
        &["unphysical static state", "set rotor_speeds >="],
    );
    refused(
        &[
            "amplitude-map",
            "--over",
            "rotor_speeds=100,110",
            "--t-end",
            "1",
        ],
        &["unphysical static state", "set rotor_speeds >="],
    );
    refused(
        &[
            "turbulence",
            "--set",
            "rotor_speeds=100",
            "--t-end",
            "1",
            "--transient",
            "0",
        ],
        &["unphysical static state"],
    );
}

/// C190: `--intensity -1` is read as a number and refused with the flag's range, not as an unknown
/// argument.
#[test]
fn c190_a_negative_intensity_gets_the_range_message() {
    refused(
        &["turbulence", "--intensity", "-1", "--t-end", "1"],
        &["--intensity = -1 is out of range: allowed > 0 and <= 2"],
    );
}
