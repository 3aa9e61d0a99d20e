//! Leaf constraints: the generic leaf [F(q); pi(q) - theta] of a mode, and the
//! co-parameter of a configuration.

use crate::mode::Mode;
use crate::problem::MultiModalProblem;
use constraint_manifold::{Constraint, Stacked};

/// The generic leaf constraint of a mode: the family constraint stacked over the
/// co-parameter map minus theta. Works for any family; borrows both parts.
pub struct GenericLeaf<'a>(Stacked<&'a dyn Constraint, Offset<'a>>);

impl<'a> GenericLeaf<'a> {
    /// The leaf of `family`/`map` at `theta` (`theta.len()` must equal `map.codim()`, and
    /// both parts must share the ambient dimension: checked by [`GenericLeaf::try_new`]).
    pub fn try_new(
        family: &'a dyn Constraint,
        map: &'a dyn Constraint,
        theta: &'a [f64],
    ) -> Option<Self> {
        if theta.len() != map.codim() {
            return None;
        }
        Stacked::new(family, Offset { map, theta }).ok().map(Self)
    }
}

impl Constraint for GenericLeaf<'_> {
    fn ambient_dim(&self) -> usize {
        self.0.ambient_dim()
    }
    fn codim(&self) -> usize {
        self.0.codim()
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        self.0.function(q, out);
    }
    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        self.0.jacobian(q, out);
    }
}

/// The co-parameter map minus theta, pi(q) - theta: zero on the leaf at theta. Its
/// Jacobian is the map's.
struct Offset<'a> {
    map: &'a dyn Constraint,
    theta: &'a [f64],
}

impl Constraint for Offset<'_> {
    fn ambient_dim(&self) -> usize {
        self.map.ambient_dim()
    }
    fn codim(&self) -> usize {
        self.map.codim()
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        self.map.function(q, out);
        for (pi, t) in out.iter_mut().zip(self.theta) {
            *pi -= t;
        }
    }
    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        self.map.jacobian(q, out);
    }
}

/// The leaf constraint of `mode` in `problem`: the problem's own when it has one, else the
/// generic leaf. `None` when the mode's theta has the wrong length.
pub fn leaf_of<'a, P: MultiModalProblem + ?Sized>(
    problem: &'a P,
    mode: &'a Mode,
) -> Option<Box<dyn Constraint + 'a>> {
    if let Some(c) = problem.leaf_constraint(mode) {
        return Some(c);
    }
    GenericLeaf::try_new(
        problem.family_constraint(mode.family),
        problem.coparameter_map(mode.family),
        &mode.theta,
    )
    .map(|l| Box::new(l) as Box<dyn Constraint + 'a>)
}

/// pi(q) for `family`: the co-parameter of configuration `q`.
pub fn coparameter_of<P: MultiModalProblem + ?Sized>(
    problem: &P,
    family: transition_graph::FamilyId,
    q: &[f64],
) -> Vec<f64> {
    let map = problem.coparameter_map(family);
    let mut theta = vec![0.0; map.codim()];
    map.function(q, &mut theta);
    theta
}
