//! [`Bounds`]: the box of admissible configurations (per-coordinate lower and upper limits)
//! and what kind of coordinate each one is ([`CoordinateKind`]: a plain number, a revolute
//! joint's angle or a continuous joint's angle on the circle), with the wrapping rules that
//! every user of the box applies the same way.

use rand::Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};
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
    /// The coordinate kinds do not have one entry per coordinate.
    #[error("{kinds} coordinate kinds for {dim} coordinates")]
    KindCount {
        /// Entries given.
        kinds: usize,
        /// Coordinates of the box.
        dim: usize,
    },
    /// A unit-quaternion block does not fit the box or overlaps another.
    #[error(
        "quaternion block at coordinate {start} does not fit {dim} coordinates or overlaps another"
    )]
    BadQuaternion {
        /// The block's first coordinate.
        start: usize,
        /// Coordinates of the box.
        dim: usize,
    },
    /// A continuous coordinate's interval is not one turn `[l, l + 2 pi]`.
    #[error(
        "coordinate {index} is continuous, its bounds [{lower}, {upper}] must span one turn (2 pi)"
    )]
    NotOneTurn {
        /// The coordinate.
        index: usize,
        /// Its lower limit.
        lower: f64,
        /// Its upper limit.
        upper: f64,
    },
}

/// What one coordinate of a configuration is, which decides how it wraps.
///
/// The kinds are the one seam every part of the planner consults: the projection's
/// callers bring revolute angles into their limits by whole turns ([`Bounds::wrap_into`]),
/// and the distance, interpolation, nearest-neighbour search, sampling and the validator
/// treat a continuous coordinate as a point on the circle. A box without revolute or
/// continuous coordinates behaves exactly as a plain box (the same bits).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CoordinateKind {
    /// A plain number (a length, a prismatic joint, a quaternion entry): never wraps.
    #[default]
    Linear,
    /// A revolute joint's angle (radians) within limits: `q` and `q + 2 pi k` are the same
    /// pose, so a configuration found outside the limits (a projection that turned a joint
    /// by whole turns) is brought into them by whole turns when one fits. The joint moves
    /// only within its limits, so distances and motions are the plain ones.
    Revolute,
    /// A continuous joint's angle (radians): a point on the circle. Its bounds span exactly
    /// one turn `[l, l + 2 pi]`; distance and interpolation take the short way round,
    /// values are kept in the bounds by wrapping, and uniform samples cover the turn.
    Continuous,
}

/// The signed difference `b - a` of two angles taken the short way round, in `[-pi, pi]`.
///
/// Symmetric: `short_way(b, a) == -short_way(a, b)` bit for bit.
#[inline]
pub fn short_way(a: f64, b: f64) -> f64 {
    let d = b - a;
    let m = d.abs() % TAU;
    let m = if m > PI { m - TAU } else { m };
    if d < 0.0 { -m } else { m }
}

/// `|short_way(a, b)|`, the angle between `a` and `b` on the circle, in `[0, pi]`.
#[inline]
pub fn circle_distance(a: f64, b: f64) -> f64 {
    let m = (b - a).abs() % TAU;
    m.min(TAU - m)
}

/// An axis-aligned box [lower, upper] in R^n with finite limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawBounds", into = "RawBounds")]
pub struct Bounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// One kind per coordinate, or empty when every coordinate is linear.
    kinds: Vec<CoordinateKind>,
    /// First coordinates of unit-quaternion blocks (four coordinates each), where `q` and
    /// `-q` are the same rotation.
    quaternions: Vec<usize>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    kinds: Vec<CoordinateKind>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    quaternions: Vec<usize>,
}

impl TryFrom<RawBounds> for Bounds {
    type Error = BoundsError;
    fn try_from(r: RawBounds) -> Result<Self, BoundsError> {
        let mut b = Bounds::new(r.lower, r.upper)?;
        if !r.kinds.is_empty() {
            b = b.with_kinds(r.kinds)?;
        }
        b.with_quaternions(r.quaternions)
    }
}

impl From<Bounds> for RawBounds {
    fn from(b: Bounds) -> Self {
        RawBounds {
            lower: b.lower,
            upper: b.upper,
            kinds: b.kinds,
            quaternions: b.quaternions,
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
        Ok(Self {
            lower,
            upper,
            kinds: Vec::new(),
            quaternions: Vec::new(),
        })
    }

    /// The same box with a kind per coordinate (see [`CoordinateKind`]); a continuous
    /// coordinate's interval must span one turn (`upper - lower = 2 pi` within 1e-9).
    pub fn with_kinds(mut self, kinds: Vec<CoordinateKind>) -> Result<Self, BoundsError> {
        if kinds.len() != self.dim() {
            return Err(BoundsError::KindCount {
                kinds: kinds.len(),
                dim: self.dim(),
            });
        }
        for (index, kind) in kinds.iter().enumerate() {
            let (lower, upper) = (self.lower[index], self.upper[index]);
            let one_turn = (upper - lower - TAU).abs() <= 1e-9;
            if *kind == CoordinateKind::Continuous && !one_turn {
                return Err(BoundsError::NotOneTurn {
                    index,
                    lower,
                    upper,
                });
            }
        }
        self.kinds = if kinds.iter().all(|k| *k == CoordinateKind::Linear) {
            Vec::new()
        } else {
            kinds
        };
        Ok(self)
    }

    /// The same box with unit-quaternion blocks starting at `starts` (four coordinates
    /// each, in increasing order, not overlapping): `q` and `-q` there are one rotation,
    /// which [`align_to`](Self::align_to) uses.
    pub fn with_quaternions(mut self, starts: Vec<usize>) -> Result<Self, BoundsError> {
        let mut next = 0;
        for &start in &starts {
            if start < next || start + 4 > self.dim() {
                return Err(BoundsError::BadQuaternion {
                    start,
                    dim: self.dim(),
                });
            }
            next = start + 4;
        }
        self.quaternions = starts;
        Ok(self)
    }

    /// First coordinates of the unit-quaternion blocks.
    pub fn quaternions(&self) -> &[usize] {
        &self.quaternions
    }

    /// Turns each unit quaternion of `q` to the sign of the one in `reference` (negated
    /// when their dot product is negative): the same pose, on the side of the quaternion
    /// sphere that `reference` is on. A configuration found by projection from a seed far
    /// from `reference` may land on the other side, and with the rotation tied to the
    /// rest of the configuration (an object held by an arm) the two sides are not
    /// connected: a motion from `reference` could never reach it. The box is symmetric
    /// in each quaternion entry ([-1, 1]), so `q` stays inside it.
    pub fn align_to(&self, q: &mut [f64], reference: &[f64]) {
        for &s in &self.quaternions {
            let (Some(block), Some(r)) = (q.get_mut(s..s + 4), reference.get(s..s + 4)) else {
                continue;
            };
            let dot: f64 = block.iter().zip(r).map(|(a, b)| a * b).sum();
            if dot < 0.0 {
                block.iter_mut().for_each(|x| *x = -*x);
            }
        }
    }

    /// The kind of coordinate `i` ([`CoordinateKind::Linear`] past the end).
    #[inline]
    pub fn kind(&self, i: usize) -> CoordinateKind {
        self.kinds.get(i).copied().unwrap_or_default()
    }

    /// The kinds of the coordinates, empty when all are linear.
    pub fn kinds(&self) -> &[CoordinateKind] {
        &self.kinds
    }

    /// Whether some coordinate is continuous (an angle on the circle).
    pub fn has_continuous(&self) -> bool {
        self.kinds.contains(&CoordinateKind::Continuous)
    }

    /// Brings a configuration found by projection into the box where an equivalent one
    /// exists, and says whether it is in the box now: each continuous coordinate is wrapped
    /// into its turn, and each revolute coordinate outside its limits is moved by the
    /// fewest whole turns that bring it inside (left alone when no multiple fits). Other
    /// coordinates are untouched, so for a box of linear coordinates this is
    /// [`contains`](Self::contains).
    pub fn wrap_into(&self, q: &mut [f64]) -> bool {
        for (i, kind) in self.kinds.iter().enumerate() {
            let Some(x) = q.get_mut(i) else { break };
            let (l, u) = (self.lower[i], self.upper[i]);
            match kind {
                CoordinateKind::Linear => {}
                CoordinateKind::Continuous => *x = wrap_turn(*x, l, u),
                CoordinateKind::Revolute => {
                    if let Some(y) = turned_into(*x, l, u) {
                        *x = y;
                    }
                }
            }
        }
        self.contains(q)
    }

    /// Brings each revolute coordinate of `q` into its limits: by the fewest whole turns
    /// when one fits (as [`wrap_into`](Self::wrap_into)), else clamped to the nearer limit.
    /// Other coordinates are untouched. What a projection that keeps joint limits applies
    /// after each step.
    pub fn hold_revolute(&self, q: &mut [f64]) {
        for (i, kind) in self.kinds.iter().enumerate() {
            let Some(x) = q.get_mut(i) else { break };
            if *kind == CoordinateKind::Revolute {
                let (l, u) = (self.lower[i], self.upper[i]);
                *x = turned_into(*x, l, u).unwrap_or_else(|| x.clamp(l, u));
            }
        }
    }

    /// Wraps each continuous coordinate of `q` into its turn and leaves every other
    /// coordinate alone: what a motion's intermediate configurations need (a revolute
    /// joint cannot jump by a turn in the middle of a motion). A no-op without continuous
    /// coordinates.
    pub fn wrap_continuous(&self, q: &mut [f64]) {
        for (i, kind) in self.kinds.iter().enumerate() {
            if *kind == CoordinateKind::Continuous
                && let Some(x) = q.get_mut(i)
            {
                *x = wrap_turn(*x, self.lower[i], self.upper[i]);
            }
        }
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
    /// to these bounds, into `out`. A continuous coordinate is drawn from the arc of
    /// half-width `radius` (at most half a turn) around its centre and wrapped, not
    /// clipped.
    pub fn sample_near<R: Rng + ?Sized>(
        &self,
        rng: &mut R,
        center: &[f64],
        radius: f64,
        out: &mut [f64],
    ) {
        for (i, o) in out.iter_mut().enumerate() {
            if self.kind(i) == CoordinateKind::Continuous {
                let r = radius.min(PI);
                let x = sample_interval(rng, center[i] - r, center[i] + r);
                *o = wrap_turn(x, self.lower[i], self.upper[i]);
                continue;
            }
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

/// A revolute angle `x` moved by the fewest whole turns into `[l, u]`: `x` itself when
/// inside (or NaN), `None` when no multiple of a turn brings it in.
#[inline]
fn turned_into(x: f64, l: f64, u: f64) -> Option<f64> {
    if x < l {
        let y = x + ((l - x) / TAU).ceil() * TAU;
        (y <= u).then(|| y.max(l))
    } else if x > u {
        let y = x - ((x - u) / TAU).ceil() * TAU;
        (y >= l).then(|| y.min(u))
    } else {
        Some(x)
    }
}

/// `x` wrapped into the turn `[l, u]` (`u = l + 2 pi`): unchanged when inside (or NaN).
#[inline]
fn wrap_turn(x: f64, l: f64, u: f64) -> f64 {
    if !(x < l || x > u) {
        return x;
    }
    (l + (x - l).rem_euclid(TAU)).clamp(l, u)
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

    fn arm() -> Bounds {
        // A revolute joint of the Panda's joint 4, a continuous joint, a length.
        Bounds::new(vec![-3.0718, -PI, -1.0], vec![-0.0698, PI, 1.0])
            .unwrap()
            .with_kinds(vec![
                CoordinateKind::Revolute,
                CoordinateKind::Continuous,
                CoordinateKind::Linear,
            ])
            .unwrap()
    }

    #[test]
    fn revolute_angles_come_into_their_limits_by_whole_turns() {
        let b = arm();
        // Joint 4 turned one and two turns too far either way: brought back.
        for turns in [-2.0, -1.0, 1.0, 2.0] {
            let mut q = [-1.5 + turns * TAU, 0.5, 0.25];
            assert!(b.wrap_into(&mut q), "{turns}: {q:?}");
            assert!((q[0] + 1.5).abs() < 1e-12 && q[1] == 0.5 && q[2] == 0.25);
        }
        // In the gap of the limits (no multiple of a turn fits): left alone, out of bounds.
        let mut q = [1.0, 0.0, 0.0];
        assert!(!b.wrap_into(&mut q));
        assert_eq!(q[0], 1.0);
        // A linear coordinate is never wrapped.
        let mut q = [-1.0, 0.0, 1.0 + TAU];
        assert!(!b.wrap_into(&mut q));
        assert_eq!(q[2], 1.0 + TAU);
        // Inside: untouched bits.
        let mut q = [-0.0698, PI, -1.0];
        assert!(b.wrap_into(&mut q));
        assert_eq!(q, [-0.0698, PI, -1.0]);
    }

    #[test]
    fn continuous_angles_wrap_into_their_turn() {
        let b = arm();
        let mut q = [-1.0, 3.5, 0.0];
        assert!(b.wrap_into(&mut q));
        assert!((q[1] - (3.5 - TAU)).abs() < 1e-12);
        let mut q = [-10.0, -7.0, 5.0];
        b.wrap_continuous(&mut q);
        assert_eq!(q[0], -10.0, "revolute angles do not jump in a motion");
        assert_eq!(q[2], 5.0);
        assert!((q[1] - (-7.0 + TAU)).abs() < 1e-12);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut out = [0.0; 3];
        let (mut below, mut above) = (false, false);
        for _ in 0..500 {
            // Near the seam at pi: the samples cross it instead of piling up at the limit.
            b.sample_near(&mut rng, &[-1.0, 3.0, 0.0], 0.5, &mut out);
            assert!(b.contains(&out), "{out:?}");
            assert!(circle_distance(out[1], 3.0) <= 0.5 + 1e-12);
            below |= out[1] < 0.0;
            above |= out[1] > 3.0;
        }
        assert!(below && above);
    }

    #[test]
    fn continuous_bounds_span_one_turn() {
        let b = Bounds::new(vec![0.0, 0.0], vec![1.0, TAU]).unwrap();
        assert!(matches!(
            b.clone().with_kinds(vec![CoordinateKind::Continuous; 2]),
            Err(BoundsError::NotOneTurn { index: 0, .. })
        ));
        assert!(matches!(
            b.clone().with_kinds(vec![CoordinateKind::Linear]),
            Err(BoundsError::KindCount { kinds: 1, dim: 2 })
        ));
        let linear = b
            .clone()
            .with_kinds(vec![CoordinateKind::Linear; 2])
            .unwrap();
        assert_eq!(linear, b, "all-linear kinds are the plain box");
        assert!(linear.kinds().is_empty() && !linear.has_continuous());
        let round: Bounds = serde_json::from_str(&serde_json::to_string(&arm()).unwrap()).unwrap();
        assert_eq!(round, arm());
        let plain = serde_json::to_string(&b).unwrap();
        assert!(!plain.contains("kinds"), "{plain}");
    }

    #[test]
    fn quaternions_turn_to_the_reference_s_side() {
        let b = Bounds::cube(9, -1.0, 1.0)
            .unwrap()
            .with_quaternions(vec![1, 5])
            .unwrap();
        let reference = [0.0, 1.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 0.5];
        let mut q = [0.3, -0.9, 0.1, 0.0, 0.2, 0.5, 0.5, -0.5, 0.5];
        b.align_to(&mut q, &reference);
        // The first block (1..5) is flipped (dot -0.9), the second (5..9) kept (dot 0.5),
        // coordinate 0 left alone.
        assert_eq!(q, [0.3, 0.9, -0.1, -0.0, -0.2, 0.5, 0.5, -0.5, 0.5]);
        assert!(b.contains(&q));
        let bad = Bounds::cube(6, -1.0, 1.0).unwrap();
        assert!(bad.clone().with_quaternions(vec![3]).is_err());
        assert!(bad.clone().with_quaternions(vec![0, 2]).is_err());
        let round: Bounds = serde_json::from_str(&serde_json::to_string(&b).unwrap()).unwrap();
        assert_eq!(round, b);
    }

    #[test]
    fn short_way_is_antisymmetric_and_short() {
        assert!((short_way(3.0, -3.0) - (TAU - 6.0)).abs() < 1e-12);
        assert!((short_way(-3.0, 3.0) + (TAU - 6.0)).abs() < 1e-12);
        assert_eq!(short_way(0.25, 1.0), 0.75);
        assert!((circle_distance(PI, -PI)).abs() < 1e-12);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        for _ in 0..1000 {
            let a = rng.random_range(-10.0..10.0);
            let b = rng.random_range(-10.0..10.0);
            let d = short_way(a, b);
            assert_eq!(d.to_bits(), (-short_way(b, a)).to_bits());
            assert!(d.abs() <= PI && d.abs().to_bits() == circle_distance(a, b).to_bits());
            let turns = (b - a - d) / TAU;
            assert!((turns - turns.round()).abs() < 1e-9, "{a} {b} {d}");
        }
    }

    #[test]
    fn serde_validates() {
        let b: Result<Bounds, _> = serde_json::from_str(r#"{"lower":[1.0],"upper":[0.0]}"#);
        assert!(b.is_err());
    }
}
