//! The inputs of issue 18 through the front door and the command: each is exit 2 (bad
//! input) or honours its budget, never exit 3. One regression test per reported input that
//! is not a scene-loader check (those are in `domains/tests/hostile_scenes.rs`).

mod common;

use common::{leadplan, s, stderr};
use leadplan::Setup;
use std::path::PathBuf;
use std::time::{Duration, Instant};

fn temp(name: &str) -> PathBuf {
    common::temp("hostile", name)
}

/// long-monkey-6 with 4 cells per dimension and a goal box of 1024 x 1024 cells: a lead
/// search into the goal family scans millions of (family, cell) pairs.
fn goal_with_a_million_cells() -> String {
    let base = domains::shipped_scene_text("long-monkey-6").expect("shipped");
    let text = base
        .replacen(
            "min_transitions = 7\n",
            "min_transitions = 7\ncells = 4\n",
            1,
        )
        .replacen(
            "max = [10.800, 0.200]\n",
            "max = [10.800, 0.200]\ncells = 1024\n",
            1,
        );
    assert!(text.contains("cells = 1024"));
    text
}

#[test]
fn lead_search_honours_time_limit() {
    // Before: with 0.2 s the solve ran 1.2-2.9 s (one lead search never looked at the clock).
    let mut setup = Setup::from_toml(&goal_with_a_million_cells(), "goal.toml").expect("loads");
    setup.set_time_limit(0.2).expect("limit");
    for seed in [1, 2] {
        let started = Instant::now();
        let solution = setup.solve(seed).expect("no internal error");
        let took = started.elapsed();
        assert!(took < Duration::from_millis(700), "seed {seed}: {took:?}");
        if !solution.solved() {
            let why = solution.report.failure().expect("failed").to_string();
            assert!(why.contains("time limit"), "{why}");
        }
    }
}

#[test]
fn weights_file_claims_more_cells_than_data() {
    // Before: `leadplan weights --edge` walked 200,000 x 200,000 cells for one weight (31 s).
    let dir = temp("weights");
    let good = dir.join("w.json");
    let o = leadplan(&["solve", "simple-monkey", "--weights", s(&good)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = std::fs::read_to_string(&good).expect("weights");
    let mut w: serde_json::Value = serde_json::from_str(&text).expect("json");
    let edge = &mut w["edges"][0];
    let name = format!(
        "{}->{}",
        edge["from"].as_str().expect("from"),
        edge["to"].as_str().expect("to")
    );
    edge["rows"] = 200_000.into();
    edge["cols"] = 200_000.into();
    edge["weights"] = serde_json::json!([1.0]);
    let bad = dir.join("bad.json");
    std::fs::write(&bad, w.to_string()).expect("write");
    let svg = dir.join("h.svg");
    for args in [
        vec!["weights", s(&bad)],
        vec!["weights", s(&bad), "--edge", &name, "-o", s(&svg)],
    ] {
        let started = Instant::now();
        let o = leadplan(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(
            err.contains("200000 x 200000") && err.contains("1 weights"),
            "{err}"
        );
        assert!(started.elapsed() < Duration::from_secs(2));
    }
    assert!(!svg.exists());
    // The untouched file still lists.
    assert_eq!(leadplan(&["weights", s(&good)]).status.code(), Some(0));
}

#[test]
fn hostile_scenes_are_exit_2_with_file_item_and_limit() {
    let dir = temp("scenes");
    let valid = include_str!("../../domains/tests/valid-scene.toml");
    let cases = [
        (
            "limits = [-3.14159, 3.14159] }",
            "limits = [-1e308, 1e308] }",
            "body 'arm'",
        ),
        (
            "center = [2.0, 2.0]",
            "center = [1e50, 2.0]",
            "obstacle 'rock'",
        ),
        (
            "min_transitions = 1\n",
            "min_transitions = 1\ncells = 1024\n",
            "16777216",
        ),
        (
            "to = [1.0, 0.0]",
            "to = [1.0, 0.0, 3.1]",
            "invalid length 3",
        ),
    ];
    for (i, (from, to, expect)) in cases.iter().enumerate() {
        assert!(valid.contains(from));
        let path = dir.join(format!("s{i}.toml"));
        std::fs::write(&path, valid.replacen(from, to, 1)).expect("write");
        let o = leadplan(&["solve", s(&path), "--time-limit", "1"]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{to}: {err}");
        assert!(
            err.contains(expect) && err.contains(s(&path)),
            "{to}: {err}"
        );
    }
}

#[test]
fn a_time_limit_of_1e300_seconds_is_no_internal_error() {
    // Found by the Python argument fuzzing (issue 18): a finite, positive time limit too
    // long for a Duration (1e300 s) panicked converting it (exit 3, RuntimeError in
    // Python). Such a limit is now no deadline.
    let o = leadplan(&["solve", "simple-monkey", "--time-limit", "1e300"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let mut setup = Setup::new("simple-monkey").expect("shipped");
    setup.set_time_limit(1e300).expect("a positive limit");
    assert!(setup.solve(1).expect("solves").solved());
}
