//! The [`MultiModalProblem`] trait: what a domain supplies to the planner (space, families,
//! validity, graph, start and goal) and nothing more; all sampling is done by the planner's
//! generic projection.

use crate::mode::{Goal, Mode};
use crate::query::Task;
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

    /// The start and goal the problem is solved for (its start configuration lies on the
    /// start mode's leaf and is valid).
    fn task(&self) -> &Task;

    /// The start configuration, `task().start.configuration` (implement [`task`](Self::task),
    /// not this).
    fn start_configuration(&self) -> &[f64] {
        &self.task().start.configuration
    }

    /// The start mode, `task().start.mode`.
    fn start_mode(&self) -> &Mode {
        &self.task().start.mode
    }

    /// The goal, `task().goal`.
    fn goal(&self) -> &Goal {
        &self.task().goal
    }
}

/// Implements the domain half of [`MultiModalProblem`] (`name`, `bounds`,
/// `distance_weights`, `graph`, `family_constraint`, `coparameter_map`, `leaf_constraint`)
/// inside an `impl MultiModalProblem for Wrapper` by forwarding to the field `$inner`, a
/// reference to (or value of) another problem. The wrapper writes `is_valid` and `task`
/// itself: a wrapper exists to change one of them (another query, timed validity checks).
///
/// ```
/// use multimodal_planner::{Mode, MultiModalProblem, Task, forward_domain, toy::Lines};
///
/// /// A problem whose configurations right of x = 0.9 are invalid.
/// struct Fenced<'a> {
///     inner: &'a Lines,
/// }
///
/// impl MultiModalProblem for Fenced<'_> {
///     forward_domain!(inner);
///     fn is_valid(&self, q: &[f64], mode: &Mode) -> bool {
///         q[0] <= 0.9 && self.inner.is_valid(q, mode)
///     }
///     fn task(&self) -> &Task {
///         self.inner.task()
///     }
/// }
///
/// let lines = Lines::new();
/// let fenced = Fenced { inner: &lines };
/// assert_eq!(fenced.name(), "toy-lines");
/// assert!(!fenced.is_valid(&[0.95, 0.9], fenced.start_mode()));
/// ```
#[macro_export]
macro_rules! forward_domain {
    ($inner:ident) => {
        fn name(&self) -> &str {
            self.$inner.name()
        }
        fn bounds(&self) -> &$crate::forwarded::Bounds {
            self.$inner.bounds()
        }
        fn distance_weights(&self) -> Option<&[f64]> {
            self.$inner.distance_weights()
        }
        fn graph(&self) -> &$crate::forwarded::TransitionGraph {
            self.$inner.graph()
        }
        fn family_constraint(
            &self,
            family: $crate::forwarded::FamilyId,
        ) -> &dyn $crate::forwarded::Constraint {
            self.$inner.family_constraint(family)
        }
        fn coparameter_map(
            &self,
            family: $crate::forwarded::FamilyId,
        ) -> &dyn $crate::forwarded::Constraint {
            self.$inner.coparameter_map(family)
        }
        fn leaf_constraint(
            &self,
            mode: &$crate::Mode,
        ) -> Option<Box<dyn $crate::forwarded::Constraint + '_>> {
            self.$inner.leaf_constraint(mode)
        }
    };
}
