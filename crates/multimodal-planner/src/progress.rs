//! [`SearchProgress`]: how far a solve got, the raw material of a failure report. Per family
//! edge of the graph, the lead steps that tried it and how they ended (no transition found,
//! a transition but no single-mode plan to it, or a new tree node); and the tree node nearest
//! the goal in the transition graph, with the family sequence that reached it; and, finer,
//! the same per destination cell and the work per family ([`crate::breakdown`]). Everything
//! is a deterministic count: the same seed gives the same progress.

use crate::breakdown::{BreakdownTracker, CellProgress, FamilyProgress};
use crate::tree::SearchTree;
use serde::{Deserialize, Serialize};
use transition_graph::{CellIndex, FamilyId, Outcome, TransitionGraph};

/// The attempts on one family edge `from -> to`, its families named by `F` (their ids here;
/// a report may name them by name).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EdgeProgress<F = FamilyId> {
    /// The source family.
    pub from: F,
    /// The destination family.
    pub to: F,
    /// Lead steps along this edge (transition searches started).
    pub attempts: u64,
    /// Those that found a transition configuration (each then tried a single-mode plan on
    /// the source leaf to it).
    pub transitions_found: u64,
    /// Those whose single-mode plan succeeded: new tree nodes across this edge.
    pub plans_succeeded: u64,
}

impl<F> EdgeProgress<F> {
    /// No attempts yet along `from -> to`.
    pub fn new(from: F, to: F) -> Self {
        Self {
            from,
            to,
            attempts: 0,
            transitions_found: 0,
            plans_succeeded: 0,
        }
    }

    /// Counts one attempt that ended with `outcome`.
    pub fn count(&mut self, outcome: Outcome) {
        self.attempts += 1;
        if outcome != Outcome::NoTransition {
            self.transitions_found += 1;
        }
        if outcome == Outcome::Success {
            self.plans_succeeded += 1;
        }
    }

    /// Attempts that did not add a node (no transition, or no plan to it).
    pub fn failures(&self) -> u64 {
        self.attempts.saturating_sub(self.plans_succeeded)
    }

    /// The same counts with the families named by `name`.
    pub fn named<G>(&self, name: impl Fn(&F) -> G) -> EdgeProgress<G> {
        EdgeProgress {
            from: name(&self.from),
            to: name(&self.to),
            attempts: self.attempts,
            transitions_found: self.transitions_found,
            plans_succeeded: self.plans_succeeded,
        }
    }
}

/// The `n` of `edges` with the most failed attempts, most first (ties in their order); only
/// edges with at least one failure.
pub fn most_failed<F>(edges: &[EdgeProgress<F>], n: usize) -> Vec<&EdgeProgress<F>> {
    let mut failed: Vec<&EdgeProgress<F>> = edges.iter().filter(|e| e.failures() > 0).collect();
    failed.sort_by_key(|e| std::cmp::Reverse(e.failures()));
    failed.truncate(n);
    failed
}

/// How far a solve got (see the [module documentation](self)).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct SearchProgress {
    /// One entry per family edge of the planning graph, in edge order.
    pub edges: Vec<EdgeProgress>,
    /// The families from the start to the tree node nearest the goal (the one with the
    /// fewest family edges left to the goal family, the earliest on a tie), start first.
    pub closest_families: Vec<FamilyId>,
    /// Family edges left from that node's family to the goal family: 0 when a node in
    /// the goal family was reached (its co-parameter may still be outside the goal box);
    /// `None` when no node can reach the goal family at all.
    pub edges_left: Option<usize>,
    /// The lead steps per family edge and destination cell (only pairs that were tried),
    /// in edge order and, within an edge, cell order (`None` first); see [`CellProgress`].
    #[serde(default)]
    pub cells: Vec<CellProgress>,
    /// One entry per family of the planning graph, in family order: the iterations that
    /// expanded a node in it and the single-mode queries on its leaves.
    #[serde(default)]
    pub families: Vec<FamilyProgress>,
}

impl SearchProgress {
    /// The `n` edges with the most failed attempts, most first (ties in edge order); only
    /// edges with at least one failure.
    pub fn most_failed(&self, n: usize) -> Vec<&EdgeProgress> {
        most_failed(&self.edges, n)
    }

    /// Edges never tried.
    pub fn untried(&self) -> impl Iterator<Item = &EdgeProgress> {
        self.edges.iter().filter(|e| e.attempts == 0)
    }
}

/// Collects a run's [`SearchProgress`] as it goes.
pub(crate) struct ProgressTracker {
    progress: SearchProgress,
    /// Per family, family edges to the goal family (`None`: cannot reach it).
    to_goal: Vec<Option<usize>>,
    /// The tree node nearest the goal so far, and its distance.
    closest: (usize, Option<usize>),
    /// Per destination cell and per family.
    breakdown: BreakdownTracker,
}

impl ProgressTracker {
    /// A tracker for a search over `graph` towards `goal`, whose tree starts at a node in
    /// `start`.
    pub fn new(graph: &TransitionGraph, goal: FamilyId, start: FamilyId) -> Self {
        let edges = graph
            .edges()
            .map(|(_, from, to)| EdgeProgress::new(from, to))
            .collect();
        let to_goal = graph.edges_to(goal);
        let start_distance = to_goal.get(start.index()).copied().flatten();
        Self {
            progress: SearchProgress {
                edges,
                ..SearchProgress::default()
            },
            to_goal,
            closest: (0, start_distance),
            breakdown: BreakdownTracker::new(graph.family_count()),
        }
    }

    /// Counts how one lead step along `from -> to`, aimed at (or landed in) destination
    /// `cell`, ended.
    pub fn record(
        &mut self,
        graph: &TransitionGraph,
        (from, to): (FamilyId, FamilyId),
        cell: Option<CellIndex>,
        outcome: Outcome,
    ) {
        let Some(edge) = graph.edge(from, to) else {
            return;
        };
        let Some(entry) = self.progress.edges.get_mut(edge.index()) else {
            return;
        };
        entry.count(outcome);
        self.breakdown.record(edge, (from, to), cell, outcome);
    }

    /// Counts an iteration that expands a tree node in `family`.
    pub fn expanded(&mut self, family: FamilyId) {
        self.breakdown.expanded(family);
    }

    /// Counts a single-mode query on a leaf of `family` that spent `checks` validity checks.
    pub fn planned(&mut self, family: FamilyId, succeeded: bool, checks: u64) {
        self.breakdown.planned(family, succeeded, checks);
    }

    /// Notes tree node `node`, in `family`, as a candidate for the nearest to the goal.
    pub fn reached(&mut self, node: usize, family: FamilyId) {
        let distance = self.to_goal.get(family.index()).copied().flatten();
        let nearer = match (distance, self.closest.1) {
            (Some(d), Some(best)) => d < best,
            (Some(_), None) => true,
            (None, _) => false,
        };
        if nearer {
            self.closest = (node, distance);
        }
    }

    /// The progress, with the family sequence read off `tree` (the tracker is left empty).
    pub fn finish(&mut self, tree: &SearchTree) -> SearchProgress {
        let mut families = Vec::new();
        let mut at = Some(self.closest.0);
        while let Some(i) = at {
            let node = tree.node(i);
            if families.last() != Some(&node.mode.family) {
                families.push(node.mode.family);
            }
            at = node.parent;
        }
        families.reverse();
        let mut progress = std::mem::take(&mut self.progress);
        progress.closest_families = families;
        progress.edges_left = self.closest.1;
        (progress.cells, progress.families) = std::mem::take(&mut self.breakdown).finish();
        progress
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mode::Mode;

    /// A -> B -> C -> D, and E -> A (E cannot be reached, D is the goal).
    fn chain() -> (TransitionGraph, Vec<FamilyId>) {
        let families = [
            ("A", 0, 1),
            ("B", 0, 1),
            ("C", 0, 1),
            ("D", 0, 1),
            ("E", 0, 1),
        ];
        TransitionGraph::from_lists(&families, &[(0, 1), (1, 2), (2, 3), (4, 0)]).unwrap()
    }

    #[test]
    fn distances_to_the_goal_follow_the_edges_backwards() {
        let (g, f) = chain();
        assert_eq!(
            g.edges_to(f[3]),
            vec![Some(3), Some(2), Some(1), Some(0), Some(4)]
        );
        assert_eq!(g.edges_to(f[4]), vec![None, None, None, None, Some(0)]);
    }

    #[test]
    fn outcomes_are_counted_per_edge_and_the_nearest_node_kept() {
        let (g, f) = chain();
        let mut tracker = ProgressTracker::new(&g, f[3], f[0]);
        tracker.record(&g, (f[0], f[1]), None, Outcome::NoTransition);
        tracker.record(
            &g,
            (f[0], f[1]),
            Some(CellIndex(0)),
            Outcome::PlanningFailed,
        );
        tracker.record(&g, (f[0], f[1]), Some(CellIndex(0)), Outcome::Success);
        tracker.record(&g, (f[1], f[2]), None, Outcome::NoTransition);
        tracker.expanded(f[0]);
        tracker.planned(f[0], true, 7);
        let mut tree = SearchTree::new(vec![0.0], Mode::new(f[0], vec![]));
        let b = tree.add(0, vec![1.0], Mode::new(f[1], vec![]), vec![]);
        tracker.reached(b, f[1]);
        let progress = tracker.finish(&tree);
        let ab = &progress.edges[0];
        assert_eq!(
            (ab.attempts, ab.transitions_found, ab.plans_succeeded),
            (3, 2, 1)
        );
        assert_eq!(ab.failures(), 2);
        assert_eq!(progress.closest_families, vec![f[0], f[1]]);
        assert_eq!(progress.edges_left, Some(2));
        let worst: Vec<_> = progress
            .most_failed(3)
            .iter()
            .map(|e| (e.from, e.to))
            .collect();
        assert_eq!(worst, vec![(f[0], f[1]), (f[1], f[2])]);
        assert_eq!(progress.untried().count(), 2);
        // The same steps per cell: A -> B without a cell, A -> B in cell 0, B -> C.
        let cells: Vec<_> = progress
            .cells
            .iter()
            .map(|c| (c.edge.from, c.edge.to, c.cell, c.edge.attempts))
            .collect();
        assert_eq!(
            cells,
            vec![
                (f[0], f[1], None, 1),
                (f[0], f[1], Some(0), 2),
                (f[1], f[2], None, 1)
            ]
        );
        assert_eq!(progress.families.len(), 5);
        assert_eq!(progress.families[0].iterations, 1);
        assert_eq!(progress.families[0].single_mode_checks, 7);
    }
}
