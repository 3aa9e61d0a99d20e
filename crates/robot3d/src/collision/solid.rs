//! A geometry ready for collision: its parry3d shape (f32) and, placed in the world, its
//! f64 bounding box and, for spheres and capsules, its core segment (so that pairs of those
//! are decided exactly in f64 without parry).

use crate::math::{Mat3, Transform, Vec3, add, scale, sub};
use crate::robot::Geometry;
use parry3d::math::{Pose, Vec3 as PVec3};
use parry3d::shape::{Ball, Capsule, Cuboid, Cylinder, Shape};

/// The parry3d shape of a geometry.
#[derive(Debug, Clone, Copy)]
pub(crate) enum ParryShape {
    Cuboid(Cuboid),
    Cylinder(Cylinder),
    Ball(Ball),
    Capsule(Capsule),
}

impl ParryShape {
    pub(crate) fn new(g: &Geometry) -> ParryShape {
        match *g {
            Geometry::Box { half_extents: h } => ParryShape::Cuboid(Cuboid::new(PVec3::new(
                h[0] as f32,
                h[1] as f32,
                h[2] as f32,
            ))),
            // parry's cylinder lies along y; `parry_pose` turns it onto z.
            Geometry::Cylinder {
                radius,
                half_length,
            } => ParryShape::Cylinder(Cylinder::new(half_length as f32, radius as f32)),
            Geometry::Sphere { radius } => ParryShape::Ball(Ball::new(radius as f32)),
            Geometry::Capsule {
                radius,
                half_length,
            } => ParryShape::Capsule(Capsule::new_z(half_length as f32, radius as f32)),
        }
    }

    pub(crate) fn as_shape(&self) -> &dyn Shape {
        match self {
            ParryShape::Cuboid(s) => s,
            ParryShape::Cylinder(s) => s,
            ParryShape::Ball(s) => s,
            ParryShape::Capsule(s) => s,
        }
    }
}

/// A geometry placed in the world.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Placed {
    /// Bounding box (min, max).
    pub(crate) min: Vec3,
    pub(crate) max: Vec3,
    /// World pose of the geometry (cylinder and capsule axes along its z).
    pub(crate) pose: Transform,
    /// Core segment and radius of a sphere (a point) or capsule.
    pub(crate) core: Option<(Vec3, Vec3, f64)>,
}

impl Placed {
    pub(crate) const EMPTY: Placed = Placed {
        min: [0.0; 3],
        max: [0.0; 3],
        pose: Transform::IDENTITY,
        core: None,
    };

    /// `g` at world pose `pose`.
    #[inline]
    pub(crate) fn new(g: &Geometry, pose: Transform) -> Placed {
        let r = &pose.rotation;
        let c = pose.translation;
        let (half, core) = match *g {
            Geometry::Box { half_extents: h } => {
                let half = std::array::from_fn(|i| {
                    r.0[i][0].abs() * h[0] + r.0[i][1].abs() * h[1] + r.0[i][2].abs() * h[2]
                });
                (half, None)
            }
            Geometry::Cylinder {
                radius,
                half_length,
            } => {
                let axis = r.column(2);
                let half = std::array::from_fn(|i| {
                    axis[i].abs() * half_length + radius * (1.0 - axis[i] * axis[i]).max(0.0).sqrt()
                });
                (half, None)
            }
            Geometry::Sphere { radius } => ([radius; 3], Some((c, c, radius))),
            Geometry::Capsule {
                radius,
                half_length,
            } => {
                let d = scale(r.column(2), half_length);
                let half = std::array::from_fn(|i| d[i].abs() + radius);
                (half, Some((sub(c, d), add(c, d), radius)))
            }
        };
        Placed {
            min: sub(c, half),
            max: add(c, half),
            pose,
            core,
        }
    }

    /// Whether the boxes overlap (touching counts).
    #[inline]
    pub(crate) fn boxes_overlap(&self, other: &Placed) -> bool {
        (0..3).all(|i| self.min[i] <= other.max[i] && other.min[i] <= self.max[i])
    }

    /// The bounding box in parry's f32, widened so rounding never shrinks it.
    pub(crate) fn parry_aabb(&self) -> parry3d::bounding_volume::Aabb {
        let down = |v: f64| (v - 1e-6 * v.abs().max(1.0)) as f32;
        let up = |v: f64| (v + 1e-6 * v.abs().max(1.0)) as f32;
        parry3d::bounding_volume::Aabb::new(
            PVec3::new(down(self.min[0]), down(self.min[1]), down(self.min[2])),
            PVec3::new(up(self.max[0]), up(self.max[1]), up(self.max[2])),
        )
    }

    /// The parry pose of the geometry relative to `origin` (for a cylinder, with parry's y
    /// axis turned onto z). The translation is taken relative to `origin` in f64 before it
    /// becomes f32, so a pair placed far from the world origin (1e6 m, where f32 steps are
    /// 6 cm) is decided as precisely as near it.
    pub(crate) fn parry_pose(&self, g: &Geometry, origin: Vec3) -> Pose {
        let rotation = match g {
            Geometry::Cylinder { .. } => self.pose.rotation.mul(&Y_TO_Z),
            _ => self.pose.rotation,
        };
        let [w, x, y, z] = rotation.to_quaternion();
        let t = sub(self.pose.translation, origin);
        Pose::from_parts(
            PVec3::new(t[0] as f32, t[1] as f32, t[2] as f32),
            parry3d::math::Rot3::from_xyzw(x as f32, y as f32, z as f32, w as f32).normalize(),
        )
    }
}

/// The rotation about x by +pi/2 (maps y onto z).
const Y_TO_Z: Mat3 = Mat3([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]);
