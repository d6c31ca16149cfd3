//! The printed summary of one run: static state, extremes, dominant frequencies and a damping
//! estimate.

use crate::case::Case;
use crate::record::{output_index, output_unit, Record, OUTPUTS};
use crate::spectrum::{amplitude_spectrum, peaks, Peak};
use std::fmt::Write;
use tether_model::{GustMode, StaticSummary, TetherKind};

/// The signals whose extremes, spectra and damping the summary reports.
pub const STUDIED: [&str; 5] = [
    "top_tension",
    "uav_tangential_displacement",
    "uav_normal_displacement",
    "uav_x",
    "uav_y",
];

/// Decay of the free vibration after the gust, from the envelope of the peaks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Damping {
    /// Decay rate σ of the envelope e^(−σt) (1/s).
    pub decay_rate: f64,
    /// Damping ratio ζ = σ / √(σ² + ω²) at the dominant frequency.
    pub ratio: f64,
    /// Number of peaks fitted.
    pub peaks: usize,
}

/// Fits ln(peak) = c − σ t to the maxima of x − x̄ after `t_from` (x̄ the mean over that window),
/// ignoring maxima below 1 % of the largest, and converts σ to a damping ratio at `frequency`. None with fewer than three peaks.
pub fn damping_estimate(times: &[f64], x: &[f64], t_from: f64, frequency: f64) -> Option<Damping> {
    let start = times.iter().position(|&t| t >= t_from)?;
    let (t, x) = (&times[start..], &x[start..]);
    if x.len() < 5 || frequency.is_nan() || frequency <= 0.0 {
        return None;
    }
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let maxima: Vec<usize> = (1..x.len() - 1)
        .filter(|&i| x[i] > mean && x[i] > x[i - 1] && x[i] >= x[i + 1])
        .collect();
    // Peaks below 1 % of the largest are numerical ripple, not the decaying vibration.
    let largest = maxima.iter().map(|&i| x[i] - mean).fold(0.0, f64::max);
    let points: Vec<(f64, f64)> = maxima
        .into_iter()
        .filter(|&i| x[i] - mean >= 0.01 * largest)
        .map(|i| (t[i], (x[i] - mean).ln()))
        .collect();
    if points.len() < 3 {
        return None;
    }
    let n = points.len() as f64;
    let (st, sy) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), &(t, y)| (a + t, b + y));
    let (mt, my) = (st / n, sy / n);
    let (num, den) = points.iter().fold((0.0, 0.0), |(a, b), &(t, y)| {
        (a + (t - mt) * (y - my), b + (t - mt) * (t - mt))
    });
    if den.is_nan() || den <= 0.0 {
        return None;
    }
    let decay_rate = -num / den;
    let omega = 2.0 * std::f64::consts::PI * frequency;
    Some(Damping {
        decay_rate,
        ratio: decay_rate / (decay_rate * decay_rate + omega * omega).sqrt(),
        peaks: points.len(),
    })
}

/// When the gust pulse is over (the start of the free vibration), for single pulses.
pub fn gust_end(case: &Case) -> f64 {
    match case.params.gust_mode {
        GustMode::Single => case.params.gust_start + case.params.gust_period,
        GustMode::Periodic => case.params.gust_start,
    }
}

/// A one-line description of the model.
pub fn describe_model(case: &Case) -> String {
    match case.params.tether_model {
        TetherKind::Galerkin => format!(
            "galerkin ({} modes per direction)",
            case.params.galerkin_modes
        ),
        TetherKind::Lumped => format!("lumped ({} segments)", case.params.lumped_segments),
    }
}

/// The static state in one line.
pub fn describe_statics(s: &StaticSummary) -> String {
    format!(
        "top tension P(l) = {:.3} N at {:.2} deg, bottom P(0) = {:.3} N at {:.2} deg, UAV at ({:.2}, {:.2}) m, \
         lowest point y = {:.2} m at s = {:.1} m, on ground {:.1} m, physical: {}",
        s.top_tension,
        s.top_angle.to_degrees(),
        s.bottom_tension,
        s.bottom_angle.to_degrees(),
        s.uav_x,
        s.uav_y,
        s.lowest_height,
        s.lowest_s,
        s.on_ground_length,
        if s.physical { "yes" } else { "no" }
    )
}

/// The spectral peaks of a signal: at most five, each at least 5 % of the largest.
pub fn signal_peaks(record: &Record, name: &str) -> Vec<Peak> {
    record
        .column(name)
        .map(|x| peaks(&amplitude_spectrum(x, record.output_step), 5, 0.05))
        .unwrap_or_default()
}

/// The full summary text.
pub fn summary(case: &Case, record: &Record) -> String {
    let mut out = String::new();
    let t_end = record.times.last().copied().unwrap_or(0.0);
    let _ = writeln!(
        out,
        "model: {}, gust V_A = {} m/s, T = {} s, mean wind {} m/s, rotor speeds {:?} rad/s, {} s simulated",
        describe_model(case),
        case.params.gust_amplitude,
        case.params.gust_period,
        case.op.wind_speed,
        case.op.rotor_speeds,
        t_end
    );
    let _ = writeln!(out, "static state: {}", describe_statics(&record.statics));
    let _ = writeln!(out, "extremes:");
    for name in STUDIED {
        let Some(i) = output_index(name) else {
            continue;
        };
        let x = &record.columns[i];
        let (i_min, i_max) = extreme_indices(x);
        let _ = writeln!(
            out,
            "  {:<28} min {:>11.4} {} at t = {:>7.2} s, max {:>11.4} {} at t = {:>7.2} s",
            name,
            x[i_min],
            output_unit(i),
            record.times[i_min],
            x[i_max],
            output_unit(i),
            record.times[i_max]
        );
    }
    let _ = writeln!(
        out,
        "dominant frequencies (amplitude spectrum of the whole record):"
    );
    let free_from = gust_end(case);
    let mut damping_lines = Vec::new();
    for name in &STUDIED[..3] {
        let found = signal_peaks(record, name);
        let list: Vec<String> = found
            .iter()
            .map(|p| format!("{:.4} Hz ({:.3})", p.frequency, p.amplitude))
            .collect();
        let _ = writeln!(
            out,
            "  {:<28} {}",
            name,
            if list.is_empty() {
                "none".to_string()
            } else {
                list.join(", ")
            }
        );
        let estimate = found.first().and_then(|p| {
            damping_estimate(&record.times, record.column(name)?, free_from, p.frequency)
                .map(|d| (p.frequency, d))
        });
        damping_lines.push(match estimate {
            Some((f, d)) => format!(
                "  {:<28} decay rate {:.4} 1/s, zeta ~ {:.4} at {:.4} Hz ({} peaks after t = {} s)",
                name, d.decay_rate, d.ratio, f, d.peaks, free_from
            ),
            None => format!("  {name:<28} not enough peaks after t = {free_from} s"),
        });
    }
    let _ = writeln!(
        out,
        "damping estimate (envelope of the peaks after the gust; one number for a multi-mode signal, so indicative):"
    );
    for line in damping_lines {
        let _ = writeln!(out, "{line}");
    }
    let slack = output_index("cable_slack")
        .map(|i| record.columns[i].iter().any(|&v| v != 0.0))
        .unwrap_or(false);
    if slack {
        let _ = writeln!(
            out,
            "note: part of the cable went slack during the run (cable_slack = 1)"
        );
    }
    debug_assert_eq!(OUTPUTS.len(), record.columns.len());
    out
}

/// Indices of the smallest and largest finite values (0 when none is finite).
fn extreme_indices(x: &[f64]) -> (usize, usize) {
    let finite = || x.iter().enumerate().filter(|(_, v)| v.is_finite());
    let i_min = finite()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, _)| i)
        .unwrap_or(0);
    let i_max = finite()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, _)| i)
        .unwrap_or(0);
    (i_min, i_max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn damping_of_a_decaying_sine() {
        let (zeta, f) = (0.02, 0.3);
        let omega_n = 2.0 * PI * f / (1.0_f64 - zeta * zeta).sqrt();
        let times: Vec<f64> = (0..6000).map(|i| i as f64 * 0.05).collect();
        let x: Vec<f64> = times
            .iter()
            .map(|&t| (-zeta * omega_n * t).exp() * (2.0 * PI * f * t).cos())
            .collect();
        let d = damping_estimate(&times, &x, 0.0, f).unwrap();
        assert!((d.ratio - zeta).abs() < 0.003, "{d:?}");
        assert!(d.peaks > 20, "{d:?}");
    }

    #[test]
    fn no_estimate_without_peaks() {
        let times: Vec<f64> = (0..100).map(|i| i as f64).collect();
        let ramp: Vec<f64> = times.clone();
        assert!(damping_estimate(&times, &ramp, 0.0, 0.1).is_none());
        assert!(damping_estimate(&times, &ramp, 1e9, 0.1).is_none());
    }
}
