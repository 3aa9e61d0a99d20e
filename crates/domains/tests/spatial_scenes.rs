//! 3-D scenes: the shipped `monkey-3d` loads (shipped and from disk, the same scene), its
//! start is valid and on its leaf, every family's rows and co-parameter map have correct
//! analytic Jacobians; and broken 3-D files are located errors naming the item.

use constraint_manifold::check_jacobian;
use domains::{
    AnyScene, RobotFiles, SceneError, SpatialScene, load_any_scene, parse_any_scene,
    parse_any_scene_with, parse_scene, shipped_scene_text, shipped_spatial_scenes,
};
use multimodal_planner::MultiModalProblem;
use rand::{Rng, SeedableRng};
use transition_graph::FamilyId;

const NAME: &str = "monkey-3d";

fn text() -> &'static str {
    shipped_scene_text(NAME).expect("shipped")
}

fn spatial(scene: AnyScene) -> SpatialScene {
    match scene {
        AnyScene::Spatial(s) => s,
        AnyScene::Planar(_) => panic!("not a 3-D scene"),
    }
}

#[test]
fn every_shipped_3d_scene_loads_with_a_valid_start_on_its_leaf() {
    for (name, _) in shipped_spatial_scenes() {
        let scene = spatial(load_any_scene(name).unwrap_or_else(|e| panic!("{name}: {e}")));
        let mode = scene.start_mode().clone();
        let q = scene.start_configuration();
        assert!(scene.bounds().contains(q), "{name}");
        assert!(scene.is_valid(q, &mode), "{name}");
        let rows = scene.family_constraint(mode.family);
        let mut f = vec![0.0; rows.codim()];
        rows.function(q, &mut f);
        // Within the projection's tolerance (1e-4, as the planner's leaves).
        assert!(constraint_manifold::norm(&f) <= 1e-4, "{name}: {f:?}");
        let graph = scene.graph();
        assert!(
            graph
                .is_reachable(mode.family, scene.goal().family)
                .unwrap()
        );
    }
}

#[test]
fn the_file_on_disk_is_the_shipped_scene() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../domains");
    let disk = spatial(load_any_scene(dir.join("monkey-3d.toml").to_str().unwrap()).unwrap());
    let shipped = spatial(load_any_scene(NAME).unwrap());
    assert_eq!(disk.start_configuration(), shipped.start_configuration());
    assert_eq!(disk.graph().edge_count(), shipped.graph().edge_count());
    assert_eq!(disk.robot(), shipped.robot());
    assert_eq!(shipped.dof(), 15);
    assert_eq!(shipped.urdf(), "robots/monkey3d.urdf");
}

#[test]
fn family_jacobians_are_analytic_and_correct() {
    let scene = spatial(load_any_scene(NAME).unwrap());
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let start = scene.start_configuration().to_vec();
    for id in 0..scene.graph().family_count() {
        let id = FamilyId(id as u32);
        for _ in 0..4 {
            let q: Vec<f64> = start
                .iter()
                .map(|v| v + rng.random_range(-0.3..0.3))
                .collect();
            for c in [scene.family_constraint(id), scene.coparameter_map(id)] {
                let report = check_jacobian(c, &q).unwrap();
                assert!(report.within(1e-6), "family {id:?}: {report}");
            }
        }
    }
}

#[test]
fn the_planar_loader_refuses_a_3d_scene_by_name() {
    let e = parse_scene(text(), "m.toml").unwrap_err();
    assert!(
        matches!(&e, SceneError::Invalid { item, .. } if item == "robot.urdf"),
        "{e}"
    );
    assert!(e.to_string().contains("parse_any_scene"), "{e}");
}

/// `text()` with `from` replaced by `to` (which must occur), loaded as a shipped scene.
fn load_edited(from: &str, to: &str) -> Result<AnyScene, SceneError> {
    assert!(text().contains(from), "{from:?} not in the scene");
    parse_any_scene_with(&text().replacen(from, to, 1), "m.toml", RobotFiles::Shipped)
}

#[test]
fn broken_3d_files_are_located_errors() {
    let cases: &[(&str, &str, &str, &str)] = &[
        (
            "urdf = \"robots/monkey3d.urdf\"",
            "urdf = \"robots/nope.urdf\"",
            "robot.urdf",
            "not a shipped robot",
        ),
        (
            "floating_limits = { base = [[-1.5, 2.5], [-1.0, 6.5], [-1.5, 1.5]] }",
            "",
            "robot.floating_limits",
            "needs a position box",
        ),
        (
            "[-1.0, 6.5]",
            "[7.0, 6.5]",
            "robot.floating_limits",
            "is empty",
        ),
        (
            "link = \"left_grip\"",
            "link = \"left_gripp\"",
            "end-effector 'left_hand'",
            "no link 'left_gripp'",
        ),
        (
            "radius = 0.12",
            "radius = -1.0",
            "obstacle 'pillar'",
            "radius must be",
        ),
        (
            "xyz = [0.45, 1.35, 0.0]",
            "xyz = [0.45, 1.35, 1e9]",
            "obstacle 'pillar'",
            "scene scale",
        ),
        (
            "[robot]",
            "[robot]\ndisabled_collisions = [[\"body\", \"tail\"]]",
            "robot.disabled_collisions",
            "no link \"tail\"",
        ),
        (
            "base = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]",
            "base = [0.0, 0.0, 0.0, 1.0]",
            "start",
            "needs 7 value(s)",
        ),
        (
            "left_shoulder_pitch = 0.5",
            "left_shoulder_pitch = 0.9",
            "start",
            "off its leaf",
        ),
        (
            "left_elbow = 0.3, ",
            "",
            "start",
            "no value for joint 'left_elbow'",
        ),
        (
            "left_elbow = 0.3",
            "left_knee = 0.3",
            "start",
            "unknown joint 'left_knee'",
        ),
        (
            "min = [-0.5, 5.7, 0.1]",
            "min = [-0.5, 6.7, 0.1]",
            "family 'Base_Goal'",
            "empty box",
        ),
        (
            "link = \"body\"",
            "link = \"tail\"",
            "family 'Base_Goal'",
            "no link 'tail'",
        ),
        (
            "family = \"L_B0\"",
            "family = \"L_B9\"",
            "start",
            "unknown family 'L_B9'",
        ),
        (
            "from = [1.3, 4.1, 0.3]",
            "from = [1.9, 4.1, 0.3]",
            "bar 'D3'",
            "zero length",
        ),
    ];
    for &(from, to, item, message) in cases {
        match load_edited(from, to) {
            Err(SceneError::Invalid {
                file,
                item: i,
                message: m,
            }) => {
                assert_eq!(file, "m.toml");
                assert_eq!(i, item, "{from} -> {to}: {m}");
                assert!(m.contains(message), "{from} -> {to}: {m}");
            }
            Err(e) => panic!("{from} -> {to}: not an item error: {e}"),
            Ok(_) => panic!("{from} -> {to}: loaded"),
        }
    }
}

#[test]
fn syntax_and_shape_errors_have_lines() {
    for (from, to, message) in [
        (
            "radius = 0.12",
            "radius = 0.12\ncolour = 1",
            "unknown field `colour`",
        ),
        (
            "from = [-0.3, 0.78673, 0.47626]",
            "from = [-0.3, 0.78673]",
            "invalid length 2",
        ),
        (
            "type = \"cylinder\"",
            "type = \"cone\"",
            "unknown variant `cone`",
        ),
        (
            "kind = \"in_box\"",
            "kind = \"on_surface\"",
            "unknown variant `on_surface`",
        ),
    ] {
        match load_edited(from, to) {
            Err(SceneError::Parse {
                file,
                line,
                message: m,
                ..
            }) => {
                assert_eq!(file, "m.toml");
                assert!(line > 1, "{m}");
                assert!(m.contains(message), "{from} -> {to}: {m}");
            }
            other => panic!("{from} -> {to}: {other:?}"),
        }
    }
}

#[test]
fn a_missing_urdf_on_disk_names_the_file() {
    let e = parse_any_scene(text(), "/nowhere/m.toml").unwrap_err();
    let s = e.to_string();
    assert!(
        s.contains("robot.urdf") && s.contains("/nowhere/robots/monkey3d.urdf"),
        "{s}"
    );
}

/// The numbers and names a mutation writes in place of a value.
const REPLACEMENTS: &[&str] = &[
    "0.0",
    "-1.0",
    "1e7",
    "1e300",
    "-1e300",
    "nan",
    "inf",
    "\"x\"",
    "[]",
    "[0.0, 0.0]",
    "{}",
];

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(256))]
    /// Mutations of the shipped 3-D scene (a line dropped or doubled, a value replaced)
    /// load or fail with an error, never panic; a scene that loads has a start in bounds,
    /// collision-free and on its leaf.
    #[test]
    fn mutated_3d_scenes_never_panic(line in 0usize..400, kind in 0usize..3, pick in 0usize..64) {
        let lines: Vec<&str> = text().lines().collect();
        let at = line % lines.len();
        let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
        match kind {
            0 => {
                out.remove(at);
            }
            1 => out.insert(at, lines[at].to_string()),
            _ => {
                if let Some(eq) = lines[at].find(" = ") {
                    let value = REPLACEMENTS[pick % REPLACEMENTS.len()];
                    out[at] = format!("{} = {value}", &lines[at][..eq]);
                }
            }
        }
        let mutated = out.join("\n");
        if let Ok(AnyScene::Spatial(s)) =
            parse_any_scene_with(&mutated, "m.toml", RobotFiles::Shipped)
        {
            let q = s.start_configuration();
            proptest::prop_assert!(s.bounds().contains(q));
            proptest::prop_assert!(s.is_valid(q, s.start_mode()));
            let rows = s.family_constraint(s.start_mode().family);
            let mut f = vec![0.0; rows.codim()];
            rows.function(q, &mut f);
            proptest::prop_assert!(constraint_manifold::norm(&f) <= 1e-4);
        }
    }
}
