//! Work counters and the result type of a single-mode query: [`WorkCounters`],
//! [`PlanStats`] and [`SingleModePath`].

use std::time::Duration;

/// Counters that the geodesic and the planners bump as they work (projections are
/// counted by the [`Projector`](constraint_manifold::Projector) itself).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct WorkCounters {
    /// Sampling attempts (each draw of a configuration, successful or not).
    pub samples: u64,
    /// Calls to [`StateValidity::is_valid`](crate::StateValidity::is_valid).
    pub validity_checks: u64,
    /// Discrete-geodesic walks started.
    pub geodesic_calls: u64,
    /// Nearest-neighbour queries (k-nearest counts once).
    pub nn_queries: u64,
}

/// Work of one query, all in deterministic counts (a seed reproduces them exactly).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PlanStats {
    /// Sampling attempts during the query.
    pub samples: u64,
    /// Projections (calls to `Projector::project`) during the query.
    pub projections: u64,
    /// Newton steps during the query.
    pub newton_steps: u64,
    /// Validity checks during the query.
    pub validity_checks: u64,
    /// Geodesic walks during the query.
    pub geodesic_calls: u64,
    /// Nearest-neighbour queries during the query.
    pub nn_queries: u64,
    /// Nodes of the roadmap (PRM) or of both trees (RRT-Connect) after the query.
    pub roadmap_nodes: usize,
    /// Edges of the roadmap or trees after the query.
    pub roadmap_edges: usize,
}

/// A path on one leaf, from the query's start to its goal.
///
/// Consecutive states are at most `lambda * delta` apart, every state satisfies the
/// constraint within the projector's tolerance, lies in bounds and is valid, and the
/// straight segment between consecutive states was checked at the geodesic's resolution
/// (see [`check_path`](crate::check_path)). The first state is the start, the last the goal,
/// both bit for bit as given.
#[derive(Debug, Clone, PartialEq)]
pub struct SingleModePath {
    /// The states, start first.
    pub states: Vec<Vec<f64>>,
    /// Sum of the distances between consecutive states.
    pub length: f64,
    /// Work done by the query.
    pub stats: PlanStats,
    /// Wall-clock time of the query (not deterministic; not part of the work counts).
    pub elapsed: Duration,
}
