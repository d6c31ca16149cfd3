//! The Jacobian shape of a 3-D chain of point masses bordered by a body (docs/model.md §7.16):
//! block-tridiagonal with 3×3 blocks over the n nodes, closed by a b × b block of the body that
//! is coupled to the last node only. The models write it
//! ([`crate::TetherSystem::bordered_jacobian`]), the implicit integrators factor it
//! ([`crate::integrators::bordered`]).

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

/// ∂a/∂(positions) or ∂a/∂(velocities) in the bordered shape.
#[derive(Debug, Clone, PartialEq)]
pub struct Bordered {
    /// ∂a_i/∂(node i − 1) (`lower[0]` zero).
    pub lower: Vec<Matrix3<f64>>,
    /// ∂a_i/∂(node i).
    pub diagonal: Vec<Matrix3<f64>>,
    /// ∂a_i/∂(node i + 1) (`upper[n − 1]` zero).
    pub upper: Vec<Matrix3<f64>>,
    /// ∂a_(last node)/∂(body): 3 × b.
    pub node_body: DMatrix<f64>,
    /// ∂a_(body)/∂(last node): b × 3.
    pub body_node: DMatrix<f64>,
    /// ∂a_(body)/∂(body): b × b.
    pub body: DMatrix<f64>,
}

impl Bordered {
    /// Zero blocks for `n` nodes and a body of `b` values.
    pub fn new(n: usize, b: usize) -> Self {
        Bordered {
            lower: vec![Matrix3::zeros(); n],
            diagonal: vec![Matrix3::zeros(); n],
            upper: vec![Matrix3::zeros(); n],
            node_body: DMatrix::zeros(3, b),
            body_node: DMatrix::zeros(b, 3),
            body: DMatrix::zeros(b, b),
        }
    }

    /// y = A x (x, y: n node triples, then b body values).
    pub fn apply(&self, x: &[f64], y: &mut [f64]) {
        let n = self.diagonal.len();
        let node = |i: usize| Vector3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
        let body = DVector::from_column_slice(&x[3 * n..]);
        for i in 0..n {
            let mut s = self.diagonal[i] * node(i);
            if i > 0 {
                s += self.lower[i] * node(i - 1);
            }
            if i + 1 < n {
                s += self.upper[i] * node(i + 1);
            }
            if i + 1 == n {
                s += &self.node_body * &body;
            }
            y[3 * i..3 * i + 3].copy_from_slice(s.as_slice());
        }
        let last = &self.body_node * node(n - 1);
        let yb = &self.body * &body + last;
        y[3 * n..].copy_from_slice(yb.as_slice());
    }

    pub(crate) fn values(&self) -> impl Iterator<Item = f64> + '_ {
        self.lower
            .iter()
            .chain(&self.diagonal)
            .chain(&self.upper)
            .flat_map(|m| m.iter().copied())
            .chain(self.node_body.iter().copied())
            .chain(self.body_node.iter().copied())
            .chain(self.body.iter().copied())
    }

    pub(crate) fn len(&self) -> usize {
        27 * self.diagonal.len() + self.node_body.len() + self.body_node.len() + self.body.len()
    }

    pub(crate) fn set_values(&mut self, v: &[f64]) {
        let mut it = v.iter().copied();
        let n = self.diagonal.len();
        for m in self
            .lower
            .iter_mut()
            .chain(self.diagonal.iter_mut())
            .chain(self.upper.iter_mut())
        {
            m.iter_mut().for_each(|e| *e = it.next().unwrap_or(0.0));
        }
        for m in [&mut self.node_body, &mut self.body_node, &mut self.body] {
            m.iter_mut().for_each(|e| *e = it.next().unwrap_or(0.0));
        }
        debug_assert_eq!(n, self.diagonal.len());
    }

    /// The block of rows of node i, columns of node j (|i − j| ≤ 1).
    pub(crate) fn block_mut(&mut self, i: usize, j: usize) -> &mut Matrix3<f64> {
        if j + 1 == i {
            &mut self.lower[i]
        } else if j == i {
            &mut self.diagonal[i]
        } else {
            &mut self.upper[i]
        }
    }
}
