//! Planar kinematic trees: bodies joined to their parents (or the world) by revolute,
//! prismatic, planar or fixed joints; forward kinematics on the stack; analytic Jacobians
//! of points and angles of bodies.

mod joint;
mod tree;

pub use joint::{Joint, JointKind};
pub use tree::{BodySpec, Frames, KinematicTree, KinematicsError, MAX_BODIES, MAX_DOF};
