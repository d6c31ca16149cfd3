//! `tuav`: studies of the tethered-UAV model from the command line.
//!
//! - `tuav simulate`: one scenario, a CSV time series, PNG plots and a printed summary;
//! - `tuav sweep`: a parameter grid run in parallel, one CSV row per run and a bifurcation diagram;
//! - `tuav amplitude-map`: the largest cable amplitude along s over a gust parameter (Figures 4–5);
//! - `tuav turbulence`: Monte Carlo over turbulence seeds: response statistics and spectra.
//!
//! Every parameter of the FMU's variable table is settable by its FMU name with `--set name=value`.
//! Bad arguments print one line naming the parameter, the value and the allowed range, and exit
//! with code 2.

#![allow(clippy::disallowed_methods)] // the command line's studies run on this machine only, never inside an FMU (clippy.toml)

mod amplitude_map;
mod case;
mod csv;
mod error;
mod grid;
mod metrics;
mod plot;
mod plot_map;
mod progress;
mod record;
mod simulate;
mod spectrum;
mod summary;
mod sweep;
mod turbulence;
mod work_precision;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Studies of the tethered quadrotor in transient wind: scenarios, sweeps and amplitude maps.
#[derive(Debug, Parser)]
#[command(name = "tuav", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Simulate one scenario: CSV time series, PNG plots and a summary.
    Simulate(simulate::SimulateArgs),
    /// Run a parameter grid in parallel: one CSV row per run and a bifurcation PNG.
    Sweep(sweep::SweepArgs),
    /// Largest tangential and normal cable amplitude along s over one parameter (contour PNG).
    AmplitudeMap(amplitude_map::AmplitudeMapArgs),
    /// Monte Carlo over turbulence seeds in parallel: tension and displacement statistics,
    /// exceedance probabilities and spectra beside the wind's (CSV and PNG).
    Turbulence(turbulence::TurbulenceArgs),
    /// List every settable name with its unit, range and default.
    Parameters,
    /// Error against CPU time of every integrator on two cases: a Markdown table and a PNG.
    WorkPrecision(work_precision::WorkPrecisionArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Simulate(args) => simulate::run(&args),
        Command::Sweep(args) => sweep::run(&args),
        Command::AmplitudeMap(args) => amplitude_map::run(&args),
        Command::Turbulence(args) => turbulence::run(&args),
        Command::WorkPrecision(args) => work_precision::run(&args),
        Command::Parameters => {
            case::print_parameter_table();
            Ok(())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tuav: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
