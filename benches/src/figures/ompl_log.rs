//! The trials as an OMPL benchmark log (the text format of `ompl::tools::Benchmark`'s
//! `saveResultsToStream`), which OMPL's `ompl_benchmark_statistics` turns into a Planner
//! Arena database. One log is one experiment: `ompl.log` holds every trial with planners
//! named `scene/planner`, and `ompl/<scene>.log` one experiment per scene with the three
//! planners (the form Planner Arena compares best).
//!
//! Status follows OMPL 1.5's `PlannerStatus` enum: exact solution when solved and valid,
//! timeout at the time limit, abort when the iteration budget ran out, invalid start when
//! the problem was refused, crash for a caught panic, unknown otherwise (an invalid plan).

use super::summary::{group, ranked_time};
use super::trial::TrialRecord;
use multimodal_planner::StrategyKind;
use std::fmt::Write;

/// OMPL 1.5's planner status names, in enum order.
const STATUS: [&str; 9] = [
    "unknown status",
    "invalid start",
    "invalid goal",
    "unrecognized goal type",
    "timeout",
    "approximate solution",
    "exact solution",
    "crash",
    "abort",
];

/// The per-run properties, `name TYPE` as OMPL writes them (sorted, as OMPL sorts them).
const PROPERTIES: [&str; 16] = [
    "collision time REAL",
    "graph states INTEGER",
    "iterations INTEGER",
    "lead time REAL",
    "newton steps INTEGER",
    "projections INTEGER",
    "seed INTEGER",
    "single mode time REAL",
    "solved BOOLEAN",
    "status ENUM",
    "time REAL",
    "transition time REAL",
    "transitions in path INTEGER",
    "trial INTEGER",
    "valid BOOLEAN",
    "validity checks INTEGER",
];

fn status(r: &TrialRecord) -> usize {
    if r.success() {
        6
    } else if r.failure == "time_limit" {
        4
    } else if r.failure == "iteration_budget" {
        8
    } else if r.failure.starts_with("setup") {
        1
    } else if r.failure.starts_with("panic") {
        7
    } else {
        0
    }
}

fn run_line(r: &TrialRecord) -> String {
    let b = |x: bool| if x { "1" } else { "0" };
    let time = ranked_time(r);
    let values = [
        format!("{:.6}", r.collision_s),
        r.nodes.to_string(),
        r.iterations.to_string(),
        format!("{:.6}", r.lead_s),
        r.newton_steps.to_string(),
        r.projections.to_string(),
        r.seed.to_string(),
        format!("{:.6}", r.single_mode_s),
        b(r.solved).to_owned(),
        status(r).to_string(),
        format!("{time:.6}"),
        format!("{:.6}", r.transition_s),
        r.transitions_in_path.to_string(),
        r.trial.to_string(),
        b(r.valid).to_owned(),
        r.validity_checks.to_string(),
    ];
    let mut line = String::new();
    for v in values {
        line.push_str(&v);
        line.push_str("; ");
    }
    line
}

/// The header fields of one experiment.
#[derive(Debug, Clone)]
pub struct Experiment<'a> {
    /// Experiment name.
    pub name: &'a str,
    /// Host name.
    pub host: &'a str,
    /// Start date (free text).
    pub date: &'a str,
    /// CPU description.
    pub cpu: &'a str,
    /// Setup text (scene list, planner config).
    pub setup: &'a str,
    /// Time limit per run, seconds.
    pub time_limit_s: f64,
    /// Runs per planner asked for.
    pub runs: u32,
}

/// One experiment's log: `planners` is a list of (name, its runs).
#[must_use]
pub fn render(exp: &Experiment<'_>, planners: &[(String, Vec<&TrialRecord>)]) -> String {
    let mut s = String::new();
    let total: f64 = planners
        .iter()
        .flat_map(|(_, rs)| rs.iter())
        .map(|r| ranked_time(r))
        .sum();
    let _ = writeln!(s, "leadplan version {}", env!("CARGO_PKG_VERSION"));
    let _ = writeln!(s, "Experiment {}", exp.name);
    let _ = writeln!(s, "Running on {}", exp.host);
    let _ = writeln!(s, "Starting at {}", exp.date);
    let _ = writeln!(s, "<<<|\n{}\n|>>>", exp.setup.trim_end());
    let _ = writeln!(s, "<<<|\n{}\n|>>>", exp.cpu.trim_end());
    let _ = writeln!(s, "0 is the random seed");
    let _ = writeln!(s, "{} seconds per run", exp.time_limit_s);
    let _ = writeln!(s, "0 MB per run");
    let _ = writeln!(s, "{} runs per planner", exp.runs);
    let _ = writeln!(s, "{total:.3} seconds spent to collect the data");
    let _ = writeln!(s, "1 enum type");
    let _ = writeln!(s, "status|{}", STATUS.join("|"));
    let _ = writeln!(s, "{} planners", planners.len());
    for (name, runs) in planners {
        let _ = writeln!(s, "{name}");
        let _ = writeln!(s, "0 common properties");
        let _ = writeln!(s, "{} properties for each run", PROPERTIES.len());
        for p in PROPERTIES {
            let _ = writeln!(s, "{p}");
        }
        let _ = writeln!(s, "{} runs", runs.len());
        for r in runs {
            let _ = writeln!(s, "{}", run_line(r));
        }
        let _ = writeln!(s, ".");
    }
    s
}

/// The records of `scene` (or of every scene, when `None`) grouped per planner, with the
/// planner named `planner` for one scene or `scene/planner` for all.
#[must_use]
pub fn planners_of<'a>(
    recs: &'a [TrialRecord],
    scenes: &[String],
    planners: &[StrategyKind],
    scene: Option<&str>,
) -> Vec<(String, Vec<&'a TrialRecord>)> {
    let mut out = Vec::new();
    for sc in scenes
        .iter()
        .filter(|s| scene.is_none_or(|x| x == s.as_str()))
    {
        for &p in planners {
            let runs = group(recs, sc, p);
            if runs.is_empty() {
                continue;
            }
            let name = match scene {
                Some(_) => p.name().to_owned(),
                None => format!("{sc}/{p}"),
            };
            out.push((name, runs));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::csv::tests_support::record;

    #[test]
    fn log_has_the_sections_the_parser_expects() {
        let a = record("s", StrategyKind::Augmented, 0);
        let mut u = record("s", StrategyKind::Uniform, 0);
        u.solved = false;
        u.valid = false;
        u.failure = "time_limit".into();
        let recs = vec![a, u];
        let planners = planners_of(&recs, &["s".into()], &StrategyKind::ALL, Some("s"));
        assert_eq!(planners.len(), 2);
        let exp = Experiment {
            name: "s",
            host: "h",
            date: "d",
            cpu: "c",
            setup: "x",
            time_limit_s: 10.0,
            runs: 1,
        };
        let log = render(&exp, &planners);
        assert!(log.starts_with("leadplan version "));
        assert!(log.contains("\n2 planners\nuniform\n0 common properties\n16 properties"));
        // Every run line has one value per property, each followed by "; ".
        let lines: Vec<&str> = log.lines().filter(|l| l.ends_with("; ")).collect();
        assert_eq!(lines.len(), 2);
        for l in lines {
            assert_eq!(l.split("; ").count() - 1, PROPERTIES.len());
        }
        // The failure is a timeout at the limit.
        assert!(log.contains("; 0; 4; 10.000000; "), "{log}");
        let mut sorted = PROPERTIES;
        sorted.sort_unstable();
        assert_eq!(sorted, PROPERTIES);
    }
}
