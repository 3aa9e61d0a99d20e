//! The subcommands, one module each, and the helpers they share: reading settings files,
//! checking and writing outputs, printing.

pub mod render;
pub mod scenes;
pub mod solve;
pub mod validate;
pub mod weights;

use crate::cli::{Cli, Command};
use crate::error::{CliError, ExitCode};
use multimodal_planner::PlannerConfig;
use std::io::Write;
use std::path::Path;

/// Runs the command of `cli`.
pub fn run(cli: Cli) -> Result<ExitCode, CliError> {
    match cli.command {
        Command::Solve(a) => solve::run(&a),
        Command::Validate(a) => validate::run(&a),
        Command::Render(a) => render::run(&a),
        Command::Weights(a) => weights::run(&a),
        Command::Scenes => scenes::run(),
    }
}

/// Prints `text` to standard output (a closed pipe is not an error worth a panic).
pub fn print(text: &str) {
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes());
    let _ = out.flush();
}

/// Reads planner settings from a TOML file (every field optional; unknown keys rejected).
pub fn read_config(path: &Path) -> Result<PlannerConfig, CliError> {
    let text =
        std::fs::read_to_string(path).map_err(|e| CliError::read("planner config", path, &e))?;
    let config: PlannerConfig = toml::from_str(&text).map_err(|e| {
        let location = match e.span() {
            Some(span) => {
                let (line, column) = domains::scene::line_column(&text, span.start);
                format!("{}:{line}:{column}", path.display())
            }
            None => path.display().to_string(),
        };
        CliError::Malformed {
            what: "planner config",
            location,
            message: e.message().trim().to_string(),
            fix: "use the field names of PlannerConfig (see crates/multimodal-planner), e.g. \
                  `goal_bias = 0.1` or `[weights]` `cells_per_dim = 10`"
                .to_string(),
        }
    })?;
    config.validate().map_err(|e| CliError::Malformed {
        what: "planner config",
        location: path.display().to_string(),
        message: e.to_string(),
        fix: "change the value named above".to_string(),
    })?;
    Ok(config)
}

/// Checks, before any work, that `path` can be written: its folder exists and it is not a
/// folder itself.
pub fn check_writable(what: &'static str, path: &Path) -> Result<(), CliError> {
    let fail = |message: &str| CliError::Write {
        what,
        path: path.display().to_string(),
        message: message.to_string(),
    };
    if path.is_dir() {
        return Err(fail("it is a folder"));
    }
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() && !dir.is_dir() => Err(fail(&format!(
            "the folder {} does not exist",
            dir.display()
        ))),
        _ => Ok(()),
    }
}

/// Writes `contents` to `path`.
pub fn write_output(what: &'static str, path: &Path, contents: &str) -> Result<(), CliError> {
    std::fs::write(path, contents).map_err(|e| CliError::write(what, path, &e))
}
