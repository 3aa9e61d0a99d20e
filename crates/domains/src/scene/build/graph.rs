//! Step 4: the transition graph — one vertex per family (with its cells), then the edges
//! of the named rules and the listed edges, each edge once.

use super::Builder;
use super::families::FamilyBuild;
use crate::scene::SceneError;
use crate::scene::format::EdgesFile;
use crate::scene::limits::MAX_EDGES;
use crate::scene::rules::{self, EDGE_RULES, RuleInfo};
use transition_graph::{
    CellLayout, DEFAULT_CELLS_PER_DIM, FamilyId, TransitionGraph, TransitionWeights,
};

impl Builder<'_> {
    /// The graph of `families` (cells: a family's own, else `cells`, else the default).
    pub(super) fn graph(
        &self,
        cells: Option<u32>,
        edges: &EdgesFile,
        families: &[FamilyBuild],
    ) -> Result<TransitionGraph, SceneError> {
        let default_cells = cells.unwrap_or(DEFAULT_CELLS_PER_DIM);
        let mut graph = TransitionGraph::with_default_cells(default_cells)
            .map_err(|e| self.err("cells", e.to_string()))?;
        for f in families {
            let item = format!("family '{}'", f.name);
            self.cells(&item, f.cells)?;
            let dim = f.map.codim();
            graph
                .add_family_with_cells(f.name.clone(), dim, f.cells.unwrap_or(default_cells))
                .map_err(|e| self.err(&item, e.to_string()))?;
        }
        let info: Vec<RuleInfo> = families.iter().map(|f| f.rule.clone()).collect();
        let mut all = self.rule_edges(edges, &info)?;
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
    fn rule_edges(
        &self,
        edges: &EdgesFile,
        info: &[RuleInfo],
    ) -> Result<Vec<(usize, usize)>, SceneError> {
        let mut out = Vec::new();
        for rule in &edges.rules {
            match rule.as_str() {
                "bars_within_reach" => {
                    let reach = edges.bar_reach.ok_or_else(|| {
                        self.err("edges", "rule 'bars_within_reach' needs bar_reach")
                    })?;
                    self.finite("edges", "bar_reach", &[reach])?;
                    if let Some(r) = edges.box_reach {
                        self.finite("edges", "box_reach", &[r])?;
                    }
                    let made = rules::bars_within_reach(info, reach, edges.box_reach, MAX_EDGES);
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
