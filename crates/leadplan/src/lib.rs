//! The `leadplan` command: the front door of the workspace.
//!
//! One command solves a scene (shipped by name or a TOML file), prints what happened and
//! writes what was asked for: a plan file ([`plan_file`]), an SVG picture of the plan
//! ([`svg`]), a self-contained animated HTML page ([`html`]) and the learnt transition
//! weights. Other subcommands validate a plan file independently, render a scene with or
//! without a plan, draw one edge's learnt weights as a heat map, and list the shipped scenes.
//!
//! Exit codes ([`error::ExitCode`]): 0 solved / valid, 1 not solved / plan invalid, 2 bad
//! input, 3 internal error.
//!
//! Everything that knows the `domains` crate lives in [`scene`], so the rest of the crate
//! only sees plain shapes and names.

pub mod cli;
pub mod commands;
pub mod error;
pub mod html;
pub mod plan_file;
pub mod progress;
pub mod report;
pub mod scene;
pub mod svg;

pub use cli::Cli;
pub use error::{CliError, ExitCode};

/// Runs a parsed command line and returns the exit code to end with. Errors are returned,
/// not printed: `main` prints them as one report.
pub fn run(cli: Cli) -> Result<ExitCode, CliError> {
    commands::run(cli)
}
