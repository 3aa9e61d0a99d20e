//! `leadplan validate`: the independent validator on a plan file, after checking that the
//! plan was made for the scene given.

use super::print;
use crate::cli::ValidateArgs;
use crate::error::{Error, ExitCode};
use crate::setup::{Invalid, Setup};
use multimodal_planner::ValidatorConfig;

/// Runs `leadplan validate`.
pub fn run(args: &ValidateArgs) -> Result<ExitCode, Error> {
    let mut setup = Setup::new(&args.scene)?;
    let file = args.plan.display().to_string();
    let plan = setup.read_plan(&args.plan)?;
    if let Some(p) = &args.config {
        setup.read_config(p)?;
    }
    let validator = ValidatorConfig::for_planner(setup.config());
    match setup.validate(&plan, &validator)? {
        Ok(valid) => {
            let path = &valid.path;
            print(&format!(
                "valid: {} segments, {} configurations, {} mode changes on scene {}\n",
                path.segments.len(),
                path.configuration_count(),
                path.mode_changes(),
                setup.name()
            ));
            Ok(ExitCode::Success)
        }
        Err(Invalid::NoPath(reason)) => {
            print(&format!(
                "invalid: {file} holds no path (the solve failed: {reason})\n"
            ));
            Ok(ExitCode::Failure)
        }
        Err(Invalid::Violation(v)) => {
            print(&format!("invalid: {v}\n"));
            Ok(ExitCode::Failure)
        }
    }
}
