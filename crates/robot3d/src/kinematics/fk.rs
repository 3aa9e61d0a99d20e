//! Forward kinematics: the world pose of every link for a configuration, written into a
//! [`Frames`] workspace (no allocation after it is made).

use crate::math::{Mat3, Transform, add, scale};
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
        for joint in &self.joints {
            let at = poses[joint.parent].compose(&joint.origin);
            let i = joint.first_coordinate;
            poses[joint.child] = match joint.kind {
                JointKind::Fixed => at,
                JointKind::Revolute | JointKind::Continuous => {
                    let (s, c) = q[i].sin_cos();
                    Transform {
                        rotation: at.rotation.mul(&Mat3::from_axis_cos_sin(joint.axis, c, s)),
                        translation: at.translation,
                    }
                }
                JointKind::Prismatic => Transform {
                    rotation: at.rotation,
                    translation: add(at.translation, at.transform_vector(scale(joint.axis, q[i]))),
                },
                JointKind::Floating => at.compose(&Transform {
                    rotation: Mat3::from_quaternion([q[i + 3], q[i + 4], q[i + 5], q[i + 6]]),
                    translation: [q[i], q[i + 1], q[i + 2]],
                }),
            };
        }
    }
}
