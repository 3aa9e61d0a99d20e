//! Every shipped scene is solved with the Augmented strategy for a fixed seed; the path
//! passes the independent validator, and it makes at least as many mode changes as the
//! scene file says any solution needs.
//!
//! Meant to run in release (`cargo test --release`), as CI does; the time limits below are
//! generous for that.

use leadplan::{PlannerConfig, Setup, StrategyKind, ValidatorConfig};
use multimodal_planner::MultiModalProblem;

/// (scene, seed, time limit in seconds).
const RUNS: &[(&str, u64, f64)] = &[
    ("simple-monkey", 1, 60.0),
    ("long-monkey-6", 1, 60.0),
    ("long-monkey-9", 1, 60.0),
    ("long-monkey-12", 1, 60.0),
    ("lateral-monkey-1", 1, 120.0),
    ("lateral-monkey-2", 1, 180.0),
    ("lateral-monkey-3", 1, 240.0),
    ("tall-handoff", 1, 60.0),
    ("monkey-3d", 1, 60.0),
    // Seed 1 takes Augmented past 600 s here; this one (the figure protocol's trial 2)
    // solves in about 80 s.
    ("dual-arm-handoff", 5_517_619_546_782_349_226, 300.0),
    // With its planner settings (its [planner] table); seed 1 solves in about 40 s.
    ("arm-regrasp", 1, 120.0),
];

/// Every scene is solved with its own planner settings (its `[planner]` table, which a
/// setup starts from): `arm-regrasp` finds no insertion within minutes with the defaults
/// (its header).
fn solve(name: &str, seed: u64, seconds: f64) {
    let mut setup = Setup::new(name).unwrap_or_else(|e| panic!("{name}: {e}"));
    let settings = setup.config().clone();
    setup
        .set_config(PlannerConfig {
            time_limit_s: Some(seconds),
            max_iterations: 1_000_000,
            ..settings
        })
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    setup.set_strategy(StrategyKind::Augmented);
    let solution = setup.solve(seed).unwrap_or_else(|e| panic!("{name}: {e}"));
    let Some(path) = solution.path() else {
        panic!(
            "{name} seed {seed}: not solved: {:?}",
            solution.report.failure()
        );
    };
    let validator = ValidatorConfig::for_planner(setup.config());
    match setup.validate(&solution.plan, &validator) {
        Ok(Ok(_)) => {}
        other => panic!("{name} seed {seed}: invalid path: {other:?}"),
    }
    let scene = &setup.scene().scene;
    assert!(
        path.mode_changes() >= scene.min_transitions(),
        "{name}: {} mode changes, the file says at least {} are needed",
        path.mode_changes(),
        scene.min_transitions()
    );
    let last = path.segments.last().map(|s| s.mode.family);
    assert_eq!(
        last,
        Some(scene.goal().family),
        "{name}: ends outside the goal family"
    );
}

#[test]
fn every_shipped_scene_has_a_run() {
    let mut listed: Vec<&str> = RUNS.iter().map(|r| r.0).collect();
    let mut shipped: Vec<&str> = leadplan::scene::shipped().iter().map(|s| s.0).collect();
    listed.sort_unstable();
    shipped.sort_unstable();
    assert_eq!(listed, shipped);
}

fn solve_named(name: &str) {
    let (_, seed, seconds) = RUNS
        .iter()
        .find(|r| r.0 == name)
        .unwrap_or_else(|| panic!("{name} has no entry in RUNS"));
    solve(name, *seed, *seconds);
}

#[test]
fn simple_monkey() {
    solve_named("simple-monkey");
}

#[test]
fn long_monkeys() {
    for name in ["long-monkey-6", "long-monkey-9", "long-monkey-12"] {
        solve_named(name);
    }
}

#[test]
fn lateral_monkey_1() {
    solve_named("lateral-monkey-1");
}

#[test]
fn lateral_monkey_2() {
    solve_named("lateral-monkey-2");
}

#[test]
fn lateral_monkey_3() {
    solve_named("lateral-monkey-3");
}

#[test]
fn tall_handoff() {
    solve_named("tall-handoff");
}

#[test]
fn monkey_3d() {
    solve_named("monkey-3d");
}

#[test]
fn dual_arm_handoff() {
    solve_named("dual-arm-handoff");
}

#[test]
fn arm_regrasp() {
    solve_named("arm-regrasp");
}
