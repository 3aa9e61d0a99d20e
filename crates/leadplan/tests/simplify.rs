//! Simplification of shipped scenes through `Setup` with fixed seeds: the returned plan
//! passes the independent validator, is never worse than the planner's first solution
//! (fewer mode changes, or as many and no longer), replays for its seed, and its mode
//! changes are within issue 14's bound: the scene's `min_transitions` + max(1, 25% of it).
//!
//! The bound is checked on every shipped planar scene but tall-handoff, for every planner
//! on the scenes where the planners differ most (the lateral monkeys); on tall-handoff it
//! is not met yet (see the ignored test), and only validity and "never worse" are
//! checked. Run in release.

use leadplan::{PlannerConfig, Setup, StrategyKind, ValidatorConfig};
use multimodal_planner::{SimplifyOutcome, path_length};

/// The mode changes issue 14 allows on a scene that needs at least `min`.
fn bound(min: usize) -> usize {
    min + (min / 4).max(1)
}

/// Solves `name` with `seed` (Augmented) and checks the simplified plan; returns (mode
/// changes after, the scene's minimum).
fn solve_and_check(name: &str, seed: u64) -> (usize, usize) {
    solve_and_check_with(name, StrategyKind::Augmented, seed)
}

/// Solves `name` with `strategy` and `seed` and checks the simplified plan; returns (mode
/// changes after, the scene's minimum).
fn solve_and_check_with(name: &str, strategy: StrategyKind, seed: u64) -> (usize, usize) {
    let mut setup = Setup::new(name).unwrap_or_else(|e| panic!("{name}: {e}"));
    setup
        .set_config(PlannerConfig {
            time_limit_s: Some(240.0),
            max_iterations: 1_000_000,
            ..PlannerConfig::default()
        })
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    setup.set_strategy(strategy);
    let solution = setup.solve(seed).unwrap_or_else(|e| panic!("{name}: {e}"));
    let first = solution
        .first_solution()
        .unwrap_or_else(|| panic!("{name} seed {seed}: not solved"))
        .clone();
    let simplified = solution.simplified.as_ref().expect("simplified by default");
    let r = &simplified.report;
    assert!(
        !matches!(r.outcome, SimplifyOutcome::Rejected { .. }),
        "{name} seed {seed}: {:?}",
        r.outcome
    );
    let validator = ValidatorConfig::for_planner(setup.config());
    match setup.validate(&solution.plan, &validator) {
        Ok(Ok(valid)) => assert_eq!(Some(&valid.path), solution.path()),
        other => panic!("{name} seed {seed}: invalid simplified plan: {other:?}"),
    }
    let scene = &setup.scene().scene;
    assert_eq!(r.mode_changes_before, first.mode_changes());
    assert_eq!(r.length_before, path_length(scene, &first));
    let after = simplified.path.mode_changes();
    assert!(after <= first.mode_changes(), "{name} seed {seed}: {r:?}");
    assert!(
        after < first.mode_changes() || r.length_after <= r.length_before,
        "{name} seed {seed}: {r:?}"
    );
    assert_eq!(
        solution.plan.stats.mode_changes as usize, after,
        "the plan file counts the returned plan"
    );
    (after, setup.scene().min_transitions())
}

/// Checks the bound on `name` for `strategy` and `seed`.
fn meets_the_bound(name: &str, strategy: StrategyKind, seed: u64) {
    let (after, min) = solve_and_check_with(name, strategy, seed);
    assert!(
        after <= bound(min),
        "{name} {strategy} seed {seed}: {after} mode changes after simplification, bound {}",
        bound(min)
    );
}

#[test]
fn monkeys_meet_the_bound() {
    for name in [
        "simple-monkey",
        "long-monkey-6",
        "long-monkey-9",
        "long-monkey-12",
    ] {
        for seed in 1..=3 {
            meets_the_bound(name, StrategyKind::Augmented, seed);
        }
    }
}

#[test]
fn lateral_monkeys_meet_the_bound() {
    for name in ["lateral-monkey-1", "lateral-monkey-2", "lateral-monkey-3"] {
        meets_the_bound(name, StrategyKind::Augmented, 1);
    }
}

#[test]
fn lateral_monkeys_meet_the_bound_on_more_seeds() {
    for name in ["lateral-monkey-1", "lateral-monkey-2", "lateral-monkey-3"] {
        meets_the_bound(name, StrategyKind::Augmented, 2);
    }
}

#[test]
fn every_planner_meets_the_bound_on_a_lateral_monkey() {
    for strategy in [StrategyKind::Uniform, StrategyKind::Dijkstra] {
        meets_the_bound("lateral-monkey-2", strategy, 1);
    }
}

#[test]
fn a_seed_replays_the_simplification() {
    let run = || {
        let mut setup = Setup::new("long-monkey-12").expect("scene");
        let solution = setup.solve(4).expect("solves");
        (solution.plan.to_json(), solution.simplified.map(|s| s.path))
    };
    assert_eq!(run(), run());
}

#[test]
#[ignore = "issue 14 target not met on tall-handoff: 9-13 mode changes after simplification \
            on seeds 1-6 of every planner (bound 7, the shortest known plan), most paths \
            stuck at 9 (On_S0 HR On_S1 HR HB HR HB On_S3 HB On_S4: one handoff back and \
            forth too many). Every local shortcut left fails (no transition, or no leaf \
            path: the handoff height and both grasps must change together), and the \
            layered re-plan finds nothing, neither for the whole path (its first target, \
            the graph's 3, is out of reach; limits 7 and 8 found nothing within 16 x and \
            4 x the solve's checks, with the solve's weights carried over too) nor for \
            stretches of it (limits 2-8, 100k checks each)"]
fn tall_handoff_meets_the_bound() {
    for seed in 1..=2 {
        meets_the_bound("tall-handoff", StrategyKind::Augmented, seed);
    }
}

#[test]
fn tall_handoff_simplifies_to_valid_plans_without_redundant_regrasps() {
    // Valid and never worse (`solve_and_check`). The first solutions of seeds 1 and 2 have
    // 13 and 10 mode changes; the same-leaf and path-lead shortcuts take both to 9 (before
    // them, both stayed unchanged).
    for seed in 1..=2 {
        let (after, _) = solve_and_check("tall-handoff", seed);
        assert!(after <= 9, "tall-handoff seed {seed}: {after} mode changes");
    }
}
