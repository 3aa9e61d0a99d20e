//! The reproduction of the paper's Figs. 3-5 (DESIGN §6) and the 3-D figure beyond the
//! paper: every scene x {uniform, dijkstra, augmented} x 30 trials with fixed seeds and a
//! per-trial time limit, in parallel, written as `trials.csv` (resumable), `summary.md`,
//! `fig3.svg`-`fig5.svg`, `fig3d.svg` and OMPL benchmark logs. [`run_figures`] is the one entry point of both
//! `leadplan-bench figures` and `cargo bench --bench figures`.
//!
//! - Seeds: [`trial::seed_for`], a function of (scene name, trial index) only.
//! - Time limit: [`DEFAULT_TIME_LIMIT_S`] per trial; a failed trial is recorded with
//!   `solved = false` and `time_s` = the limit, as the paper plots failures.
//! - Clusters: `--shard I/N` ([`shard`]) runs one share of the triples; [`merge`] checks
//!   the shards' rows and writes the outputs from them as one run would.

pub mod csv;
pub mod merge;
pub mod ompl_log;
pub mod outputs;
pub mod protocol;
pub mod settings;
pub mod shard;
pub mod stats;
pub mod summary;
pub mod svg;
pub mod trial;

use crate::machine;
use crate::profile::peak_rss_mib;
use crate::scenes::{self, Scene, SceneError};
use clap::Args;
use multimodal_planner::{LeafPlannerKind, StrategyKind};
use settings::{RunSettings, Sharding};
use shard::Shard;
use std::path::{Path, PathBuf};
use std::time::Instant;
use thiserror::Error;
use trial::TrialRecord;

/// Trials per (scene, planner), as in the paper.
pub const DEFAULT_TRIALS: u32 = 30;

/// Wall-clock limit of one trial in seconds. Chosen from measured trial times so that the
/// slow tail of lateral-monkey-3 (medians near 8 s) is not cut off while the full protocol
/// (720 trials of the paper's scenes on two threads; the 3-D scenes add 90 trials each, under
/// a second apiece on monkey-3d) stays under 20 minutes: see the README for the arithmetic
/// and `docs/RESULTS.md` for the last run. dual-arm-handoff's trials mostly run to this
/// limit (its short run: 7 of 9 past 90 s), adding about 15 minutes on two threads.
pub const DEFAULT_TIME_LIMIT_S: f64 = 20.0;

/// The default output directory: `target/figures` of the workspace.
#[must_use]
pub fn default_out_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("target")
        .join("figures")
}

/// The figure protocol failed before or while running.
#[derive(Debug, Error)]
pub enum FiguresError {
    /// A scene name is unknown or its file does not load.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// A planner name is not uniform, dijkstra or augmented.
    #[error(transparent)]
    Planner(#[from] lead_planner::UnknownStrategy),
    /// An option is out of range.
    #[error("{0}")]
    Option(String),
    /// `trials.csv` could not be read or written.
    #[error(transparent)]
    Csv(#[from] csv::CsvError),
    /// Another output file could not be written.
    #[error("{path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// The worker pool could not be built.
    #[error("thread pool: {0}")]
    Pool(String),
    /// `merge` refused its shards (boxed: the variant is large).
    #[error(transparent)]
    Merge(Box<merge::MergeError>),
}

impl From<merge::MergeError> for FiguresError {
    fn from(e: merge::MergeError) -> Self {
        Self::Merge(Box::new(e))
    }
}

/// The options of a figure run (the command line of `leadplan-bench figures`).
#[derive(Debug, Clone, Args)]
pub struct FiguresArgs {
    /// Trials per scene and planner.
    #[arg(long, default_value_t = DEFAULT_TRIALS)]
    pub trials: u32,
    /// Scenes to run, comma separated (default: the eight scenes of the paper's figures,
    /// then every shipped 3-D scene).
    #[arg(long, value_delimiter = ',')]
    pub scenes: Vec<String>,
    /// Planners to run, comma separated (default: uniform,dijkstra,augmented).
    #[arg(long, value_delimiter = ',')]
    pub planners: Vec<String>,
    /// Wall-clock limit per trial, seconds.
    #[arg(long = "time-limit", default_value_t = DEFAULT_TIME_LIMIT_S)]
    pub time_limit: f64,
    /// The single-mode planner of the leaves: `prm` (the paper's, default) or
    /// `rrt-connect`, for every scene whose `[planner]` table does not name its own
    /// (`arm-regrasp` names RRT-Connect and keeps it). Recorded in the output directory's
    /// `settings.toml`; a resumed run must use the same.
    #[arg(long = "leaf-planner", default_value_t = LeafPlannerKind::Prm)]
    pub leaf_planner: LeafPlannerKind,
    /// Trials run at once (worker threads; default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Output directory (default: target/figures of the workspace).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress display.
    #[arg(long)]
    pub quiet: bool,
    /// Do not simplify the plans (the simplification columns stay empty).
    #[arg(long)]
    pub no_simplify: bool,
    /// Run only shard I of N (1-based: 1 <= I <= N) of the scene x planner x trial
    /// triples, for a cluster; writes trials.csv and settings.toml only (the summary,
    /// figures and logs are `leadplan-bench merge`'s).
    #[arg(long, value_name = "I/N")]
    pub shard: Option<Shard>,
}

impl Default for FiguresArgs {
    fn default() -> Self {
        Self {
            trials: DEFAULT_TRIALS,
            scenes: Vec::new(),
            planners: Vec::new(),
            time_limit: DEFAULT_TIME_LIMIT_S,
            leaf_planner: LeafPlannerKind::Prm,
            jobs: None,
            out: None,
            quiet: false,
            no_simplify: false,
            shard: None,
        }
    }
}

/// What a figure run produced.
#[derive(Debug, Clone)]
pub struct FiguresOutcome {
    /// Every record of the selection (resumed and new).
    pub records: Vec<TrialRecord>,
    /// Trials skipped because `trials.csv` had them.
    pub resumed: usize,
    /// Trials run now.
    pub ran: usize,
    /// Failures among the trials run now.
    pub failures: usize,
    /// The files written.
    pub files: Vec<PathBuf>,
    /// Peak resident memory of the process, MiB (Linux).
    pub peak_rss_mib: Option<f64>,
    /// Wall-clock seconds of this run.
    pub wall_s: f64,
}

/// Runs the protocol with `args` and writes every output; prints where they are.
///
/// # Errors
/// [`FiguresError`].
pub fn run(args: &FiguresArgs) -> Result<(), FiguresError> {
    use std::io::Write as _;
    let out = run_figures(args)?;
    // Writes to a closed pipe (`| head`) are not errors of the run: ignore them.
    let mut o = std::io::stdout().lock();
    let share = args
        .shard
        .map(|s| format!("shard {s}: "))
        .unwrap_or_default();
    let _ = writeln!(
        o,
        "{share}{} trials ({} resumed, {} run now, {} failures now) in {:.1} s",
        out.records.len(),
        out.resumed,
        out.ran,
        out.failures,
        out.wall_s
    );
    if let Some(m) = out.peak_rss_mib {
        let _ = writeln!(o, "peak resident memory of the process (VmHWM): {m:.1} MiB");
    }
    for f in &out.files {
        let _ = writeln!(o, "wrote {}", f.display());
    }
    if args.shard.is_some() {
        let _ = writeln!(
            o,
            "summary, figures and OMPL logs: `leadplan-bench merge DIR... --out OUT` over every shard's directory"
        );
    }
    Ok(())
}

pub(crate) fn parse_planners(names: &[String]) -> Result<Vec<StrategyKind>, FiguresError> {
    if names.is_empty() {
        return Ok(StrategyKind::ALL.to_vec());
    }
    let mut out: Vec<StrategyKind> = Vec::new();
    for n in names {
        let k: StrategyKind = n.trim().parse()?;
        if !out.contains(&k) {
            out.push(k);
        }
    }
    Ok(out)
}

pub(crate) fn load_scenes(names: &[String]) -> Result<Vec<Scene>, FiguresError> {
    let names: Vec<String> = if names.is_empty() {
        scenes::protocol_scenes()
            .into_iter()
            .map(str::to_owned)
            .collect()
    } else {
        let mut v: Vec<String> = Vec::new();
        for n in names.iter().map(|n| n.trim().to_owned()) {
            if !v.contains(&n) {
                v.push(n);
            }
        }
        v
    };
    names
        .iter()
        .map(|n| scenes::load(n).map_err(FiguresError::from))
        .collect()
}

/// Runs the protocol: loads the scenes, runs the pending trials (resuming from an existing
/// `trials.csv` in the output directory), then writes `summary.md`, the figures whose
/// scenes were run, `ompl.log` and `ompl/<scene>.log` ([`outputs::write_reports`]). With
/// `args.shard`, only that shard's triples run, the shard is recorded in `settings.toml`,
/// and no summary, figure or log is written (they are [`merge`]'s).
///
/// # Errors
/// [`FiguresError`]: bad options or names (before anything runs), I/O.
pub fn run_figures(args: &FiguresArgs) -> Result<FiguresOutcome, FiguresError> {
    let started = Instant::now();
    if args.trials == 0 {
        return Err(FiguresError::Option("--trials must be at least 1".into()));
    }
    if !(args.time_limit.is_finite() && args.time_limit > 0.0) {
        return Err(FiguresError::Option(format!(
            "--time-limit must be a positive number of seconds, got {}",
            args.time_limit
        )));
    }
    let jobs = args.jobs.unwrap_or_else(machine::cores);
    if jobs == 0 {
        return Err(FiguresError::Option("--jobs must be at least 1".into()));
    }
    let planners = parse_planners(&args.planners)?;
    let scenes = load_scenes(&args.scenes)?;
    let out_dir = args.out.clone().unwrap_or_else(default_out_dir);
    // A shard writes no OMPL logs: no `ompl/` folder in its directory.
    let folder = match args.shard {
        None => out_dir.join("ompl"),
        Some(_) => out_dir.clone(),
    };
    std::fs::create_dir_all(folder).map_err(|source| FiguresError::Write {
        path: out_dir.clone(),
        source,
    })?;
    let settings = RunSettings {
        leaf_planner: args.leaf_planner,
        time_limit_s: args.time_limit,
        simplify: !args.no_simplify,
        sharding: args.shard.map(|shard| Sharding {
            shard,
            trials: args.trials,
            scenes: scenes.iter().map(|s| s.name.clone()).collect(),
            planners: planners.clone(),
        }),
    };
    settings.check_or_record(&out_dir)?;
    let csv_path = out_dir.join("trials.csv");
    let (all, counts) = protocol::run_trials(
        &scenes,
        &planners,
        args.trials,
        &settings,
        jobs,
        &csv_path,
        !args.quiet,
    )?;
    let names: Vec<String> = scenes.iter().map(|s| s.name.clone()).collect();
    let records: Vec<TrialRecord> = all
        .into_iter()
        .filter(|r| {
            names.contains(&r.scene)
                && planners.contains(&r.planner)
                && r.trial < args.trials
                && args
                    .shard
                    .is_none_or(|s| s.owns(&r.scene, r.planner, r.trial))
        })
        .collect();
    let wall_s = started.elapsed().as_secs_f64();
    let mut files = vec![csv_path];

    // A shard's rows are a biased subset of every cell (its trial indices only): its
    // summary, figures and logs are merge's, written from all the shards' rows.
    if args.shard.is_none() {
        let info = summary::RunInfo {
            date: machine::now_utc(),
            machine: machine::describe(),
            command: std::env::args().collect::<Vec<_>>().join(" "),
            trials: args.trials,
            jobs,
            time_limit_s: args.time_limit,
            wall_s,
            merged_shards: None,
        };
        outputs::write_reports(
            &out_dir,
            &records,
            &scenes,
            &planners,
            args.leaf_planner,
            &info,
            &mut files,
        )?;
    }

    Ok(FiguresOutcome {
        records,
        resumed: counts.resumed,
        ran: counts.ran,
        failures: counts.failures,
        files,
        peak_rss_mib: peak_rss_mib(),
        wall_s: started.elapsed().as_secs_f64(),
    })
}
