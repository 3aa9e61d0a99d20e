//! Edge rules: transition-graph edges computed from a scene's geometry instead of listed.
//!
//! - `bars_within_reach`: between `grasp_bar` families of *different* end-effectors whose
//!   bars are at most `bar_reach` apart (closest distance between the segments; a bar with
//!   itself is at distance 0, so one hand can join the other on the same bar), and from every
//!   `grasp_bar` family whose bar is at most `box_reach` from an `in_box` family's box into
//!   that family. Never from a family to itself, never between two families of the same
//!   end-effector. The reach is one pair of numbers for every end-effector, or one number
//!   per end-effector ([`ReachLimits`]). The rule is written once for both dimensions:
//!   [`Reach`] supplies the segment-segment and segment-box distances of the scene's space.
//! - `pick_place_handoff`: for each object, every `on_surface` family to every `held` family
//!   and back (pick and place), and between `held` families of different end-effectors
//!   (handoff).

use crate::geometry::{Aabb, Vec2, segment_box_distance, segment_segment_distance};

/// The names of the known edge rules.
pub const EDGE_RULES: &[&str] = &["bars_within_reach", "pick_place_handoff"];

/// What the rules need to know about a family: bars as segments of points `P`, boxes as
/// `B` (planar scenes: [`Vec2`] and [`Aabb`]; 3-D scenes: three coordinates and a pair of
/// corners).
#[derive(Debug, Clone)]
pub(crate) enum RuleInfo<P = Vec2, B = Aabb> {
    /// End-effector index and bar segment.
    Bar { ee: usize, from: P, to: P },
    /// The box.
    Box(B),
    /// Object body on a surface.
    Surface { object: usize },
    /// End-effector index holding object body.
    Held { ee: usize, object: usize },
}

/// The distances `bars_within_reach` measures, in the space of a scene.
pub(crate) struct Reach<P, B> {
    /// Closest distance between two segments.
    pub(crate) segments: fn(P, P, P, P) -> f64,
    /// Closest distance between a segment and a box.
    pub(crate) segment_box: fn(P, P, &B) -> f64,
}

/// The planar distances.
pub(crate) const PLANAR: Reach<Vec2, Aabb> = Reach {
    segments: segment_segment_distance,
    segment_box: segment_box_distance,
};

/// How far `bars_within_reach` reaches.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum ReachLimits {
    /// `bar_reach` between two bars (any two end-effectors) and `box_reach` from a bar to a
    /// box (none: no box edges).
    Shared { bars: f64, boxes: Option<f64> },
    /// The reach of each end-effector, by index: two bars held by end-effectors `a` and `b`
    /// are within reach at the sum of their reaches, a box from a bar held by `a` at `a`'s.
    /// An end-effector without one makes no edges.
    PerEndEffector(Vec<Option<f64>>),
}

impl ReachLimits {
    /// The largest distance between bars held by end-effectors `a` and `b`.
    fn bars(&self, a: usize, b: usize) -> Option<f64> {
        match self {
            ReachLimits::Shared { bars, .. } => Some(*bars),
            ReachLimits::PerEndEffector(r) => {
                Some(r.get(a).copied().flatten()? + r.get(b).copied().flatten()?)
            }
        }
    }

    /// The largest distance between a bar held by end-effector `a` and a box.
    fn boxes(&self, a: usize) -> Option<f64> {
        match self {
            ReachLimits::Shared { boxes, .. } => *boxes,
            ReachLimits::PerEndEffector(r) => r.get(a).copied().flatten(),
        }
    }
}

/// Edges (by family index) of `bars_within_reach`; it stops after `limit + 1` edges (the
/// caller refuses more than `limit`), so a file cannot make it collect millions.
pub(crate) fn bars_within_reach<P: Copy, B>(
    info: &[RuleInfo<P, B>],
    reach: &Reach<P, B>,
    limits: &ReachLimits,
    limit: usize,
) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (a, ia) in info.iter().enumerate() {
        let RuleInfo::Bar {
            ee: ea,
            from: fa,
            to: ta,
        } = ia
        else {
            continue;
        };
        for (b, ib) in info.iter().enumerate() {
            let edge = match ib {
                RuleInfo::Bar {
                    ee: eb,
                    from: fb,
                    to: tb,
                } => {
                    a != b
                        && ea != eb
                        && limits
                            .bars(*ea, *eb)
                            .is_some_and(|r| (reach.segments)(*fa, *ta, *fb, *tb) <= r)
                }
                RuleInfo::Box(bx) => limits
                    .boxes(*ea)
                    .is_some_and(|r| (reach.segment_box)(*fa, *ta, bx) <= r),
                _ => false,
            };
            if edge {
                out.push((a, b));
                if out.len() > limit {
                    return out;
                }
            }
        }
    }
    out
}

/// Edges (by family index) of `pick_place_handoff`; it stops after `limit + 1` edges.
pub(crate) fn pick_place_handoff<P, B>(
    info: &[RuleInfo<P, B>],
    limit: usize,
) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (a, ia) in info.iter().enumerate() {
        for (b, ib) in info.iter().enumerate() {
            let edge = match (ia, ib) {
                (RuleInfo::Surface { object: o1 }, RuleInfo::Held { object: o2, .. })
                | (RuleInfo::Held { object: o1, .. }, RuleInfo::Surface { object: o2 }) => o1 == o2,
                (RuleInfo::Held { ee: e1, object: o1 }, RuleInfo::Held { ee: e2, object: o2 }) => {
                    o1 == o2 && e1 != e2
                }
                _ => false,
            };
            if edge && a != b {
                out.push((a, b));
                if out.len() > limit {
                    return out;
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bar from (0, y) to (1, y) for end-effector `ee`.
    fn bar(ee: usize, y: f64) -> RuleInfo {
        RuleInfo::Bar {
            ee,
            from: [0.0, y],
            to: [1.0, y],
        }
    }

    #[test]
    fn reach_rule() {
        let info = vec![
            bar(0, 0.0),
            bar(1, 0.0),
            bar(0, 2.0),
            bar(1, 2.0),
            RuleInfo::Box(Aabb {
                min: [0.0, 2.5],
                max: [1.0, 3.0],
            }),
        ];
        let shared = |bars, boxes| ReachLimits::Shared { bars, boxes };
        let e = bars_within_reach(&info, &PLANAR, &shared(2.5, Some(1.0)), usize::MAX);
        // Same bar, other hand; other bar, other hand; never same hand.
        assert!(e.contains(&(0, 1)) && e.contains(&(0, 3)) && e.contains(&(3, 0)));
        assert!(!e.contains(&(0, 2)) && !e.contains(&(1, 3)));
        // Into the box from the upper bar only.
        assert!(e.contains(&(2, 4)) && e.contains(&(3, 4)) && !e.contains(&(0, 4)));
        let far = bars_within_reach(&info, &PLANAR, &shared(1.5, None), usize::MAX);
        assert_eq!(
            bars_within_reach(&info, &PLANAR, &shared(2.5, Some(1.0)), 2).len(),
            3
        );
        assert!(!far.contains(&(0, 3)) && !far.iter().any(|&(_, b)| b == 4));
        // Per end-effector: the same edges as the shared reach when the reaches add up to
        // it and each is the box reach...
        let per = |r: Vec<Option<f64>>| ReachLimits::PerEndEffector(r);
        assert_eq!(
            bars_within_reach(
                &info,
                &PLANAR,
                &per(vec![Some(1.25), Some(1.25)]),
                usize::MAX
            ),
            bars_within_reach(&info, &PLANAR, &shared(2.5, Some(1.25)), usize::MAX)
        );
        // ...and a short end-effector 1 reaches neither the far bar nor the box.
        let short = bars_within_reach(&info, &PLANAR, &per(vec![Some(1.5), Some(0.4)]), usize::MAX);
        assert!(short.contains(&(0, 1)) && !short.contains(&(0, 3)));
        assert!(short.contains(&(2, 4)) && !short.contains(&(3, 4)));
        // Without a reach, an end-effector makes no edges.
        let none = bars_within_reach(&info, &PLANAR, &per(vec![Some(9.0), None]), usize::MAX);
        assert!(none.contains(&(0, 4)));
        assert!(
            !none
                .iter()
                .any(|&(a, b)| [1, 3].contains(&a) || [1, 3].contains(&b))
        );
    }

    #[test]
    fn handoff_rule() {
        let info: Vec<RuleInfo> = vec![
            RuleInfo::Surface { object: 5 },
            RuleInfo::Held { ee: 0, object: 5 },
            RuleInfo::Held { ee: 1, object: 5 },
            RuleInfo::Surface { object: 5 },
        ];
        let e = pick_place_handoff(&info, usize::MAX);
        assert_eq!(e.len(), 2 * 4 + 2);
        assert!(!e.contains(&(0, 3)));
    }
}
