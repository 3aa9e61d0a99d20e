//! The narrow phase: whether two placed geometries intersect, and whether they overlap by
//! more than a contact tolerance. Sphere and capsule pairs are decided in f64 by the
//! distance of their core segments; every other pair by parry3d's `intersection_test`
//! (an unsupported pair counts as a hit, so errors are conservative), unless their bounding
//! balls are clearly apart, and its penetration depth by parry3d's `contact`.

use super::solid::{ParryShape, Placed};
use crate::math::{Vec3, add, dot, norm, scale, sub};
use crate::robot::Geometry;
use parry3d::math::Pose;
use parry3d::shape::Shape;

/// A geometry with its parry shape.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Solid {
    pub(crate) geometry: Geometry,
    pub(crate) parry: ParryShape,
    /// [`Geometry::bounding_radius`].
    radius: f64,
}

impl Solid {
    pub(crate) fn new(geometry: Geometry) -> Solid {
        Solid {
            geometry,
            parry: ParryShape::new(&geometry),
            radius: geometry.bounding_radius(),
        }
    }
}

/// How much farther apart than the sum of their radii two bounding balls must be (as a
/// share of that sum) to be "clearly apart": far above parry3d's f32 rounding, so that the
/// pre-check never turns one of its answers around.
const BALL_SLACK: f64 = 1e-3;

/// Whether the bounding balls of `a` at `pa` and `b` at `pb` are clearly apart (see
/// [`BALL_SLACK`]): then the shapes do not intersect.
#[inline]
fn balls_apart(a: &Solid, pa: &Placed, b: &Solid, pb: &Placed) -> bool {
    let reach = (a.radius + b.radius) * (1.0 + BALL_SLACK);
    let d = sub(pa.pose.translation, pb.pose.translation);
    dot(d, d) > reach * reach
}

/// Whether `a` placed at `pa` and `b` at `pb` intersect (touching counts). parry3d sees
/// the pair in a frame at `a`'s position, so its f32 precision does not depend on how far
/// from the world origin the pair is.
pub(crate) fn intersects(a: &Solid, pa: &Placed, b: &Solid, pb: &Placed) -> bool {
    if let (Some((a0, a1, ra)), Some((b0, b1, rb))) = (pa.core, pb.core) {
        return segment_distance(a0, a1, b0, b1) <= ra + rb;
    }
    !balls_apart(a, pa, b, pb) && parry_intersects(a, pa, b, pb)
}

/// Whether `a` at `pa` and `b` at `pb` intersect, by parry3d alone.
fn parry_intersects(a: &Solid, pa: &Placed, b: &Solid, pb: &Placed) -> bool {
    let (ta, sa, tb, sb) = in_frame_of_a(a, pa, b, pb);
    parry3d::query::intersection_test(&ta, sa, &tb, sb).map_or(true, |r| r.intersecting)
}

/// Whether `a` at `pa` and `b` at `pb` overlap by more than `tolerance` (penetration
/// depth): sphere and capsule pairs by the f64 distance of their cores, every other pair by
/// parry3d's contact query (an unsupported pair counts as deeper, so errors are
/// conservative). Only asked of pairs that [`intersects`] already found touching, which
/// ends a check: kept out of line, so that the loops of [`intersects`] stay as tight as
/// without rules.
#[cold]
#[inline(never)]
pub(crate) fn deeper(a: &Solid, pa: &Placed, b: &Solid, pb: &Placed, tolerance: f64) -> bool {
    if let (Some((a0, a1, ra)), Some((b0, b1, rb))) = (pa.core, pb.core) {
        return segment_distance(a0, a1, b0, b1) < ra + rb - tolerance;
    }
    let (ta, sa, tb, sb) = in_frame_of_a(a, pa, b, pb);
    match parry3d::query::contact(&ta, sa, &tb, sb, 0.0) {
        Ok(Some(c)) => -f64::from(c.dist) > tolerance,
        Ok(None) => false,
        Err(_) => true,
    }
}

/// The distance between `a` at `pa` and `b` at `pb` (0 when they intersect): sphere and
/// capsule pairs by their cores in f64, every other pair by parry3d's `distance` (`None`
/// for a pair it does not support). For reports, not for the validity check.
pub(crate) fn distance(a: &Solid, pa: &Placed, b: &Solid, pb: &Placed) -> Option<f64> {
    if let (Some((a0, a1, ra)), Some((b0, b1, rb))) = (pa.core, pb.core) {
        return Some((segment_distance(a0, a1, b0, b1) - ra - rb).max(0.0));
    }
    let (ta, sa, tb, sb) = in_frame_of_a(a, pa, b, pb);
    parry3d::query::distance(&ta, sa, &tb, sb)
        .ok()
        .map(|d| f64::from(d.distance))
}

/// The pair's parry3d poses and shapes in a frame at `a`'s position, so that parry3d's f32
/// precision does not depend on how far from the world origin the pair is.
#[inline]
fn in_frame_of_a<'s>(
    a: &'s Solid,
    pa: &Placed,
    b: &'s Solid,
    pb: &Placed,
) -> (Pose, &'s dyn Shape, Pose, &'s dyn Shape) {
    let origin = pa.pose.translation;
    (
        pa.parry_pose(&a.geometry, origin),
        a.parry.as_shape(),
        pb.parry_pose(&b.geometry, origin),
        b.parry.as_shape(),
    )
}

/// Distance between segments [p0, p1] and [q0, q1] (either may be a point), by the
/// clamped closest-point parameters (Ericson, Real-Time Collision Detection, 5.1.9).
pub fn segment_distance(p0: Vec3, p1: Vec3, q0: Vec3, q1: Vec3) -> f64 {
    let d1 = sub(p1, p0);
    let d2 = sub(q1, q0);
    let r = sub(p0, q0);
    let a = dot(d1, d1);
    let e = dot(d2, d2);
    let f = dot(d2, r);
    const TINY: f64 = 1e-18;
    let (s, t) = if a <= TINY && e <= TINY {
        (0.0, 0.0)
    } else if a <= TINY {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = dot(d1, r);
        if e <= TINY {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = dot(d1, d2);
            let denom = a * e - b * b;
            let mut s = if denom > TINY * a * e {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = (-c / a).clamp(0.0, 1.0);
            } else if t > 1.0 {
                t = 1.0;
                s = ((b - c) / a).clamp(0.0, 1.0);
            }
            (s, t)
        }
    };
    norm(sub(add(p0, scale(d1, s)), add(q0, scale(d2, t))))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Transform;
    use proptest::prelude::*;

    fn sampled(p0: Vec3, p1: Vec3, q0: Vec3, q1: Vec3) -> f64 {
        let mut best = f64::INFINITY;
        for i in 0..=200 {
            for j in 0..=200 {
                let a = add(p0, scale(sub(p1, p0), i as f64 / 200.0));
                let b = add(q0, scale(sub(q1, q0), j as f64 / 200.0));
                best = best.min(norm(sub(a, b)));
            }
        }
        best
    }

    #[test]
    fn parallel_and_degenerate_segments() {
        let d = segment_distance([0.0; 3], [1.0, 0.0, 0.0], [0.5, 1.0, 0.0], [2.0, 1.0, 0.0]);
        assert!((d - 1.0).abs() < 1e-12);
        let d = segment_distance([0.0; 3], [0.0; 3], [3.0, 4.0, 0.0], [3.0, 4.0, 0.0]);
        assert!((d - 5.0).abs() < 1e-12);
        let d = segment_distance([0.0; 3], [0.0; 3], [-1.0, 1.0, 0.0], [1.0, 1.0, 0.0]);
        assert!((d - 1.0).abs() < 1e-12);
    }

    fn geometry(kind: usize, size: f64) -> Geometry {
        match kind {
            0 => Geometry::Box {
                half_extents: [0.3 * size, 0.1 * size, 0.2 * size],
            },
            1 => Geometry::Cylinder {
                radius: 0.1 * size,
                half_length: 0.3 * size,
            },
            2 => Geometry::Sphere { radius: 0.2 * size },
            _ => Geometry::Capsule {
                radius: 0.1 * size,
                half_length: 0.25 * size,
            },
        }
    }

    proptest! {
        /// The bounding-ball pre-check never changes parry's answer: pairs placed around
        /// the distance where their balls touch, at every scale.
        #[test]
        fn ball_precheck_keeps_parrys_answers(
            kinds in (0usize..4, 0usize..4),
            size in 0.01f64..10.0,
            direction in proptest::array::uniform3(-1.0f64..1.0),
            stretch in 0.9f64..1.1,
            rpy in proptest::array::uniform6(-3.0f64..3.0),
        ) {
            let (a, b) = (Solid::new(geometry(kinds.0, size)), Solid::new(geometry(kinds.1, size)));
            let n = norm(direction);
            prop_assume!(n > 1e-3);
            let d = scale(direction, stretch * (a.radius + b.radius) / n);
            let pa = Placed::new(&a.geometry, Transform::from_xyz_rpy([1.0, -2.0, 0.5], [rpy[0], rpy[1], rpy[2]]));
            let pb = Placed::new(&b.geometry, Transform::from_xyz_rpy(add([1.0, -2.0, 0.5], d), [rpy[3], rpy[4], rpy[5]]));
            prop_assert_eq!(
                !balls_apart(&a, &pa, &b, &pb) && parry_intersects(&a, &pa, &b, &pb),
                parry_intersects(&a, &pa, &b, &pb)
            );
        }
    }

    proptest! {
        #[test]
        fn matches_dense_sampling(v in proptest::array::uniform12(-1.0f64..1.0)) {
            let p0 = [v[0], v[1], v[2]];
            let p1 = [v[3], v[4], v[5]];
            let q0 = [v[6], v[7], v[8]];
            let q1 = [v[9], v[10], v[11]];
            let exact = segment_distance(p0, p1, q0, q1);
            let approx = sampled(p0, p1, q0, q1);
            // Sampling overestimates by at most half a step along each segment.
            prop_assert!(exact <= approx + 1e-12);
            prop_assert!(approx - exact <= 0.03, "{exact} vs {approx}");
        }
    }
}
