//! The lumped chain in motion (docs/model.md §6, §9.9): energy conservation without dissipation
//! (C12 on the chain), slack segments, the domain checks, the stable step, the mirrored wind (C16),
//! the nearly slack cable in a gust and the touchdown caught at its step.

use super::*;
use crate::numerics::math;

/// Total mechanical energy with a constant (dead) lift load and no drag, damping or ground.
fn energy(sys: &LumpedSystem, x: &[f64], lift_force: [f64; 2]) -> (f64, f64) {
    let p = sys.parameters();
    let n = sys.segments();
    let l0 = sys.segment_length();
    let ea = p.axial_stiffness();
    let mut kinetic = 0.0;
    let mut potential = 0.0;
    let mut prev = [0.0, 0.0];
    for i in 1..=n {
        let r = [x[2 * (i - 1)], x[2 * (i - 1) + 1]];
        let v = [x[2 * n + 2 * (i - 1)], x[2 * n + 2 * (i - 1) + 1]];
        let m = sys.node_mass(i);
        kinetic += 0.5 * m * (v[0] * v[0] + v[1] * v[1]);
        potential += m * p.gravity * r[1];
        let stretch = (math::hypot(r[0] - prev[0], r[1] - prev[1]) - l0).max(0.0);
        potential += 0.5 * ea / l0 * stretch * stretch;
        prev = r;
    }
    potential -= lift_force[0] * prev[0] + lift_force[1] * prev[1];
    (kinetic, kinetic + potential)
}

#[test]
fn energy_is_conserved_without_dissipation() {
    let (mut p, op) = Preset::Suspended.build();
    p.cable_normal_drag_coefficient = 0.0;
    p.uav_drag_area = 0.0;
    p.lumped_axial_damping = 0.0;
    p.ground_contact = false;
    p.gust_amplitude = 0.0;
    // the default integrator (BDF2 on the chain) at a tolerance that resolves a drift of 1e-5 of
    // the kinetic energy: at the default 1e-4 its numerical dissipation is 2.4e-4 of it
    p.relative_tolerance = 1e-7;
    let sys = build(&p, &op);
    // Released at rest from the equilibrium at 5 m/s into a steady 7 m/s wind: the lift steps up
    // and stays constant, a dead load with potential −F_L·r_UAV.
    let run = Inputs {
        wind_speed: 7.0,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    };
    let lift = loads::total_lift(&p, 7.0, &op.rotor_speeds);
    let lift_force = [
        lift * math::sin(p.pitch_angle),
        lift * math::cos(p.pitch_angle),
    ];
    let mut sim = Simulation::new(sys, 0.0);
    let (_, e0) = energy(sim.system(), sim.state(), lift_force);
    let mut ke_max: f64 = 0.0;
    let mut drift: f64 = 0.0;
    for k in 1..=200 {
        sim.advance(0.1 * k as f64, &InputSignal::constant(run))
            .unwrap();
        let (ke, e) = energy(sim.system(), sim.state(), lift_force);
        ke_max = ke_max.max(ke);
        drift = drift.max((e - e0).abs());
    }
    eprintln!(
        "energy drift {drift:e} J, KE_max {ke_max} J, ratio {:e}",
        drift / ke_max
    );
    assert!(ke_max > 1.0, "the UAV must move: KE_max = {ke_max} J");
    assert!(drift < 1e-5 * ke_max, "drift {drift} J, KE_max {ke_max} J");
}

#[test]
fn a_compressed_segment_carries_no_force() {
    let (p, op) = Preset::Suspended.build();
    let mut sys = build(&p, &op);
    let mut x = vec![0.0; sys.state_len()];
    sys.initial_state(&mut x);
    let u = inputs(&op).value;
    let before = sys.segment_forces(0.0, &x, &u);
    // Pull node 6 towards node 4 to 80 % of their distance and put node 5 half-way: segments 4
    // and 5 (0-based) are now 20 % shorter than L0.
    let (a, b) = ([x[6], x[7]], [x[10], x[11]]);
    let c = [a[0] + 0.8 * (b[0] - a[0]), a[1] + 0.8 * (b[1] - a[1])];
    x[10] = c[0];
    x[11] = c[1];
    x[8] = 0.5 * (a[0] + c[0]);
    x[9] = 0.5 * (a[1] + c[1]);
    // and give it a velocity that compresses further, so damping alone would push
    let n = sys.segments();
    x[2 * n + 8] = 1.0;
    let after = sys.segment_forces(0.0, &x, &u);
    assert!(before[4] > 1.0 && before[5] > 1.0);
    assert_eq!(after[4], 0.0);
    assert_eq!(after[5], 0.0);
    let out = sys.outputs(0.0, &x, &u);
    assert!(out.cable_slack && out.min_axial_force == 0.0);
    // The node between the slack segments feels only weight and drag.
    let f = sys.node_forces(0.0, &x, &u);
    let weight = p.cable_linear_density * p.gravity * sys.segment_length();
    assert!(
        f[4][1] < 0.0 && (f[4][1] + weight).abs() < 0.5 * weight,
        "{:?}",
        f[4]
    );
}

#[test]
fn absurd_states_are_out_of_domain() {
    let (p, op) = Preset::Suspended.build();
    let sys = build(&p, &op);
    let mut x = vec![0.0; sys.state_len()];
    sys.initial_state(&mut x);
    assert!(sys.check_state(1.0, &x).is_ok());
    let mut bad = x.clone();
    bad[3] = f64::NAN;
    assert!(matches!(
        sys.check_state(1.0, &bad),
        Err(ModelError::OutOfDomain { .. })
    ));
    let mut stretched = x.clone();
    stretched[0] += 20.0;
    assert!(matches!(
        sys.check_state(1.0, &stretched),
        Err(ModelError::OutOfDomain { .. })
    ));
    let mut buried = x;
    for v in buried
        .iter_mut()
        .take(2 * sys.segments())
        .skip(1)
        .step_by(2)
    {
        *v -= 50.0;
    }
    assert!(matches!(
        sys.check_state(1.0, &buried),
        Err(ModelError::OutOfDomain { .. })
    ));
}

#[test]
fn default_step_is_stable_with_80_segments_and_the_ground() {
    let (p, op) = Preset::PaperBase.build();
    let p = Parameters {
        lumped_segments: 80,
        ..p
    };
    let mut sim = Simulation::new(build(&p, &op), 0.0);
    sim.advance(12.0, &inputs(&op)).unwrap();
    let o = sim.outputs(&inputs(&op));
    assert!(o.top_tension.is_finite() && o.top_tension < 200.0, "{o:?}");
    assert!(o.cable_lowest_height > -0.01, "{o:?}");
}

#[test]
fn gust_response_is_finite_and_moves_the_uav() {
    let (p, op) = Preset::PaperBase.build();
    let mut sim = Simulation::new(build(&p, &op), 0.0);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 1..=40 {
        sim.advance(0.5 * k as f64, &inputs(&op)).unwrap();
        let y = sim.outputs(&inputs(&op)).uav_y;
        lo = lo.min(y);
        hi = hi.max(y);
    }
    assert!(hi - lo > 5.0, "the gust lifts the UAV: y in {lo}..{hi}");
}

/// docs/model.md check C16: flipping the wind, the gust and the pitch mirrors the motion (x → −x)
/// and leaves heights and tensions unchanged — catches sign errors in the drag and UAV loads. Under
/// RK4, whose arithmetic is mirror-symmetric to the bit (the finite-difference Jacobian of TR-BDF2
/// perturbs x by +h, which mirrors to −h, so its Newton iterates agree only to the tolerance).
#[test]
fn mirrored_wind_mirrors_the_motion() {
    for preset in [Preset::Suspended, Preset::PaperBase] {
        let (mut p, op) = preset.build();
        p.integrator = crate::IntegratorKind::Rk4;
        let q = Parameters {
            pitch_angle: -p.pitch_angle,
            gust_amplitude: -p.gust_amplitude,
            ..p.clone()
        };
        let op_q = OperatingPoint {
            wind_speed: -op.wind_speed,
            ..op
        };
        let mut a = Simulation::new(build(&p, &op), 0.0);
        let mut b = Simulation::new(build(&q, &op_q), 0.0);
        for k in 1..=10 {
            a.advance(k as f64, &inputs(&op)).unwrap();
            b.advance(k as f64, &inputs(&op_q)).unwrap();
            let (oa, ob) = (a.outputs(&inputs(&op)), b.outputs(&inputs(&op_q)));
            assert!(
                (oa.uav_x + ob.uav_x).abs() < 1e-8,
                "{preset:?} {oa:?} {ob:?}"
            );
            assert!((oa.uav_y - ob.uav_y).abs() < 1e-8, "{preset:?}");
            assert!((oa.top_tension - ob.top_tension).abs() < 1e-8, "{preset:?}");
            assert!(
                (oa.bottom_tension - ob.bottom_tension).abs() < 1e-8,
                "{preset:?}"
            );
            assert!((oa.cable_on_ground_length - ob.cable_on_ground_length).abs() < 1e-8);
        }
    }
}

/// The nearly slack cable in a gust: segments go slack (and carry nothing) and the model stays
/// stable and inside its domain.
#[test]
fn nearly_slack_cable_survives_a_gust() {
    let (p, op) = nearly_slack();
    // The slack is marginal (RK4 at 2.5e-4 s sees it in 3 of the 200 samples): at the default
    // tolerance 1e-4, whose position error of 1e-4 m is an axial force error of tenths of a
    // newton, BDF2's least axial force is 0.013 N and no segment goes slack (TR-BDF2 at 1e-4 sees
    // it in 2 samples, BDF2 at 1e-5 in 2). What is tested is the slack, so it is resolved here.
    let p = Parameters {
        gust_amplitude: 3.0,
        relative_tolerance: 1e-6,
        ..p
    };
    let mut sim = Simulation::new(build(&p, &op), 0.0);
    let mut slack_seen = false;
    for k in 1..=200 {
        sim.advance(0.1 * k as f64, &inputs(&op)).unwrap();
        let o = sim.outputs(&inputs(&op));
        assert!(
            o.top_tension.is_finite() && o.min_axial_force >= 0.0,
            "{o:?}"
        );
        slack_seen |= o.cable_slack;
    }
    assert!(
        slack_seen,
        "the 0.3 N anchor tension should not survive the gust everywhere"
    );
}

/// A short cable of many light segments is too stiff for the default step: it is refused at
/// construction with the largest stable step, and that step (or anything below it) works.
#[test]
fn unstable_step_is_refused_with_the_stable_limit() {
    let (mut p, op) = Preset::Suspended.build();
    p.cable_length = 9.0;
    // the adaptive integrators choose their own step: no limit on solver_step (docs/model.md §7.4)
    assert!(LumpedSystem::new(&p, &op).is_ok());
    p.integrator = crate::IntegratorKind::Rk4;
    let err = LumpedSystem::new(&p, &op).unwrap_err();
    let ModelError::Parameter(e) = &err else {
        panic!("expected a parameter error, got {err}");
    };
    assert_eq!(e.name, "solver_step");
    assert!(e.allowed.contains("lumped_segments = 20"), "{}", e.allowed);
    let dt_max = RK4_STABILITY_LIMIT / fastest_rate(&p, &CableConstants::new(&p));
    assert!(dt_max < p.solver_step && dt_max > 1e-4, "{dt_max}");
    // at 90 % of the limit the cable is built and integrates a gust without diverging
    p.solver_step = 0.9 * dt_max;
    let sys = LumpedSystem::new(&p, &op).unwrap();
    let mut sim = Simulation::new(sys, 0.0);
    sim.advance(2.0, &inputs(&op)).unwrap();
    // and the default Table 1 cable is accepted up to N = 80, as docs/validation.md says
    let (mut q, op) = Preset::Suspended.build();
    q.integrator = crate::IntegratorKind::Rk4;
    q.lumped_segments = 80;
    assert!(LumpedSystem::new(&q, &op).is_ok());
    q.lumped_segments = 120;
    assert!(LumpedSystem::new(&q, &op).is_err());
}

/// docs/model.md §9.9: with RK4 a UAV that touches the ground is caught at the step it does,
/// not only at the domain checks every 0.05 s: on a stiff ground its contact lasts a few
/// milliseconds, and between two checks the penalty would throw it back up.
#[test]
fn a_short_touchdown_is_caught_at_its_step() {
    let (mut p, op) = Preset::PaperBase.build();
    p.integrator = crate::params::IntegratorKind::Rk4;
    p.ground_stiffness = 1e5;
    p.solver_step = 9.899e-4; // RK4's limit on this ground, as its refusal names it
    let sys = build(&p, &op);
    let mut sim = Simulation::new(sys, 0.0);
    let cut = OperatingPoint {
        rotor_speeds: [0.0; 4],
        ..op
    };
    let n = p.lumped_segments;
    let mut lowest = f64::INFINITY;
    let mut t = 0.0;
    let err = loop {
        t += 0.5;
        assert!(t < 20.0, "the UAV did not reach the ground");
        match sim.advance(t, &inputs(&cut)) {
            Ok(()) => {
                let y = sim.state()[2 * n - 1];
                assert!(y <= lowest + 1e-9, "the UAV rose from {lowest} m to {y} m");
                lowest = y;
            }
            Err(e) => break e,
        }
    };
    assert!(
        format!("{err}").contains("the UAV reached the ground"),
        "{err}"
    );
    // the step that touched down was undone: the state is the last good one, above the ground
    assert!(sim.state()[2 * n - 1] >= 0.0);
}
