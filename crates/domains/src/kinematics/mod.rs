//! Planar kinematic trees: bodies joined to their parents (or the world) by revolute,
//! prismatic, planar or fixed joints; forward kinematics on the stack; analytic Jacobians
//! of points and angles of bodies; the frames of the last configuration shared between
//! the leaf constraint and the collision check ([`KinematicTree::with_frames`]).

mod joint;
mod shared_frames;
mod tree;

pub use joint::{Joint, JointKind};
pub use tree::{BodySpec, Frames, KinematicTree, KinematicsError, MAX_BODIES, MAX_DOF};
