//! `leadplan solve`: solve a scene, print the report, write what was asked, and exit 0
//! only when solved.

use super::{check_writable, print, read_config, write_output};
use crate::cli::{PlannerChoice, SolveArgs};
use crate::error::{CliError, ExitCode};
use crate::plan_file::PlanFile;
use multimodal_planner::{Planner, PlannerConfig, SearchFailure, ValidatorConfig};
use std::time::Instant;

/// Runs `leadplan solve`.
pub fn run(args: &SolveArgs) -> Result<ExitCode, CliError> {
    if args.weights.is_some() && args.planner == PlannerChoice::Uniform {
        return Err(CliError::Usage {
            message: "--weights needs a planner that learns weights".to_string(),
            fix: "use --planner augmented or --planner dijkstra, or drop --weights".to_string(),
        });
    }
    if let Some(t) = args.time_limit {
        if !(t.is_finite() && t > 0.0) {
            return Err(CliError::Usage {
                message: format!("--time-limit must be a positive number of seconds, got {t}"),
                fix: "e.g. --time-limit 30".to_string(),
            });
        }
    }
    let outputs = [
        ("plan file", &args.plan),
        ("SVG picture", &args.svg),
        ("HTML page", &args.html),
        ("weights file", &args.weights),
    ];
    for (what, path) in outputs {
        if let Some(p) = path {
            check_writable(what, p)?;
        }
    }
    let scene = crate::scene::load(&args.scene)?;
    let mut config = match &args.config {
        Some(p) => read_config(p)?,
        None => PlannerConfig::default(),
    };
    if let Some(t) = args.time_limit {
        config.time_limit_s = Some(t);
    }
    let kind = args.planner.kind();
    let planner = Planner::new(&scene.scene, config, kind).map_err(|e| CliError::Problem {
        scene: scene.name.clone(),
        message: e.to_string(),
    })?;
    let label = format!("solving {} ({}, seed {})", scene.name, kind, args.seed);
    let started = Instant::now();
    let report = crate::progress::with_progress(args.progress, &label, || planner.solve(args.seed));
    let time = started.elapsed();
    let validator = ValidatorConfig::for_planner(planner.config());
    let plan = PlanFile::from_report(&scene, kind.name(), &report, validator);
    print(&crate::report::solve_report(
        &plan,
        &scene.source,
        time,
        scene.min_transitions(),
    ));
    if let Some(SearchFailure::Internal(message)) = &report.failure {
        return Err(CliError::Internal {
            message: message.clone(),
        });
    }
    let mut wrote = Vec::new();
    if let Some(p) = &args.plan {
        write_output("plan file", p, &plan.to_json())?;
        wrote.push(p.display().to_string());
    }
    if let Some(p) = &args.svg {
        write_output("SVG picture", p, &crate::svg::plan::render(&scene, &plan))?;
        wrote.push(p.display().to_string());
    }
    if let Some(p) = &args.html {
        write_output("HTML page", p, &crate::html::render(&scene, &plan))?;
        wrote.push(p.display().to_string());
    }
    if let Some(p) = &args.weights {
        let json = match &report.weights {
            Some(w) => w.to_json(planner.graph()).map_err(|e| CliError::Internal {
                message: format!("saving the learnt weights: {e}"),
            })?,
            None => {
                return Err(CliError::Internal {
                    message: format!("planner {kind} returned no weights"),
                });
            }
        };
        write_output("weights file", p, &json)?;
        wrote.push(p.display().to_string());
    }
    if !wrote.is_empty() {
        print(&format!("wrote        {}\n", wrote.join(", ")));
    }
    Ok(if plan.solved {
        ExitCode::Success
    } else {
        ExitCode::Failure
    })
}
