//! `leadplan-bench`: the benchmark command line. Each subcommand lives in its own module of
//! the `leadplan_bench` library; add new ones (e.g. `figures`, `gate`) as variants of
//! [`Command`].

use clap::{Parser, Subcommand};
use leadplan_bench::breakdown::{self, BreakdownArgs};
use leadplan_bench::experience::{self, ExperienceArgs};
use leadplan_bench::figures::merge::{self, MergeArgs};
use leadplan_bench::figures::{self, FiguresArgs};
use leadplan_bench::gate::{self, GateArgs};
use leadplan_bench::single_mode::{self, SingleModeArgs};
use std::process::ExitCode;

/// Benchmarks of leadplan.
#[derive(Debug, Parser)]
#[command(name = "leadplan-bench", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// The benchmark to run.
#[derive(Debug, Subcommand)]
enum Command {
    /// Single-mode parity with OMPL's constrained demos (sphere, chain).
    SingleMode(SingleModeArgs),
    /// Reproduce the paper's Figs. 3-5: every scene x planner x trial, resumable.
    Figures(FiguresArgs),
    /// Merge the shards of `figures --shard I/N` into one run's trials.csv, summary, figures
    /// and OMPL logs.
    Merge(MergeArgs),
    /// CI regression gate: fixed-seed work counts against benches/baseline.toml.
    Gate(GateArgs),
    /// Where the lead steps and single-mode work went, per scene and strategy (per edge
    /// direction, destination cell and family), pooled over seeded trials.
    Breakdown(BreakdownArgs),
    /// Second-query speed-up of kept experience (weights and roadmaps) on seeded pairs.
    Experience(ExperienceArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::SingleMode(args) => single_mode::run(args),
        Command::Figures(args) => figures::run(args).map_err(|e| e.to_string()),
        Command::Merge(args) => merge::run(args).map_err(|e| e.to_string()),
        Command::Gate(args) => gate::run(args).map_err(|e| e.to_string()),
        Command::Experience(args) => experience::run(args),
        Command::Breakdown(args) => breakdown::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
