//! Why a lumped configuration is refused, and what works instead (docs/model.md §6.3, §9.5): the
//! solver-step limit with the largest stable segment count, and the diagnosis of a static state
//! with the UAV on the ground (a discretization coarser than the suspended cable, or too little
//! lift) with a segment count, rotor speed or cable length that is verified or computed to work.

use super::forces::CableConstants;
use super::{fastest_rate, resolution};
use crate::params::{Fix, OperatingPoint, Parameters, Refusal, Setting, ALL_ROTOR_SPEEDS};
use crate::system::ModelError;

/// Refuses a `solver_step` beyond the RK4 stability limit of the discrete cable, naming the
/// largest step that works, so that an unstable configuration fails at initialization with advice
/// instead of diverging in the first steps.
pub(super) fn check_step(p: &Parameters, c: &CableConstants) -> Result<(), ModelError> {
    let rate = fastest_rate(p, c);
    if p.solver_step <= crate::validity::max_solver_step(rate) {
        return Ok(());
    }
    // The axial and damping rates fall with the segment length, the ground's do not: the largest
    // count that is stable at this step, if any, is the other fix.
    let stable = |segments: usize| {
        let q = Parameters {
            lumped_segments: segments,
            ..p.clone()
        };
        p.solver_step
            <= crate::validity::max_solver_step(fastest_rate(&q, &CableConstants::new(&q)))
    };
    let fewer = if stable(2) {
        let (mut lo, mut hi) = (2, c.segments);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if stable(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        vec![Fix::set(Setting::equal("lumped_segments", lo as f64))]
    } else {
        Vec::new()
    };
    crate::validity::check_solver_step_or(
        p,
        rate,
        &format!(
            "for lumped_segments = {} on this cable (segments of {} m)",
            c.segments,
            number_text::approx(c.segment_length)
        ),
        fewer,
    )
}

/// Why the discrete statics put the UAV on the ground, and what works instead (docs/model.md
/// §6.3): either the segments are coarser than the suspended part of the cable (a finer
/// discretization hovers: the segment counts N·2, N·4, … up to the range's maximum are tried and
/// the first that hovers is named, with the solver step it needs), or the rotors cannot hold the
/// UAV up at any discretization (the rotor speed of the touch-down trim of the continuous cable,
/// docs/model.md §3.4, is named: the cable is then fully suspended).
pub(super) fn grounded_uav_message(p: &Parameters, op: &OperatingPoint, uav_y: f64) -> Refusal {
    let n = p.lumped_segments;
    let max_segments = resolution::max_segments();
    // The first of 2N, 4N, … that hovers and is resolved: within 1 % of the height at four times
    // its count (docs/model.md §6.3.3), so that the height the message names comes true.
    // A UAV whose own net load points down cannot hover on any cable: no count can help.
    let lifts =
        crate::loads::uav_loads(p, op.wind_speed, &op.rotor_speeds, [0.0, 0.0]).force[1] > 0.0;
    let resolved = || {
        resolution::converged_segments(p, op, 2 * n, resolution::Effort::Full)
            .map(|(k, h)| (k, h, true))
    };
    // The finest count hovers but has nothing finer in the range to be checked against.
    let finest = || {
        resolution::static_uav_height_at(p, op, max_segments, resolution::Effort::Full)
            .filter(|&h| h > 0.0)
            .map(|h| (max_segments, h, false))
    };
    let found = if lifts {
        resolved().or_else(finest)
    } else {
        None
    };
    if let Some((k, height, checked)) = found.filter(|&(k, _, _)| k > n) {
        let finer = Parameters {
            lumped_segments: k,
            ..p.clone()
        };
        let constants = CableConstants::new(&finer);
        let mut settings = vec![Setting::equal("lumped_segments", k as f64)];
        if check_step(&finer, &constants).is_err() {
            settings.push(Setting::at_most(
                "solver_step",
                crate::validity::max_solver_step(fastest_rate(&finer, &constants)),
            ));
        }
        return Refusal::new(
            format!(
                "the lumped statics put the UAV on the ground (y = {} m): lumped_segments = {n} \
                 gives segments of {} m, longer than the suspended part of the cable; with \
                 lumped_segments = {k} the UAV hovers at y = {} m {}",
                number_text::approx(uav_y),
                number_text::approx(p.cable_length / n as f64),
                number_text::number((height * 100.0).round() / 100.0),
                if checked {
                    format!(
                        "(within {} % of the height at {} segments)",
                        number_text::number(100.0 * resolution::STATIC_RESOLUTION),
                        (4 * k).min(max_segments)
                    )
                } else {
                    "(the range's finest count: its discretisation error cannot be checked \
                     against a finer one)"
                        .to_string()
                },
            ),
            vec![Fix::all(settings)],
        );
    }
    let most = number_text::number(crate::params::ROTOR_SPEED_RANGE.1);
    let (cause, fixes) = match crate::statics::minimum_physical_rotor_speed(p, op) {
        Some(w) => (
            String::new(),
            vec![
                Fix::set(Setting::at_least(ALL_ROTOR_SPEEDS, w)).because(format!(
                    "(the touch-down trim of the continuous cable at wind {} m/s: the cable is \
                     then fully suspended)",
                    number_text::approx(op.wind_speed)
                )),
            ],
        ),
        None => match longest_liftable_cable(p, op) {
            Some((length, w)) => (
                format!(
                    "; no equal rotor speed up to {most} rad/s suspends this cable; a shorter \
                     one can"
                ),
                vec![Fix::all(vec![
                    Setting::equal("cable_length", length),
                    Setting::at_least(ALL_ROTOR_SPEEDS, w),
                ])],
            ),
            None => (
                format!(
                    "; no equal rotor speed up to {most} rad/s suspends the cable: a lighter \
                     cable (cable_linear_density) or a lighter UAV (uav_mass) is needed"
                ),
                heaviest_liftable_uav(p, op)
                    .map(|(mass, w)| {
                        Fix::all(vec![
                            Setting::at_most("uav_mass", mass),
                            Setting::at_least(ALL_ROTOR_SPEEDS, w),
                        ])
                    })
                    .into_iter()
                    .collect(),
            ),
        },
    };
    Refusal::new(
        format!(
            "the lumped statics put the UAV on the ground (y = {} m) {}: the rotor speeds {} \
             rad/s cannot hold the UAV and cable up{cause}",
            number_text::approx(uav_y),
            if lifts {
                format!("at every lumped_segments up to {max_segments}")
            } else {
                "(its lift and drag do not carry its own weight, so no segment count can hold it)"
                    .to_string()
            },
            crate::validity::speeds_text(&op.rotor_speeds)
        ),
        fixes,
    )
}

/// The longest cable (at most 0.99 of `p.cable_length`) whose touch-down trim speed lies in the
/// declared rotor-speed range, with that speed (bisection on a log scale), if there is one.
fn longest_liftable_cable(p: &Parameters, op: &OperatingPoint) -> Option<(f64, f64)> {
    let trim = |length: f64| {
        let q = Parameters {
            cable_length: length,
            ..p.clone()
        };
        crate::statics::minimum_physical_rotor_speed(&q, op)
    };
    let (mut lo, mut hi) = (1e-3 * p.cable_length, 0.99 * p.cable_length);
    if trim(hi).is_some() {
        return trim(hi).map(|w| (hi, w));
    }
    trim(lo)?;
    for _ in 0..40 {
        let mid = (lo * hi).sqrt();
        if trim(mid).is_some() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // The printed length is rounded down; the trim is taken at that length.
    let length: f64 = number_text::upper_limit(lo).parse().ok()?;
    trim(length).map(|w| (length, w))
}

/// The heaviest UAV (at most `p.uav_mass`) whose touch-down trim speed lies in the declared
/// rotor-speed range, with that speed (bisection on a log scale; the trim is taken at the mass
/// printed, rounded down), if there is one.
fn heaviest_liftable_uav(p: &Parameters, op: &OperatingPoint) -> Option<(f64, f64)> {
    let trim = |mass: f64| {
        let q = Parameters {
            uav_mass: mass,
            ..p.clone()
        };
        crate::statics::minimum_physical_rotor_speed(&q, op)
    };
    let (mut lo, mut hi) = (1e-6 * p.uav_mass, p.uav_mass);
    trim(lo)?;
    for _ in 0..40 {
        let mid = (lo * hi).sqrt();
        if trim(mid).is_some() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let mass: f64 = number_text::upper_limit(lo).parse().ok()?;
    trim(mass).map(|w| (mass, w))
}
