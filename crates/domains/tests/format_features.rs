//! The scene format's reuse and authoring features (issue 17, problem 5): robot files
//! included by a scene, named constants and expressions with `pi`, `exclude` for edges a
//! rule made, and a reach per end-effector. Each is checked against the scene written
//! out without it: the same scene, or the one difference it should make.

use domains::{RobotFiles, Scene, SceneError, parse_scene, scene_table, shipped_scene_text};
use multimodal_planner::MultiModalProblem;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use transition_graph::FamilyId;

const VALID: &str = include_str!("valid-scene.toml");

fn tests_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests")
}

/// The valid scene with its robot replaced by `robot` (TOML for `[robot]` and after).
fn with_robot(robot: &str) -> String {
    let start = VALID.find("[[robot.body]]").expect("bodies");
    let end = VALID.find("[[obstacle]]").expect("obstacles");
    format!("{}{robot}\n{}", &VALID[..start], &VALID[end..])
}

/// Every directed edge of `s` by family names.
fn edges(s: &Scene) -> Vec<(String, String)> {
    let g = s.graph();
    let name = |id: FamilyId| g.family(id).expect("family").name().to_string();
    let mut out = Vec::new();
    for a in 0..g.family_count() {
        let a = FamilyId(a as u32);
        for b in g.out_neighbours(a).expect("family") {
            out.push((name(a), name(*b)));
        }
    }
    out
}

/// A fresh temporary folder for this test.
fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("domains-format-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

#[test]
fn an_included_robot_is_the_robot_written_out() {
    // tests/robots/slider.toml is valid-scene.toml's robot as a robot file.
    let file = tests_dir().join("included.toml");
    let file = file.to_str().expect("utf-8");
    let text = with_robot("[robot]\ninclude = \"robots/slider.toml\"\n");
    let included = parse_scene(&text, file).expect("loads");
    let written = parse_scene(VALID, "valid.toml").expect("loads");
    assert_eq!(included.dof(), written.dof());
    assert_eq!(included.bounds(), written.bounds());
    assert_eq!(edges(&included), edges(&written));
    assert_eq!(
        included.start_configuration(),
        written.start_configuration()
    );
    // The same meaning, as a table: what the digest of plan files is taken over.
    let table = scene_table(&text, file, RobotFiles::Disk).expect("resolves");
    let valid: toml::Table = VALID.parse().expect("TOML");
    assert_eq!(table, valid);
}

#[test]
fn limits_beside_an_include_replace_the_named_joint_s() {
    let file = tests_dir().join("included.toml");
    let text = with_robot(
        "[robot]\ninclude = \"robots/slider.toml\"\nlimits = { arm = [\"-pi/2\", \"pi/2\"] }\n",
    );
    let s = parse_scene(&text, file.to_str().expect("utf-8")).expect("loads");
    // The arm is coordinate 3 (after the base's x, y, angle), and pi/2 is exact.
    assert_eq!(s.bounds().lower()[3], -PI / 2.0);
    assert_eq!(s.bounds().upper()[3], PI / 2.0);
    // The base keeps the robot file's angle limit, written 3.14159: a hair short of pi.
    assert!((s.bounds().upper()[2] - PI).abs() > 1e-6);
}

#[test]
fn includes_nest_relative_to_the_including_file() {
    let dir = temp("nested");
    std::fs::create_dir_all(dir.join("parts")).expect("dir");
    let slider = std::fs::read_to_string(tests_dir().join("robots/slider.toml")).expect("slider");
    // parts/full.toml includes base.toml (in parts/) and adds the arm and its tip.
    let split = slider.find("[[body]]\nname = \"arm\"").expect("the arm");
    std::fs::write(dir.join("parts/base.toml"), &slider[..split]).expect("write");
    std::fs::write(
        dir.join("parts/full.toml"),
        format!("include = \"base.toml\"\n{}", &slider[split..]),
    )
    .expect("write");
    let scene = dir.join("scene.toml");
    std::fs::write(
        &scene,
        with_robot("[robot]\ninclude = \"parts/full.toml\"\n"),
    )
    .expect("write");
    let s = domains::load_scene_file(&scene).expect("loads");
    assert_eq!(s.dof(), 4);
    // A mistake in a robot file is located in that file.
    std::fs::write(
        dir.join("parts/base.toml"),
        slider[..split].replace("name = \"base\"", "name = \"base\"\ncolour = 1"),
    )
    .expect("write");
    match domains::load_scene_file(&scene) {
        Err(SceneError::Parse { file, line, .. }) => {
            assert!(file.ends_with("parts/base.toml"), "{file}");
            assert_eq!(line, 4);
        }
        other => panic!("expected an error in parts/base.toml, got {other:?}"),
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn include_chains_are_bounded_and_odd_files_refused() {
    let dir = temp("chain");
    let slider = std::fs::read_to_string(tests_dir().join("robots/slider.toml")).expect("slider");
    // r0 includes r1, ..., r9 is the slider: ten robot files deep.
    for i in 0..10 {
        let text = if i == 9 {
            slider.clone()
        } else {
            format!("include = \"r{}.toml\"\n", i + 1)
        };
        std::fs::write(dir.join(format!("r{i}.toml")), text).expect("write");
    }
    let deep = with_robot("[robot]\ninclude = \"r0.toml\"\n");
    let file = dir.join("scene.toml");
    let file = file.to_str().expect("utf-8");
    match parse_scene(&deep, file) {
        Err(SceneError::Include { message, .. }) => {
            assert!(message.contains("more than 8 deep"), "{message}")
        }
        other => panic!("expected a depth error, got {other:?}"),
    }
    // Eight deep loads: r2 -> ... -> r9.
    let eight = with_robot("[robot]\ninclude = \"r2.toml\"\n");
    assert_eq!(parse_scene(&eight, file).expect("loads").dof(), 4);
    // A folder is no robot file.
    std::fs::create_dir_all(dir.join("folder.toml")).expect("dir");
    let folder = with_robot("[robot]\ninclude = \"folder.toml\"\n");
    let e = parse_scene(&folder, file).expect_err("a folder");
    assert!(e.to_string().contains("no such file"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn shipped_scenes_include_shipped_robot_files_only() {
    // A shipped scene's include is never read from disk: an unknown one lists the shipped.
    let text = with_robot("[robot]\ninclude = \"robots/slider.toml\"\n");
    match domains::parse_scene_with(&text, "tiny.toml", RobotFiles::Shipped) {
        Err(SceneError::Include {
            path,
            message,
            line,
            ..
        }) => {
            assert_eq!(path, "robots/slider.toml");
            assert_eq!(line, 7);
            assert!(message.contains("planar-robots/monkey.toml"), "{message}");
        }
        other => panic!("expected an include error, got {other:?}"),
    }
    // A shipped scene copied out of domains/ still finds its shipped robot.
    let dir = temp("copied");
    let path = dir.join("simple-monkey.toml");
    std::fs::write(&path, shipped_scene_text("simple-monkey").expect("shipped")).expect("write");
    let copied = domains::load_scene_file(&path).expect("loads");
    let shipped = domains::load_scene("simple-monkey").expect("loads");
    assert_eq!(edges(&copied), edges(&shipped));
    assert_eq!(copied.bounds(), shipped.bounds());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_robot_file_may_use_pi_but_not_the_scene_s_constants() {
    let dir = temp("constants");
    let slider = std::fs::read_to_string(tests_dir().join("robots/slider.toml")).expect("slider");
    let write_robot = |text: &str| std::fs::write(dir.join("r.toml"), text).expect("write");
    let scene = dir.join("scene.toml");
    std::fs::write(
        &scene,
        with_robot("[robot]\ninclude = \"r.toml\"\n").replacen(
            "min_transitions = 1\n",
            "min_transitions = 1\n[constants]\nlength = 0.5\n",
            1,
        ),
    )
    .expect("write");
    write_robot(&slider.replace("limits = [-3.14159, 3.14159]", "limits = [\"-pi\", \"pi\"]"));
    let s = domains::load_scene_file(&scene).expect("loads");
    assert_eq!(s.bounds().upper()[3], PI);
    write_robot(&slider.replace("to = [0.5, 0.0]", "to = [\"length\", 0.0]"));
    let e = domains::load_scene_file(&scene).expect_err("a scene constant in a robot file");
    assert!(e.to_string().contains("unknown constant 'length'"), "{e}");
    assert!(e.to_string().contains("r.toml:"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn constants_and_expressions_stand_where_numbers_go() {
    let text = VALID
        .replacen(
            "min_transitions = 1\n",
            "min_transitions = 1\n\n[constants]\narm = 0.5\nhalf_turn = \"pi\"\nmargin = \"arm / 5\"\n",
            1,
        )
        .replace("limits = [-3.14159, 3.14159] }", "limits = [\"-half_turn\", \"half_turn\"] }")
        .replace("to = [0.5, 0.0]", "to = [\"arm\", 0]")
        .replace("point = [0.5, 0.0]", "point = [\"arm\", 0.0]")
        .replace("radius = 0.2", "radius = \"margin * 2\"")
        .replace("arm = 1.5707963", "arm = \"pi/2\"");
    let s = parse_scene(&text, "c.toml").expect("loads");
    let written = parse_scene(VALID, "v.toml").expect("loads");
    assert_eq!(s.bounds().lower()[3], -PI);
    assert_eq!(s.bounds().upper()[3], PI);
    assert_eq!(s.end_effectors()[0].point, [0.5, 0.0]);
    assert_eq!(s.static_geometry(), written.static_geometry());
    // pi/2 is a hair from 1.5707963: the start is the same up to that hair.
    let (a, b) = (s.start_configuration(), written.start_configuration());
    assert!(a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6));
}

/// simple-monkey's text with `[edges]` replaced by `edges`.
fn monkey_with_edges(edges: &str) -> String {
    let text = shipped_scene_text("simple-monkey").expect("shipped");
    let old = "[edges]\nrules = [\"bars_within_reach\"]\nbar_reach = 2.6\nbox_reach = 1.3\n";
    assert!(text.contains(old));
    text.replacen(old, edges, 1)
}

fn load_monkey(text: &str) -> Result<Scene, SceneError> {
    domains::parse_scene_with(text, "simple-monkey.toml", RobotFiles::Shipped)
}

#[test]
fn exclude_removes_an_edge_a_rule_made_and_only_such_an_edge() {
    let shipped = domains::load_scene("simple-monkey").expect("loads");
    let all = edges(&shipped);
    let cut = ("Right_Bar1".to_string(), "Left_Bar1".to_string());
    assert!(all.contains(&cut));
    let s = load_monkey(&monkey_with_edges(
        "[edges]\nrules = [\"bars_within_reach\"]\nbar_reach = 2.6\nbox_reach = 1.3\n\
         exclude = [[\"Right_Bar1\", \"Left_Bar1\"]]\n",
    ))
    .expect("loads");
    let left: Vec<_> = all.iter().filter(|e| **e != cut).cloned().collect();
    assert_eq!(edges(&s), left);
    // An edge no rule made, and an unknown family, are errors naming the edge.
    let e = load_monkey(&monkey_with_edges(
        "[edges]\nrules = [\"bars_within_reach\"]\nbar_reach = 2.6\nbox_reach = 1.3\n\
         exclude = [[\"Base_Goal\", \"Left_Bar1\"]]\n",
    ))
    .expect_err("no such edge");
    assert!(
        e.to_string()
            .contains("excluded edge Base_Goal -> Left_Bar1: no rule made this edge"),
        "{e}"
    );
    let e = load_monkey(&monkey_with_edges(
        "[edges]\nrules = [\"bars_within_reach\"]\nbar_reach = 2.6\nbox_reach = 1.3\n\
         exclude = [[\"Right_Bar1\", \"Nope\"]]\n",
    ))
    .expect_err("unknown family");
    assert!(e.to_string().contains("unknown family 'Nope'"), "{e}");
    let e = load_monkey(&monkey_with_edges(
        "[edges]\nrules = [\"bars_within_reach\"]\nbar_reach = 2.6\nbox_reach = 1.3\n\
         list = [[\"Right_Bar1\", \"Left_Bar1\"]]\nexclude = [[\"Right_Bar1\", \"Left_Bar1\"]]\n",
    ))
    .expect_err("listed and excluded");
    assert!(e.to_string().contains("also in [edges] list"), "{e}");
}

#[test]
fn a_reach_per_end_effector() {
    let shipped = domains::load_scene("simple-monkey").expect("loads");
    let rule = "[edges]\nrules = [\"bars_within_reach\"]\n";
    // Two reaches of 1.3 are the shared 2.6 between bars and 1.3 to the goal box.
    let same = load_monkey(&monkey_with_edges(&format!(
        "{rule}reach = {{ left_hand = 1.3, right_hand = 1.3 }}\n"
    )))
    .expect("loads");
    assert_eq!(edges(&same), edges(&shipped));
    // A left hand reaching 0.5 misses the goal box (0.6 above bar 2): no Left_Bar2 ->
    // Base_Goal edge; with the right's 2.1 the bars are still within 2.6 of two hands.
    let short = load_monkey(&monkey_with_edges(&format!(
        "{rule}reach = {{ left_hand = \"1.3 - 0.8\", right_hand = 2.1 }}\n"
    )))
    .expect("loads");
    let e = edges(&short);
    assert!(!e.contains(&("Left_Bar2".into(), "Base_Goal".into())));
    assert!(e.contains(&("Right_Bar2".into(), "Base_Goal".into())));
    assert!(e.contains(&("Right_Bar1".into(), "Left_Bar2".into())));
    // Either the shared reach or one per end-effector; every grasping hand has one.
    let both = load_monkey(&monkey_with_edges(&format!(
        "{rule}bar_reach = 2.6\nreach = {{ left_hand = 1.3, right_hand = 1.3 }}\n"
    )))
    .expect_err("both");
    assert!(both.to_string().contains("not both"), "{both}");
    let missing = load_monkey(&monkey_with_edges(&format!(
        "{rule}reach = {{ left_hand = 1.3 }}\n"
    )))
    .expect_err("right hand has none");
    assert!(
        missing
            .to_string()
            .contains("end-effector 'right_hand' grasps bars but has no reach"),
        "{missing}"
    );
    let unknown = load_monkey(&monkey_with_edges(&format!(
        "{rule}reach = {{ left_hand = 1.3, right_hand = 1.3, tail = 1.0 }}\n"
    )))
    .expect_err("no tail");
    assert!(
        unknown.to_string().contains("unknown end-effector 'tail'"),
        "{unknown}"
    );
}

#[test]
fn the_shipped_monkey_scenes_share_one_robot_file() {
    let monkey = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/planar-robots/monkey.toml");
    let on_disk = std::fs::read_to_string(monkey).expect("robot file");
    assert_eq!(
        domains::shipped_robot_text("planar-robots/monkey.toml"),
        Some(on_disk.as_str())
    );
    for (name, _) in domains::shipped_scenes() {
        let text = shipped_scene_text(name).expect("shipped");
        if name.contains("monkey") {
            assert!(
                text.contains("include = \"planar-robots/monkey.toml\"")
                    && !text.contains("[[robot.body]]"),
                "{name} includes the monkey"
            );
        }
    }
}

#[test]
fn a_continuous_joint_is_an_angle_on_the_circle() {
    use constraint_manifold::CoordinateKind;
    let robot = |arm_joint: &str| {
        with_robot(&format!(
            "[[robot.body]]\nname = \"base\"\njoint = {{ type = \"planar\", limits = \
             [[-3.0, 3.0], [-3.0, 3.0], [-3.14159, 3.14159]] }}\nshapes = [{{ type = \
             \"cuboid\", center = [0.0, 0.0], half_extents = [0.1, 0.1] }}]\n\n\
             [[robot.body]]\nname = \"arm\"\nparent = \"base\"\njoint = {arm_joint}\n\
             shapes = [{{ type = \"capsule\", from = [0.0, 0.0], to = [0.5, 0.0], radius = \
             0.03 }}]\n\n[[robot.end_effector]]\nname = \"tip\"\nbody = \"arm\"\npoint = \
             [0.5, 0.0]\n"
        ))
    };
    // Without limits: one turn [-pi, pi]; the arm's angle (coordinate 3) is continuous.
    let s = parse_scene(
        &robot("{ type = \"revolute\", continuous = true }"),
        "c.toml",
    )
    .expect("loads");
    assert_eq!(s.bounds().kind(3), CoordinateKind::Continuous);
    assert_eq!((s.bounds().lower()[3], s.bounds().upper()[3]), (-PI, PI));
    assert!((0..3).all(|i| s.bounds().kind(i) == CoordinateKind::Linear));
    // Another turn is allowed; a part of one is not.
    let shifted = parse_scene(
        &robot("{ type = \"revolute\", continuous = true, limits = [0, \"2 * pi\"] }"),
        "c.toml",
    )
    .expect("loads");
    assert_eq!(shifted.bounds().upper()[3], 2.0 * PI);
    let short = parse_scene(
        &robot("{ type = \"revolute\", continuous = true, limits = [-1.0, 1.0] }"),
        "c.toml",
    )
    .unwrap_err();
    assert!(short.to_string().contains("must span one turn"), "{short}");
    // A revolute joint that is not continuous still needs its limits, and stays linear
    // (planar scenes keep their results).
    let bare = parse_scene(&robot("{ type = \"revolute\" }"), "c.toml").unwrap_err();
    assert!(bare.to_string().contains("needs `limits"), "{bare}");
    let plain = parse_scene(VALID, "valid.toml").expect("loads");
    assert!(plain.bounds().kinds().is_empty());
}
