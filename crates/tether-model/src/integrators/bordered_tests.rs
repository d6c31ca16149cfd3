//! C136: the bordered Jacobian of the rigid body on the 3-D cable against a dense one, and its
//! Newton solve against the dense LU.

use super::bordered::BorderedJacobian;
use super::dense::DenseJacobian;
use crate::numerics::math;
use crate::params::{IntegratorKind, OperatingPoint, Parameters, UavDynamics};
use crate::signals::InputSignal;
use crate::simulation::Simulation;
use crate::spatial::SpatialSystem;
use crate::system::Inputs;
use crate::system::TetherSystem;

/// A moving 3-D state: the wind from 30°, the tether 0.1 m below the centre of mass (the tension
/// turns the body, so the attitude couples to the cable), lagging motors optional, after 3 s of
/// the gust.
fn moving(segments: usize, motors: bool) -> (SpatialSystem, Vec<f64>, InputSignal) {
    let p = Parameters {
        uav_dynamics: UavDynamics::RigidBody,
        integrator: IntegratorKind::Rk4,
        lumped_segments: segments,
        tether_attachment_offset_z: 0.1,
        motor_time_constant: if motors { 0.03 } else { 0.0 },
        ..Parameters::default()
    };
    let op = OperatingPoint {
        wind_direction: 30f64.to_radians(),
        ..OperatingPoint::default()
    };
    let sys = SpatialSystem::new(&p, &op).unwrap();
    let u = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds.map(|w| w * 1.002),
        wind_direction: op.wind_direction,
        ..Default::default()
    });
    let mut sim = Simulation::new(sys.clone(), 0.0);
    sim.advance(3.0, &u).unwrap();
    (sys, sim.state().to_vec(), u)
}

/// C136: the coloured differences (27 evaluations of f, 35 with lagging motors) give the dense
/// Jacobian's entries to within the forward differences' error, the dense one has nothing outside
/// the bordered shape, and the block elimination solves M y = b as the dense LU does.
#[test]
fn c136_bordered_jacobian_is_the_dense_one_and_solves_the_newton_matrix() {
    for (segments, motors) in [(8, false), (7, true), (2, false)] {
        let (mut sys, x, u) = moving(segments, motors);
        let (n, b) = sys.bordered_chain().unwrap();
        let half = 3 * n + b;
        assert_eq!(2 * half, x.len());
        let mut bordered = BorderedJacobian::new(n, b);
        let evaluations = bordered.evaluate_by_differences(&mut sys, 3.0, &x, &u);
        let expected = if n >= 3 {
            1 + 2 * (9 + b - 3)
        } else {
            1 + 2 * (9 + b)
        };
        assert_eq!(evaluations as usize, expected, "N = {segments}");
        let mut dense = DenseJacobian::new(half);
        dense.evaluate(&mut sys, 3.0, &x, &u);
        let (mut worst, mut outside, mut scale) = (0.0f64, 0.0f64, 0.0f64);
        let mut column = vec![0.0; half];
        let mut out = vec![0.0; half];
        for (structured, full) in [
            (&bordered.positions, &dense.positions),
            (&bordered.velocities, &dense.velocities),
        ] {
            for k in 0..half {
                column.iter_mut().for_each(|c| *c = 0.0);
                column[k] = 1.0;
                structured.apply(&column, &mut out);
                for row in 0..half {
                    let d: f64 = full[(row, k)];
                    scale = scale.max(d.abs());
                    // in the shape: node rows see node columns within one, the last node and
                    // the body see each other
                    let node = |i: usize| (i < 3 * n).then_some(i / 3);
                    let inside = match (node(row), node(k)) {
                        (Some(i), Some(j)) => i.abs_diff(j) <= 1,
                        (Some(i), None) | (None, Some(i)) => i + 1 == n,
                        (None, None) => true,
                    };
                    if inside {
                        worst = worst.max((out[row] - d).abs());
                    } else {
                        outside = outside.max(d.abs());
                        assert_eq!(out[row], 0.0);
                    }
                }
            }
        }
        assert!(scale > 1.0, "N = {segments}: a coupled Jacobian ({scale})");
        assert!(
            outside == 0.0,
            "N = {segments}: {outside} outside the shape"
        );
        assert!(worst <= 1e-6 * scale, "N = {segments}: {worst} of {scale}");
        // the Newton matrix for a large hγ, far from the identity
        let hg = 0.02;
        assert!(bordered.factor(hg) && dense.factor(hg));
        let rhs: Vec<f64> = (0..half).map(|i| math::sin(i as f64 * 0.37)).collect();
        let (mut y, mut z) = (rhs.clone(), rhs.clone());
        bordered.solve(&mut y);
        dense.solve(&mut z);
        let mut rv = vec![0.0; half];
        let mut rr = vec![0.0; half];
        bordered.velocities.apply(&y, &mut rv);
        bordered.positions.apply(&y, &mut rr);
        let residual = (0..half)
            .map(|i| (y[i] - hg * rv[i] - hg * hg * rr[i] - rhs[i]).abs())
            .fold(0.0, f64::max);
        let size = rr.iter().fold(0.0f64, |m, v| m.max((hg * hg * v).abs()));
        assert!(
            size > 1e-3,
            "N = {segments}: M is not the identity ({size})"
        );
        assert!(residual < 1e-12, "N = {segments}: residual {residual:e}");
        let difference = y
            .iter()
            .zip(&z)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let magnitude = y.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        assert!(
            difference <= 1e-5 * magnitude,
            "N = {segments}: against the dense solve {difference:e} of {magnitude}"
        );
        // the FMU state's copy refactors to the same solution
        let mut restored = BorderedJacobian::new(n, b);
        assert!(restored.set_values(&bordered.values()) && restored.factor(hg));
        let mut w = rhs.clone();
        restored.solve(&mut w);
        assert_eq!(w, y);
        assert!(!restored.set_values(&bordered.values()[1..]));
    }
}
