//! Mode-sequence shortcuts: replace the leaves strictly between leaf i and leaf j of a
//! path by fewer ones, along a [`Lead`]: none when i and j are the same leaf (one segment
//! on it from i's entry to j's exit), else through a shorter subsequence of the leaves the
//! path visits between them or along a shortest family sequence of the transition graph
//! (each transition sampled by the planner's generic projection, seeded at the path's own
//! transition, into the path's leaf or a new leaf of the family with a co-parameter near
//! it). Each leaf is planned on from where the new path enters it to where it leaves it;
//! leaf i keeps its entry and leaf j its exit, so the rest of the path stays. Pairs are
//! tried from the first leaf on, each with the farthest leaf first, so one success removes
//! as many mode changes as it can; a pair of leaves that failed is not tried again. Why a
//! shortcut failed (no lead, no transition, no connection on a leaf, budget) is counted.

use super::lead::{Lead, Stop, StopLeaf};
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

    /// Tries pairs of leaves in [`pair_order`], drawing the order again after every cut,
    /// until every pair has failed or the budget is spent; whether it cut anything.
    pub fn run<P: MultiModalProblem + ?Sized>(
        &mut self,
        work: &mut Work<'_, P>,
        segments: &mut Vec<PathSegment>,
    ) -> bool {
        let mut changed = false;
        'order: loop {
            for (i, j) in pair_order(segments) {
                if self.budget == 0 || work.spent_share(SHARE) {
                    return changed;
                }
                let pair = (leaf_id(&segments[i].mode), leaf_id(&segments[j].mode));
                if self.failed.contains(&pair) {
                    continue;
                }
                let Some(lead) = Lead::between(work, segments, i, j) else {
                    work.counts.mode_shortcut_no_lead += 1;
                    continue;
                };
                self.budget -= 1;
                work.counts.mode_shortcut_attempts += 1;
                let span = Span {
                    segments: &segments[..],
                    i,
                    j,
                    lead: &lead,
                };
                match shortcut(work, span) {
                    Ok(replacement) => {
                        segments.splice(i..=j, replacement);
                        work.counts.mode_shortcuts += 1;
                        changed = true;
                        continue 'order;
                    }
                    Err(why) => {
                        why.count(&mut work.counts);
                        self.failed.insert(pair);
                    }
                }
            }
            return changed;
        }
    }
}

/// The pairs of segments `(i, j)`, `j >= i + 2`, in the order they are tried: pairs on the
/// same leaf first, widest first (a back-and-forth visit, removed by planning on one
/// leaf), then the others narrowest first, from the start of the path on. A narrow cut is
/// the likeliest to be possible (a long one asks one grasp or placement to do the work of
/// many), and a failed one costs the least; every cut shortens the path and the order is
/// drawn again, so narrow cuts add up to wide ones.
pub(super) fn pair_order(segments: &[PathSegment]) -> Vec<(usize, usize)> {
    let n = segments.len();
    let mut pairs: Vec<(usize, usize)> = (0..n)
        .flat_map(|i| (i + 2..n).map(move |j| (i, j)))
        .collect();
    pairs.sort_by_key(|&(i, j)| {
        let same = same_leaf(&segments[i].mode, &segments[j].mode);
        let span = j - i;
        (!same, if same { n - span } else { span }, i)
    });
    pairs
}

/// Why a mode shortcut failed (its last try's reason).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Failure {
    /// No transition into the next leaf was found.
    NoTransition,
    /// A leaf could not be planned on between two of the new path's configurations.
    NoConnection,
    /// The work budget ran out before a try.
    Budget,
}

impl Failure {
    /// Counts it in `counts`.
    fn count(self, counts: &mut super::SimplifyCounts) {
        match self {
            Self::NoTransition => counts.mode_shortcut_no_transition += 1,
            Self::NoConnection => counts.mode_shortcut_no_connection += 1,
            Self::Budget => counts.mode_shortcut_out_of_budget += 1,
        }
    }
}

/// Segments `i..=j` of a path and how to replace them.
#[derive(Clone, Copy)]
struct Span<'a> {
    segments: &'a [PathSegment],
    i: usize,
    j: usize,
    lead: &'a Lead,
}

/// The segments that replace segments `i..=j` along the span's lead; why not when no try
/// connected them.
fn shortcut<P: MultiModalProblem + ?Sized>(
    work: &mut Work<'_, P>,
    span: Span<'_>,
) -> Result<Vec<PathSegment>, Failure> {
    let (from, to) = (&span.segments[span.i], &span.segments[span.j]);
    let (Some(entry), Some(exit)) = (from.configurations.first(), to.configurations.last()) else {
        return Err(Failure::NoConnection);
    };
    if *span.lead == Lead::SameLeaf {
        let states = work
            .connect(&from.mode, entry, exit)
            .ok_or(Failure::NoConnection)?;
        return Ok(vec![segment(&from.mode, states)]);
    }
    let mut why = Failure::Budget;
    for attempt in 0..work.config.transitions_per_shortcut {
        if work.spent_share(SHARE) {
            return Err(why);
        }
        let stops = span
            .lead
            .stops(work, span.segments, (span.i, span.j), attempt);
        why = match follow(work, span, &stops) {
            Ok(replacement) => return Ok(replacement),
            Err(why) => why,
        };
    }
    Err(why)
}

/// One try through `stops` (leaf j last): a transition into each, planning on each leaf
/// from where the new path entered it.
fn follow<P: MultiModalProblem + ?Sized>(
    work: &mut Work<'_, P>,
    span: Span<'_>,
    stops: &[Stop],
) -> Result<Vec<PathSegment>, Failure> {
    let Span { segments, i, j, .. } = span;
    let seeds = Seeds {
        attempts: work.config.transition_samples,
        near_probability: work.planner_config.transition_near_probability,
        radius: work.planner_config.transition_near_radius,
    };
    let (Some(entry), Some(exit)) = (
        segments[i].configurations.first(),
        segments[j].configurations.last(),
    ) else {
        return Err(Failure::NoConnection);
    };
    let mut mode = segments[i].mode.clone();
    let mut q = entry.clone();
    let mut out = Vec::with_capacity(stops.len() + 1);
    // A transition into the next stop's leaf found while choosing this one's (see `enter`).
    let mut ahead: Option<Vec<f64>> = None;
    for k in 0..stops.len() {
        let (next_q, next_mode) = match ahead.take() {
            Some(t) => (t, segments[stops[k].at].mode.clone()),
            None => {
                let entered = enter(work, segments, stops, k, &mode, seeds)?;
                ahead = entered.ahead;
                (entered.q, entered.mode)
            }
        };
        let states = work
            .connect(&mode, &q, &next_q)
            .ok_or(Failure::NoConnection)?;
        out.push(segment(&mode, states));
        mode = next_mode;
        q = next_q;
    }
    let last = work.connect(&mode, &q, exit).ok_or(Failure::NoConnection)?;
    out.push(segment(&mode, last));
    Ok(out)
}

/// A transition into a stop's leaf (see [`enter`]).
struct Entered {
    /// Its configuration.
    q: Vec<f64>,
    /// The stop's leaf.
    mode: Mode,
    /// A transition from that leaf into the next stop's, when one was found on the way.
    ahead: Option<Vec<f64>>,
}

/// The transition from the leaf of `mode` into stop `k`'s leaf: its configuration, the
/// leaf's mode and, for a [`StopLeaf::Free`] stop followed by a path's own leaf, a
/// transition from the new leaf into that one. Such a stop's co-parameter is drawn
/// backward: a transition from the next leaf into the stop's family, anywhere in its box,
/// fixes a leaf that the next step can leave by (a grasp the rod can be placed with where
/// the path places it), and the forward transition then aims at that leaf.
fn enter<P: MultiModalProblem + ?Sized>(
    work: &mut Work<'_, P>,
    segments: &[PathSegment],
    stops: &[Stop],
    k: usize,
    mode: &Mode,
    seeds: Seeds,
) -> Result<Entered, Failure> {
    let stop = stops[k];
    let seg = &segments[stop.at];
    let near = seg.configurations.first().ok_or(Failure::NoConnection)?;
    let window = match stop.leaf {
        StopLeaf::Own => {
            let t = work
                .transition_to_leaf(mode, &seg.mode, near, seeds)
                .ok_or(Failure::NoTransition)?;
            return Ok(Entered {
                q: t,
                mode: seg.mode.clone(),
                ahead: None,
            });
        }
        StopLeaf::Near => work.config.lead_theta_window,
        StopLeaf::Free => 1.0,
    };
    let next = stops
        .get(k + 1)
        .filter(|n| stop.leaf == StopLeaf::Free && n.leaf == StopLeaf::Own)
        .map(|n| &segments[n.at]);
    if let Some(next) = next {
        let back_near = next.configurations.first().ok_or(Failure::NoConnection)?;
        let theta = theta_near(work, stop.family, back_near, window);
        let back = work
            .transition(&next.mode, stop.family, theta, back_near, seeds)
            .ok_or(Failure::NoTransition)?;
        let t = work
            .transition_to_leaf(mode, &back.mode, near, seeds)
            .ok_or(Failure::NoTransition)?;
        return Ok(Entered {
            q: t,
            mode: back.mode,
            ahead: Some(back.q),
        });
    }
    let theta = theta_near(work, stop.family, near, window);
    let t = work
        .transition(mode, stop.family, theta, near, seeds)
        .ok_or(Failure::NoTransition)?;
    Ok(Entered {
        q: t.q,
        mode: t.mode,
        ahead: None,
    })
}

/// Co-parameters of `family` within `w` of its co-parameter at `near` (clipped to
/// [0, 1]; 1 is the family's whole box): leaves of the new family close to where the path
/// went, or anywhere.
fn theta_near<P: MultiModalProblem + ?Sized>(
    work: &Work<'_, P>,
    family: FamilyId,
    near: &[f64],
    w: f64,
) -> ThetaSource {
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
