//! Step 5 of a 3-D scene: the start — joint values by URDF joint name (one per revolute,
//! continuous or prismatic joint, seven for a floating one: x y z qw qx qy qz), then the
//! objects' start poses, put onto the start family's leaf (the planar loader's projection
//! and correction limit), inside the configuration box.

use super::objects::WithObjects;
use crate::scene::SceneError;
use crate::scene::build::Builder;
use crate::scene::format::{JointValue, StartFile};
use crate::spatial::SpatialFamily;
use multimodal_planner::Mode;
use robot3d::Robot;
use transition_graph::{FamilyId, TransitionGraph};

impl Builder<'_> {
    /// The start configuration and mode: the joint values of `urdf` (the robot without
    /// its objects), then `with`'s object poses.
    pub(super) fn spatial_start(
        &self,
        s: &StartFile,
        urdf: &Robot,
        with: &WithObjects,
        graph: &TransitionGraph,
        families: &[SpatialFamily],
    ) -> Result<(Vec<f64>, Mode), SceneError> {
        let start_family = self.family(graph, "start", &s.family)?;
        if let Some(o) = with.objects.iter().find(|o| s.joints.contains_key(&o.name)) {
            return Err(self.err(
                "start",
                format!(
                    "'{}' is an object: its start pose is the xyz and rpy of its [[object]]",
                    o.name
                ),
            ));
        }
        let mut q0 = self.joint_values(s, urdf)?;
        q0.extend(&with.start);
        let (q, theta) = self.onto_start_leaf(&families[start_family], q0)?;
        let robot = &with.robot;
        let (lo, hi) = (with.bounds.lower(), with.bounds.upper());
        if let Some(i) = (0..q.len()).find(|&i| !(lo[i]..=hi[i]).contains(&q[i])) {
            let name = robot.coordinates().get(i).map_or("?", |c| c.name.as_str());
            return Err(self.err(
                "start",
                format!(
                    "coordinate '{name}' = {} is outside its limits [{}, {}]",
                    q[i], lo[i], hi[i]
                ),
            ));
        }
        Ok((q, Mode::new(FamilyId(start_family as u32), theta)))
    }

    /// The configuration the start's joint values spell: every moving joint has finite
    /// values of the right count, and every name is a joint.
    fn joint_values(&self, s: &StartFile, robot: &Robot) -> Result<Vec<f64>, SceneError> {
        for k in s.joints.keys() {
            if robot.joint_index(k).is_none() {
                return Err(self.err("start", format!("unknown joint '{k}' in joints")));
            }
        }
        let mut q = robot.neutral();
        for j in robot.joints() {
            let n = j.kind.coordinates();
            let values: Vec<f64> = match s.joints.get(&j.name) {
                None if n == 0 => continue,
                None => {
                    return Err(self.err("start", format!("no value for joint '{}'", j.name)));
                }
                Some(JointValue::One(v)) => vec![*v],
                Some(JointValue::Many(v)) => v.clone(),
            };
            if values.len() != n {
                let hint = if n == 7 {
                    " (x, y, z, qw, qx, qy, qz)"
                } else {
                    ""
                };
                return Err(self.err(
                    "start",
                    format!(
                        "joint '{}' needs {n} value(s){hint}, got {}",
                        j.name,
                        values.len()
                    ),
                ));
            }
            self.finite("start", &format!("value of joint '{}'", j.name), &values)?;
            q[j.first_coordinate..j.first_coordinate + n].copy_from_slice(&values);
        }
        Ok(q)
    }
}
