//! Transition relocation: a transition configuration moves along the intersection of its
//! two leaves when the two adjacent stretches get shorter. Seeds are drawn near the
//! midpoint of the stretch's ends (where a straight path would cross) and near the
//! transition itself, in turn, and projected onto both leaves by the planner's transition
//! sampling; each end of the stretch is joined to the new transition by the discrete
//! geodesic on its leaf. A segment with a single configuration (two transitions at one
//! configuration) is left alone, so moving one transition never moves another.

use super::work::{Seeds, Work};
use crate::mode::PathSegment;
use crate::problem::MultiModalProblem;

/// One pass over the transitions; whether any moved.
pub(super) fn run<P: MultiModalProblem + ?Sized>(
    work: &mut Work<'_, P>,
    segments: &mut [PathSegment],
) -> bool {
    let mut changed = false;
    for k in 1..segments.len() {
        for sample in 0..work.config.relocation_samples {
            if work.spent() {
                return changed;
            }
            let (before, after) = segments.split_at_mut(k);
            let (left, right) = (&mut before[k - 1], &mut after[0]);
            if left.configurations.len() < 2 || right.configurations.len() < 2 {
                break;
            }
            work.counts.relocation_attempts += 1;
            if try_relocate(work, left, right, sample % 2 == 0) {
                work.counts.relocations += 1;
                changed = true;
            }
        }
    }
    changed
}

/// Moves the transition between `left` and `right` (both with two configurations or
/// more) when a new one shortens the stretch of up to `relocation_window` configurations
/// on each side; seeds near the stretch's midpoint (`toward_chord`) or the transition.
fn try_relocate<P: MultiModalProblem + ?Sized>(
    work: &mut Work<'_, P>,
    left: &mut PathSegment,
    right: &mut PathSegment,
    toward_chord: bool,
) -> bool {
    let w = work.config.relocation_window.max(1);
    let ia = left.configurations.len().saturating_sub(1 + w);
    let ib = w.min(right.configurations.len() - 1);
    let a = left.configurations[ia].clone();
    let b = right.configurations[ib].clone();
    let old = work.length(&left.configurations[ia..]) + work.length(&right.configurations[..=ib]);
    let near: Vec<f64> = if toward_chord {
        a.iter().zip(&b).map(|(x, y)| 0.5 * (x + y)).collect()
    } else {
        right.configurations[0].clone()
    };
    let seeds = Seeds {
        attempts: 1,
        near_probability: 1.0,
        radius: work.config.relocation_radius,
    };
    let Some(t) = work.transition_to_leaf(&left.mode, &right.mode, &near, seeds) else {
        return false;
    };
    let Some(first) = work.geodesic(&left.mode, &a, &t) else {
        return false;
    };
    let Some(second) = work.geodesic(&right.mode, &t, &b) else {
        return false;
    };
    let shorter = work.length(&first) + work.length(&second) < old;
    if !shorter {
        return false;
    }
    left.configurations.splice(ia.., first);
    right.configurations.splice(..=ib, second);
    true
}
