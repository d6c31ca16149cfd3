//! C137–C138: the 3-D kernel's AVX2 build against the portable one, and the rigid body under its
//! automatic integrator (BDF2 on the bordered Jacobian, docs/model.md §7.16) against RK4 at a fine
//! step.

use super::cable::Cable3;
use crate::lumped::forces::CableConstants;
use crate::numerics::math;
use crate::params::{IntegratorKind, Parameters, Preset, UavDynamics};
use crate::signals::InputSignal;
use crate::studies::run_extremes;
use crate::system::Inputs;
use crate::tether::build_simulation;

/// C137: on a 3-D cable with slack, grounded and taut segments, a zero-length segment, a
/// per-node wind and velocities off the plane, the dispatched kernel (AVX2 where the CPU has it)
/// and the portable build give the same node forces, segment forces and directions to the bit.
#[test]
fn c137_the_3d_kernel_builds_agree_to_the_bit() {
    for n in [2usize, 5, 20, 23] {
        let (mut p, _) = Preset::PaperBase.build();
        p.lumped_segments = n;
        let c = CableConstants::new(&p);
        let l0 = c.segment_length;
        let mut cable = Cable3::new(n);
        for i in 1..=n {
            let s = i as f64;
            // below ground near the anchor, stretched in the middle, slack near the top
            let height = if i < n / 3 { -0.01 * s } else { 0.6 * l0 * s };
            let x = if i == n / 2 { 0.0 } else { 0.75 * l0 * s };
            cable.set_node(
                i,
                [x, height, 0.05 * s * s],
                [
                    0.1 * math::sin(s * 0.7),
                    -0.05 * s,
                    0.2 * math::cos(s * 1.3),
                ],
            );
            cable.set_wind(i, [6.0 + 0.1 * s, 0.3, -1.0 + 0.05 * s]);
        }
        if n > 4 {
            // a zero-length segment
            let r = [0.75 * l0 * 3.0, 0.6 * l0 * 3.0, 0.45];
            cable.set_node(3, r, [0.0; 3]);
            cable.set_node(4, r, [0.0; 3]);
        }
        let mut portable = cable.clone();
        cable.evaluate(&c, &p);
        portable.evaluate_impl(&c, &p);
        let forces = cable.forces();
        assert!(forces.contains(&0.0) && forces.iter().any(|&f| f > 0.0));
        for i in 1..=n {
            let (a, b) = (cable.node_force(i), portable.node_force(i));
            assert!(a.iter().all(|v| v.is_finite()), "N = {n}, node {i}: {a:?}");
            assert_eq!(
                a.map(f64::to_bits),
                b.map(f64::to_bits),
                "N = {n}, node {i}"
            );
        }
        for j in 0..n {
            assert_eq!(cable.direction(j), portable.direction(j), "segment {j}");
        }
        assert_eq!(cable.forces(), portable.forces());
    }
}

/// C138: the base case (N = 20, the paper's gust, 40 s) on the rigid body: the automatic
/// integrator is BDF2 (on the bordered Jacobian), and its extremes (top tension, u1, u2 at the
/// 0.05 s communication points) follow RK4 at 0.5 ms as closely as the planar point mass's BDF2
/// follows its own fine RK4 (within 2× of it and below 5e-3 relative), and as ESDIRK's on the dense
/// Jacobian (the rigid body's integrator before, docs/model.md §17.3) did; the UAV position at
/// every point within 1 cm.
#[test]
fn c138_the_rigid_body_under_bdf2_follows_fine_rk4() {
    let (p, op) = Preset::PaperBase.build();
    let rigid = Parameters {
        uav_dynamics: UavDynamics::RigidBody,
        ..p.clone()
    };
    let fine = |p: &Parameters| Parameters {
        integrator: IntegratorKind::Rk4,
        solver_step: 5e-4,
        ..p.clone()
    };
    let esdirk = Parameters {
        integrator: IntegratorKind::Esdirk,
        ..rigid.clone()
    };
    assert_eq!(
        build_simulation(&rigid, &op, 0.0).unwrap().method().name(),
        "bdf2"
    );
    let (t, h) = (40.0, 0.05);
    let extremes = |p: &Parameters| run_extremes(p, &op, t, h).unwrap().0;
    let (rigid_fine, planar_fine) = (extremes(&fine(&rigid)), extremes(&fine(&p)));
    let (d_rigid, which) = extremes(&rigid).deviation_from(&rigid_fine);
    let (d_planar, _) = extremes(&p).deviation_from(&planar_fine);
    let (d_esdirk, _) = extremes(&esdirk).deviation_from(&rigid_fine);
    eprintln!("C138: rigid BDF2 {d_rigid:.2e} ({which}), planar BDF2 {d_planar:.2e}, rigid ESDIRK {d_esdirk:.2e}");
    assert!(d_rigid < 5e-3, "{d_rigid:e} in {which}");
    assert!(
        d_rigid < 2.0 * d_planar.max(d_esdirk),
        "{d_rigid:e} against {d_planar:e}, {d_esdirk:e}"
    );
    // the positions along the way
    let u = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    });
    let mut auto = build_simulation(&rigid, &op, 0.0).unwrap();
    let mut reference = build_simulation(&fine(&rigid), &op, 0.0).unwrap();
    let (mut position, mut swing) = (0.0f64, 0.0f64);
    let start = reference.outputs(&u);
    for k in 1..=(t / h) as usize {
        let tk = k as f64 * h;
        auto.advance(tk, &u).unwrap();
        reference.advance(tk, &u).unwrap();
        let (a, b) = (auto.outputs(&u), reference.outputs(&u));
        position = position
            .max((a.uav_x - b.uav_x).abs())
            .max((a.uav_y - b.uav_y).abs())
            .max((a.uav_z - b.uav_z).abs());
        swing = swing.max((b.uav_y - start.uav_y).abs());
    }
    eprintln!("C138: position {position:.2e} m over a swing of {swing:.1} m");
    assert!(swing > 1.0, "the gust moves the UAV: {swing} m");
    assert!(position < 1e-2, "position {position:e} m");
}
