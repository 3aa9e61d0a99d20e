//! Movable rigid objects as links of a robot's tree ([`Robot::with_objects`]): each object
//! becomes one more link on a floating joint from the root, whose seven coordinates
//! (x, y, z, qw, qx, qy, qz) are the object's pose in the world. So one configuration vector
//! holds the robot and its objects, the families of [`crate::families`] (an object on a
//! rectangle, an object held) constrain objects as they constrain links, and the
//! [`Collider`](crate::Collider) checks objects against the robot, the obstacles and each
//! other (a floating joint joins nothing physically, so it exempts no pair).

use crate::math::Transform;
use crate::robot::{CollisionShape, Geometry, Joint, JointKind, Link, Robot};

/// A movable rigid object: a name and its collision shapes in its own frame.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeBody {
    /// The object's name: its link's and its floating joint's (so its coordinates are
    /// `name.x` ... `name.qz`).
    pub name: String,
    /// Collision geometry in the object's frame (at least one shape).
    pub shapes: Vec<CollisionShape>,
}

/// Why objects could not be added to a robot.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ObjectError {
    /// The name is already a link or joint of the robot, or another object's.
    #[error("object \"{0}\": the name is already a link or joint of the robot or an object")]
    NameTaken(String),
    /// The object has no collision shape.
    #[error("object \"{0}\" has no shape")]
    NoShape(String),
    /// A shape's pose or size is not finite, or a size is not positive.
    #[error("object \"{0}\": every shape needs a finite pose and positive, finite sizes")]
    BadShape(String),
}

impl Robot {
    /// This robot with `objects` appended, each a link on a floating joint from the root
    /// (after every existing link and joint, so existing indices and coordinates keep
    /// their places and each object's seven coordinates follow them in order). The joint's
    /// origin undoes the robot's base, so an object's coordinates are its world pose.
    pub fn with_objects(&self, objects: &[FreeBody]) -> Result<Robot, ObjectError> {
        let mut links = self.links.clone();
        let mut joints = self.joints.clone();
        let mut next_coordinate = self.dof();
        let origin = self.base.inverse();
        for o in objects {
            let taken =
                links.iter().any(|l| l.name == o.name) || joints.iter().any(|j| j.name == o.name);
            if taken {
                return Err(ObjectError::NameTaken(o.name.clone()));
            }
            if o.shapes.is_empty() {
                return Err(ObjectError::NoShape(o.name.clone()));
            }
            if !o.shapes.iter().all(shape_is_sound) {
                return Err(ObjectError::BadShape(o.name.clone()));
            }
            joints.push(Joint {
                name: o.name.clone(),
                kind: JointKind::Floating,
                origin,
                axis: [0.0, 0.0, 1.0],
                parent: 0,
                child: links.len(),
                limits: (0.0, 0.0),
                first_coordinate: next_coordinate,
            });
            next_coordinate += JointKind::Floating.coordinates();
            links.push(Link {
                name: o.name.clone(),
                parent_joint: Some(joints.len() - 1),
                collision: o.shapes.clone(),
            });
        }
        Ok(Robot::assemble(self.name.clone(), links, joints).with_base(self.base))
    }
}

/// A shape's pose is finite and its sizes positive and finite (a capsule's half length
/// may be zero).
fn shape_is_sound(s: &CollisionShape) -> bool {
    let pose = s.origin.translation.iter().all(|v| v.is_finite())
        && s.origin.rotation.0.iter().flatten().all(|v| v.is_finite());
    let sizes = match s.geometry {
        Geometry::Capsule {
            radius,
            half_length,
        } => radius > 0.0 && half_length >= 0.0 && half_length.is_finite(),
        g => g.dimensions().iter().all(|&v| v > 0.0),
    };
    pose && sizes && s.geometry.dimensions().iter().all(|v| v.is_finite())
}

/// The seven coordinates (x, y, z, qw, qx, qy, qz) of a floating joint at `pose`.
pub fn pose_coordinates(pose: &Transform) -> [f64; 7] {
    let [w, x, y, z] = pose.rotation.to_quaternion();
    let t = pose.translation;
    [t[0], t[1], t[2], w, x, y, z]
}
