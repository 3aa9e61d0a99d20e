//! The lead graph: one vertex per (family, cell) of a weight layout, one edge
//! per (family edge, source cell, destination cell), built once per graph
//! shape. Edge `i` is entry `i` of [`TransitionWeights::values`] (edge after
//! edge, row-major), so weight updates never touch this structure.
//!
//! The edges are not stored: the out-edges of vertex (A, a) are, for every
//! table A -> B, the row `a` of that table, i.e. the consecutive vertices
//! (B, 0..cols) at the consecutive costs `offset + a * cols ..`. So the graph
//! takes memory and build time in the number of vertices and tables, not in
//! the number of weight entries (a table of a million entries costs nothing
//! here).

use transition_graph::{CellIndex, FamilyId, TransitionWeights};

/// One table seen from its source family: where its destination family's
/// vertices start, its width and where its entries start.
#[derive(Debug, Clone, Copy)]
struct OutTable {
    to_first: u32,
    cols: u32,
    offset: usize,
}

/// The (family, cell) graph that Dijkstra searches.
#[derive(Debug, Clone)]
pub(crate) struct LeadGraph {
    /// `first_vertex[f]` is the vertex of (f, cell 0); one extra entry at the end.
    first_vertex: Vec<u32>,
    /// The tables leaving each family, in edge order.
    out: Vec<Vec<OutTable>>,
}

/// One edge of the lead graph: its destination vertex and its index in the weights.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct LeadEdge {
    pub(crate) target: u32,
    pub(crate) index: usize,
}

impl LeadGraph {
    /// Builds the lead graph for the grids and tables of `weights` (whose sizes
    /// `TransitionWeights` has bounded: vertex numbers fit a `u32`).
    pub(crate) fn new(weights: &TransitionWeights) -> Self {
        let grids = weights.grids();
        let mut first_vertex = Vec::with_capacity(grids.len() + 1);
        let mut next = 0u32;
        for grid in grids {
            first_vertex.push(next);
            next += grid.cell_count();
        }
        first_vertex.push(next);
        let mut out = vec![Vec::new(); grids.len()];
        for t in weights.tables() {
            out[t.from.index()].push(OutTable {
                to_first: first_vertex[t.to.index()],
                cols: t.cols,
                offset: t.offset,
            });
        }
        Self { first_vertex, out }
    }

    /// Number of vertices.
    pub(crate) fn vertex_count(&self) -> usize {
        self.first_vertex.last().copied().unwrap_or(0) as usize
    }

    /// The vertex of (family, cell); the caller has checked both.
    pub(crate) fn vertex(&self, family: FamilyId, cell: CellIndex) -> u32 {
        self.first_vertex[family.index()] + cell.0
    }

    /// The (family, cell) of a vertex (< [`vertex_count`](Self::vertex_count)).
    pub(crate) fn label(&self, vertex: u32) -> (FamilyId, CellIndex) {
        // The last family whose first vertex is at or before `vertex` (families of
        // zero cells do not exist: every grid has at least one).
        let f = self.first_vertex.partition_point(|&s| s <= vertex) - 1;
        (FamilyId(f as u32), CellIndex(vertex - self.first_vertex[f]))
    }

    /// The vertices of a family, as a half-open range.
    pub(crate) fn family_vertices(&self, family: FamilyId) -> std::ops::Range<u32> {
        self.first_vertex[family.index()]..self.first_vertex[family.index() + 1]
    }

    /// The out-edges of `vertex`: table by table in edge order, destination cells in
    /// increasing order.
    pub(crate) fn out_edges(&self, vertex: u32) -> impl Iterator<Item = LeadEdge> + '_ {
        let (family, cell) = self.label(vertex);
        self.out[family.index()].iter().flat_map(move |t| {
            let row = t.offset + cell.index() * t.cols as usize;
            (0..t.cols).map(move |cb| LeadEdge {
                target: t.to_first + cb,
                index: row + cb as usize,
            })
        })
    }

    /// Number of edges (the number of weight entries).
    #[cfg(test)]
    pub(crate) fn edge_count(&self) -> usize {
        self.out
            .iter()
            .enumerate()
            .map(|(f, tables)| {
                let rows = (self.first_vertex[f + 1] - self.first_vertex[f]) as usize;
                tables.iter().map(|t| rows * t.cols as usize).sum::<usize>()
            })
            .sum()
    }
}
