//! The Augmented strategy: Dijkstra over (family, co-parameter cell)
//! vertices with the learnt per-cell weights (DESIGN.md §3.5).

use crate::weighted::Weighted;

/// Cheapest (family, cell) sequence over per-cell weight tables; every step has its cell.
/// `new(graph, config)` and `with_weights(graph, weights)` (layout
/// [`CellLayout::PerCell`](transition_graph::CellLayout::PerCell)) come from [`Weighted`].
pub type Augmented = Weighted<true>;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::LeadStrategy;
    use crate::test_support::lead_of;
    use crate::{Attempt, LeadQuery, Target};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use transition_graph::{CellIndex, Outcome, TransitionGraph, WeightConfig};

    #[test]
    fn leads_carry_cells_and_reach_the_target_cell() {
        let (g, f) =
            TransitionGraph::from_lists(&[("A", 1, 4), ("B", 1, 4)], &[(0, 1), (1, 0)]).unwrap();
        let (a, b) = (f[0], f[1]);
        let s = Augmented::new(&g, WeightConfig::default()).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let query = LeadQuery::new(a, &[0.1], b, Target::Theta(&[0.8]));
        let lead = lead_of(&s, &g, query, &mut rng);
        assert_eq!(lead.steps.len(), 1);
        assert_eq!(lead.steps[0].family, b);
        assert_eq!(lead.steps[0].cell, Some(CellIndex(3)));
        // Same family, other cell: out and back (no self edge).
        let query = LeadQuery::new(a, &[0.1], a, Target::Cell(CellIndex(2)));
        let back = lead_of(&s, &g, query, &mut rng);
        assert_eq!(back.steps.len(), 2);
        assert_eq!(back.steps[1].cell, Some(CellIndex(2)));
        assert_eq!(back.steps[0].family, b);
        assert!(back.steps[0].cell.is_some());
        // Same vertex: out to B and back to that very cell (never an empty lead).
        let query = LeadQuery::new(a, &[0.1], a, Target::Cell(CellIndex(0)));
        let cycle = lead_of(&s, &g, query, &mut rng);
        assert_eq!(cycle.families().collect::<Vec<_>>(), vec![b, a]);
        assert_eq!(cycle.steps[1].cell, Some(CellIndex(0)));
        let query = LeadQuery::new(a, &[0.1], a, Target::AnyCell);
        let any = lead_of(&s, &g, query, &mut rng);
        assert_eq!(any.families().collect::<Vec<_>>(), vec![b, a]);
    }

    #[test]
    fn any_cell_target_takes_the_cheapest_cell() {
        let (g, f) = TransitionGraph::from_lists(&[("A", 0, 1), ("B", 1, 3)], &[(0, 1)]).unwrap();
        let (a, b) = (f[0], f[1]);
        let cfg = WeightConfig {
            spread: 0.0,
            ..Default::default()
        };
        let mut s = Augmented::new(&g, cfg).unwrap();
        s.record(
            &g,
            Attempt::new(a, &[], b, Some(CellIndex(0)), Outcome::Success),
        )
        .unwrap();
        // Cells 1 and 2 are equally cheap; the penalised cell 0 is never chosen.
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        for _ in 0..50 {
            let lead = lead_of(&s, &g, LeadQuery::new(a, &[], b, Target::AnyCell), &mut rng);
            assert!(matches!(lead.steps[0].cell, Some(CellIndex(1 | 2))));
            assert_eq!(lead.cost, 1.0);
        }
    }
}
