//! Contact rules ([`ContactRule`]): a pair allowed to touch passes touching and overlapping
//! up to the tolerance and fails beyond it, for every geometry kind against every other
//! (parry3d's contact depth, and the f64 core distance of spheres and capsules); other
//! pairs stay strict; exempt pairs are not checked; the report agrees with the check; bad
//! rules are typed errors; the supports of a rectangle are found.

mod common;

use common::{OBSTACLE_GEOMETRIES, ROBOT_GEOMETRIES};
use robot3d::families::Rectangle;
use robot3d::{
    Collider, CollisionError, Contact, ContactSpec, Geometry, Obstacle, Robot, Transform,
};

/// Two links, `a` and `b`, each carrying `geometry` on its own prismatic joint along x
/// from the world (so they are checked against each other).
fn sliders(geometry: &str) -> Robot {
    let link = |name: &str| {
        format!(
            r#"<link name="{name}"><collision><geometry>{geometry}</geometry></collision></link>"#
        )
    };
    let joint = |name: &str, child: &str| {
        format!(
            r#"<joint name="{name}" type="prismatic"><parent link="world"/><child link="{child}"/><axis xyz="1 0 0"/><limit lower="-5" upper="5" effort="1" velocity="1"/></joint>"#
        )
    };
    let text = format!(
        r#"<robot name="sliders"><link name="world"/>{}{}{}{}</robot>"#,
        link("a"),
        link("b"),
        joint("xa", "a"),
        joint("xb", "b")
    );
    Robot::from_urdf_str(&text, "sliders.urdf").unwrap()
}

fn obstacle(geometry: Geometry, xyz: [f64; 3]) -> Obstacle {
    Obstacle {
        name: "o".into(),
        pose: Transform::from_xyz_rpy(xyz, [0.0; 3]),
        geometry,
    }
}

const TOLERANCE: f64 = 0.01;

#[test]
fn touching_obstacles_pass_within_the_tolerance_for_every_geometry_pair() {
    for r in ROBOT_GEOMETRIES {
        for g in OBSTACLE_GEOMETRIES {
            // The obstacle at x = 1: link a touches it at xa = 0.8; b stays far away.
            let robot = sliders(r);
            let a = robot.link_index("a").unwrap();
            let c = Collider::new(robot, vec![obstacle(g, [1.0, 0.0, 0.0])], &[]).unwrap();
            let rule = c
                .contact_rule(&ContactSpec {
                    touching_obstacles: &[(a, 0)],
                    tolerance: TOLERANCE,
                    ..ContactSpec::default()
                })
                .unwrap();
            assert!(!rule.is_strict() && c.strict_rule().is_strict());
            let at = |depth: f64| [0.8 + depth, -3.0];
            // Exactly touching is a collision of the strict rule up to parry3d's f32
            // rounding, so it is not asked of it (None).
            for (depth, strict, touching) in [
                (-0.01, Some(true), true),
                (0.0, None, true),
                (1e-4, Some(false), true),
                (0.5 * TOLERANCE, Some(false), true),
                (2.0 * TOLERANCE, Some(false), false),
                (0.1, Some(false), false),
            ] {
                let q = at(depth);
                if let Some(strict) = strict {
                    assert_eq!(c.is_valid(&q), strict, "{r} vs {g:?} at depth {depth}");
                }
                assert_eq!(
                    c.is_valid_with(&q, &rule),
                    touching,
                    "{r} vs {g:?} at depth {depth}, touching allowed"
                );
                let report = c.collisions_with(&q, &rule).unwrap();
                assert_eq!(report.is_empty(), touching, "{r} vs {g:?}: {report:?}");
            }
            // Link b may not touch the obstacle: the rule is per link.
            assert!(!c.is_valid_with(&[-3.0, 0.8 + 0.5 * TOLERANCE], &rule));
        }
    }
}

#[test]
fn touching_and_exempt_link_pairs() {
    for r in ROBOT_GEOMETRIES {
        let robot = sliders(r);
        let (a, b) = (
            robot.link_index("a").unwrap(),
            robot.link_index("b").unwrap(),
        );
        let c = Collider::new(robot, vec![], &[]).unwrap();
        assert_eq!(c.self_pair_count(), 1);
        let touching = c
            .contact_rule(&ContactSpec {
                touching: &[(b, a)],
                tolerance: TOLERANCE,
                ..ContactSpec::default()
            })
            .unwrap();
        assert_eq!(touching.pair_counts(), (0, 1));
        let exempt = c
            .contact_rule(&ContactSpec {
                exempt: &[(a, b)],
                ..ContactSpec::default()
            })
            .unwrap();
        assert_eq!(exempt.pair_counts(), (0, 0));
        // b's centre 0.2 ahead of a's: touching.
        let at = |depth: f64| [0.0, 0.2 - depth];
        assert!(!c.is_valid(&at(1e-4)), "{r}");
        assert!(c.is_valid_with(&at(0.0), &touching), "{r}");
        assert!(c.is_valid_with(&at(0.5 * TOLERANCE), &touching), "{r}");
        assert!(!c.is_valid_with(&at(2.0 * TOLERANCE), &touching), "{r}");
        let report = c.collisions_with(&at(2.0 * TOLERANCE), &touching).unwrap();
        assert_eq!(
            report,
            vec![Contact::SelfCollision {
                a: "a".into(),
                b: "b".into()
            }]
        );
        // Exempt: even one inside the other.
        assert!(c.is_valid_with(&at(0.2), &exempt), "{r}");
        assert!(c.collisions_with(&at(0.2), &exempt).unwrap().is_empty());
    }
}

#[test]
fn bad_rules_are_errors_and_foreign_rules_pass_nothing() {
    let robot = sliders(ROBOT_GEOMETRIES[0]);
    let a = robot.link_index("a").unwrap();
    let c = Collider::new(
        robot.clone(),
        vec![obstacle(OBSTACLE_GEOMETRIES[0], [1.0, 0.0, 0.0])],
        &[],
    )
    .unwrap();
    for tolerance in [-1e-3, f64::NAN, f64::INFINITY] {
        let e = c
            .contact_rule(&ContactSpec {
                tolerance,
                ..ContactSpec::default()
            })
            .unwrap_err();
        assert!(matches!(e, CollisionError::BadTolerance(_)), "{e}");
    }
    let e = c
        .contact_rule(&ContactSpec {
            touching: &[(a, 99)],
            ..ContactSpec::default()
        })
        .unwrap_err();
    assert_eq!(
        e,
        CollisionError::UnknownIndex {
            what: "link",
            index: 99
        }
    );
    let e = c
        .contact_rule(&ContactSpec {
            touching_obstacles: &[(a, 1)],
            ..ContactSpec::default()
        })
        .unwrap_err();
    assert!(e.to_string().contains("no obstacle with index 1"), "{e}");
    // A rule of a collider with other obstacles: every configuration is invalid under it.
    let other = Collider::new(robot, vec![], &[]).unwrap();
    let free = [-3.0, 3.0];
    assert!(c.is_valid(&free) && other.is_valid(&free));
    assert!(!c.is_valid_with(&free, other.strict_rule()));
    assert!(
        c.collisions_with(&free, other.strict_rule())
            .unwrap()
            .is_empty()
    );
}

#[test]
fn the_supports_of_a_rectangle_are_the_obstacles_within_the_tolerance() {
    // A table top at z = 0.2 over x, y in [-0.2, 0.2]; a post beside the table, 5 mm from
    // its edge; a shelf 1 cm above the top.
    let table = obstacle(
        Geometry::Box {
            half_extents: [0.2, 0.2, 0.1],
        },
        [0.0, 0.0, 0.1],
    );
    let post = obstacle(
        Geometry::Cylinder {
            radius: 0.05,
            half_length: 0.5,
        },
        [0.255, 0.0, 0.5],
    );
    let shelf = obstacle(
        Geometry::Box {
            half_extents: [0.1, 0.1, 0.01],
        },
        [0.0, 0.0, 0.22],
    );
    let c = Collider::new(sliders(ROBOT_GEOMETRIES[0]), vec![table, post, shelf], &[]).unwrap();
    let top = Rectangle {
        corner: [-0.1, -0.1, 0.2],
        edge1: [0.3, 0.0, 0.0],
        edge2: [0.0, 0.2, 0.0],
    };
    // The rectangle reaches x = 0.2: the post is 5 mm from it, the shelf 1 cm above it.
    assert_eq!(c.obstacles_near_rectangle(&top, 1e-3), vec![0]);
    assert_eq!(c.obstacles_near_rectangle(&top, 6e-3), vec![0, 1]);
    assert_eq!(c.obstacles_near_rectangle(&top, 0.02), vec![0, 1, 2]);
    let (lo, hi) = c.obstacle_bounds().unwrap();
    assert!((lo[2] - 0.0).abs() < 1e-12 && (hi[2] - 1.0).abs() < 1e-12);
    assert!((hi[0] - 0.305).abs() < 1e-12, "{hi:?}");
}

#[test]
fn exempt_pairs_are_left_out_of_the_fast_check_as_of_the_full_report() {
    // The arm at random among clutter: a rule exempting the first two link pairs seen in
    // self-collision is valid exactly where the strict report names no contact but
    // between those pairs' bodies.
    use rand::{Rng, SeedableRng};
    let arm = robot3d::shipped::load("arm7").unwrap().unwrap();
    let body = |n: &str| arm.rigid_root(arm.link_index(n).unwrap());
    let clutter = (0..6)
        .map(|i| {
            obstacle(
                OBSTACLE_GEOMETRIES[i % 4],
                [0.4, -0.3 + 0.12 * i as f64, 0.5],
            )
        })
        .collect();
    let c = Collider::new(arm.clone(), clutter, &[]).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let qs: Vec<Vec<f64>> = (0..2000)
        .map(|_| {
            arm.coordinates()
                .iter()
                .map(|k| rng.random_range(k.lower..=k.upper))
                .collect()
        })
        .collect();
    let self_contacts = |q: &[f64]| -> Vec<(usize, usize)> {
        let mut out: Vec<(usize, usize)> = c
            .collisions(q)
            .unwrap()
            .into_iter()
            .filter_map(|contact| match contact {
                Contact::SelfCollision { a, b } => {
                    let (x, y) = (body(&a), body(&b));
                    Some((x.min(y), x.max(y)))
                }
                Contact::Obstacle { .. } => None,
            })
            .collect();
        out.dedup();
        out
    };
    let mut exempt: Vec<(usize, usize)> = Vec::new();
    for q in &qs {
        for p in self_contacts(q) {
            if exempt.len() < 2 && !exempt.contains(&p) {
                exempt.push(p);
            }
        }
    }
    assert_eq!(exempt.len(), 2, "too few self-collisions: {exempt:?}");
    let rule = c
        .contact_rule(&ContactSpec {
            exempt: &exempt,
            ..ContactSpec::default()
        })
        .unwrap();
    assert!(!rule.is_strict());
    let mut exempted = 0;
    for q in &qs {
        let obstacles = c
            .collisions(q)
            .unwrap()
            .iter()
            .any(|x| matches!(x, Contact::Obstacle { .. }));
        let others = self_contacts(q).iter().any(|p| !exempt.contains(p));
        let under = c.is_valid_with(q, &rule);
        assert_eq!(under, !obstacles && !others, "{q:?}");
        assert_eq!(
            c.collisions_with(q, &rule).unwrap().is_empty(),
            under,
            "{q:?}"
        );
        if under && !c.is_valid(q) {
            exempted += 1;
        }
    }
    assert!(exempted > 0, "no configuration needed the exemption");
}
