//! Mode-sequence shortcuts: cut out the leaves between leaf i and leaf j of a path when
//! the two are the same leaf or their families are joined by an edge of the transition
//! graph, and the planner's machinery connects them (a transition sampled between the two
//! leaves, leaf i planned on from its entry to it, leaf j from it to its exit). Pairs are
//! tried from the first leaf on, each with the farthest leaf first, so one success removes
//! as many mode changes as possible; a pair of leaves that failed is not tried again.

use super::work::{Seeds, Work, same_leaf};
use crate::mode::{Mode, PathSegment};
use crate::problem::MultiModalProblem;
use std::collections::HashSet;

/// A leaf's identity in the failed-pairs set: family and co-parameter bits.
type LeafId = (u32, Vec<u64>);

fn leaf_id(mode: &Mode) -> LeafId {
    (
        mode.family.0,
        mode.theta.iter().map(|t| t.to_bits()).collect(),
    )
}

/// The mode-shortcut pass with its budget and memory of failed pairs (kept over rounds).
pub(super) struct ModeShortcuts {
    budget: u32,
    failed: HashSet<(LeafId, LeafId)>,
}

impl ModeShortcuts {
    /// A pass that may try `budget` pairs over all its runs.
    pub fn new(budget: u32) -> Self {
        Self {
            budget,
            failed: HashSet::new(),
        }
    }

    /// One sweep over the path; whether it cut anything.
    pub fn run<P: MultiModalProblem + ?Sized>(
        &mut self,
        work: &mut Work<'_, P>,
        segments: &mut Vec<PathSegment>,
    ) -> bool {
        let mut changed = false;
        let mut i = 0;
        while i + 2 < segments.len() {
            for j in (i + 2..segments.len()).rev() {
                if self.budget == 0 || work.out_of_time() {
                    return changed;
                }
                if !joinable(work, &segments[i].mode, &segments[j].mode) {
                    continue;
                }
                let pair = (leaf_id(&segments[i].mode), leaf_id(&segments[j].mode));
                if self.failed.contains(&pair) {
                    continue;
                }
                self.budget -= 1;
                work.counts.mode_shortcut_attempts += 1;
                match shortcut(work, segments, i, j) {
                    Some(replacement) => {
                        segments.splice(i..=j, replacement);
                        work.counts.mode_shortcuts += 1;
                        changed = true;
                        break;
                    }
                    None => {
                        self.failed.insert(pair);
                    }
                }
            }
            i += 1;
        }
        changed
    }
}

/// Whether the path may go from leaf `a` straight to leaf `b`: the same leaf, or an edge
/// from `a`'s family to `b`'s.
fn joinable<P: MultiModalProblem + ?Sized>(work: &Work<'_, P>, a: &Mode, b: &Mode) -> bool {
    same_leaf(a, b) || work.graph.edge(a.family, b.family).is_some()
}

/// The segments that replace segments `i..=j`: one segment on the shared leaf, or leaf i
/// up to a new transition and leaf j from it; `None` when no connection was found.
fn shortcut<P: MultiModalProblem + ?Sized>(
    work: &mut Work<'_, P>,
    segments: &[PathSegment],
    i: usize,
    j: usize,
) -> Option<Vec<PathSegment>> {
    let (from, to) = (&segments[i], &segments[j]);
    let entry = from.configurations.first()?;
    let exit = to.configurations.last()?;
    if same_leaf(&from.mode, &to.mode) {
        let states = work.connect(&from.mode, entry, exit)?;
        return Some(vec![segment(&from.mode, states)]);
    }
    // Seeds near where the path left leaf i and where it entered leaf j, in turn.
    let near = [from.configurations.last()?, to.configurations.first()?];
    let seeds = Seeds {
        attempts: work.config.transition_samples,
        near_probability: work.planner_config.transition_near_probability,
        radius: work.planner_config.transition_near_radius,
    };
    for k in 0..work.config.transitions_per_shortcut {
        if work.out_of_time() {
            return None;
        }
        let around = near[k as usize % near.len()];
        let Some(t) = work.transition(&from.mode, &to.mode, around, seeds) else {
            continue;
        };
        let Some(first) = work.connect(&from.mode, entry, &t) else {
            continue;
        };
        let Some(second) = work.connect(&to.mode, &t, exit) else {
            continue;
        };
        return Some(vec![segment(&from.mode, first), segment(&to.mode, second)]);
    }
    None
}

fn segment(mode: &Mode, configurations: Vec<Vec<f64>>) -> PathSegment {
    PathSegment {
        mode: mode.clone(),
        configurations,
    }
}
