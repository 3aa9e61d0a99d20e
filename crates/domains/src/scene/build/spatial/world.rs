//! Step 2 of a 3-D scene: obstacles (URDF's primitives with a pose) and bars (3-D
//! segments, not obstacles); the collider of the robot (its objects included) among the
//! obstacles, with the file's disabled link pairs.

use crate::scene::SceneError;
use crate::scene::build::Builder;
use crate::scene::format::SegmentFile;
use crate::scene::spatial_format::SolidFile;
use crate::spatial::Segment3;
use robot3d::{Collider, CollisionError, Geometry, Obstacle, Robot, Transform};

impl Builder<'_> {
    /// `[[obstacle]]` -> obstacles; an unnamed one is "obstacle <number>".
    fn spatial_obstacles(&self, v: &[SolidFile]) -> Result<Vec<Obstacle>, SceneError> {
        v.iter()
            .enumerate()
            .map(|(i, o)| {
                let name = o
                    .name()
                    .map_or_else(|| format!("obstacle {}", i + 1), str::to_string);
                let item = match o.name() {
                    Some(n) => format!("obstacle '{n}'"),
                    None => name.clone(),
                };
                let (pose, geometry) = self.spatial_solid(&item, o)?;
                Ok(Obstacle {
                    name,
                    pose,
                    geometry,
                })
            })
            .collect()
    }

    /// A solid of the file (an obstacle, or an object's shape): its pose and geometry,
    /// with finite poses and positive sizes.
    pub(super) fn spatial_solid(
        &self,
        item: &str,
        o: &SolidFile,
    ) -> Result<(Transform, Geometry), SceneError> {
        let (xyz, rpy) = o.pose();
        self.finite(item, "xyz and rpy", &[xyz, rpy].concat())?;
        let geometry = match *o {
            SolidFile::Box { half_extents, .. } => {
                for h in half_extents {
                    self.positive(item, "half_extents", h)?;
                }
                Geometry::Box { half_extents }
            }
            SolidFile::Sphere { radius, .. } => {
                self.positive(item, "radius", radius)?;
                Geometry::Sphere { radius }
            }
            SolidFile::Cylinder { radius, length, .. } => {
                self.positive(item, "radius", radius)?;
                self.positive(item, "length", length)?;
                Geometry::Cylinder {
                    radius,
                    half_length: length / 2.0,
                }
            }
        };
        Ok((Transform::from_xyz_rpy(xyz, rpy), geometry))
    }

    /// The collider of `robot` among the file's obstacles, `disabled` link pairs skipped.
    pub(super) fn spatial_collider(
        &self,
        robot: &Robot,
        obstacles: &[SolidFile],
        disabled: &[[String; 2]],
    ) -> Result<Collider, SceneError> {
        let obstacles = self.spatial_obstacles(obstacles)?;
        let pairs: Vec<(&str, &str)> = disabled
            .iter()
            .map(|[a, b]| (a.as_str(), b.as_str()))
            .collect();
        Collider::new(robot.clone(), obstacles, &pairs).map_err(|e| match &e {
            CollisionError::UnknownLink { .. } => {
                self.err("robot.disabled_collisions", e.to_string())
            }
            CollisionError::BadObstacle { name, .. } => {
                self.err(format!("obstacle '{name}'"), e.to_string())
            }
            // Errors of contact rules, which a new collider does not make.
            CollisionError::UnknownIndex { .. } | CollisionError::BadTolerance(_) => {
                self.err("robot", e.to_string())
            }
        })
    }

    /// `[[bar]]`: unique names, finite 3-D end points, non-zero length.
    pub(super) fn bars(&self, v: &[SegmentFile<3>]) -> Result<Vec<Segment3>, SceneError> {
        let norm = |from, to| robot3d::math::norm(robot3d::math::sub(to, from));
        let checked = self.checked_segments("bar", v, norm)?;
        Ok(checked
            .into_iter()
            .map(|s| Segment3 {
                name: s.name.clone(),
                from: s.from,
                to: s.to,
            })
            .collect())
    }
}
