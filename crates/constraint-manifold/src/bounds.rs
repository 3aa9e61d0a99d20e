//! [`Bounds`]: the box of admissible configurations (per-coordinate lower and upper limits).

use rand::Rng;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Why a box cannot be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BoundsError {
    /// Lower and upper limits have different lengths.
    #[error("lower bounds have {lower} entries, upper bounds {upper}")]
    LengthMismatch {
        /// Entries in `lower`.
        lower: usize,
        /// Entries in `upper`.
        upper: usize,
    },
    /// A limit is NaN or infinite, or lower > upper.
    #[error("coordinate {index}: bounds [{lower}, {upper}] are not a finite interval")]
    BadInterval {
        /// The coordinate.
        index: usize,
        /// Its lower limit.
        lower: f64,
        /// Its upper limit.
        upper: f64,
    },
}

/// An axis-aligned box [lower, upper] in R^n with finite limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawBounds", into = "RawBounds")]
pub struct Bounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl TryFrom<RawBounds> for Bounds {
    type Error = BoundsError;
    fn try_from(r: RawBounds) -> Result<Self, BoundsError> {
        Bounds::new(r.lower, r.upper)
    }
}

impl From<Bounds> for RawBounds {
    fn from(b: Bounds) -> Self {
        RawBounds {
            lower: b.lower,
            upper: b.upper,
        }
    }
}

impl Bounds {
    /// The box [lower, upper]; every interval must be finite with lower <= upper.
    pub fn new(lower: Vec<f64>, upper: Vec<f64>) -> Result<Self, BoundsError> {
        if lower.len() != upper.len() {
            return Err(BoundsError::LengthMismatch {
                lower: lower.len(),
                upper: upper.len(),
            });
        }
        for (index, (&l, &u)) in lower.iter().zip(&upper).enumerate() {
            if !(l.is_finite() && u.is_finite() && l <= u) {
                return Err(BoundsError::BadInterval {
                    index,
                    lower: l,
                    upper: u,
                });
            }
        }
        Ok(Self { lower, upper })
    }

    /// The cube [lo, hi]^n.
    pub fn cube(n: usize, lo: f64, hi: f64) -> Result<Self, BoundsError> {
        Self::new(vec![lo; n], vec![hi; n])
    }

    /// Number of coordinates.
    pub fn dim(&self) -> usize {
        self.lower.len()
    }

    /// Lower limits.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }

    /// Upper limits.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// Whether q has the right length and lies in the box (limits included).
    pub fn contains(&self, q: &[f64]) -> bool {
        q.len() == self.dim()
            && q.iter()
                .zip(self.lower.iter().zip(&self.upper))
                .all(|(x, (l, u))| *x >= *l && *x <= *u)
    }

    /// Writes a uniform sample of the box into `out` (length n).
    pub fn sample_uniform<R: Rng + ?Sized>(&self, rng: &mut R, out: &mut [f64]) {
        for ((o, l), u) in out.iter_mut().zip(&self.lower).zip(&self.upper) {
            *o = sample_interval(rng, *l, *u);
        }
    }

    /// Writes a uniform sample of the box of half-width `radius` around `center`, clipped
    /// to these bounds, into `out`.
    pub fn sample_near<R: Rng + ?Sized>(
        &self,
        rng: &mut R,
        center: &[f64],
        radius: f64,
        out: &mut [f64],
    ) {
        for (i, o) in out.iter_mut().enumerate() {
            let l = (center[i] - radius).max(self.lower[i]);
            let u = (center[i] + radius).min(self.upper[i]);
            *o = if l < u {
                sample_interval(rng, l, u)
            } else {
                center[i].clamp(self.lower[i], self.upper[i])
            };
        }
    }
}

/// A uniform draw from [`l`, `u`]; `l` itself when the interval is a point or empty (or
/// NaN).
///
/// For every interval whose width fits an `f64` this is exactly
/// `rng.random_range(l..=u)` (same bits, same RNG use). An interval too wide for that
/// (e.g. `[-1e308, 1e308]`, where `u - l` overflows) is drawn as the blend
/// `l (1 - t) + u t` of one `t` in [0, 1) instead of panicking, and an infinite end gives
/// the point of the interval nearest 0: every input returns a number in the interval.
pub fn sample_interval<R: Rng + ?Sized>(rng: &mut R, l: f64, u: f64) -> f64 {
    if l.partial_cmp(&u) != Some(std::cmp::Ordering::Less) {
        return l;
    }
    // rand's inclusive float range scales by (u - l) / (1 - eps) and refuses an infinite scale.
    let scale = (u - l) / (1.0 - f64::EPSILON);
    if scale.is_finite() {
        return rng.random_range(l..=u);
    }
    if !(l.is_finite() && u.is_finite()) {
        return 0.0f64.clamp(l, u);
    }
    let t: f64 = rng.random();
    (l * (1.0 - t) + u * t).clamp(l, u)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn rejects_bad_boxes() {
        assert!(Bounds::new(vec![0.0], vec![1.0, 2.0]).is_err());
        assert!(Bounds::new(vec![1.0], vec![0.0]).is_err());
        assert!(Bounds::new(vec![f64::NAN], vec![0.0]).is_err());
        assert!(Bounds::cube(3, -1.0, f64::INFINITY).is_err());
    }

    #[test]
    fn samples_stay_inside() {
        let b = Bounds::new(vec![-1.0, 0.0, 2.0], vec![1.0, 0.0, 3.0]).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let mut q = [0.0; 3];
        for _ in 0..1000 {
            b.sample_uniform(&mut rng, &mut q);
            assert!(b.contains(&q));
            b.sample_near(&mut rng, &[0.9, 0.0, 2.1], 0.5, &mut q);
            assert!(b.contains(&q));
            assert!((q[0] - 0.9).abs() <= 0.5);
        }
        assert!(!b.contains(&[0.0, 0.0]));
    }

    #[test]
    fn huge_joint_limits_do_not_panic() {
        // u - l overflows to infinity: rand's uniform range would panic on it.
        let b = Bounds::new(vec![-1e308, 0.0], vec![1e308, f64::MAX]).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let mut q = [0.0; 2];
        for _ in 0..100 {
            b.sample_uniform(&mut rng, &mut q);
            assert!(b.contains(&q), "{q:?}");
            b.sample_near(&mut rng, &[0.0, 1.0], f64::MAX, &mut q);
            assert!(b.contains(&q), "{q:?}");
        }
        let x = sample_interval(&mut rng, f64::NEG_INFINITY, f64::INFINITY);
        assert_eq!(x, 0.0);
        assert_eq!(sample_interval(&mut rng, 2.0, f64::INFINITY), 2.0);
        assert!(sample_interval(&mut rng, f64::NAN, 1.0).is_nan());
    }

    #[test]
    fn ordinary_intervals_draw_what_rand_draws() {
        let mut a = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut b = a.clone();
        for (l, u) in [(-1.0, 1.0), (0.0, 1e-9), (-3.5, 1e300), (5.0, 5.0)] {
            let want = if l < u { b.random_range(l..=u) } else { l };
            assert_eq!(sample_interval(&mut a, l, u).to_bits(), want.to_bits());
        }
    }

    #[test]
    fn serde_validates() {
        let b: Result<Bounds, _> = serde_json::from_str(r#"{"lower":[1.0],"upper":[0.0]}"#);
        assert!(b.is_err());
    }
}
