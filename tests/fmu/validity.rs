//! The validity domain through the FMU (docs/model.md §9.5–§9.9, checks C38–C42): every
//! configuration a new user tries one step away from the paper's cases either runs or is refused
//! with a message that names the parameter and a fix; each fix the model's error carries
//! ([`tether_model::Fix`]) is named in the FMU's message and, applied through the FMU, makes the
//! instance initialize and step.

use crate::common;

use common::uav::*;
use common::*;
use fmi_shell::variables::VariableType;
use fmi_shell::FmuModel;
use std::sync::Arc;
use tether_model::params::{input_spec, param_spec, ALL_ROTOR_SPEEDS};
use tether_model::{build_simulation, Fix, OperatingPoint, ParamKind, Parameters, Setting};
use tethered_uav_fmu::TetheredUav;

/// A configuration: parameter or input settings (`rotor_speeds` sets all four rotors) by name, and
/// the start time.
#[derive(Debug, Clone)]
struct Config {
    settings: Vec<(String, String)>,
    start: f64,
}

fn config(settings: &[(&str, &str)]) -> Config {
    Config {
        settings: settings
            .iter()
            .map(|(n, v)| (n.to_string(), v.to_string()))
            .collect(),
        start: 0.0,
    }
}

/// Writes `value` (a number, `true`/`false` or a selector item's name) to the variable `name`.
fn set(inst: &Instance, name: &str, value: &str) -> Status {
    if name == "rotor_speeds" {
        let v: f64 = value.parse().unwrap();
        let rotors = &inputs()[1..5];
        return inst.set_real(rotors, &[v; 4]);
    }
    let table = TetheredUav::variables();
    let var = table
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("a fix names an unknown variable {name}"));
    let r = var.value_reference;
    match &var.kind {
        VariableType::Real { .. } => inst.set_real(&[r], &[value.parse().unwrap()]),
        VariableType::Boolean { .. } => inst.set_boolean(&[r], &[(value == "true") as i32]),
        VariableType::Integer { .. } => inst.set_integer(&[r], &[value.parse().unwrap()]),
        VariableType::Selector { items, first, .. } => {
            let index = items
                .iter()
                .position(|(item, _)| *item == value)
                .map(|i| i as i32 + first)
                .or_else(|| value.parse().ok())
                .unwrap_or_else(|| panic!("{name} has no item {value}"));
            inst.set_integer(&[r], &[index])
        }
        VariableType::UInt64 { .. } | VariableType::RealArray { .. } => {
            panic!("a fix names the FMI 3.0-only variable {name}")
        }
    }
}

/// Instantiates, applies `cfg` and initializes: the status of fmi2ExitInitializationMode and the
/// log.
fn initialize(fmu: &Arc<Fmu>, cfg: &Config) -> (Instance, Status, String) {
    let inst = Instance::new(fmu, "validity", guid());
    assert_eq!(inst.setup(cfg.start, None), OK);
    for (name, value) in &cfg.settings {
        assert_eq!(
            set(&inst, name, value),
            OK,
            "{name} = {value}: {:?}",
            inst.take_log()
        );
    }
    assert_eq!(inst.enter_init(), OK, "{:?}", inst.take_log());
    let status = inst.exit_init();
    let log = inst
        .take_log()
        .iter()
        .map(|r| r.message.clone())
        .collect::<Vec<_>>()
        .join("\n");
    (inst, status, log)
}

/// The model's parameters and operating point of `cfg` (the same settings the FMU receives).
fn model_of(cfg: &Config) -> (Parameters, OperatingPoint) {
    let (mut p, mut op) = (Parameters::default(), OperatingPoint::default());
    for (name, text) in &cfg.settings {
        let spec = param_spec(name);
        let value = match spec.map(|s| s.kind) {
            Some(ParamKind::Boolean) if text == "true" || text == "false" => {
                (text == "true") as i32 as f64
            }
            Some(ParamKind::Selector { items, first, .. }) => items
                .iter()
                .position(|(item, _)| item == text)
                .map(|i| (i as i64 + first) as f64)
                .unwrap_or_else(|| text.parse().unwrap()),
            _ => text.parse().unwrap(),
        };
        let name = match (spec, input_spec(name)) {
            (Some(spec), _) => spec.name,
            (None, Some((_, input))) => input.name,
            (None, None) => ALL_ROTOR_SPEEDS,
        };
        Fix::set(Setting::equal(name, value))
            .apply(&mut p, &mut op)
            .unwrap();
    }
    (p, op)
}

/// Applies each fix of the refusal of `cfg` (the fixes the model's error carries, each named in
/// the FMU's message) through the FMU and shows that the instance then initializes and takes a
/// step; returns the refusal message.
fn refused_with_working_fixes(fmu: &Arc<Fmu>, cfg: &Config, names: &str) -> String {
    let (_, status, log) = initialize(fmu, cfg);
    assert_eq!(status, ERROR, "{cfg:?} initialized: {log}");
    assert!(
        log.contains(names),
        "the refusal does not name {names}: {log}"
    );
    let (p, op) = model_of(cfg);
    let error = build_simulation(&p, &op, cfg.start)
        .map(|_| ())
        .expect_err("the model refuses what the FMU refuses");
    let suggested = error.fixes();
    assert!(!suggested.is_empty(), "no fix in: {log}");
    for fix in suggested {
        assert!(
            log.contains(&fix.to_string()),
            "the FMU's message does not name the fix {fix}: {log}"
        );
        let mut fixed = cfg.clone();
        for setting in &fix.settings {
            fixed.settings.retain(|(n, _)| n != setting.name);
            fixed
                .settings
                .push((setting.name.to_string(), setting.value_text()));
        }
        let (inst, status, fixed_log) = initialize(fmu, &fixed);
        assert_eq!(
            status, OK,
            "fix {fix} of {log}\n did not initialize: {fixed_log}"
        );
        assert_eq!(
            inst.do_step(cfg.start, 0.05),
            OK,
            "fix {fix} of {log}\n did not step: {:?}",
            inst.take_log()
        );
        let (_, y) = inst.get_real(&[vr("uav_y")]);
        let paper_fidelity = fix.sets("allow_unphysical_statics");
        assert!(
            y[0].is_finite() && (y[0] > 0.0 || paper_fidelity),
            "fix {fix}: uav_y = {}",
            y[0]
        );
    }
    log
}

/// C38: the largest solver step a refusal names is accepted (it was printed rounded up). The
/// limit is RK4's (`integrator = rk4`); the default adaptive integrators have none, and initialize
/// the same configurations as they are (docs/model.md §7.4).
#[test]
fn c38_solver_step_limits_are_accepted() {
    let fmu = uav_fmu();
    for settings in [
        vec![("solver_step", "10")],
        vec![("cable_length", "1")],
        vec![("cable_length", "5")],
        vec![
            ("tether_model", "galerkin"),
            ("galerkin_modes", "64"),
            ("rotor_speeds", "555"),
        ],
    ] {
        // a 10 s first step too: the gust's resolution holds RK4's fixed step only (§9.6)
        let (inst, status, log) = initialize(&fmu, &config(&settings));
        assert_eq!(
            status, OK,
            "{settings:?} with the default integrator: {log}"
        );
        assert_eq!(inst.do_step(0.0, 0.5), OK, "{:?}", inst.take_log());
        drop(inst);
        let mut rk4 = settings.clone();
        rk4.push(("integrator", "rk4"));
        // every fix named is applied, `integrator = 0` among them
        let log = refused_with_working_fixes(&fmu, &config(&rk4), "solver_step");
        assert!(!log.contains("e-3 for") || log.contains("<="), "{log}");
        assert!(log.contains("set integrator = 0 (automatic)"), "{log}");
    }
}

/// C39: a cable whose segments are longer than its suspended part is refused naming
/// `lumped_segments` and a count that hovers; rotors at rest are refused naming a rotor speed; both
/// without the duplicated and wrong hints (ground contact is on, the model is lumped), and
/// `allow_unphysical_statics` does not make a grounded UAV acceptable.
#[test]
fn c39_grounded_uav_is_refused_with_the_real_cause() {
    let fmu = uav_fmu();
    let long = config(&[("cable_length", "10000")]);
    let log = refused_with_working_fixes(&fmu, &long, "lumped_segments");
    assert!(log.contains("longer than the suspended part"), "{log}");
    for wrong in ["switch ground_contact on", "set tether_model"] {
        assert!(!log.contains(wrong), "{log}");
    }
    let mut allowed = long.clone();
    allowed
        .settings
        .push(("allow_unphysical_statics".into(), "true".into()));
    assert_eq!(initialize(&fmu, &allowed).1, ERROR);

    let log = refused_with_working_fixes(&fmu, &config(&[("rotor_speeds", "0")]), "rotor_speeds");
    assert!(!log.contains("ground_contact"), "{log}");
    let log = refused_with_working_fixes(
        &fmu,
        &config(&[("ground_contact", "false")]),
        "ground_contact = true",
    );
    assert!(!log.contains("on the ground"), "{log}");
}

/// C40: the static state is checked against the bounds a step checks: rotors that stretch the
/// cable beyond the strain bound are refused at initialization (both models) with a rotor speed
/// that works, and rotor speeds beyond the declared range are refused when set.
#[test]
fn c40_overstretched_static_state_is_refused() {
    let fmu = uav_fmu();
    for model in ["lumped", "galerkin"] {
        let cfg = config(&[
            ("tether_model", model),
            ("cable_elastic_modulus", "1.867e8"),
            ("rotor_speeds", "3000"),
        ]);
        let log = refused_with_working_fixes(&fmu, &cfg, "strain");
        assert!(log.contains("rotor_speeds <="), "{log}");
    }
    let inst = Instance::new(&fmu, "range", guid());
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.set_real(&[vr("rotor_speed_1")], &[1e5]), ERROR);
    assert!(inst.logged("<= 3000"), "{:?}", inst.take_log());
}

/// C41: with `integrator = rk4` a gust shorter than 20 solver steps is refused, naming the
/// shortest period, the step that resolves it and the automatic integrator; every fix works (the
/// gust was silently lost or aliased before). The adaptive integrators resolve the gust
/// themselves (docs/model.md §7.9) and refuse only a gust shorter than 1 ms, whose periodic form
/// would take 20 steps per period for ever [C68].
#[test]
fn c41_short_gust_is_refused() {
    let fmu = uav_fmu();
    for mode in ["single", "periodic"] {
        let gust = [
            ("gust_period", "1e-3"),
            ("gust_amplitude", "100"),
            ("gust_mode", mode),
        ];
        let mut rk4 = gust.to_vec();
        rk4.push(("integrator", "rk4"));
        let log = refused_with_working_fixes(&fmu, &config(&rk4), "gust_period");
        assert!(log.contains("solver_step <="), "{log}");
        assert!(log.contains("set integrator = 0 (automatic)"), "{log}");
        // the same gust under the default integrator
        let (inst, status, log) = initialize(&fmu, &config(&gust));
        assert_eq!(status, OK, "{log}");
        assert_eq!(inst.do_step(0.0, 0.05), OK, "{:?}", inst.take_log());
        let shorter = [
            ("gust_period", "1e-4"),
            ("gust_amplitude", "100"),
            ("gust_mode", mode),
        ];
        let log = refused_with_working_fixes(&fmu, &config(&shorter), "gust_period");
        assert!(log.contains("gust_period >= 0.001"), "{log}");
    }
    // gust_period is tunable: the same bounds hold when it changes during the run.
    for (integrator, period) in [("rk4", 1e-3), ("automatic", 1e-4)] {
        let (inst, status, log) = initialize(&fmu, &config(&[("integrator", integrator)]));
        assert_eq!(status, OK, "{log}");
        assert_eq!(inst.set_real(&[vr("gust_period")], &[period]), ERROR);
        assert!(inst.logged("gust_period"), "{:?}", inst.take_log());
        assert_eq!(inst.do_step(0.0, 0.05), OK, "{:?}", inst.take_log());
    }
}

/// C42: a start time at which `f64` cannot resolve the solver step is refused naming the latest
/// start that works, which then advances; and huge values are printed in short notation.
#[test]
fn c42_time_resolution_and_number_text() {
    let fmu = uav_fmu();
    let cfg = Config {
        settings: Vec::new(),
        start: 1e17,
    };
    let (_, status, log) = initialize(&fmu, &cfg);
    assert_eq!(status, ERROR, "{log}");
    let latest: f64 = log
        .split("keep |t| <= ")
        .nth(1)
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no latest start in {log}"));
    let (inst, status, log) = initialize(
        &fmu,
        &Config {
            settings: Vec::new(),
            start: latest,
        },
    );
    assert_eq!(status, OK, "{log}");
    assert_eq!(inst.do_step(latest, 0.01), OK, "{:?}", inst.take_log());
    let (_, t) = inst.real_status(LAST_SUCCESSFUL_TIME);
    assert!(t > latest, "time did not advance from {latest}");

    let inst = Instance::new(&fmu, "text", guid());
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.set_real(&[vr("cable_length")], &[1e308]), ERROR);
    let log = inst.take_log();
    let message = &log.last().unwrap().message;
    assert!(
        message.contains("1e308") && message.len() < 300,
        "{message}"
    );
}

/// C43: a UAV that falls onto the ground is discarded, not thrown back up by the penalty ground.
#[test]
fn c43_landing_is_discarded() {
    let fmu = uav_fmu();
    let (inst, status, log) = initialize(&fmu, &config(&[]));
    assert_eq!(status, OK, "{log}");
    assert_eq!(inst.set_real(&inputs()[1..5], &[0.0; 4]), OK);
    let (mut t, h) = (0.0, 0.05);
    let mut lowest = f64::INFINITY;
    loop {
        match inst.do_step(t, h) {
            OK => {
                let (_, y) = inst.get_real(&[vr("uav_y")]);
                assert!(
                    y[0] <= lowest + 1e-9,
                    "the UAV rose from {lowest} m to {} m",
                    y[0]
                );
                lowest = y[0];
                t += h;
                assert!(t < 10.0, "the UAV did not reach the ground in 10 s");
            }
            DISCARD => break,
            other => panic!("status {other}: {:?}", inst.take_log()),
        }
    }
    assert!(
        inst.logged("the UAV reached the ground"),
        "{:?}",
        inst.take_log()
    );
}

/// C45: an FMU state saved after a step and restored in initialization mode (a warm start from a
/// deserialized state) keeps the instance in initialization mode; fmi2ExitInitializationMode is
/// then legal and the run continues from the saved time bit for bit. A snapshot of a failed step
/// is refused there and the instance stays usable.
#[test]
fn c45_state_restored_in_initialization_mode_continues() {
    let fmu = uav_fmu();
    let (a, status, log) = initialize(&fmu, &config(&[]));
    assert_eq!(status, OK, "{log}");
    for k in 0..4 {
        assert_eq!(a.do_step(0.05 * k as f64, 0.05), OK);
    }
    let mut saved = std::ptr::null_mut();
    assert_eq!(a.get_fmu_state(&mut saved), OK);
    let (status, bytes) = a.serialize(saved);
    assert_eq!(status, OK);
    assert_eq!(a.do_step(0.2, 0.05), OK);
    let expected = outputs_of(&a);

    let b = Instance::new(&fmu, "warm", guid());
    assert_eq!(b.setup(0.0, None), OK);
    assert_eq!(b.enter_init(), OK);
    let mut restored = std::ptr::null_mut();
    assert_eq!(b.deserialize(&bytes, &mut restored), OK);
    assert_eq!(b.set_fmu_state(restored), OK, "{:?}", b.take_log());
    assert_eq!(b.exit_init(), OK, "{:?}", b.take_log());
    let (_, t) = b.real_status(LAST_SUCCESSFUL_TIME);
    assert_eq!(t, 0.2);
    assert_eq!(b.do_step(0.2, 0.05), OK, "{:?}", b.take_log());
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&outputs_of(&b)), bits(&expected));

    let failed = diverging_case();
    let c = failed.initialized(&fmu, "failed", 0.0, None);
    assert_eq!(c.do_step(0.0, DIVERGING_STEP), DISCARD);
    let mut failed_state = std::ptr::null_mut();
    assert_eq!(c.get_fmu_state(&mut failed_state), OK);
    let (_, failed_bytes) = c.serialize(failed_state);
    let d = Instance::new(&fmu, "refuses", guid());
    assert_eq!(d.setup(0.0, None), OK);
    assert_eq!(d.enter_init(), OK);
    let mut handle = std::ptr::null_mut();
    assert_eq!(d.deserialize(&failed_bytes, &mut handle), OK);
    assert_eq!(d.set_fmu_state(handle), ERROR);
    assert!(d.logged("step failed"), "{:?}", d.take_log());
    assert_eq!(d.exit_init(), OK, "{:?}", d.take_log());
}

/// Prints the refusals of the configurations (for the report and docs/model.md §9).
#[test]
#[ignore = "prints messages"]
fn print_refusals() {
    let fmu = uav_fmu();
    for cfg in [
        config(&[("solver_step", "10")]),
        config(&[("cable_length", "1")]),
        config(&[("cable_length", "10000")]),
        config(&[("rotor_speeds", "0")]),
        config(&[
            ("cable_elastic_modulus", "1.867e8"),
            ("rotor_speeds", "3000"),
        ]),
        config(&[
            ("tether_model", "galerkin"),
            ("cable_elastic_modulus", "1.867e8"),
            ("rotor_speeds", "3000"),
        ]),
        config(&[("gust_period", "1e-3"), ("gust_amplitude", "100")]),
        config(&[("tether_model", "galerkin")]),
        config(&[("ground_contact", "false")]),
    ] {
        let t = std::time::Instant::now();
        let (_, status, log) = initialize(&fmu, &cfg);
        println!(
            "{cfg:?}\n  status {status} in {:.3} s: {log}\n",
            t.elapsed().as_secs_f64()
        );
    }
}

/// C129 at the FMU: the planar default refuses a turned gust (`gust_direction`, docs/model.md
/// §15.5) at initialization naming `uav_dynamics` = 2, and every fix it names works; the
/// parameter is tunable like the other gust parameters, so during the run the point mass refuses
/// it (the step goes on with the gust along the mean wind) and the rigid body takes it.
#[test]
fn c129_a_turned_gust_needs_the_rigid_body() {
    let fmu = uav_fmu();
    let turned = config(&[("gust_direction", "1.5")]);
    let log = refused_with_working_fixes(&fmu, &turned, "gust_direction");
    assert!(log.contains("uav_dynamics = 2"), "{log}");
    let (inst, status, log) = initialize(&fmu, &config(&[]));
    assert_eq!(status, OK, "{log}");
    assert_eq!(inst.set_real(&[vr("gust_direction")], &[1.5]), ERROR);
    assert!(inst.logged("uav_dynamics = 2"), "{:?}", inst.take_log());
    assert_eq!(inst.do_step(0.0, 0.05), OK, "{:?}", inst.take_log());
    let (inst, status, log) = initialize(&fmu, &config(&[("uav_dynamics", "2")]));
    assert_eq!(status, OK, "{log}");
    assert_eq!(inst.set_real(&[vr("gust_direction")], &[1.5]), OK);
    assert_eq!(inst.do_step(0.0, 1.0), OK, "{:?}", inst.take_log());
    let (status, z) = inst.get_real(&[vr("uav_z")]);
    assert_eq!(status, OK);
    assert!(z[0] > 0.0, "the crosswind gust pushes towards +z: {}", z[0]);
}

/// C153: a lumped static state resolved worse than 1 % (1500 m of Table 1 cable at 20 segments:
/// 46.78 m against 41.98 m at 80) initializes with fmi2Warning naming the figure and the count
/// that resolves it; with that count it initializes with fmi2OK and steps (docs/model.md §6.3.3).
#[test]
fn c153_an_unresolved_static_state_initializes_with_a_warning_that_names_the_count() {
    let fmu = uav_fmu();
    let long = config(&[("cable_length", "1500")]);
    let (inst, status, log) = initialize(&fmu, &long);
    assert_eq!(status, WARNING, "{log}");
    assert!(log.contains("resolved to about 11.4"), "{log}");
    assert_eq!(inst.do_step(0.0, 0.05), OK, "{:?}", inst.take_log());
    let named = "; lumped_segments = ";
    let at = log.find(named).unwrap_or_else(|| panic!("{log}")) + named.len();
    let count: String = log[at..]
        .chars()
        .take_while(|c| c.is_ascii_digit())
        .collect();
    let mut fixed = long.clone();
    fixed
        .settings
        .push(("lumped_segments".into(), count.clone()));
    let (inst, status, fixed_log) = initialize(&fmu, &fixed);
    assert_eq!(status, OK, "lumped_segments = {count}: {fixed_log}");
    assert_eq!(inst.do_step(0.0, 0.05), OK, "{:?}", inst.take_log());
}
