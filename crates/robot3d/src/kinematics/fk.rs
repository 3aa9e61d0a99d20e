//! Forward kinematics: the world pose of every link for a configuration, written into a
//! [`Frames`] workspace (no allocation after it is made).

use super::offset::{Axis, Offset, Turn};
use crate::math::{Mat3, Transform, Vec3, add, scale};
use crate::robot::{JointKind, Robot};

/// The configuration or workspace does not fit the robot.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum KinematicsError {
    /// The configuration has the wrong length.
    #[error("configuration has {got} coordinates, the robot has {expected}")]
    Dimension {
        /// The robot's dof.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// The workspace was made for a robot with another number of links.
    #[error("frames workspace holds {got} links, the robot has {expected}")]
    Workspace {
        /// The robot's link count.
        expected: usize,
        /// The workspace's.
        got: usize,
    },
    /// A link index is out of range.
    #[error("link {link} does not exist (the robot has {links})")]
    Link {
        /// The index given.
        link: usize,
        /// The robot's link count.
        links: usize,
    },
}

/// World poses of a robot's links, in link order (see [`Robot::forward_kinematics`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Frames {
    pub(crate) poses: Vec<Transform>,
}

impl Frames {
    /// A workspace for `robot` (all identities until filled).
    pub fn new(robot: &Robot) -> Frames {
        Frames {
            poses: vec![Transform::IDENTITY; robot.links().len()],
        }
    }

    /// The world pose of link `link` (panics when out of range, like slice indexing).
    pub fn link(&self, link: usize) -> &Transform {
        &self.poses[link]
    }

    /// All link poses, in link order.
    pub fn poses(&self) -> &[Transform] {
        &self.poses
    }
}

impl Robot {
    /// Computes the world pose of every link at configuration `q` into `frames`.
    pub fn forward_kinematics(
        &self,
        q: &[f64],
        frames: &mut Frames,
    ) -> Result<(), KinematicsError> {
        self.check(q, frames)?;
        self.fk_into(q, &mut frames.poses);
        Ok(())
    }

    /// Checks `q` and `frames` against the robot.
    pub(crate) fn check(&self, q: &[f64], frames: &Frames) -> Result<(), KinematicsError> {
        if q.len() != self.dof() {
            return Err(KinematicsError::Dimension {
                expected: self.dof(),
                got: q.len(),
            });
        }
        if frames.poses.len() != self.links.len() {
            return Err(KinematicsError::Workspace {
                expected: self.links.len(),
                got: frames.poses.len(),
            });
        }
        Ok(())
    }

    /// Forward kinematics into `poses` (length: the link count; `q` of length dof).
    pub(crate) fn fk_into(&self, q: &[f64], poses: &mut [Transform]) {
        poses[0] = self.base;
        for (joint, plan) in self.joints.iter().zip(&self.plans) {
            let parent = poses[joint.parent];
            let i = joint.first_coordinate;
            poses[joint.child] = match joint.kind {
                JointKind::Fixed => plan.origin.after(&parent),
                JointKind::Revolute | JointKind::Continuous => {
                    let (s, c) = q[i].sin_cos();
                    Transform {
                        rotation: plan.revolve(&parent.rotation, joint.axis, c, s),
                        translation: plan.origin.translate(&parent),
                    }
                }
                JointKind::Prismatic => parent.compose(&Transform {
                    rotation: joint.origin.rotation,
                    translation: add(
                        joint.origin.translation,
                        joint.origin.transform_vector(scale(joint.axis, q[i])),
                    ),
                }),
                JointKind::Floating => parent.compose(&joint.origin.compose(&Transform {
                    rotation: Mat3::from_quaternion([q[i + 3], q[i + 4], q[i + 5], q[i + 6]]),
                    translation: [q[i], q[i + 1], q[i + 2]],
                })),
            };
        }
    }
}

/// What forward kinematics prepares per joint when the robot is built (see
/// [`JointPlan::new`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct JointPlan {
    /// The joint's origin.
    pub(crate) origin: Offset,
    /// The coordinate axis the motion axis lies along and its sign, if it does.
    pub(crate) axis: Option<(Axis, f64)>,
}

impl JointPlan {
    /// The plan of a joint with this origin and axis.
    pub(crate) fn new(origin: Transform, axis: Vec3) -> JointPlan {
        JointPlan {
            origin: Offset::new(origin),
            axis: unit_axis(axis),
        }
    }

    /// The child's rotation for a revolute joint at the angle of cosine `c` and sine `s`
    /// below a parent of rotation `parent`: parent * origin * Rot(axis, angle).
    ///
    /// When the axis is a coordinate axis (the common case in URDF) and the origin's
    /// rotation is the identity or about a coordinate axis, both factors only mix two
    /// columns: (parent * origin) * Rot, 12 products instead of a 3x3 product. Otherwise
    /// parent * (origin * Rot), with Rodrigues' formula for an oblique axis.
    #[inline]
    fn revolve(&self, parent: &Mat3, axis: Vec3, c: f64, s: f64) -> Mat3 {
        match (self.axis, self.origin.turn) {
            (Some((a, sign)), Turn::None | Turn::About { .. }) => {
                a.turn(&self.origin.rotate(parent), c, s * sign)
            }
            (Some((a, sign)), Turn::General) => {
                parent.mul(&a.turn(&self.origin.transform.rotation, c, s * sign))
            }
            (None, _) => parent.mul(
                &self
                    .origin
                    .transform
                    .rotation
                    .mul(&Mat3::from_axis_cos_sin(axis, c, s)),
            ),
        }
    }
}

/// For an axis along +-x, +-y or +-z, that coordinate axis and the sign; `None` for any
/// other axis.
fn unit_axis(axis: Vec3) -> Option<(Axis, f64)> {
    [Axis::Z, Axis::X, Axis::Y].into_iter().find_map(|a| {
        let k = a.index();
        let others = (0..3).filter(|&o| o != k).all(|o| axis[o] == 0.0);
        (others && axis[k].abs() == 1.0).then_some((a, axis[k]))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_aligned_rotation_matches_rodrigues() {
        let (s, c) = 0.7f64.sin_cos();
        for axis in [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [-1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, -1.0],
            [0.6, 0.0, 0.8],
        ] {
            let parent = Transform::from_xyz_rpy([0.5, -0.4, 1.0], [-0.8, 0.3, 1.9]);
            for rpy in [
                [0.0; 3],
                [1.2, 0.0, 0.0],
                [0.0, 0.0, -0.3],
                [0.2, 0.5, -0.9],
            ] {
                let origin = Transform::from_xyz_rpy([0.1, 0.0, 0.2], rpy);
                let fast = JointPlan::new(origin, axis).revolve(&parent.rotation, axis, c, s);
                let want = parent
                    .rotation
                    .mul(&origin.rotation)
                    .mul(&Mat3::from_axis_cos_sin(axis, c, s));
                for (x, y) in fast.0.iter().flatten().zip(want.0.iter().flatten()) {
                    assert!((x - y).abs() < 1e-14, "{axis:?} {rpy:?}");
                }
            }
        }
        assert_eq!(unit_axis([0.0, -1.0, 0.0]), Some((Axis::Y, -1.0)));
        assert_eq!(unit_axis([0.6, 0.0, 0.8]), None);
    }
}
