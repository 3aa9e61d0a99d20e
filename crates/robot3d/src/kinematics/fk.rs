//! Forward kinematics: the world pose of every link for a configuration, written into a
//! [`Frames`] workspace (no allocation after it is made).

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
        for (joint, &columns) in self.joints.iter().zip(&self.axis_columns) {
            let parent = poses[joint.parent];
            let i = joint.first_coordinate;
            let local = match joint.kind {
                JointKind::Fixed => joint.origin,
                JointKind::Revolute | JointKind::Continuous => {
                    let (s, c) = q[i].sin_cos();
                    Transform {
                        rotation: rotate_about(&joint.origin.rotation, joint.axis, columns, c, s),
                        translation: joint.origin.translation,
                    }
                }
                JointKind::Prismatic => Transform {
                    rotation: joint.origin.rotation,
                    translation: add(
                        joint.origin.translation,
                        joint.origin.transform_vector(scale(joint.axis, q[i])),
                    ),
                },
                JointKind::Floating => joint.origin.compose(&Transform {
                    rotation: Mat3::from_quaternion([q[i + 3], q[i + 4], q[i + 5], q[i + 6]]),
                    translation: [q[i], q[i + 1], q[i + 2]],
                }),
            };
            poses[joint.child] = parent.compose(&local);
        }
    }
}

/// For an axis along +-z, +-x or +-y, the two columns a rotation about it mixes (in
/// right-handed order) and the axis' sign; `None` for any other axis.
pub(crate) fn axis_columns(axis: Vec3) -> Option<(usize, usize, f64)> {
    let unit = |k: usize| {
        let others = (0..3).filter(|&o| o != k).all(|o| axis[o] == 0.0);
        (others && axis[k].abs() == 1.0).then_some(axis[k])
    };
    if let Some(sign) = unit(2) {
        Some((0, 1, sign))
    } else if let Some(sign) = unit(0) {
        Some((1, 2, sign))
    } else {
        unit(1).map(|sign| (2, 0, sign))
    }
}

/// r * Rot(axis, angle) for the angle of cosine `c` and sine `s`: two columns mixed
/// (a' = c a + s b, b' = c b - s a) when `columns` (from [`axis_columns`]) says the axis
/// is a coordinate axis, the common case in URDF; Rodrigues' formula otherwise.
#[inline]
fn rotate_about(
    r: &Mat3,
    axis: Vec3,
    columns: Option<(usize, usize, f64)>,
    c: f64,
    s: f64,
) -> Mat3 {
    let Some((a, b, sign)) = columns else {
        return r.mul(&Mat3::from_axis_cos_sin(axis, c, s));
    };
    let s = s * sign;
    let mut out = *r;
    for row in &mut out.0 {
        let (x, y) = (row[a], row[b]);
        row[a] = c * x + s * y;
        row[b] = c * y - s * x;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_aligned_rotation_matches_rodrigues() {
        let r = Mat3::from_rpy([0.3, -1.1, 2.0]);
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
            let fast = rotate_about(&r, axis, axis_columns(axis), c, s);
            let slow = r.mul(&Mat3::from_axis_cos_sin(axis, c, s));
            for (x, y) in fast.0.iter().flatten().zip(slow.0.iter().flatten()) {
                assert!((x - y).abs() < 1e-14, "{axis:?}");
            }
        }
    }
}
