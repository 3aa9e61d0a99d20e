//! Step 4: the transition graph — one vertex per family (with its cells), then the edges
//! of the named rules and the listed edges, each edge once.

use super::Builder;
use crate::scene::SceneError;
use crate::scene::format::EdgesFile;
use crate::scene::limits::MAX_EDGES;
use crate::scene::rules::{self, EDGE_RULES, Reach, RuleInfo};
use transition_graph::{
    CellLayout, DEFAULT_CELLS_PER_DIM, FamilyId, TransitionGraph, TransitionWeights,
};

/// A family as the graph sees it: name, co-parameter dimension, cells (`None`: the
/// scene's), and what the edge rules need to know about it.
pub(super) struct Vertex<'a, P, B> {
    pub(super) name: &'a str,
    pub(super) dim: usize,
    pub(super) cells: Option<u32>,
    pub(super) rule: &'a RuleInfo<P, B>,
}

impl Builder<'_> {
    /// The graph of `families` (cells: a family's own, else `cells`, else the default);
    /// `reach` measures the distances of the reach rule in the scene's space.
    pub(super) fn graph<P: Copy, B: Clone>(
        &self,
        cells: Option<u32>,
        edges: &EdgesFile,
        families: &[Vertex<'_, P, B>],
        reach: &Reach<P, B>,
    ) -> Result<TransitionGraph, SceneError> {
        let default_cells = cells.unwrap_or(DEFAULT_CELLS_PER_DIM);
        let mut graph = TransitionGraph::with_default_cells(default_cells)
            .map_err(|e| self.err("cells", e.to_string()))?;
        for f in families {
            let item = format!("family '{}'", f.name);
            self.cells(&item, f.cells)?;
            graph
                .add_family_with_cells(f.name.to_string(), f.dim, f.cells.unwrap_or(default_cells))
                .map_err(|e| self.err(&item, e.to_string()))?;
        }
        let info: Vec<RuleInfo<P, B>> = families.iter().map(|f| f.rule.clone()).collect();
        let mut all = self.rule_edges(edges, &info, reach)?;
        all.extend(self.listed_edges(edges, &graph)?);
        for (a, b) in all {
            let (a, b) = (FamilyId(a as u32), FamilyId(b as u32));
            // Each edge once: a rule's edge may also be listed (the lookup is O(1)).
            if graph.edge(a, b).is_none() {
                self.count("edges", "edges", graph.edge_count() + 1, MAX_EDGES)?;
                graph
                    .add_edge(a, b)
                    .map_err(|e| self.err("edges", e.to_string()))?;
            }
        }
        self.check_planner_size(&graph)?;
        Ok(graph)
    }

    /// The weight tables a planner of this graph holds (per cell, the larger layout) fit
    /// its memory budget: refused here, from the sizes, instead of when a planner tries to
    /// allocate them.
    fn check_planner_size(&self, graph: &TransitionGraph) -> Result<(), SceneError> {
        TransitionWeights::size_for(graph, CellLayout::PerCell)
            .map(|_| ())
            .map_err(|e| {
                self.err(
                    "cells",
                    format!(
                        "{} families and {} edges with these cells: {e}",
                        graph.family_count(),
                        graph.edge_count()
                    ),
                )
            })
    }

    /// The edges (by family index) of the rules named in `[edges]`, in the rules' order.
    fn rule_edges<P: Copy, B>(
        &self,
        edges: &EdgesFile,
        info: &[RuleInfo<P, B>],
        reach: &Reach<P, B>,
    ) -> Result<Vec<(usize, usize)>, SceneError> {
        let mut out = Vec::new();
        for rule in &edges.rules {
            match rule.as_str() {
                "bars_within_reach" => {
                    let bar_reach = edges.bar_reach.ok_or_else(|| {
                        self.err("edges", "rule 'bars_within_reach' needs bar_reach")
                    })?;
                    self.finite("edges", "bar_reach", &[bar_reach])?;
                    if let Some(r) = edges.box_reach {
                        self.finite("edges", "box_reach", &[r])?;
                    }
                    let made = rules::bars_within_reach(
                        info,
                        reach,
                        bar_reach,
                        edges.box_reach,
                        MAX_EDGES,
                    );
                    self.count(
                        "edges",
                        "edges from rule 'bars_within_reach'",
                        made.len(),
                        MAX_EDGES,
                    )?;
                    out.extend(made);
                }
                "pick_place_handoff" => {
                    let made = rules::pick_place_handoff(info, MAX_EDGES);
                    self.count(
                        "edges",
                        "edges from rule 'pick_place_handoff'",
                        made.len(),
                        MAX_EDGES,
                    )?;
                    out.extend(made);
                }
                other => {
                    return Err(self.err(
                        "edges",
                        format!("unknown rule '{other}' (known: {})", EDGE_RULES.join(", ")),
                    ));
                }
            }
        }
        Ok(out)
    }

    /// The edges of `[edges] list`, between known, distinct families.
    fn listed_edges(
        &self,
        edges: &EdgesFile,
        graph: &TransitionGraph,
    ) -> Result<Vec<(usize, usize)>, SceneError> {
        edges
            .list
            .iter()
            .map(|[a, b]| {
                let item = format!("edge {a} -> {b}");
                let (x, y) = (self.family(graph, &item, a)?, self.family(graph, &item, b)?);
                if x == y {
                    return Err(self.err(&item, "an edge cannot lead from a family to itself"));
                }
                Ok((x, y))
            })
            .collect()
    }
}
