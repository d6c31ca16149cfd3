//! `tuav sweep`: a parameter grid run in parallel (rayon, all cores by default). Writes into `--out`:
//! - `sweep.csv`: one row per grid point: the swept values, `status` (`ok` or why the run failed)
//!   and the metrics, computed exactly as `tuav simulate` computes its `metrics.csv`;
//! - `sweep_peaks.csv`: the sampled maxima of the UAV displacements after the transient;
//! - `bifurcation.png`: those maxima against the first swept parameter (the paper's Figures 9, 14
//!   and 19).

use crate::case::{Case, CaseArgs};
use crate::csv::{CsvWriter, Field};
use crate::error::CliError;
use crate::grid::{product, Axis};
use crate::metrics::{parse_list, peaks_after, Metric};
use crate::plot;
use crate::progress;
use crate::record::{self, TimeArgs};
use clap::Args;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Most runs one sweep may have.
const MAX_RUNS: usize = 1_000_000;

/// The signals whose peaks make the bifurcation diagram.
const BIFURCATION_SIGNALS: [&str; 2] = ["uav_tangential_displacement", "uav_normal_displacement"];

/// Arguments of `tuav sweep`.
#[derive(Debug, Clone, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// A swept parameter: `name=start:stop:step` (stop included) or `name=v1,v2,...`; repeat for a
    /// grid (the product, first parameter slowest).
    #[arg(long = "param", value_name = "NAME=GRID", required = true)]
    pub params: Vec<String>,
    /// Metric columns (repeatable; `all` for every one). Default: static state, extremes and
    /// dominant frequencies of the top tension and the UAV motion.
    #[arg(long = "metric", value_name = "NAME")]
    pub metrics: Vec<String>,
    #[command(flatten)]
    pub time: TimeArgs,
    /// Start of the sampled peaks for the bifurcation diagram (s); default a third of --t-end.
    #[arg(long)]
    pub transient: Option<f64>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Output directory (created if missing).
    #[arg(long, default_value = "tuav-sweep")]
    pub out: PathBuf,
    /// Skip the PNG plot.
    #[arg(long)]
    pub no_plots: bool,
}

/// The result of one grid point.
struct RunResult {
    status: String,
    refused: Option<CliError>,
    metrics: Vec<f64>,
    peaks: Vec<Vec<(f64, f64)>>,
}

fn run_point(
    base: &Case,
    axes: &[Axis],
    point: &[f64],
    time: &TimeArgs,
    metrics: &[Metric],
    transient: f64,
) -> RunResult {
    let failed = |status: String, refused: Option<CliError>| RunResult {
        status,
        refused,
        metrics: vec![f64::NAN; metrics.len()],
        peaks: vec![Vec::new(); BIFURCATION_SIGNALS.len()],
    };
    let mut case = base.clone();
    for (axis, &v) in axes.iter().zip(point) {
        if let Err(e) = case.set(&axis.name, v) {
            return failed(e.to_string(), Some(e));
        }
    }
    match record::run(&case, time, |_| {}) {
        Ok(record) => RunResult {
            status: "ok".to_string(),
            refused: None,
            metrics: metrics.iter().map(|m| m.evaluate(&record)).collect(),
            peaks: BIFURCATION_SIGNALS
                .iter()
                .map(|name| {
                    record
                        .column(name)
                        .map(|x| peaks_after(&record.times, x, transient))
                        .unwrap_or_default()
                })
                .collect(),
        },
        Err(failure) => {
            let at_start = failure.at_start;
            let e = CliError::from(failure.error);
            let refused = at_start.then(|| CliError::Refused(e.to_string()));
            failed(e.to_string(), refused)
        }
    }
}

/// Runs `tuav sweep`.
pub fn run(args: &SweepArgs) -> Result<(), CliError> {
    let base = Case::from_args(&args.case)?;
    args.time.validate()?;
    let axes = args
        .params
        .iter()
        .map(|p| Axis::parse(p, &base))
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(dup) = axes
        .iter()
        .enumerate()
        .find(|(i, a)| axes[..*i].iter().any(|b| b.name == a.name))
    {
        return Err(CliError::Usage(format!(
            "parameter {} is swept twice",
            dup.1.name
        )));
    }
    let metrics = parse_list(&args.metrics)?;
    let transient = args.transient.unwrap_or(args.time.t_end / 3.0);
    if !transient.is_finite() {
        return Err(CliError::Usage(format!(
            "--transient = {transient} is out of range: allowed a finite time"
        )));
    }
    crate::progress::check_jobs(args.jobs)?;
    let count = axes.iter().map(|a| a.values.len() as f64).product::<f64>();
    if count > MAX_RUNS as f64 {
        return Err(CliError::Usage(format!(
            "the grid has {count} points: allowed at most {MAX_RUNS}"
        )));
    }
    let points = product(&axes);

    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()
        .map_err(|e| CliError::Failed(format!("cannot start worker threads: {e}")))?;
    let bar = progress::bar(points.len(), "sweep");
    let started = Instant::now();
    let results: Vec<RunResult> = pool.install(|| {
        points
            .par_iter()
            .map(|point| {
                let r = run_point(&base, &axes, point, &args.time, &metrics, transient);
                bar.inc(1);
                r
            })
            .collect()
    });
    bar.finish_and_clear();
    let elapsed = started.elapsed().as_secs_f64();

    // Every run refused (e.g. unphysical statics for the whole grid): the case as given is wrong.
    if results.iter().all(|r| r.refused.is_some()) {
        if let Some(e) = results.into_iter().find_map(|r| r.refused) {
            return Err(e);
        }
        return Err(CliError::Usage("empty grid".into()));
    }
    // The folder is made only once some run has succeeded: a refused case leaves nothing behind
    // (docs/model.md check C189).
    std::fs::create_dir_all(&args.out).map_err(|e| CliError::io(&args.out, e))?;
    write_rows(
        &args.out.join("sweep.csv"),
        &axes,
        &points,
        &metrics,
        &results,
    )?;
    write_peaks(&args.out.join("sweep_peaks.csv"), &axes, &points, &results)?;
    if !args.no_plots {
        write_bifurcation(
            &args.out.join("bifurcation.png"),
            &axes,
            &points,
            &results,
            transient,
        )?;
    }
    let failed = results.iter().filter(|r| r.status != "ok").count();
    println!(
        "{} runs of {} s in {:.2} s wall time on {} threads ({} failed); wrote {}",
        points.len(),
        args.time.t_end,
        elapsed,
        pool.current_num_threads(),
        failed,
        args.out.display()
    );
    Ok(())
}

fn write_rows(
    path: &Path,
    axes: &[Axis],
    points: &[Vec<f64>],
    metrics: &[Metric],
    results: &[RunResult],
) -> Result<(), CliError> {
    let mut header: Vec<String> = axes.iter().map(|a| a.name.clone()).collect();
    header.push("status".into());
    header.extend(metrics.iter().map(Metric::name));
    let mut w = CsvWriter::create(path, &header)?;
    for (point, result) in points.iter().zip(results) {
        let mut row: Vec<Field> = point.iter().map(|&v| Field::Number(v)).collect();
        row.push(Field::Text(result.status.clone()));
        row.extend(result.metrics.iter().map(|&v| Field::Number(v)));
        w.row(&row)?;
    }
    w.finish()
}

fn write_peaks(
    path: &Path,
    axes: &[Axis],
    points: &[Vec<f64>],
    results: &[RunResult],
) -> Result<(), CliError> {
    let mut header: Vec<String> = axes.iter().map(|a| a.name.clone()).collect();
    header.extend(["signal", "time", "value"].map(String::from));
    let mut w = CsvWriter::create(path, &header)?;
    for (point, result) in points.iter().zip(results) {
        for (signal, peaks) in BIFURCATION_SIGNALS.iter().zip(&result.peaks) {
            for &(t, v) in peaks {
                let mut row: Vec<Field> = point.iter().map(|&v| Field::Number(v)).collect();
                row.push(Field::Text(signal.to_string()));
                row.push(Field::Number(t));
                row.push(Field::Number(v));
                w.row(&row)?;
            }
        }
    }
    w.finish()
}

fn write_bifurcation(
    path: &Path,
    axes: &[Axis],
    points: &[Vec<f64>],
    results: &[RunResult],
    transient: f64,
) -> Result<(), CliError> {
    let parameter = plot::axis_label(&axes[0].name, crate::case::unit_of(&axes[0].name));
    let panels: Vec<plot::ScatterPanel> = BIFURCATION_SIGNALS
        .iter()
        .enumerate()
        .map(|(k, signal)| {
            let samples = points
                .iter()
                .zip(results)
                .flat_map(|(point, r)| r.peaks[k].iter().map(move |&(_, v)| (point[0], v)))
                .collect();
            plot::ScatterPanel {
                title: format!("maxima of {signal} after t = {transient} s"),
                label: format!("{signal} (m)"),
                points: samples,
            }
        })
        .collect();
    plot::bifurcation(path, &parameter, &panels)
}
