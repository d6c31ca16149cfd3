//! PNG plots with plotters' bitmap backend. Text uses DejaVu Sans embedded from the `dejavu`
//! crate through plotters' `ab_glyph` feature, so no system font library is needed.

use crate::error::CliError;
use crate::spectrum::{Peak, Spectrum};
use plotters::prelude::*;
use plotters::style::register_font;
use std::error::Error;
use std::path::Path;
use std::sync::Once;

/// The result of a drawing routine.
pub type DrawResult = Result<(), Box<dyn Error>>;

const FONT: &str = "sans-serif";

/// Registers the embedded font once.
fn ensure_font() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        // DejaVu Sans is a valid TrueType font; should it ever fail, text drawing reports it.
        let _ = register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
    });
}

/// Runs a drawing routine on a white `width` × `height` bitmap at `path`, mapping errors.
pub fn draw_png(
    path: &Path,
    (width, height): (u32, u32),
    body: impl FnOnce(&DrawingArea<BitMapBackend, plotters::coord::Shift>) -> DrawResult,
) -> Result<(), CliError> {
    ensure_font();
    let result = (|| -> DrawResult {
        let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
        root.fill(&WHITE)?;
        body(&root)?;
        root.present()?;
        Ok(())
    })();
    result.map_err(|e| CliError::io(path, e))
}

/// A plotting range covering the finite values, padded by 5 % (or ±1 around a constant).
pub fn padded_range(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        1.0_f64.max(lo.abs() * 0.05)
    };
    (lo - pad, hi + pad)
}

/// Label text for an axis: the name with its unit.
pub fn axis_label(name: &str, unit: &str) -> String {
    if unit.is_empty() {
        name.to_string()
    } else {
        format!("{name} ({unit})")
    }
}

/// A time history above its amplitude spectrum, with the peaks marked and labelled.
pub fn time_and_spectrum(
    path: &Path,
    title: &str,
    label: &str,
    times: &[f64],
    values: &[f64],
    spectrum: &Spectrum,
    peaks: &[Peak],
) -> Result<(), CliError> {
    draw_png(path, (1200, 900), |root| {
        let (upper, lower) = root.split_vertically(450);
        let (t0, t1) = (
            times.first().copied().unwrap_or(0.0),
            times.last().copied().unwrap_or(1.0).max(1e-9),
        );
        let (y0, y1) = padded_range(values.iter().copied());
        let mut chart = ChartBuilder::on(&upper)
            .caption(title, (FONT, 24))
            .margin(12)
            .margin_right(30)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(t0..t1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .y_desc(label)
            .label_style((FONT, 15))
            .draw()?;
        chart.draw_series(LineSeries::new(
            times.iter().copied().zip(values.iter().copied()),
            &BLUE,
        ))?;

        let highest = peaks.iter().map(|p| p.frequency).fold(0.0, f64::max);
        let nyquist = spectrum.frequencies.last().copied().unwrap_or(1.0);
        let f_max = (2.0 * highest).max(0.5).min(nyquist.max(1e-6));
        let shown = || {
            spectrum
                .frequencies
                .iter()
                .copied()
                .zip(spectrum.amplitudes.iter().copied())
                .filter(move |&(f, _)| f <= f_max)
        };
        let a_max = shown().map(|(_, a)| a).fold(0.0, f64::max).max(1e-12);
        let mut chart = ChartBuilder::on(&lower)
            .caption(format!("amplitude spectrum of {title}"), (FONT, 20))
            .margin(12)
            .margin_right(30)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..f_max, 0.0..a_max * 1.15)?;
        chart
            .configure_mesh()
            .x_desc("frequency (Hz)")
            .y_desc(label)
            .label_style((FONT, 15))
            .draw()?;
        chart.draw_series(LineSeries::new(shown(), &BLACK))?;
        let labelled = || peaks.iter().filter(|p| p.frequency <= f_max);
        chart.draw_series(
            labelled().map(|p| Circle::new((p.frequency, p.amplitude), 4, RED.filled())),
        )?;
        chart.draw_series(labelled().map(|p| {
            Text::new(
                format!("{:.4} Hz", p.frequency),
                (p.frequency, p.amplitude * 1.03),
                (FONT, 15).into_font().color(&RED),
            )
        }))?;
        Ok(())
    })
}

/// The UAV path in the (x, y) plane, the static position marked.
pub fn xy_path(path: &Path, x: &[f64], y: &[f64], start: (f64, f64)) -> Result<(), CliError> {
    draw_png(path, (900, 800), |root| {
        let (x0, x1) = padded_range(x.iter().copied().chain([start.0]));
        let (y0, y1) = padded_range(y.iter().copied().chain([start.1]));
        let mut chart = ChartBuilder::on(root)
            .caption("UAV path", (FONT, 24))
            .margin(12)
            .margin_right(30)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc("uav_x (m)")
            .y_desc("uav_y (m)")
            .label_style((FONT, 15))
            .draw()?;
        chart.draw_series(LineSeries::new(
            x.iter().copied().zip(y.iter().copied()),
            &BLUE,
        ))?;
        chart
            .draw_series([Circle::new(start, 6, RED.filled())])?
            .label("static position")
            .legend(|(x, y)| Circle::new((x, y), 5, RED.filled()));
        chart
            .configure_series_labels()
            .label_font((FONT, 15))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
        Ok(())
    })
}

/// One panel of a scatter plot: title, y label and the points.
pub struct ScatterPanel {
    /// Panel title.
    pub title: String,
    /// Label of the vertical axis.
    pub label: String,
    /// The points (parameter, value).
    pub points: Vec<(f64, f64)>,
}

/// A bifurcation diagram: for each parameter value, the sampled peaks of one or more signals.
pub fn bifurcation(path: &Path, parameter: &str, panels: &[ScatterPanel]) -> Result<(), CliError> {
    let height = 450 * panels.len().max(1) as u32;
    draw_png(path, (1200, height), |root| {
        let areas = root.split_evenly((panels.len().max(1), 1));
        for (
            area,
            ScatterPanel {
                title,
                label,
                points,
            },
        ) in areas.iter().zip(panels)
        {
            let (x0, x1) = padded_range(points.iter().map(|p| p.0));
            let (y0, y1) = padded_range(points.iter().map(|p| p.1));
            let mut chart = ChartBuilder::on(area)
                .caption(title, (FONT, 22))
                .margin(12)
                .margin_right(30)
                .x_label_area_size(40)
                .y_label_area_size(80)
                .build_cartesian_2d(x0..x1, y0..y1)?;
            chart
                .configure_mesh()
                .x_desc(parameter)
                .y_desc(label.as_str())
                .label_style((FONT, 15))
                .draw()?;
            chart.draw_series(
                points
                    .iter()
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .map(|&p| Circle::new(p, 1, BLUE.filled())),
            )?;
        }
        Ok(())
    })
}

/// One panel of an amplitude map: `values[i][j]` at (x[i], s[j]).
pub struct MapPanel<'a> {
    /// Panel title.
    pub title: String,
    /// The amplitudes, one row per x value, one column per s value.
    pub values: &'a [Vec<f64>],
}

/// Filled amplitude maps over (x, s) with iso-lines, the position of the maximum for each x as a
/// white line and the overall maximum marked and labelled.
pub fn amplitude_map(
    path: &Path,
    (x_label, s_label): (&str, &str),
    xs: &[f64],
    ss: &[f64],
    panels: &[MapPanel],
) -> Result<(), CliError> {
    let height = 520 * panels.len().max(1) as u32;
    draw_png(path, (1200, height), |root| {
        let areas = root.split_evenly((panels.len().max(1), 1));
        for (area, panel) in areas.iter().zip(panels) {
            crate::plot_map::draw_map_panel(area, (x_label, s_label), xs, ss, panel)?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_pad_and_skip_non_finite() {
        assert_eq!(padded_range([0.0, 10.0, f64::NAN]), (-0.5, 10.5));
        assert_eq!(padded_range([3.0]), (2.0, 4.0));
        assert_eq!(padded_range([f64::NAN]), (0.0, 1.0));
    }

    #[test]
    fn draws_a_png_with_text() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("p.png");
        xy_path(&path, &[0.0, 1.0, 2.0], &[1.0, 0.0, 1.0], (0.0, 1.0)).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
    }
}
