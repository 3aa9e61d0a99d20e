//! What the end-to-end tests of the shipped 3-D arm scenes (`dual_arm_handoff.rs`,
//! `arm_regrasp.rs`) share: the scene's shipped planner settings
//! (its `[planner]` table), one solve with a fixed seed whose plan the validator
//! accepts, the family names of the solved path's segments, and the pair of tests (one
//! per learning strategy) each file runs ([`solved_by_both!`](crate::solved_by_both)).

use leadplan::{PlannerConfig, Setup, StrategyKind, ValidatorConfig};
use multimodal_planner::MultiModalPath;

/// The planner settings shipped with `scene` (its `[planner]` table), which a setup starts
/// from and which turn on the 7-DoF transition settings (damped steps, joint limits held).
pub fn shipped_settings(scene: &str) -> PlannerConfig {
    let setup = Setup::new(scene).expect("shipped");
    let config = setup.config().clone();
    assert!(config.transition_hold_limits && config.transition_damping > 0.0);
    assert_eq!(&config, setup.scene().planner().config());
    config
}

/// `scene` solved by `strategy` with `seed` and its shipped settings, without
/// simplification and within `time_limit_s` (an outer bound only: the run is deterministic
/// for its seed well inside it); panics unless it is solved and the validator accepts the
/// plan as the path the planner returned, with at least the scene's `min_transitions` mode
/// changes. Returns the front door and the path.
pub fn solve_validated(
    scene: &str,
    strategy: StrategyKind,
    seed: u64,
    time_limit_s: f64,
) -> (Setup, MultiModalPath) {
    let mut setup = Setup::new(scene).expect("shipped");
    assert!(setup.scene().is_spatial());
    setup
        .set_config(PlannerConfig {
            time_limit_s: Some(time_limit_s),
            max_iterations: 1_000_000,
            ..shipped_settings(scene)
        })
        .expect("valid settings");
    setup.set_strategy(strategy);
    setup.set_simplify(false);
    let solution = setup.solve(seed).expect("plannable");
    let path = solution
        .path()
        .unwrap_or_else(|| panic!("{strategy:?} seed {seed}: {:?}", solution.report.outcome))
        .clone();
    let validator = ValidatorConfig::for_planner(setup.config());
    match setup.validate(&solution.plan, &validator) {
        Ok(Ok(valid)) => assert_eq!(valid.path, path),
        other => panic!("{strategy:?} seed {seed}: invalid plan: {other:?}"),
    }
    assert!(path.mode_changes() >= setup.scene().scene.min_transitions());
    (setup, path)
}

/// The family names of a solved path's segments, in order.
pub fn families(setup: &Setup, path: &MultiModalPath) -> Vec<String> {
    let names = setup.families();
    path.segments
        .iter()
        .map(|s| names[s.mode.family.index()].clone())
        .collect()
}

/// The two tests of a shipped 3-D scene: `check(strategy, seed)` with the Augmented and
/// with the Dijkstra strategy, as two tests (so they run side by side).
#[macro_export]
macro_rules! solved_by_both {
    ($check:ident, $seed:expr) => {
        #[test]
        fn augmented_solves_with_a_fixed_seed_and_its_plan_validates() {
            $check(leadplan::StrategyKind::Augmented, $seed);
        }

        #[test]
        fn dijkstra_solves_with_a_fixed_seed_and_its_plan_validates() {
            $check(leadplan::StrategyKind::Dijkstra, $seed);
        }
    };
}
