//! The shipped 3-D handoff, `dual-arm-handoff`, end to end: solved with fixed seeds by the
//! Augmented and the Dijkstra strategies, each plan validated and made of at least the
//! pick, the arm-to-arm handoff and the place the scene's header argues for, and never an
//! arm holding the rod on the other arm's table (the preflight test checks that those four
//! edges have no transition at all).

use leadplan::{PlannerConfig, Setup, StrategyKind, ValidatorConfig};
use multimodal_planner::MultiModalPath;

const SCENE: &str = "dual-arm-handoff";

/// The scene's own planner settings (its `[planner]` table: damped transition steps,
/// joint limits held, seeds at the node and near it), which a setup starts from.
fn shipped_settings() -> PlannerConfig {
    let setup = Setup::new(SCENE).expect("shipped");
    let config = setup.config().clone();
    assert!(config.transition_hold_limits && config.transition_damping > 0.0);
    assert_eq!(&config, setup.scene().planner().config());
    config
}

/// The family names of a solved path's segments, in order.
fn families(setup: &Setup, path: &MultiModalPath) -> Vec<String> {
    let names = setup.families();
    path.segments
        .iter()
        .map(|s| names[s.mode.family.index()].clone())
        .collect()
}

fn solves_and_validates(strategy: StrategyKind, seed: u64) {
    let mut setup = Setup::new(SCENE).expect("shipped");
    assert!(setup.scene().is_spatial());
    assert_eq!(
        setup.dof(),
        21,
        "14 joints and the rod's 7 pose coordinates"
    );
    setup
        .set_config(PlannerConfig {
            // An outer bound only: the run is deterministic for its seed well inside it.
            time_limit_s: Some(600.0),
            max_iterations: 1_000_000,
            ..shipped_settings()
        })
        .expect("valid settings");
    setup.set_strategy(strategy);
    setup.set_simplify(false);
    let solution = setup.solve(seed).expect("plannable");
    let path = solution
        .path()
        .unwrap_or_else(|| panic!("{strategy:?} seed {seed}: {:?}", solution.report.outcome));
    let validator = ValidatorConfig::for_planner(setup.config());
    match setup.validate(&solution.plan, &validator) {
        Ok(Ok(valid)) => assert_eq!(Some(&valid.path), solution.path()),
        other => panic!("{strategy:?} seed {seed}: invalid plan: {other:?}"),
    }
    let scene = &setup.scene().scene;
    assert!(path.mode_changes() >= scene.min_transitions());
    let seq = families(&setup, path);
    assert_eq!(seq.first().map(String::as_str), Some("On_A"), "{seq:?}");
    assert_eq!(seq.last().map(String::as_str), Some("On_B"), "{seq:?}");
    // The rod leaves table A in the left hand, reaches table B in the right one, and
    // passes between them hand to hand.
    for pair in seq.windows(2) {
        let step = (pair[0].as_str(), pair[1].as_str());
        assert!(
            !matches!(
                step,
                ("On_A", "Held_R") | ("Held_R", "On_A") | ("On_B", "Held_L") | ("Held_L", "On_B")
            ),
            "{strategy:?} seed {seed}: an arm reached the other arm's table: {seq:?}"
        );
    }
    assert!(
        seq.windows(2).any(|p| p[0] == "Held_L" && p[1] == "Held_R"),
        "{strategy:?} seed {seed}: no handoff: {seq:?}"
    );
}

/// The seed of the figure protocol's trial 2 on this scene (`seed_for`), which both
/// strategies solve (in 82 s and 68 s with the default transition settings, which also
/// take Augmented past 600 s on seed 1).
const SEED: u64 = 5_517_619_546_782_349_226;

#[test]
fn augmented_solves_with_a_fixed_seed_and_its_plan_validates() {
    solves_and_validates(StrategyKind::Augmented, SEED);
}

#[test]
fn dijkstra_solves_with_a_fixed_seed_and_its_plan_validates() {
    solves_and_validates(StrategyKind::Dijkstra, SEED);
}
