//! Checks shared by the planners before a query starts: dimensions agree, and start and goal
//! are finite, in bounds, on the manifold and valid.

use crate::budget::{Endpoint, EndpointFault, PlanFailure};
use crate::space::Space;
use crate::stats::WorkCounters;
use crate::validity::StateValidity;
use constraint_manifold::{Constraint, Projector};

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
pub(crate) fn check_endpoint<C, V>(
    constraint: &C,
    validity: &V,
    space: &Space,
    projector: &mut Projector,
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
    if !space.contains(q) {
        return fail(EndpointFault::OutOfBounds);
    }
    let residual = projector.residual_norm(constraint, q);
    if !(residual <= projector.config().tolerance) {
        return fail(EndpointFault::OffManifold { residual });
    }
    work.validity_checks += 1;
    if !validity.is_valid(q) {
        return fail(EndpointFault::Invalid);
    }
    Ok(())
}

/// Fills `out` with a sample on the manifold inside the bounds (one attempt: uniform in the
/// box, then projection). Counts the attempt.
pub(crate) fn sample_once<C, R>(
    constraint: &C,
    space: &Space,
    projector: &mut Projector,
    rng: &mut R,
    out: &mut [f64],
    work: &mut WorkCounters,
) -> bool
where
    C: Constraint + ?Sized,
    R: rand::Rng + ?Sized,
{
    work.samples += 1;
    space.bounds().sample_uniform(rng, out);
    projector.project(constraint, out).is_ok() && space.contains(out)
}
