//! `leadplan validate`: the independent validator on a plan file, after checking that the
//! plan was made for the scene given.

use super::{print, read_config};
use crate::cli::ValidateArgs;
use crate::error::{CliError, ExitCode};
use crate::plan_file::PlanFile;
use multimodal_planner::{ValidatorConfig, validate};

/// Runs `leadplan validate`.
pub fn run(args: &ValidateArgs) -> Result<ExitCode, CliError> {
    let scene = crate::scene::load(&args.scene)?;
    let file = args.plan.display().to_string();
    let plan = PlanFile::read(&args.plan)?;
    plan.check_scene(&scene, &file)?;
    let validator = match &args.config {
        Some(p) => ValidatorConfig::for_planner(&read_config(p)?),
        None => ValidatorConfig::default(),
    };
    let Some(path) = plan.to_path(&scene, &file)? else {
        print(&format!(
            "invalid: {file} holds no path (the solve failed: {})\n",
            plan.failure.as_deref().unwrap_or("no reason recorded")
        ));
        return Ok(ExitCode::Failure);
    };
    match validate(&scene.scene, &path, &validator) {
        Ok(()) => {
            print(&format!(
                "valid: {} segments, {} configurations, {} mode changes on scene {}\n",
                path.segments.len(),
                path.configuration_count(),
                path.mode_changes(),
                scene.name
            ));
            Ok(ExitCode::Success)
        }
        Err(v) => {
            print(&format!("invalid: {v}\n"));
            Ok(ExitCode::Failure)
        }
    }
}
