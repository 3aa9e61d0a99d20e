//! `leadplan explain`: print the diagnosis of a run report written by `solve --report`.

use super::print;
use crate::cli::ExplainArgs;
use crate::error::{Error, ExitCode};
use crate::run_report::RunReport;

/// Runs `leadplan explain`.
pub fn run(args: &ExplainArgs) -> Result<ExitCode, Error> {
    let report = RunReport::read(&args.report)?;
    print(&format!(
        "scene        {}\nplanner      {}, seed {}\n{}",
        report.scene,
        report.planner,
        report.seed,
        report.diagnosis()
    ));
    Ok(ExitCode::Success)
}
