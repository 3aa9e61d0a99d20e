//! The empty constraint: zero rows over an n-dimensional space.

use constraint_manifold::Constraint;

/// A constraint with no rows (every configuration satisfies it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NoRows {
    /// Ambient dimension.
    pub n: usize,
}

impl Constraint for NoRows {
    fn ambient_dim(&self) -> usize {
        self.n
    }
    fn codim(&self) -> usize {
        0
    }
    fn function(&self, _q: &[f64], _out: &mut [f64]) {}
    fn jacobian(&self, _q: &[f64], _out: &mut [f64]) {}
}
