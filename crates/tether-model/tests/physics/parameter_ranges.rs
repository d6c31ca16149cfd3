//! C154–C156: the configuration space derived from the variable table (docs/model.md §9.10,
//! Appendix A.15), not from a hand list: every parameter of [`PARAMETERS`] over its declared
//! range (log-spaced where the range spans decades, both ends included, an exclusive end replaced
//! by a point just inside it), and pairs of extremes drawn by seeded streams, for both tether
//! models (the suspended case, so the Galerkin model starts physical). Each case runs 10 s
//! ([`super::configuration_space::check_from_for`]: a lumped static state balanced to 1e-9 of the
//! loads, a run that finishes inside the validity domain) or is refused naming a setting with
//! fixes that then work. Each case runs under a watchdog: over 100 times its expected time it
//! fails, printing its configuration (CPU time, so that a loaded machine does not trip it, with a
//! wall-clock backstop for a case that waits); planted hangs show the watchdog catches both. Cases that
//! ever failed stay in [`REGRESSIONS`].

use super::configuration_space::check_from_for;
use std::sync::mpsc;
use std::time::{Duration, Instant};
use tether_model::numerics::math;
use tether_model::{OperatingPoint, ParamKind, Parameters, Preset, TetherKind, PARAMETERS};

/// Simulated time of each case (s).
const RUN: f64 = 10.0;

/// Fixes applied in a row before a case must run.
const FIXES: usize = 4;

/// The seeds of the pairs of extremes in CI; one more seed, from the clock, is printed.
const SEEDS: &[u64] = &[1, 2];

/// Pairs of extremes per seed.
const PAIRS: usize = 6;

/// The watchdog's factor over a case's expected time, and its floor (s).
const WATCHDOG_FACTOR: f64 = 100.0;
const WATCHDOG_FLOOR: f64 = 20.0;

/// Cases that once failed (parameter = value pairs on the suspended case, model): kept for ever.
/// The issue's reproductions are kept by C146–C152 too.
const REGRESSIONS: &[(&[(&str, f64)], TetherKind)] = &[
    // refused without a fix: the anchor's segment stretched 55 % by a soft cable's tangential
    // drag, which the UAV's load (the strain check's top tension) leaves out: now a stiffer cable
    (
        &[
            ("cable_tangential_drag_coefficient", 10.0),
            ("cable_elastic_modulus", 1e7),
        ],
        TetherKind::Lumped,
    ),
    // refused without a fix: the Galerkin statics' tension vanished (now the trim or lumped)
    (&[("cable_linear_density", 1e3)], TetherKind::Galerkin),
    (
        &[("lumped_axial_damping", 1e9), ("cable_linear_density", 1e3)],
        TetherKind::Galerkin,
    ),
    // refused without a fix: a UAV of 1000 kg no rotor speed lifts (now the heaviest that is)
    (&[("uav_mass", 1e3)], TetherKind::Lumped),
    // a strain fix out of range (E > 1e13 Pa for a 1 µm cable): now a thicker cable
    (&[("cable_diameter", 1e-6)], TetherKind::Lumped),
    (&[("cable_diameter", 1e-6)], TetherKind::Galerkin),
    // the strain fix cycled with the Galerkin unphysical refusal: now the stiffer cable first
    (&[("cable_elastic_modulus", 1e7)], TetherKind::Galerkin),
    (&[("cable_elastic_modulus", 2e11)], TetherKind::Lumped),
    (&[("wind_shear_exponent", 0.17)], TetherKind::Lumped),
    (&[("cable_diameter", 0.08)], TetherKind::Lumped),
    // C211: a 1 m thick cable found no equilibrium (now the homotopy from a soft cable in wind)
    (&[("cable_diameter", 1.0)], TetherKind::Lumped),
    // C212: rotors too weak for any UAV, refused without a fix (now the lift coefficient)
    (
        &[("lift_coefficient", 1e-6), ("cable_length", 1e5)],
        TetherKind::Lumped,
    ),
    (
        &[("lift_coefficient", 1e-6), ("cable_linear_density", 1e3)],
        TetherKind::Galerkin,
    ),
    (
        &[("lift_coefficient", 1e-6), ("uav_drag_area", 100.0)],
        TetherKind::Lumped,
    ),
    // C209/C210: issue 29's reproduction 4 (Table 1 as printed discarded at 5.96 s: C209; the
    // first step discarded after its attempts: now refused naming the largest damping)
    (&[("relative_tolerance", 1e-12)], TetherKind::Lumped),
    (&[("lumped_axial_damping", 1e9)], TetherKind::Lumped),
    // the seed scan: a ground of stiffness 0, or a 1000 kg/m cable on the default ground, let the
    // cable sink below the anchor and the refusal named "set ground_contact = true", already true
    // (now the stiffness that carries it)
    (
        &[("ground_stiffness", 0.0), ("air_density", 1e-4)],
        TetherKind::Lumped,
    ),
    (
        &[("lift_coefficient", 1.0), ("cable_linear_density", 1e3)],
        TetherKind::Lumped,
    ),
    // the seed scan: the lumped Newton iteration found no equilibrium and the refusal named no
    // setting, where the UAV's net load stretches the cable beyond its bound or does not carry
    // the UAV (now the strain refusal or the grounded UAV's, with their fixes)
    (
        &[("pitch_angle", -1.4), ("cable_diameter", 1e-6)],
        TetherKind::Lumped,
    ),
    (
        &[("cable_diameter", 1e-6), ("cable_linear_density", 1e3)],
        TetherKind::Lumped,
    ),
    (
        &[("uav_mass", 1e5), ("cable_diameter", 1.0)],
        TetherKind::Lumped,
    ),
    // the seed scan: the Galerkin refusals in a wind sheared with exponent 1 named the trim speed
    // of the uniform wind, at which the sheared statics still did not settle or still hung below
    // the anchor (now named only where it works, else the lumped model comes first)
    (
        &[("wind_shear_exponent", 1.0), ("uav_drag_area", 100.0)],
        TetherKind::Galerkin,
    ),
    (
        &[("wind_shear_exponent", 1.0), ("pitch_angle", -1.4)],
        TetherKind::Galerkin,
    ),
    // found by the rotating seed 1798200518: the strain fix (rotor speeds <= 20.95 rad/s for a
    // lift coefficient of 1) and the Galerkin refusals that follow it did not converge in 4 fixes
    (
        &[("lift_coefficient", 1.0), ("wind_shear_exponent", 1.0)],
        TetherKind::Galerkin,
    ),
];

/// Failures known and open (issue 29), each by parts of its report that must all appear (the
/// case's settings and the way it fails): each is a class of cases this test found that still
/// fails; a case whose failure matches none of them fails the test. The classes came from the
/// first 600 rotating seeds (1 to 600, about one in thirteen hit one), when the
/// rotating seed was made reproducible per commit; each is open work of issue 29, not a result.
/// The 1 m thick lumped cable (C211) and the lift coefficient of 1e-6 (C212) now run.
const KNOWN_OPEN: &[&[&str]] = &[
    // Found by the rotating seed 1798195073: 2000 segments in a turbulence of intensity 2 (the
    // automatic rule's ESDIRK4(3) under turbulence, §7.7) take 1.8 s of CPU for the first 0.1 s
    // (2.1 s before C209's floor step) and 3 min for 0.5 s: far beyond the watchdog's budget for
    // 10 s; 2000 segments with a 1 m thick cable or a 10 s solver_step are as slow. Open (the
    // cost, not a wrong result).
    &[r#"("lumped_segments", 2000.0)"#, "still running after"],
    // turbulence of intensity 2 on a stiff (1e9) or thick (1 m) cable or ground: as slow
    &[r#"("turbulence_intensity", 2.0)"#, "still running after"],
    // a soft (1e7 Pa) or thin (the 1 µm cable's fix, 0.6 mm) cable in a wind sheared with
    // exponent 1: the UAV lifts and the strain of its load is within the bound, but the lumped
    // Newton iteration and its homotopies find no equilibrium, and the refusal names no setting
    // (the cable's own drag high up, which the UAV's load leaves out)
    &[r#"("wind_shear_exponent", 1.0)"#, "Newton's method on the"],
    // a 1 m thick cable in a wind sheared with exponent 1: over the watchdog
    &[
        r#"("wind_shear_exponent", 1.0)"#,
        r#"("cable_diameter", 1.0)"#,
        "still running after",
    ],
    // a 100 km cable of 1000 kg/m: the UAV grounded at every rotor speed, no fix named
    &[
        "refused without a fix",
        "the lumped statics put the UAV on the ground",
    ],
    // a 10 cm cable with a 10 s solver_step: over the watchdog
    &[
        r#"("cable_length", 0.09999999999999999)"#,
        r#"("solver_step", 10.0)"#,
        "still running after",
    ],
    // a static state outside the lumped model's validity domain (a segment stretched beyond 50 %
    // by the tangential drag of a 100 km cable) is refused naming no setting where no modulus in
    // range carries it (the soft cable with a drag coefficient of 10 now gets a stiffer one)
    &["refused without naming a setting: unphysical static state: the static state is outside"],
];

/// Whether `failure` is one of [`KNOWN_OPEN`].
fn known(failure: &str) -> bool {
    KNOWN_OPEN
        .iter()
        .any(|parts| parts.iter().all(|part| failure.contains(part)))
}

/// Asserts that every failure is known, printing the known ones.
fn assert_only_known(failures: &[String], count: usize, context: &str) {
    let (open, new): (Vec<_>, Vec<_>) = failures.iter().partition(|f| known(f));
    for f in &open {
        println!("known open: {f}");
    }
    assert!(
        new.is_empty(),
        "{context}: {} of {count} cases failed:\n{}",
        new.len(),
        new.iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
}

/// The parameters this test varies: every real or integer one the planar models read. The
/// rigid-body and blade-element ones need `uav_dynamics = 2` / `rotor_model`, whose own checks
/// (C100–C118) cover them; the seed changes nothing static.
fn varied() -> impl Iterator<Item = &'static tether_model::ParamSpec> {
    const OTHER_MODELS: &[&str] = &[
        "inertia_xx",
        "inertia_yy",
        "inertia_zz",
        "arm_length",
        "yaw_torque_coefficient",
        "tether_attachment_offset_x",
        "tether_attachment_offset_y",
        "tether_attachment_offset_z",
        "rotor_radius",
        "blade_count",
        "blade_chord",
        "blade_pitch",
        "blade_twist",
        "lift_curve_slope",
        "profile_drag_coefficient",
        "motor_time_constant",
        "motor_max_acceleration",
        "turbulence_seed",
    ];
    PARAMETERS.iter().filter(|s| {
        matches!(s.kind, ParamKind::Real { .. } | ParamKind::Integer)
            && !OTHER_MODELS.contains(&s.name)
    })
}

/// `count` values over the declared range of `spec`: log-spaced when both ends are positive and a
/// decade or more apart (an end at an exclusive 0 replaced by 1e-6 of the other), else linear; an
/// exclusive end moved inside by 1e-9 of the range; integers rounded.
fn values(spec: &tether_model::ParamSpec, count: usize) -> Vec<f64> {
    let (mut lo, hi) = (spec.min, spec.max);
    if spec.min_exclusive {
        lo = if lo == 0.0 && hi > 0.0 {
            1e-6 * hi
        } else {
            lo + 1e-9 * (hi - lo)
        };
    }
    let log = lo > 0.0 && hi >= 10.0 * lo;
    let mut v: Vec<f64> = (0..count)
        .map(|i| {
            let f = i as f64 / (count - 1) as f64;
            if i == 0 {
                lo
            } else if i == count - 1 {
                hi // the end itself, not exp(ln hi) a rounding above it
            } else if log {
                math::exp(math::ln(lo) + f * (math::ln(hi) - math::ln(lo)))
            } else {
                lo + f * (hi - lo)
            }
        })
        .map(|x| {
            if spec.kind == ParamKind::Integer {
                x.round()
            } else {
                x
            }
        })
        .collect();
    v.dedup();
    v
}

/// The suspended case in `model` with `settings`.
fn case(
    settings: &[(&str, f64)],
    model: TetherKind,
) -> Result<(Parameters, OperatingPoint), String> {
    let (mut p, op) = Preset::Suspended.build();
    p.tether_model = model;
    for (name, value) in settings {
        let spec = PARAMETERS.iter().find(|s| s.name == *name).unwrap();
        spec.apply(&mut p, *value).map_err(|e| e.to_string())?;
    }
    Ok((p, op))
}

/// The time a case is expected to take (s): the suspended case's, scaled by the discretisation
/// and, for a fixed step, by the steps.
fn expected(p: &Parameters, base: f64) -> f64 {
    let resolution = match p.tether_model {
        TetherKind::Lumped => (p.lumped_segments as f64 / 20.0).max(1.0),
        _ => {
            math::powi(p.galerkin_modes as f64 / 2.0, 2).max(1.0)
                * (p.galerkin_quadrature_points as f64 / 64.0).max(1.0)
        }
    };
    let steps = if p.integrator == tether_model::IntegratorKind::Rk4 {
        (0.0025 / p.solver_step).max(1.0)
    } else {
        1.0
    };
    base * resolution * steps
}

/// The CPU time (s) a thread has used, from the scheduler's figure in `schedstat` (Linux); `None`
/// where the file is not there.
fn cpu_seconds(schedstat: &std::path::Path) -> Option<f64> {
    let text = std::fs::read_to_string(schedstat).ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// This thread's `schedstat` file, by a path other threads can read (`/proc/self/task/<tid>`).
fn own_schedstat() -> Option<std::path::PathBuf> {
    let link = std::fs::read_link("/proc/thread-self").ok()?;
    let tid = link.file_name()?.to_owned();
    let path = std::path::Path::new("/proc/self/task")
        .join(tid)
        .join("schedstat");
    cpu_seconds(&path).map(|_| path)
}

/// How much longer than its CPU budget a case may take in wall-clock time before the watchdog
/// calls it hung anyway (a case that waits rather than computes).
const WALL_FACTOR: f64 = 4.0;

/// Runs `work` on its own thread; `Err` naming `label` if it uses more than `budget` of CPU time
/// (where the OS gives the thread's figure, so a loaded machine does not trip it), or runs for
/// [`WALL_FACTOR`] times `budget` of wall-clock time (a hang that waits; the only clock where
/// there is no thread figure).
pub(crate) fn watchdog<F>(label: &str, budget: Duration, work: F) -> Result<String, String>
where
    F: FnOnce() -> Result<String, String> + Send + 'static,
{
    let (tx, rx) = mpsc::channel();
    let (tid_tx, tid_rx) = mpsc::channel();
    let started = Instant::now();
    std::thread::spawn(move || {
        let _ = tid_tx.send(own_schedstat());
        let _ = tx.send(work());
    });
    let schedstat = tid_rx.recv().ok().flatten();
    let wall_budget = match schedstat {
        Some(_) => budget.mul_f64(WALL_FACTOR),
        None => budget,
    };
    let tick = Duration::from_millis(50).min(budget);
    loop {
        match rx.recv_timeout(tick) {
            Ok(result) => return result,
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                return Err(format!("{label}: the case's thread panicked"))
            }
            Err(mpsc::RecvTimeoutError::Timeout) => {}
        }
        let cpu = schedstat.as_deref().and_then(cpu_seconds);
        let wall = started.elapsed();
        if cpu.is_some_and(|c| c > budget.as_secs_f64()) || wall > wall_budget {
            return Err(format!(
                "{label}: still running after {:.1} s of CPU time and {:.1} s of wall-clock time \
                 (the watchdog's budget, {WATCHDOG_FACTOR} times its expected time: {:.1} s of \
                 CPU, {:.1} s of wall-clock time)",
                cpu.unwrap_or(f64::NAN),
                wall.as_secs_f64(),
                budget.as_secs_f64(),
                wall_budget.as_secs_f64()
            ));
        }
    }
}

/// Checks one case under the watchdog; `Err` with the configuration on failure.
fn run(settings: Vec<(&'static str, f64)>, model: TetherKind, base: f64) -> Result<String, String> {
    let label = format!("{model:?} {settings:?}");
    let (p, op) = match case(&settings, model) {
        Ok(c) => c,
        Err(e) => return Ok(format!("{label}: not settable together: {e}")),
    };
    let budget = (WATCHDOG_FACTOR * expected(&p, base)).max(WATCHDOG_FLOOR);
    let l = label.clone();
    watchdog(&label, Duration::from_secs_f64(budget), move || {
        check_from_for(p, op, FIXES, RUN).map_err(|e| format!("{l}: {e}"))
    })
}

/// The time of the suspended case in `model` (s): CPU time where the OS gives it, as the watchdog
/// counts.
fn base_time(model: TetherKind) -> f64 {
    let own = own_schedstat();
    let cpu = || own.as_deref().and_then(cpu_seconds);
    let (started, cpu0) = (Instant::now(), cpu());
    let (p, op) = case(&[], model).unwrap();
    check_from_for(p, op, 0, RUN).expect("the suspended case runs");
    match (cpu0, cpu()) {
        (Some(a), Some(b)) => b - a,
        _ => started.elapsed().as_secs_f64(),
    }
}

/// Runs `cases` on two threads; the failures.
fn run_all(cases: Vec<(Vec<(&'static str, f64)>, TetherKind)>) -> Vec<String> {
    let bases = [
        (TetherKind::Lumped, base_time(TetherKind::Lumped)),
        (TetherKind::Galerkin, base_time(TetherKind::Galerkin)),
    ];
    let base = |m: TetherKind| bases.iter().find(|b| b.0 == m).map_or(1.0, |b| b.1);
    let chunks: Vec<Vec<_>> = {
        let mut c = vec![Vec::new(), Vec::new()];
        for (i, x) in cases.into_iter().enumerate() {
            c[i % 2].push(x);
        }
        c
    };
    std::thread::scope(|scope| {
        let handles: Vec<_> = chunks
            .into_iter()
            .map(|chunk| {
                scope.spawn(move || {
                    let mut failures = Vec::new();
                    for (settings, model) in chunk {
                        let result = run(settings, model, base(model));
                        println!("{result:?}");
                        if let Err(e) = result {
                            failures.push(e);
                        }
                    }
                    failures
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("no panic"))
            .collect()
    })
}

const MODELS: [TetherKind; 2] = [TetherKind::Lumped, TetherKind::Galerkin];

/// C154: every varied parameter at 4 points of its declared range, both models.
#[test]
fn c154_every_parameter_over_its_declared_range_runs_or_is_refused_with_working_fixes() {
    let mut cases = Vec::new();
    for spec in varied() {
        for v in values(spec, 4) {
            for model in MODELS {
                cases.push((vec![(spec.name, v)], model));
            }
        }
    }
    for (settings, model) in REGRESSIONS {
        cases.push((settings.to_vec(), *model));
    }
    let count = cases.len();
    let failures = run_all(cases);
    assert!(count > 150, "only {count} cases");
    assert_only_known(&failures, count, "the declared ranges");
}

/// splitmix64.
fn next(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// [`PAIRS`] pairs of extremes of two different varied parameters for `seed`.
fn pairs(seed: u64) -> Vec<(Vec<(&'static str, f64)>, TetherKind)> {
    let specs: Vec<_> = varied().collect();
    let mut state = seed ^ 0x5eed_0029;
    (0..PAIRS)
        .map(|_| {
            let a = specs[(next(&mut state) % specs.len() as u64) as usize];
            let mut b = a;
            while b.name == a.name {
                b = specs[(next(&mut state) % specs.len() as u64) as usize];
            }
            let end = |s: &tether_model::ParamSpec, state: &mut u64| {
                let v = values(s, 2);
                v[(next(state) % v.len() as u64) as usize]
            };
            let settings = vec![(a.name, end(a, &mut state)), (b.name, end(b, &mut state))];
            (settings, MODELS[(next(&mut state) % 2) as usize])
        })
        .collect()
}

/// The rotating seed of C155: `TUAV_ROTATING_SEED` (a number, to rerun a printed seed, or
/// `clock` for the time in seconds), else the first 16 hex digits of the checked-out commit, so
/// that every commit draws new pairs while a commit's CI run is reproducible (a failure is the
/// commit's, found again by running the test on it), else the clock.
fn rotating_seed() -> (u64, &'static str) {
    let clock = || {
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs())
    };
    match std::env::var("TUAV_ROTATING_SEED") {
        Ok(v) if v == "clock" => return (clock(), "from the clock"),
        Ok(v) => {
            return (
                v.trim()
                    .parse()
                    .expect("TUAV_ROTATING_SEED: a number or `clock`"),
                "from TUAV_ROTATING_SEED",
            )
        }
        Err(_) => {}
    }
    let commit = std::process::Command::new("git")
        .args(["rev-parse", "HEAD"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| u64::from_str_radix(String::from_utf8_lossy(&o.stdout).get(..16)?, 16).ok());
    match commit {
        Some(seed) => (seed, "from the commit"),
        None => (clock(), "from the clock (no git checkout)"),
    }
}

/// C155: pairs of extremes, from the fixed seeds and one rotating seed ([`rotating_seed`],
/// printed: a failure it finds is rerun with `TUAV_ROTATING_SEED` and committed to
/// [`REGRESSIONS`]).
#[test]
fn c155_pairs_of_extremes_run_or_are_refused_with_working_fixes() {
    let (rotating, source) = rotating_seed();
    println!("rotating seed {rotating} ({source}; rerun with TUAV_ROTATING_SEED={rotating})");
    let cases: Vec<_> = SEEDS
        .iter()
        .copied()
        .chain([rotating])
        .flat_map(pairs)
        .collect();
    let count = cases.len();
    let failures = run_all(cases);
    assert_only_known(&failures, count, &format!("rotating seed {rotating}"));
}

/// C156: the watchdog catches a planted hang and reports its configuration: one that computes
/// (caught by its CPU time) and one that waits (by the wall-clock backstop).
#[test]
fn c156_the_watchdog_catches_a_planted_hang() {
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::sync::Arc;
    // the planted hangs end when the test is done with them: a spinning thread left behind would
    // take a core from the rest of the test binary
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    let spin = watchdog(
        "planted hang cable_length = 1",
        Duration::from_millis(200),
        move || {
            let mut x = 0u64;
            while !flag.load(Ordering::Relaxed) {
                x = std::hint::black_box(x.wrapping_add(1));
            }
            Ok(format!("stopped after {x} turns"))
        },
    );
    let flag = stop.clone();
    let wait = watchdog(
        "planted wait cable_length = 2",
        Duration::from_millis(200),
        move || {
            while !flag.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(50));
            }
            Ok("stopped".into())
        },
    );
    stop.store(true, Ordering::Relaxed);
    let spin = spin.unwrap_err();
    assert!(
        spin.contains("planted hang cable_length = 1") && spin.contains("still running"),
        "{spin}"
    );
    let wait = wait.unwrap_err();
    assert!(
        wait.contains("planted wait cable_length = 2") && wait.contains("still running"),
        "{wait}"
    );
    let quick = watchdog("quick", Duration::from_secs(5), || Ok("done".into()));
    assert_eq!(quick.as_deref(), Ok("done"));
}
