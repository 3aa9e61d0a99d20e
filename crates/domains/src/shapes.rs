//! The crate's one shape vocabulary, from the scene file to the pictures: [`Shape`] — the
//! solids that bodies and obstacles carry (capsules, cuboids, balls) and the flat marks
//! that pictures add (segments, regions, points) — its world-space placement and bounding
//! box, and [`Collidable`], the parry2d form of a solid.

use crate::geometry::{Aabb, Pose, Vec2};
use parry2d::shape::{Ball, Capsule, Cuboid};
use thiserror::Error;

/// A shape in some frame (a body's, or the world's for obstacles and drawn items).
///
/// Capsules, cuboids and balls are solids: what bodies and obstacles are made of and what
/// collision checks. Segments, regions and points have no area; they mark bars, surfaces,
/// goal boxes and end-effectors in pictures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// The set of points within `radius` of the segment `[from, to]`.
    Capsule {
        /// One end of the core segment.
        from: Vec2,
        /// The other end.
        to: Vec2,
        /// Radius (> 0).
        radius: f64,
    },
    /// A rectangle centred at `center`, rotated by `angle`.
    Cuboid {
        /// Centre.
        center: Vec2,
        /// Half-widths along its own axes (> 0).
        half_extents: Vec2,
        /// Rotation in radians.
        angle: f64,
    },
    /// A disc.
    Ball {
        /// Centre.
        center: Vec2,
        /// Radius (> 0).
        radius: f64,
    },
    /// A line segment (bars, surfaces).
    Segment {
        /// Start.
        from: Vec2,
        /// End.
        to: Vec2,
    },
    /// An axis-aligned region (the boxes of `in_box` families, e.g. goal regions).
    Region {
        /// Lower corner.
        min: Vec2,
        /// Upper corner.
        max: Vec2,
    },
    /// A point (end-effectors).
    Point {
        /// Position.
        at: Vec2,
    },
}

/// A shape without area (a segment, region or point) was given where a solid (capsule,
/// cuboid or ball) is needed.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[error("{0:?} is not a solid: only capsules, cuboids and balls collide")]
pub struct NotSolid(pub Shape);

impl Shape {
    /// Whether the shape is a solid (capsule, cuboid or ball), i.e. one that collides.
    pub fn is_solid(&self) -> bool {
        matches!(
            self,
            Shape::Capsule { .. } | Shape::Cuboid { .. } | Shape::Ball { .. }
        )
    }

    /// The same shape in the outer frame when its own frame is at `frame` there. A region
    /// stays axis-aligned: it becomes the box around its moved corners (exact for a frame
    /// without rotation).
    pub fn placed(&self, frame: &Pose) -> Shape {
        let p = |v: Vec2| frame.transform_point(v);
        match *self {
            Shape::Capsule { from, to, radius } => Shape::Capsule {
                from: p(from),
                to: p(to),
                radius,
            },
            Shape::Cuboid {
                center,
                half_extents,
                angle,
            } => Shape::Cuboid {
                center: p(center),
                half_extents,
                angle: frame.angle + angle,
            },
            Shape::Ball { center, radius } => Shape::Ball {
                center: p(center),
                radius,
            },
            Shape::Segment { from, to } => Shape::Segment {
                from: p(from),
                to: p(to),
            },
            Shape::Region { .. } => {
                let b = self.aabb(frame);
                Shape::Region {
                    min: b.min,
                    max: b.max,
                }
            }
            Shape::Point { at } => Shape::Point { at: p(at) },
        }
    }

    /// The bounding box in the outer frame when the shape's frame is at `frame` there.
    #[inline]
    pub fn aabb(&self, frame: &Pose) -> Aabb {
        let around_segment = |from: Vec2, to: Vec2, radius: f64| {
            segment_aabb(
                frame.transform_point(from),
                frame.transform_point(to),
                radius,
            )
        };
        match *self {
            Shape::Capsule { from, to, radius } => around_segment(from, to, radius),
            Shape::Cuboid {
                center,
                half_extents,
                angle,
            } => cuboid_aabb(
                &frame.compose(&Pose::new(center[0], center[1], angle)),
                half_extents,
            ),
            Shape::Ball { center, radius } => {
                Aabb::around(frame.transform_point(center), [radius, radius])
            }
            Shape::Segment { from, to } => around_segment(from, to, 0.0),
            Shape::Region { min, max } => around_segment(min, max, 0.0).union(&around_segment(
                [min[0], max[1]],
                [max[0], min[1]],
                0.0,
            )),
            Shape::Point { at } => Aabb::around(frame.transform_point(at), [0.0, 0.0]),
        }
    }
}

/// The box around the world segment `a`-`b` thickened by `radius`.
#[inline]
pub(crate) fn segment_aabb(a: Vec2, b: Vec2, radius: f64) -> Aabb {
    Aabb {
        min: [a[0].min(b[0]) - radius, a[1].min(b[1]) - radius],
        max: [a[0].max(b[0]) + radius, a[1].max(b[1]) + radius],
    }
}

/// The box around a cuboid of `half_extents` whose centre frame is at `p`.
fn cuboid_aabb(p: &Pose, half_extents: Vec2) -> Aabb {
    let (c, s) = (p.cos.abs(), p.sin.abs());
    Aabb::around(
        p.origin(),
        [
            c * half_extents[0] + s * half_extents[1],
            s * half_extents[0] + c * half_extents[1],
        ],
    )
}

/// A solid [`Shape`] with its parry2d form and the pose of the parry shape's own frame in
/// the frame the shape was given in.
#[derive(Debug, Clone)]
pub struct Collidable {
    shape: Shape,
    local: Pose,
    geom: Geom,
}

#[derive(Debug, Clone)]
enum Geom {
    Capsule(Capsule),
    Cuboid(Cuboid),
    Ball(Ball),
}

impl Collidable {
    /// The parry2d form of a solid `shape`; [`NotSolid`] for a segment, region or point.
    pub fn new(shape: Shape) -> Result<Self, NotSolid> {
        let v = |p: Vec2| parry2d::math::Vector::new(p[0] as f32, p[1] as f32);
        let (local, geom) = match shape {
            Shape::Capsule { from, to, radius } => (
                Pose::IDENTITY,
                Geom::Capsule(Capsule::new(v(from), v(to), radius as f32)),
            ),
            Shape::Cuboid {
                center,
                half_extents,
                angle,
            } => (
                Pose::new(center[0], center[1], angle),
                Geom::Cuboid(Cuboid::new(v(half_extents))),
            ),
            Shape::Ball { center, radius } => (
                Pose::new(center[0], center[1], 0.0),
                Geom::Ball(Ball::new(radius as f32)),
            ),
            Shape::Segment { .. } | Shape::Region { .. } | Shape::Point { .. } => {
                return Err(NotSolid(shape));
            }
        };
        Ok(Self { shape, local, geom })
    }

    /// The shape as given (always a solid).
    #[inline]
    pub fn spec(&self) -> &Shape {
        &self.shape
    }

    /// The parry2d shape (in its own frame; see [`Collidable::pose_in`]).
    pub fn shape(&self) -> &dyn parry2d::shape::Shape {
        match &self.geom {
            Geom::Capsule(c) => c,
            Geom::Cuboid(c) => c,
            Geom::Ball(b) => b,
        }
    }

    /// The pose of the parry shape's frame when the local frame is at `frame`.
    #[inline]
    pub fn pose_in(&self, frame: &Pose) -> Pose {
        frame.compose(&self.local)
    }

    /// The world-space bounding box when the local frame is at `frame`.
    #[inline]
    pub fn aabb(&self, frame: &Pose) -> Aabb {
        match self.shape {
            // The centre pose is cached in `local`: no sine and cosine per check.
            Shape::Cuboid { half_extents, .. } => cuboid_aabb(&self.pose_in(frame), half_extents),
            _ => self.shape.aabb(frame),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aabbs() {
        let c = Collidable::new(Shape::Cuboid {
            center: [1.0, 0.0],
            half_extents: [1.0, 0.5],
            angle: std::f64::consts::FRAC_PI_2,
        })
        .unwrap();
        let b = c.aabb(&Pose::IDENTITY);
        assert!((b.min[0] - 0.5).abs() < 1e-12 && (b.max[1] - 1.0).abs() < 1e-12);
        let cap = Collidable::new(Shape::Capsule {
            from: [0.0, 0.0],
            to: [1.0, 0.0],
            radius: 0.1,
        })
        .unwrap();
        let b = cap.aabb(&Pose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2));
        assert!((b.max[1] - 1.1).abs() < 1e-12 && (b.min[0] + 0.1).abs() < 1e-12);
    }

    #[test]
    fn only_solids_collide() {
        let flat = [
            Shape::Segment {
                from: [0.0, 0.0],
                to: [1.0, 0.0],
            },
            Shape::Region {
                min: [0.0, 0.0],
                max: [1.0, 1.0],
            },
            Shape::Point { at: [0.0, 0.0] },
        ];
        for s in flat {
            assert!(!s.is_solid());
            assert_eq!(Collidable::new(s).unwrap_err(), NotSolid(s));
        }
    }

    #[test]
    fn placing_moves_every_kind() {
        let quarter = Pose::new(1.0, 0.0, std::f64::consts::FRAC_PI_2);
        let Shape::Region { min, max } = (Shape::Region {
            min: [0.0, 0.0],
            max: [2.0, 1.0],
        })
        .placed(&quarter) else {
            panic!("a region stays a region");
        };
        assert!((min[0] - 0.0).abs() < 1e-12 && (max[0] - 1.0).abs() < 1e-12);
        assert!((min[1] - 0.0).abs() < 1e-12 && (max[1] - 2.0).abs() < 1e-12);
        let Shape::Point { at } = (Shape::Point { at: [1.0, 0.0] }).placed(&quarter) else {
            panic!("a point stays a point");
        };
        assert!((at[0] - 1.0).abs() < 1e-12 && (at[1] - 1.0).abs() < 1e-12);
    }
}
