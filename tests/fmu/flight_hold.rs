//! C125: the rigid-body TetheredUAV held at its static position by FlightController through the
//! paper's gust, under the Rust master (`cosim::flight_hold`, which `examples/flight_hold` drives):
//! the targets of issue 27 for the default tuning, against the open-loop fixed-attitude UAV.
//!
//! Scenario: h = 0.01 s, 60 s, gust_start 5 s (6 s long); the UAV with
//! `cosim::flight_hold::rigid_body_settings` (the tether 0.1 m below the centre of mass,
//! blade-element rotors, 30 ms motors); the controller's defaults, no feed-forward: its
//! integrators take up the tether's pull. C130: the same gust from 90° to the mean wind.
//!
//! The binaries as in `closed_loop.rs`: the UAV is the root crate's cdylib, the controller the
//! cdylib of `flight-controller`, a dev-dependency of the root crate (never named here, so its
//! rlib's exports are not linked into this executable); the model descriptions are the committed
//! ones.

use crate::common;

use cosim::closed_loop::{self, Hold, Scenario};
use cosim::flight_hold::{self, FlightRun, FlightScenario};
use cosim::{ModelDescription, Participant};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

const SCENARIO: FlightScenario = FlightScenario {
    start: 0.0,
    stop: 60.0,
    step: 0.01,
    gust_start: 5.0,
    feedforward: false,
};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn participant(library: &Path, model_description: &Path) -> Participant {
    let xml = std::fs::read_to_string(model_description).expect("the model description");
    Participant {
        fmu: fmi_host::Fmu::load(library)
            .expect("the library loads")
            .into(),
        description: ModelDescription::parse(&xml).expect("the model description parses"),
        resource_location: "file:///tmp/resources".to_string(),
    }
}

fn uav() -> Participant {
    participant(
        &common::library_path(),
        &root().join("modelDescription/modelDescription.xml"),
    )
}

fn controller() -> Participant {
    participant(
        &fmi_host::cdylib_beside_executable("flight_controller"),
        &root().join("crates/flight-controller/modelDescription/modelDescription.xml"),
    )
}

/// The run, computed once.
fn run() -> &'static FlightRun {
    static RUN: OnceLock<FlightRun> = OnceLock::new();
    RUN.get_or_init(|| {
        let uav = uav();
        flight_hold::run(
            &uav,
            &flight_hold::rigid_body_settings(&uav.description),
            &controller(),
            &[],
            &SCENARIO,
        )
        .expect("the flight-hold scenario runs")
    })
}

fn report(r: &FlightRun) -> String {
    let (h, th) = r.max_horizontal();
    let (v, tv) = r.max_vertical();
    let (longest, total) = r.rotor_saturation();
    let (lo, hi) = r.rotor_speed_range();
    format!(
        "setpoint {:?}, pull {:?}: horizontal {h} m at {th} s, vertical {v} m at {tv} s, \
         settled (0.1 m, 0.05 m) from {:?} s, rotor at a limit: longest {longest} s, total {total} s, \
         speeds {lo}..{hi} rad/s",
        r.setpoint,
        r.static_pull,
        r.settled_within(0.1, 0.05)
    )
}

#[test]
fn c125_the_rigid_body_uav_holds_its_position_through_the_gust() {
    let r = run();
    let why = report(r);
    eprintln!("{why}");
    assert_eq!(r.rows.len(), 6001);
    assert!(r.setpoint[1] > 1.0, "a UAV in the air: {why}");
    assert!(r.max_horizontal().0 <= 2.0, "{why}");
    assert!(r.max_vertical().0 <= 1.0, "{why}");
    assert!(r.rotor_saturation().0 <= 0.5, "{why}");
    let settled = r.settled_within(0.1, 0.05).expect(&why);
    assert!(settled < 50.0, "{why}");
}

/// The open-loop fixed-attitude UAV (the point mass at 482 rad/s) on the same gust moves tens of
/// metres (27 m of height): the flight controller's vertical deviation is a small fraction of it.
#[test]
fn c125_against_the_open_loop_fixed_attitude_uav() {
    let open = closed_loop::run(
        &uav(),
        None,
        &Scenario {
            start: 0.0,
            stop: 60.0,
            step: 0.01,
            gust_start: 5.0,
            hold: Hold::Height,
        },
    )
    .expect("the open loop runs");
    let (open_max, _) = open.max_abs_error();
    let (closed_max, _) = run().max_vertical();
    assert!(open_max > 20.0, "{open_max}");
    assert!(closed_max < 0.05 * open_max, "{closed_max} vs {open_max}");
}

/// 600 s of 15 % von Kármán turbulence on top of the gust: no divergence. After the gust has
/// passed (from 30 s) the UAV stays within 0.5 m horizontally and vertically.
#[test]
fn c125_600_s_of_turbulence_do_not_make_it_diverge() {
    let uav = uav();
    let mut settings = flight_hold::rigid_body_settings(&uav.description);
    settings.push(cosim::Setting {
        name: "turbulence_intensity".to_string(),
        value: 0.15,
    });
    let r = flight_hold::run(
        &uav,
        &settings,
        &controller(),
        &[],
        &FlightScenario {
            stop: 600.0,
            ..SCENARIO
        },
    )
    .expect("the turbulent run");
    let (h, v) = r.max_between(30.0, 600.0);
    eprintln!("turbulence: after 30 s {h} m, {v} m; {}", report(&r));
    assert!(
        h < 0.5 && v < 0.5,
        "{h} m, {v} m after 30 s; {}",
        report(&r)
    );
    assert!(r.rotor_saturation().0 <= 0.5, "{}", report(&r));
}

/// C130: the same with the paper's gust from 90° to the mean wind (`gust_direction`,
/// docs/model.md §15.5): a crosswind gust, which pushes the open-loop rigid body 16.6 m out of the
/// plane (C126); held within the same targets, the deviation now mostly across the mean wind.
#[test]
fn c130_the_rigid_body_uav_holds_its_position_through_a_crosswind_gust() {
    let uav = uav();
    let mut settings = flight_hold::rigid_body_settings(&uav.description);
    settings.push(cosim::Setting {
        name: "gust_direction".to_string(),
        value: 90f64.to_radians(),
    });
    let r = flight_hold::run(&uav, &settings, &controller(), &[], &SCENARIO)
        .expect("the crosswind run");
    let why = report(&r);
    eprintln!("crosswind: {why}");
    let across = r
        .rows
        .iter()
        .map(|row| (row.position[2] - r.setpoint[2]).abs())
        .fold(0.0, f64::max);
    assert!(
        across > 0.5 * r.max_horizontal().0,
        "{across} m across; {why}"
    );
    assert!(r.max_horizontal().0 <= 2.0, "{why}");
    assert!(r.max_vertical().0 <= 1.0, "{why}");
    assert!(r.rotor_saturation().0 <= 0.5, "{why}");
    let settled = r.settled_within(0.1, 0.05).expect(&why);
    assert!(settled < 50.0, "{why}");
}
