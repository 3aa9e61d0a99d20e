//! What a lead query returns (a list of steps) and how a destination is given.

use transition_graph::{CellIndex, FamilyId};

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
    graph: &transition_graph::TransitionGraph,
    to: FamilyId,
    target: Target<'_>,
) -> Result<Option<CellIndex>, transition_graph::GraphError> {
    match target {
        Target::Theta(theta) => graph.cell_of(to, theta).map(Some),
        Target::Cell(cell) => graph
            .grid(to)?
            .check_cell(cell)
            .map(|()| Some(cell))
            .map_err(|error| transition_graph::GraphError::Grid { family: to, error }),
        Target::AnyCell => graph.family(to).map(|_| None),
    }
}
