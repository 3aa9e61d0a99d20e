//! The leaves a mode shortcut between leaf i and leaf j of a path goes through (its lead):
//! none when the two are the same leaf; else a family sequence with fewer mode changes than
//! the path spends between them. Two kinds, tried in turn:
//!
//! - **path leads**: a shorter subsequence of the leaves the path itself visits between i
//!   and j, each consecutive two joined by an edge of the transition graph (one of the
//!   shortest, drawn at random by the simplifier's RNG). Each stop is seeded at the path's
//!   own transition into that leaf and keeps its co-parameter on the first try (a new one
//!   near it afterwards): where the path went is where the geometry allowed it;
//! - **graph leads**: a shortest family sequence of the transition graph, when it is
//!   strictly shorter than any path lead (its families may be ones the path never visits
//!   there; its stops are seeded at the path's transitions at the same share of the way).
//!
//! On a scene whose graph joins most families in two steps (every grasp with every
//! placement), the graph's shortest sequence goes through whichever family comes first in
//! the graph's order, usually one the held object cannot reach from where it is; the path
//! leads go where the path went.

use super::work::{Work, same_leaf};
use crate::mode::PathSegment;
use crate::problem::MultiModalProblem;
use rand::Rng;
use transition_graph::FamilyId;

/// A leaf the replacement enters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Stop {
    /// The path segment whose entry seeds the transition into it.
    pub at: usize,
    /// Its family.
    pub family: FamilyId,
    /// Whether it is segment `at`'s own leaf (else a new leaf of `family`, its co-parameter
    /// near the family's at the seed).
    pub own_leaf: bool,
}

/// How leaves i and j may be joined with fewer mode changes (see the
/// [module documentation](self)).
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Lead {
    /// The same leaf: one segment on it.
    SameLeaf,
    /// Through leaves of the path and (when strictly shorter) along the graph.
    Shorter {
        /// `steps[k]`: the fewest mode changes from segment `i + k` to segment `j` through
        /// segments of the path (`None` when there is no such subsequence).
        steps: Vec<Option<usize>>,
        /// A shortest family sequence of the graph, leaf i's family first, when it has
        /// fewer changes than the best path lead.
        graph: Option<Vec<FamilyId>>,
    },
}

impl Lead {
    /// How leaves `i < j` of `segments` may be joined with fewer than `j - i` mode changes
    /// and at most `max_lead_steps`; `None` when neither kind of lead can.
    pub fn between<P: MultiModalProblem + ?Sized>(
        work: &Work<'_, P>,
        segments: &[PathSegment],
        i: usize,
        j: usize,
    ) -> Option<Self> {
        if same_leaf(&segments[i].mode, &segments[j].mode) {
            return Some(Self::SameLeaf);
        }
        let limit = (j - i - 1).min(work.config.max_lead_steps);
        let steps = path_steps(work, segments, i, j);
        let by_path = steps[0].filter(|&s| s <= limit);
        let graph = work
            .graph
            .shortest_family_path(segments[i].mode.family, segments[j].mode.family, limit)
            .filter(|g| by_path.is_none_or(|s| g.len() - 1 < s));
        if by_path.is_none() && graph.is_none() {
            return None;
        }
        Some(Self::Shorter { steps, graph })
    }

    /// The stops of try number `attempt` (leaf j last; empty for the same leaf): the graph
    /// lead first when it is shorter, else (and on later tries) a path lead, its own leaves
    /// kept on the first path try only.
    pub fn stops<P: MultiModalProblem + ?Sized>(
        &self,
        work: &mut Work<'_, P>,
        segments: &[PathSegment],
        (i, j): (usize, usize),
        attempt: u32,
    ) -> Vec<Stop> {
        let Self::Shorter { steps, graph } = self else {
            return Vec::new();
        };
        let by_path = steps[0].is_some();
        match graph {
            Some(families) if attempt == 0 || !by_path => graph_stops(families, i, j),
            _ => {
                let first_path_try = if graph.is_some() { 1 } else { 0 };
                path_stops(work, segments, steps, (i, j), attempt == first_path_try)
            }
        }
    }
}

/// Whether the graph has the edge `a -> b`.
fn has_edge<P: MultiModalProblem + ?Sized>(work: &Work<'_, P>, a: FamilyId, b: FamilyId) -> bool {
    work.graph
        .out_neighbours(a)
        .is_ok_and(|out| out.contains(&b))
}

/// For every segment `i + k` of `i..=j`, the fewest mode changes to segment `j` through
/// segments of the path (each consecutive two joined by a graph edge).
fn path_steps<P: MultiModalProblem + ?Sized>(
    work: &Work<'_, P>,
    segments: &[PathSegment],
    i: usize,
    j: usize,
) -> Vec<Option<usize>> {
    let mut steps: Vec<Option<usize>> = vec![None; j - i + 1];
    steps[j - i] = Some(0);
    for m in (i..j).rev() {
        let from = segments[m].mode.family;
        steps[m - i] = (m + 1..=j)
            .filter(|&n| has_edge(work, from, segments[n].mode.family))
            .filter_map(|n| steps[n - i])
            .min()
            .map(|s| s + 1);
    }
    steps
}

/// A path lead drawn at random among the shortest: from segment `i`, a next segment one
/// step closer to `j` joined by an edge, until `j`.
fn path_stops<P: MultiModalProblem + ?Sized>(
    work: &mut Work<'_, P>,
    segments: &[PathSegment],
    steps: &[Option<usize>],
    (i, j): (usize, usize),
    keep_leaves: bool,
) -> Vec<Stop> {
    let mut out = Vec::new();
    let mut at = i;
    while let Some(left) = steps[at - i].filter(|&s| s > 0) {
        let from = segments[at].mode.family;
        let next: Vec<usize> = (at + 1..=j)
            .filter(|&n| steps[n - i] == Some(left - 1))
            .filter(|&n| has_edge(work, from, segments[n].mode.family))
            .collect();
        if next.is_empty() {
            break;
        }
        at = next[work.rng.random_range(0..next.len())];
        out.push(Stop {
            at,
            family: segments[at].mode.family,
            own_leaf: keep_leaves || at == j,
        });
    }
    out
}

/// The stops of a graph lead along `families` (leaf i's family first, leaf j's last):
/// each seeded at the path's transition at the same share of the way from i to j.
fn graph_stops(families: &[FamilyId], i: usize, j: usize) -> Vec<Stop> {
    let steps = families.len() - 1;
    (1..=steps)
        .map(|s| Stop {
            at: (i + (s * (j - i)).div_ceil(steps)).min(j),
            family: families[s],
            own_leaf: s == steps,
        })
        .collect()
}
