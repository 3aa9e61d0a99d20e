//! Within-leaf shortcuts: the discrete geodesic between two configurations of a segment
//! replaces the stretch between them when it is shorter (the constrained analogue of
//! OMPL's `shortcutPath`). Each segment is first tried end to end; then random pairs of
//! configurations, segments chosen in proportion to their configurations, half of them
//! anywhere in the segment and half within a short span (OMPL's vertex reduction), only in
//! segments that did not just become one geodesic end to end (a stretch of a geodesic is
//! the geodesic of its ends: nothing to gain there but rounding). A shortcut is taken only
//! when it saves at least [`MIN_GAIN`] of its stretch. The ends of every segment (the
//! transitions, the start, the goal) never move.

use super::work::Work;
use crate::mode::PathSegment;
use crate::problem::MultiModalProblem;
use rand::Rng;

/// Longest span of a vertex-reduction pair, in configurations.
const REDUCTION_SPAN: usize = 8;

/// Share of a stretch's length a shortcut must save to be taken: less is rounding (a
/// geodesic walked again between two of its own states), and would only buy another round.
const MIN_GAIN: f64 = 1e-4;

/// One pass over the path; whether any stretch got shorter.
pub(super) fn run<P: MultiModalProblem + ?Sized>(
    work: &mut Work<'_, P>,
    segments: &mut [PathSegment],
) -> bool {
    let mut changed = false;
    // Whether random shortcuts may still gain in each segment (not one geodesic now).
    let mut open = vec![true; segments.len()];
    for (seg, open) in segments.iter_mut().zip(&mut open) {
        let n = seg.configurations.len();
        if n >= 3 && !work.spent() {
            let taken = try_shortcut(work, seg, 0, n - 1);
            changed |= taken;
            *open = !taken;
        }
    }
    for k in 0..work.config.leaf_shortcut_attempts {
        if work.spent() {
            break;
        }
        let Some((s, a, b)) = pick(work, segments, &open, k % 2 == 1) else {
            break;
        };
        changed |= try_shortcut(work, &mut segments[s], a, b);
    }
    changed
}

/// A random (segment, a, b) with `b >= a + 2`: an `open` segment in proportion to its
/// configurations, the pair anywhere in it or (`short`) at most [`REDUCTION_SPAN`] apart.
/// `None` when no open segment has three configurations.
fn pick<P: MultiModalProblem + ?Sized>(
    work: &mut Work<'_, P>,
    segments: &[PathSegment],
    open: &[bool],
    short: bool,
) -> Option<(usize, usize, usize)> {
    let room = |(s, open): (&PathSegment, &bool)| {
        if *open {
            s.configurations.len().saturating_sub(2)
        } else {
            0
        }
    };
    let total: usize = segments.iter().zip(open).map(room).sum();
    if total == 0 {
        return None;
    }
    let mut r = work.rng.random_range(0..total);
    let s = segments.iter().zip(open).position(|seg| {
        let here = room(seg);
        if r < here {
            true
        } else {
            r -= here;
            false
        }
    })?;
    let n = segments[s].configurations.len();
    let (a, b) = if short {
        let a = work.rng.random_range(0..n - 2);
        let span = work
            .rng
            .random_range(2..=REDUCTION_SPAN.min(n - 1 - a).max(2));
        (a, (a + span).min(n - 1))
    } else {
        let a = work.rng.random_range(0..n - 2);
        (a, work.rng.random_range(a + 2..n))
    };
    Some((s, a, b))
}

/// Replaces configurations `a..=b` of `seg` by the geodesic between the two when it is
/// strictly shorter; whether it did.
fn try_shortcut<P: MultiModalProblem + ?Sized>(
    work: &mut Work<'_, P>,
    seg: &mut PathSegment,
    a: usize,
    b: usize,
) -> bool {
    work.counts.leaf_shortcut_attempts += 1;
    let old = work.length(&seg.configurations[a..=b]);
    let (from, to) = (seg.configurations[a].clone(), seg.configurations[b].clone());
    let Some(states) = work.geodesic(&seg.mode, &from, &to) else {
        return false;
    };
    // False for NaN too: only a stretch shorter by MIN_GAIN is taken.
    let shorter = work.length(&states) < old * (1.0 - MIN_GAIN);
    if !shorter {
        return false;
    }
    seg.configurations.splice(a..=b, states);
    work.counts.leaf_shortcuts += 1;
    true
}
