//! The [`MultiModalProblem`] trait: what a domain supplies to the planner (space, families,
//! validity, graph, start and goal) and nothing more; all sampling is done by the planner's
//! generic projection.

use crate::mode::{Goal, Mode};
use constraint_manifold::{Bounds, Constraint};
use transition_graph::{FamilyId, TransitionGraph};

/// A multi-modal planning problem.
///
/// The configuration space is the box [`bounds`](Self::bounds). Each mode family is a
/// foliation given by a *family constraint* F (zero on the union of its leaves; it may have
/// zero rows) and a *co-parameter map* pi: R^n -> [0,1]^d, both as [`Constraint`]s (a
/// co-parameter map is a smooth map with a Jacobian, so the same trait serves: its `codim`
/// is d). The leaf with co-parameter theta is [F(q); pi(q) - theta] = 0, built by
/// [`GenericLeaf`](crate::GenericLeaf) unless the problem supplies a cheaper equivalent via
/// [`leaf_constraint`](Self::leaf_constraint).
///
/// Families are the ids of [`graph`](Self::graph); every method taking a `FamilyId` is only
/// called with ids of that graph.
pub trait MultiModalProblem: Send + Sync {
    /// A short name for reports.
    fn name(&self) -> &str {
        "multi-modal problem"
    }

    /// The configuration box Q.
    fn bounds(&self) -> &Bounds;

    /// Per-coordinate weights of the weighted Euclidean distance (default: all 1).
    fn distance_weights(&self) -> Option<&[f64]> {
        None
    }

    /// The transition graph over families (families, co-parameter dimensions and cells,
    /// directed edges).
    fn graph(&self) -> &TransitionGraph;

    /// The family constraint F of `family` (ambient dimension n, k >= 0 rows).
    fn family_constraint(&self, family: FamilyId) -> &dyn Constraint;

    /// The co-parameter map pi of `family` (ambient dimension n, d rows, values in [0,1]
    /// on the family's leaves).
    fn coparameter_map(&self, family: FamilyId) -> &dyn Constraint;

    /// A cheaper constraint equivalent to the generic leaf [F; pi - theta] of `mode`, if the
    /// family has one; `None` (the default) makes the planner use the generic leaf.
    fn leaf_constraint(&self, mode: &Mode) -> Option<Box<dyn Constraint + '_>> {
        let _ = mode;
        None
    }

    /// Whether configuration `q` (inside the bounds) is valid in `mode`: collision-free
    /// with the contacts that mode allows (e.g. a held object does not collide with its
    /// holder).
    fn is_valid(&self, q: &[f64], mode: &Mode) -> bool;

    /// The start configuration (on the start mode's leaf, valid).
    fn start_configuration(&self) -> &[f64];

    /// The start mode.
    fn start_mode(&self) -> &Mode;

    /// The goal.
    fn goal(&self) -> &Goal;
}
