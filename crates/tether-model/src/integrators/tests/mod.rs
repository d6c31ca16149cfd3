//! Checks of the integrators' parts: the coloured Jacobian against a dense one, the block
//! solver against its matrix, tolerance proportionality, independence of the communication grid,
//! bit-for-bit continuation from a saved integrator state and the Newton work (docs/model.md checks
//! C46–C48, C53, C69).

use super::chain::ChainJacobian;
use crate::lumped::LumpedSystem;
use crate::params::{IntegratorKind, Parameters, Preset, TetherKind, DEFAULT_RELATIVE_TOLERANCE};
use crate::signals::InputSignal;
use crate::signals::Inputs;
use crate::simulation::Simulation;
use crate::system::TetherSystem;
use crate::tether::build_simulation;

fn inputs(p: &crate::OperatingPoint) -> InputSignal {
    InputSignal::constant(Inputs {
        wind_speed: p.wind_speed,
        rotor_speeds: p.rotor_speeds,
        ..Default::default()
    })
}

/// A moving lumped state: the gust run for a while, so drag, damping and the ground all act.
fn moving_lumped(segments: usize) -> (LumpedSystem, Vec<f64>, InputSignal) {
    let (mut p, op) = Preset::PaperBase.build();
    p.lumped_segments = segments;
    p.integrator = IntegratorKind::Rk4;
    let sys = LumpedSystem::new(&p, &op).unwrap();
    let mut sim = Simulation::new(sys.clone(), 0.0);
    sim.advance(3.0, &inputs(&op)).unwrap();
    (sys, sim.state().to_vec(), inputs(&op))
}

/// C46: the coloured finite differences give the dense Jacobian of the accelerations, and the
/// dense one has nothing outside the block tridiagonal (the structure TR-BDF2 relies on). C92 on
/// the same moving cable: so does the lumped model's own Jacobian, which `evaluate` takes.
#[test]
fn coloured_jacobian_is_the_dense_one_and_block_tridiagonal() {
    let n = 8;
    let (mut sys, x, u) = moving_lumped(n);
    let t = 3.0;
    let mut coloured = ChainJacobian::new(n, 0);
    assert_eq!(coloured.evaluate_by_differences(&mut sys, t, &x, &u), 13);
    let mut own = ChainJacobian::new(n, 0);
    assert_eq!(
        own.evaluate(&mut sys, t, &x, &u),
        1,
        "the model's own Jacobian"
    );
    for jac in [&coloured, &own] {
        dense_comparison(&mut sys, jac, t, &x, &u);
    }
}

fn dense_comparison(
    sys: &mut LumpedSystem,
    jac: &ChainJacobian,
    t: f64,
    x: &[f64],
    u: &InputSignal,
) {
    let n = jac.positions.diagonal.len();
    let mut f0 = vec![0.0; 4 * n];
    let mut f1 = vec![0.0; 4 * n];
    sys.derivative(t, x, &u.at(t), &mut f0);
    let mut worst = 0.0f64;
    let mut scale = 0.0f64;
    for col in 0..4 * n {
        let mut xp = x.to_vec();
        let h = 1.5e-8 * x[col].abs().max(1.0);
        xp[col] += h;
        let h = xp[col] - x[col];
        sys.derivative(t, &xp, &u.at(t), &mut f1);
        let (matrix, node_j, coord) = if col < 2 * n {
            (&jac.positions, col / 2, col % 2)
        } else {
            (&jac.velocities, (col - 2 * n) / 2, col % 2)
        };
        for row in 0..2 * n {
            let dense = (f1[2 * n + row] - f0[2 * n + row]) / h;
            let (node_i, r) = (row / 2, row % 2);
            let banded = match node_j as i64 - node_i as i64 {
                -1 => matrix.lower[node_i][2 * r + coord],
                0 => matrix.diagonal[node_i][2 * r + coord],
                1 => matrix.upper[node_i][2 * r + coord],
                _ => {
                    assert_eq!(dense, 0.0, "a_{node_i} depends on node {node_j}");
                    0.0
                }
            };
            worst = worst.max((dense - banded).abs());
            scale = scale.max(dense.abs());
        }
    }
    assert!(scale > 1e3, "the cable is stiff: {scale}");
    assert!(
        worst <= 1e-6 * scale,
        "coloured vs dense: {worst} of {scale}"
    );
}

/// C47: the block-tridiagonal elimination solves M y = b, M = I − hγ A_v − (hγ)² A_r, to
/// rounding (checked by multiplying back), for a stiff cable where hγ ω ≫ 1.
#[test]
fn block_solver_solves_the_newton_matrix() {
    let n = 30;
    let (mut sys, x, u) = moving_lumped(n);
    let mut jac = ChainJacobian::new(n, 0);
    jac.evaluate(&mut sys, 3.0, &x, &u);
    let hg = 0.2;
    assert!(jac.factor(hg));
    let b: Vec<f64> = (0..2 * n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
    let mut y = b.clone();
    jac.solve(&mut y);
    let (mut av, mut ar) = (vec![0.0; 2 * n], vec![0.0; 2 * n]);
    jac.velocities.apply(&y, &mut av);
    jac.positions.apply(&y, &mut ar);
    let residual = (0..2 * n)
        .map(|i| (y[i] - hg * av[i] - hg * hg * ar[i] - b[i]).abs())
        .fold(0.0, f64::max);
    let size = ar.iter().fold(0.0f64, |m, v| m.max((hg * hg * v).abs()));
    assert!(size > 5.0, "the matrix is far from the identity: {size}");
    assert!(residual < 1e-10 * size, "residual {residual} of {size}");
}

fn final_state(p: &Parameters, t_end: f64, steps: usize) -> Vec<f64> {
    let op = Preset::Suspended.build().1;
    let mut sim = build_simulation(p, &op, 0.0).unwrap();
    for k in 1..=steps {
        sim.advance(t_end * k as f64 / steps as f64, &inputs(&op))
            .unwrap();
    }
    sim.state().to_vec()
}

fn max_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
}

mod accuracy;
mod continuation;
mod newton;
