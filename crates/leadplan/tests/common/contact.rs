//! What the contact tests (`contact.rs`, planar, and `contact_3d.rs`) share: solving a
//! touching scene with both learning strategies and validating its plans, and a pick path
//! (straight steps in the start's mode, then the last configuration in the held family)
//! checked by the validator touching and pressed in; and where their scenes are.

use leadplan::{PlannerConfig, Setup, StrategyKind, ValidatorConfig};
use multimodal_planner::{
    Mode, MultiModalPath, MultiModalProblem, PathLocation, PathSegment, Violation, coparameter_of,
    validate,
};
use std::path::{Path, PathBuf};
use transition_graph::FamilyId;

/// The directory of the test scenes, `crates/leadplan/tests/scenes`.
pub fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes")
}

/// The path of the test scene `file` in [`scenes_dir`], as the command takes it.
pub fn scene_path(file: &str) -> String {
    scenes_dir().join(file).display().to_string()
}

/// The front door on the test scene `file`, panicking with its error.
pub fn setup_of(file: &str) -> Setup {
    Setup::new(&scene_path(file)).unwrap_or_else(|e| panic!("{e}"))
}

/// The scene of `setup()` solves with seed 1 with Augmented and Dijkstra (60 s each), with
/// at least two mode changes, and its plans validate.
pub fn solves_and_validates(setup: impl Fn() -> Setup) {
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

/// The start of `problem`, then straight steps of at most `step` through each of `targets`
/// in the start's mode; then the last configuration in family `held` (a pick).
pub fn pick_path<P: MultiModalProblem>(
    problem: &P,
    targets: &[Vec<f64>],
    step: f64,
    held: FamilyId,
) -> MultiModalPath {
    let mut configurations = vec![problem.start_configuration().to_vec()];
    for target in targets {
        let from = configurations.last().unwrap().clone();
        let d = from
            .iter()
            .zip(target)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        let steps = (d / step).ceil().max(1.0) as usize;
        for k in 1..=steps {
            let t = k as f64 / steps as f64;
            configurations.push(
                from.iter()
                    .zip(target)
                    .map(|(a, b)| a + t * (b - a))
                    .collect(),
            );
        }
    }
    let last = configurations.last().unwrap().clone();
    MultiModalPath {
        segments: vec![
            PathSegment {
                mode: problem.start_mode().clone(),
                configurations,
            },
            PathSegment {
                mode: Mode::new(held, coparameter_of(problem, held, &last)),
                configurations: vec![last],
            },
        ],
    }
}

/// The validator passes every configuration and motion of `touching` (which only stops
/// short of the goal) and finds `pressed` colliding at the approach's last configuration
/// (or on the motion into it).
pub fn touching_passes_and_pressed_fails<P: MultiModalProblem>(
    problem: &P,
    tolerance: f64,
    pick_path: impl Fn(f64) -> MultiModalPath,
) {
    let (touching, pressed) = (&pick_path(0.0), &pick_path(2.0 * tolerance));
    let config = ValidatorConfig::default();
    let verdict = validate(problem, touching, &config);
    assert!(
        matches!(verdict, Err(Violation::NotInGoal { .. })),
        "{verdict:?}"
    );
    let last = pressed.segments[0].configurations.len() - 1;
    let verdict = validate(problem, pressed, &config);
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
