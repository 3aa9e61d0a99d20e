//! The Dijkstra strategy: the shortest family sequence, co-parameters not
//! chosen. It is the Augmented machinery with one cell per family, so its
//! weights learn per family edge.

use rand::RngCore;
use transition_graph::{
    CellIndex, CellLayout, FamilyId, Outcome, TransitionGraph, TransitionWeights, WeightConfig,
};

use crate::lead::resolve_target;
use crate::weighted::{Goal, WeightedLeads};
use crate::{Lead, LeadError, LeadStrategy, StrategyKind, Target};

/// Cheapest family sequence over 1 x 1 weight tables; lead steps have cell `None`.
#[derive(Debug, Clone)]
pub struct Dijkstra {
    inner: WeightedLeads,
}

impl Dijkstra {
    /// Dijkstra leads for `graph`, weights at the base weight of `config`.
    ///
    /// # Errors
    /// [`LeadError::Weights`] for an invalid config.
    pub fn new(graph: &TransitionGraph, config: WeightConfig) -> Result<Self, LeadError> {
        Ok(Self {
            inner: WeightedLeads::new(graph, config, CellLayout::OneCellPerFamily)?,
        })
    }

    /// Dijkstra leads with given (e.g. loaded) weights of layout
    /// [`CellLayout::OneCellPerFamily`].
    ///
    /// # Errors
    /// [`LeadError::WrongLayout`], [`LeadError::GraphMismatch`].
    pub fn with_weights(
        graph: &TransitionGraph,
        weights: TransitionWeights,
    ) -> Result<Self, LeadError> {
        Ok(Self {
            inner: WeightedLeads::from_weights(graph, weights, CellLayout::OneCellPerFamily)?,
        })
    }
}

impl LeadStrategy for Dijkstra {
    fn kind(&self) -> StrategyKind {
        StrategyKind::Dijkstra
    }

    /// The cheapest family sequence from `from` to `to`; the target cell is
    /// checked but not used, and every step has cell `None`. When `from == to`, the
    /// cheapest cycle out of the family and back.
    fn lead(
        &self,
        graph: &TransitionGraph,
        from: FamilyId,
        from_theta: &[f64],
        to: FamilyId,
        target: Target<'_>,
        rng: &mut dyn RngCore,
    ) -> Result<Lead, LeadError> {
        self.inner.check(graph)?;
        graph.cell_of(from, from_theta)?;
        resolve_target(graph, to, target)?;
        self.inner
            .lead(from, CellIndex(0), to, Goal::Cell(CellIndex(0)), false, rng)
    }

    /// Adds the outcome's penalty to the family edge's single weight; `to_cell`
    /// is checked against the graph's grid and otherwise ignored.
    fn record(
        &mut self,
        graph: &TransitionGraph,
        from: FamilyId,
        from_theta: &[f64],
        to: FamilyId,
        to_cell: Option<CellIndex>,
        outcome: Outcome,
    ) -> Result<(), LeadError> {
        if let Some(cell) = to_cell {
            resolve_target(graph, to, Target::Cell(cell))?;
        }
        self.inner
            .record(graph, from, from_theta, to, Some(CellIndex(0)), outcome)
    }

    fn weights(&self) -> Option<&TransitionWeights> {
        Some(self.inner.weights())
    }

    fn set_deadline(&mut self, deadline: Option<std::time::Instant>) {
        self.inner.set_deadline(deadline);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn learns_per_family_edge_and_reroutes() {
        // A -> B -> D and A -> C -> D; every family has co-parameters but one cell.
        let mut g = TransitionGraph::new();
        let f: Vec<_> = ["A", "B", "C", "D"]
            .iter()
            .map(|n| g.add_family(*n, 1).unwrap())
            .collect();
        let (a, b, c, d) = (f[0], f[1], f[2], f[3]);
        for (x, y) in [(a, b), (b, d), (a, c), (c, d)] {
            g.add_edge(x, y).unwrap();
        }
        let mut s = Dijkstra::new(&g, WeightConfig::default()).unwrap();
        assert_eq!(s.weights().unwrap().values().len(), 4);
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let lead = s
            .lead(&g, a, &[0.2], d, Target::Theta(&[0.9]), &mut rng)
            .unwrap();
        assert_eq!(lead.families().collect::<Vec<_>>(), vec![b, d]);
        assert!(lead.steps.iter().all(|st| st.cell.is_none()));
        assert_eq!(lead.cost, 2.0);
        // Whatever cell the planner sampled, the single weight of A -> B learns.
        s.record(
            &g,
            a,
            &[0.7],
            b,
            Some(CellIndex(3)),
            Outcome::PlanningFailed,
        )
        .unwrap();
        s.record(&g, a, &[0.1], b, None, Outcome::Success).unwrap();
        assert_eq!(s.weights().unwrap().values()[0], 9.0);
        let lead = s.lead(&g, a, &[0.2], d, Target::AnyCell, &mut rng).unwrap();
        assert_eq!(lead.families().collect::<Vec<_>>(), vec![c, d]);
        // Same family and D has no way out: no lead (never an empty one).
        let same = s.lead(&g, d, &[0.0], d, Target::Theta(&[1.0]), &mut rng);
        assert!(same.unwrap_err().is_no_lead());
        assert!(
            s.record(&g, a, &[0.1], b, Some(CellIndex(10)), Outcome::Success)
                .is_err()
        );
    }
}
