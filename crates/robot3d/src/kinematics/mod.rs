//! Kinematics of a [`Robot`](crate::Robot): forward kinematics of every link frame into a
//! preallocated [`Frames`] workspace (with the joints' fixed origins prepared once as
//! [`Offset`]s), analytic Jacobians of link points (position and
//! orientation rows), a memo of the last configuration's frames and Jacobians
//! (`cache`), and the unit-quaternion constraint of floating joints.

mod cache;
mod fk;
mod jacobian;
mod offset;
mod quaternion;

pub(crate) use cache::{Instance, with_memo};
pub(crate) use fk::JointPlan;
pub use fk::{Frames, KinematicsError};
pub use jacobian::PointJacobian;
pub(crate) use offset::Offset;
pub use quaternion::UnitQuaternions;
