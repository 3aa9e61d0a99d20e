//! [`Query`] and [`WithQuery`]: another start or goal on the same problem, so that one
//! loaded scene answers several queries (and can share their [`Experience`](crate::Experience)).

use crate::mode::{Goal, Mode};
use crate::problem::MultiModalProblem;
use constraint_manifold::{Bounds, Constraint};
use serde::{Deserialize, Serialize};
use transition_graph::{FamilyId, TransitionGraph};

/// A start and a goal that replace the problem's own; `None` keeps the problem's.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Query {
    /// The start configuration and its mode.
    pub start: Option<QueryStart>,
    /// The goal.
    pub goal: Option<Goal>,
}

/// The start of a [`Query`]: a configuration on the leaf of its mode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QueryStart {
    /// The start configuration.
    pub configuration: Vec<f64>,
    /// Its mode.
    pub mode: Mode,
}

impl Query {
    /// Whether the query keeps the problem's own start and goal.
    pub fn is_default(&self) -> bool {
        self.start.is_none() && self.goal.is_none()
    }
}

/// `problem` with the start and goal of a [`Query`]; everything else (bounds, graph,
/// constraints, validity) is the problem's. The planner's checks of start and goal apply
/// to the query's as they do to the problem's.
#[derive(Debug, Clone, Copy)]
pub struct WithQuery<'a, P: ?Sized> {
    problem: &'a P,
    query: &'a Query,
}

impl<'a, P: MultiModalProblem + ?Sized> WithQuery<'a, P> {
    /// `problem` answering `query`.
    pub fn new(problem: &'a P, query: &'a Query) -> Self {
        Self { problem, query }
    }
}

impl<P: MultiModalProblem + ?Sized> MultiModalProblem for WithQuery<'_, P> {
    fn name(&self) -> &str {
        self.problem.name()
    }
    fn bounds(&self) -> &Bounds {
        self.problem.bounds()
    }
    fn distance_weights(&self) -> Option<&[f64]> {
        self.problem.distance_weights()
    }
    fn graph(&self) -> &TransitionGraph {
        self.problem.graph()
    }
    fn family_constraint(&self, family: FamilyId) -> &dyn Constraint {
        self.problem.family_constraint(family)
    }
    fn coparameter_map(&self, family: FamilyId) -> &dyn Constraint {
        self.problem.coparameter_map(family)
    }
    fn leaf_constraint(&self, mode: &Mode) -> Option<Box<dyn Constraint + '_>> {
        self.problem.leaf_constraint(mode)
    }
    fn is_valid(&self, q: &[f64], mode: &Mode) -> bool {
        self.problem.is_valid(q, mode)
    }
    fn start_configuration(&self) -> &[f64] {
        match &self.query.start {
            Some(s) => &s.configuration,
            None => self.problem.start_configuration(),
        }
    }
    fn start_mode(&self) -> &Mode {
        match &self.query.start {
            Some(s) => &s.mode,
            None => self.problem.start_mode(),
        }
    }
    fn goal(&self) -> &Goal {
        self.query
            .goal
            .as_ref()
            .unwrap_or_else(|| self.problem.goal())
    }
}
