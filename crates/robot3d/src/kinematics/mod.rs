//! Kinematics of a [`Robot`](crate::Robot): forward kinematics of every link frame into a
//! preallocated [`Frames`] workspace, analytic Jacobians of link points (position and
//! orientation rows), and the unit-quaternion constraint of floating joints.

mod fk;
mod jacobian;
mod quaternion;

pub(crate) use fk::axis_columns;
pub use fk::{Frames, KinematicsError};
pub use jacobian::PointJacobian;
pub use quaternion::UnitQuaternions;
