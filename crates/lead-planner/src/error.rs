//! The error type of lead queries and outcome records, with the typed "no lead" result.

use thiserror::Error;
use transition_graph::{CellLayout, FamilyId, GraphError, WeightError};

/// Why a strategy gave no lead, or refused a record.
#[derive(Debug, Error)]
pub enum LeadError {
    /// The destination cannot be reached from the source (for Uniform: the
    /// source family has no out-neighbour). A normal planning outcome, not a bug.
    #[error("no lead from {from} to {to}: the destination is unreachable")]
    NoLead {
        /// Source family.
        from: FamilyId,
        /// Destination family.
        to: FamilyId,
    },
    /// A bad family id, edge, co-parameter or cell.
    #[error(transparent)]
    Graph(#[from] GraphError),
    /// Weights that could not be built or do not fit.
    #[error(transparent)]
    Weights(#[from] WeightError),
    /// The strategy was built for a graph of another shape.
    #[error("this strategy was built for another graph (shape {expected:#x}, given {got:#x})")]
    GraphMismatch {
        /// Shape id the strategy was built for.
        expected: u64,
        /// Shape id of the graph given.
        got: u64,
    },
    /// Weights handed to a strategy have the wrong cell layout.
    #[error("weights have layout {got:?}, this strategy needs {expected:?}")]
    WrongLayout {
        /// The layout the strategy needs.
        expected: CellLayout,
        /// The layout of the weights given.
        got: CellLayout,
    },
    /// The lead search was stopped by the deadline given with
    /// [`LeadStrategy::set_deadline`](crate::LeadStrategy::set_deadline).
    #[error("the lead search ran past its deadline")]
    TimedOut,
    /// Weights were handed to a strategy that learns none (Uniform).
    #[error("the {0} strategy learns no weights, so it cannot start from given ones")]
    NoWeightsToLoad(crate::StrategyKind),
}

impl LeadError {
    /// Whether this is the typed "no lead" result (unreachable destination).
    #[must_use]
    pub fn is_no_lead(&self) -> bool {
        matches!(self, Self::NoLead { .. })
    }
}
