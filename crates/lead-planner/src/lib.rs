#![doc = include_str!("../README.md")]
//!
//! # Modules
//! - [`strategy`]: the [`LeadStrategy`] trait, [`StrategyKind`], [`build_strategy`].
//! - [`lead`]: [`LeadQuery`], [`Lead`], [`LeadStep`], [`Target`], [`Attempt`].
//! - [`uniform`], [`dijkstra`], [`augmented`]: the three strategies; [`weighted`]: the one
//!   type ([`Weighted`]) Dijkstra and Augmented are, per family or per cell.
//! - [`graphs`]: the long-monkey family graph, the lead benchmark's problem.
//! - [`error`]: [`LeadError`], with the typed "no lead" result.
//!
//! Inside: the lead graph over (family, cell) vertices, built once per graph
//! shape, and a Dijkstra over it whose ties are broken by a per-query random
//! vertex rank from the caller's RNG (reproducible for a seed).

pub mod augmented;
pub mod dijkstra;
pub mod error;
pub mod graphs;
pub mod lead;
mod lead_graph;
mod search;
pub mod strategy;
#[cfg(test)]
mod test_support;
pub mod uniform;
pub mod weighted;

pub use augmented::Augmented;
pub use dijkstra::Dijkstra;
pub use error::LeadError;
pub use lead::{Attempt, Lead, LeadQuery, LeadStep, Target};
pub use strategy::{
    LeadStrategy, StrategyKind, UnknownStrategy, build_strategy, strategy_with_weights,
};
pub use transition_graph::{CellIndex, FamilyId, Outcome};
pub use uniform::Uniform;
pub use weighted::Weighted;
