//! The discretisation error of the lumped static state (docs/model.md §6.3.3): the UAV height at
//! N segments against the height at 4N (a quarter of the segment length), and the segment count
//! whose height is within 1 % of the height at four times that count, the count every fix names:
//! one criterion for the warning and for the fixes, so a count is never both warned about and
//! named.

use super::chain_statics;
use super::forces::CableConstants;
use crate::params::{OperatingPoint, Parameters};

/// The relative discretisation error of the static UAV height a fix's count must meet against
/// four times that count, and above which a configuration is warned about.
pub const STATIC_RESOLUTION: f64 = 0.01;

/// How hard [`static_uav_height_at`] tries: the whole solver of a fix (which is applied and must
/// come true), or its Newton path alone for the estimate every initialization makes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Effort {
    Full,
    NewtonOnly,
}

/// The height of the UAV in the discrete static equilibrium of `p` at `segments` segments, if the
/// statics converge.
pub(crate) fn static_uav_height_at(
    p: &Parameters,
    op: &OperatingPoint,
    segments: usize,
    effort: Effort,
) -> Option<f64> {
    let q = Parameters {
        lumped_segments: segments,
        ..p.clone()
    };
    let constants = CableConstants::new(&q);
    let static_wind = chain_statics::StaticWind {
        mean: op.wind_speed,
        profile: *crate::wind::WindField::new(&q, op.wind_speed).profile(),
        rotor_speeds: op.rotor_speeds,
    };
    let shape = match effort {
        Effort::Full => chain_statics::solve_statics(&constants, &q, &static_wind).ok()?,
        Effort::NewtonOnly => chain_statics::solve_statics_by_newton(&constants, &q, &static_wind)?,
    };
    shape.positions.last().map(|r| r[1])
}

/// The most segments the declared range allows.
pub(crate) fn max_segments() -> usize {
    crate::params::param_spec("lumped_segments").map_or(2000.0, |s| s.max) as usize
}

/// The smallest count k among `from`, 2·`from`, 4·`from`, … (up to the range's maximum) whose UAV
/// height is positive and within [`STATIC_RESOLUTION`] of the height at 4k (or at the maximum,
/// when 4k is beyond it), with its height. `None` when no count meets it (the maximum itself has
/// nothing finer to be checked against).
pub(crate) fn converged_segments(
    p: &Parameters,
    op: &OperatingPoint,
    from: usize,
    effort: Effort,
) -> Option<(usize, f64)> {
    let most = max_segments();
    let mut heights = std::collections::BTreeMap::new();
    let mut height = |k: usize| -> Option<f64> {
        *heights
            .entry(k)
            .or_insert_with(|| static_uav_height_at(p, op, k, effort))
    };
    let mut k = from.max(2);
    while k <= most {
        let reference = (4 * k).min(most);
        if reference == k {
            break; // nothing finer in the range to check it against
        }
        if let (Some(h), Some(h4)) = (height(k), height(reference)) {
            if h > 0.0 && h4 > 0.0 && (h - h4).abs() <= STATIC_RESOLUTION * h4 {
                return Some((k, h));
            }
        }
        k = (2 * k).min(most);
    }
    None
}

/// The discretisation error of a lumped static state (docs/model.md §6.3.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticResolution {
    /// The segment count of the configuration.
    pub segments: usize,
    /// The static UAV height there (m).
    pub height: f64,
    /// The height at four times the count (or the range's maximum) (m).
    pub refined_height: f64,
    /// The count of `refined_height`.
    pub refined_segments: usize,
    /// |height − refined_height| / |refined_height|: the error estimate.
    pub error: f64,
    /// The count [`converged_segments`] names, with its height, if any.
    pub enough: Option<(usize, f64)>,
}

impl StaticResolution {
    /// The warning for an error above [`STATIC_RESOLUTION`], `None` below it.
    pub fn warning(&self) -> Option<String> {
        if self.error <= STATIC_RESOLUTION {
            return None;
        }
        let fix = match self.enough {
            Some((k, h)) => format!(
                "; lumped_segments = {k} brings it under {} % (the UAV then at y = {} m, within \
                 {} % of the height at {} segments)",
                number_text::number(100.0 * STATIC_RESOLUTION),
                number_text::number((h * 100.0).round() / 100.0),
                number_text::number(100.0 * STATIC_RESOLUTION),
                (4 * k).min(max_segments())
            ),
            None => format!(
                "; no lumped_segments up to {} brings it under {} %",
                max_segments(),
                number_text::number(100.0 * STATIC_RESOLUTION)
            ),
        };
        Some(format!(
            "the lumped static state is resolved to about {} %: the UAV hovers at y = {} m with \
             lumped_segments = {} and at y = {} m with {} segments{fix}",
            number_text::approx(100.0 * self.error),
            number_text::number((self.height * 100.0).round() / 100.0),
            self.segments,
            number_text::number((self.refined_height * 100.0).round() / 100.0),
            self.refined_segments
        ))
    }
}

/// The discretisation error of the lumped static state of `p` (its `lumped_segments`) against
/// four times its count (or the range's maximum); `None` when the count is the maximum or a
/// static state does not converge by the Newton path or does not hover. Every initialization of
/// the planar lumped FMU makes this estimate, so it takes the Newton path only: a configuration
/// that needs the globalised solver is not estimated (its fixes, which are applied, take the full
/// solver).
pub fn static_resolution(p: &Parameters, op: &OperatingPoint) -> Option<StaticResolution> {
    let n = p.lumped_segments;
    let refined_segments = (4 * n).min(max_segments());
    if refined_segments <= n {
        return None;
    }
    let height = static_uav_height_at(p, op, n, Effort::NewtonOnly)?;
    let refined_height = static_uav_height_at(p, op, refined_segments, Effort::NewtonOnly)?;
    if refined_height <= 0.0 || height <= 0.0 {
        return None;
    }
    let error = (height - refined_height).abs() / refined_height;
    let enough = if error > STATIC_RESOLUTION {
        converged_segments(p, op, 2 * n, Effort::NewtonOnly)
    } else {
        Some((n, height))
    };
    Some(StaticResolution {
        segments: n,
        height,
        refined_height,
        refined_segments,
        error,
        enough,
    })
}
