//! [`MotionValidator`]: the seam that decides whether the motion between two consecutive
//! states of a walk is valid (OMPL's `MotionValidator`), and its default
//! [`DiscreteMotionValidator`], which checks the straight segment at discrete points.

use crate::space::{SegmentPoints, Space};
use crate::stats::WorkCounters;
use crate::validity::StateValidity;

/// The straight motion between two consecutive states of a walk, and the spacing its check
/// must respect.
#[derive(Debug, Clone, Copy)]
pub struct Motion<'a> {
    /// The state the motion leaves (already checked by the caller).
    pub from: &'a [f64],
    /// The state the motion reaches (already checked by the caller).
    pub to: &'a [f64],
    /// The distance between `from` and `to` in the space's metric.
    pub length: f64,
    /// Largest spacing allowed between checked points (the geodesic's `resolution`).
    pub resolution: f64,
}

/// One motion to check, with what checking it needs: the state validity, the space and the
/// query's work counters (every validity call is counted in `work.validity_checks`).
pub struct MotionCheck<'a, V: ?Sized> {
    /// The state validity the motion must satisfy.
    pub validity: &'a V,
    /// The ambient space (interpolation).
    pub space: &'a Space,
    /// The motion.
    pub motion: Motion<'a>,
    /// Where the validity calls are counted.
    pub work: &'a mut WorkCounters,
}

/// Decides whether a [`Motion`] between two good states is valid. The endpoints are the
/// caller's to check; an implementation checks what lies between them and counts every
/// validity call it makes in the check's `work.validity_checks`, so that work counts stay
/// honest.
///
/// Implementations must be symmetric (`a -> b` valid exactly when `b -> a` is), because
/// roadmap edges are traversed both ways without being checked again.
pub trait MotionValidator {
    /// Whether the interior of `check.motion` is valid under `check.validity`.
    fn check_motion<V: StateValidity + ?Sized>(&mut self, check: MotionCheck<'_, V>) -> bool;
}

/// The default [`MotionValidator`]: the interior points of the straight segment, spaced at
/// most `resolution` apart (`m = ceil(length / resolution)` pieces, points `1..m`), each
/// checked with the state validity. The points are those of [`SegmentPoints`]
/// (interpolated from the lexicographically smaller endpoint), so a segment and its
/// reverse check bit-identical points; they are visited from `from`, and the check stops
/// at the first invalid one.
#[derive(Debug, Clone, Default)]
pub struct DiscreteMotionValidator {
    /// Scratch state for the interpolated points (reused: checks do not allocate).
    point: Vec<f64>,
}

impl DiscreteMotionValidator {
    /// A validator with empty scratch space.
    pub fn new() -> Self {
        Self::default()
    }
}

impl MotionValidator for DiscreteMotionValidator {
    #[inline]
    fn check_motion<V: StateValidity + ?Sized>(&mut self, check: MotionCheck<'_, V>) -> bool {
        let MotionCheck {
            validity,
            space,
            motion,
            work,
        } = check;
        let pieces = (motion.length / motion.resolution).ceil();
        if !(pieces > 1.0) {
            return true;
        }
        let pieces = pieces.min(1e6) as usize;
        self.point.resize(motion.from.len(), 0.0);
        let segment = SegmentPoints::new(motion.from, motion.to, pieces);
        for i in 1..pieces {
            space.segment_point(&segment, i, &mut self.point);
            work.validity_checks += 1;
            if !validity.is_valid(&self.point) {
                return false;
            }
        }
        true
    }
}
