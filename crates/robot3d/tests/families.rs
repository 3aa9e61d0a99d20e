//! The 3-D mode families against finite differences and their defining properties: the
//! frame-in-box map (every link of the floating monkey), the owned (`Arc<Robot>`)
//! point-on-segment family with its co-parameter map as a constraint, an object resting on
//! a rectangle and an object held (rows and co-parameter maps).

use constraint_manifold::{Constraint, check_jacobian};
use proptest::prelude::*;
use robot3d::families::{
    Coparameters, FrameInBox, Grip, ObjectHeld, ObjectOnRectangle, PointOnSegmentOf, Rectangle,
    RestingFrame,
};
use robot3d::{Frames, Robot, shipped};
use std::sync::Arc;

fn robot(name: &str) -> Robot {
    shipped::load(name).unwrap().unwrap()
}

/// A configuration of `robot` from `u` in [0, 1)^dof: inside the joint limits, floating
/// positions in [-1, 1], quaternions of any norm in (0.5, 1.5) (forward kinematics
/// normalises them, so the Jacobians must hold off the unit sphere too).
fn configuration(robot: &Robot, u: &[f64]) -> Vec<f64> {
    let quaternion_w: Vec<usize> = robot.floating_starts().iter().map(|s| s + 3).collect();
    robot
        .coordinates()
        .iter()
        .zip(u)
        .enumerate()
        .map(|(i, (c, &u))| {
            let (lo, hi) = if c.lower.is_finite() {
                (c.lower, c.upper)
            } else {
                (-1.0, 1.0)
            };
            let v = lo + (hi - lo) * (0.05 + 0.9 * u);
            // Keep every quaternion away from zero.
            if quaternion_w.contains(&i) {
                v.abs() + 0.6
            } else {
                v
            }
        })
        .collect()
}

/// Fails the case unless `c`'s Jacobian at `q` matches central differences; `what` names
/// the constraint in the message.
fn jacobian_holds(c: &impl Constraint, q: &[f64], what: &str) -> Result<(), TestCaseError> {
    let report = check_jacobian(c, q).unwrap();
    prop_assert!(report.within(1e-6), "{}: {}", what, report);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    /// The frame-in-box map of every link of the monkey (floating base) against central
    /// differences, with a point off the link origin.
    #[test]
    fn frame_in_box_jacobian_matches_finite_differences(u in proptest::collection::vec(0.0f64..1.0, 15), point in proptest::array::uniform3(-0.2f64..0.2), corner in proptest::array::uniform3(-1.0f64..1.0)) {
        let monkey = robot("monkey3d");
        let q = configuration(&monkey, &u);
        let max = [corner[0] + 0.5, corner[1] + 1.0, corner[2] + 2.0];
        for link in 0..monkey.links().len() {
            let family = FrameInBox::new(&monkey, link, point, (corner, max)).unwrap();
            prop_assert_eq!(family.codim(), 3);
            jacobian_holds(&family, &q, &format!("link {link}"))?;
        }
    }

    /// The owned point-on-segment family and its co-parameter map as a constraint.
    #[test]
    fn owned_point_on_segment_and_its_map_match_finite_differences(u in proptest::collection::vec(0.0f64..1.0, 15), ends in proptest::array::uniform6(-1.0f64..1.0)) {
        let monkey = Arc::new(robot("monkey3d"));
        let q = configuration(&monkey, &u);
        let grip = monkey.link_index("left_grip").unwrap();
        let a = [ends[0], ends[1], ends[2]];
        let b = [ends[3] + 2.0, ends[4], ends[5]];
        let family = PointOnSegmentOf::new(monkey.clone(), grip, [0.0; 3], (a, b), Some([1.0, 0.0, 0.0])).unwrap();
        jacobian_holds(&family, &q, "rows")?;
        let map = family.coparameter_map();
        prop_assert_eq!(map.codim(), 1);
        jacobian_holds(&map, &q, "map")?;
        let mut theta = [0.0];
        map.function(&q, &mut theta);
        prop_assert_eq!(theta[0], family.coparameter(&q));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    /// Resting on a (tilted) rectangle: rows and map against central differences, for the
    /// floating body of the monkey and for its hand.
    #[test]
    fn on_rectangle_jacobians_match_finite_differences(u in proptest::collection::vec(0.0f64..1.0, 15), tilt in -0.5f64..0.5, point in proptest::array::uniform3(-0.2f64..0.2)) {
        let monkey = robot("monkey3d");
        let q = configuration(&monkey, &u);
        let rectangle = Rectangle {
            corner: [-1.0, -0.5, 0.2],
            edge1: [2.0 * tilt.cos(), 0.0, 2.0 * tilt.sin()],
            edge2: [0.0, 1.5, 0.0],
        };
        let frame = RestingFrame { point, up: [0.0, 0.0, 1.0], forward: [1.0, 0.0, 0.0] };
        for link in ["body", "left_hand"] {
            let link = monkey.link_index(link).unwrap();
            let family = ObjectOnRectangle::new(&monkey, link, frame, rectangle, 0.1).unwrap();
            jacobian_holds(&family, &q, "rows")?;
            jacobian_holds(&family.coparameter_map(), &q, "map")?;
        }
    }

    /// Held: the hand of one arm holding the other arm's hand as the object (both move, so
    /// every term of the relative Jacobian is exercised), rows and map.
    #[test]
    fn held_jacobians_match_finite_differences(u in proptest::collection::vec(0.0f64..1.0, 15), ends in proptest::array::uniform6(-0.3f64..0.3)) {
        let monkey = robot("monkey3d");
        let q = configuration(&monkey, &u);
        let grip = Grip {
            link: monkey.link_index("left_grip").unwrap(),
            point: [0.0, 0.02, 0.0],
            axis: [1.0, 0.0, 0.0],
            reference: [0.0, 0.0, 1.0],
        };
        let object = monkey.link_index("right_hand").unwrap();
        let a = [ends[0], ends[1], ends[2]];
        let b = [ends[3] + 1.0, ends[4], ends[5]];
        let family = ObjectHeld::new(&monkey, grip, object, (a, b)).unwrap();
        prop_assert_eq!(family.codim(), 4);
        jacobian_holds(&family, &q, "rows")?;
        jacobian_holds(&family.coparameter_map(), &q, "map")?;
    }
}

#[test]
fn on_rectangle_rows_vanish_for_an_upright_object_at_its_height() {
    let monkey = robot("monkey3d");
    let body = monkey.link_index("body").unwrap();
    let rectangle = Rectangle {
        corner: [0.0, 0.0, 0.5],
        edge1: [2.0, 0.0, 0.0],
        edge2: [0.0, 1.0, 0.0],
    };
    let frame = RestingFrame {
        point: [0.0, 0.0, -0.3],
        up: [0.0, 0.0, 1.0],
        forward: [1.0, 0.0, 0.0],
    };
    let family = ObjectOnRectangle::new(&monkey, body, frame, rectangle, 0.0).unwrap();
    let mut q = monkey.neutral();
    // Body at (0.5, 0.25, 0.8), yawed by +90 degrees: its base point is on the table.
    let h = std::f64::consts::FRAC_1_SQRT_2;
    q[..7].copy_from_slice(&[0.5, 0.25, 0.8, h, 0.0, 0.0, h]);
    let mut rows = [1.0; 3];
    family.function(&q, &mut rows);
    assert!(rows.iter().all(|v| v.abs() < 1e-12), "{rows:?}");
    let mut theta = [0.0; 3];
    family.coparameter_map().function(&q, &mut theta);
    assert!(
        (theta[0] - 0.25).abs() < 1e-12 && (theta[1] - 0.25).abs() < 1e-12,
        "{theta:?}"
    );
    assert!(
        (theta[2] - 0.75).abs() < 1e-12,
        "yaw +90 degrees: {theta:?}"
    );
    // Tilted, the rows see it.
    q[3..7].copy_from_slice(&[0.98, 0.2, 0.0, 0.0]);
    family.function(&q, &mut rows);
    assert!(rows[2].abs() > 0.1, "{rows:?}");
    let skew = Rectangle {
        edge2: [1.0, 1.0, 0.0],
        ..rectangle
    };
    assert!(ObjectOnRectangle::new(&monkey, body, frame, skew, 0.0).is_err());
}

#[test]
fn held_rows_vanish_with_the_hand_on_the_grasp_axis() {
    let monkey = robot("monkey3d");
    let grip_link = monkey.link_index("left_grip").unwrap();
    let object = monkey.link_index("right_grip").unwrap();
    let q = monkey.neutral();
    let mut frames = Frames::new(&monkey);
    monkey.forward_kinematics(&q, &mut frames).unwrap();
    // At the neutral pose both grips lie on the y axis with the same orientation; in the
    // object's frame the left grip is at (0, 1.92, 0): a grasp segment along y through it.
    let p = frames
        .link(object)
        .inverse()
        .transform_point(frames.link(grip_link).translation);
    assert!(
        (p[1] - 1.92).abs() < 1e-12 && p[0].abs() < 1e-12 && p[2].abs() < 1e-12,
        "{p:?}"
    );
    let grip = Grip {
        link: grip_link,
        point: [0.0; 3],
        axis: [0.0, 1.0, 0.0],
        reference: [0.0, 0.0, 1.0],
    };
    let family =
        ObjectHeld::new(&monkey, grip, object, ([0.0, 1.0, 0.0], [0.0, 3.0, 0.0])).unwrap();
    let mut rows = [1.0; 4];
    family.function(&q, &mut rows);
    assert!(rows.iter().all(|v| v.abs() < 1e-12), "{rows:?}");
    let mut theta = [0.0; 2];
    family.coparameter_map().function(&q, &mut theta);
    assert!((theta[0] - 0.46).abs() < 1e-12, "{theta:?}");
    assert!(
        ObjectHeld::new(
            &monkey,
            Grip {
                link: object,
                ..grip
            },
            object,
            ([0.0; 3], [1.0; 3])
        )
        .is_err()
    );
    let skewed = Grip {
        reference: [0.0, 1.0, 1.0],
        ..grip
    };
    assert!(ObjectHeld::new(&monkey, skewed, object, ([0.0; 3], [1.0; 3])).is_err());
}

#[test]
fn frame_in_box_is_the_normalised_position() {
    let monkey = robot("monkey3d");
    let body = monkey.link_index("body").unwrap();
    let mut q = monkey.neutral();
    q[..3].copy_from_slice(&[0.5, 1.0, -1.0]);
    let family =
        FrameInBox::new(&monkey, body, [0.0; 3], ([0.0, 0.0, -2.0], [2.0, 4.0, 2.0])).unwrap();
    let mut theta = [0.0; 3];
    family.function(&q, &mut theta);
    assert_eq!(theta, [0.25, 0.25, 0.25]);
    // Outside the box the map leaves [0, 1].
    q[0] = 3.0;
    family.function(&q, &mut theta);
    assert_eq!(theta[0], 1.5);
    // The grip of the left arm at the neutral pose: 0.96 m along +y from the body.
    let grip = monkey.link_index("left_grip").unwrap();
    let mut frames = Frames::new(&monkey);
    monkey
        .forward_kinematics(&monkey.neutral(), &mut frames)
        .unwrap();
    let p = frames.link(grip).translation;
    let at_grip = FrameInBox::new(
        &monkey,
        grip,
        [0.0; 3],
        ([-1.0, 0.0, -1.0], [1.0, 1.92, 1.0]),
    )
    .unwrap();
    at_grip.function(&monkey.neutral(), &mut theta);
    assert!(
        (theta[1] - p[1] / 1.92).abs() < 1e-12 && (theta[1] - 0.5).abs() < 1e-12,
        "{theta:?}"
    );
    assert_eq!(family.bounds(), ([0.0, 0.0, -2.0], [2.0, 4.0, 2.0]));
    let thin = FrameInBox::new(&monkey, body, [0.0; 3], ([0.0; 3], [1.0, 0.0, 1.0]));
    assert!(thin.is_err());
    assert!(FrameInBox::new(&monkey, 99, [0.0; 3], ([0.0; 3], [1.0; 3])).is_err());
    let nan = FrameInBox::new(&monkey, body, [f64::NAN, 0.0, 0.0], ([0.0; 3], [1.0; 3]));
    assert!(nan.is_err());
}
