//! The synergistic multi-modal planner of Kingston, Wells, Moll and Kavraki (ICRA 2020).
//!
//! This crate owns the tree search over (configuration, mode) nodes, transition sampling
//! by projection onto the intersection of two leaves, the [`MultiModalProblem`] trait that
//! domains implement, the independent plan validator, and the simplifier of multi-modal
//! paths ([`Simplifier`]). It knows no geometry: a domain
//! supplies constraints, co-parameter maps, validity and the transition graph.
//!
#![doc = include_str!("../README.md")]

mod breakdown;
mod config;
mod experience;
mod leaf;
mod leaves;
mod mode;
mod planner;
mod preflight;
mod problem;
mod progress;
mod query;
mod report;
mod simplify;
mod stop;
pub mod toy;
mod transition;
mod tree;
mod validate;
mod warnings;

pub use breakdown::{CellProgress, FamilyProgress};
pub use config::{ConfigError, LeafPlannerKind, PlannerConfig, UnknownLeafPlanner};
pub use experience::Experience;
pub use lead_planner::StrategyKind;
pub use leaf::{GenericLeaf, coparameter_of, leaf_of};
pub use mode::{Goal, Mode, MultiModalPath, PathSegment};
pub use planner::{Planner, planning_graph};
pub use problem::MultiModalProblem;
pub use progress::{EdgeProgress, SearchProgress, most_failed};
pub use query::{Query, QueryStart, Task, WithQuery};
pub use report::{PlanOutcome, PlanReport, ProblemError, SearchFailure, SearchStats};
pub use simplify::{
    Simplified, Simplifier, SimplifyConfig, SimplifyCounts, SimplifyError, SimplifyOutcome,
    SimplifyReport, path_length, simplify,
};
pub use stop::StopFlag;
pub use validate::{PathLocation, ValidatorConfig, Violation, validate};
pub use warnings::{PreflightWarning, ProbeConfig, preflight_warnings};

/// The types [`forward_domain!`] names, for crates that do not depend on their crates.
#[doc(hidden)]
pub mod forwarded {
    pub use constraint_manifold::{Bounds, Constraint};
    pub use transition_graph::{FamilyId, TransitionGraph};
}
