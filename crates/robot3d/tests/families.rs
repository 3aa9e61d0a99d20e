//! The 3-D mode families against finite differences and their defining properties: the
//! frame-in-box map (every link of the floating monkey and the arm), and the owned
//! (`Arc<Robot>`) point-on-segment family with its co-parameter map as a constraint.

use constraint_manifold::{Constraint, check_jacobian};
use proptest::prelude::*;
use robot3d::families::{FrameInBox, PointOnSegmentOf};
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
            let report = check_jacobian(&family, &q).unwrap();
            prop_assert!(report.within(1e-6), "link {}: {}", link, report);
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
        let report = check_jacobian(&family, &q).unwrap();
        prop_assert!(report.within(1e-6), "{}", report);
        let map = family.position_map();
        prop_assert_eq!(map.codim(), 1);
        let report = check_jacobian(&map, &q).unwrap();
        prop_assert!(report.within(1e-6), "{}", report);
        let mut theta = [0.0];
        map.function(&q, &mut theta);
        prop_assert_eq!(theta[0], family.coparameter(&q));
    }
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
