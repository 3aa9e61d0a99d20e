//! Contact that is not collision in 3-D scenes (issue 17, problem 1), on
//! `tests/scenes/touching-grasp-3d.toml`: a rod resting exactly on its table and a hand
//! whose fingers touch it at every grasp. Without the rule the start and every grasp
//! collide; with it the scene solves with both learning strategies and its plans validate;
//! pressing a finger into the rod or the rod into a table deeper than the contact tolerance
//! still fails, in the domain's validity and in the validator; bad `contact_tolerance`
//! values are located errors (exit 2).

mod common;

use common::contact::{scene_path, setup_of};

use common::{assert_report, code, leadplan, s, temp};
use domains::SpatialScene;
use leadplan::{PreflightWarning, Setup};
use multimodal_planner::{MultiModalPath, MultiModalProblem};
use std::path::PathBuf;
use transition_graph::FamilyId;

const SCENE: &str = "touching-grasp-3d.toml";

fn spatial(setup: &Setup) -> &SpatialScene {
    setup.scene().scene.spatial().expect("a 3-D scene")
}

fn family(s: &SpatialScene, name: &str) -> FamilyId {
    s.graph().family_by_name(name).unwrap()
}

/// The start (the hand above, the rod on table A) with the rod's centre `sunk` below
/// resting on table A (negative: above it).
fn rod_sunk(s: &SpatialScene, sunk: f64) -> Vec<f64> {
    let mut q = s.start_configuration().to_vec();
    q[7] -= sunk;
    q
}

/// The rod resting on table A and the hand at a top grasp of its centre (tool centre point
/// on its axis, palm up), moved `press` along y: the right finger then presses into the rod
/// by `press` (negative: a gap).
fn grasp(s: &SpatialScene, press: f64) -> Vec<f64> {
    let mut q = s.start_configuration().to_vec();
    q[..5].copy_from_slice(&[0.5, 0.5 + press, 0.22, 0.0, 0.0]);
    q
}

#[test]
fn without_the_rule_the_start_and_the_grasps_collide() {
    let setup = setup_of(SCENE);
    let s = spatial(&setup);
    let strict = s.collider();
    // The start touches table A, and a grasp touches the rod with both fingers.
    assert!(!strict.is_valid(s.start_configuration()));
    assert!(!strict.is_valid(&grasp(s, 0.0)));
    let (on_a, held) = (family(s, "On_A"), family(s, "Held"));
    assert!(s.is_collision_free(s.start_configuration(), on_a));
    assert!(s.is_collision_free(&grasp(s, 0.0), on_a));
    assert!(s.is_collision_free(&grasp(s, 0.0), held));
    // (That the grasp lies on both leaves, a transition, the validator's check below shows.)
}

#[test]
fn penetration_beyond_the_tolerance_fails_in_every_mode_and_the_validator() {
    let setup = setup_of(SCENE);
    let s = spatial(&setup);
    let (on_a, held, on_b) = (family(s, "On_A"), family(s, "Held"), family(s, "On_B"));
    let tol = s.contact_tolerance();
    // A finger pressed into the resting rod: within the tolerance a pick's transition,
    // beyond it a collision with the reason named.
    assert!(s.is_collision_free(&grasp(s, 0.5 * tol), on_a));
    assert!(!s.is_collision_free(&grasp(s, 2.0 * tol), on_a));
    let why = s.collision_report(&grasp(s, 2.0 * tol), on_a).join("; ");
    assert!(why.contains("link 'hand' hits link 'rod'"), "{why}");
    // While held, the hand and its rod are exempt from each other (as in the plane).
    assert!(s.is_collision_free(&grasp(s, 2.0 * tol), held));
    // The rod pressed into table A: within the tolerance in A's modes and its neighbour's
    // (Held), beyond it in none; table A is no support of On_B, which is not A's neighbour.
    for f in [on_a, held] {
        assert!(s.is_collision_free(&rod_sunk(s, 0.5 * tol), f));
        assert!(!s.is_collision_free(&rod_sunk(s, 2.0 * tol), f));
    }
    assert!(!s.is_collision_free(&rod_sunk(s, 0.5 * tol), on_b));
    let why = s.collision_report(&rod_sunk(s, 2.0 * tol), on_a).join("; ");
    assert!(why.contains("link 'rod' hits obstacle 'table_a'"), "{why}");
    // An obstacle nothing may touch: the hand's fingers into table A.
    let mut into_table = s.start_configuration().to_vec();
    into_table[..3].copy_from_slice(&[0.5, 0.35, 0.205 - 0.5 * tol]);
    assert!(!s.collider().is_valid(&into_table));
    assert!(!s.is_collision_free(&into_table, on_a));
    // The validator applies the same rule to a pick touching and pressed in.
    common::contact::touching_passes_and_pressed_fails(s, tol, |press| pick_path(s, press));
}

/// On_A from the start: the hand straight to above the rod's centre, then down to the
/// grasp pressed `press` into the rod; then that configuration in Held (the pick).
fn pick_path(s: &SpatialScene, press: f64) -> MultiModalPath {
    let mut above = grasp(s, press);
    above[2] = 0.4;
    let targets = [above, grasp(s, press)];
    common::contact::pick_path(s, &targets, 0.02, family(s, "Held"))
}

/// The scene with its text's first `from` replaced by `to`, in a fresh folder `name`
/// with its URDF.
fn variant(name: &str, from: &str, to: &str) -> PathBuf {
    let dir = temp("contact3d", name);
    let text = std::fs::read_to_string(scene_path(SCENE)).unwrap();
    assert!(text.contains(from), "{from}");
    std::fs::copy(
        common::contact::scenes_dir().join("gantry.urdf"),
        dir.join("gantry.urdf"),
    )
    .unwrap();
    let path = dir.join("scene.toml");
    std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
    path
}

/// The scene with `contact_tolerance = value` added.
fn with_tolerance(name: &str, value: &str) -> PathBuf {
    let to = format!("min_transitions = 2\ncontact_tolerance = {value}");
    variant(name, "min_transitions = 2", &to)
}

#[test]
fn a_start_just_clear_of_an_obstacle_is_a_preflight_warning() {
    let setup = setup_of(SCENE);
    let s = spatial(&setup);
    let (on_a, tol) = (family(s, "On_A"), s.contact_tolerance());
    // The start (the rod resting on its support) is no near miss; the fingers half the
    // tolerance above table A are, twice the tolerance above it are not.
    assert!(s.near_misses(s.start_configuration(), on_a).is_empty());
    let mut hover = s.start_configuration().to_vec();
    hover[..3].copy_from_slice(&[0.5, 0.35, 0.205 + 0.5 * tol]);
    let near = s.near_misses(&hover, on_a);
    assert!(!near.is_empty(), "{near:?}");
    for (_, obstacle, distance) in &near {
        assert_eq!(obstacle, "table_a");
        assert!((distance - 0.5 * tol).abs() < 2e-5, "{near:?}");
    }
    hover[2] = 0.205 + 2.0 * tol;
    assert!(s.near_misses(&hover, on_a).is_empty());
    // The same start in the file: `leadplan info` and the front door warn.
    let start = "joints = { x = 0.5, y = 0.0, z = 0.6,";
    let close = format!("joints = {{ x = 0.5, y = 0.35, z = {},", 0.205 + 0.5 * tol);
    let path = variant("hover", start, &close);
    let warnings = Setup::new(common::s(&path)).unwrap().preflight().unwrap();
    assert!(
        warnings.iter().any(|w| matches!(
            w,
            PreflightWarning::StartTouching { family, obstacle, .. }
                if family == "On_A" && obstacle == "table_a"
        )),
        "{warnings:?}"
    );
    let o = leadplan(&["info", common::s(&path)]);
    let (out, err) = (
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr),
    );
    let said = format!("{out}{err}");
    assert!(
        said.contains("warning:") && said.contains("table_a"),
        "{said}"
    );
}

#[test]
fn the_tolerance_defaults_to_the_scene_scale_and_the_key_is_checked() {
    // The tables span y in [-0.7, 0.7]: 1.4, and 1e-3 of it.
    let tol = spatial(&setup_of(SCENE)).contact_tolerance();
    assert!((tol - 1.4e-3).abs() < 1e-9, "{tol}");
    let given = with_tolerance("given", "0.01");
    let setup = Setup::new(s(&given)).unwrap();
    assert_eq!(spatial(&setup).contact_tolerance(), 0.01);
    // Zero: exact touching only, f32 rounding aside; the start is then in collision or
    // not, but the value is accepted.
    let zero = with_tolerance("zero", "0.0");
    let o = leadplan(&["info", s(&zero)]);
    assert!(!String::from_utf8_lossy(&o.stderr).contains("contact_tolerance"));
    for (name, value, expect) in [
        (
            "negative",
            "-0.01",
            "must be a finite number > 0, got -0.01",
        ),
        ("nan", "nan", "must be a finite number > 0, got NaN"),
        ("too-large", "1e7", "contact tolerance"),
    ] {
        let path = with_tolerance(name, value);
        let o = leadplan(&["info", s(&path)]);
        assert_eq!(code(&o), 2, "{name}");
        assert_report(&o, expect);
        assert_report(&o, &format!("{}: contact_tolerance", s(&path)));
        let e = Setup::new(s(&path)).unwrap_err();
        assert!(e.to_string().contains("contact_tolerance"), "{name}: {e}");
    }
}

#[test]
fn the_touching_3d_scene_solves_and_validates() {
    common::contact::solves_and_validates(|| setup_of(SCENE));
}
