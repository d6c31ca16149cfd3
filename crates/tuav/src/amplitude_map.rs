//! `tuav amplitude-map`: the largest tangential and normal cable amplitude along s over one
//! parameter (the paper's Figures 4–5: gust amplitude or gust period). The amplitude at s is
//! max over the samples of |u_i(s, t)| (docs/model.md §10.14). Writes into `--out`:
//! - `amplitude_map.csv`: one row per (value, s);
//! - `amplitude_max.csv`: per value, the largest amplitude of each direction and its position s/l;
//! - `amplitude_map.png`: both maps with iso-lines and the position of the maximum.

use crate::case::{Case, CaseArgs};
use crate::csv::{CsvWriter, Field};
use crate::error::CliError;
use crate::grid::Axis;
use crate::plot::{self, MapPanel};
use crate::progress;
use crate::record::{self, TimeArgs};
use clap::Args;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use tether_model::TetherSystem;

/// Arguments of `tuav amplitude-map`.
#[derive(Debug, Clone, Args)]
pub struct AmplitudeMapArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The parameter on the horizontal axis: `name=start:stop:step` or `name=v1,v2,...`, e.g.
    /// `gust_amplitude=0:20:0.5` (Figure 4, with gust_period=1) or `gust_period=0.1:5:0.1`
    /// (Figure 5, with gust_amplitude=3).
    #[arg(long, value_name = "NAME=GRID")]
    pub over: String,
    /// Number of cable positions s, evenly spaced from the anchor (s = 0) to the UAV (s = l).
    #[arg(long, default_value_t = 41)]
    pub points: usize,
    #[command(flatten)]
    pub time: TimeArgs,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Output directory (created if missing).
    #[arg(long, default_value = "tuav-amplitude-map")]
    pub out: PathBuf,
    /// Skip the PNG plot.
    #[arg(long)]
    pub no_plots: bool,
}

/// The amplitudes of one run along s.
struct Column {
    status: String,
    refused: Option<CliError>,
    length: f64,
    tangential: Vec<f64>,
    normal: Vec<f64>,
}

fn run_value(base: &Case, axis: &Axis, value: f64, points: usize, time: &TimeArgs) -> Column {
    let mut case = base.clone();
    let failed = |status: String, refused: Option<CliError>, length: f64| Column {
        status,
        refused,
        length,
        tangential: vec![f64::NAN; points],
        normal: vec![f64::NAN; points],
    };
    if let Err(e) = case.set(&axis.name, value) {
        return failed(e.to_string(), Some(e), base.params.cable_length);
    }
    let length = case.params.cable_length;
    let positions: Vec<f64> = (0..points)
        .map(|j| length * j as f64 / (points - 1) as f64)
        .collect();
    let mut tangential = vec![0.0_f64; points];
    let mut normal = vec![0.0_f64; points];
    let result = record::run(&case, time, |sim| {
        let system = sim.system();
        for (j, &s) in positions.iter().enumerate() {
            let [u1, u2] = system.cable_displacement(sim.state(), s);
            tangential[j] = tangential[j].max(u1.abs());
            normal[j] = normal[j].max(u2.abs());
        }
    });
    match result {
        Ok(_) => Column {
            status: "ok".into(),
            refused: None,
            length,
            tangential,
            normal,
        },
        Err(failure) => {
            let at_start = failure.at_start;
            let e = CliError::from(failure.error);
            let refused = at_start.then(|| CliError::Refused(e.to_string()));
            failed(e.to_string(), refused, length)
        }
    }
}

/// Index and value of the largest finite entry.
fn argmax(x: &[f64]) -> Option<(usize, f64)> {
    x.iter()
        .copied()
        .enumerate()
        .filter(|(_, v)| v.is_finite())
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// Runs `tuav amplitude-map`.
pub fn run(args: &AmplitudeMapArgs) -> Result<(), CliError> {
    let base = Case::from_args(&args.case)?;
    args.time.validate()?;
    let axis = Axis::parse(&args.over, &base)?;
    if !(2..=10_000).contains(&args.points) {
        return Err(CliError::Usage(format!(
            "--points = {} is out of range: allowed >= 2 and <= 10000",
            args.points
        )));
    }
    crate::progress::check_jobs(args.jobs)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()
        .map_err(|e| CliError::Failed(format!("cannot start worker threads: {e}")))?;
    let bar = progress::bar(axis.values.len(), "amplitude map");
    let columns: Vec<Column> = pool.install(|| {
        axis.values
            .par_iter()
            .map(|&v| {
                let c = run_value(&base, &axis, v, args.points, &args.time);
                bar.inc(1);
                c
            })
            .collect()
    });
    bar.finish_and_clear();
    if columns.iter().all(|c| c.refused.is_some()) {
        if let Some(e) = columns.into_iter().find_map(|c| c.refused) {
            return Err(e);
        }
        return Err(CliError::Usage("empty grid".into()));
    }
    // The folder is made only once some run has succeeded: a refused case leaves nothing behind
    // (docs/model.md check C189).
    std::fs::create_dir_all(&args.out).map_err(|e| CliError::io(&args.out, e))?;
    write_map(&args.out.join("amplitude_map.csv"), &axis, &columns)?;
    write_maxima(&args.out.join("amplitude_max.csv"), &axis, &columns)?;
    if !args.no_plots {
        write_plot(
            &args.out.join("amplitude_map.png"),
            &axis,
            &columns,
            args.points,
        )?;
    }
    print_summary(&axis, &columns);
    println!("wrote {}", args.out.display());
    Ok(())
}

fn position(c: &Column, j: usize) -> f64 {
    c.length * j as f64 / (c.tangential.len() - 1) as f64
}

fn write_map(path: &Path, axis: &Axis, columns: &[Column]) -> Result<(), CliError> {
    let header = [
        axis.name.as_str(),
        "s",
        "s_over_l",
        "tangential_amplitude",
        "normal_amplitude",
        "status",
    ]
    .map(String::from);
    let mut w = CsvWriter::create(path, &header)?;
    for (&v, c) in axis.values.iter().zip(columns) {
        let n = c.tangential.len();
        for j in 0..n {
            w.row(&[
                Field::Number(v),
                Field::Number(position(c, j)),
                Field::Number(j as f64 / (n - 1) as f64),
                Field::Number(c.tangential[j]),
                Field::Number(c.normal[j]),
                Field::Text(c.status.clone()),
            ])?;
        }
    }
    w.finish()
}

fn write_maxima(path: &Path, axis: &Axis, columns: &[Column]) -> Result<(), CliError> {
    let header = [
        axis.name.as_str(),
        "tangential_max",
        "tangential_max_s_over_l",
        "normal_max",
        "normal_max_s_over_l",
        "status",
    ]
    .map(String::from);
    let mut w = CsvWriter::create(path, &header)?;
    for (&v, c) in axis.values.iter().zip(columns) {
        let n = (c.tangential.len() - 1) as f64;
        let (jt, at) = argmax(&c.tangential).unwrap_or((0, f64::NAN));
        let (jn, an) = argmax(&c.normal).unwrap_or((0, f64::NAN));
        let pos = |j: usize, a: f64| {
            if a.is_finite() {
                j as f64 / n
            } else {
                f64::NAN
            }
        };
        w.row(&[
            Field::Number(v),
            Field::Number(at),
            Field::Number(pos(jt, at)),
            Field::Number(an),
            Field::Number(pos(jn, an)),
            Field::Text(c.status.clone()),
        ])?;
    }
    w.finish()
}

fn write_plot(path: &Path, axis: &Axis, columns: &[Column], points: usize) -> Result<(), CliError> {
    // s in metres when the cable length is the same for every value, s/l otherwise.
    let same_length = columns.windows(2).all(|w| w[0].length == w[1].length);
    let length = columns.first().map(|c| c.length).unwrap_or(1.0);
    let ss: Vec<f64> = (0..points)
        .map(|j| {
            let u = j as f64 / (points - 1) as f64;
            if same_length {
                u * length
            } else {
                u
            }
        })
        .collect();
    let tangential: Vec<Vec<f64>> = columns.iter().map(|c| c.tangential.clone()).collect();
    let normal: Vec<Vec<f64>> = columns.iter().map(|c| c.normal.clone()).collect();
    let panels = [
        MapPanel {
            title: "tangential amplitude max_t |u1(s, t)| (m)".into(),
            values: &tangential,
        },
        MapPanel {
            title: "normal amplitude max_t |u2(s, t)| (m)".into(),
            values: &normal,
        },
    ];
    let s_label = if same_length { "s (m)" } else { "s/l" };
    let x_label = plot::axis_label(&axis.name, crate::case::unit_of(&axis.name));
    plot::amplitude_map(path, (&x_label, s_label), &axis.values, &ss, &panels)
}

fn print_summary(axis: &Axis, columns: &[Column]) {
    for (direction, pick) in [
        (
            "tangential",
            (|c: &Column| &c.tangential) as fn(&Column) -> &Vec<f64>,
        ),
        ("normal", |c: &Column| &c.normal),
    ] {
        let best = axis
            .values
            .iter()
            .zip(columns)
            .filter_map(|(&v, c)| argmax(pick(c)).map(|(j, a)| (v, c, j, a)))
            .max_by(|a, b| a.3.total_cmp(&b.3));
        let positions: Vec<f64> = columns
            .iter()
            .filter_map(|c| {
                argmax(pick(c)).map(|(j, _)| j as f64 / (c.tangential.len() - 1) as f64)
            })
            .collect();
        let mean = positions.iter().sum::<f64>() / positions.len().max(1) as f64;
        match best {
            Some((v, c, j, a)) => println!(
                "{direction}: largest amplitude {a:.4} m at s = {:.2} m (s/l = {:.3}) for {} = {v}; \
                 position of the maximum averaged over the grid s/l = {mean:.3}",
                position(c, j),
                j as f64 / (c.tangential.len() - 1) as f64,
                axis.name
            ),
            None => println!("{direction}: no successful run"),
        }
    }
    let failed = columns.iter().filter(|c| c.status != "ok").count();
    if failed > 0 {
        println!(
            "{failed} of {} runs failed (see status in the CSV)",
            columns.len()
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn argmax_skips_nan() {
        assert_eq!(argmax(&[1.0, f64::NAN, 3.0, 2.0]), Some((2, 3.0)));
        assert_eq!(argmax(&[f64::NAN]), None);
    }
}
