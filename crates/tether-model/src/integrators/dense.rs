//! The dense Jacobian of a second-order system without chain structure (the Galerkin model,
//! 4n states: modal amplitudes q then their rates q̇, with q̇ the derivative of q exactly) and
//! its Newton matrix M = I − hγ ∂a/∂v − (hγ)² ∂a/∂q, factored by LU (docs/model.md §7.11).
//!
//! The state is tiny (8 values for the paper's n = 2), so forward differences of every column
//! (4n + 1 evaluations of f) and a dense LU cost far less than the stages they serve.

use crate::signals::InputSignal;
use crate::system::TetherSystem;
use nalgebra::{DMatrix, DVector, LU};

/// ∂a/∂q, ∂a/∂v (a the accelerations, the second half of f) and the factored Newton matrix.
#[derive(Debug, Clone)]
pub(crate) struct DenseJacobian {
    /// ∂a/∂q, row-major over the accelerations.
    pub(super) positions: DMatrix<f64>,
    /// ∂a/∂v.
    pub(super) velocities: DMatrix<f64>,
    f0: Vec<f64>,
    f1: Vec<f64>,
    perturbed: Vec<f64>,
    rhs: DVector<f64>,
    /// The hγ the factorization belongs to (NaN: none).
    factored_for: f64,
    lu: Option<LU<f64, nalgebra::Dyn, nalgebra::Dyn>>,
}

impl DenseJacobian {
    /// For a state of `2 · half` values: `half` positions, then `half` velocities.
    pub fn new(half: usize) -> Self {
        DenseJacobian {
            positions: DMatrix::zeros(half, half),
            velocities: DMatrix::zeros(half, half),
            f0: vec![0.0; 2 * half],
            f1: vec![0.0; 2 * half],
            perturbed: vec![0.0; 2 * half],
            rhs: DVector::zeros(half),
            factored_for: f64::NAN,
            lu: None,
        }
    }

    fn half(&self) -> usize {
        self.rhs.len()
    }

    /// Evaluates both blocks at (t, x) by forward differences, one column at a time: 4n + 1
    /// evaluations of f (returned).
    pub fn evaluate<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        inputs: &InputSignal,
    ) -> u64 {
        let half = self.half();
        let u = inputs.at(t);
        sys.derivative(t, x, &u, &mut self.f0);
        for k in 0..2 * half {
            self.perturbed.copy_from_slice(x);
            // √ε relative, at least √ε in the value's unit, as the chain's Jacobian
            self.perturbed[k] = x[k] + 1.5e-8 * x[k].abs().max(1.0);
            let step = self.perturbed[k] - x[k];
            sys.derivative(t, &self.perturbed, &u, &mut self.f1);
            let (target, column) = if k < half {
                (&mut self.positions, k)
            } else {
                (&mut self.velocities, k - half)
            };
            for row in 0..half {
                target[(row, column)] = (self.f1[half + row] - self.f0[half + row]) / step;
            }
        }
        self.factored_for = f64::NAN;
        self.lu = None;
        2 * half as u64 + 1
    }

    /// The hγ the present factorization was made for (NaN: none).
    pub fn factored_for(&self) -> f64 {
        self.factored_for
    }

    /// Factors M = I − hγ ∂a/∂v − (hγ)² ∂a/∂q; false when M is singular.
    pub fn factor(&mut self, hg: f64) -> bool {
        if self.factored_for == hg {
            return true;
        }
        let half = self.half();
        let m = DMatrix::identity(half, half) - &self.velocities * hg - &self.positions * (hg * hg);
        let lu = m.lu();
        if !lu.is_invertible() || lu.u().iter().any(|v| !v.is_finite()) {
            self.lu = None;
            self.factored_for = f64::NAN;
            return false;
        }
        self.lu = Some(lu);
        self.factored_for = hg;
        true
    }

    /// Solves M y = b in place (after [`DenseJacobian::factor`]).
    pub fn solve(&mut self, b: &mut [f64]) {
        let lu = self.lu.as_ref().expect("factored before solving");
        self.rhs.as_mut_slice().copy_from_slice(b);
        // cannot fail: is_invertible was checked when factoring
        lu.solve_mut(&mut self.rhs);
        b.copy_from_slice(self.rhs.as_slice());
    }

    /// y = (∂a/∂q) x.
    pub fn apply_positions(&self, x: &[f64], y: &mut [f64]) {
        for (row, out) in y.iter_mut().enumerate() {
            *out = (0..x.len()).fold(0.0, |s, k| s + self.positions[(row, k)] * x[k]);
        }
    }

    /// Whether every entry is finite.
    pub fn is_finite(&self) -> bool {
        self.positions
            .iter()
            .chain(self.velocities.iter())
            .all(|v| v.is_finite())
    }

    /// Both blocks' values (column-major), for FMU-state serialization.
    pub fn values(&self) -> Vec<f64> {
        self.positions
            .iter()
            .chain(self.velocities.iter())
            .copied()
            .collect()
    }

    /// Restores [`DenseJacobian::values`]; false on a wrong length.
    pub fn set_values(&mut self, v: &[f64]) -> bool {
        let n = self.half() * self.half();
        if v.len() != 2 * n {
            return false;
        }
        self.positions.as_mut_slice().copy_from_slice(&v[..n]);
        self.velocities.as_mut_slice().copy_from_slice(&v[n..]);
        self.factored_for = f64::NAN;
        self.lu = None;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::galerkin::GalerkinSystem;
    use crate::params::{IntegratorKind, Preset, TetherKind};
    use crate::signals::Inputs;
    use crate::simulation::Simulation;

    /// C84: on a moving Galerkin state (the gust blowing, 2 modes: 4 positions, 4 velocities) the
    /// forward differences give ∂a/∂q and ∂a/∂v to within their truncation error of a central
    /// difference, and the LU solves M y = b to rounding with hγ large enough that M is far from I.
    #[test]
    fn dense_jacobian_and_its_lu_solve_the_newton_matrix() {
        let (mut p, op) = Preset::Suspended.build();
        p.tether_model = TetherKind::Galerkin;
        p.integrator = IntegratorKind::Rk4;
        let mut sys = GalerkinSystem::new(&p, &op).unwrap();
        let inputs = InputSignal::constant(Inputs {
            wind_speed: op.wind_speed,
            rotor_speeds: op.rotor_speeds,
            ..Default::default()
        });
        let mut sim = Simulation::new(sys.clone(), 0.0);
        sim.advance(3.0, &inputs).unwrap();
        let (t, x) = (3.0, sim.state().to_vec());
        let half = x.len() / 2;
        let mut jac = DenseJacobian::new(half);
        assert_eq!(jac.evaluate(&mut sys, t, &x, &inputs), 2 * half as u64 + 1);
        let (mut fp, mut fm) = (vec![0.0; 2 * half], vec![0.0; 2 * half]);
        let (mut worst, mut scale) = (0.0f64, 0.0f64);
        for k in 0..2 * half {
            let h = 1e-5 * x[k].abs().max(1.0);
            let (mut xp, mut xm) = (x.clone(), x.clone());
            xp[k] += h;
            xm[k] -= h;
            sys.derivative(t, &xp, &inputs.at(t), &mut fp);
            sys.derivative(t, &xm, &inputs.at(t), &mut fm);
            for row in 0..half {
                let central = (fp[half + row] - fm[half + row]) / (2.0 * h);
                let forward = if k < half {
                    jac.positions[(row, k)]
                } else {
                    jac.velocities[(row, k - half)]
                };
                worst = worst.max((central - forward).abs());
                scale = scale.max(central.abs());
            }
        }
        assert!(scale > 1.0, "the modes are coupled: {scale}");
        assert!(
            worst <= 1e-5 * scale,
            "forward vs central: {worst} of {scale}"
        );
        let hg = 0.25;
        assert!(jac.factor(hg));
        let b: Vec<f64> = (0..half).map(|i| i as f64 - 1.5).collect();
        let mut y = b.clone();
        jac.solve(&mut y);
        let mv = &jac.velocities * DVector::from_column_slice(&y);
        let mut ar = vec![0.0; half];
        jac.apply_positions(&y, &mut ar);
        let size = ar.iter().fold(0.0f64, |m, v| m.max((hg * hg * v).abs()));
        let residual = (0..half)
            .map(|i| (y[i] - hg * mv[i] - hg * hg * ar[i] - b[i]).abs())
            .fold(0.0, f64::max);
        assert!(size > 0.5, "the matrix is far from the identity: {size}");
        assert!(residual < 1e-12 * size.max(1.0), "residual {residual}");
        // the FMU state's copy refactors to the same solution
        let mut restored = DenseJacobian::new(half);
        assert!(restored.set_values(&jac.values()) && restored.factor(hg));
        let mut z = b.clone();
        restored.solve(&mut z);
        assert_eq!(y, z);
    }
}
