//! Joints: how a body moves relative to its parent, and how many coordinates that takes.

use crate::geometry::{Pose, Vec2};

/// The kind of a joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointKind {
    /// No motion (0 coordinates).
    Fixed,
    /// Rotation about the joint origin (1 coordinate: the angle).
    Revolute,
    /// Translation along a unit axis of the joint frame (1 coordinate: the displacement).
    Prismatic {
        /// Unit axis in the joint frame.
        axis: Vec2,
    },
    /// Free planar motion: translation (x, y) in the joint frame, then rotation (3 coordinates).
    Planar,
}

impl JointKind {
    /// Number of configuration coordinates the joint uses.
    pub fn dof(&self) -> usize {
        match self {
            JointKind::Fixed => 0,
            JointKind::Revolute | JointKind::Prismatic { .. } => 1,
            JointKind::Planar => 3,
        }
    }

    /// The transform from the joint frame to the body frame for joint values `v`
    /// (`v.len() == self.dof()`).
    pub fn motion(&self, v: &[f64]) -> Pose {
        self.motion_at(v, 0)
    }

    /// [`motion`](Self::motion) for the joint whose coordinates start at `offset` in `q`
    /// (coordinates past the end of `q` taken as 0), without copying them out first: the
    /// form forward kinematics uses, the same poses bit for bit.
    #[inline]
    pub fn motion_at(&self, q: &[f64], offset: usize) -> Pose {
        let at = |k: usize| q.get(offset + k).copied().unwrap_or(0.0);
        match self {
            JointKind::Fixed => Pose::IDENTITY,
            JointKind::Revolute => Pose::new(0.0, 0.0, at(0)),
            JointKind::Prismatic { axis } => {
                let d = at(0);
                Pose::new(axis[0] * d, axis[1] * d, 0.0)
            }
            JointKind::Planar => Pose::new(at(0), at(1), at(2)),
        }
    }
}

/// A joint: its kind, where it sits in the parent frame, and the limits of its coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// The kind.
    pub kind: JointKind,
    /// The joint frame in the parent's frame (the world's for a root body).
    pub origin: Pose,
    /// `(lower, upper)` for each coordinate (`kind.dof()` entries).
    pub limits: Vec<(f64, f64)>,
}
