//! What a solve returns: the [`PlanReport`] with its [`PlanOutcome`] (the path, or the
//! reason there is none) and the [`SearchStats`] of the run; and the [`ProblemError`]s
//! found before search starts.

use crate::mode::MultiModalPath;
use crate::progress::SearchProgress;
use crate::validate::Violation;
use serde::{Deserialize, Serialize};
use std::time::Duration;
use thiserror::Error;
use transition_graph::TransitionWeights;

/// Work and time of one solve. Everything but the durations is a deterministic count: the
/// same seed gives the same numbers.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SearchStats {
    /// Tree-search iterations.
    pub iterations: u64,
    /// Nodes in the tree (the start included).
    pub tree_nodes: u64,
    /// Lead queries asked of the strategy.
    pub lead_queries: u64,
    /// Lead queries that found no lead (destination unreachable from the node).
    pub no_leads: u64,
    /// Lead steps attempted (transition searches started).
    pub transitions_attempted: u64,
    /// Transition searches that found a transition configuration.
    pub transitions_found: u64,
    /// Projection attempts made while sampling transitions.
    pub transition_samples: u64,
    /// Single-mode planning queries.
    pub single_mode_attempted: u64,
    /// Single-mode queries that found a path.
    pub single_mode_succeeded: u64,
    /// Projections over the whole solve (transition sampling and single-mode planning).
    pub projections: u64,
    /// Newton steps over the whole solve.
    pub newton_steps: u64,
    /// Validity checks over the whole solve.
    pub validity_checks: u64,
    /// Leaves that own a roadmap.
    pub roadmaps: u64,
    /// Roadmap nodes over all leaves.
    pub roadmap_nodes: u64,
    /// Mode changes in the returned path (0 when unsolved).
    pub mode_changes: u64,
    /// Wall-clock time in lead queries.
    pub lead_time: Duration,
    /// Wall-clock time in transition sampling.
    pub transition_time: Duration,
    /// Wall-clock time in single-mode planning.
    pub single_mode_time: Duration,
    /// Wall-clock time of the whole solve.
    pub total_time: Duration,
}

/// Why a search ended without a path.
#[derive(Debug, Clone, PartialEq, Error, Serialize, Deserialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum SearchFailure {
    /// The wall-clock limit was reached.
    #[error("time limit of {seconds} s reached")]
    TimeLimit {
        /// The limit.
        seconds: f64,
    },
    /// The iteration budget ran out.
    #[error("iteration budget of {iterations} exhausted")]
    IterationBudget {
        /// The budget.
        iterations: u64,
    },
    /// The solve was stopped from outside through its [`StopFlag`](crate::StopFlag).
    #[error("stopped on request")]
    Stopped,
    /// The discrete layer reported an inconsistency (a bug, not a property of the problem).
    #[error("internal error in the discrete layer: {0}")]
    Internal(String),
    /// The planner found a path that its own independent validator rejected (a bug in the
    /// planner or an inconsistent problem, never a property of the scene).
    #[error("planned path failed validation: {violation}")]
    InvalidPlan {
        /// What the validator found.
        violation: Violation,
    },
}

impl SearchFailure {
    /// Whether this failure is a bug (internal error or a self-rejected plan) rather than
    /// a budget running out.
    pub fn is_internal(&self) -> bool {
        matches!(self, Self::Internal(_) | Self::InvalidPlan { .. })
    }
}

/// How a solve ended: with a validated path or with the reason there is none.
#[derive(Debug, Clone, PartialEq)]
pub enum PlanOutcome {
    /// A path that passed [`validate`](crate::validate) with the planner's own validator
    /// config before being returned.
    Solved(MultiModalPath),
    /// Why there is no path.
    Failed(SearchFailure),
}

/// The outcome of one solve.
#[derive(Debug, Clone)]
pub struct PlanReport {
    /// The validated path, or why there is none.
    pub outcome: PlanOutcome,
    /// Work and time.
    pub stats: SearchStats,
    /// The learnt transition weights at the end (None for Uniform).
    pub weights: Option<TransitionWeights>,
    /// How far the search got: per family edge the attempts and their ends, and the
    /// family sequence to the tree node nearest the goal (the material of a failure
    /// report).
    pub progress: SearchProgress,
    /// The seed that produced this run.
    pub seed: u64,
}

impl PlanReport {
    /// Whether a path was found.
    pub fn solved(&self) -> bool {
        matches!(self.outcome, PlanOutcome::Solved(_))
    }

    /// The report of a solve that failed before any work (empty stats, no weights).
    pub fn failed(failure: SearchFailure, seed: u64) -> Self {
        Self {
            outcome: PlanOutcome::Failed(failure),
            stats: SearchStats::default(),
            weights: None,
            progress: SearchProgress::default(),
            seed,
        }
    }

    /// The path, when solved.
    pub fn path(&self) -> Option<&MultiModalPath> {
        match &self.outcome {
            PlanOutcome::Solved(path) => Some(path),
            PlanOutcome::Failed(_) => None,
        }
    }

    /// The path, when solved, taking it out of the report.
    pub fn into_path(self) -> Option<MultiModalPath> {
        match self.outcome {
            PlanOutcome::Solved(path) => Some(path),
            PlanOutcome::Failed(_) => None,
        }
    }

    /// Why there is no path, when unsolved.
    pub fn failure(&self) -> Option<&SearchFailure> {
        match &self.outcome {
            PlanOutcome::Solved(_) => None,
            PlanOutcome::Failed(failure) => Some(failure),
        }
    }
}

/// The problem cannot be searched: found before the first iteration.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ProblemError {
    /// The planner configuration is invalid.
    #[error("planner configuration: {0}")]
    Config(#[from] crate::config::ConfigError),
    /// The start configuration has the wrong length, is not finite or is out of bounds.
    #[error("start configuration: {0}")]
    StartMalformed(String),
    /// The start mode names an unknown family or a bad co-parameter.
    #[error("start mode: {0}")]
    StartMode(String),
    /// The start configuration is off its leaf.
    #[error(
        "start configuration is off the leaf of its mode (residual {residual:.3e} > {tolerance:.1e})"
    )]
    StartOffLeaf {
        /// The residual.
        residual: f64,
        /// The tolerance.
        tolerance: f64,
    },
    /// The start configuration is in collision in its mode.
    #[error("start configuration is invalid (in collision) in its mode")]
    StartInvalid,
    /// The goal is malformed (unknown family, bad box, bad configuration).
    #[error("goal: {0}")]
    Goal(String),
    /// The goal family cannot be reached from the start family in the transition graph.
    #[error(
        "goal family {goal:?} is unreachable from start family {start:?} in the transition graph"
    )]
    GoalUnreachable {
        /// Start family name.
        start: String,
        /// Goal family name.
        goal: String,
    },
    /// The problem's distance weights are unusable (wrong length, negative, non-finite).
    #[error("distance weights: {0}")]
    DistanceWeights(String),
    /// The projection settings derived from the planner configuration are unusable.
    #[error("projection settings: {0}")]
    Projection(String),
    /// The lead strategy could not be built.
    #[error("lead strategy: {0}")]
    Strategy(String),
    /// Kept experience (or a prior) does not fit this planner: another graph, strategy or
    /// single-mode settings.
    #[error("experience: {0}")]
    Experience(String),
}
