//! leadplan: the front door of the workspace, as a library and as the `leadplan` command.
//!
//! [`Setup`] (the role of OMPL's `SimpleSetup`) is the one entry point every user path goes
//! through — the command, the benchmark harness, the integration tests and the examples:
//! it loads a scene (shipped by name or a TOML file, with the digest of its meaning), holds
//! the planner settings and the lead strategy, solves one query or several (optionally
//! keeping the learnt weights and roadmaps between them, or starting from a saved prior),
//! validates plans independently, reads and writes plan files ([`plan_file`]) and weights
//! files, and hands out the drawable geometry and the pictures ([`svg`], [`html`]).
//!
//! The command ([`cli`], [`commands`]) is a thin layer on it. Exit codes
//! ([`error::ExitCode`]): 0 solved / valid, 1 not solved / plan invalid, 2 bad input,
//! 3 internal error.
//!
#![doc = include_str!("../README.md")]

pub mod cli;
pub mod commands;
pub mod config_file;
pub mod error;
pub mod html;
pub mod info;
mod json_file;
pub mod panic;
pub mod plan_file;
pub mod preflight;
pub mod progress;
pub mod report;
pub mod run_report;
pub mod scene;
pub mod scene_digest;
pub mod setup;
pub mod svg;
pub mod view3d;

pub use cli::Cli;
pub use error::{Error, ExitCode};
pub use multimodal_planner::{
    PlannerConfig, PreflightWarning, ProbeConfig, Query, QueryStart, StopFlag, StrategyKind,
    ValidatorConfig,
};
pub use plan_file::PlanFile;
pub use setup::{Invalid, Setup, Solution, ValidPlan};

/// Runs a parsed command line and returns the exit code to end with. Errors are returned,
/// not printed: `main` prints them as one report.
pub fn run(cli: Cli) -> Result<ExitCode, Error> {
    commands::run(cli)
}
