//! Collision checking: the broad-phase check agrees with testing every pair; known free and
//! colliding configurations; the exemptions (bodies joined by one joint, listed pairs);
//! every geometry kind against every other.

mod common;

use common::{OBSTACLE_GEOMETRIES, ROBOT_GEOMETRIES};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot3d::{Collider, CollisionError, Contact, Geometry, Obstacle, Robot, Transform, shipped};

fn robot(name: &str) -> Robot {
    shipped::load(name).unwrap().unwrap()
}

const READY: [f64; 7] = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];

fn obstacle(name: &str, xyz: [f64; 3], rpy: [f64; 3], geometry: Geometry) -> Obstacle {
    Obstacle {
        name: name.to_string(),
        pose: Transform::from_xyz_rpy(xyz, rpy),
        geometry,
    }
}

/// `count` obstacles of all four kinds scattered in a box from x = `x0` to 0.9.
fn clutter(seed: u64, x0: f64, count: usize) -> Vec<Obstacle> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .map(|i| {
            let xyz = [
                rng.random_range(x0..0.9),
                rng.random_range(-0.9..0.9),
                rng.random_range(0.0..1.3),
            ];
            let rpy = [
                rng.random_range(-3.0..3.0),
                rng.random_range(-3.0..3.0),
                rng.random_range(-3.0..3.0),
            ];
            let geometry = match i % 4 {
                0 => Geometry::Box {
                    half_extents: [0.08, 0.05, 0.12],
                },
                1 => Geometry::Cylinder {
                    radius: 0.05,
                    half_length: 0.15,
                },
                2 => Geometry::Sphere { radius: 0.07 },
                _ => Geometry::Capsule {
                    radius: 0.04,
                    half_length: 0.12,
                },
            };
            obstacle(&format!("o{i}"), xyz, rpy, geometry)
        })
        .collect()
}

fn random_q(robot: &Robot, rng: &mut ChaCha8Rng) -> Vec<f64> {
    robot
        .coordinates()
        .iter()
        .map(|c| {
            let (lo, hi) = if c.lower.is_finite() {
                (c.lower, c.upper)
            } else {
                (-0.5, 0.5)
            };
            rng.random_range(lo..=hi)
        })
        .collect()
}

#[test]
fn broad_phase_agrees_with_all_pairs() {
    // In front of the dual arm's torso: an obstacle inside the fixed torso would make
    // every configuration invalid. 20 obstacles are scanned, 100 go through a BVH (and
    // smaller ones keep some configurations free).
    for (name, seed, x0, count) in [
        ("arm7", 1, -0.9, 20),
        ("dual-arm", 2, 0.35, 20),
        ("monkey3d", 3, -0.9, 20),
        ("arm7", 4, -0.9, 100),
    ] {
        let robot = robot(name);
        let mut obstacles = clutter(seed, x0, count);
        if count > 20 {
            obstacles
                .iter_mut()
                .for_each(|o| o.geometry = Geometry::Sphere { radius: 0.03 });
        }
        let checker = Collider::new(robot.clone(), obstacles, &[]).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(seed + 100);
        let (mut free, mut hit) = (0, 0);
        for _ in 0..400 {
            let mut q = random_q(&robot, &mut rng);
            for s in robot.floating_starts() {
                let n = q[s + 3..s + 7].iter().map(|v| v * v).sum::<f64>().sqrt();
                q[s + 3..s + 7].iter_mut().for_each(|v| *v /= n);
            }
            let valid = checker.is_valid(&q);
            let contacts = checker.collisions(&q).unwrap();
            assert_eq!(valid, contacts.is_empty(), "{name} at {q:?}: {contacts:?}");
            if valid { free += 1 } else { hit += 1 }
        }
        // Both outcomes occur, so the comparison means something.
        assert!(
            free > 20 && hit > 20,
            "{name}: {free} free, {hit} in collision"
        );
    }
}

#[test]
fn ready_pose_is_free_and_obstacles_are_found() {
    let arm = robot("arm7");
    let empty = Collider::new(arm.clone(), vec![], &[]).unwrap();
    assert!(empty.is_valid(&READY), "{:?}", empty.collisions(&READY));
    let ball = obstacle(
        "ball",
        [0.0, 0.0, 0.5],
        [0.0; 3],
        Geometry::Sphere { radius: 0.1 },
    );
    let blocked = Collider::new(arm.clone(), vec![ball], &[]).unwrap();
    assert!(!blocked.is_valid(&READY));
    let contacts = blocked.collisions(&READY).unwrap();
    assert!(
        contacts
            .iter()
            .all(|c| matches!(c, Contact::Obstacle { obstacle, .. } if obstacle == "ball"))
    );
    // Wrong length or non-finite: invalid, no panic.
    assert!(!empty.is_valid(&READY[..6]));
    let mut nan = READY;
    nan[2] = f64::NAN;
    assert!(!empty.is_valid(&nan));
}

#[test]
fn self_collision_is_found_and_adjacent_bodies_are_exempt() {
    let arm = robot("arm7");
    let checker = Collider::new(arm.clone(), vec![], &[]).unwrap();
    // Eight bodies (link0 .. link6, and link7 with flange, hand and fingers): pairs not
    // joined by one joint, counted shape by shape.
    let shapes: Vec<(usize, usize)> = arm
        .links()
        .iter()
        .enumerate()
        .flat_map(|(l, link)| std::iter::repeat_n((l, arm.rigid_root(l)), link.collision.len()))
        .collect();
    let bodies: std::collections::BTreeSet<usize> = shapes.iter().map(|s| s.1).collect();
    assert_eq!(bodies.len(), 8);
    let mut expected = 0;
    for (i, a) in shapes.iter().enumerate() {
        for b in &shapes[i + 1..] {
            if a.1 != b.1 && !arm.adjacent(a.1, b.1) {
                expected += 1;
            }
        }
    }
    assert_eq!(checker.self_pair_count(), expected);
    // Shoulder folded down and elbow bent fully: the hand reaches back into the base.
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let selfhit = (0..2000)
        .map(|_| random_q(&arm, &mut rng))
        .find(|q| {
            checker
                .collisions(q)
                .unwrap()
                .iter()
                .any(|c| matches!(c, Contact::SelfCollision { .. }))
        })
        .expect("some random configuration self-collides");
    assert!(!checker.is_valid(&selfhit));
    // Disabling every pair that collides there makes it valid.
    let names: Vec<(String, String)> = checker
        .collisions(&selfhit)
        .unwrap()
        .into_iter()
        .filter_map(|c| match c {
            Contact::SelfCollision { a, b } => Some((a, b)),
            Contact::Obstacle { .. } => None,
        })
        .collect();
    let pairs: Vec<(&str, &str)> = names
        .iter()
        .map(|(a, b)| (a.as_str(), b.as_str()))
        .collect();
    let relaxed = Collider::new(arm, vec![], &pairs).unwrap();
    assert!(relaxed.self_pair_count() < checker.self_pair_count());
    assert!(relaxed.is_valid(&selfhit));
}

#[test]
fn disabled_pairs_must_name_links() {
    let err = Collider::new(robot("arm7"), vec![], &[("link1", "ghost")]).unwrap_err();
    assert!(matches!(err, CollisionError::UnknownLink { ref missing, .. } if missing == "ghost"));
    let bad = obstacle("bad", [0.0; 3], [0.0; 3], Geometry::Sphere { radius: -1.0 });
    assert!(matches!(
        Collider::new(robot("arm7"), vec![bad], &[]).unwrap_err(),
        CollisionError::BadObstacle { .. }
    ));
}

/// A one-link robot carrying `geometry` on a prismatic joint along x from x = 0.
fn slider(geometry: &str) -> Robot {
    let text = format!(
        r#"<robot name="slider"><link name="world"/><link name="body"><collision><origin rpy="0.3 0.2 0.1"/><geometry>{geometry}</geometry></collision></link>
<joint name="x" type="prismatic"><parent link="world"/><child link="body"/><axis xyz="1 0 0"/><limit lower="-5" upper="5" effort="1" velocity="1"/></joint></robot>"#
    );
    Robot::from_urdf_str(&text, "slider.urdf").unwrap()
}

#[test]
fn every_geometry_pair_touches_where_it_should() {
    for r in ROBOT_GEOMETRIES {
        for g in OBSTACLE_GEOMETRIES {
            let o = obstacle("o", [1.0, 0.0, 0.0], [0.0, 0.4, 0.0], g);
            let checker = Collider::new(slider(r), vec![o], &[]).unwrap();
            // Overlapping at the same place; apart at 0.6 m (every shape fits in a 0.2 m ball
            // around its centre... and beyond 0.18 m of it along x).
            assert!(!checker.is_valid(&[1.0]), "{r} vs {g:?} at 1.0");
            assert!(!checker.is_valid(&[0.95]), "{r} vs {g:?} at 0.95");
            assert!(checker.is_valid(&[0.4]), "{r} vs {g:?} at 0.4");
            assert!(checker.is_valid(&[1.6]), "{r} vs {g:?} at 1.6");
        }
    }
}

#[test]
fn a_collider_is_shared_across_threads() {
    fn assert_sync<T: Sync + Send>() {}
    assert_sync::<Collider>();
    let checker = Collider::new(robot("arm7"), clutter(9, -0.9, 20), &[]).unwrap();
    let expected = checker.is_valid(&READY);
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| assert_eq!(checker.is_valid(&READY), expected));
        }
    });
}

#[test]
fn a_far_away_body_is_checked_as_precisely_as_near_the_origin() {
    // Finding of the URDF fuzz harness (issue 18): monkey3d's floating body at 1e6 m made
    // parry3d's f32 narrow phase (6 cm steps there) see its box touch its hand, so
    // `collisions` reported a contact that `is_valid` (f64 boxes first) did not. The
    // narrow phase now sees each pair in a frame at one of its shapes.
    let monkey = robot("monkey3d");
    let checker = Collider::new(monkey.clone(), vec![], &[]).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(18);
    for _ in 0..200 {
        let mut q = monkey.neutral();
        for (c, v) in monkey.coordinates().iter().zip(q.iter_mut()).skip(7) {
            *v = rng.random_range(c.lower..=c.upper);
        }
        let near = checker.collisions(&q).unwrap();
        for far in [[1e6, 1e6, -1e6], [-4e5, 1e6, 2.5e5]] {
            q[..3].copy_from_slice(&far);
            assert_eq!(checker.collisions(&q).unwrap(), near, "{q:?}");
            assert_eq!(checker.is_valid(&q), near.is_empty(), "{q:?}");
        }
        q[..3].copy_from_slice(&[0.0; 3]);
    }
}
