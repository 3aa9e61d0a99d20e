//! Checks shared by the planners before a query starts: dimensions agree, and start and goal
//! are finite, in bounds, on the manifold and valid ([`begin_query`]); and the query's
//! bookkeeping (start time, projector counters, work) from which its [`PlanStats`] follow.

use crate::budget::{Endpoint, EndpointFault, PlanFailure};
use crate::context::LeafContext;
use crate::space::Space;
use crate::stats::{PlanStats, WorkCounters};
use crate::validity::StateValidity;
use constraint_manifold::{Constraint, ProjectionStats, Projector};
use std::time::Instant;

/// A query under way: when it started, the projector's counters at that moment, the work
/// done since, and the common dimension.
pub struct Query {
    /// When the query started (for the wall-clock cap and `elapsed`).
    pub started: Instant,
    /// The projector's counters when the query started.
    before: ProjectionStats,
    /// Work done by the query so far.
    pub work: WorkCounters,
    /// The common dimension of constraint, space, start and goal.
    pub dim: usize,
}

impl Query {
    /// The query's stats so far, with the given roadmap (or trees) size.
    pub fn stats(&self, projector: &Projector, nodes: usize, edges: usize) -> PlanStats {
        let p = projector.stats();
        PlanStats {
            samples: self.work.samples,
            projections: p.projections - self.before.projections,
            newton_steps: p.newton_steps - self.before.newton_steps,
            validity_checks: self.work.validity_checks,
            geodesic_calls: self.work.geodesic_calls,
            nn_queries: self.work.nn_queries,
            roadmap_nodes: nodes,
            roadmap_edges: edges,
        }
    }
}

/// Starts a query: records the time and the projector's counters, then checks that the
/// dimensions agree ([`common_dim`], with the planner's own dimension if it has one) and
/// that start and goal are good ([`check_endpoint`], start first). The endpoint checks'
/// validity calls are counted in the query's work.
pub(crate) fn begin_query<C, V, M>(
    context: &mut LeafContext<'_, C, V, M>,
    start: &[f64],
    goal: &[f64],
    planner: Option<usize>,
) -> Result<Query, PlanFailure>
where
    C: Constraint + ?Sized,
    V: StateValidity + ?Sized,
{
    let started = Instant::now();
    let before = context.projector.stats();
    let mut work = WorkCounters::default();
    let dim = common_dim(context.constraint, context.space, start, goal, planner)?;
    for (q, which) in [(start, Endpoint::Start), (goal, Endpoint::Goal)] {
        check_endpoint(context, q, which, &mut work)?;
    }
    Ok(Query {
        started,
        before,
        work,
        dim,
    })
}

/// The common dimension of constraint, space, start and goal (and the planner's, if set).
pub(crate) fn common_dim<C: Constraint + ?Sized>(
    constraint: &C,
    space: &Space,
    start: &[f64],
    goal: &[f64],
    planner: Option<usize>,
) -> Result<usize, PlanFailure> {
    let n = constraint.ambient_dim();
    let mismatch = |what, found| PlanFailure::DimensionMismatch {
        what,
        expected: n,
        found,
    };
    if space.dim() != n {
        return Err(mismatch("space", space.dim()));
    }
    if start.len() != n {
        return Err(mismatch("start", start.len()));
    }
    if goal.len() != n {
        return Err(mismatch("goal", goal.len()));
    }
    if let Some(p) = planner.filter(|&p| p != n) {
        return Err(mismatch("planner's roadmap", p));
    }
    Ok(n)
}

/// Checks one endpoint: finite, in bounds, on the manifold, valid.
pub(crate) fn check_endpoint<C, V, M>(
    context: &mut LeafContext<'_, C, V, M>,
    q: &[f64],
    which: Endpoint,
    work: &mut WorkCounters,
) -> Result<(), PlanFailure>
where
    C: Constraint + ?Sized,
    V: StateValidity + ?Sized,
{
    let fail = |fault| Err(PlanFailure::BadEndpoint { which, fault });
    if q.iter().any(|x| !x.is_finite()) {
        return fail(EndpointFault::NonFinite);
    }
    if !context.space.contains(q) {
        return fail(EndpointFault::OutOfBounds);
    }
    let residual = context.projector.residual_norm(context.constraint, q);
    if !(residual <= context.projector.config().tolerance) {
        return fail(EndpointFault::OffManifold { residual });
    }
    work.validity_checks += 1;
    if !context.validity.is_valid(q) {
        return fail(EndpointFault::Invalid);
    }
    Ok(())
}

/// Fills `out` with a sample on the manifold inside the bounds (one attempt: uniform in the
/// box, then projection, angles brought into the box by whole turns). Counts the attempt.
pub(crate) fn sample_once<C, V, M, R>(
    context: &mut LeafContext<'_, C, V, M>,
    rng: &mut R,
    out: &mut [f64],
    work: &mut WorkCounters,
) -> bool
where
    C: Constraint + ?Sized,
    V: ?Sized,
    R: rand::Rng + ?Sized,
{
    work.samples += 1;
    context.space.bounds().sample_uniform(rng, out);
    context.projector.project(context.constraint, out).is_ok()
        && context.space.bounds().wrap_into(out)
}
