//! The command line: subcommands and their arguments (clap derive).

use clap::{Args, Parser, Subcommand};
use multimodal_planner::StrategyKind;
use std::path::PathBuf;

/// Text appended to `leadplan --help`: the exit codes and where to start.
pub const AFTER_HELP: &str = "\
Exit codes:
  0  solved (solve), plan valid (validate), or the command did what was asked
  1  not solved (solve) or plan invalid (validate)
  2  bad input: usage, a missing or broken file, a plan of another scene, an unwritable output
  3  internal error (a bug: please report the command line)

Start with `leadplan scenes`, then e.g.
  leadplan solve simple-monkey --seed 1 --svg plan.svg";

/// Sampling-based multi-modal motion planning with synergistic discrete leads.
#[derive(Debug, Parser)]
#[command(name = "leadplan", version, about, after_help = AFTER_HELP)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Solve a scene and report what happened; exit 0 only when solved.
    Solve(SolveArgs),
    /// Check a plan file against its scene with the independent validator.
    Validate(ValidateArgs),
    /// Draw a scene, alone or with a plan, as SVG (or as an animated HTML page).
    Render(RenderArgs),
    /// Draw one edge's learnt transition weights as a heat map (the paper's Fig. 2b).
    Weights(WeightsArgs),
    /// List the shipped scenes, one line each.
    Scenes,
    /// Describe a scene: robot, families and cells, the expanded edges, the graph distance
    /// from start to goal against the stated min_transitions, and the preflight warnings.
    Info(InfoArgs),
    /// Read a run report written by `solve --report` as a short diagnosis: how far the
    /// search got and which family edges failed most.
    Explain(ExplainArgs),
}

/// `leadplan explain`.
#[derive(Debug, Args)]
#[command(after_help = "Exit codes: 0 explained, 2 bad input, 3 internal error.")]
pub struct ExplainArgs {
    /// The run report written by `leadplan solve --report`.
    pub report: PathBuf,
}

/// `leadplan info`.
#[derive(Debug, Args)]
#[command(
    after_help = "Exit codes: 0 described, 2 bad input (or preflight warnings with --strict)."
)]
pub struct InfoArgs {
    /// A shipped scene name (see `leadplan scenes`) or the path of a scene TOML file.
    pub scene: String,
    /// How the preflight warnings are found and treated.
    #[command(flatten)]
    pub preflight: PreflightArgs,
}

/// The preflight options of `leadplan info` and `leadplan solve`.
#[derive(Debug, Args)]
pub struct PreflightArgs {
    /// Make preflight warnings (an edge with no transition, an unreachable goal box, a
    /// start touching an obstacle) errors: exit 2 (before any search).
    #[arg(long)]
    pub strict: bool,
    /// Seeded tries of the preflight probe per family edge and for the goal box: more
    /// make a warning about an edge whose transitions are rare less likely a false alarm.
    #[arg(long, value_name = "N", default_value_t = multimodal_planner::ProbeConfig::default().count,
          value_parser = clap::value_parser!(u32).range(1..))]
    pub probe_tries: u32,
}

/// The `--planner` values: the lead strategies' own names, parsed by [`StrategyKind`]'s
/// `FromStr` (the one strategy parser of the workspace).
fn strategy_parser() -> impl clap::builder::TypedValueParser<Value = StrategyKind> {
    use clap::builder::TypedValueParser as _;
    clap::builder::PossibleValuesParser::new(StrategyKind::ALL.map(StrategyKind::name))
        .try_map(|name| name.parse::<StrategyKind>())
}

/// `leadplan solve`.
#[derive(Debug, Args)]
#[command(
    after_help = "Exit codes: 0 solved, 1 not solved, 2 bad input (or preflight warnings with \
--strict), 3 internal error."
)]
pub struct SolveArgs {
    /// A shipped scene name (see `leadplan scenes`) or the path of a scene TOML file.
    pub scene: String,
    /// Lead strategy: augmented (family and co-parameter cell leads over learnt weights,
    /// the paper's method), dijkstra (family-level leads) or uniform (no lead).
    #[arg(long, default_value = "augmented", value_parser = strategy_parser())]
    pub planner: StrategyKind,
    /// Random seed: the same seed replays the same run (unless the time limit cuts it).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Wall-clock limit of the solve in seconds (overrides the config file's and the
    /// scene's).
    #[arg(long, value_name = "S")]
    pub time_limit: Option<f64>,
    /// Planner settings as TOML (the fields of `PlannerConfig`; all optional), merged key
    /// by key onto the scene's `[planner]` settings.
    #[arg(long, value_name = "planner.toml")]
    pub config: Option<PathBuf>,
    /// Write the plan file (JSON) here.
    #[arg(long, value_name = "plan.json")]
    pub plan: Option<PathBuf>,
    /// Write an SVG picture of the plan here (of the scene alone when unsolved).
    #[arg(long, value_name = "plan.svg")]
    pub svg: Option<PathBuf>,
    /// Write a self-contained HTML page animating the plan here.
    #[arg(long, value_name = "plan.html")]
    pub html: Option<PathBuf>,
    /// Write the learnt transition weights (JSON) here (augmented and dijkstra only).
    #[arg(long, value_name = "weights.json")]
    pub weights: Option<PathBuf>,
    /// Start from transition weights learnt before (a file written by `--weights` for this
    /// scene and planner) instead of the base weight.
    #[arg(long, value_name = "weights.json")]
    pub prior: Option<PathBuf>,
    /// Return the planner's first solution as it is (by default it is simplified: fewer
    /// mode changes, shorter, validated again).
    #[arg(long)]
    pub no_simplify: bool,
    /// Write how far the solve got (per family edge the transitions tried and found and
    /// the single-mode plans tried and succeeded; the family sequence nearest the goal) as
    /// JSON here; read it back with `leadplan explain`.
    #[arg(long, value_name = "report.json")]
    pub report: Option<PathBuf>,
    /// Show a progress line on standard error (shown anyway on a terminal after a second).
    #[arg(long)]
    pub progress: bool,
    /// How the preflight warnings are found and treated.
    #[command(flatten)]
    pub preflight: PreflightArgs,
}

/// `leadplan validate`.
#[derive(Debug, Args)]
#[command(
    after_help = "Exit codes: 0 valid, 1 invalid (or the plan holds no path), \
2 bad input (e.g. a plan of another scene), 3 internal error."
)]
pub struct ValidateArgs {
    /// The scene the plan was made for (shipped name or path).
    pub scene: String,
    /// The plan file written by `leadplan solve --plan`.
    pub plan: PathBuf,
    /// Planner settings (TOML) whose tolerances the plan must meet, over the scene's
    /// `[planner]` settings; default: the scene's settings.
    #[arg(long, value_name = "planner.toml")]
    pub config: Option<PathBuf>,
}

/// `leadplan render`.
#[derive(Debug, Args)]
#[command(
    after_help = "An output ending in .html is the animated page (it needs --plan).\n\
Exit codes: 0 written, 2 bad input, 3 internal error."
)]
pub struct RenderArgs {
    /// The scene (shipped name or path).
    pub scene: String,
    /// A plan file of this scene to draw over it.
    #[arg(long, value_name = "plan.json")]
    pub plan: Option<PathBuf>,
    /// Where to write the picture (.svg, or .html for the animation).
    #[arg(short, long, value_name = "out.svg")]
    pub output: PathBuf,
}

/// `leadplan weights`.
#[derive(Debug, Args)]
#[command(
    after_help = "Without --edge, lists the edges of the file with their weight range.\n\
Exit codes: 0 done, 2 bad input, 3 internal error."
)]
pub struct WeightsArgs {
    /// A weights file written by `leadplan solve --weights`.
    pub weights: PathBuf,
    /// The edge to draw, as "Source->Destination" family names.
    #[arg(long, value_name = "FROM->TO")]
    pub edge: Option<String>,
    /// Where to write the heat map (SVG); needs --edge.
    #[arg(short, long, value_name = "w.svg")]
    pub output: Option<PathBuf>,
}
