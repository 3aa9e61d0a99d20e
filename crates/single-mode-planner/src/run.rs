//! One single-mode query in progress, and the one implementation of
//! [`SingleModePlanner::plan`] that every planner of this crate shares.
//!
//! A planner supplies only its loop ([`QueryLoop::run`]); `plan` checks the endpoints
//! ([`begin_query`]), runs the loop, adds the query's work to the planner's totals and
//! assembles the [`SingleModePath`]. The loop sees the query through [`QueryOps`]: sample,
//! check, walk, count, and whether the budget allows going on, so that its helpers are
//! generic over one type instead of repeating the leaf's three type parameters and their
//! bounds. Both traits are sealed: they are public only inside this crate's private module.

use crate::budget::{Budget, PlanFailure};
use crate::context::LeafContext;
use crate::endpoints::{Query, begin_query, sample_once};
use crate::geodesic::{Geodesic, GeodesicConfig, StepLimit, Walk};
use crate::motion::MotionValidator;
use crate::single_mode::SingleModePlanner;
use crate::space::Space;
use crate::stats::{PlanStats, SingleModePath};
use crate::validity::StateValidity;
use constraint_manifold::Constraint;
use rand::RngCore;

/// The operations of a query in progress that a planner's loop is made of. Every one
/// counts its work in the query's [`WorkCounters`](crate::WorkCounters).
pub trait QueryOps {
    /// The dimension of the leaf's configurations.
    fn dim(&self) -> usize;

    /// The ambient space.
    fn space(&self) -> &Space;

    /// Whether the budget allows another iteration ([`Budget::check`]).
    fn go_on(&self) -> Result<(), PlanFailure>;

    /// One sampling attempt into `out`: uniform in the box, projected, in bounds.
    fn sample(&mut self, out: &mut [f64]) -> bool;

    /// Whether `q` is valid (one counted validity check).
    fn is_valid(&mut self, q: &[f64]) -> bool;

    /// Counts one nearest-neighbour query.
    fn count_nn_query(&mut self);

    /// [`Geodesic::walk`] from `from` toward `to` on the query's leaf.
    fn walk(
        &mut self,
        geodesic: &mut Geodesic,
        ends: [&[f64]; 2],
        max_length: f64,
        out: &mut Vec<f64>,
    ) -> Walk;

    /// [`Geodesic::connect_limited`] from `from` to `to` on the query's leaf (a roadmap
    /// edge).
    fn connect(
        &mut self,
        geodesic: &mut Geodesic,
        ends: [&[f64]; 2],
        limit: StepLimit,
        out: &mut Vec<f64>,
    ) -> Walk;
}

/// A query in progress: the leaf's context, the query's bookkeeping, its budget and the
/// caller's RNG.
pub struct QueryRun<'q, 'c, C: ?Sized, V: ?Sized, M> {
    context: &'q mut LeafContext<'c, C, V, M>,
    query: Query,
    budget: &'q Budget,
    rng: &'q mut dyn RngCore,
}

impl<C, V, M> QueryOps for QueryRun<'_, '_, C, V, M>
where
    C: Constraint + ?Sized,
    V: StateValidity + ?Sized,
    M: MotionValidator,
{
    fn dim(&self) -> usize {
        self.query.dim
    }

    fn space(&self) -> &Space {
        self.context.space
    }

    fn go_on(&self) -> Result<(), PlanFailure> {
        self.budget.check(&self.query.work, self.query.started)
    }

    fn sample(&mut self, out: &mut [f64]) -> bool {
        sample_once(self.context, self.rng, out, &mut self.query.work)
    }

    fn is_valid(&mut self, q: &[f64]) -> bool {
        self.query.work.validity_checks += 1;
        self.context.validity.is_valid(q)
    }

    fn count_nn_query(&mut self) {
        self.query.work.nn_queries += 1;
    }

    #[inline]
    fn walk(
        &mut self,
        geodesic: &mut Geodesic,
        [from, to]: [&[f64]; 2],
        max_length: f64,
        out: &mut Vec<f64>,
    ) -> Walk {
        geodesic.walk(
            self.context,
            from,
            to,
            max_length,
            out,
            &mut self.query.work,
        )
    }

    #[inline]
    fn connect(
        &mut self,
        geodesic: &mut Geodesic,
        ends: [&[f64]; 2],
        limit: StepLimit,
        out: &mut Vec<f64>,
    ) -> Walk {
        geodesic.connect_limited(self.context, ends, limit, out, &mut self.query.work)
    }
}

/// What one planner adds to the shared `plan`: its loop, and its bookkeeping.
pub trait QueryLoop {
    /// The dimension the planner is already bound to (a PRM's roadmap), if any.
    fn bound_dim(&self) -> Option<usize>;

    /// The loop of one query whose endpoints `[start, goal]` were accepted: the path's
    /// states, start first and goal last, or why the budget stopped it.
    fn run<R: QueryOps>(&mut self, run: &mut R, ends: [&[f64]; 2]) -> Outcome;

    /// The nodes and edges the planner holds after a query.
    fn size(&self) -> (usize, usize);

    /// The parts every planner has.
    fn core(&self) -> &PlannerCore;

    /// The same, to change.
    fn core_mut(&mut self) -> &mut PlannerCore;
}

/// What every planner of this crate holds besides its own structures: the geodesic walker,
/// the sample and walk buffers (reused, so queries do not allocate them again) and the
/// running total of its work.
#[derive(Debug, Clone)]
pub struct PlannerCore {
    pub(crate) geodesic: Geodesic,
    pub(crate) sample: Vec<f64>,
    pub(crate) walk: Vec<f64>,
    pub(crate) total: PlanStats,
}

impl PlannerCore {
    /// Empty buffers and totals, and a walker with `geodesic`, after validating it.
    pub(crate) fn new(geodesic: GeodesicConfig) -> Result<Self, PlanFailure> {
        Ok(Self {
            geodesic: Geodesic::new(geodesic).map_err(|e| PlanFailure::Config(e.to_string()))?,
            sample: Vec::new(),
            walk: Vec::new(),
            total: PlanStats::default(),
        })
    }
}

/// How a query's loop ended: the path's states (one `Vec` each), or why it stopped.
pub type Outcome = Result<Vec<Vec<f64>>, PlanFailure>;

impl<T, C, V, M> SingleModePlanner<C, V, M> for T
where
    T: QueryLoop,
    C: Constraint + ?Sized,
    V: StateValidity + ?Sized,
    M: MotionValidator,
{
    /// Checks the endpoints, runs the planner's loop, and adds the query's work to its
    /// totals (failed queries included). Deterministic for a given planner state and
    /// `rng` state unless `budget.time_limit` stops it.
    fn plan(
        &mut self,
        context: &mut LeafContext<'_, C, V, M>,
        start: &[f64],
        goal: &[f64],
        budget: &Budget,
        rng: &mut dyn RngCore,
    ) -> Result<SingleModePath, PlanFailure> {
        let query = begin_query(context, start, goal, self.bound_dim())?;
        let mut run = QueryRun {
            context,
            query,
            budget,
            rng,
        };
        let result = self.run(&mut run, [start, goal]);
        let (nodes, edges) = self.size();
        let stats = run.query.stats(run.context.projector, nodes, edges);
        self.core_mut().total += stats;
        let states = result?;
        Ok(SingleModePath {
            length: path_length(run.context.space, &states),
            states,
            stats,
            elapsed: run.query.started.elapsed(),
        })
    }

    fn total_stats(&self) -> PlanStats {
        self.core().total
    }
}

/// Sum of the distances between consecutive states.
pub(crate) fn path_length(space: &Space, states: &[Vec<f64>]) -> f64 {
    states
        .windows(2)
        .map(|w| space.distance(&w[0], &w[1]))
        .sum()
}
