//! `leadplan render`: the scene alone, or with a plan of it, as SVG; an output ending in
//! `.html` is the animated page.

use super::{check_writable, write_output};
use crate::cli::RenderArgs;
use crate::error::{Error, ExitCode};
use crate::setup::Setup;

/// Runs `leadplan render`.
pub fn run(args: &RenderArgs) -> Result<ExitCode, Error> {
    let html = args
        .output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("html") || e.eq_ignore_ascii_case("htm"));
    let what = if html { "HTML page" } else { "SVG picture" };
    check_writable(what, &args.output)?;
    let setup = Setup::new(&args.scene)?;
    // Read and checked now, so that a broken plan is reported, not drawn.
    let plan = match &args.plan {
        Some(p) => Some(setup.read_plan(p)?),
        None => None,
    };
    let text = match (&plan, html) {
        (Some(plan), true) => setup.html(plan),
        (None, true) => {
            return Err(Error::Usage {
                message: "an HTML page animates a plan: --plan is missing".to_string(),
                fix: "add --plan plan.json, or write an .svg".to_string(),
            });
        }
        (plan, false) => setup.svg(plan.as_ref()),
    };
    write_output(what, &args.output, &text)?;
    Ok(ExitCode::Success)
}
