//! Failure reports (issue 17): `solve --report` and `leadplan explain` on a deliberately
//! impossible scene (`tests/scenes/out-of-reach.toml`: bar 2 beyond the monkey's span, the
//! goal only past it) name the impossible edges, and on a solved run say so.

mod common;

use common::{assert_contains, assert_report, code, leadplan, s, stdout, stdout_after, temp};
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

/// `leadplan solve SCENE --seed 1 --report DIR/report.json`, with the iteration budget of
/// [`budget`] when `budgeted`, in a fresh folder for test `name`; the output and the
/// report's path.
fn solve_with_report(name: &str, scene: &str, budgeted: bool) -> (std::process::Output, PathBuf) {
    let dir = temp("explain", name);
    let report = dir.join("report.json");
    let config = budget(&dir);
    let mut args = vec!["solve", scene, "--seed", "1", "--report", s(&report)];
    if budgeted {
        args.extend(["--config", s(&config)]);
    }
    (leadplan(&args), report)
}

#[test]
fn the_failure_report_of_an_impossible_scene_names_the_impossible_edge() {
    let scene = out_of_reach();
    let (out, report) = solve_with_report("impossible", s(&scene), true);
    let text = stdout_after(&out, 1);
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
    let again = stdout_after(&explained, 0);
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
    let (out, report) = solve_with_report("solved", "simple-monkey", false);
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
