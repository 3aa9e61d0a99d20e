//! [`Budget`] (what a query may spend) and [`PlanFailure`] (why it returned no path).

use crate::stats::WorkCounters;
use std::time::{Duration, Instant};
use thiserror::Error;

/// What one query may spend. Counts are the primary limits, so that a seed gives the same
/// result bit for bit; `time_limit` is an optional wall-clock cap on top (a query stopped by
/// it is not reproducible).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Budget {
    /// Sampling attempts in this query (default 10 000). A PRM query that finds its start
    /// and goal already connected uses none.
    pub max_samples: u64,
    /// Geodesic walks (extensions and connection attempts) in this query; `None` (the
    /// default) means only `max_samples` limits the query.
    pub max_extensions: Option<u64>,
    /// Optional wall-clock cap (default `None`).
    pub time_limit: Option<Duration>,
}

impl Default for Budget {
    fn default() -> Self {
        Self {
            max_samples: 10_000,
            max_extensions: None,
            time_limit: None,
        }
    }
}

impl Budget {
    /// A budget of `max_samples` sampling attempts and nothing else.
    pub fn samples(max_samples: u64) -> Self {
        Self {
            max_samples,
            ..Self::default()
        }
    }

    /// Whether the count limits are spent by `work`: `max_samples` sampling attempts, or
    /// `max_extensions` geodesic walks when that limit is set.
    pub fn exhausted(&self, work: &WorkCounters) -> bool {
        work.samples >= self.max_samples
            || self
                .max_extensions
                .is_some_and(|m| work.geodesic_calls >= m)
    }

    /// Whether a query that started at `started` and has done `work` may go on: the count
    /// limits first ([`PlanFailure::BudgetExhausted`]), then the wall-clock cap
    /// ([`PlanFailure::TimeLimit`]).
    pub fn check(&self, work: &WorkCounters, started: Instant) -> Result<(), PlanFailure> {
        if self.exhausted(work) {
            return Err(PlanFailure::BudgetExhausted {
                samples: work.samples,
                extensions: work.geodesic_calls,
            });
        }
        if let Some(limit) = self.time_limit.filter(|l| started.elapsed() >= *l) {
            return Err(PlanFailure::TimeLimit { limit });
        }
        Ok(())
    }
}

/// Which end of a query.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Endpoint {
    /// The start configuration.
    Start,
    /// The goal configuration.
    Goal,
}

impl std::fmt::Display for Endpoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Endpoint::Start => "start",
            Endpoint::Goal => "goal",
        })
    }
}

/// What is wrong with a start or goal configuration.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum EndpointFault {
    /// A coordinate is NaN or infinite.
    #[error("not finite")]
    NonFinite,
    /// Outside the space's bounds.
    #[error("out of bounds")]
    OutOfBounds,
    /// ||F(q)|| is above the projector's tolerance.
    #[error("off the manifold (residual {residual:.3e})")]
    OffManifold {
        /// ||F(q)||.
        residual: f64,
    },
    /// The validity checker rejects it.
    #[error("invalid")]
    Invalid,
}

/// Why a query returned no path.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlanFailure {
    /// Constraint, space, planner and configurations disagree on the dimension.
    #[error("dimension mismatch: {what} has {found} coordinates, expected {expected}")]
    DimensionMismatch {
        /// Which object has the wrong dimension.
        what: &'static str,
        /// The dimension expected.
        expected: usize,
        /// The dimension found.
        found: usize,
    },
    /// The start or goal cannot be planned from or to.
    #[error("{which} configuration is {fault}")]
    BadEndpoint {
        /// Start or goal.
        which: Endpoint,
        /// What is wrong with it.
        fault: EndpointFault,
    },
    /// The count budget ran out before start and goal were connected.
    #[error("budget exhausted after {samples} samples and {extensions} geodesic walks")]
    BudgetExhausted {
        /// Sampling attempts made.
        samples: u64,
        /// Geodesic walks made.
        extensions: u64,
    },
    /// The wall-clock cap ran out first.
    #[error("time limit of {limit:?} reached")]
    TimeLimit {
        /// The cap.
        limit: Duration,
    },
    /// The planner's configuration is unusable.
    #[error("bad planner configuration: {0}")]
    Config(String),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exhausted_by_samples_or_extensions_and_counts_before_time() {
        let work = |samples, geodesic_calls| WorkCounters {
            samples,
            geodesic_calls,
            ..WorkCounters::default()
        };
        let b = Budget::samples(5);
        assert!(!b.exhausted(&work(4, 1000)));
        assert!(b.exhausted(&work(5, 0)));
        let e = Budget {
            max_extensions: Some(3),
            ..Budget::samples(5)
        };
        assert!(!e.exhausted(&work(0, 2)));
        assert!(e.exhausted(&work(0, 3)));
        let now = Instant::now();
        assert_eq!(b.check(&work(4, 0), now), Ok(()));
        // Counts are checked before the clock, and report the work done.
        let timed = Budget {
            time_limit: Some(Duration::ZERO),
            ..e
        };
        assert_eq!(
            timed.check(&work(1, 3), now),
            Err(PlanFailure::BudgetExhausted {
                samples: 1,
                extensions: 3
            })
        );
        assert_eq!(
            timed.check(&work(1, 2), now),
            Err(PlanFailure::TimeLimit {
                limit: Duration::ZERO
            })
        );
    }
}
