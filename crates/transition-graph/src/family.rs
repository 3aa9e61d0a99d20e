//! A mode family as data: id, name and co-parameter grid. No geometry: the
//! constraint and the co-parameter map live with the domain.

use serde::{Deserialize, Serialize};

use crate::{CellGrid, FamilyId};

/// A mode family: an id, a unique name, and the grid over its co-parameters.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModeFamily {
    id: FamilyId,
    name: String,
    grid: CellGrid,
}

impl ModeFamily {
    pub(crate) fn new(id: FamilyId, name: String, grid: CellGrid) -> Self {
        Self { id, name, grid }
    }

    /// The family's id in its graph.
    #[must_use]
    pub fn id(&self) -> FamilyId {
        self.id
    }

    /// The family's name, unique in its graph.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The co-parameter dimension d (0 allowed).
    #[must_use]
    pub fn dim(&self) -> usize {
        self.grid.dim()
    }

    /// The co-parameter grid.
    #[must_use]
    pub fn grid(&self) -> &CellGrid {
        &self.grid
    }

    /// Number of co-parameter cells (1 when d = 0).
    #[must_use]
    pub fn cell_count(&self) -> u32 {
        self.grid.cell_count()
    }
}
