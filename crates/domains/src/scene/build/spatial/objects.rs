//! Step 1b of a 3-D scene: the movable objects (`[[object]]`) — unique names that are no
//! URDF link or joint, shapes of the obstacles' kinds, a start pose inside a position box —
//! added to the URDF robot as links on floating joints (`robot3d::Robot::with_objects`), so
//! their poses are seven coordinates each after the robot's, bounded by the box and
//! [-1, 1] per quaternion entry.

use crate::scene::SceneError;
use crate::scene::build::Builder;
use crate::scene::limits::MAX_BODIES;
use crate::scene::spatial_format::ObjectFile;
use crate::spatial::SpatialObject;
use constraint_manifold::Bounds;
use robot3d::{CollisionShape, FreeBody, Robot, Transform, pose_coordinates};
use std::sync::Arc;

/// The robot with its objects, and what the later steps need of them.
pub(super) struct WithObjects {
    /// The URDF robot with one link per object after its own.
    pub(super) robot: Arc<Robot>,
    /// The configuration box of `robot`.
    pub(super) bounds: Bounds,
    /// The objects, in file order.
    pub(super) objects: Vec<SpatialObject>,
    /// Their start coordinates, in order (the tail of the start configuration).
    pub(super) start: Vec<f64>,
}

/// First coordinates of `robot`'s unit quaternions (each floating joint's, at +3).
pub(super) fn quaternion_starts(robot: &Robot) -> Vec<usize> {
    robot.floating_starts().iter().map(|s| s + 3).collect()
}

impl Builder<'_> {
    /// `urdf` (with its configuration box `bounds`) and the file's objects.
    pub(super) fn spatial_objects(
        &self,
        urdf: Arc<Robot>,
        bounds: Bounds,
        v: &[ObjectFile],
    ) -> Result<WithObjects, SceneError> {
        self.count(
            "objects",
            "links and objects",
            urdf.links().len() + v.len(),
            MAX_BODIES,
        )?;
        let (mut lower, mut upper) = (bounds.lower().to_vec(), bounds.upper().to_vec());
        let mut start = Vec::with_capacity(7 * v.len());
        let bodies = self.uniquely_named("object", v, |item, o| {
            if urdf.link_index(&o.name).is_some() || urdf.joint_index(&o.name).is_some() {
                return Err(self.err(item, "the name is already a link or joint of the URDF"));
            }
            if o.shapes.is_empty() {
                return Err(self.err(item, "has no shapes"));
            }
            let shapes = o
                .shapes
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    let (origin, geometry) =
                        self.spatial_solid(&format!("{item} shape {}", i + 1), s)?;
                    Ok(CollisionShape { origin, geometry })
                })
                .collect::<Result<Vec<_>, SceneError>>()?;
            self.finite(item, "xyz and rpy", &[o.xyz, o.rpy].concat())?;
            for (axis, l) in o.limits.0.iter().enumerate() {
                let what = format!("{} limits", ["x", "y", "z"][axis]);
                let (lo, hi) = self.interval(item, &what, l.0)?;
                if !(lo..=hi).contains(&o.xyz[axis]) {
                    return Err(self.err(
                        item,
                        format!("its start {what} {} is outside [{lo}, {hi}]", o.xyz[axis]),
                    ));
                }
                lower.push(lo);
                upper.push(hi);
            }
            lower.extend([-1.0; 4]);
            upper.extend([1.0; 4]);
            start.extend(pose_coordinates(&Transform::from_xyz_rpy(o.xyz, o.rpy)));
            Ok(FreeBody {
                name: o.name.clone(),
                shapes,
            })
        })?;
        let robot = urdf
            .with_objects(&bodies)
            .map_err(|e| self.err("objects", e.to_string()))?;
        let objects = bodies
            .iter()
            .map(|b| {
                let link = robot.link_index(&b.name).unwrap_or(0);
                let joint = robot.links()[link].parent_joint.unwrap_or(0);
                SpatialObject {
                    name: b.name.clone(),
                    link,
                    first_coordinate: robot.joints()[joint].first_coordinate,
                }
            })
            .collect();
        let bounds = Bounds::new(lower, upper)
            .and_then(|b| b.with_kinds(robot.coordinate_kinds()))
            .and_then(|b| b.with_quaternions(quaternion_starts(&robot)))
            .map_err(|e| self.err("objects", format!("limits: {e}")))?;
        Ok(WithObjects {
            robot: Arc::new(robot),
            bounds,
            objects,
            start,
        })
    }
}
