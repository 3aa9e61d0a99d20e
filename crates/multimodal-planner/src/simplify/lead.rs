//! The leaves a mode shortcut between leaf i and leaf j of a path goes through (its lead):
//! none when the two are the same leaf; else a family sequence with fewer mode changes than
//! the path spends between them. Two kinds, tried in turn:
//!
//! - **path leads**: a shorter subsequence of the leaves the path itself visits between i
//!   and j, each consecutive two joined by an edge of the transition graph (one of the
//!   shortest, drawn at random by the simplifier's RNG). Each stop is seeded at the path's
//!   own transition into that leaf and keeps its co-parameter on the first try, a new one
//!   near it on the second, and one drawn from the family's whole co-parameter box after
//!   that (as the planner draws a lead step's, and backward from the next leaf of the path,
//!   so a shortcut whose intermediate grasp or placement needs a co-parameter no leaf of
//!   the path has can still be found): where the path went is where the geometry allowed
//!   it;
//! - **graph leads**: a shortest family sequence of the transition graph, when it is
//!   strictly shorter than any path lead (its families may be ones the path never visits
//!   there; its stops are seeded at the path's transitions at the same share of the way,
//!   their co-parameters near the path's on its first try and anywhere after).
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

/// Which leaf of its family a stop enters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum StopLeaf {
    /// Segment `at`'s own leaf.
    Own,
    /// A new leaf, its co-parameter within `lead_theta_window` of the family's at the seed.
    Near,
    /// A new leaf, its co-parameter anywhere in the family's box; drawn backward from the
    /// next stop when that is a leaf of the path (a transition out of that leaf into this
    /// family picks it), so the new leaf is one the path can go on from.
    Free,
}

impl StopLeaf {
    /// The leaf of the intermediate stops of try number `path_try` of a path lead.
    fn for_try(path_try: u32) -> Self {
        match path_try {
            0 => Self::Own,
            1 => Self::Near,
            _ => Self::Free,
        }
    }
}

/// A leaf the replacement enters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Stop {
    /// The path segment whose entry seeds the transition into it.
    pub at: usize,
    /// Its family.
    pub family: FamilyId,
    /// Which leaf of `family` (leaf j, the last stop, is always its own).
    pub leaf: StopLeaf,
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
    /// lead first when it is shorter (near the path's co-parameters; anywhere on later
    /// tries when there is no path lead), else (and on later tries) a path lead, its own
    /// leaves kept on the first path try, new ones near them on the second and anywhere
    /// after ([`StopLeaf`]).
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
            Some(families) if attempt == 0 || !by_path => {
                let leaf = if attempt == 0 {
                    StopLeaf::Near
                } else {
                    StopLeaf::Free
                };
                graph_stops(families, (i, j), leaf)
            }
            _ => {
                let path_try = attempt - u32::from(graph.is_some());
                let leaf = StopLeaf::for_try(path_try);
                path_stops(work, segments, steps, (i, j), leaf)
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
    leaf: StopLeaf,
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
            leaf: if at == j { StopLeaf::Own } else { leaf },
        });
    }
    out
}

/// The stops of a graph lead along `families` (leaf i's family first, leaf j's last):
/// each seeded at the path's transition at the same share of the way from i to j, the
/// intermediate ones entering new leaves chosen by `leaf`.
fn graph_stops(families: &[FamilyId], (i, j): (usize, usize), leaf: StopLeaf) -> Vec<Stop> {
    let steps = families.len() - 1;
    (1..=steps)
        .map(|s| Stop {
            at: (i + (s * (j - i)).div_ceil(steps)).min(j),
            family: families[s],
            leaf: if s == steps { StopLeaf::Own } else { leaf },
        })
        .collect()
}
