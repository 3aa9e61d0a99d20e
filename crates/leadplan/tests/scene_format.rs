//! The scene format's features seen from the command and the plan files (issue 17,
//! problems 5 and 6): the shipped scenes keep their meaning digests now that the monkey is
//! a robot file they include, so plan files written before still validate; the digest
//! follows the meaning (a comment does not move it, a constant or the included robot
//! does); `leadplan info` lists the edges after `exclude`.

mod common;

use common::{assert_contains, code, leadplan, s, stderr, stdout, stdout_after, temp};
use leadplan::{PlanFile, Setup, ValidatorConfig};
use std::path::Path;

/// The meaning digest of every shipped scene, recorded before the monkey's bodies moved
/// into `domains/planar-robots/monkey.toml`.
const DIGESTS: &[(&str, &str)] = &[
    ("simple-monkey", "scene-fnv1a64:e10632628cb3891a"),
    ("long-monkey-6", "scene-fnv1a64:2358095059c0edcd"),
    ("long-monkey-9", "scene-fnv1a64:eda6dfec31cfb000"),
    ("long-monkey-12", "scene-fnv1a64:1fcff41f51db5326"),
    ("lateral-monkey-1", "scene-fnv1a64:0b5502d950496d10"),
    ("lateral-monkey-2", "scene-fnv1a64:bbfe2aa67b6ac6d0"),
    ("lateral-monkey-3", "scene-fnv1a64:ae0fc30534915ab0"),
    ("tall-handoff", "scene-fnv1a64:e0a6e33b6796d4d2"),
    ("monkey-3d", "scene-fnv1a64:1e3113db75a91dbd"),
    ("dual-arm-handoff", "scene-fnv1a64:02d34ab3591d9c96"),
    ("arm-regrasp", "scene-fnv1a64:499be0b76c084452"),
];

fn domains_dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../domains")
}

#[test]
fn shipped_scenes_keep_their_digests_by_name_and_by_path() {
    assert_eq!(DIGESTS.len(), leadplan::scene::shipped().len());
    for (name, digest) in DIGESTS {
        let shipped = Setup::new(name).expect("shipped");
        assert_eq!(shipped.digest(), *digest, "{name}");
        let path = domains_dir().join(format!("{name}.toml"));
        let on_disk = Setup::new(s(&path)).expect("on disk");
        assert_eq!(on_disk.digest(), *digest, "{name} from {}", path.display());
    }
}

#[test]
fn a_plan_written_before_the_monkey_was_included_still_validates() {
    // `leadplan solve simple-monkey --seed 1 --plan ...` of the release before.
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/plans/simple-monkey-seed1-before-include.json");
    let plan = PlanFile::read(&path).expect("plan file");
    let setup = Setup::new("simple-monkey").expect("shipped");
    let verdict = setup
        .validate(&plan, &ValidatorConfig::default())
        .expect("the same scene");
    assert!(verdict.is_ok(), "{verdict:?}");
    let o = leadplan(&["validate", "simple-monkey", s(&path)]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
}

/// A scene in its own folder: a one-armed slider robot file and a scene including it with
/// a constant; (folder, scene path).
fn slider_scene(test: &str) -> (std::path::PathBuf, std::path::PathBuf) {
    let dir = temp("format", test);
    let robots = Path::new(env!("CARGO_MANIFEST_DIR")).join("../domains/tests/robots");
    std::fs::create_dir_all(dir.join("robots")).expect("dir");
    std::fs::copy(robots.join("slider.toml"), dir.join("robots/slider.toml")).expect("copy");
    let valid = include_str!("../../domains/tests/valid-scene.toml");
    let (start, end) = (
        valid.find("[[robot.body]]").expect("bodies"),
        valid.find("[[obstacle]]").expect("obstacles"),
    );
    let text = format!(
        "{}[constants]\nrock = 0.2\n\n[robot]\ninclude = \"robots/slider.toml\"\n\n{}",
        &valid[..start],
        valid[end..].replace("radius = 0.2", "radius = \"rock\"")
    );
    let scene = dir.join("scene.toml");
    std::fs::write(&scene, text).expect("write");
    (dir, scene)
}

#[test]
fn the_digest_follows_constants_and_included_robots_not_comments() {
    let (dir, scene) = slider_scene("digest");
    let digest = |path: &Path| Setup::new(s(path)).expect("loads").digest().to_string();
    let before = digest(&scene);
    let text = std::fs::read_to_string(&scene).expect("read");
    let edit = |from: &str, to: &str| {
        assert!(text.contains(from), "{from}");
        let path = dir.join("edited.toml");
        std::fs::write(&path, text.replacen(from, to, 1)).expect("write");
        digest(&path)
    };
    // A comment and spacing: same meaning, same digest.
    assert_eq!(
        edit("rock = 0.2\n", "rock   =  0.2   # the rock's radius\n"),
        before
    );
    // The constant's value: another scene.
    assert_ne!(edit("rock = 0.2\n", "rock = 0.25\n"), before);
    // The included robot file is part of the meaning too.
    let robot = dir.join("robots/slider.toml");
    let slider = std::fs::read_to_string(&robot).expect("read");
    std::fs::write(&robot, slider.replace("radius = 0.03", "radius = 0.031")).expect("write");
    assert_ne!(digest(&scene), before);
    std::fs::write(&robot, format!("# a note\n{slider}")).expect("write");
    assert_eq!(digest(&scene), before);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn info_lists_the_edges_left_after_exclude() {
    let dir = temp("format", "exclude");
    let text = std::fs::read_to_string(domains_dir().join("simple-monkey.toml")).expect("read");
    let rules = "box_reach = 1.3\n";
    assert!(text.contains(rules));
    let scene = dir.join("cut.toml");
    std::fs::write(
        &scene,
        text.replacen(
            rules,
            "box_reach = 1.3\nexclude = [[\"Right_Bar1\", \"Left_Bar1\"]]\n",
            1,
        ),
    )
    .expect("write");
    let shipped = stdout(&leadplan(&["info", "simple-monkey"]));
    assert_contains(&shipped, &["edges: 10", "  Right_Bar1 -> Left_Bar1\n"]);
    let o = leadplan(&["info", s(&scene)]);
    let cut = stdout_after(&o, 0);
    assert_contains(&cut, &["edges: 9", "  Right_Bar1 -> Left_Bar2\n"]);
    assert!(!cut.contains("Right_Bar1 -> Left_Bar1"), "{cut}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The worked example of `crates/domains/README.md`.
fn climb() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../domains/tests/worked-example/climb.toml")
}

#[test]
fn the_worked_example_solves_and_its_broken_variant_explains_itself() {
    let dir = temp("format", "worked");
    let plan = dir.join("plan.json");
    let o = leadplan(&["solve", s(&climb()), "--seed", "1", "--plan", s(&plan)]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    assert_contains(
        &stdout(&o),
        &["mode changes 3 (the scene needs at least 3)"],
    );
    let o = leadplan(&["validate", s(&climb()), s(&plan)]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    let info = stdout(&leadplan(&["info", s(&climb())]));
    assert_contains(
        &info,
        &[
            "edges: 14",
            "graph distance 3; the scene states min_transitions = 3",
        ],
    );
    assert!(!info.contains("Right_Bar3 -> Left_Bar2"), "{info}");

    // Step 4 of the README: bars 2.8 apart, reach overestimated at 1.5.
    let text = std::fs::read_to_string(climb()).expect("read");
    let mut broken = text.clone();
    for (from, to) in [
        ("reach = 1.3 ", "reach = 1.5 "),
        ("rise = 1.5 ", "rise = 2.8 "),
        ("[-2.5, 5.0]", "[-2.5, 8.0]"),
    ] {
        assert!(broken.contains(from), "{from}");
        broken = broken.replacen(from, to, 1);
    }
    let scene = dir.join("too-far.toml");
    std::fs::write(&scene, broken).expect("write");
    let config = dir.join("planner.toml");
    std::fs::write(&config, "max_iterations = 300\n").expect("write");
    let report = dir.join("run.json");
    let o = leadplan(&[
        "solve",
        s(&scene),
        "--seed",
        "1",
        "--config",
        s(&config),
        "--report",
        s(&report),
    ]);
    assert_eq!(code(&o), 1, "{}", stdout(&o));
    // The preflight names the impossible climb before the search (printed on stdout or
    // stderr).
    let printed = format!("{}{}", stdout(&o), stderr(&o));
    assert!(
        printed.contains("warning: family edge Right_Bar1 -> Left_Bar2: no transition"),
        "{printed}"
    );
    let explained = stdout(&leadplan(&["explain", s(&report)]));
    assert_contains(
        &explained,
        &[
            "reached      Right_Bar1 (3 family edges short of Base_Goal)",
            "Right_Bar1 -> Left_Bar2: ",
            " attempts, 0 transitions found, 0 plans succeeded",
        ],
    );
    let _ = std::fs::remove_dir_all(&dir);
}
