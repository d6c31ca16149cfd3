//! The parameter tables' own checks.

use super::*;
use crate::numerics::math;

#[test]
fn defaults_are_valid_and_match_table_1() {
    let p = Parameters::default();
    p.validate().unwrap();
    assert_eq!(p.cable_length, 200.0);
    assert!(
        (p.axial_stiffness() - 1.867e9 * std::f64::consts::PI * math::powi(0.0034f64, 2) / 4.0)
            .abs()
            < 1e-9
    );
    assert!((p.cable_weight() - 24.525).abs() < 1e-9);
    assert!((p.uav_weight() - 56.898).abs() < 1e-9);
}

#[test]
fn every_preset_is_valid() {
    for (preset, name) in Preset::ALL {
        let (p, op) = preset.build();
        p.validate().unwrap();
        validate_operating_point(&op).unwrap();
        assert_eq!(Preset::from_name(name), Some(preset));
        assert_eq!(preset.name(), name);
    }
}

#[test]
fn out_of_range_names_parameter_value_and_range() {
    let p = Parameters {
        cable_length: -3.0,
        ..Parameters::default()
    };
    let e = p.validate().unwrap_err();
    assert_eq!(e.name, "cable_length");
    assert_eq!(e.value, -3.0);
    let msg = e.to_string();
    assert!(
        msg.contains("cable_length") && msg.contains("-3") && msg.contains("> 0"),
        "{msg}"
    );
}

#[test]
fn nan_and_fractional_integers_are_rejected() {
    let mut p = Parameters::default();
    assert!(p.set_by_name("cable_diameter", f64::NAN).is_err());
    assert!(p.set_by_name("galerkin_modes", 2.5).is_err());
    assert!(p.set_by_name("galerkin_modes", 0.0).is_err());
    assert!(p.set_by_name("tether_model", 3.0).is_err());
    assert!(p
        .set_by_name("no_such_parameter", 1.0)
        .unwrap_err()
        .contains("unknown"));
    assert_eq!(
        p,
        Parameters::default(),
        "rejected values must leave the parameters unchanged"
    );
    p.set_by_name("galerkin_modes", 8.0).unwrap();
    assert_eq!(p.galerkin_modes, 8);
    p.set_by_name("tether_model", 2.0).unwrap();
    assert_eq!(p.tether_model, TetherKind::Galerkin);
}

#[test]
fn table_round_trips_every_value() {
    let p = Parameters::default();
    for spec in PARAMETERS {
        let mut q = Parameters::default();
        let v = (spec.get)(&p);
        spec.apply(&mut q, v).unwrap();
        assert_eq!(q, p, "{}", spec.name);
    }
}

#[test]
fn copy_tunable_from_copies_exactly_the_tunable_parameters() {
    let defaults = Parameters::default();
    for spec in PARAMETERS {
        let mut changed = defaults.clone();
        spec.apply(&mut changed, spec.another_valid_value(&defaults))
            .unwrap();
        assert_ne!(changed, defaults, "{}", spec.name);
        let mut target = defaults.clone();
        target.copy_tunable_from(&changed);
        let expected = if spec.tunable { &changed } else { &defaults };
        assert_eq!(&target, expected, "{}", spec.name);
    }
}

#[test]
fn bad_operating_point_is_named() {
    let op = OperatingPoint {
        wind_speed: 5.0,
        rotor_speeds: [482.0, 482.0, -1.0, 482.0],
        wind_direction: 0.0,
    };
    assert_eq!(
        validate_operating_point(&op).unwrap_err().name,
        "rotor_speed_3"
    );
}

/// The integrators' one table: each value is its position, the FMU's items are its names, and the
/// `integrator` parameter reads back every integrator by its value.
#[test]
fn integrator_numbers_and_names_come_from_one_table() {
    let spec = param_spec("integrator").unwrap();
    let ParamKind::Selector { items, first, .. } = spec.kind else {
        panic!("integrator is a selector");
    };
    assert_eq!(first, 0);
    assert_eq!(items.len(), IntegratorKind::ALL.len());
    for (i, (kind, name, description)) in IntegratorKind::ALL.into_iter().enumerate() {
        assert_eq!(kind.value(), i as f64, "{name}");
        assert_eq!(items[i], (name, description));
        assert_eq!(kind.name(), name);
        assert_eq!(IntegratorKind::from_value(i as f64), Some(kind));
        let mut p = Parameters::default();
        spec.apply(&mut p, kind.value()).unwrap();
        assert_eq!(p.integrator, kind);
    }
    assert_eq!(IntegratorKind::from_value(6.0), None);
}

/// The operating point's defaults and ranges are the input table's.
#[test]
fn operating_point_defaults_and_ranges_are_the_input_table() {
    let op = OperatingPoint::default();
    assert_eq!(op.wind_speed, INPUTS[0].default);
    assert_eq!(op.rotor_speeds, [INPUTS[1].default; 4]);
    validate_operating_point(&op).unwrap();
    for (i, input) in INPUTS.iter().enumerate().take(5) {
        let mut bad = op;
        let mut values = [
            op.wind_speed,
            op.rotor_speeds[0],
            op.rotor_speeds[1],
            op.rotor_speeds[2],
            op.rotor_speeds[3],
        ];
        values[i] = input.max * 1.5 + 1.0;
        bad.wind_speed = values[0];
        bad.rotor_speeds = [values[1], values[2], values[3], values[4]];
        let e = validate_operating_point(&bad).unwrap_err();
        assert_eq!(e.name, input.name);
        assert_eq!(e.allowed, input.allowed());
    }
}
