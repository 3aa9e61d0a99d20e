//! End-to-end tests of the `leadplan` binary: every subcommand, every documented exit code,
//! bad input of each kind, XML-valid pictures, plan round trips and byte-identical replays.

mod common;

use common::{assert_contains, assert_report, code, leadplan, s, stderr, stdout, stdout_after};
use std::path::{Path, PathBuf};
use std::process::Output;

/// A shipped scene that solves in a fraction of a second.
const QUICK: &str = "simple-monkey";

/// A fresh folder for one test.
fn temp(name: &str) -> PathBuf {
    common::temp("cli", name)
}

/// Solves QUICK with seed 1 into `dir`, writing every output.
fn solve_all(dir: &Path) -> Output {
    leadplan(&[
        "solve",
        QUICK,
        "--seed",
        "1",
        "--plan",
        s(&dir.join("plan.json")),
        "--svg",
        s(&dir.join("plan.svg")),
        "--html",
        s(&dir.join("plan.html")),
        "--weights",
        s(&dir.join("weights.json")),
    ])
}

fn parse_svg(path: &Path) -> String {
    let text = std::fs::read_to_string(path).expect("svg written");
    roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{} is not XML: {e}", path.display()));
    text
}

fn has_element_with_id(text: &str, id: &str) -> bool {
    let doc = roxmltree::Document::parse(text).expect("xml");
    doc.descendants().any(|n| n.attribute("id") == Some(id))
}

#[test]
fn scenes_lists_every_shipped_scene() {
    let o = leadplan(&["scenes"]);
    let out = stdout_after(&o, 0);
    let shipped = leadplan::scene::shipped();
    assert!(shipped.iter().any(|(name, _)| *name == "long-monkey-6"));
    for &(name, _) in &shipped {
        assert!(
            out.lines().any(|l| l.starts_with(name)),
            "{name} missing:\n{out}"
        );
    }
    assert_eq!(out.lines().count(), shipped.len());
}

#[test]
fn help_documents_exit_codes_and_usage_errors_exit_2() {
    let o = leadplan(&["--help"]);
    let out = stdout_after(&o, 0);
    assert!(
        out.contains("Exit codes:") && out.contains("3  internal error"),
        "{out}"
    );
    assert_eq!(code(&leadplan(&["solve"])), 2);
    assert_eq!(code(&leadplan(&["frobnicate"])), 2);
    assert_eq!(code(&leadplan(&["solve", QUICK, "--planner", "best"])), 2);
}

#[test]
fn solve_writes_everything_and_the_plan_validates() {
    let dir = temp("solve");
    let o = solve_all(&dir);
    let out = stdout_after(&o, 0);
    assert_contains(
        &out,
        &[
            "scene        simple-monkey",
            "planner      augmented, seed 1",
            "solved       yes",
            "iterations",
            "tree nodes",
            "transitions",
            "mode changes",
            "mode sequence",
            "Right_Bar1",
            "wrote",
        ],
    );

    // The plan file: named scene, digest, a path; it validates.
    let plan: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("plan.json")).expect("plan"))
            .expect("plan is JSON");
    assert_eq!(plan["scene"], "simple-monkey");
    assert!(
        plan["scene_digest"]
            .as_str()
            .is_some_and(|d| d.starts_with(leadplan::scene_digest::PREFIX))
    );
    assert_eq!(plan["solved"], true);
    assert!(plan["path"].as_array().is_some_and(|p| p.len() >= 2));
    let v = leadplan(&["validate", QUICK, s(&dir.join("plan.json"))]);
    assert_eq!(code(&v), 0, "{}{}", stdout(&v), stderr(&v));
    assert!(stdout(&v).starts_with("valid:"));
    // The scene file by path is the same scene (same meaning, same digest).
    let by_path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../domains/simple-monkey.toml"
    );
    assert_eq!(
        code(&leadplan(&["validate", by_path, s(&dir.join("plan.json"))])),
        0
    );

    // The SVG parses and holds the layers of the picture.
    let svg = parse_svg(&dir.join("plan.svg"));
    for id in ["scene", "swept", "transitions", "legend"] {
        assert!(has_element_with_id(&svg, id), "no #{id}");
    }
    let segments = plan["path"].as_array().map_or(0, Vec::len);
    assert_eq!(svg.matches("class=\"segment\"").count(), segments);
    for seg in plan["path"].as_array().into_iter().flatten() {
        let family = seg["family"].as_str().expect("family name");
        assert!(svg.contains(family), "legend lacks {family}");
    }

    // The HTML page: self-contained, one SVG with the robot group, controls, frames.
    let html = std::fs::read_to_string(dir.join("plan.html")).expect("html");
    for needle in [
        "<svg",
        "id=\"robot\"",
        "type=\"range\"",
        "id=\"play\"",
        "const FRAMES = [[",
    ] {
        assert!(html.contains(needle), "{needle:?} missing from the page");
    }
    let without_ns = html.replace("http://www.w3.org/2000/svg", "");
    assert!(!without_ns.contains("http://") && !without_ns.contains("https://"));
    let start = html.find("<svg").expect("svg");
    let end = html.find("</svg>").expect("svg end") + "</svg>".len();
    roxmltree::Document::parse(&html[start..end]).expect("the page's SVG is XML");

    // Weights: JSON; listed; one edge drawn as a parseable heat map.
    let w = std::fs::read_to_string(dir.join("weights.json")).expect("weights");
    let _: serde_json::Value = serde_json::from_str(&w).expect("weights are JSON");
    let list = leadplan(&["weights", s(&dir.join("weights.json"))]);
    assert_eq!(code(&list), 0);
    assert!(
        stdout(&list).contains("Right_Bar1->Left_Bar2"),
        "{}",
        stdout(&list)
    );
    let heat = dir.join("w.svg");
    let weights = dir.join("weights.json");
    let heat_map = |edge: &str| leadplan(&["weights", s(&weights), "--edge", edge, "-o", s(&heat)]);
    let h = heat_map("Right_Bar1->Left_Bar2");
    assert_eq!(code(&h), 0, "{}", stderr(&h));
    let heat_svg = parse_svg(&heat);
    assert!(has_element_with_id(&heat_svg, "cells"));
    assert!(
        heat_svg.contains("Right_Bar1: source cell")
            && heat_svg.contains("Left_Bar2: destination cell")
    );
    let doc = roxmltree::Document::parse(&heat_svg).expect("xml");
    let cells = doc
        .descendants()
        .filter(|n| n.attribute("data-weight").is_some())
        .count();
    assert_eq!(cells, 100, "a 10 x 10 table");
    let bad_edge = heat_map("Right_Bar1->Nowhere");
    assert_eq!(code(&bad_edge), 2);
    assert_report(&bad_edge, "has no edge");
}

#[test]
fn same_seed_writes_byte_identical_plans_and_pictures() {
    let (a, b) = (temp("same-a"), temp("same-b"));
    assert_eq!(code(&solve_all(&a)), 0);
    assert_eq!(code(&solve_all(&b)), 0);
    for f in ["plan.json", "plan.svg", "plan.html"] {
        let x = std::fs::read(a.join(f)).expect("a");
        let y = std::fs::read(b.join(f)).expect("b");
        assert!(x == y, "{f} differs between two runs with the same seed");
    }
    // Rendering the plan file again gives the SVG that solve wrote.
    let again = a.join("again.svg");
    let r = leadplan(&[
        "render",
        QUICK,
        "--plan",
        s(&a.join("plan.json")),
        "-o",
        s(&again),
    ]);
    assert_eq!(code(&r), 0, "{}", stderr(&r));
    assert_eq!(
        std::fs::read(&again).expect("again"),
        std::fs::read(a.join("plan.svg")).expect("svg")
    );
}

#[test]
fn render_scene_alone_and_html_needs_a_plan() {
    let dir = temp("render");
    let out = dir.join("scene.svg");
    let o = leadplan(&["render", "tall-handoff", "-o", s(&out)]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let svg = parse_svg(&out);
    assert!(has_element_with_id(&svg, "scene") && has_element_with_id(&svg, "start"));
    assert!(svg.contains("robot at the start"));
    let h = leadplan(&["render", QUICK, "-o", s(&dir.join("x.html"))]);
    assert_eq!(code(&h), 2);
    assert_report(&h, "--plan is missing");
}

#[test]
fn manipulation_plans_get_a_storyboard() {
    let dir = temp("storyboard");
    let svg = dir.join("th.svg");
    let o = leadplan(&["solve", "tall-handoff", "--seed", "1", "--svg", s(&svg)]);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    let text = parse_svg(&svg);
    assert!(has_element_with_id(&text, "storyboard"));
    assert!(text.contains("class=\"still\""));
}

#[test]
fn unsolved_exits_1_and_its_plan_holds_no_path() {
    let dir = temp("unsolved");
    let config = dir.join("planner.toml");
    std::fs::write(&config, "max_iterations = 1\n").expect("config");
    let plan = dir.join("plan.json");
    let svg = dir.join("plan.svg");
    let o = leadplan(&[
        "solve",
        QUICK,
        "--config",
        s(&config),
        "--plan",
        s(&plan),
        "--svg",
        s(&svg),
    ]);
    let out = stdout_after(&o, 1);
    assert!(
        out.contains("solved       NO") && out.contains("iteration budget"),
        "{out}"
    );
    assert!(parse_svg(&svg).contains("not solved"));
    let v = leadplan(&["validate", QUICK, s(&plan)]);
    assert_eq!(code(&v), 1);
    assert!(stdout(&v).contains("holds no path"), "{}", stdout(&v));
}

#[test]
fn a_broken_plan_is_invalid_with_the_first_violation() {
    let dir = temp("invalid");
    assert_eq!(code(&solve_all(&dir)), 0);
    let text = std::fs::read_to_string(dir.join("plan.json")).expect("plan");
    let mut plan: serde_json::Value = serde_json::from_str(&text).expect("json");
    // Move one configuration in the middle of the first segment far away.
    let n = plan["path"][0]["configurations"]
        .as_array()
        .map_or(0, Vec::len);
    assert!(
        n >= 3,
        "the first segment is too short to break in the middle"
    );
    let q = &mut plan["path"][0]["configurations"][n / 2][0];
    *q = serde_json::json!(q.as_f64().expect("number") + 0.7);
    let broken = dir.join("broken.json");
    std::fs::write(&broken, serde_json::to_string(&plan).expect("json")).expect("write");
    let v = leadplan(&["validate", QUICK, s(&broken)]);
    let out = stdout_after(&v, 1);
    assert!(
        out.starts_with("invalid: ") && out.contains("segment 0"),
        "{out}"
    );
}

#[test]
fn a_plan_of_another_scene_is_bad_input() {
    let dir = temp("other-scene");
    assert_eq!(code(&solve_all(&dir)), 0);
    let plan = dir.join("plan.json");
    let v = leadplan(&["validate", "long-monkey-6", s(&plan)]);
    assert_eq!(code(&v), 2);
    assert_report(
        &v,
        "made for scene 'simple-monkey', not for 'long-monkey-6'",
    );
    let r = leadplan(&[
        "render",
        "long-monkey-6",
        "--plan",
        s(&plan),
        "-o",
        s(&dir.join("x.svg")),
    ]);
    assert_eq!(code(&r), 2);
    // Same name, other content (an edited copy of the scene file): a comment is not
    // content, a number is.
    let scene = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../domains/simple-monkey.toml"
    );
    let copy = dir.join("edited.toml");
    let text = std::fs::read_to_string(scene).expect("scene");
    std::fs::write(&copy, format!("{text}\n# edited\n")).expect("copy");
    let v = leadplan(&["validate", s(&copy), s(&plan)]);
    assert_eq!(code(&v), 0, "{}", stderr(&v));
    // (The ledge's centre: the monkey's own numbers live in its robot file.)
    let ledge = "center = [-0.75, 2.15]";
    assert!(text.contains(ledge));
    std::fs::write(&copy, text.replacen(ledge, "center = [-0.75, 2.151]", 1)).expect("copy");
    let v = leadplan(&["validate", s(&copy), s(&plan)]);
    assert_eq!(code(&v), 2);
    assert_report(&v, "another version of scene 'simple-monkey'");
}

#[test]
fn bad_input_is_exit_2_with_a_readable_report() {
    let dir = temp("bad-input");
    // Unknown scene name, missing scene file.
    let o = leadplan(&["solve", "no-such-scene"]);
    assert_eq!(code(&o), 2);
    assert_report(&o, "unknown scene 'no-such-scene'");
    let o = leadplan(&[
        "render",
        s(&dir.join("missing.toml")),
        "-o",
        s(&dir.join("x.svg")),
    ]);
    assert_eq!(code(&o), 2);
    assert_report(&o, "cannot load scene");
    // A broken scene file: the report names the file, line and column.
    let broken = dir.join("broken.toml");
    std::fs::write(&broken, "name = \"x\"\ndescription = 3\n").expect("write");
    let o = leadplan(&["solve", s(&broken)]);
    assert_eq!(code(&o), 2);
    assert_report(&o, "broken.toml:2:");
    // Missing and malformed plan files.
    let o = leadplan(&["validate", QUICK, s(&dir.join("missing.json"))]);
    assert_eq!(code(&o), 2);
    assert_report(&o, "cannot read the plan file");
    let junk = dir.join("junk.json");
    std::fs::write(&junk, "{\"format_version\": 1,\n \"scene\": 7}").expect("write");
    let o = leadplan(&["validate", QUICK, s(&junk)]);
    assert_eq!(code(&o), 2);
    assert_report(&o, "the plan file is malformed");
    // A broken planner config: named key and place.
    let cfg = dir.join("planner.toml");
    std::fs::write(&cfg, "goal_bais = 0.2\n").expect("write");
    let o = leadplan(&["solve", QUICK, "--config", s(&cfg)]);
    assert_eq!(code(&o), 2);
    assert_report(&o, "planner.toml:1:");
    std::fs::write(&cfg, "goal_bias = 2.0\n").expect("write");
    let o = leadplan(&["solve", QUICK, "--config", s(&cfg)]);
    assert_eq!(code(&o), 2);
    assert_report(&o, "goal_bias");
    // Options that do not fit together.
    let o = leadplan(&[
        "solve",
        QUICK,
        "--planner",
        "uniform",
        "--weights",
        s(&dir.join("w.json")),
    ]);
    assert_eq!(code(&o), 2);
    assert_report(&o, "--weights needs a planner that learns weights");
    let o = leadplan(&["solve", QUICK, "--time-limit", "-1"]);
    assert_eq!(code(&o), 2);
}

#[test]
fn unwritable_output_fails_before_solving() {
    let dir = temp("unwritable");
    let nowhere = dir.join("no-such-folder").join("plan.svg");
    let o = leadplan(&["solve", QUICK, "--svg", s(&nowhere)]);
    assert_eq!(code(&o), 2);
    assert_report(&o, "cannot write the SVG picture");
    assert!(stdout(&o).is_empty(), "it solved first:\n{}", stdout(&o));
    // A folder is not a file.
    let o = leadplan(&["render", QUICK, "-o", s(&dir)]);
    assert_eq!(code(&o), 2);
    assert_report(&o, "it is a folder");
}

/// Issue 17, problem 3: `leadplan info` shows a scene's families, its expanded edges and
/// the graph distance from start to goal; a scene whose stated bound is below the graph's
/// gets a warning naming the fix.
#[test]
fn info_describes_the_graph_and_warns_about_a_low_bound() {
    let o = leadplan(&["info", "simple-monkey"]);
    let out = stdout_after(&o, 0);
    assert_contains(
        &out,
        &[
            "scene simple-monkey",
            "robot: ",
            "9 coordinates",
            "Right_Bar1 (grasp_bar): co-parameter dimension 1",
            "Right_Bar1 -> Left_Bar2",
            "start Right_Bar1 -> goal Base_Goal: graph distance 2",
            "min_transitions = 2",
        ],
    );
    assert!(!out.contains("warning:"), "{out}");

    let dir = temp("info");
    let scene = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../domains/simple-monkey.toml"
    );
    let text = std::fs::read_to_string(scene).expect("scene");
    let low = dir.join("low.toml");
    std::fs::write(
        &low,
        text.replacen("min_transitions = 2", "min_transitions = 1", 1),
    )
    .expect("scene written");
    let o = leadplan(&["info", s(&low)]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stdout(&o).contains("warning: min_transitions = 1 but the family graph alone needs 2"),
        "{}",
        stdout(&o)
    );
    let o = leadplan(&["info", "no-such-scene"]);
    assert_eq!(code(&o), 2);
}

#[test]
fn solve_simplifies_by_default_and_no_simplify_keeps_the_first_solution() {
    let dir = temp("simplify");
    let plan = |name: &str| s(&dir.join(name)).to_string();
    let (on, off) = (plan("on.json"), plan("off.json"));
    let o = leadplan(&["solve", QUICK, "--seed", "1", "--plan", &on]);
    let out = stdout_after(&o, 0);
    assert_contains(
        &out,
        &[
            "mode changes ",
            "unsimplified ",
            "path length  ",
            "simplified in",
        ],
    );
    let read = |p: &str| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(p).expect("plan")).expect("JSON")
    };
    let simplified = read(&on);
    let record = &simplified["simplification"];
    let (before, after) = (
        record["mode_changes_before"].as_u64().expect("before"),
        record["mode_changes_after"].as_u64().expect("after"),
    );
    assert!(after <= before, "{record}");
    assert_eq!(simplified["stats"]["mode_changes"].as_u64(), Some(after));
    let segments = simplified["path"].as_array().expect("path").len() as u64;
    assert_eq!(segments, after + 1);
    let v = leadplan(&["validate", QUICK, &on]);
    assert_eq!(code(&v), 0, "{}{}", stdout(&v), stderr(&v));

    let o = leadplan(&[
        "solve",
        QUICK,
        "--seed",
        "1",
        "--no-simplify",
        "--plan",
        &off,
    ]);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    assert!(stdout(&o).contains("simplified   no (--no-simplify)"));
    let first = read(&off);
    assert!(first.get("simplification").is_none(), "{first}");
    assert_eq!(first["stats"]["mode_changes"].as_u64(), Some(before));
    let _ = std::fs::remove_dir_all(&dir);
}
