//! Movable objects in 3-D scenes: an `[[object]]` is seven coordinates after the robot's,
//! bounded by its box; `on_rectangle` and `held` families fix its pose in every leaf (the
//! resting object by the leaf's co-parameters, the held one relative to the hand); it is
//! checked against obstacles and the robot (its base included); and broken object entries
//! are located errors.

use constraint_manifold::{Constraint, Projector, check_jacobian};
use domains::{AnyScene, RobotFiles, SpatialScene, parse_any_scene_with};
use multimodal_planner::{GenericLeaf, MultiModalProblem};
use rand::{Rng, SeedableRng};
use robot3d::{Frames, Transform};
use transition_graph::FamilyId;

/// The arm beside a table with a box on it; families: the box on the table, the box held.
const SCENE: &str = r#"
name = "box-on-table"
description = "an arm and a box"
min_transitions = 2

[robot]
urdf = "robots/arm7.urdf"

[[robot.end_effector]]
name = "hand"
link = "tcp"

[[object]]
name = "box"
shapes = [{ type = "box", half_extents = [0.1, 0.025, 0.025] }]
xyz = [0.5, 0.0, 0.227]
limits = [[-1.0, 1.0], [-1.0, 1.0], [0.0, 1.0]]

[[obstacle]]
type = "box"
name = "table"
half_extents = [0.2, 0.3, 0.1]
xyz = [0.5, 0.0, 0.1]

[[family]]
name = "Box_on_table"
kind = "on_rectangle"
object = "box"
corner = [0.3, -0.3, 0.2]
edge1 = [0.4, 0.0, 0.0]
edge2 = [0.0, 0.6, 0.0]
point = [0.0, 0.0, -0.025]
height = 0.002

[[family]]
name = "Box_held"
kind = "held"
end_effector = "hand"
object = "box"
from = [-0.08, 0.0, 0.0]
to = [0.08, 0.0, 0.0]
axis = [1.0, 0.0, 0.0]
reference = [0.0, 0.0, -1.0]

[edges]
rules = ["pick_place_handoff"]

[start]
family = "Box_on_table"
joints = { joint1 = 0.0, joint2 = -0.785, joint3 = 0.0, joint4 = -2.356, joint5 = 0.0, joint6 = 1.571, joint7 = 0.785 }

[goal]
family = "Box_held"
"#;

fn load(text: &str) -> Result<SpatialScene, String> {
    match parse_any_scene_with(text, "objects.toml", RobotFiles::Shipped) {
        Ok(AnyScene::Spatial(s)) => Ok(s),
        Ok(AnyScene::Planar(_)) => panic!("not a 3-D scene"),
        Err(e) => Err(e.to_string()),
    }
}

/// The error of `SCENE` with `from` replaced by `to` (which must occur in it).
fn error_with(from: &str, to: &str) -> String {
    assert!(SCENE.contains(from), "{from}");
    load(&SCENE.replacen(from, to, 1)).expect_err("refused")
}

#[test]
fn an_object_is_seven_coordinates_after_the_robot_within_its_box() {
    let scene = load(SCENE).unwrap();
    assert_eq!(scene.dof(), 14);
    let box_ = &scene.objects()[0];
    assert_eq!((box_.name.as_str(), box_.first_coordinate), ("box", 7));
    assert_eq!(scene.robot().links()[box_.link].name, "box");
    let q = scene.start_configuration();
    // Identity orientation; resting 2 mm above the table (already on its leaf).
    assert_eq!(&q[7..], &[0.5, 0.0, 0.227, 1.0, 0.0, 0.0, 0.0]);
    let (lo, hi) = (scene.bounds().lower(), scene.bounds().upper());
    assert_eq!(
        (&lo[7..10], &hi[7..10]),
        (&[-1.0, -1.0, 0.0][..], &[1.0, 1.0, 1.0][..])
    );
    assert_eq!((&lo[10..], &hi[10..]), (&[-1.0; 4][..], &[1.0; 4][..]));
    // The co-parameters at the start: the box's middle, yaw 0 (forward along edge1).
    let theta = &scene.start_mode().theta;
    assert!(
        (theta[0] - 0.5).abs() < 1e-9 && (theta[1] - 0.5).abs() < 1e-9,
        "{theta:?}"
    );
    assert!((theta[2] - 0.5).abs() < 1e-9, "{theta:?}");
}

#[test]
fn the_object_families_have_analytic_jacobians() {
    let scene = load(SCENE).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    for f in 0..2 {
        let id = FamilyId(f);
        for _ in 0..20 {
            let mut q = vec![0.0; scene.dof()];
            scene.bounds().sample_uniform(&mut rng, &mut q);
            for c in [scene.family_constraint(id), scene.coparameter_map(id)] {
                let report = check_jacobian(c, &q).expect("dimensions fit");
                assert!(report.max_error < 1e-4, "family {f}: {report:?}");
            }
        }
    }
}

/// Projects `seed` onto the leaf of `family` at `theta`; `None` when it does not converge.
fn on_leaf(scene: &SpatialScene, family: u32, theta: &[f64], seed: Vec<f64>) -> Option<Vec<f64>> {
    let id = FamilyId(family);
    let leaf = GenericLeaf::try_new(
        scene.family_constraint(id),
        scene.coparameter_map(id),
        theta,
    )?;
    let mut q = seed;
    Projector::default().project(&leaf, &mut q).ok().map(|_| q)
}

/// The world pose of the box and of the tcp at `q`.
fn poses(scene: &SpatialScene, q: &[f64]) -> (Transform, Transform) {
    let robot = scene.robot();
    let mut frames = Frames::new(robot);
    robot.forward_kinematics(q, &mut frames).unwrap();
    let tcp = robot.link_index("tcp").unwrap();
    (*frames.link(scene.objects()[0].link), *frames.link(tcp))
}

fn same_pose(a: &Transform, b: &Transform) -> bool {
    let t = (0..3).all(|i| (a.translation[i] - b.translation[i]).abs() < 1e-3);
    let r = (0..3).all(|i| (0..3).all(|j| (a.rotation.0[i][j] - b.rotation.0[i][j]).abs() < 1e-3));
    t && r
}

#[test]
fn every_leaf_fixes_the_object_resting_in_the_world_held_to_the_hand() {
    let scene = load(SCENE).unwrap();
    let start = scene.start_configuration().to_vec();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let seed = |rng: &mut rand_chacha::ChaCha8Rng| {
        let mut q = start.clone();
        for v in q.iter_mut() {
            *v += rng.random_range(-0.3..0.3);
        }
        q
    };
    // Resting: wherever the arm goes on the leaf, the box has one pose.
    let theta = [0.3, 0.6, 0.25];
    let mut rest = Vec::new();
    while rest.len() < 5 {
        if let Some(q) = on_leaf(&scene, 0, &theta, seed(&mut rng)) {
            rest.push(q);
        }
    }
    let (box0, _) = poses(&scene, &rest[0]);
    assert!((box0.translation[2] - 0.227).abs() < 1e-4, "{box0:?}");
    for q in &rest[1..] {
        assert!(same_pose(&poses(&scene, q).0, &box0));
        assert!(rest[0][..7] != q[..7], "the arm moves on the leaf");
    }
    // Held: the box's pose relative to the tcp is the same on the whole leaf.
    let theta = [0.7, 0.4];
    let mut held = Vec::new();
    while held.len() < 5 {
        if let Some(q) = on_leaf(&scene, 1, &theta, seed(&mut rng)) {
            held.push(q);
        }
    }
    let relative = |q: &[f64]| {
        let (b, t) = poses(&scene, q);
        t.inverse().compose(&b)
    };
    let first = relative(&held[0]);
    for q in &held[1..] {
        assert!(same_pose(&relative(q), &first));
    }
    // The tcp is on the box's centre line, 0.7 along the grasp segment (x = 0.032).
    assert!(
        (first.inverse().translation[0] - 0.032).abs() < 1e-3,
        "{first:?}"
    );
}

#[test]
fn the_object_is_checked_against_obstacles_and_the_robot_base() {
    // Sunk into the table.
    let e = error_with("xyz = [0.5, 0.0, 0.227]", "xyz = [0.5, 0.0, 0.15]");
    assert!(
        e.contains("off its leaf") || e.contains("hits obstacle 'table'"),
        "{e}"
    );
    // Resting on a table that reaches the robot, the box overlaps the arm's first links
    // (robot3d's tests show the root link is checked too: a floating joint joins nothing).
    let e = load(
        &SCENE
            .replace("xyz = [0.5, 0.0, 0.227]", "xyz = [0.05, 0.0, 0.227]")
            .replace("xyz = [0.5, 0.0, 0.1]", "xyz = [0.5, 0.5, 0.1]")
            .replace("corner = [0.3, -0.3, 0.2]", "corner = [-0.3, -0.3, 0.2]"),
    )
    .expect_err("in collision");
    assert!(
        e.contains("start: in collision: link 'link1' hits link 'box'"),
        "{e}"
    );
}

#[test]
fn broken_objects_are_located_errors() {
    let cases = [
        (
            "name = \"box\"\nshapes",
            "name = \"link3\"\nshapes",
            "object 'link3': the name is already a link or joint",
        ),
        (
            "shapes = [{ type = \"box\", half_extents = [0.1, 0.025, 0.025] }]",
            "shapes = []",
            "object 'box': has no shapes",
        ),
        (
            "half_extents = [0.1, 0.025, 0.025]",
            "half_extents = [0.1, 0.0, 0.025]",
            "object 'box' shape 1: half_extents must be a finite number > 0",
        ),
        (
            "limits = [[-1.0, 1.0], [-1.0, 1.0], [0.0, 1.0]]",
            "limits = [[-1.0, 1.0], [-1.0, 1.0], [0.5, 1.0]]",
            "object 'box': its start z limits 0.227 is outside [0.5, 1]",
        ),
        (
            "limits = [[-1.0, 1.0]",
            "limits = [[1.0, -1.0]",
            "object 'box': x limits [1, -1] is empty",
        ),
        (
            "object = \"box\"\ncorner",
            "object = \"crate\"\ncorner",
            "family 'Box_on_table': unknown object 'crate'",
        ),
        (
            "edge2 = [0.0, 0.6, 0.0]",
            "edge2 = [0.1, 0.6, 0.0]",
            "family 'Box_on_table': the rectangle's edges must be nonzero and perpendicular",
        ),
        (
            "to = [0.08, 0.0, 0.0]",
            "to = [-0.08, 0.0, 0.0]",
            "family 'Box_held': the grasp segment must have a positive, finite length",
        ),
        (
            "reference = [0.0, 0.0, -1.0]",
            "reference = [1.0, 0.0, 0.0]",
            "family 'Box_held': the hand axis and reference must be nonzero and perpendicular",
        ),
        (
            "end_effector = \"hand\"\nobject",
            "end_effector = \"foot\"\nobject",
            "family 'Box_held': unknown end-effector 'foot'",
        ),
        (
            "joints = { joint1",
            "joints = { box = 0.0, joint1",
            "start: 'box' is an object: its start pose is the xyz and rpy of its [[object]]",
        ),
    ];
    for (from, to, expected) in cases {
        let e = error_with(from, to);
        assert!(
            e.contains(&format!("objects.toml: {expected}")),
            "{to}: {e}"
        );
    }
    // A family that fixes no object, and a second object no family fixes.
    let in_box = "[[family]]\nname = \"Tcp_up\"\nkind = \"in_box\"\nlink = \"tcp\"\nmin = [0.0, 0.0, 0.5]\nmax = [1.0, 1.0, 1.0]\n\n[edges]";
    let e = error_with("[edges]", in_box);
    assert!(
        e.contains("family 'Box_on_table': leaves object")
            || e.contains("family 'Tcp_up': leaves object 'box' free"),
        "{e}"
    );
    let second = "[[object]]\nname = \"ball\"\nshapes = [{ type = \"sphere\", radius = 0.05 }]\nxyz = [0.4, 0.2, 0.252]\nlimits = [[-1.0, 1.0], [-1.0, 1.0], [0.0, 1.0]]\n\n[[obstacle]]";
    let e = error_with("[[obstacle]]", second);
    assert!(
        e.contains("objects.toml: family 'Box_on_table': leaves object 'ball' free"),
        "{e}"
    );
}

#[test]
fn a_held_leaf_and_a_resting_leaf_meet_where_the_hand_grasps_the_resting_box() {
    let scene = load(SCENE).unwrap();
    let graph = scene.graph();
    let (table, held) = (FamilyId(0), FamilyId(1));
    let edges: Vec<_> = graph.edges().map(|(_, a, b)| (a, b)).collect();
    assert!(edges.contains(&(table, held)) && edges.contains(&(held, table)));
    // A transition: the resting box at the start and a top grasp at its middle (turn 0.5:
    // the hand's reference, its -z, along the box's up), from the start configuration
    // (the tcp above the box, pointing down).
    let start = scene.start_configuration().to_vec();
    let rest = scene.start_mode().theta.clone();
    let top = [0.5, 0.5];
    let la = GenericLeaf::try_new(
        scene.family_constraint(table),
        scene.coparameter_map(table),
        &rest,
    )
    .unwrap();
    let lb = GenericLeaf::try_new(
        scene.family_constraint(held),
        scene.coparameter_map(held),
        &top,
    )
    .unwrap();
    let both = constraint_manifold::Intersection::new(vec![&la as &dyn Constraint, &lb]).unwrap();
    let mut q = start.clone();
    Projector::default()
        .project(&both, &mut q)
        .expect("the arm reaches the box");
    assert!(scene.bounds().contains(&q));
    let moved = q[7..].iter().zip(&start[7..]).map(|(a, b)| (a - b).abs());
    assert!(
        moved.fold(0.0, f64::max) < 1e-9,
        "the resting box does not move"
    );
    // The box between the fingers touches nothing.
    assert!(
        scene.collider().is_valid(&q),
        "{:?}",
        scene.collision_report(&q, table)
    );
}
