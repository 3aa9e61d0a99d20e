//! Contact that is not collision (issue 17, problem 1), on `tests/scenes/touching-grasp.toml`:
//! a box resting exactly on its shelf and a grasp whose `held` offset equals the gripper's
//! radius. The scene loads (its start touches the shelf), solves with both learning
//! strategies and its plans validate; a configuration pressing the tip into the box deeper
//! than the contact tolerance still fails, in the domain's validity and in the validator.

use domains::Scene;
use leadplan::{PlannerConfig, Setup, StrategyKind, ValidatorConfig};
use multimodal_planner::{
    Mode, MultiModalPath, MultiModalProblem, PathLocation, PathSegment, Violation, coparameter_of,
    validate,
};
use std::path::Path;

const SCENE: &str = "tests/scenes/touching-grasp.toml";

fn scene_path() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(SCENE)
        .display()
        .to_string()
}

fn setup() -> Setup {
    Setup::new(&scene_path()).unwrap_or_else(|e| panic!("{e}"))
}

fn planar(setup: &Setup) -> &Scene {
    setup.scene().scene.planar().expect("a planar scene")
}

/// gripper_x, gripper (tip height), box x, y, angle: the tip above the resting box's
/// centre, `depth` below touching its top (negative: above it).
fn tip_on_box(depth: f64) -> Vec<f64> {
    vec![-1.0, 0.2 + 0.05 - depth, -1.0, 0.1, 0.0]
}

#[test]
fn the_touching_scene_loads_solves_and_validates() {
    for strategy in [StrategyKind::Augmented, StrategyKind::Dijkstra] {
        let mut setup = setup();
        setup
            .set_config(PlannerConfig {
                time_limit_s: Some(60.0),
                ..PlannerConfig::default()
            })
            .unwrap();
        setup.set_strategy(strategy);
        let solution = setup.solve(1).unwrap();
        let path = solution
            .path()
            .unwrap_or_else(|| panic!("{strategy}: not solved"));
        assert!(path.mode_changes() >= 2);
        let validator = ValidatorConfig::for_planner(setup.config());
        match setup.validate(&solution.plan, &validator) {
            Ok(Ok(_)) => {}
            other => panic!("{strategy}: {other:?}"),
        }
    }
}

#[test]
fn the_default_tolerance_is_relative_to_the_scene() {
    // The world spans x in [-1.4, 1.4]: 2.8 wide, 1e-3 of it.
    let setup = setup();
    let tol = planar(&setup).contact_tolerance();
    assert!((tol - 2.8e-3).abs() < 1e-9, "{tol}");
    // The key overrides it (scene length units).
    let text = std::fs::read_to_string(scene_path()).unwrap();
    let given = text.replacen(
        "min_transitions = 2",
        "min_transitions = 2\ncontact_tolerance = 0.01",
        1,
    );
    let s = Setup::from_toml(&given, "given.toml").unwrap();
    assert_eq!(planar(&s).contact_tolerance(), 0.01);
    let negative = text.replacen(
        "min_transitions = 2",
        "min_transitions = 2\ncontact_tolerance = -0.01",
        1,
    );
    let e = Setup::from_toml(&negative, "negative.toml").unwrap_err();
    assert!(e.to_string().contains("contact_tolerance"), "{e}");
}

#[test]
fn touching_passes_and_penetration_fails_in_the_modes_that_allow_contact() {
    let setup = setup();
    let s = planar(&setup);
    let g = s.graph();
    let (on_a, held, on_b) = (
        g.family_by_name("On_A").unwrap(),
        g.family_by_name("Held").unwrap(),
        g.family_by_name("On_B").unwrap(),
    );
    let tol = s.contact_tolerance();
    // Resting on the shelf and touched by the tip: valid while placed (a pick's transition).
    assert!(s.is_collision_free(&tip_on_box(0.0), on_a));
    assert!(s.is_collision_free(&tip_on_box(0.5 * tol), on_a));
    // Deeper than the tolerance: a collision, with the reason named.
    assert!(!s.is_collision_free(&tip_on_box(2.0 * tol), on_a));
    let why = s.collision_report(&tip_on_box(2.0 * tol), on_a).join("; ");
    assert!(why.contains("body 'gripper' hits body 'box'"), "{why}");
    // While held the holder is exempt, and the box may still touch its shelf.
    assert!(s.is_collision_free(&tip_on_box(2.0 * tol), held));
    let sunk = [-1.0, 1.5, -1.0, 0.1 - 2.0 * tol, 0.0];
    assert!(!s.is_collision_free(&sunk, held));
    assert!(!s.is_collision_free(&sunk, on_a));
    // A resting object may touch its own surface's support only: pressed into shelf A by
    // half the tolerance it is fine on A, a collision in On_B (shelf B is its support).
    let settled = [-1.0, 1.5, -1.0, 0.1 - 0.5 * tol, 0.0];
    assert!(s.is_collision_free(&settled, on_a));
    assert!(!s.is_collision_free(&settled, on_b));
    // The start's contact with the shelf is no near miss.
    assert!(s.near_misses(&tip_on_box(-0.5), on_a).is_empty());
}

/// On_A from the start: the tip over the box at height 1.5, then straight down to `depth`
/// below touching it; then one configuration in Held (the pick).
fn pick_path(s: &Scene, depth: f64) -> MultiModalPath {
    let start = s.start_configuration().to_vec();
    let mut configurations = vec![start.clone()];
    let mut push_towards = |target: &[f64]| {
        let from = configurations.last().unwrap().clone();
        let d = from
            .iter()
            .zip(target)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        let steps = (d / 0.05).ceil().max(1.0) as usize;
        for k in 1..=steps {
            let t = k as f64 / steps as f64;
            configurations.push(
                from.iter()
                    .zip(target)
                    .map(|(a, b)| a + t * (b - a))
                    .collect(),
            );
        }
    };
    push_towards(&[-1.0, 1.5, -1.0, 0.1, 0.0]);
    push_towards(&tip_on_box(depth));
    let held = s.graph().family_by_name("Held").unwrap();
    let last = configurations.last().unwrap().clone();
    MultiModalPath {
        segments: vec![
            PathSegment {
                mode: s.start_mode().clone(),
                configurations,
            },
            PathSegment {
                mode: Mode::new(held, coparameter_of(s, held, &last)),
                configurations: vec![last],
            },
        ],
    }
}

#[test]
fn the_validator_applies_the_same_rule() {
    let setup = setup();
    let s = planar(&setup);
    let tol = s.contact_tolerance();
    let config = ValidatorConfig::default();
    // Touching: every configuration and motion passes; the path only stops short of the
    // goal.
    let touching = pick_path(s, 0.0);
    assert!(
        matches!(
            validate(s, &touching, &config),
            Err(Violation::NotInGoal { .. })
        ),
        "{:?}",
        validate(s, &touching, &config)
    );
    // Pressed in by twice the tolerance: the last configuration of the approach collides.
    let pressed = pick_path(s, 2.0 * tol);
    let last = pressed.segments[0].configurations.len() - 1;
    let verdict = validate(s, &pressed, &config);
    assert!(
        matches!(
            verdict,
            Err(Violation::Invalid {
                at: PathLocation { segment: 0, index }
            }) if index == last
        ) || matches!(verdict, Err(Violation::MotionInvalid { .. })),
        "{verdict:?}"
    );
}
