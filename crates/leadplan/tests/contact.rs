//! Contact that is not collision (issue 17, problem 1), on `tests/scenes/touching-grasp.toml`:
//! a box resting exactly on its shelf and a grasp whose `held` offset equals the gripper's
//! radius. The scene loads (its start touches the shelf), solves with both learning
//! strategies and its plans validate; a configuration pressing the tip into the box deeper
//! than the contact tolerance still fails, in the domain's validity and in the validator.

mod common;

use common::contact::{scene_path, setup_of};

use domains::Scene;
use leadplan::Setup;
use multimodal_planner::{MultiModalPath, MultiModalProblem};

const SCENE: &str = "touching-grasp.toml";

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
    common::contact::solves_and_validates(|| setup_of(SCENE));
}

#[test]
fn the_default_tolerance_is_relative_to_the_scene() {
    // The world spans x in [-1.4, 1.4]: 2.8 wide, 1e-3 of it.
    let setup = setup_of(SCENE);
    let tol = planar(&setup).contact_tolerance();
    assert!((tol - 2.8e-3).abs() < 1e-9, "{tol}");
    // The key overrides it (scene length units).
    let text = std::fs::read_to_string(scene_path(SCENE)).unwrap();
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
    let setup = setup_of(SCENE);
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
    let targets = [vec![-1.0, 1.5, -1.0, 0.1, 0.0], tip_on_box(depth)];
    let held = s.graph().family_by_name("Held").unwrap();
    common::contact::pick_path(s, &targets, 0.05, held)
}

#[test]
fn the_validator_applies_the_same_rule() {
    let setup = setup_of(SCENE);
    let s = planar(&setup);
    common::contact::touching_passes_and_pressed_fails(s, s.contact_tolerance(), |press| {
        pick_path(s, press)
    });
}
