//! The Jacobian of a 3-D chain of point masses bordered by a rigid body, and the Newton matrix of
//! an implicit stage, built and solved in O(N) (docs/model.md §7.16).
//!
//! The positions (and, in the same order, the velocities) are n node triples followed by b values
//! of a body ([`crate::TetherSystem::bordered_chain`]): a_i of node i depends on nodes i − 1, i,
//! i + 1 (3×3 blocks), and the last node and the body depend on each other (the body carries the
//! top of the chain). So ∂a/∂r and ∂a/∂v are block-tridiagonal with 3×3 blocks, closed by a
//! b × b block coupled to the last node only: an arrow whose border touches one block.
//!
//! * The Jacobian: the model's own where it gives one ([`TetherSystem::bordered_jacobian`]: the
//!   rigid body's cable blocks in closed form, its body by differences of the body alone), else
//!   by finite differences with three colours, as the planar chain's
//!   ([`super::chain`]): nodes i ≡ c (mod 3) are perturbed together, 3 coordinates × 3 colours per
//!   half; each body column rides along with the colour that holds neither of the last two
//!   nodes (so the rows it moves, the last node's and the body's, are moved by nothing else),
//!   and the body columns beyond three take an evaluation each: 1 + 2 (9 + b − 3) evaluations of
//!   f whatever n (27 for the rigid body's b = 7), against 2 (3n + b) + 1 for a dense one.
//! * M = I − hγ ∂a/∂v − (hγ)² ∂a/∂r is factored by block Gaussian elimination down the chain (the
//!   Thomas algorithm on 3×3 blocks), then the body's block by its Schur complement
//!   S = M_bb − M_bn P⁻¹ M_nb (P the last node's eliminated pivot), LU with partial pivoting.

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

pub(crate) use crate::numerics::Bordered;

use crate::signals::InputSignal;
use crate::system::TetherSystem;

/// One differenced evaluation: the (colour, coordinate) of the chain perturbed, and the body
/// column perturbed with it.
type Perturbation = (Option<(usize, usize)>, Option<usize>);

/// The bordered Jacobian and the factored Newton matrix for one hγ.
#[derive(Debug, Clone)]
pub(crate) struct BorderedJacobian {
    pub positions: Bordered,
    pub velocities: Bordered,
    nodes: usize,
    border: usize,
    f0: Vec<f64>,
    f1: Vec<f64>,
    perturbed: Vec<f64>,
    factored_for: f64,
    /// Inverses of the eliminated node pivots.
    pivot_inverse: Vec<Matrix3<f64>>,
    /// Elimination multipliers M_{i,i−1} P_{i−1}⁻¹.
    multiplier: Vec<Matrix3<f64>>,
    /// The Newton matrix's upper blocks M_{i,i+1}.
    newton_upper: Vec<Matrix3<f64>>,
    /// P_i⁻¹ M_{i,i+1} (zero for the last node).
    upper_solved: Vec<Matrix3<f64>>,
    /// M_nb (3 × b) of the last node, and M_bn P⁻¹ (b × 3).
    node_body: DMatrix<f64>,
    body_multiplier: DMatrix<f64>,
    /// The Schur complement's LU in place (column-major b × b, unit lower part below the
    /// diagonal) and its row pivots; allocated once, so a factorization allocates nothing.
    schur: DMatrix<f64>,
    pivots: Vec<usize>,
    /// The body part of a solve.
    body_rhs: DVector<f64>,
}

impl BorderedJacobian {
    /// For `nodes` ≥ 1 node triples and a body of `border` ≥ 1 values.
    pub fn new(nodes: usize, border: usize) -> Self {
        let len = 2 * (3 * nodes + border);
        BorderedJacobian {
            positions: Bordered::new(nodes, border),
            velocities: Bordered::new(nodes, border),
            nodes,
            border,
            f0: vec![0.0; len],
            f1: vec![0.0; len],
            perturbed: vec![0.0; len],
            factored_for: f64::NAN,
            pivot_inverse: vec![Matrix3::zeros(); nodes],
            multiplier: vec![Matrix3::zeros(); nodes],
            newton_upper: vec![Matrix3::zeros(); nodes],
            upper_solved: vec![Matrix3::zeros(); nodes],
            node_body: DMatrix::zeros(3, border),
            body_multiplier: DMatrix::zeros(border, 3),
            schur: DMatrix::zeros(border, border),
            pivots: vec![0; border],
            body_rhs: DVector::zeros(border),
        }
    }

    fn half(&self) -> usize {
        3 * self.nodes + self.border
    }

    /// The colour that holds neither of the last two nodes, which the body columns ride with
    /// (`None` below three nodes: every body column then takes its own evaluation).
    fn body_colour(&self) -> Option<usize> {
        (self.nodes >= 3).then(|| (self.nodes - 3) % 3)
    }

    /// The Jacobian at (t, x): the model's own ([`TetherSystem::bordered_jacobian`]) where it
    /// has one, else by coloured finite differences. Returns the evaluations of f.
    pub fn evaluate<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        inputs: &InputSignal,
    ) -> u64 {
        let u = inputs.at(t);
        self.factored_for = f64::NAN;
        if let Some(evaluations) =
            sys.bordered_jacobian(t, x, &u, &mut self.positions, &mut self.velocities)
        {
            return evaluations;
        }
        self.evaluate_by_differences(sys, t, x, inputs)
    }

    /// The Jacobian at (t, x) by coloured finite differences of f; returns the evaluations of f.
    pub fn evaluate_by_differences<S: TetherSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        inputs: &InputSignal,
    ) -> u64 {
        let (n, b, half) = (self.nodes, self.border, self.half());
        let u = inputs.at(t);
        sys.derivative(t, x, &u, &mut self.f0);
        let mut evaluations = 1;
        let riding = self.body_colour();
        for (offset, matrix) in [(0, 0usize), (half, 1usize)] {
            // (colour, coordinate, body column) per evaluation: the nine coloured ones carry
            // body columns 0, 1, 2 when a colour is free of the last two nodes
            let mut plan: Vec<Perturbation> = Vec::new();
            let mut next_body = 0;
            for colour in 0..3 {
                for coordinate in 0..3 {
                    let body = (riding == Some(colour) && next_body < b).then(|| {
                        next_body += 1;
                        next_body - 1
                    });
                    plan.push((Some((colour, coordinate)), body));
                }
            }
            plan.extend((next_body..b).map(|m| (None, Some(m))));
            for (cable, body) in plan {
                self.perturbed.copy_from_slice(x);
                let step = |v: f64| 1.5e-8 * v.abs().max(1.0);
                if let Some((colour, coordinate)) = cable {
                    for j in (colour..n).step_by(3) {
                        let k = offset + 3 * j + coordinate;
                        self.perturbed[k] = x[k] + step(x[k]);
                    }
                }
                if let Some(m) = body {
                    let k = offset + 3 * n + m;
                    self.perturbed[k] = x[k] + step(x[k]);
                }
                sys.derivative(t, &self.perturbed, &u, &mut self.f1);
                evaluations += 1;
                self.store(x, offset, matrix, cable, body);
            }
        }
        self.factored_for = f64::NAN;
        evaluations
    }

    /// Writes the columns one perturbed evaluation gives (f1 − f0 over the represented step).
    fn store(
        &mut self,
        x: &[f64],
        offset: usize,
        matrix: usize,
        cable: Option<(usize, usize)>,
        body: Option<usize>,
    ) {
        let (n, b, half) = (self.nodes, self.border, self.half());
        let (f0, f1, perturbed) = (&self.f0, &self.f1, &self.perturbed);
        let target = if matrix == 0 {
            &mut self.positions
        } else {
            &mut self.velocities
        };
        let d = |row: usize, k: usize| (f1[half + row] - f0[half + row]) / (perturbed[k] - x[k]);
        if let Some((colour, coordinate)) = cable {
            for i in 0..n {
                let neighbours = i.saturating_sub(1)..=(i + 1).min(n - 1);
                let Some(j) = neighbours.into_iter().find(|j| j % 3 == colour) else {
                    continue;
                };
                let k = offset + 3 * j + coordinate;
                let block = target.block_mut(i, j);
                for row in 0..3 {
                    block[(row, coordinate)] = d(3 * i + row, k);
                }
            }
            if (n - 1) % 3 == colour {
                let k = offset + 3 * (n - 1) + coordinate;
                for row in 0..b {
                    target.body_node[(row, coordinate)] = d(3 * n + row, k);
                }
            }
        }
        if let Some(m) = body {
            let k = offset + 3 * n + m;
            for row in 0..3 {
                target.node_body[(row, m)] = d(3 * (n - 1) + row, k);
            }
            for row in 0..b {
                target.body[(row, m)] = d(3 * n + row, k);
            }
        }
    }

    /// The hγ the present factorization was made for (NaN: none).
    pub fn factored_for(&self) -> f64 {
        self.factored_for
    }

    /// Factors M = I − hγ ∂a/∂v − (hγ)² ∂a/∂r (unless already factored for this hγ); false when a
    /// pivot block or the Schur complement is singular.
    pub fn factor(&mut self, hg: f64) -> bool {
        if self.factored_for == hg {
            return true;
        }
        self.factored_for = f64::NAN;
        let (n, b) = (self.nodes, self.border);
        let hg2 = hg * hg;
        let (p, v) = (&self.positions, &self.velocities);
        let combine = |v: &Matrix3<f64>, r: &Matrix3<f64>| -(v * hg + r * hg2);
        for i in 0..n {
            self.newton_upper[i] = combine(&v.upper[i], &p.upper[i]);
        }
        for i in 0..n {
            let mut pivot = Matrix3::identity() + combine(&v.diagonal[i], &p.diagonal[i]);
            if i > 0 {
                let w = combine(&v.lower[i], &p.lower[i]) * self.pivot_inverse[i - 1];
                pivot -= w * self.newton_upper[i - 1];
                self.multiplier[i] = w;
            }
            let Some(inv) = pivot
                .try_inverse()
                .filter(|m| m.iter().all(|e| e.is_finite()))
            else {
                return false;
            };
            self.pivot_inverse[i] = inv;
            self.upper_solved[i] = if i + 1 < n {
                inv * self.newton_upper[i]
            } else {
                Matrix3::zeros()
            };
        }
        // the border: M_nb, W = M_bn P⁻¹ and S = M_bb − W M_nb
        let last = self.pivot_inverse[n - 1];
        for c in 0..b {
            for r in 0..3 {
                self.node_body[(r, c)] = -(v.node_body[(r, c)] * hg + p.node_body[(r, c)] * hg2);
            }
        }
        for r in 0..b {
            let m: [f64; 3] =
                std::array::from_fn(|k| -(v.body_node[(r, k)] * hg + p.body_node[(r, k)] * hg2));
            for c in 0..3 {
                self.body_multiplier[(r, c)] = (0..3).map(|k| m[k] * last[(k, c)]).sum();
            }
        }
        for c in 0..b {
            for r in 0..b {
                let identity = if r == c { 1.0 } else { 0.0 };
                let coupling: f64 = (0..3)
                    .map(|k| self.body_multiplier[(r, k)] * self.node_body[(k, c)])
                    .sum();
                self.schur[(r, c)] =
                    identity - (v.body[(r, c)] * hg + p.body[(r, c)] * hg2) - coupling;
            }
        }
        if !lu_in_place(&mut self.schur, &mut self.pivots) {
            return false;
        }
        self.factored_for = hg;
        true
    }

    /// Solves M y = b in place (after [`BorderedJacobian::factor`]): forward elimination down
    /// the chain, the body by the Schur complement, back substitution up the chain.
    pub fn solve(&mut self, rhs: &mut [f64]) {
        let (n, b) = (self.nodes, self.border);
        let (chain, body) = rhs.split_at_mut(3 * n);
        let mut previous = Vector3::zeros();
        for (bi, w) in chain.chunks_exact_mut(3).zip(&self.multiplier) {
            // multiplier[0] is zero: node 0 has no lower neighbour
            let c = Vector3::new(bi[0], bi[1], bi[2]) - w * previous;
            bi.copy_from_slice(c.as_slice());
            previous = c;
        }
        let y = &mut self.body_rhs;
        for r in 0..b {
            y[r] = body[r]
                - (0..3)
                    .map(|k| self.body_multiplier[(r, k)] * previous[k])
                    .sum::<f64>();
        }
        lu_solve(&self.schur, &self.pivots, y.as_mut_slice());
        body.copy_from_slice(y.as_slice());
        let coupling: [f64; 3] =
            std::array::from_fn(|r| (0..b).map(|c| self.node_body[(r, c)] * y[c]).sum());
        let mut next = Vector3::zeros();
        for (i, bi) in chain.chunks_exact_mut(3).enumerate().rev() {
            let mut c = Vector3::new(bi[0], bi[1], bi[2]);
            if i + 1 == n {
                c -= Vector3::from(coupling);
            }
            // upper_solved of the last node is zero: it has no upper neighbour
            let y = self.pivot_inverse[i] * c - self.upper_solved[i] * next;
            bi.copy_from_slice(y.as_slice());
            next = y;
        }
    }

    /// Whether every entry is finite.
    pub fn is_finite(&self) -> bool {
        self.positions
            .values()
            .chain(self.velocities.values())
            .all(f64::is_finite)
    }

    /// The Jacobian's values, for FMU-state serialization (the factorization is recomputed).
    pub fn values(&self) -> Vec<f64> {
        self.positions
            .values()
            .chain(self.velocities.values())
            .collect()
    }

    /// Restores [`BorderedJacobian::values`]; false on a wrong length.
    pub fn set_values(&mut self, v: &[f64]) -> bool {
        let half = self.positions.len();
        if v.len() != 2 * half {
            return false;
        }
        self.positions.set_values(&v[..half]);
        self.velocities.set_values(&v[half..]);
        self.factored_for = f64::NAN;
        true
    }
}

/// LU with partial pivoting of the square `a` in place (Golub & Van Loan, Algorithm 3.4.1):
/// P a = L U, `pivots[k]` the row swapped with row k; false when a pivot is zero or not finite.
fn lu_in_place(a: &mut DMatrix<f64>, pivots: &mut [usize]) -> bool {
    let m = a.nrows();
    for k in 0..m {
        let (mut best, mut size) = (k, a[(k, k)].abs());
        for r in k + 1..m {
            if a[(r, k)].abs() > size {
                (best, size) = (r, a[(r, k)].abs());
            }
        }
        if size == 0.0 || !size.is_finite() {
            return false;
        }
        pivots[k] = best;
        if best != k {
            a.swap_rows(k, best);
        }
        let inv = 1.0 / a[(k, k)];
        for r in k + 1..m {
            a[(r, k)] *= inv;
        }
        for c in k + 1..m {
            let u = a[(k, c)];
            if u != 0.0 {
                for r in k + 1..m {
                    a[(r, c)] -= a[(r, k)] * u;
                }
            }
        }
    }
    true
}

/// Solves (L U) y = P b in place after [`lu_in_place`].
fn lu_solve(lu: &DMatrix<f64>, pivots: &[usize], y: &mut [f64]) {
    let m = y.len();
    for (k, &p) in pivots.iter().enumerate() {
        y.swap(k, p);
    }
    for r in 1..m {
        let s: f64 = (0..r).map(|c| lu[(r, c)] * y[c]).sum();
        y[r] -= s;
    }
    for r in (0..m).rev() {
        let s: f64 = (r + 1..m).map(|c| lu[(r, c)] * y[c]).sum();
        y[r] = (y[r] - s) / lu[(r, r)];
    }
}
