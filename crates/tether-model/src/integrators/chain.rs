//! The Jacobian of a chain of point masses and the Newton matrix of an implicit stage, both
//! block-tridiagonal with 2×2 blocks, built and solved in O(N).
//!
//! The state is x = (r, v) with r, v the n node positions and velocities, ẋ = (v, a(t, r, v)), and
//! a_i depends on nodes i − 1, i, i + 1 only ([`crate::TetherSystem::chain_nodes`]). The Jacobian
//! blocks ∂a_i/∂r_j and ∂a_i/∂v_j (|i − j| ≤ 1) come from finite differences with three colours:
//! the nodes i ≡ c (mod 3) are perturbed together, since no node sees two of them, so the whole
//! Jacobian costs 12 evaluations of f whatever n (2 coordinates × 3 colours × positions and
//! velocities).
//!
//! An implicit stage Z = B + hγ f(Z) is solved for the velocities alone: with R = B_r + hγ V the
//! residual is G(V) = V − B_v − hγ a(R, V), and its Newton matrix
//! M = I − hγ ∂a/∂v − (hγ)² ∂a/∂r is block-tridiagonal; block Gaussian elimination (the Thomas
//! algorithm on 2×2 blocks) factors and solves it in O(n).
//!
//! **Lagging motors** ([`crate::TetherSystem::chain_motors`], docs/model.md §16.8): m rotor angles
//! close the positions and m actual speeds Ω_j the velocities. Nothing depends on an angle, Ω̇_j on
//! Ω_j alone, and Ω_j moves only the top node, so with F_j = ∂a_top/∂Ω_j and d_j = ∂Ω̇_j/∂Ω_j
//! (−1/τ, or 0 at the acceleration limit) the Newton matrix is block upper triangular,
//!
//! ```text
//! M = [ T   −hγ F ]      T the chain's block-tridiagonal matrix,
//!     [ 0    D    ]      D = diag(1 − hγ d_j) ≥ 1,
//! ```
//!
//! and M y = b is y_Ω = D⁻¹ b_Ω, then T y_c = b_c + hγ F y_Ω at the top node: still O(n). F and d
//! come from m + 1 more evaluations of f (each speed perturbed on its own).

use crate::numerics::tridiagonal::{inverse, mul, mul_vec, Block};
use crate::signals::InputSignal;
use crate::system::TetherSystem;

pub use crate::numerics::tridiagonal::Tridiagonal;

/// How far (relative) hγ may move from the one the Newton matrix was factored for before it is
/// factored again. Landing on a communication point changes the step in its last bits, and the
/// controller's small corrections change it by a few per cent: refactoring for those costs more
/// than the slower convergence of the iteration with the older matrix.
pub(crate) const REFACTOR_RATIO: f64 = 0.05;

/// The chain's Jacobian ∂a/∂r, ∂a/∂v and the factored Newton matrix for one hγ.
#[derive(Debug, Clone)]
pub(crate) struct ChainJacobian {
    pub positions: Tridiagonal,
    pub velocities: Tridiagonal,
    f0: Vec<f64>,
    f1: Vec<f64>,
    perturbed: Vec<f64>,
    /// The hγ the factorization below belongs to (NaN: none).
    factored_for: f64,
    /// Inverses of the eliminated diagonal blocks.
    pivot_inverse: Vec<Block>,
    /// Elimination multipliers M_{i,i−1} · pivot_inverse_{i−1}.
    multiplier: Vec<Block>,
    /// The Newton matrix's upper blocks M_{i,i+1}.
    newton_upper: Vec<Block>,
    /// pivot_inverse_i · M_{i,i+1} (zero for the last node).
    upper_solved: Vec<Block>,
    /// F_j = ∂a_top/∂Ω_j of the m lagging motors (module docs).
    motor_force: Vec<[f64; 2]>,
    /// d_j = ∂Ω̇_j/∂Ω_j.
    motor_rate: Vec<f64>,
}

impl ChainJacobian {
    /// For a chain of `nodes` point masses closed by `motors` lagging motors.
    pub fn new(nodes: usize, motors: usize) -> Self {
        let len = 4 * nodes + 2 * motors;
        ChainJacobian {
            positions: Tridiagonal::new(nodes),
            velocities: Tridiagonal::new(nodes),
            f0: vec![0.0; len],
            f1: vec![0.0; len],
            perturbed: vec![0.0; len],
            factored_for: f64::NAN,
            pivot_inverse: vec![[0.0; 4]; nodes],
            multiplier: vec![[0.0; 4]; nodes],
            newton_upper: vec![[0.0; 4]; nodes],
            upper_solved: vec![[0.0; 4]; nodes],
            motor_force: vec![[0.0; 2]; motors],
            motor_rate: vec![0.0; motors],
        }
    }

    fn nodes(&self) -> usize {
        self.pivot_inverse.len()
    }

    fn motors(&self) -> usize {
        self.motor_rate.len()
    }

    /// The positions (= velocities) count: the node pairs, then the motors.
    fn half(&self) -> usize {
        2 * self.nodes() + self.motors()
    }

    /// Evaluates the Jacobian at (t, x): the model's own ([`TetherSystem::chain_jacobian`], one
    /// evaluation of f) where it has one, else by coloured finite differences (13 evaluations).
    /// Returns the evaluations of f.
    pub fn evaluate<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        inputs: &InputSignal,
    ) -> u64 {
        let u = inputs.at(t);
        self.factored_for = f64::NAN;
        if sys.chain_jacobian(t, x, &u, &mut self.positions, &mut self.velocities) {
            if self.motors() == 0 {
                return 1;
            }
            sys.derivative(t, x, &u, &mut self.f0);
            return 2 + self.motor_columns(sys, t, x, &u);
        }
        self.evaluate_by_differences(sys, t, x, inputs)
    }

    /// The motors' border F_j, d_j by forward differences of f in Ω_j, `f0` holding f(t, x):
    /// one evaluation per motor (returned).
    fn motor_columns<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        u: &crate::signals::Inputs,
    ) -> u64 {
        let (n, half) = (self.nodes(), self.half());
        let top = half + 2 * (n - 1);
        for j in 0..self.motors() {
            let k = half + 2 * n + j;
            self.perturbed.copy_from_slice(x);
            self.perturbed[k] = x[k] + 1.5e-8 * x[k].abs().max(1.0);
            let step = self.perturbed[k] - x[k];
            sys.derivative(t, &self.perturbed, u, &mut self.f1);
            let difference = |i: usize| (self.f1[i] - self.f0[i]) / step;
            self.motor_force[j] = [difference(top), difference(top + 1)];
            self.motor_rate[j] = difference(k);
        }
        self.motors() as u64
    }

    /// The Jacobian at (t, x) by coloured finite differences of f: 13 evaluations (returned).
    pub fn evaluate_by_differences<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        inputs: &InputSignal,
    ) -> u64 {
        let (n, half) = (self.nodes(), self.half());
        let u = inputs.at(t);
        sys.derivative(t, x, &u, &mut self.f0);
        let mut evaluations = 1;
        for (offset, matrix) in [(0, 0usize), (half, 1usize)] {
            for colour in 0..3 {
                for coordinate in 0..2 {
                    self.perturbed.copy_from_slice(x);
                    for j in (colour..n).step_by(3) {
                        let k = offset + 2 * j + coordinate;
                        // √ε relative, at least √ε in the value's unit (m or m/s)
                        self.perturbed[k] = x[k] + 1.5e-8 * x[k].abs().max(1.0);
                    }
                    sys.derivative(t, &self.perturbed, &u, &mut self.f1);
                    evaluations += 1;
                    let target = if matrix == 0 {
                        &mut self.positions
                    } else {
                        &mut self.velocities
                    };
                    for i in 0..n {
                        // the one perturbed node among i − 1, i, i + 1
                        let neighbours = i.saturating_sub(1)..=(i + 1).min(n - 1);
                        let Some(j) = neighbours.into_iter().find(|j| j % 3 == colour) else {
                            continue;
                        };
                        // the step as represented, so that rounding of x + h does not bias it
                        let kj = offset + 2 * j + coordinate;
                        let step = self.perturbed[kj] - x[kj];
                        let block = target.block_mut(i, j);
                        for row in 0..2 {
                            let k = half + 2 * i + row;
                            block[2 * row + coordinate] = (self.f1[k] - self.f0[k]) / step;
                        }
                    }
                }
            }
        }
        evaluations += self.motor_columns(sys, t, x, &u);
        self.factored_for = f64::NAN;
        evaluations
    }

    /// The hγ the present factorization was made for (NaN: none).
    pub fn factored_for(&self) -> f64 {
        self.factored_for
    }

    /// Factors M = I − hγ ∂a/∂v − (hγ)² ∂a/∂r (unless already factored for this hγ); false when a
    /// pivot block is singular.
    pub fn factor(&mut self, hg: f64) -> bool {
        if self.factored_for == hg {
            return true;
        }
        let n = self.nodes();
        let hg2 = hg * hg;
        let combine = |v: &Block, r: &Block, identity: bool| -> Block {
            let id = if identity { 1.0 } else { 0.0 };
            [
                id - hg * v[0] - hg2 * r[0],
                -hg * v[1] - hg2 * r[1],
                -hg * v[2] - hg2 * r[2],
                id - hg * v[3] - hg2 * r[3],
            ]
        };
        if self.motor_rate.iter().any(|d| 1.0 - hg * d == 0.0) {
            self.factored_for = f64::NAN;
            return false;
        }
        let (p, v) = (&self.positions, &self.velocities);
        for i in 0..n {
            self.newton_upper[i] = combine(&v.upper[i], &p.upper[i], false);
        }
        let mut pivot = combine(&v.diagonal[0], &p.diagonal[0], true);
        for i in 0..n {
            if i > 0 {
                let lower = combine(&v.lower[i], &p.lower[i], false);
                let w = mul(&lower, &self.pivot_inverse[i - 1]);
                let wu = mul(&w, &self.newton_upper[i - 1]);
                let d = combine(&v.diagonal[i], &p.diagonal[i], true);
                pivot = [d[0] - wu[0], d[1] - wu[1], d[2] - wu[2], d[3] - wu[3]];
                self.multiplier[i] = w;
            }
            match inverse(&pivot) {
                Some(inv) => {
                    self.pivot_inverse[i] = inv;
                    self.upper_solved[i] = if i + 1 < n {
                        mul(&inv, &self.newton_upper[i])
                    } else {
                        [0.0; 4]
                    };
                }
                None => {
                    self.factored_for = f64::NAN;
                    return false;
                }
            }
        }
        self.factored_for = hg;
        true
    }

    /// Solves M y = b in place (after [`ChainJacobian::factor`]): forward elimination
    /// c_i = b_i − W_i c_{i−1}, then back substitution y_i = P_i c_i − G_i y_{i+1} with
    /// G_i = P_i U_i precomputed, so that each node's update depends on its neighbour through one
    /// 2×2 product only (the loop is latency-bound: the solve runs once per Newton iteration).
    /// With motors, first y_Ω = D⁻¹ b_Ω and their part of the top node's right-hand side (module
    /// docs).
    pub fn solve(&self, b: &mut [f64]) {
        let n = self.nodes();
        let (b, motors) = b.split_at_mut(2 * n);
        if !motors.is_empty() {
            let hg = self.factored_for;
            let mut top = [0.0; 2];
            for ((y, d), f) in motors
                .iter_mut()
                .zip(&self.motor_rate)
                .zip(&self.motor_force)
            {
                *y /= 1.0 - hg * d;
                top = [top[0] + f[0] * *y, top[1] + f[1] * *y];
            }
            b[2 * n - 2] += hg * top[0];
            b[2 * n - 1] += hg * top[1];
        }
        let mut previous = [0.0; 2];
        for (bi, w) in b.chunks_exact_mut(2).zip(&self.multiplier) {
            // multiplier[0] is zero: node 0 has no lower neighbour
            let e = mul_vec(w, previous);
            previous = [bi[0] - e[0], bi[1] - e[1]];
            bi.copy_from_slice(&previous);
        }
        let mut next = [0.0; 2];
        for ((bi, p), g) in b
            .chunks_exact_mut(2)
            .zip(&self.pivot_inverse)
            .zip(&self.upper_solved)
            .rev()
        {
            // upper_solved of the last node is zero: it has no upper neighbour
            let pc = mul_vec(p, [bi[0], bi[1]]);
            let gy = mul_vec(g, next);
            next = [pc[0] - gy[0], pc[1] - gy[1]];
            bi.copy_from_slice(&next);
        }
    }

    /// y = ∂a/∂r x over the whole positions half: the nodes' blocks, zero for the motors (nothing
    /// depends on a rotor angle, and a speed's rate on no position).
    pub fn apply_positions(&self, x: &[f64], y: &mut [f64]) {
        let n = self.nodes();
        self.positions.apply(&x[..2 * n], &mut y[..2 * n]);
        y[2 * n..].iter_mut().for_each(|v| *v = 0.0);
    }

    /// Whether every entry is finite (f may overflow far outside the model's domain).
    pub fn is_finite(&self) -> bool {
        self.values_iter().all(f64::is_finite)
    }

    fn values_iter(&self) -> impl Iterator<Item = f64> + '_ {
        self.positions
            .values()
            .chain(self.velocities.values())
            .chain(self.motor_force.iter().flatten().copied())
            .chain(self.motor_rate.iter().copied())
    }

    /// The Jacobian's values, for FMU-state serialization (the factorization is recomputed): the
    /// blocks, then the motors' F_j and d_j.
    pub fn values(&self) -> Vec<f64> {
        self.values_iter().collect()
    }

    /// Restores [`ChainJacobian::values`]; false on a wrong length.
    pub fn set_values(&mut self, v: &[f64]) -> bool {
        let (half, m) = (12 * self.nodes(), self.motors());
        if v.len() != 2 * half + 3 * m {
            return false;
        }
        self.positions.set_values(&v[..half]);
        self.velocities.set_values(&v[half..2 * half]);
        let (force, rate) = v[2 * half..].split_at(2 * m);
        for (f, c) in self.motor_force.iter_mut().zip(force.chunks_exact(2)) {
            *f = [c[0], c[1]];
        }
        self.motor_rate.copy_from_slice(rate);
        self.factored_for = f64::NAN;
        true
    }
}
