//! Collision shapes: capsules (links), cuboids and balls, given in f64 in a local frame and
//! turned into parry2d shapes with a local pose; world-space bounding boxes without parry.

use crate::geometry::{Aabb, Pose, Vec2};
use parry2d::shape::{Ball, Capsule, Cuboid, Shape};

/// A shape in a local frame (a body's, or the world's for an obstacle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShapeSpec {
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
}

/// A parry2d shape with the pose of its own frame in the local frame it was given in.
#[derive(Debug, Clone)]
pub struct Collidable {
    spec: ShapeSpec,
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
    /// The parry2d form of `spec`.
    pub fn new(spec: ShapeSpec) -> Self {
        let v = |p: Vec2| parry2d::math::Vector::new(p[0] as f32, p[1] as f32);
        let (local, geom) = match spec {
            ShapeSpec::Capsule { from, to, radius } => (
                Pose::IDENTITY,
                Geom::Capsule(Capsule::new(v(from), v(to), radius as f32)),
            ),
            ShapeSpec::Cuboid {
                center,
                half_extents,
                angle,
            } => (
                Pose::new(center[0], center[1], angle),
                Geom::Cuboid(Cuboid::new(v(half_extents))),
            ),
            ShapeSpec::Ball { center, radius } => (
                Pose::new(center[0], center[1], 0.0),
                Geom::Ball(Ball::new(radius as f32)),
            ),
        };
        Self { spec, local, geom }
    }

    /// The shape as given.
    pub fn spec(&self) -> &ShapeSpec {
        &self.spec
    }

    /// The parry2d shape (in its own frame; see [`Collidable::pose_in`]).
    pub fn shape(&self) -> &dyn Shape {
        match &self.geom {
            Geom::Capsule(c) => c,
            Geom::Cuboid(c) => c,
            Geom::Ball(b) => b,
        }
    }

    /// The pose of the parry shape's frame when the local frame is at `frame`.
    pub fn pose_in(&self, frame: &Pose) -> Pose {
        frame.compose(&self.local)
    }

    /// The world-space bounding box when the local frame is at `frame`.
    pub fn aabb(&self, frame: &Pose) -> Aabb {
        match self.spec {
            ShapeSpec::Capsule { from, to, radius } => {
                let a = frame.transform_point(from);
                let b = frame.transform_point(to);
                Aabb {
                    min: [a[0].min(b[0]) - radius, a[1].min(b[1]) - radius],
                    max: [a[0].max(b[0]) + radius, a[1].max(b[1]) + radius],
                }
            }
            ShapeSpec::Cuboid { half_extents, .. } => {
                let p = frame.compose(&self.local);
                let (c, s) = (p.cos.abs(), p.sin.abs());
                Aabb::around(
                    p.origin(),
                    [
                        c * half_extents[0] + s * half_extents[1],
                        s * half_extents[0] + c * half_extents[1],
                    ],
                )
            }
            ShapeSpec::Ball { center, radius } => {
                Aabb::around(frame.transform_point(center), [radius, radius])
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aabbs() {
        let c = Collidable::new(ShapeSpec::Cuboid {
            center: [1.0, 0.0],
            half_extents: [1.0, 0.5],
            angle: std::f64::consts::FRAC_PI_2,
        });
        let b = c.aabb(&Pose::IDENTITY);
        assert!((b.min[0] - 0.5).abs() < 1e-12 && (b.max[1] - 1.0).abs() < 1e-12);
        let cap = Collidable::new(ShapeSpec::Capsule {
            from: [0.0, 0.0],
            to: [1.0, 0.0],
            radius: 0.1,
        });
        let b = cap.aabb(&Pose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2));
        assert!((b.max[1] - 1.1).abs() < 1e-12 && (b.min[0] + 0.1).abs() < 1e-12);
    }
}
