//! Step 4: the transition graph — one vertex per family (with its cells), then the edges
//! of the named rules less the excluded ones, and the listed edges, each edge once.

use super::Builder;
use super::checks::Named;
use crate::scene::SceneError;
use crate::scene::format::EdgesFile;
use crate::scene::limits::MAX_EDGES;
use crate::scene::rules::{self, EDGE_RULES, Reach, ReachLimits, RuleInfo};
use std::collections::HashSet;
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
    /// `reach` measures the distances of the reach rule in the scene's space, and
    /// `end_effectors` names the end-effectors by index (for `[edges] reach`).
    pub(super) fn graph<P: Copy, B: Clone>(
        &self,
        cells: Option<u32>,
        edges: &EdgesFile,
        families: &[Vertex<'_, P, B>],
        reach: &Reach<P, B>,
        end_effectors: &[impl Named],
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
        let made = self.rule_edges(edges, &info, reach, end_effectors)?;
        let listed = self.listed_edges(edges, &graph)?;
        let mut all = self.without_excluded(edges, &graph, made, &listed)?;
        all.extend(listed);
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
        end_effectors: &[impl Named],
    ) -> Result<Vec<(usize, usize)>, SceneError> {
        let mut out = Vec::new();
        for rule in &edges.rules {
            match rule.as_str() {
                "bars_within_reach" => {
                    let limits = self.reach_limits(edges, info, end_effectors)?;
                    let made = rules::bars_within_reach(info, reach, &limits, MAX_EDGES);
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

    /// The reach of `bars_within_reach`: `bar_reach` (and `box_reach`), or `reach` per
    /// end-effector, naming every end-effector that has a `grasp_bar` family.
    fn reach_limits<P, B>(
        &self,
        edges: &EdgesFile,
        info: &[RuleInfo<P, B>],
        end_effectors: &[impl Named],
    ) -> Result<ReachLimits, SceneError> {
        if edges.reach.is_empty() {
            let bars = edges
                .bar_reach
                .ok_or_else(|| self.err("edges", "rule 'bars_within_reach' needs bar_reach"))?;
            self.finite("edges", "bar_reach", &[bars])?;
            if let Some(r) = edges.box_reach {
                self.finite("edges", "box_reach", &[r])?;
            }
            return Ok(ReachLimits::Shared {
                bars,
                boxes: edges.box_reach,
            });
        }
        if edges.bar_reach.is_some() || edges.box_reach.is_some() {
            return Err(self.err(
                "edges.reach",
                "give either bar_reach and box_reach or a reach per end-effector, not both",
            ));
        }
        let mut per = vec![None; end_effectors.len()];
        for (name, r) in &edges.reach {
            let item = format!("edges.reach.{name}");
            let i = end_effectors
                .iter()
                .position(|e| e.name() == name)
                .ok_or_else(|| self.err(&item, format!("unknown end-effector '{name}'")))?;
            self.finite(&item, "reach", &[r.0])?;
            if r.0 < 0.0 {
                return Err(self.err(&item, format!("reach must be within [0, inf), got {}", r.0)));
            }
            per[i] = Some(r.0);
        }
        for f in info {
            if let RuleInfo::Bar { ee, .. } = f
                && per.get(*ee).is_some_and(Option::is_none)
            {
                let name = end_effectors.get(*ee).map_or("?", Named::name);
                return Err(self.err(
                    "edges.reach",
                    format!(
                        "end-effector '{name}' grasps bars but has no reach (give every \
                         grasping end-effector one)"
                    ),
                ));
            }
        }
        Ok(ReachLimits::PerEndEffector(per))
    }

    /// The rules' edges `made` without those of `[edges] exclude`: each excluded edge must
    /// be one a rule made, and not one of the `listed` ones.
    fn without_excluded(
        &self,
        edges: &EdgesFile,
        graph: &TransitionGraph,
        made: Vec<(usize, usize)>,
        listed: &[(usize, usize)],
    ) -> Result<Vec<(usize, usize)>, SceneError> {
        if edges.exclude.is_empty() {
            return Ok(made);
        }
        let made_set: HashSet<(usize, usize)> = made.iter().copied().collect();
        let listed: HashSet<(usize, usize)> = listed.iter().copied().collect();
        let mut excluded = HashSet::new();
        for [a, b] in &edges.exclude {
            let item = format!("excluded edge {a} -> {b}");
            let edge = (self.family(graph, &item, a)?, self.family(graph, &item, b)?);
            if listed.contains(&edge) {
                return Err(self.err(&item, "also in [edges] list: remove it from one of them"));
            }
            if !made_set.contains(&edge) {
                return Err(self.err(
                    &item,
                    format!(
                        "no rule made this edge, so there is nothing to exclude (rules: {})",
                        if edges.rules.is_empty() {
                            "none".to_string()
                        } else {
                            edges.rules.join(", ")
                        }
                    ),
                ));
            }
            excluded.insert(edge);
        }
        Ok(made.into_iter().filter(|e| !excluded.contains(e)).collect())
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
