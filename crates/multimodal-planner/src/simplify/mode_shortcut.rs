//! Mode-sequence shortcuts: replace the leaves strictly between leaf i and leaf j of a
//! path by fewer ones. The replacement follows a shortest family sequence from leaf i's
//! family to leaf j's in the transition graph (a breadth-first lead): none when i and j
//! are the same leaf (one segment on it from i's entry to j's exit), the direct change when
//! their families are joined by an edge (a transition sampled between leaf i and leaf j),
//! and otherwise intermediate leaves of new co-parameters (each transition sampled by the
//! planner's generic projection, seeded near the path's own transition at the same share
//! of the way, the co-parameter drawn near the family's co-parameter there). Each leaf is planned on from where the new path enters it to where it
//! leaves it; leaf i keeps its entry and leaf j its exit, so the rest of the path stays.
//! Pairs are tried from the first leaf on, each with the farthest leaf first, so one
//! success removes as many mode changes as it can; a pair of leaves that failed is not
//! tried again.

use super::work::{Seeds, Work, same_leaf};
use crate::leaf::coparameter_of;
use crate::mode::{Mode, PathSegment};
use crate::problem::MultiModalProblem;
use crate::transition::ThetaSource;
use std::collections::HashSet;
use transition_graph::FamilyId;

/// Share of the simplification's work budget the mode shortcuts may spend.
const SHARE: f64 = 0.5;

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
                if self.budget == 0 || work.spent_share(SHARE) {
                    return changed;
                }
                let Some(families) = lead(work, &segments[i].mode, &segments[j].mode, j - i) else {
                    continue;
                };
                let pair = (leaf_id(&segments[i].mode), leaf_id(&segments[j].mode));
                if self.failed.contains(&pair) {
                    continue;
                }
                self.budget -= 1;
                work.counts.mode_shortcut_attempts += 1;
                let span = Span {
                    segments: &segments[..],
                    i,
                    j,
                    families: &families,
                };
                match shortcut(work, span) {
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

/// The families of a replacement of leaves `a ..= b`, `span` mode changes apart on the
/// path: `[a]` for the same leaf, else a shortest family path from `a`'s family to `b`'s
/// (both included) with fewer than `span` changes and at most `max_lead_steps` of them;
/// `None` when there is none.
fn lead<P: MultiModalProblem + ?Sized>(
    work: &Work<'_, P>,
    a: &Mode,
    b: &Mode,
    span: usize,
) -> Option<Vec<FamilyId>> {
    if same_leaf(a, b) {
        return Some(vec![a.family]);
    }
    let limit = (span - 1).min(work.config.max_lead_steps);
    work.graph.shortest_family_path(a.family, b.family, limit)
}

/// Segments `i..=j` of a path and the family sequence to replace them along.
#[derive(Clone, Copy)]
struct Span<'a> {
    segments: &'a [PathSegment],
    i: usize,
    j: usize,
    families: &'a [FamilyId],
}

/// The segments that replace segments `i..=j` along `families` (leaf i's family first,
/// leaf j's last); `None` when no try connected them.
fn shortcut<P: MultiModalProblem + ?Sized>(
    work: &mut Work<'_, P>,
    span: Span<'_>,
) -> Option<Vec<PathSegment>> {
    let (from, to) = (&span.segments[span.i], &span.segments[span.j]);
    let entry = from.configurations.first()?;
    let exit = to.configurations.last()?;
    if span.families.len() == 1 {
        let states = work.connect(&from.mode, entry, exit)?;
        return Some(vec![segment(&from.mode, states)]);
    }
    for _ in 0..work.config.transitions_per_shortcut {
        if work.spent_share(SHARE) {
            return None;
        }
        if let Some(replacement) = follow(work, span) {
            return Some(replacement);
        }
    }
    None
}

/// One try along `families`: a transition into each next family (into leaf j for the
/// last), planning on each leaf from where the new path entered it.
fn follow<P: MultiModalProblem + ?Sized>(
    work: &mut Work<'_, P>,
    span: Span<'_>,
) -> Option<Vec<PathSegment>> {
    let Span {
        segments,
        i,
        j,
        families,
    } = span;
    let steps = families.len() - 1;
    let seeds = Seeds {
        attempts: work.config.transition_samples,
        near_probability: work.planner_config.transition_near_probability,
        radius: work.planner_config.transition_near_radius,
    };
    let mut mode = segments[i].mode.clone();
    let mut q = segments[i].configurations.first()?.clone();
    let mut out = Vec::with_capacity(families.len());
    for s in 0..steps {
        // Near the path's own transition at the same share of the way from i to j.
        let along = i + ((s + 1) * (j - i)).div_ceil(steps);
        let near = segments[along.min(j)].configurations.first()?.clone();
        let (next_q, next_mode) = if s + 1 == steps {
            let target = &segments[j].mode;
            let t = work.transition_to_leaf(&mode, target, &near, seeds)?;
            (t, target.clone())
        } else {
            let family = families[s + 1];
            let theta = theta_near(work, family, &near);
            let t = work.transition(&mode, family, theta, &near, seeds)?;
            (t.q, t.mode)
        };
        let states = work.connect(&mode, &q, &next_q)?;
        out.push(segment(&mode, states));
        mode = next_mode;
        q = next_q;
    }
    let last = work.connect(&mode, &q, segments[j].configurations.last()?)?;
    out.push(segment(&mode, last));
    Some(out)
}

/// Co-parameters of `family` within `lead_theta_window` of its co-parameter at `near`
/// (clipped to [0, 1]): leaves of the new family close to where the path went.
fn theta_near<P: MultiModalProblem + ?Sized>(
    work: &Work<'_, P>,
    family: FamilyId,
    near: &[f64],
) -> ThetaSource {
    let w = work.config.lead_theta_window;
    let centre = coparameter_of(work.problem, family, near);
    let clip = |t: f64| {
        if t.is_finite() {
            t.clamp(0.0, 1.0)
        } else {
            0.5
        }
    };
    ThetaSource::Box {
        lower: centre
            .iter()
            .map(|t| clip(t - w).min(clip(t + w)))
            .collect(),
        upper: centre.iter().map(|t| clip(t + w)).collect(),
    }
}

fn segment(mode: &Mode, configurations: Vec<Vec<f64>>) -> PathSegment {
    PathSegment {
        mode: mode.clone(),
        configurations,
    }
}
