//! `leadplan render`: the scene alone, or with a plan of it, as SVG; an output ending in
//! `.html` is the animated page.

use super::{check_writable, write_output};
use crate::cli::RenderArgs;
use crate::error::{CliError, ExitCode};
use crate::plan_file::PlanFile;

/// Runs `leadplan render`.
pub fn run(args: &RenderArgs) -> Result<ExitCode, CliError> {
    let html = args
        .output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("html") || e.eq_ignore_ascii_case("htm"));
    let what = if html { "HTML page" } else { "SVG picture" };
    check_writable(what, &args.output)?;
    let scene = crate::scene::load(&args.scene)?;
    let plan = match &args.plan {
        Some(p) => {
            let plan = PlanFile::read(p)?;
            let file = p.display().to_string();
            plan.check_scene(&scene, &file)?;
            // Resolve the family names now so that a broken plan is reported, not drawn.
            plan.to_path(&scene, &file)?;
            Some(plan)
        }
        None => None,
    };
    let text = match (&plan, html) {
        (Some(plan), true) => crate::html::render(&scene, plan),
        (None, true) => {
            return Err(CliError::Usage {
                message: "an HTML page animates a plan: --plan is missing".to_string(),
                fix: "add --plan plan.json, or write an .svg".to_string(),
            });
        }
        (Some(plan), false) => crate::svg::plan::render(&scene, plan),
        (None, false) => crate::svg::scene::render(&scene),
    };
    write_output(what, &args.output, &text)?;
    Ok(ExitCode::Success)
}
