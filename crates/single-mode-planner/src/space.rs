//! [`Space`]: the ambient configuration space of a leaf — its box, its (weighted
//! Euclidean) distance and straight-line interpolation — and its [`Metric`], the one
//! definition of the distance that the space and the [`KdTree`](crate::KdTree) share.
//! Continuous coordinates ([`CoordinateKind::Continuous`], angles on the circle) are
//! measured and interpolated the short way round; every other coordinate (revolute angles
//! included: their joints cannot pass their limits) is a plain difference.

use constraint_manifold::{Bounds, CoordinateKind, circle_distance, short_way};
use std::f64::consts::PI;
use thiserror::Error;

/// Why a [`Space`] cannot be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpaceError {
    /// The weights do not have one entry per coordinate.
    #[error("{weights} distance weights for a {dim}-dimensional space")]
    WeightCount {
        /// Entries given.
        weights: usize,
        /// Dimension of the bounds.
        dim: usize,
    },
    /// A weight is not finite and strictly positive.
    #[error("distance weight {index} must be finite and > 0, got {value}")]
    BadWeight {
        /// The coordinate.
        index: usize,
        /// Its weight.
        value: f64,
    },
}

/// The distance `d(a, b) = sqrt(sum_i w_i d_i(a_i, b_i)^2)`, with `d_i = a_i - b_i` for a
/// linear coordinate and the angle between them on the circle (at most pi) for a
/// continuous one; all weights 1 by default.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Metric {
    weights: Option<Vec<f64>>,
    /// Per coordinate, whether it is continuous; `None` when none is.
    circles: Option<Vec<bool>>,
}

impl Metric {
    /// The metric of `bounds` (its continuous coordinates wrap) with optional weights.
    pub fn of(bounds: &Bounds, weights: Option<Vec<f64>>) -> Self {
        let circles = bounds.has_continuous().then(|| {
            (0..bounds.dim())
                .map(|i| bounds.kind(i) == CoordinateKind::Continuous)
                .collect()
        });
        Self { weights, circles }
    }

    /// The plain weighted Euclidean metric (no coordinate wraps).
    pub fn weighted(weights: Option<&[f64]>) -> Self {
        Self {
            weights: weights.map(<[f64]>::to_vec),
            circles: None,
        }
    }

    /// The distance weights, `None` when all are 1.
    pub fn weights(&self) -> Option<&[f64]> {
        self.weights.as_deref()
    }

    /// Whether coordinate `axis` is continuous (measured on the circle).
    #[inline]
    pub fn is_circle(&self, axis: usize) -> bool {
        self.circles
            .as_ref()
            .is_some_and(|c| c.get(axis).copied().unwrap_or(false))
    }

    /// The weight of coordinate `axis` (1 without weights).
    #[inline]
    pub(crate) fn axis_weight(&self, axis: usize) -> f64 {
        self.weights.as_ref().map_or(1.0, |w| w[axis])
    }

    /// Squared distance between `a` and `b` (same length assumed). Without continuous
    /// coordinates exactly `sum_i w_i (a_i - b_i)^2`, term by term in order.
    #[inline]
    pub fn distance_sq(&self, a: &[f64], b: &[f64]) -> f64 {
        let Some(circles) = &self.circles else {
            return weighted_distance_sq(a, b, self.weights.as_deref());
        };
        let mut sum = 0.0;
        for (i, ((x, y), c)) in a.iter().zip(b).zip(circles).enumerate() {
            let d = if *c { circle_distance(*x, *y) } else { x - y };
            sum += self.axis_weight(i) * d * d;
        }
        sum
    }

    /// Squared weighted distance from `x` to the nearest value in `[lo, hi]` along
    /// coordinate `axis` (0 inside): on the circle for a continuous coordinate, where the
    /// nearest point of an arc outside it is one of its ends. Never more than the term
    /// [`distance_sq`](Self::distance_sq) gives for any value in `[lo, hi]`, so a k-d tree
    /// pruning by it stays exact.
    #[inline]
    pub(crate) fn interval_sq(&self, axis: usize, x: f64, lo: f64, hi: f64) -> f64 {
        let off = if x < lo {
            lo - x
        } else if x > hi {
            x - hi
        } else {
            0.0
        };
        if off == 0.0 || !self.is_circle(axis) {
            return self.axis_weight(axis) * off * off;
        }
        if hi - lo >= 2.0 * PI {
            return 0.0;
        }
        // x a whole number of turns from a point of the arc: on it.
        let turns = ((0.5 * (lo + hi) - x) / (2.0 * PI)).round();
        let y = x + turns * 2.0 * PI;
        if lo <= y && y <= hi {
            return 0.0;
        }
        let d = circle_distance(x, lo).min(circle_distance(x, hi));
        self.axis_weight(axis) * d * d
    }
}

/// The ambient space of a leaf: a box and its [`Metric`] (weighted Euclidean, continuous
/// coordinates on the circle).
#[derive(Debug, Clone, PartialEq)]
pub struct Space {
    bounds: Bounds,
    metric: Metric,
}

impl Space {
    /// The space of `bounds` with the plain Euclidean distance (continuous coordinates
    /// on the circle).
    pub fn new(bounds: Bounds) -> Self {
        Self {
            metric: Metric::of(&bounds, None),
            bounds,
        }
    }

    /// The space of `bounds` with per-coordinate distance weights (each finite and > 0).
    pub fn with_weights(bounds: Bounds, weights: Vec<f64>) -> Result<Self, SpaceError> {
        if weights.len() != bounds.dim() {
            return Err(SpaceError::WeightCount {
                weights: weights.len(),
                dim: bounds.dim(),
            });
        }
        if let Some((index, &value)) = weights
            .iter()
            .enumerate()
            .find(|(_, w)| !(w.is_finite() && **w > 0.0))
        {
            return Err(SpaceError::BadWeight { index, value });
        }
        let unit = weights.iter().all(|&w| w == 1.0);
        Ok(Self {
            metric: Metric::of(&bounds, (!unit).then_some(weights)),
            bounds,
        })
    }

    /// Number of coordinates.
    pub fn dim(&self) -> usize {
        self.bounds.dim()
    }

    /// The box.
    pub fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    /// The distance weights, `None` when all are 1.
    pub fn weights(&self) -> Option<&[f64]> {
        self.metric.weights()
    }

    /// The distance.
    pub fn metric(&self) -> &Metric {
        &self.metric
    }

    /// Whether `q` lies in the box.
    pub fn contains(&self, q: &[f64]) -> bool {
        self.bounds.contains(q)
    }

    /// Squared distance between `a` and `b` (same length assumed).
    #[inline]
    pub fn distance_sq(&self, a: &[f64], b: &[f64]) -> f64 {
        self.metric.distance_sq(a, b)
    }

    /// Distance between `a` and `b`.
    #[inline]
    pub fn distance(&self, a: &[f64], b: &[f64]) -> f64 {
        self.distance_sq(a, b).sqrt()
    }

    /// Writes `a + t (b - a)` into `out` (straight line in the ambient space); a
    /// continuous coordinate moves the short way round and is wrapped into its turn.
    #[inline]
    pub fn interpolate(&self, a: &[f64], b: &[f64], t: f64, out: &mut [f64]) {
        let Some(circles) = &self.metric.circles else {
            for ((o, x), y) in out.iter_mut().zip(a).zip(b) {
                *o = x + t * (y - x);
            }
            return;
        };
        for (((o, x), y), c) in out.iter_mut().zip(a).zip(b).zip(circles) {
            *o = if *c {
                x + t * short_way(*x, *y)
            } else {
                x + t * (y - x)
            };
        }
        self.bounds.wrap_continuous(out);
    }

    /// Writes interior point `i` of `pieces` of the straight segment from `a` to `b` (the
    /// point `i / pieces` of the way from `a`) into `out`; see [`SegmentPoints`].
    #[inline]
    pub fn segment_point(&self, segment: &SegmentPoints<'_>, i: usize, out: &mut [f64]) {
        let (lo, hi, s) = segment.from_lower(i);
        self.interpolate(lo, hi, s, out);
    }

    /// Length of the box's diagonal under this distance (OMPL's "maximum extent"); a
    /// continuous coordinate contributes half a turn, the farthest two angles can be.
    pub fn extent(&self) -> f64 {
        let (lo, hi) = (self.bounds.lower(), self.bounds.upper());
        if self.metric.circles.is_none() {
            return self.distance(lo, hi);
        }
        (0..self.dim())
            .map(|i| {
                let d = if self.metric.is_circle(i) {
                    PI
                } else {
                    hi[i] - lo[i]
                };
                self.metric.axis_weight(i) * d * d
            })
            .sum::<f64>()
            .sqrt()
    }
}

/// `sum_i w_i (a_i - b_i)^2` (all `w_i = 1` for `None`): the squared distance of a
/// [`Metric`] without continuous coordinates.
#[inline]
fn weighted_distance_sq(a: &[f64], b: &[f64], weights: Option<&[f64]>) -> f64 {
    match weights {
        None => a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum(),
        Some(w) => a
            .iter()
            .zip(b)
            .zip(w)
            .map(|((x, y), w)| w * (x - y) * (x - y))
            .sum(),
    }
}

/// The check points of a straight segment `a`-`b` cut into `pieces` equal pieces, computed
/// the same way whichever way the segment is walked: every point is interpolated from the
/// lexicographically smaller endpoint (coordinates compared in order, the first that
/// differs decides; on equality `a`), as `lo + s (hi - lo)` with `s = j / pieces`. Walking
/// `a -> b` or `b -> a` therefore checks bit-identical points (in opposite orders), so a
/// roadmap edge traversed backwards passes or fails exactly as forwards.
#[derive(Debug, Clone, Copy)]
pub struct SegmentPoints<'a> {
    lo: &'a [f64],
    hi: &'a [f64],
    /// Whether `b` is the smaller endpoint (the walk runs from `hi` to `lo`).
    reversed: bool,
    pieces: usize,
}

impl<'a> SegmentPoints<'a> {
    /// The segment from `a` to `b` in `pieces` pieces (its interior points are `1..pieces`).
    pub fn new(a: &'a [f64], b: &'a [f64], pieces: usize) -> Self {
        let reversed = lexicographically_less(b, a);
        let (lo, hi) = if reversed { (b, a) } else { (a, b) };
        Self {
            lo,
            hi,
            reversed,
            pieces,
        }
    }

    /// Number of pieces.
    pub fn pieces(&self) -> usize {
        self.pieces
    }

    /// The fraction of the way from `a` of interior point `i` (`i / pieces`).
    pub fn fraction(&self, i: usize) -> f64 {
        i as f64 / self.pieces as f64
    }

    /// (smaller endpoint, larger endpoint, fraction from the smaller) of interior point `i`
    /// counted from `a`.
    #[inline]
    pub fn from_lower(&self, i: usize) -> (&'a [f64], &'a [f64], f64) {
        let j = if self.reversed { self.pieces - i } else { i };
        (self.lo, self.hi, j as f64 / self.pieces as f64)
    }
}

/// Whether `a` comes strictly before `b`, coordinate by coordinate (the first coordinate
/// where one is smaller decides; incomparable or equal coordinates pass to the next).
fn lexicographically_less(a: &[f64], b: &[f64]) -> bool {
    for (x, y) in a.iter().zip(b) {
        if x < y {
            return true;
        }
        if y < x {
            return false;
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_interpolation_and_weights() {
        let s = Space::new(Bounds::cube(2, -1.0, 1.0).unwrap());
        assert!((s.distance(&[0.0, 0.0], &[3.0, 4.0]) - 5.0).abs() < 1e-12);
        let mut m = [0.0; 2];
        s.interpolate(&[0.0, 0.0], &[2.0, 4.0], 0.25, &mut m);
        assert_eq!(m, [0.5, 1.0]);
        assert!((s.extent() - 8f64.sqrt()).abs() < 1e-12);
        let w = Space::with_weights(Bounds::cube(2, -1.0, 1.0).unwrap(), vec![4.0, 1.0]).unwrap();
        assert!((w.distance(&[0.0, 0.0], &[1.0, 0.0]) - 2.0).abs() < 1e-12);
        assert!(Space::with_weights(Bounds::cube(2, -1.0, 1.0).unwrap(), vec![1.0]).is_err());
        assert!(Space::with_weights(Bounds::cube(2, -1.0, 1.0).unwrap(), vec![1.0, 0.0]).is_err());
        let unit =
            Space::with_weights(Bounds::cube(2, -1.0, 1.0).unwrap(), vec![1.0, 1.0]).unwrap();
        assert!(unit.weights().is_none());
    }

    #[test]
    fn segment_points_start_from_the_lexicographically_smaller_end() {
        let s = Space::new(Bounds::cube(2, -1.0, 1.0).unwrap());
        let (a, b) = ([0.5, -0.25], [0.5, 0.75]);
        let mut m = [0.0; 2];
        // Tie in x: y decides, a is smaller; reversed, b is smaller and the fraction runs
        // from it.
        assert_eq!(SegmentPoints::new(&a, &b, 4).from_lower(1).2, 0.25);
        assert_eq!(SegmentPoints::new(&b, &a, 4).from_lower(1).2, 0.75);
        s.segment_point(&SegmentPoints::new(&b, &a, 4), 1, &mut m);
        assert_eq!(m, [0.5, 0.5]);
        assert_eq!(SegmentPoints::new(&b, &a, 4).fraction(1), 0.25);
        // Equal endpoints (0.0 == -0.0): a is kept.
        let (p, q) = ([0.0, 1.0], [-0.0, 1.0]);
        let seg = SegmentPoints::new(&p, &q, 2);
        assert_eq!(seg.from_lower(1).0[0].to_bits(), 0.0f64.to_bits());
        assert_eq!(seg.pieces(), 2);
    }
}
