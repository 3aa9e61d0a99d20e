//! Sampling-based planning on one constraint manifold (one mode's leaf), DESIGN §3.2.
//!
//! This crate owns single-mode planning and nothing above it: the [`StateValidity`] seam
//! to collision checking, the ambient [`Space`] (bounds, weighted distance, interpolation),
//! the [`LeafContext`] that carries a leaf's constraint, validity, space, projector and
//! [`MotionValidator`] as one value (OMPL's `SpaceInformation`), the discrete geodesic
//! ([`Geodesic`], [`discrete_geodesic`]), an independent in-order path check
//! ([`check_path`]), a k-d tree ([`KdTree`]), and the [`SingleModePlanner`] trait with its
//! two planners, constrained [`RrtConnect`] and the persistent constrained [`Prm`] (one per
//! leaf, its [`Roadmap`] reused across queries), with count [`Budget`]s, [`PlanStats`] and
//! typed [`PlanFailure`]s. The module [`parity`] holds OMPL's constrained demo problems.
//!
//! Determinism: every planner takes the caller's RNG (`&mut dyn rand::RngCore`; the
//! workspace uses `rand_chacha::ChaCha8Rng`) and counts work instead of timing it, so a seed
//! gives the same path bit for bit. A wall-clock limit is an optional outer cap only.
//!
#![doc = include_str!("../README.md")]
// `!(x <= tol)` is deliberate throughout: it rejects NaN, which `x > tol` would accept.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod budget;
mod context;
mod endpoints;
mod geodesic;
mod motion;
mod nearest;
pub mod parity;
mod path_check;
mod prm;
mod roadmap;
mod rrt_connect;
mod run;
mod single_mode;
mod space;
mod stats;
mod tree;
mod validity;

pub use budget::{Budget, Endpoint, EndpointFault, PlanFailure};
pub use context::LeafContext;
pub use geodesic::{
    Geodesic, GeodesicConfig, GeodesicConfigError, GeodesicFailure, GeodesicStop, StepLimit, Walk,
    WalkEnd, discrete_geodesic,
};
pub use motion::{DiscreteMotionValidator, Motion, MotionCheck, MotionValidator};
pub use nearest::KdTree;
pub use path_check::{PathCheck, PathViolation, check_path};
pub use prm::{Prm, PrmConfig};
pub use roadmap::Roadmap;
pub use rrt_connect::{RrtConnect, RrtConnectConfig};
pub use single_mode::SingleModePlanner;
pub use space::{Metric, SegmentPoints, Space, SpaceError};
pub use stats::{PlanStats, SingleModePath, WorkCounters};
pub use validity::{AlwaysValid, StateValidity};
