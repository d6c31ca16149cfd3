//! Why a lumped configuration is refused, and what works instead (docs/model.md §6.3, §9.5): the
//! solver-step limit with the largest stable segment count, and the diagnosis of a static state
//! with the UAV on the ground (a discretization coarser than the suspended cable, or too little
//! lift) with a segment count, rotor speed or cable length that is verified or computed to work.

use super::forces::CableConstants;
use super::{fastest_rate, resolution};
use crate::numerics::math;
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

/// The segment shortening rate (m/s) at which the axial damping may cancel the static tension:
/// `lumped_axial_damping` is bounded by T·L0 / this (docs/model.md §6.2). Measured on the
/// suspended case, the integrators stall (the attempt budget runs out) where T·L0/c falls to
/// 1.2–1.8e-4 m/s, at 20 and 80 segments and at 100 times the modulus alike (the damping ratio
/// c/(L0 √(EA ρ)) at the failure differs by ten between those), and crawl just before (3.1e-4
/// m/s: 5 s of CPU for 10 s, against 3 ms at 3.1e-3 m/s); 1 mm/s leaves a factor of 6–8 (the
/// default c = 10 N·s of Table 1 suspended is 3e4 times below it).
pub(crate) const DAMPING_CANCEL_SPEED: f64 = 1e-3;

/// Refuses a `lumped_axial_damping` c beyond T·L0/[`DAMPING_CANCEL_SPEED`], T the static top
/// tension: the tension-only force EA ε + c l̇/L0, clamped at zero (§6.2), vanishes in a segment
/// shortening faster than T·L0/c, so with a huge c (1e9 N·s: 3e-7 m/s) every motion of the cable
/// switches its segments between carrying the tension and carrying nothing, a kink no step
/// follows (the first steps exhausted the attempt budget). The fix names the largest c allowed.
pub(super) fn check_axial_damping(
    p: &Parameters,
    c: &CableConstants,
    top_tension: f64,
) -> Result<(), ModelError> {
    let largest = top_tension * c.segment_length / DAMPING_CANCEL_SPEED;
    if p.lumped_axial_damping <= largest {
        return Ok(());
    }
    let fix = number_text::upper_limit(largest)
        .parse()
        .map(|v| vec![Fix::set(Setting::at_most("lumped_axial_damping", v))])
        .unwrap_or_default();
    Err(ModelError::Parameter(
        crate::params::ParamError::new(
            "lumped_axial_damping",
            p.lumped_axial_damping,
            format!(
                ">= 0 and <= {} N.s for this cable (static top tension T = {} N on segments of \
                 L0 = {} m: beyond T*L0/({} m/s) the damping cancels the tension of a segment \
                 shortening at {} mm/s, and the tension-only segments switch between taut and \
                 slack at every motion of the cable, which no integrator step follows)",
                number_text::upper_limit(largest),
                number_text::approx(top_tension),
                number_text::approx(c.segment_length),
                number_text::number(DAMPING_CANCEL_SPEED),
                number_text::number(1e3 * DAMPING_CANCEL_SPEED),
            ),
        )
        .with_fixes(fix),
    ))
}

/// Why the discrete statics put the UAV on the ground, and what works instead (docs/model.md
/// §6.3): either the segments are coarser than the suspended part of the cable (a finer
/// discretization hovers: the segment counts N·2, N·4, … up to the range's maximum are tried and
/// the first that hovers is named, with the solver step it needs), or the rotors cannot hold the
/// UAV up at any discretization (the rotor speed of the touch-down trim of the continuous cable,
/// docs/model.md §3.4, is named: the cable is then fully suspended).
///
/// `uav_y` is the height the statics found, `None` when they found no equilibrium at all (a UAV
/// whose net load points down, [`no_equilibrium`]).
pub(super) fn grounded_uav_message(
    p: &Parameters,
    op: &OperatingPoint,
    uav_y: Option<f64>,
) -> Refusal {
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
                number_text::approx(uav_y.unwrap_or(0.0)),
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
                     cable (cable_linear_density), a lighter UAV (uav_mass) or stronger rotors \
                     (lift_coefficient) are needed"
                ),
                heaviest_liftable_uav(p, op)
                    .map(|(mass, w)| {
                        Fix::all(vec![
                            Setting::at_most("uav_mass", mass),
                            Setting::at_least(ALL_ROTOR_SPEEDS, w),
                        ])
                    })
                    .into_iter()
                    .chain(smallest_lifting_coefficient(p, op).map(Fix::all))
                    .collect(),
            ),
        },
    };
    Refusal::new(
        format!(
            "the lumped statics put the UAV on the ground ({}) {}: the rotor speeds {} rad/s \
             cannot hold the UAV and cable up{cause}",
            uav_y.map_or(
                "no equilibrium with it in the air".to_string(),
                |y| format!("y = {} m", number_text::approx(y))
            ),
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

/// The refusal when the static solver finds no equilibrium (`why`, its own account): where no
/// equilibrium within the model can exist, the physical limit that is passed and its fixes, as the
/// statics would have named them: the UAV's net load (lift, drag, weight in the mean wind at the
/// reference height), which is the top tension of any static state, stretching the cable beyond
/// [`super::MAX_STRAIN`] (the strain refusal, [`crate::validity::check_static_strain`]); or a
/// UAV that does not carry its own weight ([`grounded_uav_message`]). Else the solver's account,
/// which names no setting (docs/model.md §6.3.2).
pub(super) fn no_equilibrium(p: &Parameters, op: &OperatingPoint, why: String) -> ModelError {
    let load = crate::loads::uav_loads(p, op.wind_speed, &op.rotor_speeds, [0.0, 0.0]).force;
    let tension = math::hypot(load[0], load[1]);
    if tension > super::MAX_STRAIN * p.axial_stiffness() {
        // the model's statics are what failed, so the rotor speed is the UAV-load estimate
        if let Err(e) = crate::validity::check_static_strain(
            p,
            op,
            tension,
            super::MAX_STRAIN,
            "lumped",
            &|| None,
            &|_| None,
        ) {
            return e;
        }
    }
    if load[1] <= 0.0 {
        return ModelError::Unphysical(grounded_uav_message(p, op, None));
    }
    ModelError::NoEquilibrium(why)
}

/// Bisection on a log scale between `holds`, where `test` holds, and `fails`, where it does not
/// (either may be the larger): the point nearest `fails` where it still holds, after 40 halvings
/// of the interval's logarithm.
fn log_bisection(mut holds: f64, mut fails: f64, test: impl Fn(f64) -> bool) -> f64 {
    for _ in 0..40 {
        let mid = (holds * fails).sqrt();
        if test(mid) {
            holds = mid;
        } else {
            fails = mid;
        }
    }
    holds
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
    let (lo, hi) = (1e-3 * p.cable_length, 0.99 * p.cable_length);
    if trim(hi).is_some() {
        return trim(hi).map(|w| (hi, w));
    }
    trim(lo)?;
    let lo = log_bisection(lo, hi, |length| trim(length).is_some());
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
    let (lo, hi) = (1e-6 * p.uav_mass, p.uav_mass);
    trim(lo)?;
    let lo = log_bisection(lo, hi, |mass| trim(mass).is_some());
    let mass: f64 = number_text::upper_limit(lo).parse().ok()?;
    trim(mass).map(|w| (mass, w))
}

/// The smallest lift coefficient k_1 (at least `p.lift_coefficient`, at most the range's 1 N·s²)
/// at which the touch-down trim speed lies in the declared rotor-speed range, with that speed, if
/// there is one: the fix when the rotors are what is too weak (k_1 = 1e-6 N·s² lifts 3.7 kg at
/// 3000 rad/s), where no lighter UAV may help (a 100 km or 1 kg/m cable). The lift is k_1 Ω²
/// (eq 16), so the trim falls as k_1 rises; bisection on a log scale, the coefficient printed
/// rounded up and the trim taken at it. A cable too heavy to hang within the strain bound at
/// that lift (1 kg/m: 1.96 MN on 200 m) also needs the modulus that carries the top tension,
/// the UAV's net load there, at half the bound, as the strain refusal would name it.
fn smallest_lifting_coefficient(p: &Parameters, op: &OperatingPoint) -> Option<Vec<Setting>> {
    let trim = |k: f64| {
        let q = Parameters {
            lift_coefficient: k,
            ..p.clone()
        };
        crate::statics::minimum_physical_rotor_speed(&q, op)
    };
    let most = crate::params::param_spec("lift_coefficient").map_or(1.0, |s| s.max);
    trim(most)?;
    let hi = log_bisection(most, p.lift_coefficient, |k| trim(k).is_some());
    let k: f64 = number_text::lower_limit(hi).parse().ok()?;
    let k = k.min(most);
    let w = trim(k)?;
    let mut settings = vec![
        Setting::at_least("lift_coefficient", k),
        Setting::at_least(ALL_ROTOR_SPEEDS, w),
    ];
    let lifted = Parameters {
        lift_coefficient: k,
        ..p.clone()
    };
    let load = crate::loads::uav_loads(&lifted, op.wind_speed, &[w; 4], [0.0, 0.0]).force;
    let allowed = crate::validity::SUGGESTION_STRAIN_FRACTION * super::MAX_STRAIN;
    if math::hypot(load[0], load[1]) > allowed * p.axial_stiffness() {
        let e = math::hypot(load[0], load[1]) / (allowed * p.cable_area());
        let e: f64 = number_text::lower_limit(e).parse().ok()?;
        let e_max =
            crate::params::param_spec("cable_elastic_modulus").map_or(f64::INFINITY, |s| s.max);
        if e > e_max {
            return None;
        }
        settings.push(Setting::at_least("cable_elastic_modulus", e));
    }
    Some(settings)
}
