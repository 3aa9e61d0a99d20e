//! Where a solve's attempts and single-mode work went, finer than per family edge: per
//! (family edge, destination co-parameter cell) the lead steps and how they ended
//! ([`CellProgress`]), and per family the iterations that expanded a tree node in it and
//! the single-mode queries on its leaves ([`FamilyProgress`]). Deterministic counts, as the
//! rest of [`SearchProgress`](crate::SearchProgress); the material of "why does one lead
//! strategy beat another here" (docs/RESULTS.md, Fig. 4 explained).

use crate::progress::EdgeProgress;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use transition_graph::{CellIndex, EdgeId, FamilyId, Outcome};

/// The lead steps along one family edge that aimed at (or landed in) one destination cell.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CellProgress<F = FamilyId> {
    /// The edge and the counts of these steps (attempts, transitions found, plans
    /// succeeded).
    pub edge: EdgeProgress<F>,
    /// The destination cell (index in the destination family's grid of the planning
    /// graph): the cell the step aimed at (Augmented leads carry one), or, for a step that
    /// aimed at none (Dijkstra, Uniform), the cell its transition landed in; `None` for a
    /// step that aimed at no cell and found no transition.
    pub cell: Option<u32>,
}

impl<F> CellProgress<F> {
    /// The same counts with the families named by `name`.
    pub fn named<G>(&self, name: impl Fn(&F) -> G) -> CellProgress<G> {
        CellProgress {
            edge: self.edge.named(name),
            cell: self.cell,
        }
    }
}

/// The work of a solve in one family: iterations that expanded a node in it, and the
/// single-mode queries on its leaves.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FamilyProgress<F = FamilyId> {
    /// The family.
    pub family: F,
    /// Iterations whose nearest tree node (the one the lead starts from) is in this family.
    pub iterations: u64,
    /// Single-mode queries on leaves of this family (towards a transition, or the goal
    /// configuration's last stretch).
    pub single_mode_attempted: u64,
    /// Those that found a path.
    pub single_mode_succeeded: u64,
    /// Validity checks spent by those queries.
    pub single_mode_checks: u64,
    /// The part of `single_mode_checks` spent by queries that failed.
    pub failed_single_mode_checks: u64,
}

impl<F> FamilyProgress<F> {
    /// No work yet in `family`.
    pub fn new(family: F) -> Self {
        Self {
            family,
            iterations: 0,
            single_mode_attempted: 0,
            single_mode_succeeded: 0,
            single_mode_checks: 0,
            failed_single_mode_checks: 0,
        }
    }

    /// The same counts with the family named by `name`.
    pub fn named<G>(&self, name: impl Fn(&F) -> G) -> FamilyProgress<G> {
        FamilyProgress {
            family: name(&self.family),
            iterations: self.iterations,
            single_mode_attempted: self.single_mode_attempted,
            single_mode_succeeded: self.single_mode_succeeded,
            single_mode_checks: self.single_mode_checks,
            failed_single_mode_checks: self.failed_single_mode_checks,
        }
    }
}

/// Collects the per-cell and per-family counts of one solve.
#[derive(Debug, Clone, Default)]
pub(crate) struct BreakdownTracker {
    /// Keyed by (edge, cell): ordered, so the result does not depend on hashing.
    cells: BTreeMap<(EdgeId, Option<u32>), EdgeProgress>,
    families: Vec<FamilyProgress>,
}

impl BreakdownTracker {
    /// A tracker for `families` families (ids `0..families`).
    pub fn new(families: usize) -> Self {
        Self {
            cells: BTreeMap::new(),
            families: (0..families)
                .map(|i| FamilyProgress::new(FamilyId(i as u32)))
                .collect(),
        }
    }

    /// Counts one lead step along `edge` (`from -> to`) at `cell` that ended with `outcome`.
    pub fn record(
        &mut self,
        edge: EdgeId,
        (from, to): (FamilyId, FamilyId),
        cell: Option<CellIndex>,
        outcome: Outcome,
    ) {
        let cell = cell.map(|c| c.0);
        self.cells
            .entry((edge, cell))
            .or_insert_with(|| EdgeProgress::new(from, to))
            .count(outcome);
    }

    /// Counts an iteration that expanded a node in `family`.
    pub fn expanded(&mut self, family: FamilyId) {
        if let Some(f) = self.families.get_mut(family.index()) {
            f.iterations += 1;
        }
    }

    /// Counts a single-mode query on a leaf of `family` that spent `checks` validity
    /// checks and succeeded or not.
    pub fn planned(&mut self, family: FamilyId, succeeded: bool, checks: u64) {
        if let Some(f) = self.families.get_mut(family.index()) {
            f.single_mode_attempted += 1;
            f.single_mode_checks += checks;
            if succeeded {
                f.single_mode_succeeded += 1;
            } else {
                f.failed_single_mode_checks += checks;
            }
        }
    }

    /// The counts: cells in (edge, cell) order (`None` first), families in family order.
    pub fn finish(self) -> (Vec<CellProgress>, Vec<FamilyProgress>) {
        let cells = self
            .cells
            .into_iter()
            .map(|((_, cell), edge)| CellProgress { edge, cell })
            .collect();
        (cells, self.families)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_counted_per_edge_and_cell_in_order() {
        let (a, b) = (FamilyId(0), FamilyId(1));
        let mut t = BreakdownTracker::new(2);
        t.record(EdgeId(1), (b, a), Some(CellIndex(2)), Outcome::Success);
        t.record(EdgeId(0), (a, b), Some(CellIndex(3)), Outcome::NoTransition);
        t.record(
            EdgeId(0),
            (a, b),
            Some(CellIndex(3)),
            Outcome::PlanningFailed,
        );
        t.record(EdgeId(0), (a, b), None, Outcome::NoTransition);
        t.expanded(a);
        t.expanded(a);
        t.expanded(FamilyId(9)); // unknown: ignored
        t.planned(b, true, 40);
        t.planned(b, false, 60);
        let (cells, families) = t.finish();
        let keys: Vec<_> = cells
            .iter()
            .map(|c| (c.edge.from, c.edge.to, c.cell))
            .collect();
        assert_eq!(keys, vec![(a, b, None), (a, b, Some(3)), (b, a, Some(2))]);
        let ab3 = &cells[1].edge;
        assert_eq!(
            (ab3.attempts, ab3.transitions_found, ab3.plans_succeeded),
            (2, 1, 0)
        );
        assert_eq!(cells[2].edge.plans_succeeded, 1);
        assert_eq!(families[0].iterations, 2);
        let fb = &families[1];
        assert_eq!(
            (
                fb.single_mode_attempted,
                fb.single_mode_succeeded,
                fb.single_mode_checks,
                fb.failed_single_mode_checks
            ),
            (2, 1, 100, 60)
        );
        let named = cells[1].named(|f| format!("F{}", f.0));
        assert_eq!((named.edge.from.as_str(), named.cell), ("F0", Some(3)));
        assert_eq!(families[1].named(|f| f.0).family, 1);
    }
}
