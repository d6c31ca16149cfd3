//! One panel of an amplitude map: filled cells (viridis), iso-lines from the `contour` crate
//! (marching squares), the position of the maximum per column and the overall maximum.

use crate::plot::{padded_range, DrawResult, MapPanel};
use contour::ContourBuilder;
use plotters::coord::Shift;
use plotters::prelude::*;

const FONT: &str = "sans-serif";
/// Number of iso-lines per panel.
const ISO_LINES: usize = 8;

/// Cell edges around uniformly or non-uniformly spaced centres.
fn edges(centres: &[f64]) -> Vec<f64> {
    let n = centres.len();
    if n == 1 {
        let half = 0.5_f64.max(centres[0].abs() * 0.05);
        return vec![centres[0] - half, centres[0] + half];
    }
    let mut e = Vec::with_capacity(n + 1);
    e.push(centres[0] - 0.5 * (centres[1] - centres[0]));
    for w in centres.windows(2) {
        e.push(0.5 * (w[0] + w[1]));
    }
    e.push(centres[n - 1] + 0.5 * (centres[n - 1] - centres[n - 2]));
    e
}

/// Maps a grid coordinate of the contour crate (value i sits at i + 0.5) to the axis, linearly
/// between the centres.
fn grid_to_axis(c: f64, centres: &[f64]) -> f64 {
    let u = (c - 0.5).clamp(0.0, (centres.len() - 1) as f64);
    let i = (u.floor() as usize).min(centres.len().saturating_sub(2));
    if centres.len() < 2 {
        return centres[0];
    }
    centres[i] + (u - i as f64) * (centres[i + 1] - centres[i])
}

/// Iso-lines of `values` (row per x, column per s) as polylines in (x, s), the parts along the
/// grid's outer border dropped.
fn iso_lines(xs: &[f64], ss: &[f64], values: &[Vec<f64>], levels: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let (nx, ns) = (xs.len(), ss.len());
    if nx < 2 || ns < 2 {
        return Vec::new();
    }
    // The crate wants row-major data with dx columns: columns are x, rows are s.
    let mut grid = vec![0.0; nx * ns];
    for (i, row) in values.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            grid[j * nx + i] = if v.is_finite() { *v } else { 0.0 };
        }
    }
    let Ok(lines) = ContourBuilder::new(nx, ns, true).lines(&grid, levels) else {
        return Vec::new();
    };
    let inside =
        |p: &contour::Pt| p.x > 0.5 && p.x < nx as f64 - 0.5 && p.y > 0.5 && p.y < ns as f64 - 0.5;
    let mut polylines = Vec::new();
    for line in &lines {
        for ring in line.geometry().0.iter() {
            let mut run: Vec<(f64, f64)> = Vec::new();
            for p in ring.0.iter() {
                if inside(p) {
                    run.push((grid_to_axis(p.x, xs), grid_to_axis(p.y, ss)));
                } else if run.len() > 1 {
                    polylines.push(std::mem::take(&mut run));
                } else {
                    run.clear();
                }
            }
            if run.len() > 1 {
                polylines.push(run);
            }
        }
    }
    polylines
}

/// Draws one amplitude-map panel on `area`.
pub fn draw_map_panel(
    area: &DrawingArea<BitMapBackend, Shift>,
    (x_label, s_label): (&str, &str),
    xs: &[f64],
    ss: &[f64],
    panel: &MapPanel,
) -> DrawResult {
    if xs.is_empty() || ss.is_empty() {
        return Ok(());
    }
    let (xe, se) = (edges(xs), edges(ss));
    let (v_lo, v_hi) = padded_range(panel.values.iter().flatten().copied());
    let (v_lo, v_hi) = (v_lo.max(0.0), v_hi);
    // Position of the maximum along s for every x, and the overall maximum.
    let argmax: Vec<(f64, f64, f64)> = panel
        .values
        .iter()
        .zip(xs)
        .filter_map(|(row, &x)| {
            row.iter()
                .enumerate()
                .filter(|(_, v)| v.is_finite())
                .max_by(|a, b| a.1.total_cmp(b.1))
                .map(|(j, &v)| (x, ss[j], v))
        })
        .collect();
    let best = argmax.iter().copied().max_by(|a, b| a.2.total_cmp(&b.2));
    let s_end = ss[ss.len() - 1];
    let caption = match best {
        Some((x, s, v)) => format!(
            "{}: max {v:.3} m at s/l = {:.3}, {x_label} = {x}",
            panel.title,
            s / s_end
        ),
        None => panel.title.clone(),
    };
    let (main, legend) = area.split_horizontally(1080);
    let mut chart = ChartBuilder::on(&main)
        .caption(caption, (FONT, 19))
        .margin(12)
        .margin_right(30)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(xe[0]..xe[xe.len() - 1], se[0]..se[se.len() - 1])?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(x_label)
        .y_desc(s_label)
        .label_style((FONT, 15))
        .draw()?;
    let colour = |v: f64| {
        let h = if v.is_finite() {
            ((v - v_lo) / (v_hi - v_lo)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        ViridisRGB::get_color(h as f32)
    };
    chart.draw_series(panel.values.iter().enumerate().flat_map(|(i, row)| {
        let (xe, se) = (&xe, &se);
        row.iter().enumerate().map(move |(j, &v)| {
            Rectangle::new([(xe[i], se[j]), (xe[i + 1], se[j + 1])], colour(v).filled())
        })
    }))?;
    let levels: Vec<f64> = (1..=ISO_LINES)
        .map(|k| v_lo + (v_hi - v_lo) * k as f64 / (ISO_LINES + 1) as f64)
        .collect();
    for polyline in iso_lines(xs, ss, panel.values, &levels) {
        chart.draw_series(LineSeries::new(polyline, BLACK.mix(0.6)))?;
    }
    chart
        .draw_series(LineSeries::new(
            argmax.iter().map(|&(x, s, _)| (x, s)),
            WHITE.stroke_width(2),
        ))?
        .label("position of the maximum")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], WHITE.stroke_width(2)));
    if let Some((x, s, _)) = best {
        chart
            .draw_series([Circle::new((x, s), 6, RED.filled())])?
            .label("largest amplitude")
            .legend(|(x, y)| Circle::new((x + 10, y), 5, RED.filled()));
    }
    chart
        .configure_series_labels()
        .label_font((FONT, 14))
        .background_style(BLACK.mix(0.3))
        .draw()?;
    draw_colour_bar(&legend, v_lo, v_hi)
}

fn draw_colour_bar(area: &DrawingArea<BitMapBackend, Shift>, lo: f64, hi: f64) -> DrawResult {
    let mut bar = ChartBuilder::on(area)
        .margin_top(40)
        .margin_bottom(52)
        .margin_right(8)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..1.0, lo..hi)?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc("amplitude (m)")
        .label_style((FONT, 13))
        .draw()?;
    const STEPS: usize = 100;
    bar.draw_series((0..STEPS).map(|k| {
        let a = lo + (hi - lo) * k as f64 / STEPS as f64;
        let b = lo + (hi - lo) * (k + 1) as f64 / STEPS as f64;
        Rectangle::new(
            [(0.0, a), (1.0, b)],
            ViridisRGB::get_color(((k as f64 + 0.5) / STEPS as f64) as f32).filled(),
        )
    }))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edges_surround_centres() {
        assert_eq!(edges(&[0.0, 1.0, 2.0]), vec![-0.5, 0.5, 1.5, 2.5]);
        assert_eq!(edges(&[5.0]).len(), 2);
    }

    #[test]
    fn grid_coordinates_map_to_the_axis() {
        let c = [10.0, 20.0, 30.0];
        assert_eq!(grid_to_axis(0.5, &c), 10.0);
        assert_eq!(grid_to_axis(1.5, &c), 20.0);
        assert_eq!(grid_to_axis(2.0, &c), 25.0);
        assert_eq!(grid_to_axis(9.0, &c), 30.0);
    }

    #[test]
    fn iso_line_of_a_ramp_is_where_the_ramp_crosses_the_level() {
        let xs: Vec<f64> = (0..10).map(|i| i as f64).collect();
        let ss: Vec<f64> = (0..8).map(|j| j as f64 * 10.0).collect();
        // value = x: the iso-line at 4.5 is the vertical line x = 4.5.
        let values: Vec<Vec<f64>> = xs.iter().map(|&x| vec![x; ss.len()]).collect();
        let lines = iso_lines(&xs, &ss, &values, &[4.5]);
        assert!(!lines.is_empty());
        for p in lines.iter().flatten() {
            assert!((p.0 - 4.5).abs() < 1e-9, "{p:?}");
        }
    }
}
