//! The lumped chain at rest and its outputs (docs/model.md §6): every node balances, the statics
//! against the continuous cable and with the segment count, the outputs at rest and the cable
//! shape; the motion in [`dynamics`], the force kernels in [`kernels`].

use super::*;
use crate::galerkin::RK4_STABILITY_LIMIT;
use crate::loads;
use crate::numerics::math;
use crate::params::Preset;
use crate::signals::InputSignal;
use crate::simulation::Simulation;

fn inputs(op: &OperatingPoint) -> InputSignal {
    InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    })
}

fn build(p: &Parameters, op: &OperatingPoint) -> LumpedSystem {
    LumpedSystem::new(p, op).unwrap_or_else(|e| panic!("static equilibrium: {e}"))
}

/// Largest force imbalance over the free nodes, relative to the largest force in the problem.
fn static_imbalance(sys: &mut LumpedSystem, op: &OperatingPoint) -> f64 {
    let mut x = vec![0.0; sys.state_len()];
    sys.initial_state(&mut x);
    let f = sys.node_forces(-1.0, &x, &inputs(op).value);
    f.iter().fold(0.0, |m, v| m.max(v[0].abs()).max(v[1].abs()))
}

/// A nearly slack case: a light breeze, no pitch, and the rotors carry the UAV and the cable plus
/// only 0.3 N, so the anchor tension is about 0.3 N and the cable hangs almost vertically.
fn nearly_slack() -> (Parameters, OperatingPoint) {
    let p = Parameters {
        pitch_angle: 0.0,
        ..Parameters::default()
    };
    let need = p.uav_weight() + p.cable_weight() + 0.3;
    let omega = (need / (4.0 * p.lift_coefficient)).sqrt();
    let op = OperatingPoint {
        wind_speed: 0.5,
        rotor_speeds: [omega; 4],
        wind_direction: 0.0,
    };
    (p, op)
}

#[test]
fn every_node_balances_at_rest() {
    let (p_susp, op_susp) = Preset::Suspended.build();
    let (p_base, op_base) = Preset::PaperBase.build();
    let (p_slack, op_slack) = nearly_slack();
    let p_off = Parameters {
        ground_contact: false,
        allow_unphysical_statics: true,
        ..Parameters::default()
    };
    let cases = [
        ("suspended", p_susp, op_susp),
        ("partly grounded", p_base, op_base),
        ("nearly slack", p_slack, op_slack),
        ("ground off", p_off, OperatingPoint::default()),
    ];
    for (name, p, op) in cases {
        for n in [7, 20, 80] {
            let p = Parameters {
                lumped_segments: n,
                ..p.clone()
            };
            let mut sys = build(&p, &op);
            let imbalance = static_imbalance(&mut sys, &op);
            assert!(imbalance < 1e-8, "{name}, N = {n}: imbalance {imbalance} N");
        }
    }
}

#[test]
fn table_1_as_printed_rests_partly_on_the_ground() {
    let (p, op) = Preset::PaperBase.build();
    let sys = build(&p, &op);
    let s = sys.statics();
    assert!(
        (110.0..=125.0).contains(&s.on_ground_length),
        "{} m on the ground",
        s.on_ground_length
    );
    assert!(
        (s.uav_x - 184.0).abs() < 3.0 && (s.uav_y - 42.0).abs() < 3.0,
        "{s:?}"
    );
    assert!(s.physical);
    // The grounded part lies flat: its nodes sit at the penalty depth ρg/k_g.
    let depth = p.cable_linear_density * p.gravity / p.ground_stiffness;
    let grounded = sys.static_positions()[1..]
        .iter()
        .filter(|r| r[1] < 0.0)
        .count();
    assert!(grounded >= 10, "{grounded} grounded nodes");
    // (all but the last, which is where the cable lifts off and is only partly supported)
    for r in &sys.static_positions()[1..grounded] {
        assert!((r[1] + depth).abs() < 1e-3 * depth, "{r:?}");
    }
    // Frictionless ground and no drag on a flat cable in horizontal wind: the anchor force is
    // horizontal (up to the penalty depth over one segment).
    assert!(
        s.bottom_angle.abs() < 2.0 * depth / sys.segment_length(),
        "{}",
        s.bottom_angle
    );
}

#[test]
fn ground_off_is_unphysical_unless_allowed() {
    let p = Parameters {
        ground_contact: false,
        ..Parameters::default()
    };
    match LumpedSystem::new(&p, &OperatingPoint::default()) {
        Err(ModelError::Unphysical(_)) => {}
        other => panic!("expected Unphysical, got {other:?}"),
    }
    let p = Parameters {
        allow_unphysical_statics: true,
        ..p
    };
    assert!(!build(&p, &OperatingPoint::default()).statics().physical);
}

/// With 80 segments the discrete statics approach the continuous solution of docs/model.md §3 (an
/// independent implementation, `crate::statics`): the cable hanging 63 m below the anchor
/// when the ground is off (Table 1 as printed), and the suspended 555 rad/s case. The tolerance
/// covers the discretisation and the 0.08 % static stretch (l is unstretched here, the arc length
/// of the stretched cable there).
#[test]
fn fine_statics_match_the_continuous_cable() {
    use crate::statics::StaticSolution;
    let table_1 = (
        Parameters {
            ground_contact: false,
            allow_unphysical_statics: true,
            ..Parameters::default()
        },
        OperatingPoint::default(),
    );
    for (p, op) in [table_1, Preset::Suspended.build()] {
        let p = Parameters {
            lumped_segments: 80,
            ..p
        };
        let continuous = *StaticSolution::solve(&p, &op).unwrap().summary();
        let lumped = *build(&p, &op).statics();
        eprintln!("lumped N=80 {lumped:?}\ncontinuous  {continuous:?}");
        let moved = math::hypot(
            lumped.uav_x - continuous.uav_x,
            lumped.uav_y - continuous.uav_y,
        );
        assert!(moved < 3e-3 * p.cable_length, "{lumped:?}\n{continuous:?}");
        let rel =
            (lumped.bottom_tension - continuous.bottom_tension).abs() / continuous.bottom_tension;
        assert!(rel < 5e-3, "{lumped:?}\n{continuous:?}");
        assert!(
            (lumped.top_tension - continuous.top_tension).abs() < 1e-9 * continuous.top_tension
        );
        assert!((lumped.top_angle - continuous.top_angle).abs() < 1e-12);
        assert!(
            (lumped.lowest_height - continuous.lowest_height).abs() < 3e-3 * p.cable_length,
            "{lumped:?}\n{continuous:?}"
        );
    }
}

#[test]
fn statics_converge_with_segments() {
    for (p, op) in [Preset::Suspended.build(), Preset::PaperBase.build()] {
        let coarse = *build(&p, &op).statics();
        let fine = *build(
            &Parameters {
                lumped_segments: 80,
                ..p.clone()
            },
            &op,
        )
        .statics();
        // the force-method top tension is the UAV's net load for every N; the anchor force and
        // the UAV position converge with N
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
        assert!(rel(coarse.top_tension, fine.top_tension) < 5e-3);
        assert!(
            rel(coarse.bottom_tension, fine.bottom_tension) < 5e-3,
            "{coarse:?} {fine:?}"
        );
        let moved = math::hypot(coarse.uav_x - fine.uav_x, coarse.uav_y - fine.uav_y);
        assert!(moved < 5e-3 * p.cable_length, "{coarse:?} {fine:?}");
    }
}

#[test]
fn stays_at_rest_without_gust() {
    for preset in [Preset::PaperBase, Preset::Suspended] {
        let (mut p, op) = preset.build();
        p.gust_amplitude = 0.0;
        let mut sim = Simulation::new(build(&p, &op), 0.0);
        sim.advance(60.0, &inputs(&op)).unwrap();
        let n = sim.system().segments();
        let v = &sim.state()[2 * n..];
        let vmax = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(vmax < 1e-6, "{preset:?}: node speed {vmax} m/s after 60 s");
    }
}

#[test]
fn outputs_at_rest_are_the_statics() {
    for (p, op) in [Preset::Suspended.build(), Preset::PaperBase.build()] {
        let mut sys = build(&p, &op);
        let mut x = vec![0.0; sys.state_len()];
        sys.initial_state(&mut x);
        let o = sys.outputs(0.0, &x, &inputs(&op).value);
        let s = *sys.statics();
        assert_eq!(o.top_tension, s.top_tension);
        assert_eq!((o.uav_x, o.uav_y), (s.uav_x, s.uav_y));
        assert_eq!(o.uav_tangential_displacement, 0.0);
        assert_eq!(o.uav_normal_displacement, 0.0);
        assert!(!o.cable_slack && o.min_axial_force > 0.0);
        // at rest the cable holds the UAV against its net load (docs/model.md §3: P(l))
        let rest = loads::uav_loads(&p, op.wind_speed, &op.rotor_speeds, [0.0, 0.0]);
        let expect = math::hypot(rest.force[0], rest.force[1]);
        assert!(
            (o.top_tension - expect).abs() < 1e-9 * expect,
            "{} vs {expect}",
            o.top_tension
        );
        // and the top segment, half a segment lower, carries less by about ρg L0/2 sin θ
        let seg = sys.segment_forces(0.0, &x, &inputs(&op).value);
        let half = 0.5 * p.cable_linear_density * p.gravity * sys.segment_length();
        let drop = expect - seg[sys.segments() - 1];
        assert!(
            (drop - half * math::sin(s.top_angle)).abs() < 0.3 * half,
            "{drop} vs {half}"
        );
        assert_eq!(sys.cable_position(&x, 0.0), [0.0, 0.0]);
        assert_eq!(sys.cable_position(&x, p.cable_length), [s.uav_x, s.uav_y]);
        assert_eq!(
            sys.cable_displacement(&x, 0.37 * p.cable_length),
            [0.0, 0.0]
        );
    }
}

#[test]
fn displacement_basis_is_the_static_top_direction() {
    let (p, op) = Preset::Suspended.build();
    let mut sys = build(&p, &op);
    let mut x = vec![0.0; sys.state_len()];
    sys.initial_state(&mut x);
    let n = sys.segments();
    let a = sys.statics().top_angle;
    // shift the UAV by (0.3 e1 − 0.2 e2)
    x[2 * n - 2] += 0.3 * math::cos(a) + 0.2 * math::sin(a);
    x[2 * n - 1] += 0.3 * math::sin(a) - 0.2 * math::cos(a);
    let o = sys.outputs(0.0, &x, &inputs(&op).value);
    assert!((o.uav_tangential_displacement - 0.3).abs() < 1e-12);
    assert!((o.uav_normal_displacement + 0.2).abs() < 1e-12);
    let d = sys.cable_displacement(&x, p.cable_length);
    assert!((d[0] - 0.3).abs() < 1e-12 && (d[1] + 0.2).abs() < 1e-12);
}

/// docs/model.md §13 (check C56): with one point per node the cable shape is the state's node
/// positions bit for bit, anchor first and UAV last; with fewer points, every point that falls on
/// a node is that node and the others lie on the straight segment between two nodes.
#[test]
fn cable_shape_is_the_nodes_from_anchor_to_uav() {
    let (p, op) = Preset::PaperBase.build();
    let mut sim = Simulation::new(LumpedSystem::new(&p, &op).expect("statics"), 0.0);
    let u = inputs(&op);
    sim.advance(3.0, &u).expect("3 s of gust");
    let x = sim.state().to_vec();
    let n = sim.system().segments();
    let shape = sim.system().cable_shape(&x, n + 1);
    assert_eq!(shape.len(), n + 1);
    assert_eq!(shape[0], [0.0, 0.0]);
    for (i, point) in shape.iter().enumerate().skip(1) {
        assert_eq!(*point, [x[2 * (i - 1)], x[2 * (i - 1) + 1]], "node {i}");
    }
    let o = sim.outputs(&u);
    assert_eq!(shape[n], [o.uav_x, o.uav_y]);
    // 11 points on 20 segments: every other node; 8 points: nodes 0, 20 and points between.
    let half = sim.system().cable_shape(&x, n / 2 + 1);
    for (k, point) in half.iter().enumerate() {
        assert_eq!(*point, shape[2 * k]);
    }
    let seven = sim.system().cable_shape(&x, 8);
    assert_eq!((seven[0], seven[7]), (shape[0], shape[n]));
    let (a, b) = (shape[2], shape[3]); // s = 20/7 segments lies between nodes 2 and 3
    let f = 20.0 / 7.0 - 2.0;
    for d in 0..2 {
        assert!((seven[1][d] - (a[d] + f * (b[d] - a[d]))).abs() < 1e-9);
    }
}

mod dynamics;
mod kernels;
