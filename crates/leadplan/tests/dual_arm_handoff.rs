//! The shipped 3-D handoff, `dual-arm-handoff`, end to end: solved with fixed seeds by the
//! Augmented and the Dijkstra strategies, each plan validated and made of at least the
//! pick, the arm-to-arm handoff and the place the scene's header argues for, and never an
//! arm holding the rod on the other arm's table (the preflight test checks that those four
//! edges have no transition at all).

mod common;

use common::shipped_3d::{families, solve_validated};
use leadplan::StrategyKind;

const SCENE: &str = "dual-arm-handoff";

fn solves_and_validates(strategy: StrategyKind, seed: u64) {
    let (setup, path) = solve_validated(SCENE, strategy, seed, 600.0);
    assert_eq!(
        setup.dof(),
        21,
        "14 joints and the rod's 7 pose coordinates"
    );
    let seq = families(&setup, &path);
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

solved_by_both!(solves_and_validates, SEED);
