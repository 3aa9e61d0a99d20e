//! A lead query and what it returns (a list of steps), how a destination is given, and the
//! attempt a strategy is told about afterwards.

use transition_graph::{CellIndex, EdgeId, FamilyId, GraphError, Outcome, TransitionGraph};

/// One lead query: from the mode (`from`, `from_theta`) to the destination family `to`
/// with co-parameter `target`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeadQuery<'a> {
    /// The source mode's family.
    pub from: FamilyId,
    /// The source mode's co-parameter (its cell is the search's source vertex).
    pub from_theta: &'a [f64],
    /// The destination family.
    pub to: FamilyId,
    /// The destination's co-parameter part.
    pub target: Target<'a>,
}

impl<'a> LeadQuery<'a> {
    /// The query from (`from`, `from_theta`) to (`to`, `target`).
    #[must_use]
    pub fn new(from: FamilyId, from_theta: &'a [f64], to: FamilyId, target: Target<'a>) -> Self {
        Self {
            from,
            from_theta,
            to,
            target,
        }
    }

    /// The query's cells in the graph's grid, after checking it: the source mode's cell and
    /// the destination cell (`None`: any cell of `to`).
    pub(crate) fn cells(
        &self,
        graph: &TransitionGraph,
    ) -> Result<(CellIndex, Option<CellIndex>), GraphError> {
        let from_cell = graph.cell_of(self.from, self.from_theta)?;
        Ok((from_cell, resolve_target(graph, self.to, self.target)?))
    }
}

/// What happened when the planner tried one lead step: from the mode (`from`,
/// `from_theta`) into family `to`, aimed at `to_cell` (a cell of `to` in the graph's grid)
/// or at any co-parameter (`None`; for such steps pass the cell of the theta actually
/// sampled, or `None`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attempt<'a> {
    /// The source mode's family.
    pub from: FamilyId,
    /// The source mode's co-parameter.
    pub from_theta: &'a [f64],
    /// The family the step went into.
    pub to: FamilyId,
    /// The cell of `to` aimed at, or `None`.
    pub to_cell: Option<CellIndex>,
    /// How it went.
    pub outcome: Outcome,
}

impl<'a> Attempt<'a> {
    /// The attempt from (`from`, `from_theta`) into (`to`, `to_cell`) that ended in `outcome`.
    #[must_use]
    pub fn new(
        from: FamilyId,
        from_theta: &'a [f64],
        to: FamilyId,
        to_cell: Option<CellIndex>,
        outcome: Outcome,
    ) -> Self {
        Self {
            from,
            from_theta,
            to,
            to_cell,
            outcome,
        }
    }

    /// The graph edge the attempt crossed, after checking the source co-parameter and the
    /// destination cell against the graph.
    pub(crate) fn edge(&self, graph: &TransitionGraph) -> Result<EdgeId, GraphError> {
        let edge = graph.require_edge(self.from, self.to)?;
        graph.cell_of(self.from, self.from_theta)?;
        if let Some(cell) = self.to_cell {
            resolve_target(graph, self.to, Target::Cell(cell))?;
        }
        Ok(edge)
    }
}

/// One step of a lead: go to a mode of `family`, in co-parameter cell `cell`
/// (`None`: any co-parameter; sample theta in all of [0, 1]^d).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct LeadStep {
    /// The family to transition into.
    pub family: FamilyId,
    /// The cell of that family to aim for, or `None` for any.
    pub cell: Option<CellIndex>,
}

/// A lead: the steps AFTER the source vertex, to be realised in order.
///
/// Dijkstra and Augmented never return an empty lead: when the source vertex is the
/// destination vertex (same family and, for Augmented, same cell), the lead is the
/// cheapest cycle out of the family and back, since modes of one family never connect
/// directly. [`Lead::empty`] exists for callers that build leads by hand.
#[derive(Debug, Clone, PartialEq)]
pub struct Lead {
    /// The steps, first to last; the last step is in the destination family.
    pub steps: Vec<LeadStep>,
    /// Sum of the weights along the lead (0 for an empty lead and for Uniform).
    pub cost: f64,
}

impl Lead {
    /// The empty lead.
    #[must_use]
    pub fn empty() -> Self {
        Self {
            steps: Vec::new(),
            cost: 0.0,
        }
    }

    /// Whether there are no steps.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// Number of steps.
    #[must_use]
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    /// The family sequence of the steps.
    pub fn families(&self) -> impl Iterator<Item = FamilyId> + '_ {
        self.steps.iter().map(|s| s.family)
    }
}

/// The destination's co-parameter part in a lead query.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target<'a> {
    /// A co-parameter of the destination family (mapped to its cell).
    Theta(&'a [f64]),
    /// A cell of the destination family's grid.
    Cell(CellIndex),
    /// Any cell of the destination family (the cheapest is chosen).
    AnyCell,
}

/// Checks `target` against the graph's grid of `to`: its cell, or `None` for any cell.
pub(crate) fn resolve_target(
    graph: &TransitionGraph,
    to: FamilyId,
    target: Target<'_>,
) -> Result<Option<CellIndex>, GraphError> {
    match target {
        Target::Theta(theta) => graph.cell_of(to, theta).map(Some),
        Target::Cell(cell) => graph
            .grid(to)?
            .check_cell(cell)
            .map(|()| Some(cell))
            .map_err(|error| GraphError::Grid { family: to, error }),
        Target::AnyCell => graph.family(to).map(|_| None),
    }
}
