//! [`Experience`]: what solves on one problem have learnt — the lead strategy's transition
//! weights and every leaf's roadmap — kept so that a later query (another seed, start or
//! goal of the same scene) starts from it instead of from scratch.

use crate::leaves::LeafPlanners;
use crate::report::{PlanReport, ProblemError};
use lead_planner::{LeadStrategy, StrategyKind};
use transition_graph::{TransitionGraph, TransitionWeights};

/// Learnt weights and per-leaf roadmaps carried from one query to the next.
///
/// Made by [`Planner::experience`](crate::Planner::experience) (fresh: a first query on it
/// replays [`Planner::solve`](crate::Planner::solve) bit for bit) or
/// [`Planner::experience_from_prior`](crate::Planner::experience_from_prior) (weights saved
/// by an earlier run), and used by
/// [`Planner::solve_with_experience`](crate::Planner::solve_with_experience). Roadmaps are
/// keyed by leaf (family and co-parameter), so they are reused only where a later query
/// plans on the same leaf; the problem's validity must be the same (the same scene).
#[derive(Debug)]
pub struct Experience {
    strategy: Box<dyn LeadStrategy>,
    leaves: LeafPlanners,
    queries: u64,
}

impl Experience {
    pub(crate) fn new(strategy: Box<dyn LeadStrategy>, leaves: LeafPlanners) -> Self {
        Self {
            strategy,
            leaves,
            queries: 0,
        }
    }

    /// The strategy kind the experience was learnt with.
    pub fn kind(&self) -> StrategyKind {
        self.strategy.kind()
    }

    /// The learnt transition weights (`None` for Uniform).
    pub fn weights(&self) -> Option<&TransitionWeights> {
        self.strategy.weights()
    }

    /// Queries solved on this experience so far.
    pub fn queries(&self) -> u64 {
        self.queries
    }

    /// Leaves that own a roadmap.
    pub fn roadmaps(&self) -> usize {
        self.leaves.len()
    }

    /// Roadmap nodes over all leaves.
    pub fn roadmap_nodes(&self) -> usize {
        self.leaves.total_nodes()
    }

    /// Checks that a planner of `kind` on `graph` whose fresh leaf planners are `fresh` can
    /// use this experience.
    pub(crate) fn check_fits(
        &self,
        kind: StrategyKind,
        graph: &TransitionGraph,
        fresh: &LeafPlanners,
    ) -> Result<(), ProblemError> {
        if self.kind() != kind {
            return Err(ProblemError::Experience(format!(
                "it was learnt by the {} strategy, this planner uses {kind}",
                self.kind()
            )));
        }
        if let Some(w) = self.weights().filter(|w| !w.fits(graph)) {
            return Err(ProblemError::Experience(format!(
                "its weights were learnt on another graph (shape {:#x})",
                w.shape_id()
            )));
        }
        if !self.leaves.same_settings(fresh) {
            return Err(ProblemError::Experience(
                "its roadmaps were grown with other single-mode settings".into(),
            ));
        }
        Ok(())
    }

    /// The roadmaps, for the simplifier of a path solved on this experience.
    pub(crate) fn leaves_mut(&mut self) -> &mut LeafPlanners {
        &mut self.leaves
    }

    /// Runs one query on the strategy and roadmaps and counts it.
    pub(crate) fn run_query(
        &mut self,
        query: impl FnOnce(&mut dyn LeadStrategy, &mut LeafPlanners) -> PlanReport,
    ) -> PlanReport {
        self.queries += 1;
        query(self.strategy.as_mut(), &mut self.leaves)
    }
}
