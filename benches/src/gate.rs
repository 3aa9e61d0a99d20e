//! The CI regression gate: a small fixed-seed subset of the figure protocol whose success
//! and deterministic work counts (projections, validity checks, iterations: never time)
//! are compared with the committed `benches/baseline.toml`.
//!
//! - Cases: [`GATE_SCENES`] x {dijkstra, augmented} x trials 0-14 (the same seeds as
//!   the first fifteen trials of the figure protocol, [`seed_for`]).
//! - Time limit: [`GATE_TIME_LIMIT_S`], far above what a case needs, so it is never hit
//!   and the counts replay bit for bit; a case that hits it fails the gate, because its
//!   counts would no longer be deterministic.
//! - A case regresses when fewer trials are solved (and validated) than in the baseline, or
//!   when the median of a count grows by more than the baseline's `margin` (default
//!   [`DEFAULT_MARGIN`] = +50%). The gate also fails when the geometric mean over all
//!   cases and counts of now/baseline exceeds 1 + `aggregate_margin` (default
//!   [`DEFAULT_AGGREGATE_MARGIN`] = +20%). Why two margins: a change that leaves the random
//!   stream alone replays every count exactly, but one that draws one number more re-rolls
//!   every run, and a median of 15 heavy-tailed runs then moves by up to about +-35% with
//!   no change in the planner's quality. The per-case margin is above that noise and
//!   catches a case that got much more expensive; the aggregate, averaging 42 such ratios,
//!   catches a broad slow-down of 20%. Shrinking counts pass, with a note to refresh the
//!   baseline.
//! - `--update` reruns the cases and rewrites the baseline from that real run.

use crate::figures::stats::median;
use crate::figures::trial::{TrialRecord, TrialSpec, run_trial, seed_for};
use crate::scenes;
use crate::toy::TOY_SCENE;
use clap::Args;
use multimodal_planner::{LeafPlannerKind, StrategyKind};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;
use thiserror::Error;

/// The scenes of the gate (the toy keeps the gate meaningful without the `domains` scenes;
/// `monkey-3d`, the 3-D scene, adds about 10 s of trials).
pub const GATE_SCENES: [&str; 7] = [
    TOY_SCENE,
    "simple-monkey",
    "long-monkey-6",
    "long-monkey-12",
    "lateral-monkey-1",
    "tall-handoff",
    "monkey-3d",
];

/// The planners of the gate (Uniform is left out: its counts are the noisiest and slowest).
pub const GATE_PLANNERS: [StrategyKind; 2] = [StrategyKind::Dijkstra, StrategyKind::Augmented];

/// Trials per case (indices 0..GATE_TRIALS).
pub const GATE_TRIALS: u32 = 15;

/// Wall-clock limit per gate trial, seconds (never reached by a healthy planner).
pub const GATE_TIME_LIMIT_S: f64 = 120.0;

/// Allowed growth of one case's median count before the gate fails (0.5 = +50%).
pub const DEFAULT_MARGIN: f64 = 0.5;

/// Allowed growth of the geometric mean of now/baseline over all cases and counts
/// (0.2 = +20%).
pub const DEFAULT_AGGREGATE_MARGIN: f64 = 0.2;

fn default_aggregate_margin() -> f64 {
    DEFAULT_AGGREGATE_MARGIN
}

fn trial_indices() -> Vec<u32> {
    (0..GATE_TRIALS).collect()
}

/// The default baseline file, `benches/baseline.toml`.
#[must_use]
pub fn default_baseline() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("baseline.toml")
}

/// The options of `leadplan-bench gate`.
#[derive(Debug, Clone, Default, Args)]
pub struct GateArgs {
    /// Rewrite the baseline from this run instead of comparing with it.
    #[arg(long)]
    pub update: bool,
    /// The baseline file (default: benches/baseline.toml).
    #[arg(long)]
    pub baseline: Option<PathBuf>,
    /// Trials run at once (default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
}

/// The gate could not run, or found a regression.
#[derive(Debug, Error)]
pub enum GateError {
    /// The baseline file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// The baseline file is not valid TOML of the expected shape.
    #[error("{path}: {reason}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// The worker pool could not be built.
    #[error("thread pool: {0}")]
    Pool(String),
    /// One or more cases regressed (the table was printed).
    #[error(
        "{0} gate case(s) regressed; see the table above (rerun with --update only if the change is intended)"
    )]
    Regression(usize),
}

/// The measured (or baseline) values of one case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseResult {
    /// Scene name.
    pub scene: String,
    /// Planner name.
    pub planner: String,
    /// Trial indices (seeds are `seed_for(scene, trial)`).
    pub trials: Vec<u32>,
    /// Trials solved with a valid plan.
    pub solved: u32,
    /// Median projections.
    pub median_projections: f64,
    /// Median validity checks.
    pub median_validity_checks: f64,
    /// Median iterations.
    pub median_iterations: f64,
    /// Median wall-clock seconds (informational only; never compared).
    pub median_time_s: f64,
}

/// The baseline file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Baseline {
    /// Allowed relative growth of one case's median count.
    pub margin: f64,
    /// Allowed relative growth of the geometric mean of now/baseline over all counts.
    #[serde(default = "default_aggregate_margin")]
    pub aggregate_margin: f64,
    /// The cases.
    #[serde(rename = "case")]
    pub cases: Vec<CaseResult>,
}

const HEADER: &str = "\
# CI gate baseline of leadplan (benches/baseline.toml). Written by
#   cargo run --release -p leadplan-bench -- gate --update
# from a real run; never edit the numbers by hand.
#
# Each case is (scene, planner) over trials 0-14 with seed = seed_for(scene, trial)
# (FNV-1a of the scene name XOR trial, SplitMix64 finaliser), PlannerConfig::default()
# with a 120 s time limit that is never reached, so every count below replays exactly.
# The gate fails when `solved` drops, when a case's median count (projections, validity
# checks, iterations) exceeds the baseline by more than `margin` (0.5 = +50%), or when
# the geometric mean of now/baseline over all cases and counts exceeds 1 +
# `aggregate_margin` (0.2 = +20%). See benches/src/gate.rs for why two margins.
# median_time_s is for information only and is never compared.
";

/// What one gate run measured.
struct Measured {
    /// One result per case that ran.
    cases: Vec<CaseResult>,
    /// Scenes that could not be run, and why.
    notes: Vec<String>,
    /// Every trial.
    records: Vec<TrialRecord>,
}

/// Runs every case of the gate on `jobs` threads.
fn measure(jobs: usize) -> Result<Measured, GateError> {
    let mut loaded = Vec::new();
    let mut notes = Vec::new();
    for name in GATE_SCENES {
        match scenes::load(name) {
            Ok(s) => loaded.push(s),
            Err(e) => notes.push(format!("scene {name} not run: {e}")),
        }
    }
    let mut specs = Vec::new();
    for i in 0..loaded.len() {
        for planner in GATE_PLANNERS {
            for trial in 0..GATE_TRIALS {
                specs.push((i, planner, trial));
            }
        }
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| GateError::Pool(e.to_string()))?;
    let records: Vec<TrialRecord> = pool.install(|| {
        specs
            .par_iter()
            .with_max_len(1)
            .map(|&(i, planner, trial)| {
                let scene = &loaded[i];
                let spec = TrialSpec {
                    scene: &scene.name,
                    planner,
                    trial,
                    seed: seed_for(&scene.name, trial),
                    time_limit_s: GATE_TIME_LIMIT_S,
                    leaf_planner: scene.leaf_planner(LeafPlannerKind::Prm),
                    base: scene.config(),
                    // The gate compares the planner's own counts: no simplification.
                    simplify: false,
                };
                run_trial(scene.problem.as_ref(), &spec)
            })
            .collect()
    });
    let mut cases = Vec::new();
    for s in &loaded {
        for planner in GATE_PLANNERS {
            let rs: Vec<&TrialRecord> = records
                .iter()
                .filter(|r| r.scene == s.name && r.planner == planner)
                .collect();
            let med = |f: fn(&TrialRecord) -> f64| {
                median(&rs.iter().map(|r| f(r)).collect::<Vec<_>>()).unwrap_or(0.0)
            };
            cases.push(CaseResult {
                scene: s.name.clone(),
                planner: planner.name().to_owned(),
                trials: trial_indices(),
                solved: rs.iter().filter(|r| r.success()).count() as u32,
                median_projections: med(|r| r.projections as f64),
                median_validity_checks: med(|r| r.validity_checks as f64),
                median_iterations: med(|r| r.iterations as f64),
                median_time_s: (med(|r| r.time_s) * 1e3).round() / 1e3,
            });
        }
    }
    Ok(Measured {
        cases,
        notes,
        records,
    })
}

/// One row of the comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    /// `scene/planner`.
    pub case: String,
    /// The problems found (empty: pass).
    pub failures: Vec<String>,
    /// Notes that do not fail the gate.
    pub notes: Vec<String>,
}

/// Compares `now` with `base`: one verdict per current case, plus one for every baseline
/// case that did not run.
#[must_use]
pub fn compare(base: &Baseline, now: &[CaseResult], time_limited: &[String]) -> Vec<Verdict> {
    let mut out = Vec::new();
    for c in now {
        let key = format!("{}/{}", c.scene, c.planner);
        let mut v = Verdict {
            case: key.clone(),
            failures: Vec::new(),
            notes: Vec::new(),
        };
        if time_limited.contains(&key) {
            v.failures.push(format!(
                "hit the {GATE_TIME_LIMIT_S} s limit: counts not deterministic"
            ));
        }
        match base
            .cases
            .iter()
            .find(|b| b.scene == c.scene && b.planner == c.planner)
        {
            None => v
                .failures
                .push("no baseline for this case (run gate --update)".into()),
            Some(b) => {
                if b.trials != c.trials {
                    v.failures.push(format!(
                        "baseline trials {:?} differ from {:?} (run gate --update)",
                        b.trials, c.trials
                    ));
                }
                if c.solved < b.solved {
                    v.failures
                        .push(format!("solved {} < baseline {}", c.solved, b.solved));
                }
                for (name, was, is) in [
                    ("projections", b.median_projections, c.median_projections),
                    (
                        "validity checks",
                        b.median_validity_checks,
                        c.median_validity_checks,
                    ),
                    ("iterations", b.median_iterations, c.median_iterations),
                ] {
                    if is > was * (1.0 + base.margin) && is > was {
                        v.failures.push(format!(
                            "median {name} {is:.0} > baseline {was:.0} + {:.0}%",
                            base.margin * 100.0
                        ));
                    } else if is < was * (1.0 - base.margin) {
                        v.notes.push(format!(
                            "median {name} fell {was:.0} -> {is:.0}: consider --update"
                        ));
                    }
                }
            }
        }
        out.push(v);
    }
    for b in &base.cases {
        if !now
            .iter()
            .any(|c| c.scene == b.scene && c.planner == b.planner)
        {
            out.push(Verdict {
                case: format!("{}/{}", b.scene, b.planner),
                failures: vec!["in the baseline but not run (scene missing?)".into()],
                notes: Vec::new(),
            });
        }
    }
    out
}

/// The geometric mean over every case present in both and every count of now/baseline
/// (pairs with a zero skipped); `None` when nothing compares.
#[must_use]
pub fn aggregate(base: &Baseline, now: &[CaseResult]) -> Option<f64> {
    let mut logs = Vec::new();
    for c in now {
        let Some(b) = base
            .cases
            .iter()
            .find(|b| b.scene == c.scene && b.planner == c.planner)
        else {
            continue;
        };
        for (was, is) in [
            (b.median_projections, c.median_projections),
            (b.median_validity_checks, c.median_validity_checks),
            (b.median_iterations, c.median_iterations),
        ] {
            if was > 0.0 && is > 0.0 {
                logs.push((is / was).ln());
            }
        }
    }
    (!logs.is_empty()).then(|| (logs.iter().sum::<f64>() / logs.len() as f64).exp())
}

/// The readable table of a comparison.
#[must_use]
pub fn table(base: &Baseline, now: &[CaseResult], verdicts: &[Verdict]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:<30} {:>9} {:>23} {:>23} {:>17}  verdict",
        "case", "solved", "projections", "validity checks", "iterations"
    );
    let pair = |b: Option<f64>, n: Option<f64>| match (b, n) {
        (Some(b), Some(n)) => format!("{b:.0} -> {n:.0}"),
        (None, Some(n)) => format!("- -> {n:.0}"),
        (Some(b), None) => format!("{b:.0} -> -"),
        (None, None) => "-".into(),
    };
    for v in verdicts {
        let c = now
            .iter()
            .find(|c| format!("{}/{}", c.scene, c.planner) == v.case);
        let b = base
            .cases
            .iter()
            .find(|b| format!("{}/{}", b.scene, b.planner) == v.case);
        let solved = match (b, c) {
            (Some(b), Some(c)) => format!("{} -> {}", b.solved, c.solved),
            (None, Some(c)) => format!("- -> {}", c.solved),
            (Some(b), None) => format!("{} -> -", b.solved),
            (None, None) => "-".into(),
        };
        let verdict = if v.failures.is_empty() {
            if v.notes.is_empty() {
                "ok".to_owned()
            } else {
                format!("ok ({})", v.notes.join("; "))
            }
        } else {
            format!("REGRESSION: {}", v.failures.join("; "))
        };
        let _ = writeln!(
            s,
            "{:<30} {:>9} {:>23} {:>23} {:>17}  {verdict}",
            v.case,
            solved,
            pair(
                b.map(|b| b.median_projections),
                c.map(|c| c.median_projections)
            ),
            pair(
                b.map(|b| b.median_validity_checks),
                c.map(|c| c.median_validity_checks)
            ),
            pair(
                b.map(|b| b.median_iterations),
                c.map(|c| c.median_iterations)
            ),
        );
    }
    s
}

/// Reads a baseline file.
///
/// # Errors
/// [`GateError::Io`] or [`GateError::Parse`].
pub fn read_baseline(path: &Path) -> Result<Baseline, GateError> {
    let text = std::fs::read_to_string(path).map_err(|source| GateError::Io {
        path: path.to_owned(),
        source,
    })?;
    toml::from_str(&text).map_err(|e| GateError::Parse {
        path: path.to_owned(),
        reason: e.to_string(),
    })
}

/// The text of a baseline file (header comment and TOML).
///
/// # Errors
/// [`GateError::Parse`] if serialisation fails (it does not for finite numbers).
pub fn baseline_text(base: &Baseline, path: &Path) -> Result<String, GateError> {
    let body = toml::to_string(base).map_err(|e| GateError::Parse {
        path: path.to_owned(),
        reason: e.to_string(),
    })?;
    Ok(format!("{HEADER}\n{body}"))
}

/// Runs the gate: compares with the baseline (or rewrites it with `--update`).
///
/// # Errors
/// [`GateError::Regression`] after printing the table, or I/O and parse errors.
pub fn run(args: &GateArgs) -> Result<(), GateError> {
    let started = Instant::now();
    let path = args.baseline.clone().unwrap_or_else(default_baseline);
    let jobs = args.jobs.unwrap_or_else(crate::machine::cores).max(1);
    let Measured {
        cases: now,
        notes,
        records,
    } = measure(jobs)?;
    let mut o = std::io::stdout().lock();
    for n in &notes {
        let _ = writeln!(o, "note: {n}");
    }
    let time_limited: Vec<String> = records
        .iter()
        .filter(|r| r.failure == "time_limit")
        .map(|r| format!("{}/{}", r.scene, r.planner))
        .collect();
    let elapsed = started.elapsed().as_secs_f64();
    if args.update {
        if !time_limited.is_empty() {
            eprintln!(
                "warning: cases hit the time limit, their counts are not deterministic: {time_limited:?}"
            );
        }
        let (margin, aggregate_margin) = read_baseline(&path)
            .map_or((DEFAULT_MARGIN, DEFAULT_AGGREGATE_MARGIN), |b| {
                (b.margin, b.aggregate_margin)
            });
        let base = Baseline {
            margin,
            aggregate_margin,
            cases: now,
        };
        let text = baseline_text(&base, &path)?;
        std::fs::write(&path, text).map_err(|source| GateError::Io {
            path: path.clone(),
            source,
        })?;
        let _ = writeln!(
            o,
            "wrote {} ({} cases, {} trials, {elapsed:.1} s)",
            path.display(),
            base.cases.len(),
            records.len()
        );
        return Ok(());
    }
    let base = read_baseline(&path)?;
    let verdicts = compare(&base, &now, &time_limited);
    let _ = write!(o, "{}", table(&base, &now, &verdicts));
    let mut bad = verdicts.iter().filter(|v| !v.failures.is_empty()).count();
    if let Some(g) = aggregate(&base, &now) {
        let over = g > 1.0 + base.aggregate_margin;
        let _ = writeln!(
            o,
            "all cases: geometric mean of now/baseline over every count = {g:.3} (limit {:.2}){}",
            1.0 + base.aggregate_margin,
            if over { "  REGRESSION" } else { "  ok" }
        );
        if over {
            bad += 1;
        }
    }
    let _ = writeln!(
        o,
        "gate: {} cases, {} trials, margins +{:.0}% per case and +{:.0}% overall, {elapsed:.1} s: {}",
        verdicts.len(),
        records.len(),
        base.margin * 100.0,
        base.aggregate_margin * 100.0,
        if bad == 0 { "pass" } else { "FAIL" }
    );
    if bad > 0 {
        return Err(GateError::Regression(bad));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case(scene: &str, solved: u32, proj: f64) -> CaseResult {
        CaseResult {
            scene: scene.into(),
            planner: "augmented".into(),
            trials: trial_indices(),
            solved,
            median_projections: proj,
            median_validity_checks: 10.0,
            median_iterations: 5.0,
            median_time_s: 0.1,
        }
    }

    #[test]
    fn compare_flags_regressions_only() {
        let base = Baseline {
            margin: 0.25,
            aggregate_margin: 0.2,
            cases: vec![
                case("a", 3, 100.0),
                case("b", 3, 100.0),
                case("gone", 3, 1.0),
            ],
        };
        let now = vec![
            case("a", 3, 124.0), // within margin
            case("b", 2, 50.0),  // solved dropped; projections improved (note)
            case("new", 3, 1.0), // no baseline
        ];
        let v = compare(&base, &now, &[]);
        assert!(v[0].failures.is_empty(), "{v:?}");
        assert_eq!(v[1].failures.len(), 1);
        assert_eq!(v[1].notes.len(), 1);
        assert!(v[2].failures[0].contains("no baseline"));
        assert!(v[3].failures[0].contains("not run"));
        let over = compare(&base, &[case("a", 3, 126.0)], &["a/augmented".into()]);
        assert_eq!(over[0].failures.len(), 2, "{over:?}");
        let t = table(&base, &now, &v);
        assert!(t.contains("REGRESSION") && t.contains("100 -> 124"), "{t}");
    }

    #[test]
    fn baseline_round_trips_through_toml() {
        let base = Baseline {
            margin: 0.25,
            aggregate_margin: 0.2,
            cases: vec![case("a", 3, 100.0)],
        };
        // Projections x4, the other two counts unchanged: geometric mean 4^(1/3).
        let g = aggregate(&base, &[case("a", 3, 400.0)]).expect("comparable");
        assert!((g - 4f64.powf(1.0 / 3.0)).abs() < 1e-12, "{g}");
        assert!(aggregate(&base, &[case("other", 3, 1.0)]).is_none());
        let p = Path::new("baseline.toml");
        let text = baseline_text(&base, p).expect("serialises");
        assert!(text.starts_with("# CI gate baseline"));
        let back: Baseline = toml::from_str(&text).expect("parses");
        assert_eq!(back, base);
    }
}
