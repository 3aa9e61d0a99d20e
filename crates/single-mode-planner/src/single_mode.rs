//! [`SingleModePlanner`]: the one interface of the single-mode planners (OMPL's `Planner`
//! for one query), implemented by [`Prm`](crate::Prm) and [`RrtConnect`](crate::RrtConnect).

use crate::budget::{Budget, PlanFailure};
use crate::context::LeafContext;
use crate::motion::{DiscreteMotionValidator, MotionValidator};
use crate::stats::{PlanStats, SingleModePath};
use crate::validity::StateValidity;
use constraint_manifold::Constraint;
use rand::RngCore;

/// A planner that answers single-mode queries on a leaf.
///
/// The trait is object safe for each choice of `C`, `V` and `M`: a caller can hold
/// `Box<dyn SingleModePlanner<dyn Constraint, dyn StateValidity>>` and choose the planner
/// at run time. The RNG is `&mut dyn RngCore` for the same reason (any `rand` generator
/// coerces to it; the workspace uses `rand_chacha::ChaCha8Rng`); one dynamic call per random
/// number is negligible next to a projection.
///
/// A planner may keep what it learnt between queries (the PRM keeps its roadmap); it must
/// then be given the same leaf each time.
pub trait SingleModePlanner<C, V, M = DiscreteMotionValidator>
where
    C: Constraint + ?Sized,
    V: StateValidity + ?Sized,
    M: MotionValidator,
{
    /// Plans from `start` to `goal` on the leaf of `context`, both on the leaf, in bounds
    /// and valid, within `budget`. Deterministic for a given planner state and `rng` state
    /// unless `budget.time_limit` stops it.
    fn plan(
        &mut self,
        context: &mut LeafContext<'_, C, V, M>,
        start: &[f64],
        goal: &[f64],
        budget: &Budget,
        rng: &mut dyn RngCore,
    ) -> Result<SingleModePath, PlanFailure>;

    /// Work of all queries so far, added up, failed ones included (sizes are the current
    /// ones: the nodes and edges the planner holds now).
    fn total_stats(&self) -> PlanStats;
}
