//! `tuav simulate --set NAME=VALUE` takes every FMU input and every parameter: the whole input
//! table and the whole parameter table are walked, each entry set to a valid value other than its
//! default, and the run is accepted and simulates; a few of them are shown to change the result.

use crate::cli_common;

use cli_common::{tuav, Csv};
use tether_model::{ParamKind, Parameters, INPUTS, PARAMETERS};

/// Runs 0.2 s of the suspended preset (every tether model accepts it) with `set`, returning the
/// time series; panics with the output unless the run succeeds.
fn simulate(set: &[String]) -> Csv {
    let dir = tempfile::tempdir().unwrap();
    let mut cmd = tuav();
    cmd.args(["simulate", "--preset", "suspended", "--t-end", "0.2"])
        .args(["--output-step", "0.05", "--no-plots", "--out"])
        .arg(dir.path());
    for s in set {
        cmd.args(["--set", s]);
    }
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "--set {set:?} was not accepted or did not run (exit {:?}):\n{}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    Csv::read(&dir.path().join("timeseries.csv"))
}

/// The parameters whose values other than the default only the rigid-body UAV accepts (a turned
/// gust leaves the plane, docs/model.md §15.5): the point mass refuses them naming `uav_dynamics`.
const NEED_THE_RIGID_BODY: [&str; 1] = ["gust_direction"];

/// The usage error of `tuav simulate` with `set` (exit 2), as its message.
fn refused(set: &[String]) -> String {
    let mut cmd = tuav();
    cmd.args([
        "simulate",
        "--preset",
        "suspended",
        "--t-end",
        "0.2",
        "--no-plots",
    ]);
    for s in set {
        cmd.args(["--set", s]);
    }
    let out = cmd.output().unwrap();
    assert_eq!(out.status.code(), Some(2), "--set {set:?} was not refused");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// A value near `default` that differs from it and lies in `min ..= max` (`integral` for the
/// integers, Booleans and enumerations).
fn other_value(default: f64, min: f64, max: f64, integral: bool) -> f64 {
    let candidates = if integral {
        [default + 1.0, default - 1.0, min, max]
    } else if default == 0.0 {
        [0.1, -0.1, max, min]
    } else {
        [1.05 * default, 0.95 * default, max, min]
    };
    candidates
        .into_iter()
        .find(|&v| v != default && (min..=max).contains(&v))
        .unwrap_or_else(|| panic!("no other value near {default} in {min} ..= {max}"))
}

/// Every input and every parameter, each with a valid value other than its default.
fn every_setting() -> Vec<(&'static str, f64)> {
    let defaults = Parameters::default();
    let inputs = INPUTS.iter().map(|input| {
        (
            input.name,
            other_value(input.default, input.min, input.max, false),
        )
    });
    let parameters = PARAMETERS.iter().map(|spec| {
        let default = (spec.get)(&defaults);
        let integral = !matches!(spec.kind, ParamKind::Real { .. });
        let value = match spec.kind {
            ParamKind::Boolean => 1.0 - default,
            _ => other_value(default, spec.min, spec.max, integral),
        };
        assert!(spec.check(value).is_ok(), "{}: {value}", spec.name);
        (spec.name, value)
    });
    inputs.chain(parameters).collect()
}

#[test]
fn every_input_and_every_parameter_is_settable() {
    let settings = every_setting();
    assert_eq!(settings.len(), INPUTS.len() + PARAMETERS.len());
    let baseline = simulate(&[]);
    let mut changed = Vec::new();
    for (name, value) in settings {
        if NEED_THE_RIGID_BODY.contains(&name) || name == "motor_max_acceleration" {
            // the point mass refuses a turned gust naming the rigid body, which then runs it; an
            // acceleration limit alone is refused naming the lag it needs (docs/model.md §16.5)
            let err = refused(&[format!("{name}={value}")]);
            assert!(err.contains(name), "{err}");
        }
        let mut set = vec![format!("{name}={value}")];
        if name == "wind_direction" || NEED_THE_RIGID_BODY.contains(&name) {
            // the planar default refuses a wind direction (docs/model.md §17.1): the rigid body
            set.push("uav_dynamics=2".into());
        }
        if name == "motor_max_acceleration" {
            // an acceleration limit belongs to a motor that lags
            set.push("motor_time_constant=0.03".into());
        }
        let ts = simulate(&set);
        if ts.column("uav_y") != baseline.column("uav_y")
            || ts.column("uav_vertical_wind") != baseline.column("uav_vertical_wind")
        {
            changed.push(name);
        }
    }
    // the result depends on the values set: on an input, on a cable and on a UAV parameter
    for name in [
        "rotor_speed_2",
        "vertical_wind_speed",
        "cable_length",
        "uav_mass",
    ] {
        assert!(
            changed.contains(&name),
            "{name} did not change the run: {changed:?}"
        );
    }
}

/// A wind direction on the planar default is refused naming the fix `uav_dynamics` = 2, which
/// then runs and turns the UAV's position out of the x-y plane.
#[test]
fn a_wind_direction_needs_the_rigid_body() {
    let out = tuav()
        .args(["simulate", "--preset", "suspended", "--t-end", "0.1"])
        .args(["--no-plots", "--set", "wind_direction=0.5"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let text = String::from_utf8_lossy(&out.stderr);
    assert!(
        text.contains("wind_direction = 0.5") && text.contains("uav_dynamics = 2"),
        "{text}"
    );
    let ts = simulate(&["wind_direction=0.5".into(), "uav_dynamics=2".into()]);
    let (x, z) = (ts.column("uav_x"), ts.column("uav_z"));
    let ratio = z[0] / x[0];
    assert!((ratio - 0.5f64.tan()).abs() < 1e-9, "{ratio}");
}

/// The input README promises settable like every other: `vertical_wind_speed` (it was refused as
/// unknown) reaches the run, as the vertical wind at the UAV.
#[test]
fn vertical_wind_speed_is_settable() {
    let ts = simulate(&["vertical_wind_speed=2".to_string()]);
    let wind = ts.column("uav_vertical_wind");
    assert!(wind.iter().all(|&w| w == 2.0), "{wind:?}");
    let still = simulate(&[]).column("uav_vertical_wind");
    assert!(still.iter().all(|&w| w == 0.0), "{still:?}");
}

/// Out of the input's range is a usage error naming the input and its range.
#[test]
fn an_input_out_of_range_is_refused_naming_its_range() {
    let out = tuav()
        .args([
            "simulate",
            "--set",
            "vertical_wind_speed=101",
            "--t-end",
            "0.1",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("vertical_wind_speed = 101") && err.contains(">= -100 and <= 100"),
        "{err}"
    );
}
