//! The subcommands, one module each, and the helpers they share: reading settings files,
//! checking and writing outputs, printing.

pub mod explain;
pub mod info;
pub mod render;
pub mod scenes;
pub mod solve;
pub mod validate;
pub mod weights;

use crate::cli::{Cli, Command};
use crate::error::{Error, ExitCode};
use std::io::Write;
use std::path::Path;

/// Runs the command of `cli`.
pub fn run(cli: Cli) -> Result<ExitCode, Error> {
    match cli.command {
        Command::Solve(a) => solve::run(&a),
        Command::Validate(a) => validate::run(&a),
        Command::Render(a) => render::run(&a),
        Command::Weights(a) => weights::run(&a),
        Command::Scenes => scenes::run(),
        Command::Info(a) => info::run(&a),
        Command::Explain(a) => explain::run(&a),
    }
}

/// Prints `text` to standard output (a closed pipe is not an error worth a panic).
pub fn print(text: &str) {
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes());
    let _ = out.flush();
}

/// Checks, before any work, that `path` can be written: its folder exists and it is not a
/// folder itself.
pub fn check_writable(what: &'static str, path: &Path) -> Result<(), Error> {
    let fail = |message: &str| Error::Write {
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

/// Prints `setup`'s preflight warnings, probed with `args.probe_tries` tries; under
/// `args.strict` they are an error instead.
pub fn preflight(setup: &mut crate::Setup, args: &crate::cli::PreflightArgs) -> Result<(), Error> {
    setup.set_probe(multimodal_planner::ProbeConfig {
        count: args.probe_tries,
        ..setup.probe()
    })?;
    let warnings = setup.preflight()?;
    if args.strict && !warnings.is_empty() {
        return Err(Error::Preflight {
            scene: setup.name().to_string(),
            warnings,
        });
    }
    print(&crate::preflight::text(&warnings));
    Ok(())
}

/// Writes `contents` to `path`.
pub fn write_output(what: &'static str, path: &Path, contents: &str) -> Result<(), Error> {
    std::fs::write(path, contents).map_err(|e| Error::write(what, path, &e))
}
