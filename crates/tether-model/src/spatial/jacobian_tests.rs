//! C205: the rigid body's own bordered Jacobian (closed-form cable blocks, the body by
//! differences of the body alone, docs/model.md §7.16) against central differences of the whole
//! f on moving states with taut, slack and grounded segments, a sheared wind and lagging motors.

use nalgebra::{Quaternion, Vector3};

use super::SpatialSystem;
use crate::numerics::math;
use crate::numerics::Bordered;
use crate::params::{IntegratorKind, OperatingPoint, Parameters, Preset, UavDynamics};
use crate::signals::Inputs;
use crate::system::TetherSystem;

/// Deterministic values in [−1, 1].
fn pseudo_random(k: usize) -> f64 {
    let v = math::sin(k as f64 * 12.9898 + 0.5) * 43758.5453;
    2.0 * (v - v.floor()) - 1.0
}

/// The system: Table 1 at 555 rad/s (the suspended case) with tangential drag, the wind from 30°, the tether 0.1 m below and
/// 0.05 m ahead of the centre of mass (the tension turns the body), optionally a power-law shear
/// and lagging motors.
fn system(segments: usize, shear: f64, motors: bool) -> (SpatialSystem, Inputs) {
    let (p, op) = Preset::Suspended.build();
    let p = Parameters {
        uav_dynamics: UavDynamics::RigidBody,
        integrator: IntegratorKind::Rk4,
        lumped_segments: segments,
        cable_tangential_drag_coefficient: 0.2,
        wind_shear_exponent: shear,
        tether_attachment_offset_x: 0.05,
        tether_attachment_offset_z: 0.1,
        motor_time_constant: if motors { 0.03 } else { 0.0 },
        ..p
    };
    let op = OperatingPoint {
        wind_direction: 30f64.to_radians(),
        ..op
    };
    let sys = SpatialSystem::new(&p, &op).unwrap();
    let u = Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: [1.003, 0.998, 1.001, 0.996].map(|f| f * op.rotor_speeds[0]),
        wind_direction: op.wind_direction,
        ..Default::default()
    };
    (sys, u)
}

/// A moving state: the static one with node velocities and a UAV velocity of up to 0.3 m/s,
/// body rates of up to 0.2 rad/s (q̇ = ½ q ⊗ (0, ω)), rotor speeds off their commands, node
/// offsets of up to `jitter` (m), and the nodes `grounded` put under the ground, bunched up
/// (their segments slack).
fn moving_state(sys: &SpatialSystem, seed: usize, jitter: f64, grounded: usize) -> Vec<f64> {
    let lay = sys.layout;
    let mut x = vec![0.0; sys.state_len()];
    sys.initial_state(&mut x);
    let l0 = sys.params.cable_length / lay.segments as f64;
    for i in 1..lay.segments {
        let (r, v) = (lay.node_position(i), lay.node_velocity(i));
        for k in 0..3 {
            x[r + k] += jitter * pseudo_random(seed + 7 * r + k);
            x[v + k] = 0.3 * pseudo_random(seed + 11 * v + k);
        }
        if i <= grounded {
            x[r] = 0.8 * l0 * i as f64;
            x[r + 1] = -0.05 * i as f64;
            x[r + 2] = 0.1 * pseudo_random(seed + i);
        }
    }
    let rv = lay.uav_velocity();
    for k in 0..3 {
        x[rv + k] = 0.3 * pseudo_random(seed + 101 + k);
    }
    let omega = Vector3::from_fn(|k, _| 0.2 * pseudo_random(seed + 201 + k));
    let a = lay.attitude();
    let q = Quaternion::new(x[a], x[a + 1], x[a + 2], x[a + 3]);
    let q_dot = q * Quaternion::from_imag(omega) * 0.5;
    let ar = lay.attitude_rate();
    x[ar..ar + 4].copy_from_slice(&[q_dot.w, q_dot.i, q_dot.j, q_dot.k]);
    if lay.motors {
        for i in 0..4 {
            x[lay.rotor_speed(i)] = 540.0 * (1.0 + 0.01 * pseudo_random(seed + 301 + i));
        }
    }
    x
}

/// The segments' strains and forces and the nodes' heights at `x`, after one evaluation.
fn regime(sys: &mut SpatialSystem, x: &[f64], u: &Inputs) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut dx = vec![0.0; x.len()];
    sys.derivative(0.0, x, u, &mut dx);
    let cable = &sys.inner.cable;
    let l0 = sys.inner.constants.segment_length;
    let strains = cable.lengths().iter().map(|l| l / l0 - 1.0).collect();
    (strains, cable.forces().to_vec(), cable.heights().to_vec())
}

/// The largest mismatch between the model's Jacobian and central differences of f, each entry
/// against the largest entry of its row (of ∂a/∂r or of ∂a/∂v) in either.
fn mismatch(sys: &mut SpatialSystem, x: &[f64], u: &Inputs) -> f64 {
    let (n, b) = sys.bordered_chain().unwrap();
    let (mut positions, mut velocities) = (Bordered::new(n, b), Bordered::new(n, b));
    assert_eq!(
        sys.bordered_jacobian(0.0, x, u, &mut positions, &mut velocities),
        Some(1)
    );
    mismatch_of(sys, x, u, &positions, &velocities)
}

/// [`mismatch`] of the given matrices.
fn mismatch_of(
    sys: &mut SpatialSystem,
    x: &[f64],
    u: &Inputs,
    positions: &Bordered,
    velocities: &Bordered,
) -> f64 {
    let (n, b) = sys.bordered_chain().unwrap();
    let half = 3 * n + b;
    let mut worst = 0.0f64;
    let (mut plus, mut minus) = (vec![0.0; x.len()], vec![0.0; x.len()]);
    let (mut unit, mut column) = (vec![0.0; half], vec![0.0; half]);
    for (offset, model) in [(0, positions), (half, velocities)] {
        let mut reference = vec![vec![0.0; half]; half];
        let mut ours = vec![vec![0.0; half]; half];
        for k in 0..half {
            let mut xs = x.to_vec();
            // large enough that the rounding of forces of 1e5 N (a node pressed into the
            // ground) stays below 1e-6 of the rows' entries, small enough for the truncation
            let h = 1e-4;
            xs[offset + k] = x[offset + k] + h;
            sys.derivative(0.0, &xs, u, &mut plus);
            xs[offset + k] = x[offset + k] - h;
            sys.derivative(0.0, &xs, u, &mut minus);
            unit.iter_mut().for_each(|v| *v = 0.0);
            unit[k] = 1.0;
            model.apply(&unit, &mut column);
            for row in 0..half {
                reference[row][k] = (plus[half + row] - minus[half + row]) / (2.0 * h);
                ours[row][k] = column[row];
            }
        }
        for row in 0..half {
            let scale = reference[row]
                .iter()
                .chain(&ours[row])
                .fold(0.0f64, |m, v| m.max(v.abs()));
            if scale == 0.0 {
                continue; // both zero (a rotor speed's rate depends on no position)
            }
            for k in 0..half {
                worst = worst.max((ours[row][k] - reference[row][k]).abs() / scale);
            }
        }
    }
    worst
}

/// C205: on moving states (taut; slack and under the ground near the anchor; in a sheared wind;
/// with lagging motors; N = 2, 3, 8, 12) the model's bordered Jacobian equals the central
/// differences of the whole f within 1e-6 of the largest entry of each row, and each state
/// exercises what it is meant to (stretched and slack segments away from the law's kink, nodes
/// under the ground).
#[test]
fn c205_the_rigid_bodys_own_jacobian_is_the_differences_of_f() {
    // (segments, shear exponent, motors, node jitter (m), nodes under the ground)
    let cases = [
        (8, 0.0, false, 0.0, 0),
        (8, 0.14, false, 0.02, 0),
        (12, 0.0, false, 0.05, 3),
        (12, 0.3, true, 0.0, 4),
        (3, 0.0, true, 0.0, 1),
        (2, 0.0, false, 0.0, 0),
    ];
    for (seed, &(segments, shear, motors, jitter, grounded)) in cases.iter().enumerate() {
        let (mut sys, u) = system(segments, shear, motors);
        let x = moving_state(&sys, 17 * seed, jitter, grounded);
        let (strains, forces, heights) = regime(&mut sys, &x, &u);
        let label = format!("N = {segments}, shear {shear}, motors {motors}");
        // central differences of ±1e-4 stay on one side of every kink
        for (j, (&s, &f)) in strains.iter().zip(&forces).enumerate() {
            assert!(s.abs() > 1e-4, "{label}: segment {j} at the kink ({s:e})");
            assert!(f == 0.0 || f > 1e-3, "{label}: segment {j}'s damping kink");
        }
        for (i, &y) in heights.iter().enumerate().skip(1) {
            assert!(y.abs() > 1e-3, "{label}: node {i} on the ground ({y})");
        }
        assert!(
            forces.iter().any(|&f| f > 0.0),
            "{label}: nothing stretched"
        );
        if grounded > 0 {
            assert!(forces.contains(&0.0), "{label}: nothing slack");
            assert!(
                heights.iter().any(|&y| y < 0.0),
                "{label}: nothing grounded"
            );
        }
        let worst = mismatch(&mut sys, &x, &u);
        assert!(worst < 1e-6, "{label}: worst relative mismatch {worst:e}");
    }
}

/// C205: the check sees a missing term: in a sheared wind, the cable blocks without the drag's
/// change with the wind's height gradient (what the planar chain's Jacobian leaves out, §7.14)
/// fail it.
#[test]
fn c205_the_check_sees_the_shear_term() {
    let (mut sys, u) = system(8, 0.3, false);
    let x = moving_state(&sys, 3, 0.02, 0);
    let (n, b) = sys.bordered_chain().unwrap();
    let (mut positions, mut velocities) = (Bordered::new(n, b), Bordered::new(n, b));
    sys.own_jacobian(0.0, &x, &u, &mut positions, &mut velocities);
    let with = mismatch_of(&mut sys, &x, &u, &positions, &velocities);
    assert!(with < 1e-6, "with the shear term: {with:e}");
    // the cable blocks again from a fresh evaluation at x, without the gradient
    let mut dx = vec![0.0; x.len()];
    sys.derivative(0.0, &x, &u, &mut dx);
    let inner = &*sys.inner;
    super::jacobian::cable_blocks(
        &inner.cable,
        &inner.constants,
        &sys.params,
        None,
        &mut positions,
        &mut velocities,
    );
    let worst = mismatch_of(&mut sys, &x, &u, &positions, &velocities);
    assert!(worst > 1e-5, "without the shear term: {worst:e}");
}
