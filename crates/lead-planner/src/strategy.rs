//! The `LeadStrategy` trait the multi-modal planner drives, the strategy
//! kinds, and a constructor by kind.

use std::fmt;
use std::str::FromStr;
use std::time::Instant;

use rand::RngCore;
use serde::{Deserialize, Serialize};
use transition_graph::{TransitionGraph, TransitionWeights, WeightConfig};

use crate::{Attempt, Augmented, Dijkstra, Lead, LeadError, LeadQuery, Uniform};

/// How the next transitions are chosen. A strategy owns its learnt weights
/// (Uniform has none) and is told every outcome through [`record`](Self::record).
///
/// The planner's loop: ask [`lead`](Self::lead) from a tree node's mode to the
/// destination, realise the steps in order, and after each attempt call
/// [`record`](Self::record) with what happened.
pub trait LeadStrategy: fmt::Debug + Send {
    /// Which strategy this is.
    fn kind(&self) -> StrategyKind;

    /// A lead from the query's mode (`from`, `from_theta`) to its destination family
    /// `to` with co-parameter `target`. Uniform ignores the destination and
    /// returns one random out-neighbour step. When the source vertex is the
    /// destination vertex, Dijkstra and Augmented return the cheapest cycle out of the
    /// family and back (never an empty lead).
    ///
    /// # Errors
    /// [`LeadError::NoLead`] when the destination is unreachable;
    /// [`LeadError::Graph`] for a bad family, theta or cell;
    /// [`LeadError::GraphMismatch`] when `graph` is not the one the strategy was built for.
    fn lead(
        &self,
        graph: &TransitionGraph,
        query: LeadQuery<'_>,
        rng: &mut dyn RngCore,
    ) -> Result<Lead, LeadError>;

    /// Records the outcome of an [`Attempt`] from (`from`, `from_theta`) into
    /// family `to`, aimed at `to_cell` (a cell of `to` in the graph's grid) or
    /// at any co-parameter (`None`). For steps whose cell was "any", pass the
    /// cell of the theta actually sampled, or `None`.
    ///
    /// # Errors
    /// [`LeadError::Graph`] for a bad family, missing edge, theta or cell;
    /// [`LeadError::GraphMismatch`].
    fn record(&mut self, graph: &TransitionGraph, attempt: Attempt<'_>) -> Result<(), LeadError>;

    /// The learnt weights, for saving and plotting (`None` for Uniform).
    fn weights(&self) -> Option<&TransitionWeights>;

    /// Makes every later [`lead`](Self::lead) search end with [`LeadError::TimedOut`]
    /// once `deadline` has passed (`None`: no deadline). A search the deadline does not
    /// stop returns exactly what it would without one. Strategies without a long search
    /// (Uniform) ignore it.
    fn set_deadline(&mut self, deadline: Option<Instant>) {
        let _ = deadline;
    }
}

/// The three strategies of the paper's experiments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StrategyKind {
    /// Random neighbour family, co-parameter unconstrained.
    Uniform,
    /// Shortest family sequence, weights per family edge, co-parameters not chosen.
    Dijkstra,
    /// Shortest (family, cell) sequence with the learnt per-cell weights.
    Augmented,
}

impl StrategyKind {
    /// All kinds, in the order of the paper's figures.
    pub const ALL: [StrategyKind; 3] = [Self::Uniform, Self::Dijkstra, Self::Augmented];

    /// The lower-case name (`uniform`, `dijkstra`, `augmented`).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Uniform => "uniform",
            Self::Dijkstra => "dijkstra",
            Self::Augmented => "augmented",
        }
    }
}

impl fmt::Display for StrategyKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A strategy name that is not `uniform`, `dijkstra` or `augmented`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown lead strategy {0:?}: expected uniform, dijkstra or augmented")]
pub struct UnknownStrategy(pub String);

impl FromStr for StrategyKind {
    type Err = UnknownStrategy;
    fn from_str(s: &str) -> Result<Self, UnknownStrategy> {
        Self::ALL
            .into_iter()
            .find(|k| k.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| UnknownStrategy(s.to_owned()))
    }
}

/// A fresh strategy of the given kind for `graph` (weights at the base weight of `config`).
///
/// # Errors
/// [`LeadError::Weights`] for an invalid config or oversized tables.
pub fn build_strategy(
    kind: StrategyKind,
    graph: &TransitionGraph,
    config: WeightConfig,
) -> Result<Box<dyn LeadStrategy>, LeadError> {
    Ok(match kind {
        StrategyKind::Uniform => Box::new(Uniform::new(graph)),
        StrategyKind::Dijkstra => Box::new(Dijkstra::new(graph, config)?),
        StrategyKind::Augmented => Box::new(Augmented::new(graph, config)?),
    })
}

/// A strategy of the given kind that starts from `weights` (learnt before, e.g. loaded from
/// a saved file) instead of the base weight: a prior.
///
/// # Errors
/// [`LeadError::NoWeightsToLoad`] for Uniform; [`LeadError::WrongLayout`] when the weights
/// are per cell and the kind is per family or the other way round;
/// [`LeadError::GraphMismatch`] when they were learnt on another graph.
pub fn strategy_with_weights(
    kind: StrategyKind,
    graph: &TransitionGraph,
    weights: TransitionWeights,
) -> Result<Box<dyn LeadStrategy>, LeadError> {
    Ok(match kind {
        StrategyKind::Uniform => return Err(LeadError::NoWeightsToLoad(kind)),
        StrategyKind::Dijkstra => Box::new(Dijkstra::with_weights(graph, weights)?),
        StrategyKind::Augmented => Box::new(Augmented::with_weights(graph, weights)?),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use transition_graph::{FamilyId, Outcome};

    #[test]
    fn names_parse_back() {
        for kind in StrategyKind::ALL {
            assert_eq!(kind.name().parse::<StrategyKind>().unwrap(), kind);
            assert_eq!(kind.to_string(), kind.name());
        }
        assert_eq!(
            "Augmented".parse::<StrategyKind>().unwrap(),
            StrategyKind::Augmented
        );
        assert!("astar".parse::<StrategyKind>().is_err());
    }

    /// A (d = 1) -> B (d = 0).
    fn one_edge() -> (TransitionGraph, FamilyId, FamilyId) {
        let mut g = TransitionGraph::new();
        let a = g.add_family("A", 1).unwrap();
        let b = g.add_family("B", 0).unwrap();
        g.add_edge(a, b).unwrap();
        (g, a, b)
    }

    #[test]
    fn build_by_kind() {
        let (g, _, _) = one_edge();
        for kind in StrategyKind::ALL {
            let s = build_strategy(kind, &g, WeightConfig::default()).unwrap();
            assert_eq!(s.kind(), kind);
            assert_eq!(s.weights().is_some(), kind != StrategyKind::Uniform);
        }
        let bad = WeightConfig {
            cutoff: 2.0,
            ..Default::default()
        };
        assert!(build_strategy(StrategyKind::Augmented, &g, bad).is_err());
    }

    #[test]
    fn priors_keep_their_weights_and_refuse_the_wrong_kind() {
        let (g, a, b) = one_edge();
        let mut learnt =
            build_strategy(StrategyKind::Augmented, &g, WeightConfig::default()).unwrap();
        learnt
            .record(&g, Attempt::new(a, &[0.5], b, None, Outcome::NoTransition))
            .unwrap();
        let weights = learnt.weights().unwrap().clone();
        let prior = strategy_with_weights(StrategyKind::Augmented, &g, weights.clone()).unwrap();
        assert_eq!(prior.weights(), Some(&weights));
        assert!(matches!(
            strategy_with_weights(StrategyKind::Uniform, &g, weights.clone()),
            Err(LeadError::NoWeightsToLoad(StrategyKind::Uniform))
        ));
        assert!(matches!(
            strategy_with_weights(StrategyKind::Dijkstra, &g, weights),
            Err(LeadError::WrongLayout { .. })
        ));
    }
}
