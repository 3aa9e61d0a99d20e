//! Step 1 of a 3-D scene: the URDF robot (from disk relative to the scene file, or shipped
//! with `robot3d` for a shipped scene), checked against the scene scale; the configuration
//! box; the named link points.

use crate::scene::SceneError;
use crate::scene::build::Builder;
use crate::scene::limits::MAX_BODIES;
use crate::scene::spatial_format::{LinkPointFile, UrdfRobotFile};
use crate::spatial::LinkPoint;
use constraint_manifold::Bounds;
use robot3d::{JointKind, Robot};
use std::path::Path;
use std::sync::Arc;

/// Where the URDF a 3-D scene names (`robot.urdf`) is read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RobotFiles {
    /// From disk, relative to the scene file's folder (the current folder for a bare
    /// file name).
    Disk,
    /// A shipped scene: `robots/NAME.urdf` is robot `NAME` shipped with `robot3d`
    /// (`robot3d::shipped`), the same file the workspace's `domains/robots/` folder links.
    Shipped,
}

const ITEM: &str = "robot.urdf";

impl Builder<'_> {
    /// The robot the scene's URDF describes, within the scene's limits.
    pub(super) fn urdf_robot(
        &self,
        r: &UrdfRobotFile,
        robots: RobotFiles,
    ) -> Result<Arc<Robot>, SceneError> {
        let loaded = match robots {
            RobotFiles::Disk => {
                let dir = Path::new(self.file).parent().unwrap_or(Path::new(""));
                Robot::from_urdf_file(dir.join(&r.urdf))
            }
            RobotFiles::Shipped => {
                let name = r
                    .urdf
                    .strip_prefix("robots/")
                    .and_then(|n| n.strip_suffix(".urdf"));
                match name.and_then(robot3d::shipped::load) {
                    Some(robot) => robot,
                    None => {
                        let known: Vec<String> = robot3d::shipped::names()
                            .map(|n| format!("robots/{n}.urdf"))
                            .collect();
                        return Err(self.err(
                            ITEM,
                            format!(
                                "'{}' is not a shipped robot (a shipped scene uses one of: {})",
                                r.urdf,
                                known.join(", ")
                            ),
                        ));
                    }
                }
            }
        };
        let robot = loaded.map_err(|e| self.err(ITEM, format!("'{}': {e}", r.urdf)))?;
        self.count(ITEM, "links", robot.links().len(), MAX_BODIES)?;
        self.robot_scale(&robot)?;
        Ok(Arc::new(robot))
    }

    /// Every finite joint limit, joint origin and collision size of the URDF within the
    /// scene scale (|x| <= [`MAX_COORDINATE`](crate::scene::limits::MAX_COORDINATE)), as for a planar robot.
    fn robot_scale(&self, robot: &Robot) -> Result<(), SceneError> {
        for j in robot.joints() {
            let what = format!("joint '{}' origin and limits", j.name);
            let mut v = j.origin.translation.to_vec();
            if matches!(j.kind, JointKind::Revolute | JointKind::Prismatic) {
                v.extend([j.limits.0, j.limits.1]);
            }
            self.finite(ITEM, &what, &v)?;
        }
        for l in robot.links() {
            for c in &l.collision {
                let mut v = c.origin.translation.to_vec();
                v.extend(c.geometry.dimensions());
                self.finite(ITEM, &format!("link '{}' collision geometry", l.name), &v)?;
            }
        }
        Ok(())
    }

    /// The configuration box: the URDF's joint limits, and for each floating joint the
    /// position box of `robot.floating_limits` (required) and [-1, 1] per quaternion entry;
    /// revolute and continuous joints' angles are marked as such (they wrap).
    pub(super) fn spatial_bounds(
        &self,
        robot: &Robot,
        r: &UrdfRobotFile,
    ) -> Result<Bounds, SceneError> {
        let item = "robot.floating_limits";
        for name in r.floating_limits.keys() {
            let floating = robot
                .joint_index(name)
                .is_some_and(|j| robot.joints()[j].kind == JointKind::Floating);
            if !floating {
                return Err(self.err(
                    item,
                    format!("'{name}' is not a floating joint of the URDF"),
                ));
            }
        }
        let mut lower: Vec<f64> = robot.coordinates().iter().map(|c| c.lower).collect();
        let mut upper: Vec<f64> = robot.coordinates().iter().map(|c| c.upper).collect();
        for j in robot
            .joints()
            .iter()
            .filter(|j| j.kind == JointKind::Floating)
        {
            let limits = r.floating_limits.get(&j.name).ok_or_else(|| {
                self.err(
                    item,
                    format!(
                        "floating joint '{}' needs a position box: add {} = [[x_lo, x_hi], \
                         [y_lo, y_hi], [z_lo, z_hi]] to [robot.floating_limits]",
                        j.name, j.name
                    ),
                )
            })?;
            for (axis, l) in limits.0.iter().enumerate() {
                let what = format!("{}'s {} limits", j.name, ["x", "y", "z"][axis]);
                let (lo, hi) = self.interval(item, &what, l.0)?;
                lower[j.first_coordinate + axis] = lo;
                upper[j.first_coordinate + axis] = hi;
            }
        }
        Bounds::new(lower, upper)
            .and_then(|b| b.with_kinds(robot.coordinate_kinds()))
            .and_then(|b| b.with_quaternions(super::objects::quaternion_starts(robot)))
            .map_err(|e| self.err(ITEM, format!("joint limits: {e}")))
    }

    /// `[[robot.end_effector]]`: unique names, known links, finite points, nonzero axes.
    pub(super) fn link_points(
        &self,
        robot: &Robot,
        v: &[LinkPointFile],
    ) -> Result<Vec<LinkPoint>, SceneError> {
        self.uniquely_named("end-effector", v, |item, e| {
            let link = robot
                .link_index(&e.link)
                .ok_or_else(|| self.err(item, format!("the URDF has no link '{}'", e.link)))?;
            self.finite(item, "point", &e.point)?;
            let perpendicular = match &e.perpendicular {
                None => None,
                Some(axis) => {
                    self.finite(item, "perpendicular", &axis.0)?;
                    if axis.0.iter().all(|v| v.abs() < 1e-9) {
                        return Err(self.err(item, "the perpendicular axis is zero"));
                    }
                    Some(axis.0)
                }
            };
            Ok(LinkPoint {
                name: e.name.clone(),
                link,
                point: e.point,
                perpendicular,
            })
        })
    }
}
