//! Amplitude spectra (rustfft) and their peaks.
//!
//! The spectrum of a uniformly sampled signal: mean removed, Hann window w_i = ½(1 − cos 2πi/(n−1)),
//! one-sided amplitude 2|X_k| / Σw so that a sine of amplitude a shows a peak of height ≈ a.
//! Peak frequencies are refined by a parabola through the three bins around each local maximum.
//! `examples/dask_sweep.py` repeats this with numpy; keep the two in step.

use rustfft::{num_complex::Complex, FftPlanner};

/// A one-sided amplitude spectrum.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// Bin frequencies k / (n dt), k = 0..=n/2 (Hz).
    pub frequencies: Vec<f64>,
    /// Amplitudes, in the signal's unit.
    pub amplitudes: Vec<f64>,
}

/// One spectral peak.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// Refined frequency (Hz).
    pub frequency: f64,
    /// Amplitude of the peak bin.
    pub amplitude: f64,
}

/// The amplitude spectrum of `signal` sampled every `dt` seconds. Empty for fewer than 4 samples.
pub fn amplitude_spectrum(signal: &[f64], dt: f64) -> Spectrum {
    let n = signal.len();
    if n < 4 || dt.is_nan() || dt <= 0.0 {
        return Spectrum {
            frequencies: Vec::new(),
            amplitudes: Vec::new(),
        };
    }
    let mean = signal.iter().sum::<f64>() / n as f64;
    let window: Vec<f64> = (0..n)
        .map(|i| 0.5 * (1.0 - (2.0 * std::f64::consts::PI * i as f64 / (n - 1) as f64).cos()))
        .collect();
    let gain: f64 = window.iter().sum();
    let mut buffer: Vec<Complex<f64>> = signal
        .iter()
        .zip(&window)
        .map(|(x, w)| Complex::new((x - mean) * w, 0.0))
        .collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buffer);
    let bins = n / 2 + 1;
    let frequencies = (0..bins).map(|k| k as f64 / (n as f64 * dt)).collect();
    let amplitudes = buffer[..bins]
        .iter()
        .map(|c| 2.0 * c.norm() / gain)
        .collect();
    Spectrum {
        frequencies,
        amplitudes,
    }
}

/// The local maxima of the spectrum (bin 0 excluded) at least `relative_threshold` × the largest,
/// strongest first, at most `max_count`.
pub fn peaks(spectrum: &Spectrum, max_count: usize, relative_threshold: f64) -> Vec<Peak> {
    let a = &spectrum.amplitudes;
    if a.len() < 3 {
        return Vec::new();
    }
    let df = spectrum.frequencies[1] - spectrum.frequencies[0];
    let largest = a[1..].iter().cloned().fold(0.0, f64::max);
    if largest.is_nan() || largest <= 0.0 {
        return Vec::new();
    }
    let mut found: Vec<Peak> = (1..a.len() - 1)
        .filter(|&k| a[k] > a[k - 1] && a[k] >= a[k + 1] && a[k] >= relative_threshold * largest)
        .map(|k| Peak {
            frequency: (k as f64 + parabolic_offset(a[k - 1], a[k], a[k + 1])) * df,
            amplitude: a[k],
        })
        .collect();
    found.sort_by(|p, q| q.amplitude.total_cmp(&p.amplitude));
    found.truncate(max_count);
    found
}

/// The vertex of the parabola through (−1, a), (0, b), (1, c), in bins from the middle one.
fn parabolic_offset(a: f64, b: f64, c: f64) -> f64 {
    let denominator = a - 2.0 * b + c;
    if denominator.abs() > 0.0 {
        (0.5 * (a - c) / denominator).clamp(-0.5, 0.5)
    } else {
        0.0
    }
}

/// The frequency of the strongest peak (Hz), NaN when there is none (a constant signal).
pub fn dominant_frequency(signal: &[f64], dt: f64) -> f64 {
    peaks(&amplitude_spectrum(signal, dt), 1, 0.0)
        .first()
        .map(|p| p.frequency)
        .unwrap_or(f64::NAN)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn sine(f: f64, amplitude: f64, n: usize, dt: f64) -> Vec<f64> {
        (0..n)
            .map(|i| 3.0 + amplitude * (2.0 * PI * f * i as f64 * dt).sin())
            .collect()
    }

    #[test]
    fn finds_the_frequency_and_amplitude_of_a_sine() {
        let s = amplitude_spectrum(&sine(0.292, 2.0, 6000, 0.05), 0.05);
        let p = peaks(&s, 3, 0.1);
        assert!((p[0].frequency - 0.292).abs() < 0.2 / 300.0, "{p:?}");
        assert!((p[0].amplitude - 2.0).abs() < 0.3, "{p:?}");
    }

    #[test]
    fn orders_two_tones_by_strength() {
        let a = sine(0.3, 1.0, 4000, 0.05);
        let b = sine(1.46, 0.2, 4000, 0.05);
        let x: Vec<f64> = a.iter().zip(&b).map(|(a, b)| a + b).collect();
        let p = peaks(&amplitude_spectrum(&x, 0.05), 2, 0.05);
        assert_eq!(p.len(), 2);
        assert!((p[0].frequency - 0.3).abs() < 0.01);
        assert!((p[1].frequency - 1.46).abs() < 0.01);
        assert!((dominant_frequency(&x, 0.05) - 0.3).abs() < 0.01);
    }

    #[test]
    fn constant_and_short_signals_have_no_peak() {
        assert!(dominant_frequency(&[1.0; 100], 0.1).is_nan());
        assert!(amplitude_spectrum(&[1.0, 2.0], 0.1).amplitudes.is_empty());
    }
}
