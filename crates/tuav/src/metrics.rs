//! Scalar metrics of one run, by name: `<output>_<stat>` (stat = min, max, mean, range, freq) over the
//! whole record, and the static state `static_<field>`. These are the columns of a sweep row and of
//! `simulate`'s `metrics.csv`.

use crate::error::CliError;
use crate::record::{output_index, Record, OUTPUTS};
use crate::spectrum::dominant_frequency;
use tether_model::StaticSummary;

/// The statistics of an output column.
const STATS: [&str; 5] = ["min", "max", "mean", "range", "freq"];

/// The static-state fields, named as the FMU's calculated parameters.
/// A static-state field: its name and how to read it.
type StaticField = (&'static str, fn(&StaticSummary) -> f64);

const STATIC_FIELDS: [StaticField; 10] = [
    ("static_top_tension", |s| s.top_tension),
    ("static_top_angle", |s| s.top_angle),
    ("static_bottom_tension", |s| s.bottom_tension),
    ("static_bottom_angle", |s| s.bottom_angle),
    ("static_uav_x", |s| s.uav_x),
    ("static_uav_y", |s| s.uav_y),
    ("static_lowest_height", |s| s.lowest_height),
    ("static_lowest_s", |s| s.lowest_s),
    ("static_on_ground_length", |s| s.on_ground_length),
    ("static_physical", |s| if s.physical { 1.0 } else { 0.0 }),
];

/// The metrics a sweep writes when `--metric` is not given.
pub const DEFAULT_METRICS: [&str; 19] = [
    "static_top_tension",
    "static_bottom_tension",
    "static_uav_x",
    "static_uav_y",
    "static_lowest_height",
    "static_physical",
    "top_tension_min",
    "top_tension_max",
    "uav_tangential_displacement_min",
    "uav_tangential_displacement_max",
    "uav_normal_displacement_min",
    "uav_normal_displacement_max",
    "uav_x_min",
    "uav_x_max",
    "uav_y_min",
    "uav_y_max",
    "top_tension_freq",
    "uav_tangential_displacement_freq",
    "uav_normal_displacement_freq",
];

/// A metric: a statistic of one output, or a static field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Metric {
    /// `stat` of output `output` (indices into [`OUTPUTS`] and `STATS`).
    Output {
        /// Output index.
        output: usize,
        /// Statistic index.
        stat: usize,
    },
    /// Static field index.
    Static(usize),
}

impl Metric {
    /// Looks a metric up by name.
    pub fn parse(name: &str) -> Result<Metric, CliError> {
        if let Some(i) = STATIC_FIELDS.iter().position(|(n, _)| *n == name) {
            return Ok(Metric::Static(i));
        }
        for (stat, suffix) in STATS.iter().enumerate() {
            if let Some(output) = name
                .strip_suffix(suffix)
                .and_then(|p| p.strip_suffix('_'))
                .and_then(output_index)
            {
                return Ok(Metric::Output { output, stat });
            }
        }
        Err(CliError::Usage(format!(
            "unknown metric '{name}': allowed <output>_<{}> with <output> one of {}, or one of {}, or 'all'",
            STATS.join("|"),
            OUTPUTS.iter().map(|o| o.name).collect::<Vec<_>>().join(", "),
            STATIC_FIELDS.map(|(n, _)| n).join(", ")
        )))
    }

    /// The metric's name (its CSV column).
    pub fn name(&self) -> String {
        match *self {
            Metric::Output { output, stat } => format!("{}_{}", OUTPUTS[output].name, STATS[stat]),
            Metric::Static(i) => STATIC_FIELDS[i].0.to_string(),
        }
    }

    /// The metric's value for `record`.
    pub fn evaluate(&self, record: &Record) -> f64 {
        match *self {
            Metric::Static(i) => (STATIC_FIELDS[i].1)(&record.statics),
            Metric::Output { output, stat } => {
                let x = &record.columns[output];
                match STATS[stat] {
                    "min" => x.iter().cloned().fold(f64::INFINITY, f64::min),
                    "max" => x.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
                    "mean" => x.iter().sum::<f64>() / x.len() as f64,
                    "range" => {
                        x.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
                            - x.iter().cloned().fold(f64::INFINITY, f64::min)
                    }
                    _ => dominant_frequency(x, record.output_step),
                }
            }
        }
    }
}

/// The metrics named on the command line (`all` for every one), or the defaults when none is.
pub fn parse_list(names: &[String]) -> Result<Vec<Metric>, CliError> {
    if names.iter().any(|n| n == "all") {
        let statics = (0..STATIC_FIELDS.len()).map(Metric::Static);
        let outputs = (0..OUTPUTS.len())
            .flat_map(|output| (0..STATS.len()).map(move |stat| Metric::Output { output, stat }));
        return Ok(statics.chain(outputs).collect());
    }
    let chosen: Vec<&str> = if names.is_empty() {
        DEFAULT_METRICS.to_vec()
    } else {
        names.iter().map(String::as_str).collect()
    };
    chosen.into_iter().map(Metric::parse).collect()
}

/// Local maxima of `x` at times after `t_from`: (time, value), as the paper's bifurcation
/// diagrams sample the UAV displacement after the transient.
pub fn peaks_after(times: &[f64], x: &[f64], t_from: f64) -> Vec<(f64, f64)> {
    (1..x.len().saturating_sub(1))
        .filter(|&i| times[i] >= t_from && x[i] > x[i - 1] && x[i] >= x[i + 1])
        .map(|i| (times[i], x[i]))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use tether_model::OUTPUT_COUNT;

    fn record() -> Record {
        let times: Vec<f64> = (0..200).map(|i| i as f64 * 0.1).collect();
        let mut columns = vec![vec![0.0; 200]; OUTPUT_COUNT];
        columns[0] = times
            .iter()
            .map(|t| 10.0 + 2.0 * (2.0 * std::f64::consts::PI * 0.5 * t).sin())
            .collect();
        Record {
            times,
            columns,
            statics: StaticSummary {
                top_tension: 13.0,
                physical: true,
                ..StaticSummary::default()
            },
            output_step: 0.1,
        }
    }

    #[test]
    fn names_round_trip() {
        for name in DEFAULT_METRICS {
            assert_eq!(Metric::parse(name).unwrap().name(), name);
        }
        assert_eq!(
            parse_list(&["all".into()]).unwrap().len(),
            10 + OUTPUTS.len() * 5
        );
        assert!(Metric::parse("top_tension_median").is_err());
        assert!(Metric::parse("lift").is_err());
    }

    #[test]
    fn evaluates_statistics_and_statics() {
        let r = record();
        let value = |n: &str| Metric::parse(n).unwrap().evaluate(&r);
        let max = r.columns[0].iter().cloned().fold(f64::MIN, f64::max);
        assert_eq!(value("top_tension_max"), max);
        assert!(max > 11.9 && max <= 12.0);
        assert!((value("top_tension_min") - 8.0).abs() < 0.1);
        assert!((value("top_tension_range") - 4.0).abs() < 0.2);
        assert!((value("top_tension_mean") - 10.0).abs() < 0.05);
        assert!((value("top_tension_freq") - 0.5).abs() < 0.01);
        assert_eq!(value("static_top_tension"), 13.0);
        assert_eq!(value("static_physical"), 1.0);
    }

    #[test]
    fn peaks_after_the_transient() {
        let r = record();
        let p = peaks_after(&r.times, &r.columns[0], 5.0);
        // 0.5 Hz: maxima at t = 0.5 + 2k; from t = 5 on: 6.5, 8.5, ..., 18.5.
        assert_eq!(p.len(), 7, "{p:?}");
        assert!((p[0].0 - 6.5).abs() < 1e-9);
        assert!(p.iter().all(|&(_, v)| v > 11.9));
    }
}
