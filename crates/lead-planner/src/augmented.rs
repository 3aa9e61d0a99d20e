//! The Augmented strategy: Dijkstra over (family, co-parameter cell)
//! vertices with the learnt per-cell weights (DESIGN.md §3.5).

use transition_graph::{CellIndex, CellLayout, FamilyId, TransitionGraph};

use crate::lead::resolve_target;
use crate::weighted::{LeadLevel, Sealed, Weighted};
use crate::{LeadError, StrategyKind, Target};

/// Cheapest (family, cell) sequence over per-cell weight tables; every step has its cell.
/// `new(graph, config)` and `with_weights(graph, weights)` (layout
/// [`CellLayout::PerCell`]) come from [`Weighted`].
pub type Augmented = Weighted<PerCell>;

/// The level of [`Augmented`]: vertices are (family, co-parameter cell). A lead goes from
/// (`from`, cell of `from_theta`) to the target cell of `to` (with [`Target::AnyCell`], to
/// the cheapest cell of `to`). An outcome is recorded at (cell of `from_theta`, `to_cell`)
/// with drop-off; with `to_cell == None` every destination cell is penalised by its
/// source-cell distance only.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PerCell;

impl Sealed for PerCell {}

impl LeadLevel for PerCell {
    const KIND: StrategyKind = StrategyKind::Augmented;
    const LAYOUT: CellLayout = CellLayout::PerCell;
    const WITH_CELLS: bool = true;

    fn source_cell(
        graph: &TransitionGraph,
        from: FamilyId,
        from_theta: &[f64],
    ) -> Result<CellIndex, LeadError> {
        Ok(graph.cell_of(from, from_theta)?)
    }

    fn goal_cell(
        graph: &TransitionGraph,
        to: FamilyId,
        target: Target<'_>,
    ) -> Result<Option<CellIndex>, LeadError> {
        Ok(resolve_target(graph, to, target)?)
    }

    fn recorded_cell(
        _graph: &TransitionGraph,
        _to: FamilyId,
        to_cell: Option<CellIndex>,
    ) -> Result<Option<CellIndex>, LeadError> {
        Ok(to_cell)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::LeadStrategy;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use transition_graph::{Outcome, WeightConfig};

    #[test]
    fn leads_carry_cells_and_reach_the_target_cell() {
        let mut g = TransitionGraph::new();
        let a = g.add_family_with_cells("A", 1, 4).unwrap();
        let b = g.add_family_with_cells("B", 1, 4).unwrap();
        g.add_edge(a, b).unwrap();
        g.add_edge(b, a).unwrap();
        let s = Augmented::new(&g, WeightConfig::default()).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let lead = s
            .lead(&g, a, &[0.1], b, Target::Theta(&[0.8]), &mut rng)
            .unwrap();
        assert_eq!(lead.steps.len(), 1);
        assert_eq!(lead.steps[0].family, b);
        assert_eq!(lead.steps[0].cell, Some(CellIndex(3)));
        // Same family, other cell: out and back (no self edge).
        let back = s
            .lead(&g, a, &[0.1], a, Target::Cell(CellIndex(2)), &mut rng)
            .unwrap();
        assert_eq!(back.steps.len(), 2);
        assert_eq!(back.steps[1].cell, Some(CellIndex(2)));
        assert_eq!(back.steps[0].family, b);
        assert!(back.steps[0].cell.is_some());
        // Same vertex: out to B and back to that very cell (never an empty lead).
        let cycle = s
            .lead(&g, a, &[0.1], a, Target::Cell(CellIndex(0)), &mut rng)
            .unwrap();
        assert_eq!(cycle.families().collect::<Vec<_>>(), vec![b, a]);
        assert_eq!(cycle.steps[1].cell, Some(CellIndex(0)));
        let any = s.lead(&g, a, &[0.1], a, Target::AnyCell, &mut rng).unwrap();
        assert_eq!(any.families().collect::<Vec<_>>(), vec![b, a]);
    }

    #[test]
    fn any_cell_target_takes_the_cheapest_cell() {
        let mut g = TransitionGraph::new();
        let a = g.add_family("A", 0).unwrap();
        let b = g.add_family_with_cells("B", 1, 3).unwrap();
        g.add_edge(a, b).unwrap();
        let cfg = WeightConfig {
            spread: 0.0,
            ..Default::default()
        };
        let mut s = Augmented::new(&g, cfg).unwrap();
        s.record(&g, a, &[], b, Some(CellIndex(0)), Outcome::Success)
            .unwrap();
        // Cells 1 and 2 are equally cheap; the penalised cell 0 is never chosen.
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        for _ in 0..50 {
            let lead = s.lead(&g, a, &[], b, Target::AnyCell, &mut rng).unwrap();
            assert!(matches!(lead.steps[0].cell, Some(CellIndex(1 | 2))));
            assert_eq!(lead.cost, 1.0);
        }
    }
}
