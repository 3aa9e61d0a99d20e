//! Forward kinematics and Jacobians of the shipped robots and of a tree with every joint
//! kind: known reaches, forward kinematics against the plain product of every joint's
//! origin and motion, and analytic position and orientation rows against central finite
//! differences (constraint-manifold's `check_jacobian`) at random configurations.

use constraint_manifold::{Constraint, check_jacobian};
use proptest::prelude::*;
use robot3d::math::{Mat3, cross};
use robot3d::{Frames, JointKind, Robot, Transform, UnitQuaternions, shipped};

fn robot(name: &str) -> Robot {
    shipped::load(name).unwrap().unwrap()
}

/// A tree with every joint kind and two branches, with tilted origins.
fn every_kind() -> Robot {
    let text = r#"<robot name="kinds">
<link name="world"/><link name="body"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
<joint name="float" type="floating"><parent link="world"/><child link="body"/><origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.1"/></joint>
<joint name="rev" type="revolute"><parent link="body"/><child link="a"/><origin xyz="0 0.2 0.1" rpy="0.5 0 0.2"/>
  <axis xyz="0.3 0.4 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
<joint name="pris" type="prismatic"><parent link="a"/><child link="b"/><origin xyz="0.3 0 0" rpy="0 0.4 0"/>
  <axis xyz="1 1 0"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
<joint name="fix" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0 0 0.2" rpy="0.1 0.2 0.3"/></joint>
<joint name="cont" type="continuous"><parent link="body"/><child link="d"/><origin xyz="0 -0.2 0" rpy="0 0 1"/><axis xyz="0 1 0"/></joint>
</robot>"#;
    Robot::from_urdf_str(text, "kinds.urdf").unwrap()
}

fn fk(robot: &Robot, q: &[f64]) -> Frames {
    let mut f = Frames::new(robot);
    robot.forward_kinematics(q, &mut f).unwrap();
    f
}

/// What of a link a [`LinkQuantity`] measures.
#[derive(Clone, Copy)]
enum Quantity {
    /// The world position of a point on the link (3 rows).
    Position([f64; 3]),
    /// The nine entries of the link's world rotation (rows), whose Jacobian column j is
    /// [w_j]x R with w_j the orientation rows.
    Rotation,
}

/// A quantity of one link as a constraint, so that `check_jacobian` compares the analytic
/// Jacobian with finite differences.
struct LinkQuantity<'r> {
    robot: &'r Robot,
    link: usize,
    quantity: Quantity,
}

impl Constraint for LinkQuantity<'_> {
    fn ambient_dim(&self) -> usize {
        self.robot.dof()
    }
    fn codim(&self) -> usize {
        match self.quantity {
            Quantity::Position(_) => 3,
            Quantity::Rotation => 9,
        }
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        let f = fk(self.robot, q);
        let pose = f.link(self.link);
        match self.quantity {
            Quantity::Position(point) => out.copy_from_slice(&pose.transform_point(point)),
            Quantity::Rotation => {
                for (o, v) in out.iter_mut().zip(pose.rotation.0.iter().flatten()) {
                    *o = *v;
                }
            }
        }
    }
    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        let n = self.robot.dof();
        let f = fk(self.robot, q);
        let point = match self.quantity {
            Quantity::Position(point) => point,
            Quantity::Rotation => [0.0; 3],
        };
        let mut pos = vec![0.0; 3 * n];
        let mut rot = vec![0.0; 3 * n];
        self.robot
            .point_jacobian(q, &f, self.link, point, &mut pos, &mut rot)
            .unwrap();
        if let Quantity::Position(_) = self.quantity {
            out.copy_from_slice(&pos);
            return;
        }
        let r: Mat3 = f.link(self.link).rotation;
        for j in 0..n {
            let w = [rot[j], rot[n + j], rot[2 * n + j]];
            // d R / d q_j = [w]x R: column c of the derivative is w x (column c of R).
            for c in 0..3 {
                let d = cross(w, r.column(c));
                for row in 0..3 {
                    out[(row * 3 + c) * n + j] = d[row];
                }
            }
        }
    }
}

/// A configuration from unit samples: joints inside their limits (floating positions in
/// [-1, 1]), quaternions of norm 0.5 to 2 (FK normalises them).
fn configuration(robot: &Robot, u: &[f64]) -> Vec<f64> {
    let mut q: Vec<f64> = robot
        .coordinates()
        .iter()
        .zip(u)
        .map(|(c, &t)| {
            let (lo, hi) = if c.lower.is_finite() {
                (c.lower, c.upper)
            } else {
                (-1.0, 1.0)
            };
            lo + t * (hi - lo)
        })
        .collect();
    for s in robot.floating_starts() {
        let quat = &mut q[s + 3..s + 7];
        let n = quat.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-3);
        let target = 0.5 + 1.5 * u[s];
        quat.iter_mut().for_each(|v| *v *= target / n);
    }
    q
}

fn check_all_links(robot: &Robot, u: &[f64], point: [f64; 3]) -> Result<(), TestCaseError> {
    let q = configuration(robot, u);
    for link in 0..robot.links().len() {
        for (what, quantity) in [
            ("position", Quantity::Position(point)),
            ("orientation", Quantity::Rotation),
        ] {
            let constraint = LinkQuantity {
                robot,
                link,
                quantity,
            };
            let report = check_jacobian(&constraint, &q).unwrap();
            prop_assert!(
                report.within(1e-6),
                "{} {what} of {}: {report}",
                robot.name(),
                robot.links()[link].name
            );
        }
    }
    Ok(())
}

/// The link poses as the plain product parent * origin * motion(q) of every joint (3x3
/// products throughout, Rodrigues' formula for every rotation), to check the shortcuts of
/// `forward_kinematics` against.
fn plain_fk(robot: &Robot, q: &[f64]) -> Vec<Transform> {
    let mut poses = vec![robot.base(); robot.links().len()];
    for joint in robot.joints() {
        let i = joint.first_coordinate;
        let motion = match joint.kind {
            JointKind::Fixed => Transform::IDENTITY,
            JointKind::Revolute | JointKind::Continuous => Transform {
                rotation: Mat3::from_axis_cos_sin(joint.axis, q[i].cos(), q[i].sin()),
                translation: [0.0; 3],
            },
            JointKind::Prismatic => Transform {
                rotation: Mat3::IDENTITY,
                translation: joint.axis.map(|a| a * q[i]),
            },
            JointKind::Floating => Transform {
                rotation: Mat3::from_quaternion([q[i + 3], q[i + 4], q[i + 5], q[i + 6]]),
                translation: [q[i], q[i + 1], q[i + 2]],
            },
        };
        poses[joint.child] = poses[joint.parent].compose(&joint.origin).compose(&motion);
    }
    poses
}

fn fk_matches_plain_product(robot: &Robot, u: &[f64]) -> Result<(), TestCaseError> {
    let q = configuration(robot, u);
    let fast = fk(robot, &q);
    for (link, (a, b)) in fast.poses().iter().zip(plain_fk(robot, &q)).enumerate() {
        let entries = |t: &Transform| {
            t.rotation
                .0
                .iter()
                .flatten()
                .chain(&t.translation)
                .copied()
                .collect::<Vec<f64>>()
        };
        for (x, y) in entries(a).into_iter().zip(entries(&b)) {
            prop_assert!(
                (x - y).abs() <= 1e-12,
                "{} link {}: {x} vs {y}",
                robot.name(),
                robot.links()[link].name
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn forward_kinematics_is_the_plain_product(u in proptest::collection::vec(0.0f64..1.0, 30)) {
        for robot in [robot("arm7"), robot("dual-arm"), robot("monkey3d"), every_kind()] {
            fk_matches_plain_product(&robot, &u)?;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    #[test]
    fn arm7_jacobians_match_finite_differences(u in proptest::collection::vec(0.0f64..1.0, 7), p in proptest::array::uniform3(-0.2f64..0.2)) {
        check_all_links(&robot("arm7"), &u, p)?;
    }

    #[test]
    fn monkey3d_jacobians_match_finite_differences(u in proptest::collection::vec(0.0f64..1.0, 15), p in proptest::array::uniform3(-0.2f64..0.2)) {
        check_all_links(&robot("monkey3d"), &u, p)?;
    }

    #[test]
    fn every_kind_jacobians_match_finite_differences(u in proptest::collection::vec(0.0f64..1.0, 10), p in proptest::array::uniform3(-0.5f64..0.5)) {
        check_all_links(&every_kind(), &u, p)?;
    }

    #[test]
    fn unit_quaternion_rows_have_exact_jacobians(u in proptest::collection::vec(0.0f64..1.0, 15)) {
        let monkey = robot("monkey3d");
        let c = UnitQuaternions::new(&monkey);
        prop_assert_eq!(c.codim(), 1);
        let q = configuration(&monkey, &u);
        prop_assert!(check_jacobian(&c, &q).unwrap().within(1e-8));
    }
}

#[test]
fn dual_arm_jacobian_matches_finite_differences_once() {
    let dual = robot("dual-arm");
    let u: Vec<f64> = (0..14).map(|i| (i as f64 * 0.37).fract()).collect();
    check_all_links(&dual, &u, [0.05, -0.02, 0.1]).unwrap();
}

#[test]
fn arm7_zero_configuration_reach_and_layout() {
    let arm = robot("arm7");
    assert_eq!(
        (arm.dof(), arm.links().len(), arm.joints().len()),
        (7, 13, 12)
    );
    let mut f = Frames::new(&arm);
    arm.forward_kinematics(&[0.0; 7], &mut f).unwrap();
    let at_in = |f: &Frames, name: &str| f.link(arm.link_index(name).unwrap()).translation;
    let at = |name: &str| at_in(&f, name);
    // The Panda's published zero pose: flange at (0.088, 0, 0.926), pointing down.
    let close = |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9);
    assert!(
        close(at("flange"), [0.088, 0.0, 0.926]),
        "{:?}",
        at("flange")
    );
    assert!(
        close(at("link4"), [0.0825, 0.0, 0.649]),
        "{:?}",
        at("link4")
    );
    assert!(
        close(at("tcp"), [0.088, 0.0, 0.926 - 0.1034]),
        "{:?}",
        at("tcp")
    );
    let down = f.link(arm.link_index("tcp").unwrap()).rotation.column(2);
    assert!(close(down, [0.0, 0.0, -1.0]), "{down:?}");
    // Joint 1 turns the whole arm about the vertical.
    let mut q = [0.0; 7];
    q[0] = std::f64::consts::FRAC_PI_2;
    arm.forward_kinematics(&q, &mut f).unwrap();
    let flange = at_in(&f, "flange");
    assert!(close(flange, [0.0, 0.088, 0.926]), "{flange:?}");
    assert_eq!(arm.coordinates()[3].upper, -0.0698);
}

#[test]
fn dual_arm_and_monkey_layouts_and_reach() {
    let dual = robot("dual-arm");
    assert_eq!((dual.dof(), dual.links().len()), (14, 1 + 2 * 13));
    let mut f = Frames::new(&dual);
    dual.forward_kinematics(&[0.0; 14], &mut f).unwrap();
    let left = f.link(dual.link_index("left_flange").unwrap()).translation;
    let right = f.link(dual.link_index("right_flange").unwrap()).translation;
    assert!((left[1] - 0.35).abs() < 1e-9 && (right[1] + 0.35).abs() < 1e-9);
    assert!((left[2] - 1.526).abs() < 1e-9, "{left:?}");

    let monkey = robot("monkey3d");
    assert_eq!((monkey.dof(), monkey.floating_starts()), (15, vec![0]));
    let mut f = Frames::new(&monkey);
    let mut q = monkey.neutral();
    q[..3].copy_from_slice(&[1.0, 2.0, 3.0]);
    monkey.forward_kinematics(&q, &mut f).unwrap();
    let grip = f.link(monkey.link_index("left_grip").unwrap()).translation;
    // Shoulder 0.18, upper arm and forearm 0.35 each, grip 0.08 out along +y.
    assert!(
        (grip[0] - 1.0).abs() < 1e-9
            && (grip[1] - (2.0 + 0.96)).abs() < 1e-9
            && (grip[2] - 3.0).abs() < 1e-9,
        "{grip:?}"
    );
    // A quaternion of norm 2 is the same pose as its unit version.
    let mut q2 = q.clone();
    q2[3] = 2.0;
    let mut f2 = Frames::new(&monkey);
    monkey.forward_kinematics(&q2, &mut f2).unwrap();
    assert_eq!(f.poses(), f2.poses());
}

#[test]
fn wrong_lengths_are_errors_not_panics() {
    let arm = robot("arm7");
    let mut f = Frames::new(&arm);
    assert!(arm.forward_kinematics(&[0.0; 6], &mut f).is_err());
    let mut other = Frames::new(&robot("monkey3d"));
    assert!(arm.forward_kinematics(&[0.0; 7], &mut other).is_err());
    arm.forward_kinematics(&[0.0; 7], &mut f).unwrap();
    let (mut a, mut b) = (vec![0.0; 21], vec![0.0; 21]);
    assert!(
        arm.point_jacobian(&[0.0; 7], &f, 99, [0.0; 3], &mut a, &mut b)
            .is_err()
    );
    assert!(
        arm.point_jacobian(&[0.0; 7], &f, 1, [0.0; 3], &mut a[..20], &mut b)
            .is_err()
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    /// The point-on-segment family: rows and co-parameter against finite differences, with
    /// and without the perpendicular-axis row.
    #[test]
    fn point_on_segment_jacobians_match_finite_differences(u in proptest::collection::vec(0.0f64..1.0, 7), ends in proptest::array::uniform6(-1.0f64..1.0), perpendicular: bool) {
        use robot3d::families::PointOnSegment;
        let arm = robot("arm7");
        let q = configuration(&arm, &u);
        let tcp = arm.link_index("tcp").unwrap();
        let a = [ends[0], ends[1], ends[2]];
        let b = [ends[3] + 2.0, ends[4], ends[5]];
        let axis = perpendicular.then_some([0.0, 1.0, 0.0]);
        let family = PointOnSegment::new(&arm, tcp, [0.0, 0.0, 0.01], (a, b), axis).unwrap();
        prop_assert_eq!(family.codim(), 2 + usize::from(perpendicular));
        let report = check_jacobian(&family, &q).unwrap();
        prop_assert!(report.within(1e-6), "{}", report);
        struct Theta<'f, 'r>(&'f PointOnSegment<'r>, usize);
        impl Constraint for Theta<'_, '_> {
            fn ambient_dim(&self) -> usize { self.1 }
            fn codim(&self) -> usize { 1 }
            fn function(&self, q: &[f64], out: &mut [f64]) { out[0] = self.0.coparameter(q); }
            fn jacobian(&self, q: &[f64], out: &mut [f64]) { self.0.coparameter_jacobian(q, out); }
        }
        let report = check_jacobian(&Theta(&family, 7), &q).unwrap();
        prop_assert!(report.within(1e-6), "{}", report);
    }
}

#[test]
fn point_on_segment_is_zero_on_the_segment() {
    use robot3d::families::PointOnSegment;
    let arm = robot("arm7");
    let tcp = arm.link_index("tcp").unwrap();
    let mut f = Frames::new(&arm);
    let q = [0.3, -0.5, 0.2, -2.0, 0.1, 1.6, 0.7];
    arm.forward_kinematics(&q, &mut f).unwrap();
    let p = f.link(tcp).translation;
    let a = [p[0] - 0.25, p[1] - 0.1, p[2]];
    let b = [p[0] + 0.75, p[1] + 0.3, p[2]];
    let family = PointOnSegment::new(&arm, tcp, [0.0; 3], (a, b), None).unwrap();
    let mut out = [1.0; 2];
    family.function(&q, &mut out);
    assert!(out.iter().all(|v| v.abs() < 1e-12), "{out:?}");
    assert!((family.coparameter(&q) - 0.25).abs() < 1e-12);
    assert!(PointOnSegment::new(&arm, tcp, [0.0; 3], (a, a), None).is_err());
    assert!(PointOnSegment::new(&arm, 99, [0.0; 3], (a, b), None).is_err());
}

#[test]
fn revolute_and_continuous_joints_are_angles_of_their_kind() {
    use constraint_manifold::{Bounds, CoordinateKind as K};
    let r = every_kind();
    // float (x y z qw qx qy qz), rev, pris, cont.
    let mut want = vec![K::Linear; 7];
    want.extend([K::Revolute, K::Linear, K::Continuous]);
    assert_eq!(r.coordinate_kinds(), want);
    let arm = robot("arm7");
    assert!(arm.coordinate_kinds().iter().all(|k| *k == K::Revolute));
    // The continuous joint's coordinate spans one turn, as a continuous box needs.
    let lower: Vec<f64> = r.coordinates().iter().map(|c| c.lower.max(-9.0)).collect();
    let upper: Vec<f64> = r.coordinates().iter().map(|c| c.upper.min(9.0)).collect();
    let b = Bounds::new(lower, upper)
        .unwrap()
        .with_kinds(r.coordinate_kinds());
    assert!(b.is_ok(), "{b:?}");
}
