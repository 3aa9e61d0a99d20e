//! Manifold constraints for sampling-based motion planning.
//!
//! This crate owns the numerics of constrained configuration spaces and nothing else: the
//! [`Constraint`] trait (F: R^n -> R^k and its Jacobian), stacking constraints into
//! intersections ([`Stacked`], [`Intersection`]), Newton projection with the minimum-norm
//! step J^+ F ([`Projector`]), tangent-space bases ([`tangent_basis`]), sampling on a
//! manifold ([`sample_on_manifold`]), the configuration box ([`Bounds`], whose
//! [`CoordinateKind`]s say which coordinates are angles and how they wrap), a Jacobian
//! checker ([`check_jacobian`]) and the check of a numeric setting ([`finite_above`]). It
//! knows no geometry, collision or planning policy.
//!
#![doc = include_str!("../README.md")]

mod bounds;
mod check;
mod constraint;
pub mod example_constraints;
mod intersection;
mod jacobian_check;
mod min_norm;
mod projection;
mod sampling;
mod tangent;

pub use bounds::{
    Bounds, BoundsError, CoordinateKind, circle_distance, sample_interval, short_way,
};
pub use check::finite_above;
pub use constraint::{Constraint, finite_difference_jacobian, norm};
pub use intersection::{Intersection, StackError, Stacked};
pub use jacobian_check::{JacobianReport, check_jacobian};
pub use min_norm::{DAMPED_CODIM, SMALL_CODIM, StepMethod, damped_step, minimum_norm_step};
pub use projection::{
    Projected, ProjectionConfig, ProjectionConfigError, ProjectionError, ProjectionOptions,
    ProjectionStats, Projector,
};
pub use sampling::{Neighbourhood, SamplingError, sample_near_on_manifold, sample_on_manifold};
pub use tangent::{TangentBasis, TangentError, tangent_basis};
