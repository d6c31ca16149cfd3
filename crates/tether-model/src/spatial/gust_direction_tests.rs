//! Checks of the gust from any direction on the rigid body (docs/model.md §15.5, Appendix A.13).

use crate::loads::gust;
use crate::numerics::math;
use crate::params::{IntegratorKind, OperatingPoint, Parameters, TetherKind, UavDynamics};
use crate::system::Outputs;
use crate::wind::WindField;
use crate::{build_simulation, InputSignal, Inputs};

/// The rigid body under RK4 (the fixed step makes the runs comparable sample by sample), the
/// paper's gust turned by `gust_direction`.
fn rigid(gust_direction: f64) -> Parameters {
    Parameters {
        uav_dynamics: UavDynamics::RigidBody,
        integrator: IntegratorKind::Rk4,
        gust_direction,
        ..Parameters::default()
    }
}

/// The outputs every 0.25 s up to `end` s at the static state's rotor speeds.
fn run(p: &Parameters, op: &OperatingPoint, end: f64) -> Vec<Outputs> {
    let mut sim = build_simulation(p, op, 0.0).unwrap();
    let u = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        wind_direction: op.wind_direction,
        ..Default::default()
    });
    let steps = (end / 0.25).round() as usize;
    (1..=steps)
        .map(|k| {
            sim.advance(k as f64 * 0.25, &u).unwrap();
            sim.outputs(&u)
        })
        .collect()
}

/// C126: a gust from 90° (towards +z, the convention of `wind_direction`: from +x towards +z)
/// blows the wind at the UAV along +z by exactly the gust of eq (26) and moves the rigid-body
/// UAV out of the plane of the mean wind towards +z; from −90° to −z; along the mean wind (0)
/// the UAV stays in the plane, z = 0 to the bit.
#[test]
fn c126_a_crosswind_gust_moves_the_uav_out_of_the_plane_of_the_mean_wind() {
    let op = OperatingPoint::default();
    let p = rigid(90f64.to_radians());
    let p_minus = rigid(-90f64.to_radians());
    let across = run(&p, &op, 12.0);
    let minus = run(&p_minus, &op, 12.0);
    let along = run(&rigid(0.0), &op, 12.0);
    for (k, o) in across.iter().enumerate() {
        let t = (k + 1) as f64 * 0.25;
        // the mean wind stays along x (wind_direction); the gust is along z
        assert!((o.wind_z - gust(&p, t)).abs() < 1e-12, "{t}: {}", o.wind_z);
        assert!((o.wind_x - op.wind_speed).abs() < 1e-12 * op.wind_speed);
        assert!((o.total_wind_speed - op.wind_speed).abs() < 1e-12);
    }
    assert!(along.iter().all(|o| o.uav_z == 0.0 && o.wind_z == 0.0));
    let max_z = across.iter().map(|o| o.uav_z).fold(f64::MIN, f64::max);
    let min_z = across.iter().map(|o| o.uav_z).fold(f64::MAX, f64::min);
    let min_minus = minus.iter().map(|o| o.uav_z).fold(f64::MAX, f64::min);
    eprintln!("C126: uav_z from 90°: {min_z:.4} .. {max_z:.4} m; from -90°: min {min_minus:.4} m");
    // towards +z, by a sizeable amount (a 6 m/s gust for 6 s), and not the other way
    assert!(max_z > 1.0, "{max_z}");
    assert!(min_z > -0.1 * max_z, "{min_z}");
    assert!(min_minus < -1.0, "{min_minus}");
    // the mean-wind plane is a mirror plane of the static state: the two answers agree in size
    assert!(
        (max_z + min_minus).abs() < 0.2 * max_z,
        "{max_z} {min_minus}"
    );
}

/// C127: turning the mean wind by 30° with the gust direction held (90°, relative to the mean
/// wind) turns the whole solution: the same tensions to 1e-9, the positions turned by 30°.
#[test]
fn c127_a_turned_mean_wind_with_the_gust_direction_held_turns_the_solution() {
    let op = OperatingPoint::default();
    let turned_op = OperatingPoint {
        wind_direction: 30f64.to_radians(),
        ..op
    };
    let p = rigid(90f64.to_radians());
    let a = run(&p, &op, 12.0);
    let b = run(&p, &turned_op, 12.0);
    let (s, c) = math::sin_cos(turned_op.wind_direction);
    let (mut position, mut tension) = (0.0f64, 0.0f64);
    for (a, b) in a.iter().zip(&b) {
        let scale = math::hypot(a.uav_x, a.uav_y);
        // (x, z) turned by ψ about the vertical: x' = x c − z s, z' = x s + z c
        position = position
            .max((a.uav_x * c - a.uav_z * s - b.uav_x).abs() / scale)
            .max((a.uav_y - b.uav_y).abs() / scale)
            .max((a.uav_x * s + a.uav_z * c - b.uav_z).abs() / scale);
        tension = tension
            .max((a.top_tension - b.top_tension).abs() / a.top_tension)
            .max((a.bottom_tension - b.bottom_tension).abs() / a.bottom_tension);
    }
    eprintln!("C127: position {position:e}, tension {tension:e}");
    assert!(a.iter().any(|o| o.uav_z.abs() > 1.0));
    assert!(position < 1e-9, "{position}");
    assert!(tension < 1e-9, "{tension}");
}

/// C128: `gust_direction` = 0 is the paper's gust to the bit: the three-dimensional wind's
/// along-wind and vertical components are the planar field's ([`WindField::at`], which the
/// golden trajectories run), with turbulence and shear too, and the lateral one is v′ alone.
#[test]
fn c128_a_gust_along_the_mean_wind_is_the_planar_wind_to_the_bit() {
    let p = Parameters {
        turbulence_intensity: 0.15,
        wind_shear_exponent: 0.14,
        gust_start: 1.0,
        ..Parameters::default()
    };
    let u = Inputs {
        wind_speed: 5.0,
        vertical_wind_speed: 0.3,
        ..Default::default()
    };
    let mut planar = WindField::new(&p, u.wind_speed);
    let mut spatial = WindField::with_lateral(&p, u.wind_speed);
    let mut turned_field = WindField::with_lateral(&p, u.wind_speed);
    let turned = Parameters {
        gust_direction: 0.5,
        ..p.clone()
    };
    for k in 0..400 {
        let (t, z) = (0.02 * k as f64, 10.0 + 0.4 * k as f64);
        let [along, vertical] = planar.at(&p, &u, t, z);
        let w = spatial.components_at(&p, &u, t, z);
        assert_eq!(w.along.to_bits(), along.to_bits(), "{t}");
        assert_eq!(w.vertical.to_bits(), vertical.to_bits(), "{t}");
        // the turned gust adds g sin ψ_g across and g (cos ψ_g − 1) along, on the same v′
        let v = turned_field.components_at(&turned, &u, t, z);
        let g = gust(&p, t);
        assert!((v.lateral - w.lateral - g * math::sin(0.5f64)).abs() < 1e-12);
        assert!((v.along - w.along - g * (math::cos(0.5f64) - 1.0)).abs() < 1e-12);
    }
}

/// C129: the planar models refuse a turned gust naming `uav_dynamics` = 2 (and, for the Galerkin
/// model, `tether_model` = lumped), the way they refuse a `wind_direction`; without a gust the
/// direction is moot and accepted; the rigid body accepts it.
#[test]
fn c129_the_planar_models_refuse_a_turned_gust_naming_the_rigid_body() {
    let op = OperatingPoint::default();
    for tether_model in [TetherKind::Lumped, TetherKind::Galerkin] {
        let p = Parameters {
            tether_model,
            gust_direction: 0.4,
            ..Parameters::default()
        };
        let e = build_simulation(&p, &op, 0.0).unwrap_err().to_string();
        assert!(
            e.contains("gust_direction = 0.4") && e.contains("uav_dynamics = 2"),
            "{e}"
        );
        assert_eq!(
            e.contains("tether_model = 1"),
            tether_model == TetherKind::Galerkin,
            "{e}"
        );
        let calm = Parameters {
            gust_amplitude: 0.0,
            ..p.clone()
        };
        assert!(calm.validate_gust_direction().is_ok());
    }
    assert!(rigid(0.4).validate().is_ok());
}
