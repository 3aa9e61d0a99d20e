//! The single-mode parity benchmark: OMPL's constrained demo problems (sphere with walls,
//! planar chain) solved by this workspace's RRT-Connect or PRM in seeded trials, one after
//! another, each path re-checked in path order by `check_path`.

use constraint_manifold::{Constraint, Projector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use single_mode_planner::{
    Budget, PathCheck, PlanFailure, Prm, PrmConfig, RrtConnect, RrtConnectConfig, SingleModePath,
    SingleModePlanner, StateValidity, check_path, parity,
};
use std::time::Duration;

/// Which parity problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Problem {
    /// Unit sphere in [-2, 2]^3 with three slotted walls.
    Sphere,
    /// Planar chain, tip on a line, self-collision.
    Chain,
}

/// Which planner.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Planner {
    /// Constrained RRT-Connect.
    RrtConnect,
    /// Constrained PRM (a fresh roadmap per trial).
    Prm,
}

/// Arguments of `single-mode`.
#[derive(Debug, Clone, clap::Args)]
pub struct SingleModeArgs {
    /// The problem.
    #[arg(long, value_enum)]
    pub problem: Problem,
    /// The planner.
    #[arg(long, value_enum)]
    pub planner: Planner,
    /// Number of trials (seeds `seed`, `seed + 1`, ...).
    #[arg(long, default_value_t = 30)]
    pub trials: u64,
    /// Links of the chain problem.
    #[arg(long, default_value_t = 5)]
    pub links: usize,
    /// Wall-clock cap per trial, in seconds.
    #[arg(long, default_value_t = 10.0)]
    pub time_limit: f64,
    /// First seed.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Sample budget per trial.
    #[arg(long, default_value_t = 1_000_000)]
    pub max_samples: u64,
}

/// One trial's outcome.
#[derive(Debug, Clone)]
pub struct Trial {
    /// The seed.
    pub seed: u64,
    /// The path or the failure.
    pub outcome: Result<SingleModePath, PlanFailure>,
    /// Wall-clock time of the query in seconds.
    pub time_s: f64,
    /// Whether the path passed `check_path` (false when unsolved).
    pub valid: bool,
}

/// Runs the benchmark and prints one line per trial and a SUMMARY line.
pub fn run(args: &SingleModeArgs) -> Result<(), String> {
    if !(args.time_limit.is_finite() && args.time_limit > 0.0) {
        return Err(format!("--time-limit must be > 0, got {}", args.time_limit));
    }
    let budget = Budget {
        max_samples: args.max_samples,
        max_extensions: None,
        time_limit: Some(Duration::from_secs_f64(args.time_limit)),
    };
    let trials = match args.problem {
        Problem::Sphere => {
            let p = parity::sphere();
            trials(args, &budget, &p)?
        }
        Problem::Chain => {
            let p = parity::chain(args.links).map_err(|e| e.to_string())?;
            trials(args, &budget, &p)?
        }
    };
    let solved = trials.iter().filter(|t| t.outcome.is_ok()).count();
    let valid = trials.iter().filter(|t| t.valid).count();
    let mut times: Vec<f64> = trials.iter().map(|t| t.time_s).collect();
    let mut projections: Vec<f64> = trials
        .iter()
        .filter_map(|t| t.outcome.as_ref().ok())
        .map(|p| p.stats.projections as f64)
        .collect();
    println!(
        "SUMMARY problem={} planner={} trials={} solved={} median_time_s={:.4} median_projections={:.0} valid_paths={}",
        match args.problem {
            Problem::Sphere => "sphere",
            Problem::Chain => "chain",
        },
        match args.planner {
            Planner::RrtConnect => "rrt-connect",
            Planner::Prm => "prm",
        },
        trials.len(),
        solved,
        median(&mut times),
        median(&mut projections),
        valid
    );
    Ok(())
}

fn trials<C, V>(
    args: &SingleModeArgs,
    budget: &Budget,
    p: &parity::ParityProblem<C, V>,
) -> Result<Vec<Trial>, String>
where
    C: Constraint,
    V: StateValidity,
{
    let mut out = Vec::new();
    for t in 0..args.trials {
        let seed = args.seed + t;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut projector = Projector::default();
        let mut planner: Box<dyn SingleModePlanner<C, V>> = match args.planner {
            Planner::RrtConnect => {
                Box::new(RrtConnect::new(RrtConnectConfig::default()).map_err(|e| e.to_string())?)
            }
            Planner::Prm => Box::new(Prm::new(PrmConfig::default()).map_err(|e| e.to_string())?),
        };
        let outcome = planner.plan(
            &mut p.context(&mut projector),
            &p.start,
            &p.goal,
            budget,
            &mut rng,
        );
        let trial = match outcome {
            Ok(path) => {
                let check = PathCheck::for_geodesic(
                    &RrtConnectConfig::default().geodesic,
                    projector.config().tolerance,
                );
                let verdict =
                    check_path(&p.constraint, &p.validity, &p.space, &check, &path.states);
                let ends_ok =
                    path.states.first() == Some(&p.start) && path.states.last() == Some(&p.goal);
                let s = path.stats;
                println!(
                    "trial={t} seed={seed} solved=true time_s={:.6} samples={} projections={} newton_steps={} validity_checks={} geodesic_calls={} nn_queries={} roadmap_nodes={} path_states={} length={:.3} valid={}{}",
                    path.elapsed.as_secs_f64(),
                    s.samples,
                    s.projections,
                    s.newton_steps,
                    s.validity_checks,
                    s.geodesic_calls,
                    s.nn_queries,
                    s.roadmap_nodes,
                    path.states.len(),
                    path.length,
                    verdict.is_ok() && ends_ok,
                    match &verdict {
                        Ok(()) if ends_ok => String::new(),
                        Ok(()) => " violation=\"path does not join start and goal\"".into(),
                        Err(e) => format!(" violation=\"{e}\""),
                    }
                );
                Trial {
                    seed,
                    time_s: path.elapsed.as_secs_f64(),
                    valid: verdict.is_ok() && ends_ok,
                    outcome: Ok(path),
                }
            }
            Err(e) => {
                println!("trial={t} seed={seed} solved=false failure=\"{e}\"");
                Trial {
                    seed,
                    time_s: args.time_limit,
                    valid: false,
                    outcome: Err(e),
                }
            }
        };
        out.push(trial);
    }
    Ok(out)
}

/// The median (mean of the middle two for an even count; NaN when empty).
pub fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}
