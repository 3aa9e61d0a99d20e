//! The machinery shared by Dijkstra and Augmented: owned weights, the lead
//! graph built once for them, the lead query and the record.

use transition_graph::{
    CellIndex, CellLayout, FamilyId, Outcome, TransitionGraph, TransitionWeights, WeightConfig,
};

use rand::RngCore;
use std::time::Instant;

use crate::lead_graph::LeadGraph;
use crate::search::cheapest_path;
use crate::{Lead, LeadError, LeadStep};

/// Which vertices of the destination family end a search.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Goal {
    /// One cell (of the weights' grid).
    Cell(CellIndex),
    /// Any cell.
    Any,
}

/// Weights plus the lead graph over their layout.
#[derive(Debug, Clone)]
pub(crate) struct WeightedLeads {
    weights: TransitionWeights,
    lead_graph: LeadGraph,
    deadline: Option<Instant>,
}

impl WeightedLeads {
    pub(crate) fn new(
        graph: &TransitionGraph,
        config: WeightConfig,
        layout: CellLayout,
    ) -> Result<Self, LeadError> {
        Self::from_weights(
            graph,
            TransitionWeights::with_layout(graph, config, layout)?,
            layout,
        )
    }

    pub(crate) fn from_weights(
        graph: &TransitionGraph,
        weights: TransitionWeights,
        layout: CellLayout,
    ) -> Result<Self, LeadError> {
        if weights.layout() != layout {
            return Err(LeadError::WrongLayout {
                expected: layout,
                got: weights.layout(),
            });
        }
        if !weights.fits(graph) {
            return Err(LeadError::GraphMismatch {
                expected: weights.shape_id(),
                got: graph.shape_id(),
            });
        }
        let lead_graph = LeadGraph::new(&weights);
        Ok(Self {
            weights,
            lead_graph,
            deadline: None,
        })
    }

    /// Lead searches end with [`LeadError::TimedOut`] once `deadline` has passed.
    pub(crate) fn set_deadline(&mut self, deadline: Option<Instant>) {
        self.deadline = deadline;
    }

    pub(crate) fn weights(&self) -> &TransitionWeights {
        &self.weights
    }

    pub(crate) fn check(&self, graph: &TransitionGraph) -> Result<(), LeadError> {
        if self.weights.fits(graph) {
            Ok(())
        } else {
            Err(LeadError::GraphMismatch {
                expected: self.weights.shape_id(),
                got: graph.shape_id(),
            })
        }
    }

    /// The cheapest lead from (`from`, `from_cell`) to `to` (cells of the weights' grids).
    /// `with_cells` chooses whether the steps carry their cell. Ties between
    /// equally cheap leads are broken by a random vertex rank drawn from `rng`.
    pub(crate) fn lead(
        &self,
        from: FamilyId,
        from_cell: CellIndex,
        to: FamilyId,
        goal: Goal,
        with_cells: bool,
        rng: &mut dyn RngCore,
    ) -> Result<Lead, LeadError> {
        let lg = &self.lead_graph;
        let source = lg.vertex(from, from_cell);
        let targets = lg.family_vertices(to);
        let is_target = |v: u32| match goal {
            Goal::Cell(c) => v == targets.start + c.0,
            Goal::Any => targets.contains(&v),
        };
        // No early exit when the source is itself a destination vertex: modes of one
        // family never connect directly, so the lead is then the cheapest cycle that
        // leaves the family and comes back (`cheapest_path` never returns the source).
        let rank: Vec<u32> = (0..lg.vertex_count()).map(|_| rng.next_u32()).collect();
        let past_deadline = || self.deadline.is_some_and(|d| Instant::now() >= d);
        let path = cheapest_path(
            lg,
            self.weights.values(),
            source,
            is_target,
            &rank,
            past_deadline,
        )
        .map_err(|_| LeadError::TimedOut)?
        .ok_or(LeadError::NoLead { from, to })?;
        let steps = path
            .vertices
            .iter()
            .map(|&v| {
                let (family, cell) = lg.label(v);
                LeadStep {
                    family,
                    cell: with_cells.then_some(cell),
                }
            })
            .collect();
        Ok(Lead {
            steps,
            cost: path.cost,
        })
    }

    pub(crate) fn record(
        &mut self,
        graph: &TransitionGraph,
        from: FamilyId,
        from_theta: &[f64],
        to: FamilyId,
        to_cell: Option<CellIndex>,
        outcome: Outcome,
    ) -> Result<(), LeadError> {
        self.check(graph)?;
        let edge = graph.require_edge(from, to)?;
        self.weights.record(edge, from_theta, to_cell, outcome)?;
        Ok(())
    }
}
