//! [`Task`] (what a problem is solved for), [`Query`] and [`WithQuery`]: another start or goal on the same problem, so that one
//! loaded scene answers several queries (and can share their [`Experience`](crate::Experience)).

use crate::mode::{Goal, Mode};
use crate::problem::MultiModalProblem;
use serde::{Deserialize, Serialize};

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

/// What a problem is solved for: its start and its goal (OMPL's problem definition, to the
/// domain's space information).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Task {
    /// The start configuration and its mode.
    pub start: QueryStart,
    /// The goal.
    pub goal: Goal,
}

/// `problem` with the start and goal of a [`Query`]; everything else (bounds, graph,
/// constraints, validity) is the problem's. The planner's checks of start and goal apply
/// to the query's as they do to the problem's.
#[derive(Debug, Clone)]
pub struct WithQuery<'a, P: ?Sized> {
    problem: &'a P,
    task: Task,
}

impl<'a, P: MultiModalProblem + ?Sized> WithQuery<'a, P> {
    /// `problem` answering `query`.
    pub fn new(problem: &'a P, query: &Query) -> Self {
        let own = problem.task();
        let task = Task {
            start: query.start.clone().unwrap_or_else(|| own.start.clone()),
            goal: query.goal.clone().unwrap_or_else(|| own.goal.clone()),
        };
        Self { problem, task }
    }
}

impl<P: MultiModalProblem + ?Sized> MultiModalProblem for WithQuery<'_, P> {
    crate::forward_domain!(problem);
    fn is_valid(&self, q: &[f64], mode: &Mode) -> bool {
        self.problem.is_valid(q, mode)
    }
    fn task(&self) -> &Task {
        &self.task
    }
}
