//! The shipped 3-D regrasp, `arm-regrasp`, end to end: solved with a fixed seed by the
//! Augmented and the Dijkstra strategies with the scene's planner settings, each plan
//! validated, with at least the scene's four mode changes, and made of what the scene's
//! header argues: the first grasp (from the cradles) in the middle of the box, where it
//! cannot insert it, and the box entering the slot held within 0.1 of its outer end.

mod common;

use common::shipped_3d::{families, solve_validated};
use leadplan::StrategyKind;

const SCENE: &str = "arm-regrasp";

/// The grasp of the box's held segments, where along it (0 its outer end in the slot, 1
/// the inner one), in order.
fn grasps_along(setup: &leadplan::Setup, path: &multimodal_planner::MultiModalPath) -> Vec<f64> {
    let names = families(setup, path);
    path.segments
        .iter()
        .zip(&names)
        .filter(|(_, name)| name.as_str() == "Box_held")
        .map(|(s, _)| s.mode.theta[0])
        .collect()
}

fn solves_and_validates(strategy: StrategyKind, seed: u64) {
    let (setup, path) = solve_validated(SCENE, strategy, seed, 60.0);
    assert_eq!(setup.dof(), 14, "7 joints and the box's 7 pose coordinates");
    let seq = families(&setup, &path);
    assert_eq!(
        seq.first().map(String::as_str),
        Some("Box_on_table"),
        "{seq:?}"
    );
    assert_eq!(
        seq.last().map(String::as_str),
        Some("Box_in_slot"),
        "{seq:?}"
    );
    let along = grasps_along(&setup, &path);
    assert!(
        along.len() >= 2,
        "{strategy:?} seed {seed}: no regrasp: {seq:?}"
    );
    // The grasp segment runs from 0.24 before the box's centre to 0.24 after it, so its
    // middle 0.28 (the only grasps the cradles leave) is [0.21, 0.79] and a grasp within
    // 0.1 of the outer end is below 0.19.
    let (first, last) = (along[0], along[along.len() - 1]);
    assert!(
        (0.2..=0.8).contains(&first),
        "{strategy:?} seed {seed}: the first grasp is at {first}"
    );
    assert!(
        last <= 0.19,
        "{strategy:?} seed {seed}: the box entered the slot held at {last}"
    );
}

/// A seed both strategies solve well within the limit: with the shipped settings
/// Augmented in 13.4 s and Dijkstra in 4.8 s (the scene's header).
const SEED: u64 = 2;

solved_by_both!(solves_and_validates, SEED);
