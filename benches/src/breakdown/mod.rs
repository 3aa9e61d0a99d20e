//! `leadplan-bench breakdown`: where the attempts and the single-mode work of the solves
//! went, per scene and lead strategy, pooled over seeded trials (the seeds of the figure
//! protocol, [`seed_for`]). It reads the planner's deterministic [`SearchProgress`]:
//! per family edge and destination cell the lead steps, transitions found and plans
//! succeeded, and per family the iterations and single-mode queries. Used to explain why
//! Augmented does or does not beat Dijkstra on a scene (docs/RESULTS.md, "Fig. 4,
//! explained"); `--config` runs a variant of the method (any `PlannerConfig` field).
//!
//! [`SearchProgress`]: multimodal_planner::SearchProgress

pub mod pooled;
pub mod tables;

use crate::figures::protocol::triples;
use crate::figures::trial::seed_for;
use leadplan::{PlannerConfig, Setup, StrategyKind};
use multimodal_planner::{MultiModalProblem, planning_graph};
use pooled::{Pooled, TrialWork};
use rayon::prelude::*;
use std::path::PathBuf;

/// Arguments of `breakdown`.
#[derive(Debug, Clone, clap::Args)]
pub struct BreakdownArgs {
    /// Scenes (shipped names or scene files), comma separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "lateral-monkey-1,lateral-monkey-2"
    )]
    pub scenes: Vec<String>,
    /// Lead strategies, comma separated.
    #[arg(long, value_delimiter = ',', default_value = "dijkstra,augmented")]
    pub planners: Vec<String>,
    /// Trials per scene and strategy (trial i has the figure protocol's seed).
    #[arg(long, default_value_t = 10)]
    pub trials: u32,
    /// Wall-clock limit per trial, seconds (replaces the limit of `--config`).
    #[arg(long, default_value_t = 20.0)]
    pub time_limit: f64,
    /// A planner configuration (TOML, fields of `PlannerConfig`), merged key by key onto
    /// each scene's `[planner]` settings: a variant of the method.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Worker threads (each trial is single-threaded, so the counts do not depend on it).
    #[arg(long, default_value_t = 2)]
    pub jobs: usize,
    /// Also write `cells.csv` and `families.csv` (pooled counts) into this directory.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Runs the trials and prints the tables (Markdown) on stdout.
///
/// # Errors
/// A scene that does not load, a bad strategy name or configuration, a planner that cannot
/// be set up, an internal planner error, or an output file that cannot be written.
pub fn run(args: &BreakdownArgs) -> Result<(), String> {
    if args.jobs == 0 {
        return Err("--jobs must be at least 1".into());
    }
    let planners = args
        .planners
        .iter()
        .map(|p| p.parse::<StrategyKind>().map_err(|e| e.to_string()))
        .collect::<Result<Vec<_>, _>>()?;
    let configs = args
        .scenes
        .iter()
        .map(|scene| scene_config(scene, args))
        .collect::<Result<Vec<_>, _>>()?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs)
        .build()
        .map_err(|e| e.to_string())?;
    let jobs: Vec<_> = triples(&args.scenes, &planners, args.trials, None).collect();
    let done = pool.install(|| {
        jobs.par_iter()
            .map(|&(scene, planner, trial)| {
                run_one(&args.scenes[scene], planner, trial, &configs[scene]).map(|w| (scene, w))
            })
            .collect::<Result<Vec<_>, String>>()
    })?;
    let mut pooled = Vec::new();
    for (i, scene) in args.scenes.iter().enumerate() {
        let setup = Setup::new(scene).map_err(|e| e.to_string())?;
        let problem = &setup.scene().scene;
        let graph = planning_graph(problem, &configs[i]).map_err(|e| e.to_string())?;
        let goal = problem.goal().family;
        for &planner in &planners {
            let trials: Vec<&TrialWork> = done
                .iter()
                .filter(|(s, w)| *s == i && w.planner == planner)
                .map(|(_, w)| w)
                .collect();
            let name = |f| setup.scene().family_name(f);
            pooled.push(Pooled::new((scene, planner), (&graph, goal), name, &trials));
        }
    }
    let named: Vec<(&str, &PlannerConfig)> = args
        .scenes
        .iter()
        .map(String::as_str)
        .zip(&configs)
        .collect();
    print!("{}", tables::markdown(&pooled, args.trials, &named));
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        for (name, text) in [
            ("cells.csv", tables::cells_csv(&pooled)),
            ("families.csv", tables::families_csv(&pooled)),
        ] {
            let path = dir.join(name);
            std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        }
    }
    Ok(())
}

/// The configuration of every trial of `scene`: the scene's settings, `--config` over
/// them, then `--time-limit` (the front door's layering, [`Setup::read_config`]).
fn scene_config(scene: &str, args: &BreakdownArgs) -> Result<PlannerConfig, String> {
    let mut setup = Setup::new(scene).map_err(|e| e.to_string())?;
    if let Some(path) = &args.config {
        setup.read_config(path).map_err(|e| e.to_string())?;
    }
    setup
        .set_time_limit(args.time_limit)
        .map_err(|e| e.to_string())?;
    Ok(setup.config().clone())
}

/// Trial `trial` of `scene` with `planner` (no simplification: the counts are the
/// planner's first solution's).
fn run_one(
    scene: &str,
    planner: StrategyKind,
    trial: u32,
    config: &PlannerConfig,
) -> Result<TrialWork, String> {
    let mut setup = Setup::new(scene).map_err(|e| e.to_string())?;
    setup
        .set_config(config.clone())
        .map_err(|e| e.to_string())?;
    setup.set_strategy(planner);
    setup.set_simplify(false);
    let solution = setup
        .solve(seed_for(scene, trial))
        .map_err(|e| format!("{scene} / {planner} / trial {trial}: {e}"))?;
    let report = solution.report;
    Ok(TrialWork {
        planner,
        solved: report.solved(),
        stats: report.stats,
        progress: report.progress,
    })
}
