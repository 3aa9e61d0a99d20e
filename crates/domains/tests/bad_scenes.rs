//! Every broken scene in `tests/bad-scenes/` is rejected with its own clear message, and the
//! valid scene they are copies of loads. `bad-scenes/robots/` holds the robot files some of
//! them include.

use domains::{SceneError, load_scene_file, parse_scene};
use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests")
}

/// (file, fragments the message must contain).
const CASES: &[(&str, &[&str])] = &[
    (
        "syntax",
        &["syntax.toml:31:", "missing comma between array elements"],
    ),
    (
        "unknown-key",
        &["unknown-key.toml:30:", "unknown field `colour`"],
    ),
    (
        "wrong-type",
        &["wrong-type.toml:22:", "invalid type", "expected a number"],
    ),
    (
        "unknown-constant",
        &["unknown-constant.toml:22:", "unknown constant 'big'"],
    ),
    (
        "bad-expression",
        &["bad-expression.toml:52:", "\"pi/2)\"", "unexpected ')'"],
    ),
    (
        "missing-include",
        &[
            "missing-include.toml:7:",
            "include \"robots/no-such-robot.toml\"",
            "no such file",
        ],
    ),
    (
        "recursive-include",
        &[
            "loop-b.toml:2:",
            "includes itself: ",
            "recursive-include.toml -> ",
            "loop-a.toml -> ",
        ],
    ),
    (
        "unknown-limits-body",
        &["robot.limits", "unknown body 'torso'"],
    ),
    (
        "exclude-missing-edge",
        &["excluded edge Goal -> Tip_A", "no rule made this edge"],
    ),
    (
        "unknown-family",
        &["edge Tip_A -> Nope", "unknown family 'Nope'"],
    ),
    ("zero-length-bar", &["bar 'A'", "zero length"]),
    ("non-finite", &["obstacle 'rock'", "finite number", "NaN"]),
    (
        "start-in-collision",
        &["start", "in collision", "body 'base' hits obstacle 'rock'"],
    ),
    (
        "start-off-leaf",
        &["start", "off its leaf", "family 'Tip_A'"],
    ),
    (
        "start-past-bar-end",
        &["start", "off its leaf", "outside [0, 1]"],
    ),
    ("empty-goal-box", &["goal", "empty co-parameter box"]),
    ("empty-box", &["family 'Goal'", "empty box"]),
    ("unknown-parent", &["body 'arm'", "unknown parent 'torso'"]),
    (
        "unreachable-goal",
        &["goal", "cannot be reached", "'Tip_A'"],
    ),
    (
        "bad-joint-limits",
        &["body 'arm'", "joint limits [1, -1] is empty"],
    ),
    ("negative-radius", &["body 'arm'", "capsule radius", "> 0"]),
    (
        "missing-start-joint",
        &["start", "no joint value for body 'arm'"],
    ),
    (
        "unknown-rule",
        &["edges", "unknown rule 'teleport'", "bars_within_reach"],
    ),
    (
        "unknown-end-effector",
        &["grasp rule for 'claw'", "unknown end-effector 'claw'"],
    ),
    (
        "self-loop-edge",
        &["edge Goal -> Goal", "from a family to itself"],
    ),
    ("duplicate-body", &["body 'arm'", "defined twice"]),
    (
        "start-out-of-bounds",
        &[
            "start",
            "body 'base' coordinate 2 = -0.5",
            "outside its joint limits",
        ],
    ),
    (
        "unknown-joint-type",
        &["unknown-joint-type.toml:", "unknown variant `helical`"],
    ),
];

#[test]
fn the_valid_scene_loads() {
    let s = load_scene_file(&dir().join("valid-scene.toml")).unwrap();
    assert_eq!(s.dof(), 4);
    assert_eq!(s.family_names().collect::<Vec<_>>(), vec!["Goal", "Tip_A"]);
}

#[test]
fn every_bad_scene_is_rejected_with_its_message() {
    let mut files: Vec<String> = std::fs::read_dir(dir().join("bad-scenes"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|name| name.ends_with(".toml"))
        .collect();
    files.sort();
    let mut listed: Vec<String> = CASES.iter().map(|c| format!("{}.toml", c.0)).collect();
    listed.sort();
    assert_eq!(
        files, listed,
        "every file in bad-scenes/ has a case here and back"
    );
    let mut messages = std::collections::HashSet::new();
    for (name, fragments) in CASES {
        let path = dir().join("bad-scenes").join(format!("{name}.toml"));
        let err = load_scene_file(&path).expect_err(name).to_string();
        for f in *fragments {
            assert!(err.contains(f), "{name}: message {err:?} lacks {f:?}");
        }
        assert!(err.contains(&format!("{name}.toml")), "{name}: {err}");
        assert!(
            messages.insert(err.clone()),
            "{name}: message not distinct: {err}"
        );
    }
}

#[test]
fn parse_errors_carry_line_and_column() {
    let text = "name = \"x\"\ndescription = 3\n";
    match parse_scene(text, "inline.toml") {
        Err(SceneError::Parse { file, line, .. }) => {
            assert_eq!(file, "inline.toml");
            assert_eq!(line, 2);
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
}

#[test]
fn unknown_names_and_missing_files() {
    let e = domains::load_scene("no-such-scene")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("unknown scene 'no-such-scene'") && e.contains("simple-monkey"),
        "{e}"
    );
    let e = load_scene_file(&dir().join("nope.toml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("nope.toml: cannot read"), "{e}");
    // A path loads through load_scene too.
    let p = dir().join("valid-scene.toml");
    assert!(domains::load_scene(p.to_str().unwrap()).is_ok());
}
