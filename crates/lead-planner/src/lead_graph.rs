//! The lead graph: one vertex per (family, cell) of a weight layout, one edge
//! per (family edge, source cell, destination cell), built once per graph
//! shape. Its edges are added in the order of
//! [`TransitionWeights::values`], so edge `i` costs `values()[i]`: weight
//! updates never touch this structure.

use petgraph::graph::{DiGraph, NodeIndex};
use transition_graph::{CellIndex, FamilyId, TransitionWeights};

/// The (family, cell) graph that Dijkstra searches.
#[derive(Debug, Clone)]
pub(crate) struct LeadGraph {
    graph: DiGraph<(FamilyId, CellIndex), (), u32>,
    /// `first_vertex[f]` is the vertex of (f, cell 0); one extra entry at the end.
    first_vertex: Vec<u32>,
}

impl LeadGraph {
    /// Builds the lead graph for the grids and tables of `weights`.
    pub(crate) fn new(weights: &TransitionWeights) -> Self {
        let grids = weights.grids();
        let vertices: usize = grids.iter().map(|g| g.cell_count() as usize).sum();
        let mut graph = DiGraph::with_capacity(vertices, weights.values().len());
        let mut first_vertex = Vec::with_capacity(grids.len() + 1);
        for (f, grid) in grids.iter().enumerate() {
            first_vertex.push(graph.node_count() as u32);
            for c in 0..grid.cell_count() {
                graph.add_node((FamilyId(f as u32), CellIndex(c)));
            }
        }
        first_vertex.push(graph.node_count() as u32);
        for t in weights.tables() {
            let (a, b) = (first_vertex[t.from.index()], first_vertex[t.to.index()]);
            for ca in 0..t.rows {
                for cb in 0..t.cols {
                    let e = graph.add_edge(
                        NodeIndex::new((a + ca) as usize),
                        NodeIndex::new((b + cb) as usize),
                        (),
                    );
                    debug_assert_eq!(e.index(), t.index(CellIndex(ca), CellIndex(cb)));
                }
            }
        }
        Self {
            graph,
            first_vertex,
        }
    }

    /// The petgraph graph.
    pub(crate) fn graph(&self) -> &DiGraph<(FamilyId, CellIndex), (), u32> {
        &self.graph
    }

    /// The vertex of (family, cell); the caller has checked both.
    pub(crate) fn vertex(&self, family: FamilyId, cell: CellIndex) -> u32 {
        self.first_vertex[family.index()] + cell.0
    }

    /// The (family, cell) of a vertex.
    pub(crate) fn label(&self, vertex: u32) -> (FamilyId, CellIndex) {
        self.graph[NodeIndex::new(vertex as usize)]
    }

    /// The vertices of a family, as a half-open range.
    pub(crate) fn family_vertices(&self, family: FamilyId) -> std::ops::Range<u32> {
        self.first_vertex[family.index()]..self.first_vertex[family.index() + 1]
    }
}
