//! The validity domain shared by both tether models (docs/model.md §9.5–§9.8): what a configuration
//! must satisfy to be integrated, checked once at initialization with the same bounds a step
//! checks, and what every refusal suggests instead. Each bound is declared here once.
//!
//! * the RK4 stability limit of the solver step ([`check_solver_step`], the one place that turns a
//!   model's fastest rate into a step limit);
//! * the resolution of the gust by the solver step ([`check_gust_resolution`]);
//! * the resolution of time itself by `f64` ([`check_time_resolution`]);
//! * the static strain of the cable against the model's strain bound ([`check_static_strain`]).

use super::loads::uav_loads;
use super::params::{
    Fix, IntegratorKind, OperatingPoint, ParamError, Parameters, Refusal, Setting, ALL_ROTOR_SPEEDS,
};
use super::system::ModelError;
use crate::numerics::math;
use crate::numerics::RK4_STABILITY_LIMIT;
use number_text::{approx, lower_limit, number, upper_limit};

/// Fewest solver steps per gust period T (docs/model.md §9.6): the 1 − cos pulse of eq (26) is
/// sampled by RK4 at t, t + Δt/2, t + Δt, so a pulse of a few steps is aliased (a periodic gust's
/// response then depends on Δt) or falls between the samples (a single pulse is lost). With 20
/// steps a period RK4's phase and amplitude error of the forcing is below 1e-4.
pub const GUST_MIN_STEPS: f64 = 20.0;

/// The spacing of `f64` values at time t must stay below this fraction of the solver step
/// (docs/model.md §9.7); beyond it the internal times are rounded by more than 0.1 % of a step,
/// and near 1e17 s a step of 0.01 s does not advance time at all.
pub const TIME_RESOLUTION_FRACTION: f64 = 1e-3;

/// Refuses `solver_step` when `fastest_rate · solver_step` exceeds RK4's stability limit; the
/// error names, through `context`, the model quantity that sets the rate, and offers the largest
/// step that works (rounded down, so it is accepted) or the adaptive integrator.
pub fn check_solver_step(
    p: &Parameters,
    fastest_rate: f64,
    context: &str,
) -> Result<(), ModelError> {
    check_solver_step_or(p, fastest_rate, context, Vec::new())
}

/// [`check_solver_step`] offering `model_fixes` (what the model can change instead, e.g. fewer
/// segments) between the shorter step and the adaptive integrator.
pub fn check_solver_step_or(
    p: &Parameters,
    fastest_rate: f64,
    context: &str,
    model_fixes: Vec<Fix>,
) -> Result<(), ModelError> {
    let dt_max = max_solver_step(fastest_rate);
    if p.solver_step > dt_max {
        let mut fixes = vec![Fix::set(Setting::at_most("solver_step", dt_max))];
        fixes.extend(model_fixes);
        fixes.push(automatic_integrator("which has no stability limit"));
        return Err(ModelError::Parameter(
            ParamError::new(
                "solver_step",
                p.solver_step,
                format!(
                    "> 0 and <= {} {context} (RK4 stability: rate {} 1/s)",
                    upper_limit(dt_max),
                    approx(fastest_rate),
                ),
            )
            .with_fixes(fixes),
        ));
    }
    Ok(())
}

/// The fix `integrator = 0 (automatic)`: the adaptive integrator, which `why`.
pub fn automatic_integrator(why: &str) -> Fix {
    Fix::set(Setting::equal(
        "integrator",
        IntegratorKind::Automatic.value(),
    ))
    .because(format!("for the adaptive integrator, {why}"))
}

/// The largest stable RK4 step for a system whose fastest rate is `fastest_rate` (1/s).
pub fn max_solver_step(fastest_rate: f64) -> f64 {
    RK4_STABILITY_LIMIT / fastest_rate
}

/// RK4's stability limit on the negative real axis, h λ > −2.785 (the motor lag's eigenvalue
/// −1/τ is real; [`RK4_STABILITY_LIMIT`] is the imaginary axis' 2√2 for the cable's modes).
pub const RK4_REAL_AXIS_LIMIT: f64 = 2.78;

/// The largest stable RK4 step for a motor of time constant `tau` > 0 (s), docs/model.md §16.8.
pub fn max_motor_step(tau: f64) -> f64 {
    RK4_REAL_AXIS_LIMIT * tau
}

/// Refuses, with the fixed-step RK4, a `solver_step` beyond the stability of the motors' lag
/// (docs/model.md §16.8): the motor speeds are states wherever τ > 0 (rigid body and point mass
/// alike), and RK4 at h > 2.78 τ makes them grow without bound. The adaptive integrators choose
/// their own step.
pub fn check_motor_step(p: &Parameters) -> Result<(), ModelError> {
    let tau = p.motor_time_constant;
    if p.integrator != IntegratorKind::Rk4 || tau <= 0.0 || p.solver_step <= max_motor_step(tau) {
        return Ok(());
    }
    let dt_max = max_motor_step(tau);
    Err(ModelError::Parameter(
        ParamError::new(
            "solver_step",
            p.solver_step,
            format!(
                "> 0 and <= {} for motor_time_constant = {} s with integrator = rk4 (RK4 \
                 stability of the motor lag: {RK4_REAL_AXIS_LIMIT} tau)",
                upper_limit(dt_max),
                number(tau)
            ),
        )
        .with_fixes(vec![
            Fix::set(Setting::at_most("solver_step", dt_max)),
            Fix::set(Setting::at_least(
                "motor_time_constant",
                p.solver_step / RK4_REAL_AXIS_LIMIT,
            )),
            automatic_integrator("which has no stability limit"),
        ]),
    ))
}

/// Refuses a gust whose period is shorter than [`GUST_MIN_STEPS`] solver steps of RK4 (a gust of
/// zero amplitude is never refused). The adaptive integrators are not held to it: `solver_step` is
/// only their first step, and their steps stay within 1/[`GUST_MIN_STEPS`] of the gust period
/// while it blows (docs/model.md §7.9). Checked at initialization and whenever a tunable gust
/// parameter changes during the run.
pub fn check_gust_resolution(p: &Parameters) -> Result<(), ModelError> {
    if p.integrator != IntegratorKind::Rk4 {
        return check_adaptive_gust(p);
    }
    let shortest = GUST_MIN_STEPS * p.solver_step;
    if p.gust_amplitude != 0.0 && p.gust_period < shortest {
        return Err(ModelError::Parameter(
            ParamError::new(
                "gust_period",
                p.gust_period,
                format!(
                    ">= {} s for solver_step = {} s (at least {} solver steps per gust period, or \
                     the pulse is lost between the steps)",
                    lower_limit(shortest),
                    number(p.solver_step),
                    GUST_MIN_STEPS,
                ),
            )
            .with_fixes(vec![
                Fix::set(Setting::at_least("gust_period", shortest)),
                Fix::set(Setting::at_most(
                    "solver_step",
                    p.gust_period / GUST_MIN_STEPS,
                )),
                automatic_integrator("which resolves the gust itself"),
            ]),
        ));
    }
    Ok(())
}

/// The shortest gust period the adaptive integrators accept (s). Their steps stay within
/// 1/[`GUST_MIN_STEPS`] of the period while the gust blows, for ever with a periodic one: a
/// period of 1e-9 s would take 2e10 steps per simulated second (an fmi2DoStep that never
/// returns). 1 ms keeps a periodic gust at 20 000 steps per second, the cost of RK4 at 5e-5 s,
/// like the shortest `turbulence_sample_period`.
pub const ADAPTIVE_SHORTEST_GUST: f64 = 1e-3;

/// The gust bound of the adaptive integrators ([`ADAPTIVE_SHORTEST_GUST`]).
fn check_adaptive_gust(p: &Parameters) -> Result<(), ModelError> {
    if p.gust_amplitude != 0.0 && p.gust_period < ADAPTIVE_SHORTEST_GUST {
        return Err(ModelError::Parameter(
            ParamError::new(
                "gust_period",
                p.gust_period,
                format!(
                    ">= {} s with the adaptive integrators (their steps stay within 1/{} of the \
                     gust period while it blows, docs/model.md §7.9)",
                    number(ADAPTIVE_SHORTEST_GUST),
                    GUST_MIN_STEPS,
                ),
            )
            .with_fixes(vec![
                Fix::set(Setting::at_least("gust_period", ADAPTIVE_SHORTEST_GUST)),
                Fix::set(Setting::equal("gust_amplitude", 0.0)),
            ]),
        ));
    }
    Ok(())
}

/// Spacing of the `f64` values at `t` (one unit in the last place of |t|).
fn spacing_at(t: f64) -> f64 {
    let a = t.abs();
    f64::from_bits(a.to_bits() + 1) - a
}

/// The largest |t| at which the `f64` spacing is still within [`TIME_RESOLUTION_FRACTION`] of
/// `solver_step` (a power of two times the fraction of the step).
pub fn latest_resolved_time(solver_step: f64) -> f64 {
    let mut t = 1.0_f64;
    while spacing_at(2.0 * t) <= TIME_RESOLUTION_FRACTION * solver_step {
        t *= 2.0;
    }
    t
}

/// Refuses a time at which `f64` cannot resolve the solver step (docs/model.md §9.7).
pub fn check_time_resolution(t: f64, solver_step: f64) -> Result<(), ModelError> {
    if !t.is_finite() || spacing_at(t) > TIME_RESOLUTION_FRACTION * solver_step {
        return Err(ModelError::BadState(format!(
            "time t = {} s cannot resolve solver_step = {} s: consecutive doubles are {} s apart \
             there (the bound is {} of the step); keep |t| <= {} s, e.g. start at 0",
            number(t),
            number(solver_step),
            approx(spacing_at(t)),
            number(TIME_RESOLUTION_FRACTION),
            upper_limit(latest_resolved_time(solver_step))
        )));
    }
    Ok(())
}

/// The most turbulence samples (per channel, times the channels) a run may need from its start:
/// the turbulence is generated from the start of its grid at the start time t_0 (docs/model.md
/// §14.3), so reaching a time t costs (t − t_0) / Δ samples of every channel once. 1e8 is a few
/// seconds of CPU.
pub const MAX_TURBULENCE_CHANNEL_SAMPLES: f64 = 1e8;

/// The longest elapsed time t − t_0 the turbulence of `p` can reach within
/// [`MAX_TURBULENCE_CHANNEL_SAMPLES`] (infinite when the turbulence is off): 8.3 days at the
/// default 0.05 s and 7 channels.
pub fn turbulence_horizon(p: &Parameters) -> f64 {
    if p.turbulence_intensity.is_nan() || p.turbulence_intensity <= 0.0 {
        return f64::INFINITY;
    }
    let channels =
        crate::wind::turbulence::channel_count(p.cable_length, p.turbulence_length_scale);
    MAX_TURBULENCE_CHANNEL_SAMPLES / channels as f64 * p.turbulence_sample_period
}

/// Refuses an elapsed time `t` (since the start) beyond [`turbulence_horizon`], naming the fixes.
pub fn check_turbulence_horizon(t: f64, p: &Parameters) -> Result<(), ModelError> {
    let horizon = turbulence_horizon(p);
    if t.abs() <= horizon {
        return Ok(());
    }
    Err(ModelError::BadState(format!(
        "{} s after the start is beyond the turbulence's horizon of {} s: the turbulence is \
         generated from the start time in samples of turbulence_sample_period = {} s on {} \
         heights, at most {} samples in all; keep a run within {} s, or raise \
         turbulence_sample_period, or set turbulence_intensity = 0",
        number(t),
        approx(horizon),
        number(p.turbulence_sample_period),
        crate::wind::turbulence::channel_count(p.cable_length, p.turbulence_length_scale),
        approx(MAX_TURBULENCE_CHANNEL_SAMPLES),
        upper_limit(horizon)
    )))
}

/// The fraction of a model's strain bound the suggested rotor speed aims at, so that the static
/// state has room for the dynamics (the bound is checked during the steps too).
pub(crate) const SUGGESTION_STRAIN_FRACTION: f64 = 0.5;

/// A stiffer or a thicker cable that carries `tension` at half of `strain_bound`
/// ([`SUGGESTION_STRAIN_FRACTION`]): the modulus if its declared range has it, else (with
/// `thicker`) the diameter at this modulus; `None` if neither does. A thicker cable takes more
/// drag, so the diameter is offered only for a tension the cable's drag does not make.
pub(crate) fn stiffer_cable(
    p: &Parameters,
    tension: f64,
    strain_bound: f64,
    thicker: bool,
) -> Option<Fix> {
    let half = number(100.0 * SUGGESTION_STRAIN_FRACTION * strain_bound);
    let e = tension / (SUGGESTION_STRAIN_FRACTION * strain_bound * p.cable_area());
    let e_max = crate::params::param_spec("cable_elastic_modulus").map_or(f64::INFINITY, |s| s.max);
    let d = (4.0 * tension
        / (SUGGESTION_STRAIN_FRACTION
            * strain_bound
            * p.cable_elastic_modulus
            * std::f64::consts::PI))
        .sqrt();
    let d_max = crate::params::param_spec("cable_diameter").map_or(f64::INFINITY, |s| s.max);
    if e <= e_max {
        Some(Setting::at_least("cable_elastic_modulus", e))
    } else if thicker && d <= d_max {
        Some(Setting::at_least("cable_diameter", d))
    } else {
        None
    }
    .map(|s| Fix::set(s).because(format!("(a static strain of {half} %, half the bound)")))
}

/// Refuses a static state whose top tension `top_tension` stretches the cable by more than
/// `strain_bound` (the bound the model checks during a step), naming the cause and a rotor speed
/// that keeps the static strain at half the bound, with the speed at which it reaches the bound
/// (docs/model.md §9.5; both checked by C149). `physical_from` gives, only when the strain is
/// exceeded, the equal rotor speed below which the model's static state is unphysical (infinite
/// when none in range is physical; `None` when every speed is, as with the ground).
/// `tension_at` gives the model's own static top tension at four equal rotor speeds (`None` where
/// it has no static state): the speeds found from the UAV's loads alone are checked on it and,
/// where the cable's own drag and weight make them wrong (a strongly sheared wind), searched
/// again on it, so that the numbers the message names come true.
pub fn check_static_strain(
    p: &Parameters,
    op: &OperatingPoint,
    top_tension: f64,
    strain_bound: f64,
    model: &str,
    physical_from: &dyn Fn() -> Option<f64>,
    tension_at: &dyn Fn(f64) -> Option<f64>,
) -> Result<(), ModelError> {
    let ea = p.axial_stiffness();
    let strain = top_tension / ea;
    if strain <= strain_bound {
        return Ok(());
    }
    let target = SUGGESTION_STRAIN_FRACTION * strain_bound * ea;
    let half = number(100.0 * SUGGESTION_STRAIN_FRACTION * strain_bound);
    let stiffer = stiffer_cable(p, top_tension, strain_bound, true);
    let slower = largest_rotor_speed_for_tension(p, op, target)
        .and_then(|w| model_rotor_speed_for_tension(op, w, target, tension_at));
    let (cause, mut fixes) = match slower {
        Some(w) => {
            // The speed at which the static strain reaches the bound itself, so that the message
            // says what the suggested speed leaves for the dynamics.
            let limit = largest_rotor_speed_for_tension(p, op, strain_bound * ea)
                .and_then(|l| model_rotor_speed_for_tension(op, l, strain_bound * ea, tension_at))
                .unwrap_or(w)
                .max(w);
            let slower = Fix::set(Setting::at_most(ALL_ROTOR_SPEEDS, w)).because(format!(
                "(a static strain of {half} %, half the bound, leaving room for the dynamics; \
                 the static strain reaches the bound at {} rad/s)",
                approx(limit)
            ));
            // A model without ground (Galerkin) refuses a slower rotor below its touch-down trim
            // as unphysical, so the stiffer cable comes first there.
            let grounded = physical_from().is_some_and(|trim| trim > w);
            let fixes = if grounded {
                stiffer.into_iter().chain([slower]).collect()
            } else {
                [Some(slower), stiffer].into_iter().flatten().collect()
            };
            ("", fixes)
        }
        None => (
            ", and no rotor speed brings it under the bound (the UAV's weight and drag, or the \
             cable's own weight and drag in the wind, exceed it)",
            stiffer.into_iter().collect::<Vec<_>>(),
        ),
    };
    fixes.dedup();
    Err(ModelError::Unphysical(Refusal::new(
        format!(
            "the static top tension {} N stretches the cable (EA = {} N) by {} %, beyond the \
             {model} model's validity bound of {} % strain (the rotor speeds {} rad/s lift far \
             more than the UAV and cable weigh){cause}",
            approx(top_tension),
            approx(ea),
            approx(100.0 * strain),
            number(100.0 * strain_bound),
            speeds_text(&op.rotor_speeds)
        ),
        fixes,
    )))
}

/// The largest equal rotor speed at most `estimate` (the UAV-load estimate of
/// [`largest_rotor_speed_for_tension`]) at which the model's static top tension (`tension_at`) is
/// at most `tension`: `estimate` itself when the model confirms it, else a bisection on the
/// model's statics between the smallest-load speed and `estimate`; `None` when even that speed
/// leaves the tension above `tension`. A speed without a static state (`None` from
/// `tension_at`, the Galerkin model below its touch-down trim) counts as within the tension: the
/// refusal orders the fixes for that case ([`check_static_strain`]); a model that has no fix
/// there (the lumped UAV on the ground) answers an infinite tension.
fn model_rotor_speed_for_tension(
    op: &OperatingPoint,
    estimate: f64,
    tension: f64,
    tension_at: &dyn Fn(f64) -> Option<f64>,
) -> Option<f64> {
    let within = |w: f64| tension_at(w).map_or(true, |t| t <= tension);
    if within(estimate) {
        return Some(estimate);
    }
    // the bisection's lower end: the smallest load of the UAV below the estimate, where the cable
    // carries the least
    let mut lo = 0.0;
    if !within(lo) {
        let top = op.rotor_speeds.iter().fold(0.0_f64, |a, &b| a.max(b));
        lo = (1..=20)
            .map(|i| estimate.min(top) * i as f64 / 20.0)
            .find(|&w| within(w))?;
    }
    let mut hi = estimate;
    // 40 halvings: 1e-12 of the bracket, far below the three digits a message prints
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if within(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}

/// Four rotor speeds for a message: `[482, 482, 482, 482]`.
pub fn speeds_text(speeds: &[f64; 4]) -> String {
    let items: Vec<String> = speeds.iter().map(|&w| approx(w)).collect();
    format!("[{}]", items.join(", "))
}

/// The largest equal rotor speed at which the UAV's net static load (lift, drag in the mean wind,
/// weight) is at most `tension` in magnitude: the top tension of a cable at rest. `None` when even
/// the rotors at rest exceed it.
fn largest_rotor_speed_for_tension(
    p: &Parameters,
    op: &OperatingPoint,
    tension: f64,
) -> Option<f64> {
    let load = |w: f64| {
        let f = uav_loads(p, op.wind_speed, &[w; 4], [0.0, 0.0]).force;
        math::hypot(f[0], f[1])
    };
    // The load first falls (lift cancels weight) and then grows with Ω², so start the search at
    // the speed of the smallest load.
    let mut hi = op.rotor_speeds.iter().fold(0.0_f64, |a, &b| a.max(b));
    let hover = (0..=200)
        .map(|i| hi * i as f64 / 200.0)
        .min_by(|a, b| load(*a).total_cmp(&load(*b)))?;
    if load(hover) > tension {
        return None;
    }
    let mut lo = hover;
    if load(hi) <= tension {
        return Some(hi);
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if load(mid) <= tension {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fix renders as the messages always wrote it (`set NAME OP VALUE UNIT`, settings of one fix
    /// joined by `and`, alternatives by `, or`); bounds are rounded to the printed digits on the
    /// side that works, and the value applied is the value printed.
    #[test]
    fn fixes_render_as_english_and_apply_what_they_print() {
        let fixes = [
            Fix::all(vec![
                Setting::equal("lumped_segments", 160.0),
                Setting::at_most("solver_step", 5.0049e-4),
            ]),
            Fix::set(Setting::at_least(ALL_ROTOR_SPEEDS, 548.12)),
            Fix::set(Setting::equal("tether_model", 1.0)).because("(the ground carries it)"),
            Fix::set(Setting::equal("ground_contact", 1.0)),
        ];
        assert_eq!(
            crate::params::fixes_text(&fixes),
            "set lumped_segments = 160 and solver_step <= 0.0005004 s, or set rotor_speeds >= \
             548.2 rad/s each, or set tether_model = 1 (lumped) (the ground carries it), or set \
             ground_contact = true"
        );
        assert_eq!(fixes[2].settings[0].value_text(), "lumped");
        let (mut p, mut op) = (Parameters::default(), OperatingPoint::default());
        for fix in &fixes {
            fix.apply(&mut p, &mut op).unwrap();
        }
        assert_eq!((p.lumped_segments, p.solver_step), (160, 0.0005004));
        assert_eq!(op.rotor_speeds, [548.2; 4]);
        assert!(fixes[1].sets("rotor_speed_3") && !fixes[1].sets("wind_speed"));
        let out_of_range = Fix::set(Setting::equal("lumped_segments", 1.0));
        assert_eq!(
            out_of_range.apply(&mut p, &mut op).unwrap_err().name,
            "lumped_segments"
        );
    }

    #[test]
    fn time_resolution_bound_matches_its_definition() {
        let dt = 0.0025;
        let t = latest_resolved_time(dt);
        assert!(check_time_resolution(t, dt).is_ok());
        assert!(check_time_resolution(4.0 * t, dt).is_err());
        assert!(check_time_resolution(1e17, dt).is_err());
        assert!(check_time_resolution(1e9, dt).is_ok());
    }

    /// The gust bound holds RK4's fixed step only; the adaptive integrators need no solver_step
    /// for it (a 10 s first step is fine) and refuse only a gust under 1 ms [C68].
    #[test]
    fn gust_resolution_binds_rk4_and_the_adaptive_floor_binds_the_others() {
        let gusty = |integrator, solver_step, gust_period| Parameters {
            integrator,
            solver_step,
            gust_period,
            gust_amplitude: 6.0,
            ..Parameters::default()
        };
        let rk4 = check_gust_resolution(&gusty(IntegratorKind::Rk4, 10.0, 6.0)).unwrap_err();
        assert!(
            rk4.to_string().contains("set integrator = 0 (automatic)"),
            "{rk4}"
        );
        assert!(rk4
            .fixes()
            .contains(&automatic_integrator("which resolves the gust itself")));
        for adaptive in [
            IntegratorKind::Automatic,
            IntegratorKind::Dopri5,
            IntegratorKind::TrBdf2,
            IntegratorKind::Esdirk,
            IntegratorKind::Bdf2,
        ] {
            assert!(check_gust_resolution(&gusty(adaptive, 10.0, 6.0)).is_ok());
            assert!(check_gust_resolution(&gusty(adaptive, 2.5e-3, 1e-3)).is_ok());
            let e = check_gust_resolution(&gusty(adaptive, 2.5e-3, 0.999e-3)).unwrap_err();
            let fix = Fix::set(Setting::at_least("gust_period", 1e-3));
            assert!(e.fixes().contains(&fix), "{e}");
            assert!(e.to_string().contains("set gust_period >= 0.001 s"), "{e}");
        }
    }

    #[test]
    fn suggested_rotor_speed_meets_the_tension() {
        let p = Parameters::default();
        let op = OperatingPoint {
            wind_speed: 5.0,
            rotor_speeds: [1e5; 4],
            wind_direction: 0.0,
        };
        let target = 0.5 * 0.5 * p.axial_stiffness();
        let w = largest_rotor_speed_for_tension(&p, &op, target).unwrap();
        let f = uav_loads(&p, 5.0, &[w; 4], [0.0, 0.0]).force;
        assert!(
            (math::hypot(f[0], f[1]) - target).abs() < 1e-6 * target,
            "{w}"
        );
    }
}

#[cfg(test)]
mod turbulence_horizon_tests {
    use super::*;
    use crate::params::Preset;
    use crate::tether::build_simulation;

    /// docs/model.md §14.3: with turbulence on, a start at 1e9 s initializes (the grid starts
    /// there, C95) and a state or a step more than the horizon after the start is refused naming
    /// its fixes; one within it runs; without turbulence there is no horizon.
    #[test]
    fn a_run_longer_than_the_turbulence_horizon_is_refused_and_a_late_start_runs() {
        let (mut p, op) = Preset::Suspended.build();
        let mut calm = build_simulation(&p, &op, 0.0).expect("no turbulence");
        let state = calm.state().to_vec();
        assert!(
            calm.set_state(1e9, &state).is_ok(),
            "no turbulence, no horizon"
        );
        p.turbulence_intensity = 0.1;
        let horizon = turbulence_horizon(&p);
        let channels =
            crate::wind::turbulence::channel_count(p.cable_length, p.turbulence_length_scale);
        assert_eq!(
            horizon,
            MAX_TURBULENCE_CHANNEL_SAMPLES / channels as f64 * p.turbulence_sample_period
        );
        assert!(horizon > 86_400.0, "a day at the defaults: {horizon}");
        let mut late = build_simulation(&p, &op, 1e9).expect("a late start runs");
        let err = late
            .set_state(1e9 + 2.0 * horizon, &state)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("horizon") && err.contains("turbulence_sample_period"),
            "{err}"
        );
        late.set_state(1e9 + 1.0, &state).unwrap();
        assert_eq!(late.time(), 1e9 + 1.0);
    }
}
