//! Movable objects added to a robot (`Robot::with_objects`): their coordinates follow the
//! robot's, their pose is the world pose of their floating joint, and the collider checks
//! them against obstacles, every robot link (the root included) and each other.

use robot3d::{
    Collider, CollisionShape, Contact, Frames, FreeBody, Geometry, ObjectError, Obstacle, Robot,
    Transform, pose_coordinates, shipped,
};

fn arm() -> Robot {
    shipped::load("arm7").expect("shipped").expect("loads")
}

fn ball(name: &str, radius: f64) -> FreeBody {
    FreeBody {
        name: name.to_string(),
        shapes: vec![CollisionShape {
            origin: Transform::IDENTITY,
            geometry: Geometry::Sphere { radius },
        }],
    }
}

/// The arm in the Panda's ready pose with the objects at `positions` (identity
/// orientation).
fn at(robot: &Robot, positions: &[[f64; 3]]) -> Vec<f64> {
    let mut q = robot.neutral();
    q[..7].copy_from_slice(&[0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]);
    let dof = q.len() - 7 * positions.len();
    for (i, p) in positions.iter().enumerate() {
        let pose = Transform::from_xyz_rpy(*p, [0.0; 3]);
        q[dof + 7 * i..dof + 7 * i + 7].copy_from_slice(&pose_coordinates(&pose));
    }
    q
}

#[test]
fn objects_follow_the_robot_coordinates_and_sit_at_their_world_pose() {
    let arm = arm();
    let with = arm
        .with_objects(&[ball("a", 0.05), ball("b", 0.05)])
        .unwrap();
    assert_eq!(with.dof(), arm.dof() + 14);
    assert_eq!(&with.coordinates()[..arm.dof()], arm.coordinates());
    assert_eq!(with.coordinates()[arm.dof()].name, "a.x");
    assert_eq!(with.coordinates()[arm.dof() + 13].name, "b.qz");
    // Even with the robot's base moved, an object's coordinates are its world pose.
    let with = with.with_base(Transform::from_xyz_rpy([1.0, 2.0, 0.5], [0.0, 0.0, 1.0]));
    let with = with.with_objects(&[ball("c", 0.05)]).unwrap();
    let pose = Transform::from_xyz_rpy([0.3, -0.2, 0.9], [0.4, -0.1, 2.0]);
    let mut q = with.neutral();
    let c = with.dof() - 7;
    q[c..].copy_from_slice(&pose_coordinates(&pose));
    let mut frames = Frames::new(&with);
    with.forward_kinematics(&q, &mut frames).unwrap();
    let got = frames.link(with.link_index("c").unwrap());
    for i in 0..3 {
        assert!((got.translation[i] - pose.translation[i]).abs() < 1e-12);
        for j in 0..3 {
            assert!((got.rotation.0[i][j] - pose.rotation.0[i][j]).abs() < 1e-12);
        }
    }
}

#[test]
fn objects_collide_with_obstacles_every_link_and_each_other() {
    let robot = arm()
        .with_objects(&[ball("a", 0.05), ball("b", 0.05)])
        .unwrap();
    let table = Obstacle {
        name: "table".into(),
        pose: Transform::from_xyz_rpy([0.6, 0.0, 0.1], [0.0; 3]),
        geometry: Geometry::Box {
            half_extents: [0.1, 0.1, 0.1],
        },
    };
    let collider = Collider::new(robot.clone(), vec![table], &[]).unwrap();
    let free = at(&robot, &[[0.6, 0.3, 0.5], [0.6, -0.3, 0.5]]);
    assert!(collider.is_valid(&free), "{:?}", collider.collisions(&free));
    let cases: [([[f64; 3]; 2], Contact); 3] = [
        (
            [[0.6, 0.0, 0.22], [0.6, -0.3, 0.5]],
            Contact::Obstacle {
                link: "a".into(),
                obstacle: "table".into(),
            },
        ),
        // Inside the base cylinder (link0, the root: its child by a floating joint is
        // still checked against it).
        (
            [[0.0, 0.0, 0.02], [0.6, -0.3, 0.5]],
            Contact::SelfCollision {
                a: "link0".into(),
                b: "a".into(),
            },
        ),
        (
            [[0.6, 0.3, 0.5], [0.6, 0.3, 0.56]],
            Contact::SelfCollision {
                a: "a".into(),
                b: "b".into(),
            },
        ),
    ];
    for (positions, contact) in cases {
        let q = at(&robot, &positions);
        assert!(!collider.is_valid(&q), "{positions:?}");
        assert_eq!(collider.collisions(&q).unwrap(), vec![contact]);
    }
}

#[test]
fn bad_objects_are_refused() {
    let arm = arm();
    let taken = ["link3", "joint2"].map(|n| arm.with_objects(&[ball(n, 0.1)]));
    for (r, n) in taken.into_iter().zip(["link3", "joint2"]) {
        assert_eq!(r, Err(ObjectError::NameTaken(n.into())));
    }
    let twice = arm.with_objects(&[ball("a", 0.1), ball("a", 0.1)]);
    assert_eq!(twice, Err(ObjectError::NameTaken("a".into())));
    let empty = FreeBody {
        name: "e".into(),
        shapes: vec![],
    };
    assert_eq!(
        arm.with_objects(&[empty]),
        Err(ObjectError::NoShape("e".into()))
    );
    for r in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(
            arm.with_objects(&[ball("s", r)]),
            Err(ObjectError::BadShape("s".into()))
        );
    }
}
