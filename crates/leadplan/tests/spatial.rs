//! 3-D scenes end to end: the shipped `monkey-3d` solved with a fixed seed through the
//! front door and through the command, its plan validated (and tampered plans refused for
//! 3-D collisions and off-leaf configurations), the file on disk equal to the shipped
//! scene, its pictures drawn (three views, the 3-D page), and a scene with a missing URDF reported.

mod common;

use common::{assert_report, code, leadplan, s, stdout};
use leadplan::{Invalid, Setup, ValidatorConfig};
use multimodal_planner::{MultiModalProblem, Violation};

const SCENE: &str = "monkey-3d";

/// The path of the workspace's `domains/` folder.
fn domains_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../domains")
}

#[test]
fn monkey_3d_solves_with_a_fixed_seed_and_its_plan_validates() {
    let mut setup = Setup::new(SCENE).expect("shipped");
    assert!(setup.scene().is_spatial());
    assert_eq!(setup.dof(), 15);
    let solution = setup.solve(1).expect("plannable");
    assert!(solution.solved(), "{:?}", solution.report.outcome);
    let path = solution.path().expect("solved");
    assert!(path.mode_changes() >= setup.scene().min_transitions());
    let last = path.segments.last().map(|s| s.mode.family);
    assert_eq!(last, Some(setup.scene().scene.goal().family));
    let validator = ValidatorConfig::for_planner(setup.config());
    match setup.validate(&solution.plan, &validator) {
        Ok(Ok(valid)) => assert_eq!(Some(&valid.path), solution.path()),
        other => panic!("invalid plan: {other:?}"),
    }
    // The same seed replays the same plan.
    let again = setup.solve(1).expect("plannable");
    assert_eq!(again.path(), solution.path());
    assert_eq!(again.plan.to_json(), solution.plan.to_json());
}

#[test]
fn the_validator_checks_3d_collisions_and_leaves() {
    let mut setup = Setup::new(SCENE).expect("shipped");
    let solution = setup.solve(1).expect("plannable");
    let validator = ValidatorConfig::for_planner(setup.config());
    let path = solution.path().expect("solved").clone();
    // The same scene with a ball around the body's last position: the plan now collides,
    // and the independent validator says where.
    let last = path
        .segments
        .last()
        .and_then(|s| s.configurations.last())
        .expect("path");
    let text = domains::shipped_scene_text(SCENE).expect("shipped");
    let ball = format!(
        "{text}\n[[obstacle]]\ntype = \"sphere\"\nname = \"ball\"\nradius = 0.2\nxyz = [{}, {}, {}]\n",
        last[0], last[1], last[2]
    );
    let blocked = domains::parse_any_scene_with(&ball, "ball.toml", domains::RobotFiles::Shipped)
        .expect("the start is far from the ball");
    match multimodal_planner::validate(&blocked, &path, &validator) {
        Err(Violation::Invalid { .. }) => {}
        other => panic!("expected a collision, got {other:?}"),
    }
    assert!(multimodal_planner::validate(&setup.scene().scene, &path, &validator).is_ok());
    // A configuration off its leaf (the left elbow bent 0.05 more while the hand holds
    // B0) is refused as off the leaf.
    let mut bent = solution.plan.clone();
    let first = &mut bent.path.as_mut().expect("solved")[0];
    let k = first.configurations.len() / 2;
    let elbow = 7 + 2; // the base (7 coordinates), left yaw, left pitch, then the left elbow
    first.configurations[k][elbow] += 0.05;
    match setup.validate(&bent, &validator) {
        Ok(Err(Invalid::Violation(Violation::OffLeaf { .. }))) => {}
        other => panic!("expected an off-leaf violation, got {other:?}"),
    }
}

#[test]
fn the_command_solves_validates_and_refuses_pictures() {
    let dir = common::temp("spatial", "command");
    let plan = dir.join("plan.json");
    let o = leadplan(&["scenes"]);
    assert!(
        stdout(&o).lines().any(|l| l.starts_with(SCENE)),
        "{}",
        stdout(&o)
    );
    let o = leadplan(&["solve", SCENE, "--seed", "1", "--plan", s(&plan)]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    let o = leadplan(&["validate", SCENE, s(&plan)]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    assert!(stdout(&o).starts_with("valid:"), "{}", stdout(&o));
    // The file on disk is the shipped scene: its URDF resolves through domains/robots.
    let file = domains_dir().join("monkey-3d.toml");
    let o = leadplan(&["validate", s(&file), s(&plan)]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    // The pictures of a 3-D plan: the three-view SVG (well-formed, three panels, the bars
    // and the goal box) and the three.js page; `render` draws the scene alone.
    let (svg, html) = (dir.join("plan.svg"), dir.join("plan.html"));
    let o = leadplan(&[
        "solve",
        SCENE,
        "--seed",
        "1",
        "--svg",
        s(&svg),
        "--html",
        s(&html),
    ]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    let picture = std::fs::read_to_string(&svg).expect("SVG written");
    roxmltree::Document::parse(&picture).expect("well-formed SVG");
    for panel in ["top (x, y)", "front (x, z)", "side (y, z)"] {
        assert!(picture.contains(&format!(">{panel}</text>")), "{panel}");
    }
    assert!(
        picture.contains(leadplan::view3d::BAR_COLOUR)
            && picture.contains(leadplan::view3d::REGION_COLOUR)
    );
    let page = std::fs::read_to_string(&html).expect("page written");
    assert!(page.contains("Three.js Authors") && page.contains("\"markers\""));
    let scene_svg = dir.join("scene.svg");
    let o = leadplan(&["render", SCENE, "--output", s(&scene_svg)]);
    assert_eq!(code(&o), 0);
    assert!(
        std::fs::read_to_string(&scene_svg)
            .expect("written")
            .contains("side (y, z)")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_3d_scene_with_a_missing_urdf_is_bad_input_naming_the_file() {
    let dir = common::temp("spatial", "missing-urdf");
    let text = std::fs::read_to_string(domains_dir().join("monkey-3d.toml")).expect("read");
    let file = dir.join("moved.toml");
    std::fs::write(&file, text).expect("write");
    let o = leadplan(&["info", s(&file)]);
    assert_eq!(code(&o), 2);
    assert_report(&o, "robot.urdf");
    assert_report(&o, "robots/monkey3d.urdf");
    let _ = std::fs::remove_dir_all(&dir);
}
