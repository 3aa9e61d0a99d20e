//! The outcome of one attempt to follow a lead step, which drives the weight update.

use serde::{Deserialize, Serialize};

/// What happened when the planner tried to go from `(A, theta_a)` to a cell of `B`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// A transition was found and single-mode planning reached it (small penalty, default 3).
    Success,
    /// A transition was found but single-mode planning to it failed (default 5).
    PlanningFailed,
    /// No transition configuration was found (largest penalty, default 10).
    NoTransition,
}
