//! C149–C150: the numbers the refusals predict come true (docs/model.md §9.5, §6.3): each fix is
//! applied and the configuration built, and what the message says of it is measured.

use tether_model::TetherSystem;
use tether_model::{build_simulation, ModelError, OperatingPoint, Parameters, TetherKind};

/// A cable stretched beyond the strain bound: E = 1e8 Pa (EA = 908 N) at 3000 rad/s.
fn overstretched(model: TetherKind) -> (Parameters, OperatingPoint) {
    let p = Parameters {
        tether_model: model,
        cable_elastic_modulus: 1e8,
        ..Parameters::default()
    };
    let op = OperatingPoint {
        wind_speed: 5.0,
        rotor_speeds: [3000.0; 4],
        wind_direction: 0.0,
    };
    (p, op)
}

fn static_strain(p: &Parameters, op: &OperatingPoint) -> Result<f64, ModelError> {
    let sim = build_simulation(p, op, 0.0)?;
    Ok(sim.system().statics().top_tension / p.axial_stiffness())
}

/// The number after `marker` in `text`.
fn number_after(text: &str, marker: &str) -> f64 {
    let rest = &text[text
        .find(marker)
        .unwrap_or_else(|| panic!("{marker:?} in {text}"))
        + marker.len()..];
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-'))
        .unwrap_or(rest.len());
    rest[..end]
        .parse()
        .unwrap_or_else(|e| panic!("{e}: {rest}"))
}

/// C149: the strain refusal's rotor speed gives the static strain it names (half the bound,
/// within 1 %), and the speed it names as the bound's is the bound's: 0.1 % below it builds with
/// the strain under the bound, 0.1 % above it is refused for the strain.
#[test]
fn c149_the_strain_refusals_speeds_give_the_strains_they_name() {
    for (model, bound) in [(TetherKind::Lumped, 0.5), (TetherKind::Galerkin, 0.2)] {
        let (p, op) = overstretched(model);
        let e = static_strain(&p, &op).expect_err("overstretched");
        let text = e.to_string();
        assert!(text.contains("strain"), "{text}");
        let fix = e
            .fixes()
            .iter()
            .find(|f| f.sets("rotor_speed_1"))
            .unwrap_or_else(|| panic!("no rotor-speed fix: {text}"));
        let (mut fixed_p, mut fixed_op) = (p.clone(), op);
        fix.apply(&mut fixed_p, &mut fixed_op).unwrap();
        let strain = static_strain(&fixed_p, &fixed_op).unwrap_or_else(|e| panic!("{fix}: {e}"));
        assert!(
            (strain - 0.5 * bound).abs() < 0.01 * 0.5 * bound,
            "{model:?}: {fix} gives {strain} against {}",
            0.5 * bound
        );
        let limit = number_after(&text, "reaches the bound at ");
        let at = |w: f64| {
            static_strain(
                &p,
                &OperatingPoint {
                    rotor_speeds: [w; 4],
                    ..op
                },
            )
        };
        let below = at(limit * 0.999).unwrap_or_else(|e| panic!("{model:?} {limit}: {e}"));
        assert!(below <= bound, "{model:?}: {below} at {limit}");
        let above = at(limit * 1.001).expect_err("beyond the bound");
        assert!(above.to_string().contains("strain"), "{above}");
    }
}

/// The static UAV height of `p` at `segments` segments (Table 1's operating point `op`).
fn height_at(p: &Parameters, op: &OperatingPoint, segments: usize) -> f64 {
    let q = Parameters {
        lumped_segments: segments,
        ..p.clone()
    };
    let sim = build_simulation(&q, op, 0.0).unwrap_or_else(|e| panic!("{segments}: {e}"));
    sim.system().statics().uav_y
}

/// C150: a cable too long for its segments (10 km of Table 1 in 20 segments of 500 m puts the
/// UAV on the ground) is refused naming a count whose height comes true: the fix builds, hovers at
/// the height the message names, within 1 % of four times that count and of the finest count.
#[test]
fn c150_the_segment_count_a_grounded_refusal_names_is_resolved() {
    let (mut p, op) = (Parameters::default(), OperatingPoint::default());
    p.cable_length = 10_000.0;
    let e = build_simulation(&p, &op, 0.0).expect_err("on the ground at 20 segments");
    let text = e.to_string();
    let fix = e
        .fixes()
        .iter()
        .find(|f| f.sets("lumped_segments"))
        .unwrap_or_else(|| panic!("no segment count: {text}"));
    let (mut fixed, mut fixed_op) = (p.clone(), op);
    fix.apply(&mut fixed, &mut fixed_op).unwrap();
    let k = fixed.lumped_segments;
    let h = height_at(&fixed, &fixed_op, k);
    let named = number_after(&text, "the UAV hovers at y = ");
    assert!((h - named).abs() <= 0.006, "{text}: {h} m at {k}");
    let h4 = height_at(&fixed, &fixed_op, 4 * k);
    assert!(
        (h - h4).abs() <= 0.01 * h4,
        "{k}: {h} m, {} at {}: {h4}",
        4 * k,
        text
    );
    let finest = height_at(&fixed, &fixed_op, 1280);
    assert!(
        (h - finest).abs() <= 0.01 * finest,
        "{h} m against {finest} m at 1280"
    );
}

/// C151: a long cable at the default 20 segments (1500 m: 46.78 m against 42.20 m converged) has
/// its discretisation error estimated against four times the count, above 1 %, and the count the
/// warning names (more than 20) gives a height within 1 % of four times that count; a resolved
/// configuration (Table 1) is not warned about.
#[test]
fn c151_the_static_discretisation_error_is_stated_with_the_count_that_resolves_it() {
    let op = OperatingPoint::default();
    let table_1 = Parameters::default();
    let resolved = tether_model::lumped::resolution::static_resolution(&table_1, &op).unwrap();
    assert!(resolved.warning().is_none(), "{resolved:?}");
    let p = Parameters {
        cable_length: 1500.0,
        ..Parameters::default()
    };
    let r = tether_model::lumped::resolution::static_resolution(&p, &op).unwrap();
    let warning = r.warning().expect("a warning");
    assert!(r.error > 0.01, "{r:?}");
    assert_eq!(r.height, height_at(&p, &op, 20));
    assert_eq!(r.refined_height, height_at(&p, &op, 80));
    let (k, h) = r.enough.unwrap_or_else(|| panic!("{warning}"));
    assert!(k > 20, "{warning}");
    assert!(
        warning.contains(&format!("lumped_segments = {k}")),
        "{warning}"
    );
    let h4 = height_at(&p, &op, 4 * k);
    assert!((h - h4).abs() <= 0.01 * h4, "{warning}: {h4} at {}", 4 * k);
    eprintln!("{warning}");
}

/// C152: all-zero inputs (no wind, rotors at rest) are refused naming the rotor speed, and at that
/// speed the UAV hovers with the whole cable off the ground, as the message says.
#[test]
fn c152_all_zero_inputs_are_refused_with_a_rotor_speed_that_suspends_the_cable() {
    let p = Parameters::default();
    let op = OperatingPoint {
        wind_speed: 0.0,
        rotor_speeds: [0.0; 4],
        wind_direction: 0.0,
    };
    let e = build_simulation(&p, &op, 0.0).expect_err("the UAV on the ground");
    let text = e.to_string();
    assert!(text.contains("fully suspended"), "{text}");
    let fix = e.fixes().iter().find(|f| f.sets("rotor_speed_1")).unwrap();
    let (mut fixed, mut fixed_op) = (p.clone(), op);
    fix.apply(&mut fixed, &mut fixed_op).unwrap();
    let sim = build_simulation(&fixed, &fixed_op, 0.0).unwrap_or_else(|e| panic!("{fix}: {e}"));
    let s = sim.system().statics();
    assert!(s.uav_y > 0.0 && s.on_ground_length == 0.0, "{fix}: {s:?}");
}
