//! Dijkstra over the lead graph with edge costs read from a slice, and
//! tie-breaking by a caller-given vertex rank.
//!
//! Ties: vertices are settled in increasing (cost, number of steps, rank,
//! vertex index) order, and a vertex's predecessor changes only on a strict
//! improvement of (cost, steps). So among equally cheap paths the one with
//! fewest steps wins, and among those the one through the earliest-settled,
//! i.e. lowest-ranked, vertices. The strategies draw a fresh random rank per
//! query from the caller's RNG, so equally cheap cells are chosen uniformly
//! rather than always the lowest-indexed one (which would aim every untouched
//! lead at cell 0), and the result still depends only on the graph, the costs
//! and the RNG state.
//!
//! The search asks a caller-given `should_stop` every [`STOP_CHECK_INTERVAL`]
//! settled vertices (and as often while relaxing the edges of one vertex), so a
//! deadline ends a search over millions of cells at once; a check that never
//! fires changes nothing, so results stay bit-identical.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::lead_graph::LeadGraph;

/// How many vertices are settled (or edges relaxed) between two `should_stop` calls.
pub(crate) const STOP_CHECK_INTERVAL: u32 = 4096;

/// The search was ended by its `should_stop` check.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Stopped;

/// A cheapest path: its vertices after the source, and its cost.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Path {
    pub(crate) vertices: Vec<u32>,
    pub(crate) cost: f64,
}

#[derive(Debug, Clone, Copy)]
struct Entry {
    cost: f64,
    steps: u32,
    rank: u32,
    vertex: u32,
}

impl PartialEq for Entry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    /// Reversed, so that `BinaryHeap` pops the smallest (cost, steps, rank, vertex).
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .cost
            .total_cmp(&self.cost)
            .then(other.steps.cmp(&self.steps))
            .then(other.rank.cmp(&self.rank))
            .then(other.vertex.cmp(&self.vertex))
    }
}

const NONE: u32 = u32::MAX;

/// The cheapest path of at least one step from `source` to the first settled
/// vertex for which `is_target` holds, or `None` when none is reachable. When
/// the source itself is a target, the cheapest cycle back to it counts (a
/// virtual copy of the source, index `n`, stands for "the source, reached
/// again").
/// `costs[e]` is the cost of lead-graph edge `e`; all costs are finite and positive.
/// `rank[v]` breaks ties between equally cheap vertices (lower first); vertices
/// beyond its end rank as `u32::MAX`.
/// `should_stop` is called every [`STOP_CHECK_INTERVAL`] steps of work; when it
/// returns true the search ends with [`Stopped`].
pub(crate) fn cheapest_path(
    lead_graph: &LeadGraph,
    costs: &[f64],
    source: u32,
    is_target: impl Fn(u32) -> bool,
    rank: &[u32],
    mut should_stop: impl FnMut() -> bool,
) -> Result<Option<Path>, Stopped> {
    let rank_of = |v: usize| rank.get(v).copied().unwrap_or(u32::MAX);
    let n = lead_graph.vertex_count();
    let mut work = 0u32;
    let mut tick = || {
        work += 1;
        if work >= STOP_CHECK_INTERVAL {
            work = 0;
            if should_stop() {
                return Err(Stopped);
            }
        }
        Ok(())
    };
    let again = n; // the virtual "source reached again" vertex
    let source_is_target = is_target(source);
    let mut dist = vec![f64::INFINITY; n + 1];
    let mut steps = vec![u32::MAX; n + 1];
    let mut pred = vec![NONE; n + 1];
    let mut settled = vec![false; n + 1];
    let mut heap = BinaryHeap::new();
    dist[source as usize] = 0.0;
    steps[source as usize] = 0;
    heap.push(Entry {
        cost: 0.0,
        steps: 0,
        rank: rank_of(source as usize),
        vertex: source,
    });
    while let Some(Entry {
        cost,
        steps: hops,
        vertex,
        ..
    }) = heap.pop()
    {
        let v = vertex as usize;
        if settled[v] {
            continue;
        }
        tick()?;
        settled[v] = true;
        if v == again || (vertex != source && is_target(vertex)) {
            let mut vertices = Vec::with_capacity(hops as usize);
            vertices.push(if v == again { source } else { vertex });
            let mut at = pred[v];
            while at != source {
                vertices.push(at);
                at = pred[at as usize];
            }
            vertices.reverse();
            return Ok(Some(Path { vertices, cost }));
        }
        for edge in lead_graph.out_edges(vertex) {
            tick()?;
            let mut w = edge.target as usize;
            if w == source as usize && source_is_target {
                w = again;
            }
            if settled[w] {
                continue;
            }
            let (c, s) = (cost + costs[edge.index], hops + 1);
            if c < dist[w] || (c == dist[w] && s < steps[w]) {
                dist[w] = c;
                steps[w] = s;
                pred[w] = vertex;
                heap.push(Entry {
                    cost: c,
                    steps: s,
                    rank: rank_of(if w == again { source as usize } else { w }),
                    vertex: w as u32,
                });
            }
        }
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use transition_graph::{
        CellIndex, EdgeId, FamilyId, TransitionGraph, TransitionWeights, WeightConfig,
    };

    /// A -> B -> D, A -> C -> D, A -> D; all families d = 0.
    fn diamond() -> (TransitionGraph, TransitionWeights) {
        let mut g = TransitionGraph::new();
        let f: Vec<_> = ["A", "B", "C", "D"]
            .iter()
            .map(|n| g.add_family(*n, 0).unwrap())
            .collect();
        g.add_edge(f[0], f[1]).unwrap(); // e0
        g.add_edge(f[1], f[3]).unwrap(); // e1
        g.add_edge(f[0], f[2]).unwrap(); // e2
        g.add_edge(f[2], f[3]).unwrap(); // e3
        g.add_edge(f[0], f[3]).unwrap(); // e4
        let w = TransitionWeights::new(&g, WeightConfig::default()).unwrap();
        (g, w)
    }

    fn path(lg: &LeadGraph, costs: &[f64], to: u32) -> Option<Path> {
        cheapest_path(lg, costs, 0, |v| v == to, &[], || false).unwrap()
    }

    #[test]
    fn finds_the_cheapest_path() {
        let (_, w) = diamond();
        let lg = LeadGraph::new(&w);
        let costs = [1.0, 1.0, 0.5, 0.5, 5.0];
        let p = path(&lg, &costs, 3).unwrap();
        assert_eq!(p.vertices, vec![2, 3]);
        assert_eq!(p.cost, 1.0);
    }

    #[test]
    fn equal_cost_prefers_fewer_steps_then_lower_index() {
        let (_, w) = diamond();
        let lg = LeadGraph::new(&w);
        // Direct edge costs 2, both two-step paths cost 2: fewest steps wins.
        assert_eq!(
            path(&lg, &[1.0, 1.0, 1.0, 1.0, 2.0], 3).unwrap().vertices,
            vec![3]
        );
        // Direct edge dearer: two equal two-step paths, the lower vertex (B) wins.
        assert_eq!(
            path(&lg, &[1.0, 1.0, 1.0, 1.0, 3.0], 3).unwrap().vertices,
            vec![1, 3]
        );
    }

    #[test]
    fn unreachable_is_none_and_source_is_not_a_target() {
        let (_, w) = diamond();
        let lg = LeadGraph::new(&w);
        let costs = w.values();
        let never = || false;
        assert_eq!(
            cheapest_path(&lg, costs, 3, |v| v == 0, &[], never),
            Ok(None)
        );
        assert_eq!(
            cheapest_path(&lg, costs, 0, |v| v == 0, &[], never),
            Ok(None)
        );
    }

    #[test]
    fn lead_graph_edges_follow_the_weight_order() {
        let (g, f) =
            TransitionGraph::from_lists(&[("A", 1, 3), ("B", 2, 2)], &[(0, 1), (1, 0)]).unwrap();
        let b = f[1];
        let w = TransitionWeights::new(&g, WeightConfig::default()).unwrap();
        let lg = LeadGraph::new(&w);
        assert_eq!(lg.vertex_count(), 7);
        assert_eq!(lg.edge_count(), w.values().len());
        assert_eq!(lg.vertex(b, CellIndex(2)), 5);
        assert_eq!(lg.label(5), (b, CellIndex(2)));
        assert_eq!(lg.family_vertices(b), 3..7);
        let info = w.table_info(EdgeId(1)).unwrap();
        // Edge (B, cell 3) -> (A, cell 1) is weight entry info.index(3, 1).
        let e = lg
            .out_edges(6)
            .find(|e| e.index == info.index(CellIndex(3), CellIndex(1)))
            .unwrap();
        assert_eq!(e.target, 1);
        // Every weight entry is exactly one edge.
        let mut seen: Vec<usize> = (0..7)
            .flat_map(|v| lg.out_edges(v))
            .map(|e| e.index)
            .collect();
        seen.sort_unstable();
        assert_eq!(seen, (0..w.values().len()).collect::<Vec<_>>());
        assert_eq!(lg.label(1), (FamilyId(0), CellIndex(1)));
    }

    #[test]
    fn lead_search_honours_time_limit() {
        // A -> B with a million cells in B: a search for one cell of B relaxes a million
        // edges. A `should_stop` that fires ends it within one check interval of work.
        let (g, f) =
            TransitionGraph::from_lists(&[("A", 1, 4), ("B", 2, 1000)], &[(0, 1)]).unwrap();
        let b = f[1];
        let w = TransitionWeights::new(&g, WeightConfig::default()).unwrap();
        let lg = LeadGraph::new(&w);
        let target = lg.vertex(b, CellIndex(999_999));
        // The search with a `should_stop` answering `stop`, and how often it was asked.
        let search = |stop: bool| {
            let mut calls = 0u32;
            let result = cheapest_path(
                &lg,
                w.values(),
                0,
                |v| v == target,
                &[],
                || {
                    calls += 1;
                    stop
                },
            );
            (result, calls)
        };
        let (stopped, calls) = search(true);
        assert_eq!(stopped, Err(Stopped));
        assert_eq!(calls, 1, "the first check stops it");
        // Without a stop the same search finds the cell, asking about once per interval.
        let (found, calls) = search(false);
        let found = found.unwrap().unwrap();
        assert_eq!(found.vertices, vec![target]);
        assert!(calls >= 1_000_000 / STOP_CHECK_INTERVAL, "{calls} checks");
    }
}
