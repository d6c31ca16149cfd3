//! C209–C212: the ends of the declared ranges that the configuration test (C154/C155) and issue
//! 29's reproduction 4 found failing (docs/model.md §6.2, §6.3.2, §7.4, §7.7, Appendix A.15):
//! each now runs 10 s — a lumped static state balanced to 1e-9 of the loads, a run that finishes
//! inside the validity domain — or is refused at initialization naming the parameter, its value,
//! the allowed range and a fix whose number then comes true.

use super::configuration_space::check_from_for;
use tether_model::integrators::{Method, TIGHT_TOLERANCE};
use tether_model::system::Inputs;
use tether_model::{build_simulation, InputSignal, ModelError, Outputs, Parameters, Preset};
use tether_model::{IntegratorKind, OperatingPoint, TetherKind, TetherSystem};

/// 10 s of `p`, `op` from rest: the outputs at the end.
fn run_10_s(p: &Parameters, op: &OperatingPoint) -> Result<Outputs, ModelError> {
    let mut sim = build_simulation(p, op, 0.0)?;
    let inputs = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    });
    sim.advance(10.0, &inputs)?;
    Ok(sim.outputs(&inputs))
}

/// C209: `relative_tolerance = 1e-12` (the range's end) on Table 1 as printed, whose cable
/// touches the penalty ground at 5.96 s (node 6 at 0.32 m/s: the contact damping c_g v_y L0
/// switches on at once, a jump of 256 m/s² that no step shortens below Δa·h): every adaptive
/// integrator runs 10 s, accepting the step at the floor 1e-12·|t| across the jump (§7.4), and the
/// automatic rule takes ESDIRK4(3) below [`TIGHT_TOLERANCE`] (§7.7), as BDF2's steps exhausted the
/// attempt budget there. The top tension agrees with the one at 1e-8 to 1e-6.
#[test]
fn c209_the_tightest_tolerance_runs_across_a_touchdown_with_every_adaptive_integrator() {
    let (base, op) = Preset::PaperBase.build();
    let reference = run_10_s(
        &Parameters {
            relative_tolerance: 1e-8,
            integrator: IntegratorKind::Esdirk,
            ..base.clone()
        },
        &op,
    )
    .expect("1e-8 runs");
    for integrator in [
        IntegratorKind::Automatic,
        IntegratorKind::Bdf2,
        IntegratorKind::TrBdf2,
        IntegratorKind::Esdirk,
        IntegratorKind::Dopri5,
    ] {
        let p = Parameters {
            relative_tolerance: 1e-12,
            integrator,
            ..base.clone()
        };
        let out = run_10_s(&p, &op).unwrap_or_else(|e| panic!("{integrator:?}: {e}"));
        let error = (out.top_tension - reference.top_tension).abs() / reference.top_tension;
        assert!(
            error < 1e-6 && out.uav_y > 0.0,
            "{integrator:?}: top tension {} N against {} N ({error:e})",
            out.top_tension,
            reference.top_tension
        );
    }
    let automatic = |rtol: f64| {
        let p = Parameters {
            relative_tolerance: rtol,
            ..base.clone()
        };
        build_simulation(&p, &op, 0.0).unwrap().method()
    };
    assert_eq!(automatic(1e-12), Method::Esdirk);
    assert_eq!(automatic(TIGHT_TOLERANCE), Method::Bdf2);
    assert_eq!(automatic(base.relative_tolerance), Method::Bdf2);
}

/// C210: `lumped_axial_damping = 1e9` (the range's end) is refused at initialization naming the
/// parameter, its value and the largest damping T·L0/(1 mm/s) of the cable (§6.2); at that damping
/// Table 1 as printed and the suspended case run 10 s, 0.1 % above it is refused again.
#[test]
fn c210_a_damping_beyond_what_the_tension_only_segments_follow_is_refused_naming_the_largest() {
    for preset in [Preset::PaperBase, Preset::Suspended] {
        let (p, op) = preset.build();
        let huge = Parameters {
            lumped_axial_damping: 1e9,
            ..p.clone()
        };
        let e = build_simulation(&huge, &op, 0.0).expect_err("1e9 N.s is refused");
        let text = e.to_string();
        assert!(
            text.contains("lumped_axial_damping = 1e9") && text.contains("allowed >= 0 and <="),
            "{text}"
        );
        let fix = e
            .fixes()
            .iter()
            .find(|f| f.sets("lumped_axial_damping"))
            .unwrap_or_else(|| panic!("no damping fix: {text}"));
        let (mut fixed, mut fixed_op) = (huge.clone(), op);
        fix.apply(&mut fixed, &mut fixed_op).unwrap();
        let largest = fixed.lumped_axial_damping;
        // the bound of the message: the static top tension times L0 over 1 mm/s
        let sim = build_simulation(&p, &op, 0.0).unwrap();
        let bound =
            sim.system().statics().top_tension * p.cable_length / p.lumped_segments as f64 / 1e-3;
        assert!(
            largest <= bound && largest > 0.999 * bound,
            "{preset:?}: {largest} against {bound}"
        );
        let out = run_10_s(&fixed, &fixed_op).unwrap_or_else(|e| panic!("{preset:?}: {e}"));
        assert!(out.uav_y > 0.0 && out.top_tension.is_finite(), "{out:?}");
        let above = Parameters {
            lumped_axial_damping: 1.001 * bound,
            ..p.clone()
        };
        assert!(build_simulation(&above, &op, 0.0).is_err(), "{preset:?}");
    }
}

/// C211: a 1 m thick cable (the range's end, EA = 1.5e9 N, some 3.6 kN of drag in 5 m/s) in the
/// lumped model: the static state is found by the homotopy from a soft cable in the same wind
/// (§6.3.2), balanced to 1e-9 of the loads, and runs 10 s with the UAV in the air.
#[test]
fn c211_a_one_metre_thick_cable_balances_in_the_wind_and_runs() {
    let (mut p, op) = Preset::Suspended.build();
    p.cable_diameter = 1.0;
    let text = check_from_for(p.clone(), op, 0, 10.0).unwrap_or_else(|e| panic!("{e}"));
    assert!(text.starts_with("ran 10 s"), "{text}");
    let sim = build_simulation(&p, &op, 0.0).unwrap();
    let s = sim.system().statics();
    assert!(s.uav_y > 1.0 && s.physical, "{s:?}");
}

/// C212: a lift coefficient of 1e-6 N·s² (the range's end) with a cable no lighter UAV lifts
/// (100 km long, 1 kg/m heavy, or a 1 m thick one) was refused without a fix; the refusal now
/// names the lift coefficient (and for the heavy cable the modulus that carries it) at which the
/// named rotor speed suspends the cable, and that configuration runs (after at most the fixes of
/// its own refusals, as C154 applies them).
#[test]
fn c212_rotors_too_weak_for_any_uav_are_refused_naming_the_lift_coefficient_that_works() {
    for (name, value) in [
        ("cable_length", 1e5),
        ("cable_linear_density", 1e3),
        ("cable_diameter", 1.0),
        ("uav_drag_area", 100.0),
    ] {
        for model in [TetherKind::Lumped, TetherKind::Galerkin] {
            let (mut p, op) = Preset::Suspended.build();
            p.tether_model = model;
            p.lift_coefficient = 1e-6;
            tether_model::params::param_spec(name)
                .unwrap()
                .apply(&mut p, value)
                .unwrap();
            let lumped = Parameters {
                tether_model: TetherKind::Lumped,
                ..p.clone()
            };
            let e = build_simulation(&lumped, &op, 0.0).expect_err("no rotor lifts it");
            let fix = e
                .fixes()
                .iter()
                .find(|f| f.sets("lift_coefficient"))
                .unwrap_or_else(|| panic!("{name} = {value}: no lift fix: {e}"));
            assert!(e.to_string().contains(&fix.to_string()), "{e}");
            let text = check_from_for(p, op, 4, 10.0)
                .unwrap_or_else(|e| panic!("{name} = {value} {model:?}: {e}"));
            assert!(text.contains("lift_coefficient >="), "{text}");
        }
    }
}
