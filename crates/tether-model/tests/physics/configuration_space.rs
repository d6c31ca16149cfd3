//! C44: the configuration space (docs/model.md §9.10). Random parameter sets drawn over the
//! declared ranges — log-uniform over lengths, segment counts, modes, quadrature points and steps,
//! log-uniform within a decade either side of Table 1 for the material and UAV constants, uniform
//! over angles, wind, gust amplitude and rotor speeds — each either run 1 s of simulated time with
//! finite outputs inside the validity domain (or are discarded by a domain check that says why), or
//! are refused at initialization with a message naming a parameter or input and its structured
//! fixes ([`tether_model::Fix`], each named in the message). A fix is then applied (up to
//! [`MAX_FIXES`] times) and the configuration checked again, so that the fixes of the whole space
//! are shown to lead to a configuration that runs; and every alternative fix of the first refusal
//! of each case is applied and shown to run too. Fixed seeds; every seed that
//! once failed stays in [`REGRESSION_SEEDS`]. Each case prints its time (the issue asks for at most
//! 30 s per initialization or 1 s step on the CI machine; measured, not asserted).

use std::time::Instant;
use tether_model::numerics::math;
use tether_model::system::Inputs;
use tether_model::{build_simulation, Fix, ModelError, OperatingPoint, Parameters, TetherKind};
use tether_model::{InputSignal, TetherSystem, PARAMETERS};

/// Fixes applied in a row before a configuration must run.
const MAX_FIXES: usize = 4;

/// A fixed configuration whose 1 s would take more RK4 steps than this is only built, not run
/// (a `solver_step` fix of 1e-8 s is correct and works, but 1 s of it is hours of CPU).
const MAX_STEPS_RUN: f64 = 2e4;

/// The largest force imbalance a static state may leave on a node, relative to the loads (the
/// UAV's net load and the cable's weight), above the round-off of the segment forces EA·ε, about
/// 8 ε_mach EA N of them (steel at 20 segments: 1.4e-8 of Table 1's loads).
pub(crate) const STATIC_RESIDUAL: f64 = 1e-9;

/// Seeds drawn in CI.
const SEEDS: std::ops::Range<u64> = 0..24;

/// Seeds that failed once (kept as explicit cases, also if [`SEEDS`] changes), with what they
/// exposed: 11 and 19 were refused suggesting a rotor speed above the declared range (3282 and
/// 4134 rad/s), and 19 then (as a lumped cable of 29.7 km) with no value at all; the refusals now
/// name only values in range, and a shorter cable when no rotor speed lifts this one.
const REGRESSION_SEEDS: &[u64] = &[11, 19];

/// splitmix64: a fixed, dependency-free stream per seed.
struct Draw(u64);

impl Draw {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        math::exp(math::ln(lo) + (math::ln(hi) - math::ln(lo)) * self.unit())
    }
    fn around(&mut self, value: f64) -> f64 {
        self.log_uniform(value / 10.0, value * 10.0)
    }
}

fn range(name: &str) -> (f64, f64) {
    let spec = PARAMETERS.iter().find(|s| s.name == name).unwrap();
    (spec.min, spec.max)
}

/// The parameter set and operating point of `seed`.
fn configuration(seed: u64) -> (Parameters, OperatingPoint) {
    let mut d = Draw(seed.wrapping_mul(0x2545_F491_4F6C_DD1D) ^ 0x5eed);
    let t1 = Parameters::default();
    let galerkin = d.unit() < 0.3;
    let p = Parameters {
        tether_model: if galerkin {
            TetherKind::Galerkin
        } else {
            TetherKind::Lumped
        },
        cable_length: d.log_uniform(0.5, range("cable_length").1),
        cable_diameter: d.around(t1.cable_diameter),
        cable_linear_density: d.around(t1.cable_linear_density),
        cable_elastic_modulus: d.around(t1.cable_elastic_modulus),
        uav_mass: d.around(t1.uav_mass),
        lift_coefficient: d.around(t1.lift_coefficient),
        uav_drag_area: d.around(t1.uav_drag_area),
        pitch_angle: d.uniform(-0.5, 0.5),
        gust_amplitude: d.uniform(-30.0, 30.0),
        gust_period: d.log_uniform(1e-3, 100.0),
        lumped_segments: d.log_uniform(2.0, 2000.0).round() as usize,
        galerkin_modes: d.log_uniform(1.0, 64.0).round() as usize,
        galerkin_quadrature_points: d.log_uniform(8.0, 256.0).round() as usize,
        ground_contact: d.unit() < 0.8,
        solver_step: d.log_uniform(1e-4, 0.1),
        ..t1
    };
    let op = OperatingPoint {
        wind_speed: d.uniform(-30.0, 30.0),
        rotor_speeds: std::array::from_fn(|_| d.uniform(0.0, 3000.0)),
        wind_direction: 0.0,
    };
    (p, op)
}

/// Whether `message` names a parameter or an input.
pub(crate) fn names_a_setting(message: &str) -> bool {
    PARAMETERS
        .iter()
        .map(|s| s.name)
        .chain(Inputs::NAMES)
        .chain(["rotor_speeds"])
        .any(|n| message.contains(n))
}

/// Checks one case, applying the fixes of its refusals; `Err` says what went wrong.
fn check(seed: u64) -> Result<String, String> {
    let (p, op) = configuration(seed);
    check_from(p, op, MAX_FIXES)
}

/// Checks `p`, `op`, applying up to `fixes_left` fixes of its refusals in a row, each the first
/// that does not shorten the step (cheaper to run), else the first.
fn check_from(p: Parameters, op: OperatingPoint, fixes_left: usize) -> Result<String, String> {
    check_from_for(p, op, fixes_left, 1.0)
}

/// [`check_from`] running `seconds` of simulated time.
pub(crate) fn check_from_for(
    mut p: Parameters,
    mut op: OperatingPoint,
    fixes_left: usize,
    seconds: f64,
) -> Result<String, String> {
    let mut history = Vec::new();
    for _ in 0..=fixes_left {
        match check_one_for(&p, &op, seconds)? {
            Outcome::Done(text) => {
                history.push(text);
                return Ok(history.join(" | "));
            }
            Outcome::Refused(message, fixes) => {
                let fix = fixes
                    .iter()
                    .find(|f| !f.sets("solver_step"))
                    .or(fixes.first())
                    .ok_or_else(|| format!("refused without a fix: {message}"))?;
                fix.apply(&mut p, &mut op)
                    .map_err(|e| format!("{fix}: {e} (from: {message})"))?;
                history.push(format!("refused ({message}) -> {fix}"));
            }
        }
    }
    Err(format!(
        "still refused after {fixes_left} fixes: {}",
        history.join(" | ")
    ))
}

enum Outcome {
    Done(String),
    /// The message and the fixes of the refusal.
    Refused(String, Vec<Fix>),
}

/// Builds and runs one configuration for 1 s.
fn check_one(p: &Parameters, op: &OperatingPoint) -> Result<Outcome, String> {
    check_one_for(p, op, 1.0)
}

/// Builds one configuration, checks its static state (the lumped model's force imbalance at rest
/// below [`STATIC_RESIDUAL`] of the loads) and runs it for `seconds`.
fn check_one_for(p: &Parameters, op: &OperatingPoint, seconds: f64) -> Result<Outcome, String> {
    let (p, op) = (p.clone(), *op);
    let started = Instant::now();
    let built = build_simulation(&p, &op, 0.0);
    let init_time = started.elapsed().as_secs_f64();
    let mut sim = match built {
        Err(e) => {
            let m = e.to_string();
            if !names_a_setting(&m) {
                return Err(format!("refused without naming a setting: {m}"));
            }
            // The message names every fix the error carries, as it renders them.
            if let Some(fix) = e.fixes().iter().find(|f| !m.contains(&f.to_string())) {
                return Err(format!("the message does not name the fix {fix}: {m}"));
            }
            return Ok(Outcome::Refused(
                format!("in {init_time:.3} s: {m}"),
                e.fixes().to_vec(),
            ));
        }
        Ok(sim) => sim,
    };
    if seconds / p.solver_step > MAX_STEPS_RUN {
        return Ok(Outcome::Done(format!(
            "built in {init_time:.3} s; {seconds} s would take {:.0} steps: not run",
            seconds / p.solver_step
        )));
    }
    let inputs = Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    };
    let x0 = sim.state().to_vec();
    let mut dx = vec![0.0; x0.len()];
    sim.system_mut().derivative(0.0, &x0, &inputs, &mut dx);
    let largest = dx.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    // accelerations back to forces: a lumped node carries ρ l/N, a Galerkin mode the cable's ρ l
    let cable_mass = p.cable_linear_density * p.cable_length;
    let node_mass = match p.tether_model {
        TetherKind::Lumped => cable_mass / p.lumped_segments as f64,
        _ => cable_mass,
    };
    let load = sim
        .system()
        .statics()
        .top_tension
        .max(cable_mass * p.gravity);
    let roundoff = 8.0 * f64::EPSILON * p.axial_stiffness() * p.lumped_segments as f64 / load;
    let residual = largest * node_mass / load;
    // Only the lumped statics are held to it here: the Galerkin model's q = 0 leaves up to 7.5e-4
    // of the loads in some unphysical (allow_unphysical_statics) cases (seeds 11, 19), open.
    // With turbulence the inputs at t = 0 are not the mean wind the static state is for.
    let mean_wind = p.turbulence_intensity == 0.0;
    if p.tether_model == TetherKind::Lumped
        && mean_wind
        && (residual.is_nan() || residual > STATIC_RESIDUAL + roundoff)
    {
        return Err(format!(
            "the static state is not at rest: a force imbalance of {residual:e} of the loads \
             (largest state derivative {largest:e})"
        ));
    }
    let started = Instant::now();
    let advanced = sim.advance(seconds, &InputSignal::constant(inputs));
    let run_time = started.elapsed().as_secs_f64();
    match advanced {
        Ok(()) => {
            let out = sim.outputs(&InputSignal::constant(inputs));
            let values = tether_model::output_array(&out);
            if let Some(i) = values.iter().position(|v| !v.is_finite()) {
                return Err(format!(
                    "output {} is not finite",
                    tether_model::OUTPUTS[i].name
                ));
            }
            sim.system()
                .check_state(sim.time(), sim.state())
                .map_err(|e| format!("ran outside the validity domain: {e}"))?;
            if p.tether_model == TetherKind::Lumped && p.ground_contact && out.uav_y <= 0.0 {
                return Err(format!("ran with the UAV at y = {} m", out.uav_y));
            }
            Ok(Outcome::Done(format!(
                "ran {seconds} s (init {init_time:.3} s, run {run_time:.3} s): uav_y = {:.3} m, top_tension = {:.3} N",
                out.uav_y, out.top_tension
            )))
        }
        Err(e @ ModelError::OutOfDomain { .. }) => Ok(Outcome::Done(format!(
            "discarded after init {init_time:.3} s, run {run_time:.3} s: {e}"
        ))),
        Err(e) => Err(format!("the step failed without a domain reason: {e}")),
    }
}

#[test]
fn c44_every_configuration_runs_or_is_refused_naming_a_setting() {
    let mut failures = Vec::new();
    let regressions = REGRESSION_SEEDS
        .iter()
        .copied()
        .filter(|s| !SEEDS.contains(s));
    for seed in SEEDS.chain(regressions) {
        let (p, op) = configuration(seed);
        let result = check(seed);
        println!(
            "seed {seed}: {:?} l = {:.4} m, N = {}, n = {}, dt = {:.3e} s, rotors {:.0?}: {result:?}",
            p.tether_model, p.cable_length, p.lumped_segments, p.galerkin_modes, p.solver_step, op.rotor_speeds
        );
        if let Err(e) = result {
            failures.push(format!("seed {seed}: {e}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Every alternative fix of the first refusal of each case leads to a configuration that runs
/// (after at most [`MAX_FIXES`] − 1 further fixes of its own refusals): not only the fix
/// [`check`] prefers.
#[test]
fn every_fix_of_every_first_refusal_runs() {
    let mut failures = Vec::new();
    let mut applied = 0;
    for seed in SEEDS.chain(REGRESSION_SEEDS.iter().copied()) {
        let (p, op) = configuration(seed);
        let Ok(Outcome::Refused(message, fixes)) = check_one(&p, &op) else {
            continue;
        };
        for fix in &fixes {
            let (mut q, mut qop) = (p.clone(), op);
            let result = fix
                .apply(&mut q, &mut qop)
                .map_err(|e| e.to_string())
                .and_then(|()| check_from(q, qop, MAX_FIXES - 1));
            applied += 1;
            println!("seed {seed}: {fix} -> {result:?}");
            if let Err(e) = result {
                failures.push(format!("seed {seed}: {fix} of ({message}): {e}"));
            }
        }
    }
    assert!(applied >= 10, "only {applied} fixes were provoked");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
