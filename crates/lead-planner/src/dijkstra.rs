//! The Dijkstra strategy: the shortest family sequence, co-parameters not
//! chosen. It is the Augmented machinery with one cell per family, so its
//! weights learn per family edge.

use crate::weighted::Weighted;

/// Cheapest family sequence over 1 x 1 weight tables; lead steps have cell `None`.
/// `new(graph, config)` and `with_weights(graph, weights)` (layout
/// [`CellLayout::OneCellPerFamily`](transition_graph::CellLayout::OneCellPerFamily)) come from [`Weighted`].
pub type Dijkstra = Weighted<false>;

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
        let query = LeadQuery::new(a, &[0.2], d, Target::Theta(&[0.9]));
        let lead = lead_of(&s, &g, query, &mut rng);
        assert_eq!(lead.families().collect::<Vec<_>>(), vec![b, d]);
        assert!(lead.steps.iter().all(|st| st.cell.is_none()));
        assert_eq!(lead.cost, 2.0);
        // Whatever cell the planner sampled, the single weight of A -> B learns.
        s.record(
            &g,
            Attempt::new(a, &[0.7], b, Some(CellIndex(3)), Outcome::PlanningFailed),
        )
        .unwrap();
        s.record(&g, Attempt::new(a, &[0.1], b, None, Outcome::Success))
            .unwrap();
        assert_eq!(s.weights().unwrap().values()[0], 9.0);
        let query = LeadQuery::new(a, &[0.2], d, Target::AnyCell);
        let lead = lead_of(&s, &g, query, &mut rng);
        assert_eq!(lead.families().collect::<Vec<_>>(), vec![c, d]);
        // Same family and D has no way out: no lead (never an empty one).
        let same = s.lead(
            &g,
            LeadQuery::new(d, &[0.0], d, Target::Theta(&[1.0])),
            &mut rng,
        );
        assert!(same.unwrap_err().is_no_lead());
        assert!(
            s.record(
                &g,
                Attempt::new(a, &[0.1], b, Some(CellIndex(10)), Outcome::Success)
            )
            .is_err()
        );
    }
}
