//! The Uniform strategy: no lead, one uniformly random out-neighbour family,
//! co-parameter unconstrained (an emulation of the paper's baseline).

use rand::{Rng, RngCore};
use transition_graph::{TransitionGraph, TransitionWeights};

use crate::{Attempt, Lead, LeadError, LeadQuery, LeadStep, LeadStrategy, StrategyKind};

/// Chooses the next family uniformly among the source's out-neighbours; learns nothing.
#[derive(Debug, Clone)]
pub struct Uniform {
    shape: u64,
}

impl Uniform {
    /// The Uniform strategy for `graph`.
    #[must_use]
    pub fn new(graph: &TransitionGraph) -> Self {
        Self {
            shape: graph.shape_id(),
        }
    }

    fn check(&self, graph: &TransitionGraph) -> Result<(), LeadError> {
        if graph.shape_id() == self.shape {
            Ok(())
        } else {
            Err(LeadError::GraphMismatch {
                expected: self.shape,
                got: graph.shape_id(),
            })
        }
    }
}

impl LeadStrategy for Uniform {
    fn kind(&self) -> StrategyKind {
        StrategyKind::Uniform
    }

    /// One step to a uniformly random out-neighbour of `from`, cell `None`.
    /// The destination is only checked, not used; [`LeadError::NoLead`] when
    /// `from` has no out-neighbour.
    fn lead(
        &self,
        graph: &TransitionGraph,
        query: LeadQuery<'_>,
        rng: &mut dyn RngCore,
    ) -> Result<Lead, LeadError> {
        self.check(graph)?;
        query.cells(graph)?;
        let neighbours = graph.out_neighbours(query.from)?;
        if neighbours.is_empty() {
            return Err(LeadError::NoLead {
                from: query.from,
                to: query.to,
            });
        }
        let family = neighbours[rng.random_range(0..neighbours.len())];
        Ok(Lead {
            steps: vec![LeadStep { family, cell: None }],
            cost: 0.0,
        })
    }

    /// Checks the arguments and learns nothing.
    fn record(&mut self, graph: &TransitionGraph, attempt: Attempt<'_>) -> Result<(), LeadError> {
        self.check(graph)?;
        attempt.edge(graph)?;
        Ok(())
    }

    fn weights(&self) -> Option<&TransitionWeights> {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Target;
    use crate::test_support::lead_of;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use transition_graph::{CellIndex, FamilyId, Outcome};

    fn star(k: usize) -> (TransitionGraph, FamilyId, Vec<FamilyId>) {
        let mut g = TransitionGraph::new();
        let hub = g.add_family("hub", 1).unwrap();
        let spokes: Vec<_> = (0..k)
            .map(|i| {
                let s = g.add_family(format!("spoke{i}"), 0).unwrap();
                g.add_edge(hub, s).unwrap();
                s
            })
            .collect();
        (g, hub, spokes)
    }

    #[test]
    fn choices_are_uniform() {
        // Chi-square goodness of fit, 5 neighbours, 50 000 draws, fixed seed.
        let (g, hub, spokes) = star(5);
        let s = Uniform::new(&g);
        let mut rng = ChaCha8Rng::seed_from_u64(2020);
        let draws = 50_000;
        let mut counts = [0u32; 5];
        for _ in 0..draws {
            let query = LeadQuery::new(hub, &[0.3], spokes[0], Target::AnyCell);
            let lead = lead_of(&s, &g, query, &mut rng);
            assert_eq!(lead.len(), 1);
            assert_eq!(lead.steps[0].cell, None);
            counts[lead.steps[0].family.index() - 1] += 1;
        }
        let expected = f64::from(draws) / 5.0;
        let chi2: f64 = counts
            .iter()
            .map(|&c| (f64::from(c) - expected).powi(2) / expected)
            .sum();
        // 99.9% quantile of chi-square with 4 degrees of freedom.
        assert!(chi2 < 18.467, "chi2 = {chi2}, counts = {counts:?}");
        assert!(counts.iter().all(|&c| c > 0));
    }

    #[test]
    fn no_neighbour_is_no_lead_and_bad_input_is_an_error() {
        let (g, hub, spokes) = star(2);
        let mut s = Uniform::new(&g);
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let err = s
            .lead(
                &g,
                LeadQuery::new(spokes[0], &[], hub, Target::AnyCell),
                &mut rng,
            )
            .unwrap_err();
        assert!(err.is_no_lead());
        assert!(
            s.lead(
                &g,
                LeadQuery::new(hub, &[f64::NAN], spokes[0], Target::AnyCell),
                &mut rng
            )
            .is_err()
        );
        assert!(
            s.lead(
                &g,
                LeadQuery::new(hub, &[0.5], FamilyId(9), Target::AnyCell),
                &mut rng
            )
            .is_err()
        );
        assert!(
            s.lead(
                &g,
                LeadQuery::new(hub, &[0.5], hub, Target::Cell(CellIndex(10))),
                &mut rng
            )
            .is_err()
        );
        s.record(
            &g,
            Attempt::new(hub, &[0.5], spokes[1], None, Outcome::Success),
        )
        .unwrap();
        assert!(
            s.record(
                &g,
                Attempt::new(spokes[1], &[], hub, None, Outcome::Success)
            )
            .is_err()
        );
        assert!(s.weights().is_none());
        let other = TransitionGraph::new();
        assert!(matches!(
            s.lead(
                &other,
                LeadQuery::new(hub, &[0.5], hub, Target::AnyCell),
                &mut rng
            ),
            Err(LeadError::GraphMismatch { .. })
        ));
    }
}
