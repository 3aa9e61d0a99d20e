//! `leadplan-bench experience`: the second-query speed-up of kept experience. For each
//! scene and each of N seeded query pairs (a, b), the second query b is solved twice
//! through the library door: cold (a fresh `Setup`, nothing learnt) and warm (on the
//! weights and roadmaps kept from solving a first). Reported: median solve time and median
//! work counts of b, cold and warm, and their ratio.

use crate::figures::stats::median;
use crate::figures::trial::seed_for;
use leadplan::{PlannerConfig, Setup, Solution, StrategyKind};
use std::fmt::Write as _;

/// Arguments of `experience`.
#[derive(Debug, Clone, clap::Args)]
pub struct ExperienceArgs {
    /// Scenes (shipped names), comma separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "long-monkey-12,lateral-monkey-2"
    )]
    pub scenes: Vec<String>,
    /// Query pairs per scene.
    #[arg(long, default_value_t = 30)]
    pub pairs: u32,
    /// Lead strategy.
    #[arg(long, default_value = "augmented")]
    pub planner: String,
    /// Wall-clock limit per solve, seconds.
    #[arg(long, default_value_t = 60.0)]
    pub time_limit: f64,
}

/// The second query of one pair, cold and warm.
#[derive(Debug, Clone, Copy)]
struct Pair {
    cold_s: f64,
    warm_s: f64,
    cold_checks: f64,
    warm_checks: f64,
    solved: bool,
}

/// Runs the benchmark and prints a Markdown table.
///
/// # Errors
/// A scene that does not load or cannot be planned on, or a bad planner name.
pub fn run(args: &ExperienceArgs) -> Result<(), String> {
    let strategy: StrategyKind = args.planner.parse().map_err(|e| format!("{e}"))?;
    let mut out = String::from(
        "| scene | pairs | solved (cold / warm) | median time of query 2, cold | warm | speed-up | \
         median validity checks, cold | warm | ratio |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for scene in &args.scenes {
        let pairs = (0..args.pairs)
            .map(|i| run_pair(scene, strategy, args.time_limit, i))
            .collect::<Result<Vec<_>, String>>()?;
        let col = |f: fn(&Pair) -> f64| {
            median(&pairs.iter().map(f).collect::<Vec<_>>()).unwrap_or(f64::NAN)
        };
        let (cold, warm) = (col(|p| p.cold_s), col(|p| p.warm_s));
        let (cold_c, warm_c) = (col(|p| p.cold_checks), col(|p| p.warm_checks));
        let solved = pairs.iter().filter(|p| p.solved).count();
        let _ = writeln!(
            out,
            "| {scene} | {} | {solved} / {solved} | {cold:.3} s | {warm:.3} s | {:.2}x | {cold_c:.0} | \
             {warm_c:.0} | {:.2}x |",
            pairs.len(),
            cold / warm,
            cold_c / warm_c
        );
    }
    print!("{out}");
    Ok(())
}

fn setup(scene: &str, strategy: StrategyKind, time_limit: f64) -> Result<Setup, String> {
    let mut s = Setup::new(scene).map_err(|e| e.to_string())?;
    s.set_config(PlannerConfig {
        time_limit_s: Some(time_limit),
        ..PlannerConfig::default()
    })
    .map_err(|e| e.to_string())?;
    s.set_strategy(strategy);
    Ok(s)
}

/// Pair `i`: seeds a = seed_for(scene, 2i), b = seed_for(scene, 2i + 1).
fn run_pair(scene: &str, strategy: StrategyKind, limit: f64, i: u32) -> Result<Pair, String> {
    let (a, b) = (seed_for(scene, 2 * i), seed_for(scene, 2 * i + 1));
    let solve = |s: &mut Setup, seed| -> Result<Solution, String> {
        s.solve(seed).map_err(|e| e.to_string())
    };
    let cold = solve(&mut setup(scene, strategy, limit)?, b)?;
    let mut kept = setup(scene, strategy, limit)?;
    kept.keep_experience(true);
    solve(&mut kept, a)?;
    let warm = solve(&mut kept, b)?;
    Ok(Pair {
        cold_s: cold.report.stats.total_time.as_secs_f64(),
        warm_s: warm.report.stats.total_time.as_secs_f64(),
        cold_checks: cold.report.stats.validity_checks as f64,
        warm_checks: warm.report.stats.validity_checks as f64,
        solved: cold.solved() && warm.solved(),
    })
}
