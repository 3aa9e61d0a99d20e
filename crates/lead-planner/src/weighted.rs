//! The machinery shared by Dijkstra and Augmented: [`Weighted`], the one strategy type both
//! are (they differ only in whether the weights distinguish cells), with its owned weights, the lead graph
//! built once for them, the lead query and the record.

use transition_graph::{
    CellIndex, CellLayout, FamilyId, TransitionGraph, TransitionWeights, WeightConfig,
};

use rand::RngCore;
use std::time::Instant;

use crate::lead_graph::LeadGraph;
use crate::search::cheapest_path;
use crate::{Attempt, Lead, LeadError, LeadQuery, LeadStep, LeadStrategy, StrategyKind};

/// A strategy with learnt weights: the cheapest sequence over a lead graph whose vertices
/// are families (`PER_CELL = false`, [`crate::Dijkstra`]: one cell per family, the
/// co-parameters and target cells checked but not used, lead steps without cells) or
/// (family, co-parameter cell) pairs (`PER_CELL = true`, [`crate::Augmented`]: every step
/// has its cell; an outcome aimed at no cell penalises every destination cell by its
/// source-cell distance only).
#[derive(Debug, Clone)]
pub struct Weighted<const PER_CELL: bool> {
    inner: WeightedLeads,
}

impl<const PER_CELL: bool> Weighted<PER_CELL> {
    /// The strategy this is.
    const KIND: StrategyKind = if PER_CELL {
        StrategyKind::Augmented
    } else {
        StrategyKind::Dijkstra
    };
    /// The layout of its weight tables.
    const LAYOUT: CellLayout = if PER_CELL {
        CellLayout::PerCell
    } else {
        CellLayout::OneCellPerFamily
    };

    /// Leads for `graph`, weights at the base weight of `config`.
    ///
    /// # Errors
    /// [`LeadError::Weights`] for an invalid config or oversized tables.
    pub fn new(graph: &TransitionGraph, config: WeightConfig) -> Result<Self, LeadError> {
        Ok(Self {
            inner: WeightedLeads::new(graph, config, Self::LAYOUT)?,
        })
    }

    /// Leads with given (e.g. loaded) weights, which must have the level's layout.
    ///
    /// # Errors
    /// [`LeadError::WrongLayout`], [`LeadError::GraphMismatch`].
    pub fn with_weights(
        graph: &TransitionGraph,
        weights: TransitionWeights,
    ) -> Result<Self, LeadError> {
        Ok(Self {
            inner: WeightedLeads::from_weights(graph, weights, Self::LAYOUT)?,
        })
    }

    /// The source vertex's cell in the weights' grid of a cell of the graph's grid; per
    /// family, every source is the family's one cell.
    fn level_source(cell: CellIndex) -> CellIndex {
        if PER_CELL { cell } else { CellIndex(0) }
    }

    /// The destination cell in the weights' grid (`None`: any cell of `to`) of a cell of the
    /// graph's grid; per family, every destination is the family's one cell.
    fn level_goal(cell: Option<CellIndex>) -> Option<CellIndex> {
        if PER_CELL { cell } else { Some(CellIndex(0)) }
    }
}

impl<const PER_CELL: bool> LeadStrategy for Weighted<PER_CELL> {
    fn kind(&self) -> StrategyKind {
        Self::KIND
    }

    /// The cheapest path from the source vertex to the goal vertex (see [`Weighted`]). When the source vertex is a
    /// destination vertex, the cheapest cycle out of the family and back to it (leaves of
    /// one family never connect directly).
    fn lead(
        &self,
        graph: &TransitionGraph,
        query: LeadQuery<'_>,
        rng: &mut dyn RngCore,
    ) -> Result<Lead, LeadError> {
        self.inner.check(graph)?;
        let (from_cell, to_cell) = query.cells(graph)?;
        let goal = match Self::level_goal(to_cell) {
            Some(cell) => Goal::Cell(cell),
            None => Goal::Any,
        };
        let from_cell = Self::level_source(from_cell);
        self.inner
            .lead(query.from, from_cell, query.to, goal, PER_CELL, rng)
    }

    /// Adds the outcome's penalty at (cell of `from_theta`, the level's recorded cell) with
    /// drop-off (see `TransitionWeights::record`).
    fn record(&mut self, graph: &TransitionGraph, attempt: Attempt<'_>) -> Result<(), LeadError> {
        self.inner.check(graph)?;
        let edge = attempt.edge(graph)?;
        let cell = Self::level_goal(attempt.to_cell);
        self.inner
            .weights
            .record(edge, attempt.from_theta, cell, attempt.outcome)?;
        Ok(())
    }

    fn weights(&self) -> Option<&TransitionWeights> {
        Some(self.inner.weights())
    }

    fn set_deadline(&mut self, deadline: Option<Instant>) {
        self.inner.set_deadline(deadline);
    }
}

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
}
