//! Failure reports (issue 17): `solve --report` and `leadplan explain` on a deliberately
//! impossible scene (`tests/scenes/out-of-reach.toml`: bar 2 beyond the monkey's span, the
//! goal only past it) name the impossible edges, and on a solved run say so.

mod common;

use common::{assert_contains, assert_report, code, leadplan, s, stdout, temp};
use std::path::{Path, PathBuf};

/// The impossible scene.
fn out_of_reach() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes/out-of-reach.toml")
}

/// A planner config that ends the search by iterations (deterministic), not by the clock.
fn budget(dir: &Path) -> PathBuf {
    let p = dir.join("planner.toml");
    std::fs::write(&p, "max_iterations = 300\n").unwrap();
    p
}

/// The diagnosis lines of `text`, from the `diagnosis` line on, up to `never tried`.
fn diagnosis(text: &str) -> String {
    let start = text.find("diagnosis").expect("a diagnosis");
    let end = text[start..]
        .find("never tried")
        .expect("a never-tried line")
        + start;
    let line_end = text[end..].find('\n').map_or(text.len(), |i| end + i + 1);
    text[start..line_end].to_string()
}

#[test]
fn the_failure_report_of_an_impossible_scene_names_the_impossible_edge() {
    let dir = temp("explain", "impossible");
    let report = dir.join("report.json");
    let out = leadplan(&[
        "solve",
        s(&out_of_reach()),
        "--seed",
        "1",
        "--config",
        s(&budget(&dir)),
        "--report",
        s(&report),
    ]);
    assert_eq!(code(&out), 1, "{}", stdout(&out));
    let text = stdout(&out);
    assert_contains(
        &text,
        &[
            "diagnosis    not solved: iteration budget of 300",
            "reached      Right_Bar1",
        ],
    );
    // The most-failed edge goes from bar 1 to bar 2, and never found a transition.
    let worst = text
        .lines()
        .find(|l| l.starts_with("most failed"))
        .expect("a most-failed line");
    assert!(
        worst.contains("_Bar1 -> ")
            && worst.contains("_Bar2: ")
            && worst.contains(" 0 transitions found"),
        "{text}"
    );
    assert!(
        text.contains("no transition configuration was ever found"),
        "{text}"
    );

    // explain reads the file back as the same diagnosis.
    let explained = leadplan(&["explain", s(&report)]);
    assert_eq!(code(&explained), 0);
    let again = stdout(&explained);
    assert_contains(
        &again,
        &[
            "scene        out-of-reach",
            "planner      augmented, seed 1",
        ],
    );
    assert_eq!(diagnosis(&again), diagnosis(&text));
}

#[test]
fn a_solved_run_reports_its_progress_too() {
    let dir = temp("explain", "solved");
    let report = dir.join("report.json");
    let out = leadplan(&[
        "solve",
        "simple-monkey",
        "--seed",
        "1",
        "--report",
        s(&report),
    ]);
    assert_eq!(code(&out), 0, "{}", stdout(&out));
    assert!(
        !stdout(&out).contains("diagnosis"),
        "a solved run prints no diagnosis"
    );
    let explained = stdout(&leadplan(&["explain", s(&report)]));
    assert_contains(
        &explained,
        &[
            "diagnosis    solved",
            "reached      Right_Bar1 -> ",
            "(the goal)",
        ],
    );
}

#[test]
fn explain_refuses_what_is_not_a_run_report() {
    let dir = temp("explain", "refuses");
    let missing = leadplan(&["explain", s(&dir.join("none.json"))]);
    assert_eq!(code(&missing), 2);
    let broken = dir.join("broken.json");
    std::fs::write(&broken, "{\"format_version\": 1, \"scene\": 3}").unwrap();
    let out = leadplan(&["explain", s(&broken)]);
    assert_eq!(code(&out), 2);
    assert_report(&out, "run report");
}
