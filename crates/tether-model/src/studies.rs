//! Runs a case to its end and keeps the extremes a user compares integrators by: the top tension
//! and the UAV displacements u1, u2 (the benchmark, the accuracy tests and the work–precision
//! table of docs/integrators.md §1 share it).
//!
//! A study drives whole runs through the model switch, so it sits in the top layer, above
//! everything it runs; `tuav` (the work–precision command) uses it from here, as do this crate's
//! benchmark and accuracy test.

use crate::params::{OperatingPoint, Parameters};
use crate::signals::InputSignal;
use crate::signals::Inputs;
use crate::system::ModelError;
use crate::tether::build_simulation;

use crate::integrators::IntegrationStats;
use crate::numerics::math;

/// The range (min, max) of one output over a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

impl Range {
    fn empty() -> Self {
        Range {
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        }
    }

    fn add(&mut self, v: f64) {
        self.min = self.min.min(v);
        self.max = self.max.max(v);
    }

    /// The larger of |min − other.min| and |max − other.max|, relative to the largest magnitude
    /// of `other` (so a displacement extreme near zero is not divided by nearly nothing).
    pub fn deviation_from(&self, other: &Range) -> f64 {
        let scale = other.min.abs().max(other.max.abs());
        (self.min - other.min)
            .abs()
            .max((self.max - other.max).abs())
            / scale
    }
}

/// The extremes of a run sampled at its communication points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremes {
    /// Top tension (N).
    pub top_tension: Range,
    /// UAV displacement along the static top tangent, the paper's u1(l) (m).
    pub tangential: Range,
    /// UAV displacement along the static top normal, the paper's u2(l) (m).
    pub normal: Range,
}

impl Extremes {
    /// The largest relative deviation of any of the three ranges from `reference`'s, with the
    /// name of the output it occurs in.
    pub fn deviation_from(&self, reference: &Extremes) -> (f64, &'static str) {
        [
            (
                self.top_tension.deviation_from(&reference.top_tension),
                "top_tension",
            ),
            (
                self.tangential.deviation_from(&reference.tangential),
                "uav_tangential_displacement",
            ),
            (
                self.normal.deviation_from(&reference.normal),
                "uav_normal_displacement",
            ),
        ]
        .into_iter()
        .fold((0.0, ""), |a, b| if b.0 > a.0 { b } else { a })
    }
}

/// Builds the case, runs it from 0 to `t_end` with communication steps of `step` (constant inputs
/// at the operating point) and returns the extremes and the integrator's counters.
pub fn run_extremes(
    params: &Parameters,
    op: &OperatingPoint,
    t_end: f64,
    step: f64,
) -> Result<(Extremes, IntegrationStats), ModelError> {
    let mut sim = build_simulation(params, op, 0.0)?;
    let inputs = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        wind_direction: op.wind_direction,
        ..Default::default()
    });
    let mut extremes = Extremes {
        top_tension: Range::empty(),
        tangential: Range::empty(),
        normal: Range::empty(),
    };
    let steps = (t_end / step).round() as usize;
    for k in 0..=steps {
        if k > 0 {
            sim.advance(k as f64 * step, &inputs)?;
        }
        let out = sim.outputs(&inputs);
        extremes.top_tension.add(out.top_tension);
        extremes.tangential.add(out.uav_tangential_displacement);
        extremes.normal.add(out.uav_normal_displacement);
    }
    Ok((extremes, sim.stats()))
}

/// What a master reads at one communication point, for the pointwise comparison of the accuracy
/// contract (docs/model.md §7.15): top and bottom tension (N), the UAV position (m) and velocity
/// (m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time (s).
    pub time: f64,
    /// `top_tension`, `bottom_tension` (N).
    pub tensions: [f64; 2],
    /// `uav_x`, `uav_y` (m).
    pub position: [f64; 2],
    /// `uav_vx`, `uav_vy` (m/s).
    pub velocity: [f64; 2],
}

/// The pointwise deviation of a sampled run from a reference run at the same times: the largest
/// tension, position and velocity errors (absolute), and the reference's peak top tension and
/// peak UAV speed the contract measures them by.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointwiseError {
    /// Largest |ΔT| over both tensions and all samples (N).
    pub tension: f64,
    /// Time of the largest tension error (s).
    pub tension_time: f64,
    /// Largest |Δ(x, y)| of the UAV (m).
    pub position: f64,
    /// Largest |Δ(vx, vy)| of the UAV (m/s).
    pub velocity: f64,
    /// The reference's largest top tension (N).
    pub peak_tension: f64,
    /// The reference's largest UAV speed (m/s).
    pub peak_speed: f64,
}

impl PointwiseError {
    /// The tension error relative to the reference's peak top tension.
    pub fn relative_tension(&self) -> f64 {
        self.tension / self.peak_tension
    }

    /// `samples` against `reference` (the same times). Panics if the times differ.
    pub fn of(samples: &[Sample], reference: &[Sample]) -> Self {
        assert_eq!(samples.len(), reference.len(), "different sample counts");
        let mut e = PointwiseError {
            tension: 0.0,
            tension_time: 0.0,
            position: 0.0,
            velocity: 0.0,
            peak_tension: 0.0,
            peak_speed: 0.0,
        };
        for (a, r) in samples.iter().zip(reference) {
            assert!((a.time - r.time).abs() <= 1e-9 * r.time.abs().max(1.0));
            let dt = (a.tensions[0] - r.tensions[0])
                .abs()
                .max((a.tensions[1] - r.tensions[1]).abs());
            if dt > e.tension {
                (e.tension, e.tension_time) = (dt, r.time);
            }
            let dp = math::hypot(a.position[0] - r.position[0], a.position[1] - r.position[1]);
            let dv = math::hypot(a.velocity[0] - r.velocity[0], a.velocity[1] - r.velocity[1]);
            e.position = e.position.max(dp);
            e.velocity = e.velocity.max(dv);
            e.peak_tension = e.peak_tension.max(r.tensions[0].abs());
            e.peak_speed = e.peak_speed.max(math::hypot(r.velocity[0], r.velocity[1]));
        }
        e
    }
}

/// Builds the case, runs it from 0 to `t_end` with communication steps of `step` and the inputs
/// `inputs`, and samples what a master reads every `every` communication points (the first at 0).
pub fn run_sampled(
    params: &Parameters,
    op: &OperatingPoint,
    inputs: &dyn Fn(f64) -> InputSignal,
    t_end: f64,
    step: f64,
    every: usize,
) -> Result<(Vec<Sample>, IntegrationStats), ModelError> {
    let mut sim = build_simulation(params, op, 0.0)?;
    let steps = (t_end / step).round() as usize;
    let mut samples = Vec::with_capacity(steps / every.max(1) + 1);
    for k in 0..=steps {
        let t = k as f64 * step;
        let signal = inputs(t);
        if k > 0 {
            sim.advance(t, &inputs((k - 1) as f64 * step))?;
        }
        if k % every.max(1) == 0 {
            let o = sim.outputs(&signal);
            samples.push(Sample {
                time: t,
                tensions: [o.top_tension, o.bottom_tension],
                position: [o.uav_x, o.uav_y],
                velocity: [o.uav_vx, o.uav_vy],
            });
        }
    }
    Ok((samples, sim.stats()))
}

/// The constant inputs of the operating point `op`, as [`run_sampled`] takes them.
pub fn constant_inputs(op: &OperatingPoint) -> impl Fn(f64) -> InputSignal {
    let signal = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        wind_direction: op.wind_direction,
        ..Default::default()
    });
    move |_| signal
}
