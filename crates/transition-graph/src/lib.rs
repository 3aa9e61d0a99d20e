#![doc = include_str!("../README.md")]
//!
//! # Modules
//! - [`ids`]: `FamilyId`, `EdgeId`, `CellIndex`.
//! - [`grid`]: the co-parameter grid of a family (theta -> cell, cell -> box).
//! - [`family`]: a mode family as data.
//! - [`graph`]: the directed family graph on petgraph.
//! - [`config`]: every constant of the update rule, validated.
//! - [`outcome`]: the outcome of one attempt.
//! - [`weights`]: the per-edge weight tables and the update rule.
//! - [`persist`]: save and load (JSON, TOML).
//! - [`matrix`]: one edge's table as a matrix for plotting.
//! - [`error`]: the error types.

pub mod config;
pub mod digest;
mod dropoff;
pub mod error;
pub mod family;
pub mod graph;
pub mod grid;
pub mod ids;
pub mod matrix;
pub mod outcome;
pub mod persist;
pub mod weights;

pub use config::{DEFAULT_CELLS_PER_DIM, WeightConfig};
pub use digest::{Fnv1a64, fnv1a64};
pub use error::{ConfigError, GraphError, GridError, LoadError, WeightError};
pub use family::ModeFamily;
pub use graph::TransitionGraph;
pub use grid::{CellGrid, MAX_CELLS_PER_FAMILY};
pub use ids::{CellIndex, EdgeId, FamilyId};
pub use matrix::EdgeMatrix;
pub use outcome::Outcome;
pub use persist::{FORMAT_VERSION, SavedEdge, SavedWeights};
pub use weights::{
    CellLayout, MAX_TABLE_ENTRIES, MAX_TOTAL_CELLS, MEMORY_BUDGET_BYTES, TableInfo, TableSize,
    TransitionWeights,
};
