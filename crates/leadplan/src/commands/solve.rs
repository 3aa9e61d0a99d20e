//! `leadplan solve`: print the scene's preflight warnings (errors under `--strict`), solve
//! it through [`Setup`] (simplifying the plan unless `--no-simplify`), print the report,
//! write what was asked, and exit 0 only when solved.

use super::{check_writable, print, write_output};
use crate::cli::SolveArgs;
use crate::error::{Error, ExitCode};
use crate::run_report::RunReport;
use crate::setup::{Setup, check_time_limit};
use multimodal_planner::StrategyKind;

/// Runs `leadplan solve`.
pub fn run(args: &SolveArgs) -> Result<ExitCode, Error> {
    check_arguments(args)?;
    let mut setup = Setup::new(&args.scene)?;
    if let Some(p) = &args.config {
        setup.read_config(p)?;
    }
    if let Some(t) = args.time_limit {
        setup.set_time_limit(t)?;
    }
    setup.set_strategy(args.planner);
    setup.set_simplify(!args.no_simplify);
    if let Some(p) = &args.prior {
        setup.load_prior(p)?;
    }
    super::preflight(&mut setup, &args.preflight)?;
    let label = format!(
        "solving {} ({}, seed {})",
        setup.name(),
        args.planner,
        args.seed
    );
    let solution =
        crate::progress::with_progress(args.progress, &label, || setup.solve(args.seed))?;
    print(&crate::report::solve_report(
        &solution.plan,
        &setup.scene().source,
        solution.report.stats.total_time,
        setup.scene().min_transitions(),
        solution.simplified.as_ref().map(|s| &s.report),
    ));
    let run_report = RunReport::new(&setup, &solution);
    if !solution.solved() {
        print(&run_report.diagnosis());
    }
    let mut wrote = Vec::new();
    if let Some(p) = &args.plan {
        setup.write_plan(&solution.plan, p)?;
        wrote.push(p.display().to_string());
    }
    if let Some(p) = &args.svg {
        write_output("SVG picture", p, &setup.svg(Some(&solution.plan)))?;
        wrote.push(p.display().to_string());
    }
    if let Some(p) = &args.html {
        write_output("HTML page", p, &setup.html(&solution.plan))?;
        wrote.push(p.display().to_string());
    }
    if let Some(p) = &args.weights {
        setup.save_weights(&solution, p)?;
        wrote.push(p.display().to_string());
    }
    if let Some(p) = &args.report {
        write_output("run report", p, &run_report.to_json())?;
        wrote.push(p.display().to_string());
    }
    if !wrote.is_empty() {
        print(&format!("wrote        {}\n", wrote.join(", ")));
    }
    Ok(if solution.solved() {
        ExitCode::Success
    } else {
        ExitCode::Failure
    })
}

/// The checks that need no work: arguments that do not fit together, a bad time limit,
/// outputs that cannot be written.
fn check_arguments(args: &SolveArgs) -> Result<(), Error> {
    let learns = args.planner != StrategyKind::Uniform;
    if !learns && (args.weights.is_some() || args.prior.is_some()) {
        let flag = if args.weights.is_some() {
            "--weights"
        } else {
            "--prior"
        };
        return Err(Error::Usage {
            message: format!("{flag} needs a planner that learns weights"),
            fix: format!("use --planner augmented or --planner dijkstra, or drop {flag}"),
        });
    }
    if let Some(t) = args.time_limit {
        check_time_limit("--time-limit", t)?;
    }
    let outputs = [
        ("plan file", &args.plan),
        ("SVG picture", &args.svg),
        ("HTML page", &args.html),
        ("weights file", &args.weights),
        ("run report", &args.report),
    ];
    for (what, path) in outputs {
        if let Some(p) = path {
            check_writable(what, p)?;
        }
    }
    Ok(())
}
