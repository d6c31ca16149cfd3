//! How long a step the adaptive integrators may take through the prescribed forcing
//! (docs/model.md §7.9). Error control sees only the stages it evaluates: a gust that starts and
//! ends between two stages of one long step, as after a long rest, is never seen. So a step stops
//! where the gust starts, stays within 1/[`GUST_MIN_STEPS`] of the gust period while it blows (the
//! resolution RK4 is asked for, docs/model.md §9), and within one sample period of the turbulence
//! (docs/model.md §14.3), whose samples it would otherwise step over.

use crate::params::{GustMode, Parameters};
use crate::validity::GUST_MIN_STEPS;

/// The step `h` proposed at time `t`, shortened where the forcing needs it.
pub(crate) fn forcing_step_limit(p: &Parameters, t: f64, h: f64) -> f64 {
    let mut h = h;
    if p.gust_amplitude != 0.0 && p.gust_period > 0.0 {
        let start = p.gust_start;
        let end = match p.gust_mode {
            GustMode::Single => start + p.gust_period,
            GustMode::Periodic => f64::INFINITY,
        };
        // closer than this to the start counts as at it: no sliver of a step
        let at_start = 1e-9 * p.gust_period;
        if t < start - at_start {
            h = h.min(start - t);
        }
        if t + h > start && t < end {
            h = h.min(p.gust_period / GUST_MIN_STEPS);
        }
    }
    if p.turbulence_intensity > 0.0 {
        h = h.min(p.turbulence_sample_period);
    }
    h
}

/// Whether the gust blows somewhere in (`t0`, `t1`) (docs/model.md §7.9): its forcing changes
/// there at the rate of the gust period, not of the solution.
pub(crate) fn gust_blows(p: &Parameters, t0: f64, t1: f64) -> bool {
    if p.gust_amplitude == 0.0 || p.gust_period <= 0.0 {
        return false;
    }
    let end = match p.gust_mode {
        GustMode::Single => p.gust_start + p.gust_period,
        GustMode::Periodic => f64::INFINITY,
    };
    t1 > p.gust_start && t0 < end
}

/// Under the accuracy contract (docs/model.md §7.15): the step `h` at time `t` shortened to end on
/// the next turbulence sample, the grid t_k = `origin` + k·`turbulence_sample_period` the field
/// is linear between (§14.3). The wind has a kink at every sample; a step across one is not what
/// its error estimate assumes, and the tension under 15 % turbulence was 1.1 % of its peak off
/// at the default tolerance. A sample closer than 1e-9 of the period, or than a few units of the
/// time's last place, counts as reached: late in absolute time (1.2e-7 s resolution at 1e9 s) a
/// step that lands on a sample lands only as near as the time resolves, and what was left was
/// taken as a sliver of a step, again and again (a turbulent run started at 1e9 s failed after
/// 40 000 such attempts).
pub(crate) fn turbulence_landing(p: &Parameters, origin: f64, t: f64, h: f64) -> f64 {
    if p.turbulence_intensity <= 0.0 {
        return h;
    }
    let dt = p.turbulence_sample_period;
    let elapsed = t - origin;
    let resolution = 4.0 * f64::EPSILON * t.abs().max(origin.abs());
    let mut next = ((elapsed / dt).floor() + 1.0) * dt;
    if next - elapsed <= 1e-9 * dt + resolution {
        next += dt;
    }
    h.min(next - elapsed)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gusty() -> Parameters {
        Parameters {
            gust_start: 10.0,
            gust_period: 1.0,
            gust_amplitude: 5.0,
            ..Parameters::default()
        }
    }

    #[test]
    fn a_step_stops_at_the_gust_and_resolves_it() {
        let p = gusty();
        assert_eq!(forcing_step_limit(&p, 0.0, 100.0), 10.0);
        assert_eq!(forcing_step_limit(&p, 0.0, 3.0), 3.0);
        assert_eq!(forcing_step_limit(&p, 10.0, 3.0), 1.0 / GUST_MIN_STEPS);
        assert_eq!(forcing_step_limit(&p, 10.5, 3.0), 1.0 / GUST_MIN_STEPS);
        // after a single gust the step is free again; a periodic one keeps it short
        assert_eq!(forcing_step_limit(&p, 11.0, 3.0), 3.0);
        let periodic = Parameters {
            gust_mode: GustMode::Periodic,
            ..gusty()
        };
        assert_eq!(
            forcing_step_limit(&periodic, 50.0, 3.0),
            1.0 / GUST_MIN_STEPS
        );
        let calm = Parameters {
            gust_amplitude: 0.0,
            ..gusty()
        };
        assert_eq!(forcing_step_limit(&calm, 0.0, 100.0), 100.0);
    }

    #[test]
    fn under_the_contract_steps_end_on_the_turbulence_samples() {
        let p = Parameters {
            gust_amplitude: 0.0,
            turbulence_intensity: 0.1,
            turbulence_sample_period: 0.05,
            ..Parameters::default()
        };
        let near = |a: f64, b: f64| (a - b).abs() < 1e-12;
        assert!(near(turbulence_landing(&p, 1.0, 3.01, 1.0), 0.04));
        assert!(near(turbulence_landing(&p, 1.0, 3.0, 1.0), 0.05));
        // at a sample to rounding: the next one, no sliver
        assert!(near(turbulence_landing(&p, 1.0, 3.0 - 1e-13, 1.0), 0.05));
        assert_eq!(turbulence_landing(&p, 1.0, 3.01, 0.01), 0.01);
        let calm = Parameters {
            turbulence_intensity: 0.0,
            ..p
        };
        assert_eq!(turbulence_landing(&calm, 1.0, 3.01, 1.0), 1.0);
    }

    #[test]
    fn turbulence_samples_are_not_stepped_over() {
        let p = Parameters {
            gust_amplitude: 0.0,
            turbulence_intensity: 0.1,
            turbulence_sample_period: 0.05,
            ..Parameters::default()
        };
        assert_eq!(forcing_step_limit(&p, 3.0, 1.0), 0.05);
    }
}
