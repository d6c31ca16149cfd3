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
