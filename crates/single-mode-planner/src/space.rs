//! [`Space`]: the ambient configuration space of a leaf — its box, its (weighted
//! Euclidean) distance and straight-line interpolation.

use constraint_manifold::Bounds;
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

/// The ambient space of a leaf: a box and the distance
/// `d(a, b) = sqrt(sum_i w_i (a_i - b_i)^2)` (all weights 1 by default).
#[derive(Debug, Clone, PartialEq)]
pub struct Space {
    bounds: Bounds,
    weights: Option<Vec<f64>>,
}

impl Space {
    /// The space of `bounds` with the plain Euclidean distance.
    pub fn new(bounds: Bounds) -> Self {
        Self {
            bounds,
            weights: None,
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
            bounds,
            weights: (!unit).then_some(weights),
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
        self.weights.as_deref()
    }

    /// Whether `q` lies in the box.
    pub fn contains(&self, q: &[f64]) -> bool {
        self.bounds.contains(q)
    }

    /// Squared distance between `a` and `b` (same length assumed).
    #[inline]
    pub fn distance_sq(&self, a: &[f64], b: &[f64]) -> f64 {
        weighted_distance_sq(a, b, self.weights.as_deref())
    }

    /// Distance between `a` and `b`.
    #[inline]
    pub fn distance(&self, a: &[f64], b: &[f64]) -> f64 {
        self.distance_sq(a, b).sqrt()
    }

    /// Writes `a + t (b - a)` into `out` (straight line in the ambient space).
    #[inline]
    pub fn interpolate(&self, a: &[f64], b: &[f64], t: f64, out: &mut [f64]) {
        for ((o, x), y) in out.iter_mut().zip(a).zip(b) {
            *o = x + t * (y - x);
        }
    }

    /// Writes interior point `i` of `pieces` of the straight segment from `a` to `b` (the
    /// point `i / pieces` of the way from `a`) into `out`; see [`SegmentPoints`].
    #[inline]
    pub fn segment_point(&self, segment: &SegmentPoints<'_>, i: usize, out: &mut [f64]) {
        let (lo, hi, s) = segment.from_lower(i);
        self.interpolate(lo, hi, s, out);
    }

    /// Length of the box's diagonal under this distance (OMPL's "maximum extent").
    pub fn extent(&self) -> f64 {
        self.distance(self.bounds.lower(), self.bounds.upper())
    }
}

/// `sum_i w_i (a_i - b_i)^2` (all `w_i = 1` for `None`): the squared distance of a
/// [`Space`] and of the [`KdTree`](crate::KdTree), one definition so that both agree bit for
/// bit.
#[inline]
pub(crate) fn weighted_distance_sq(a: &[f64], b: &[f64], weights: Option<&[f64]>) -> f64 {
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
