//! [`check_path`]: re-checks a single-mode path in path order, independently of the
//! geodesic code (it evaluates the constraint and the validity checker itself).

use crate::geodesic::GeodesicConfig;
use crate::space::{SegmentPoints, Space};
use crate::validity::StateValidity;
use constraint_manifold::Constraint;
use thiserror::Error;

/// What [`check_path`] demands of a path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathCheck {
    /// Every state must have ||F(q)|| <= tolerance (default 1e-4).
    pub tolerance: f64,
    /// Consecutive states at most this far apart (default `lambda * delta` = 0.1).
    pub max_step: f64,
    /// Interior points of each straight segment, spaced at most this far apart, must be
    /// valid (default `delta / 2` = 0.025).
    pub resolution: f64,
}

impl Default for PathCheck {
    fn default() -> Self {
        Self::for_geodesic(&GeodesicConfig::default(), 1e-4)
    }
}

impl PathCheck {
    /// The check that paths made with `config` and a projector of `tolerance` pass.
    pub fn for_geodesic(config: &GeodesicConfig, tolerance: f64) -> Self {
        Self {
            tolerance,
            max_step: config.max_step(),
            resolution: config.resolution,
        }
    }
}

/// The first thing wrong with a path, located by state index.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PathViolation {
    /// The path has no states.
    #[error("the path is empty")]
    Empty,
    /// A state has the wrong number of coordinates.
    #[error("state {index} has {found} coordinates, expected {expected}")]
    Dimension {
        /// Index of the state.
        index: usize,
        /// Coordinates expected.
        expected: usize,
        /// Coordinates found.
        found: usize,
    },
    /// A state has a NaN or infinite coordinate.
    #[error("state {index} is not finite")]
    NonFinite {
        /// Index of the state.
        index: usize,
    },
    /// A state is off the manifold.
    #[error("state {index} is off the manifold (residual {residual:.3e})")]
    OffManifold {
        /// Index of the state.
        index: usize,
        /// ||F(q)||.
        residual: f64,
    },
    /// A state is out of bounds.
    #[error("state {index} is out of bounds")]
    OutOfBounds {
        /// Index of the state.
        index: usize,
    },
    /// A state is invalid.
    #[error("state {index} is invalid")]
    Invalid {
        /// Index of the state.
        index: usize,
    },
    /// State `index` is too far from state `index - 1`.
    #[error("step {index} is {length:.4} long, more than the allowed {max:.4}")]
    StepTooLong {
        /// Index of the later state.
        index: usize,
        /// Distance between the two states.
        length: f64,
        /// The allowed maximum.
        max: f64,
    },
    /// The straight segment from state `index - 1` to state `index` is invalid somewhere.
    #[error("segment into state {index} is invalid at fraction {at:.3}")]
    SegmentInvalid {
        /// Index of the later state.
        index: usize,
        /// Fraction along the segment of the invalid point.
        at: f64,
    },
}

/// Checks `path` in path order: every state has the constraint's dimension, is finite, on
/// the manifold within `check.tolerance`, in bounds and valid; consecutive states are at most
/// `check.max_step` apart and the straight segment between them is valid at
/// `check.resolution` (at the points of [`SegmentPoints`](crate::SegmentPoints), the same
/// whichever way the segment runs). Returns the first violation.
pub fn check_path<C, V, P>(
    constraint: &C,
    validity: &V,
    space: &Space,
    check: &PathCheck,
    path: &[P],
) -> Result<(), PathViolation>
where
    C: Constraint + ?Sized,
    V: StateValidity + ?Sized,
    P: AsRef<[f64]>,
{
    if path.is_empty() {
        return Err(PathViolation::Empty);
    }
    let n = constraint.ambient_dim();
    let mut f = vec![0.0; constraint.codim()];
    let mut point = vec![0.0; n];
    for (index, state) in path.iter().enumerate() {
        let q = state.as_ref();
        if q.len() != n || space.dim() != n {
            return Err(PathViolation::Dimension {
                index,
                expected: n,
                found: q.len(),
            });
        }
        if q.iter().any(|x| !x.is_finite()) {
            return Err(PathViolation::NonFinite { index });
        }
        constraint.function(q, &mut f);
        let residual = f.iter().map(|x| x * x).sum::<f64>().sqrt();
        if !(residual <= check.tolerance) {
            return Err(PathViolation::OffManifold { index, residual });
        }
        if !space.contains(q) {
            return Err(PathViolation::OutOfBounds { index });
        }
        if !validity.is_valid(q) {
            return Err(PathViolation::Invalid { index });
        }
        if index == 0 {
            continue;
        }
        let p = path[index - 1].as_ref();
        let length = space.distance(p, q);
        if !(length <= check.max_step) {
            return Err(PathViolation::StepTooLong {
                index,
                length,
                max: check.max_step,
            });
        }
        let pieces = (length / check.resolution).ceil();
        if pieces > 1.0 {
            let pieces = pieces.min(1e6) as usize;
            // Interpolated from the lexicographically smaller endpoint: a reversed path
            // checks bit-identical points.
            let segment = SegmentPoints::new(p, q, pieces);
            for i in 1..pieces {
                space.segment_point(&segment, i, &mut point);
                if !validity.is_valid(&point) {
                    return Err(PathViolation::SegmentInvalid {
                        index,
                        at: segment.fraction(i),
                    });
                }
            }
        }
    }
    Ok(())
}
