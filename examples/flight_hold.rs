//! `flight_hold`: the rigid-body tethered UAV held at its static position by the flight
//! controller, through the paper's gust (issue 27; docs/flight-control.md §4.3).
//!
//! ```text
//! scripts/build-fmu.sh
//! cargo run --release --example flight_hold -- \
//!     --uav target/fmu/TetheredUAV.fmu --controller target/fmu/FlightController.fmu \
//!     [--step 0.01] [--stop 60] [--gust-start 5] [--feedforward] \
//!     [--uav-set name=value ...] [--set name=value ...] --out out/flight_hold.csv
//! ```
//!
//! The UAV gets `cosim::flight_hold::rigid_body_settings` (`uav_dynamics` = 2, the tether 0.1 m
//! below the centre of mass, blade-element rotors, 30 ms motors), then the `--uav-set` values
//! (`--uav-set gust_direction=1.5707963267948966` for the crosswind gust); the controller its
//! defaults, then the `--set` values. The coupling is documented in
//! `cosim::flight_hold`. The CSV has one row per communication point: `time,uav_x,uav_y,uav_z,
//! rotor_speed_1..4,saturated,top_tension`.

use clap::Parser;
use cosim::flight_hold::{self, FlightRun, FlightScenario};
use cosim::{Participant, Setting};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(about = "Co-simulates the rigid-body TetheredUAV.fmu with FlightController.fmu")]
struct Args {
    /// The TetheredUAV FMU.
    #[arg(long)]
    uav: PathBuf,
    /// The FlightController FMU.
    #[arg(long)]
    controller: PathBuf,
    /// Communication step (s).
    #[arg(long, default_value_t = 0.01)]
    step: f64,
    /// Stop time (s).
    #[arg(long, default_value_t = 60.0)]
    stop: f64,
    /// The UAV's gust_start (s).
    #[arg(long, default_value_t = 5.0)]
    gust_start: f64,
    /// Give the controller the static cable force as its feed-forward.
    #[arg(long)]
    feedforward: bool,
    /// Sets a UAV variable after the scenario's own (repeatable).
    #[arg(long = "uav-set", value_name = "NAME=VALUE")]
    uav_set: Vec<Setting>,
    /// Sets a parameter of the controller, e.g. `--set integrator_start=2` (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<Setting>,
    /// The CSV file to write.
    #[arg(long)]
    out: PathBuf,
}

fn format_time(t: Option<f64>) -> String {
    t.map_or("never".to_string(), |t| format!("{t} s"))
}

/// The summary printed after a run.
fn summary(run: &FlightRun) -> String {
    let (h, th) = run.max_horizontal();
    let (v, tv) = run.max_vertical();
    let (longest, total) = run.rotor_saturation();
    format!(
        "static position (the setpoint): {:?} m\nstatic cable force on the UAV: {:?} N\n\
         max horizontal deviation: {h} m at {th} s\nmax vertical deviation: {v} m at {tv} s\n\
         within 0.1 m (horizontal) and 0.05 m (vertical) from: {}\n\
         rotor at a limit: longest {longest} s, in all {total} s; mixer saturated {} s",
        run.setpoint,
        run.static_pull,
        format_time(run.settled_within(0.1, 0.05)),
        run.saturated_time(),
    )
}

fn main_result(args: Args) -> Result<String, String> {
    let scenario = FlightScenario {
        start: 0.0,
        stop: args.stop,
        step: args.step,
        gust_start: args.gust_start,
        feedforward: args.feedforward,
    };
    let (uav, _uav_dir) = Participant::unpack(&args.uav)?;
    let (controller, _controller_dir) = Participant::unpack(&args.controller)?;
    let mut uav_settings = flight_hold::rigid_body_settings(&uav.description);
    uav_settings.extend(args.uav_set);
    let run = flight_hold::run(&uav, &uav_settings, &controller, &args.set, &scenario)?;
    if let Some(parent) = args.out.parent() {
        std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
    }
    std::fs::write(&args.out, run.csv()).map_err(|e| format!("{}: {e}", args.out.display()))?;
    Ok(format!(
        "{}\nwrote {} rows to {}",
        summary(&run),
        run.rows.len(),
        args.out.display()
    ))
}

fn main() -> ExitCode {
    match main_result(Args::parse()) {
        Ok(report) => {
            println!("{report}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("flight_hold: {e}");
            ExitCode::FAILURE
        }
    }
}
