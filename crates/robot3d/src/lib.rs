//! 3-D robots for leadplan: kinematic trees read from URDF, forward kinematics and analytic
//! Jacobians, floating bodies in SE(3) and collision checking with parry3d.
//!
//! This crate owns the 3-D robot layer and nothing above it: [`Robot`] (links, joints and
//! the configuration layout, read by [`Robot::from_urdf_file`] with typed [`UrdfError`]s
//! within the ranges of [`urdf_limits`]),
//! [`Frames`] (forward kinematics into a preallocated workspace), point Jacobians
//! ([`Robot::point_jacobian`], [`PointJacobian`]), the unit-quaternion rows of floating
//! joints ([`UnitQuaternions`], a `constraint_manifold::Constraint`), the [`Collider`]
//! (obstacles, self-collision with adjacent and listed exemptions, `is_valid(q)`, and
//! per-mode [`ContactRule`]s that exempt pairs or let them touch within a tolerance) and the
//! robots shipped with the project ([`shipped`]), movable objects as links on floating
//! joints ([`Robot::with_objects`]), and the 3-D mode families
//! ([`families::PointOnSegment`], [`families::FrameInBox`], [`families::ObjectOnRectangle`],
//! [`families::ObjectHeld`]). It knows no planner, mode or scene file.
//!
#![doc = include_str!("../README.md")]

mod collision;
pub mod families;
mod kinematics;
pub mod math;
mod objects;
mod robot;
pub mod shipped;
mod urdf;

pub use collision::{
    Collider, CollisionError, CollisionWorkspace, Contact, ContactRule, ContactSpec, NearMiss,
    Obstacle, segment_distance,
};
pub use kinematics::{Frames, KinematicsError, PointJacobian, UnitQuaternions};
pub use math::{Mat3, Transform, Vec3};
pub use objects::{FreeBody, ObjectError, pose_coordinates};
pub use robot::{CollisionShape, Coordinate, Geometry, Joint, JointKind, Link, Robot};
pub use urdf::limits as urdf_limits;
pub use urdf::{RangeLimit, UrdfError};
