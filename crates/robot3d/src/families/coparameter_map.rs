//! A family's co-parameter map as a constraint: [`CoparameterMap`] of any family that
//! says how to compute its co-parameters ([`Coparameters`]). `SegmentPosition`,
//! `RectanglePlacement` and `GraspPosition` are this map of their families.

use constraint_manifold::Constraint;

/// A mode family (its rows a [`Constraint`]) whose co-parameters theta(q), and their
/// Jacobian, it can compute.
pub trait Coparameters: Constraint {
    /// The number d of co-parameters.
    const DIM: usize;

    /// theta(q) into `out` (length d).
    fn map_function(&self, q: &[f64], out: &mut [f64]);

    /// d theta / d q into `out` (d x dof, row major).
    fn map_jacobian(&self, q: &[f64], out: &mut [f64]);

    /// The co-parameter map as a d-row [`Constraint`] (a copy of this family).
    fn coparameter_map(&self) -> CoparameterMap<Self>
    where
        Self: Clone,
    {
        CoparameterMap(self.clone())
    }
}

/// The co-parameter map of family `F`: d rows over the family's configuration space.
#[derive(Debug, Clone)]
pub struct CoparameterMap<F>(F);

impl<F: Coparameters> Constraint for CoparameterMap<F> {
    fn ambient_dim(&self) -> usize {
        self.0.ambient_dim()
    }

    fn codim(&self) -> usize {
        F::DIM
    }

    fn function(&self, q: &[f64], out: &mut [f64]) {
        self.0.map_function(q, out);
    }

    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        self.0.map_jacobian(q, out);
    }
}
