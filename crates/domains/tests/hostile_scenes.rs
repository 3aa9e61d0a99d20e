//! Scene files a user could write by mistake (issue 18): each is refused with exit-2 kind
//! of error naming the file, the item and the limit, or loads in bounded time and memory.
//! One regression test per reported input.

use domains::scene::limits::{MAX_CELLS_PER_DIM, MAX_COORDINATE, MAX_EDGES};
use domains::{SceneError, parse_scene, shipped_scene_text};
use multimodal_planner::MultiModalProblem;
use std::time::{Duration, Instant};

const VALID: &str = include_str!("valid-scene.toml");

/// The valid scene with `from` replaced by `to` (which must be in it).
fn edited(from: &str, to: &str) -> String {
    assert!(VALID.contains(from), "{from:?} not in the valid scene");
    VALID.replacen(from, to, 1)
}

/// The loader's error for `text`, which must be an `Invalid` about `item`; its message.
fn invalid(text: &str, item: &str) -> String {
    match parse_scene(text, "x.toml") {
        Err(SceneError::Invalid {
            file,
            item: got,
            message,
        }) => {
            assert_eq!(file, "x.toml");
            assert!(
                got.contains(item),
                "item {got:?}, expected {item:?}: {message}"
            );
            message
        }
        Err(e) => panic!("expected an invalid {item}, got {e}"),
        Ok(_) => panic!("expected an invalid {item}, the scene loaded"),
    }
}

#[test]
fn huge_joint_limits_do_not_panic() {
    let text = edited(
        "limits = [-3.14159, 3.14159] }",
        "limits = [-1e308, 1e308] }",
    );
    let m = invalid(&text, "body 'arm'");
    assert!(m.contains("joint limits") && m.contains("1e6"), "{m}");
}

#[test]
fn coordinate_1e50_is_rejected() {
    let text = edited("center = [2.0, 2.0]", "center = [1e50, 2.0]");
    let m = invalid(&text, "obstacle 'rock'");
    assert!(m.contains("1e50") && m.contains("scene scale"), "{m}");
    // Just inside the scale loads (the rock is far from the robot).
    let edge = format!("center = [{MAX_COORDINATE}, 2.0]");
    assert!(parse_scene(&edited("center = [2.0, 2.0]", &edge), "x.toml").is_ok());
    // Sizes too: a radius of 1e7.
    let m = invalid(
        &edited("radius = 0.2\n", "radius = 1e7\n"),
        "obstacle 'rock'",
    );
    assert!(m.contains("scene scale"), "{m}");
}

#[test]
fn cells_1024_refused_before_allocation() {
    // cells = 1024 for every family: a 2-D goal family of 2^20 cells, a 2^30-entry table
    // into it (8 GiB). Refused by the loader from the sizes, at once.
    let text = edited(
        "min_transitions = 1\n",
        "min_transitions = 1\ncells = 1024\n",
    );
    let started = Instant::now();
    let m = invalid(&text, "cells");
    assert!(m.contains("16777216") && m.contains("1 GiB"), "{m}");
    assert!(started.elapsed() < Duration::from_secs(1));
    // Past the per-dimension limit, at the top or in a family.
    let over = format!("min_transitions = 1\ncells = {}\n", MAX_CELLS_PER_DIM + 1);
    let m = invalid(&edited("min_transitions = 1\n", &over), "cells");
    assert!(m.contains("1 to 1024"), "{m}");
    let text = edited("max = [0.5, -0.4]", "max = [0.5, -0.4]\ncells = 0");
    invalid(&text, "family 'Goal'");
}

#[test]
fn extra_array_elements_are_rejected() {
    for (from, to) in [
        ("to = [1.0, 0.0]", "to = [1.0, 0.0, 3.1]"),
        ("point = [0.5, 0.0]", "point = [0.5, 0.0, 1.0]"),
        (
            "limits = [-3.14159, 3.14159] }",
            "limits = [-3.14159, 3.14159, 0.0] }",
        ),
        (
            "[-3.0, 3.0], [-3.0, 3.0], [-3.14159, 3.14159]]",
            "[-3.0, 3.0, 1.0], [-3.0, 3.0], [-3.14159, 3.14159]]",
        ),
        (
            "[-3.0, 3.0], [-3.0, 3.0], [-3.14159, 3.14159]]",
            "[-3.0, 3.0], [-3.0, 3.0], [-3.14159, 3.14159], [0.0, 1.0]]",
        ),
        ("to = [0.5, 0.0], radius", "to = [0.5, 0.0, 9.0], radius"),
        ("center = [2.0, 2.0]", "center = [2.0, 2.0, 2.0]"),
        ("min = [-0.5, -0.6]", "min = [-0.5, -0.6, 0.0]"),
        (
            "list = [[\"Tip_A\", \"Goal\"]]",
            "list = [[\"Tip_A\", \"Goal\", \"Tip_A\"]]",
        ),
    ] {
        let err = parse_scene(&edited(from, to), "x.toml").expect_err(to);
        let m = err.to_string();
        assert!(
            matches!(err, SceneError::Parse { .. }) && m.contains("invalid length"),
            "{to}: {m}"
        );
    }
}

/// long-monkey-6 with `cells` for every family and 1000 bars of 1.0 stacked 0.001 apart at
/// x = 20, all within reach of each other: 2,000,000 edges between the two hands' families.
fn thousand_bars(cells: u32) -> String {
    let base = shipped_scene_text("long-monkey-6").expect("shipped");
    let mut text = base.replacen(
        "min_transitions = 7\n",
        &format!("min_transitions = 7\ncells = {cells}\n"),
        1,
    );
    for i in 0..1000 {
        let y = i as f64 * 0.001;
        text.push_str(&format!(
            "\n[[bar]]\nname = \"X{i}\"\nfrom = [20.0, {y}]\nto = [21.0, {y}]\n"
        ));
    }
    text
}

#[test]
fn thousand_bars_load_fast() {
    // 3.7 s before (a linear duplicate check in add_edge over 2 M edges); the budget of the
    // issue is 2 s for any accepted input, and this is the largest graph the limits accept.
    let text = thousand_bars(2);
    let started = Instant::now();
    let scene = parse_scene(&text, "x.toml").expect("loads");
    let took = started.elapsed();
    let edges = scene.graph().edge_count();
    assert!((2_000_000..=MAX_EDGES).contains(&edges), "{edges} edges");
    assert!(took < Duration::from_secs(2), "took {took:?}");
    // With the default 10 cells the same graph's tables (200 M entries) are refused.
    let m = invalid(&thousand_bars(10), "cells");
    assert!(m.contains("families") && m.contains("16777216"), "{m}");
}

#[test]
fn overlapping_obstacles_load_in_bounded_time() {
    let mut text = VALID.to_string();
    for i in 0..10_000 {
        let x = 2.0 + (i % 10) as f64 * 0.01;
        text.push_str(&format!(
            "\n[[obstacle]]\ntype = \"cuboid\"\ncenter = [{x}, -2.0]\nhalf_extents = [0.5, 0.5]\n"
        ));
    }
    let started = Instant::now();
    let scene = parse_scene(&text, "x.toml").expect("loads");
    assert!(started.elapsed() < Duration::from_secs(2));
    let q = scene.start_configuration().to_vec();
    assert!(scene.is_valid(&q, scene.start_mode()));
}

#[test]
fn too_many_things_are_refused_by_count() {
    let mut text = VALID.to_string();
    for i in 0..10_001 {
        text.push_str(&format!(
            "\n[[surface]]\nname = \"S{i}\"\nfrom = [0.0, 0.0]\nto = [1.0, 0.0]\n"
        ));
    }
    let m = invalid(&text, "surfaces");
    assert!(m.contains("10001 surfaces, at most 10000"), "{m}");
    let big = format!("{VALID}\n# {}\n", "x".repeat(9 << 20));
    invalid(&big, "file");
}
