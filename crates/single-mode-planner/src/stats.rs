//! Work counters and the result type of a single-mode query: [`WorkCounters`],
//! [`PlanStats`] and [`SingleModePath`].

use std::ops::AddAssign;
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

impl AddAssign for PlanStats {
    /// Accumulates a later query's stats: the work counts are added; the roadmap sizes are
    /// sizes, not work, so they become the later query's (the roadmap as it is now).
    fn add_assign(&mut self, later: Self) {
        self.samples += later.samples;
        self.projections += later.projections;
        self.newton_steps += later.newton_steps;
        self.validity_checks += later.validity_checks;
        self.geodesic_calls += later.geodesic_calls;
        self.nn_queries += later.nn_queries;
        self.roadmap_nodes = later.roadmap_nodes;
        self.roadmap_edges = later.roadmap_edges;
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn add_assign_adds_work_and_keeps_the_later_roadmap_size() {
        let first = PlanStats {
            samples: 1,
            projections: 2,
            newton_steps: 3,
            validity_checks: 4,
            geodesic_calls: 5,
            nn_queries: 6,
            roadmap_nodes: 7,
            roadmap_edges: 8,
        };
        let later = PlanStats {
            samples: 10,
            projections: 20,
            newton_steps: 30,
            validity_checks: 40,
            geodesic_calls: 50,
            nn_queries: 60,
            roadmap_nodes: 9,
            roadmap_edges: 11,
        };
        let mut total = first;
        total += later;
        assert_eq!(
            total,
            PlanStats {
                samples: 11,
                projections: 22,
                newton_steps: 33,
                validity_checks: 44,
                geodesic_calls: 55,
                nn_queries: 66,
                roadmap_nodes: 9,
                roadmap_edges: 11,
            }
        );
        let mut zero = PlanStats::default();
        zero += first;
        assert_eq!(zero, first);
    }
}
