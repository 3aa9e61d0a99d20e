//! Every URDF loading error, from small hand-written documents: the right variant, naming
//! the file, the line and the element; and mutated shipped files never panic.

use proptest::prelude::*;
use robot3d::{JointKind, Robot, UrdfError, shipped};

fn load(text: &str) -> Result<Robot, UrdfError> {
    Robot::from_urdf_str(text, "test.urdf")
}

/// A robot document around `body`.
fn doc(body: &str) -> String {
    format!("<robot name=\"t\">\n{body}\n</robot>\n")
}

fn revolute(name: &str, parent: &str, child: &str) -> String {
    format!(
        "<joint name=\"{name}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
         <axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
    )
}

#[test]
fn every_joint_kind_limits_origin_and_axis_load() {
    let text = doc(
        r#"<link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="e"/>
<joint name="float" type="floating"><parent link="base"/><child link="a"/></joint>
<joint name="rev" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.5" rpy="0.1 0.2 0.3"/>
  <axis xyz="0 0 2"/><limit lower="-1.5" upper="2" effort="1" velocity="1"/></joint>
<joint name="cont" type="continuous"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/></joint>
<joint name="pris" type="prismatic"><parent link="c"/><child link="d"/><axis xyz="0 1 0"/>
  <limit lower="0" upper="0.3" effort="1" velocity="1"/></joint>
<joint name="fix" type="fixed"><parent link="d"/><child link="e"/><origin xyz="1 0 0"/></joint>"#,
    );
    let robot = load(&text).unwrap();
    let kinds: Vec<JointKind> = robot.joints().iter().map(|j| j.kind).collect();
    use JointKind::*;
    assert_eq!(kinds, [Floating, Revolute, Continuous, Prismatic, Fixed]);
    assert_eq!(robot.dof(), 7 + 3);
    let rev = &robot.joints()[robot.joint_index("rev").unwrap()];
    assert_eq!(rev.axis, [0.0, 0.0, 1.0]);
    assert_eq!(rev.limits, (-1.5, 2.0));
    assert_eq!(rev.origin.translation, [0.0, 0.0, 0.5]);
    let names: Vec<&str> = robot
        .coordinates()
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    assert_eq!(
        names,
        [
            "float.x", "float.y", "float.z", "float.qw", "float.qx", "float.qy", "float.qz", "rev",
            "cont", "pris"
        ]
    );
    assert_eq!(robot.coordinates()[9].upper, 0.3);
    assert_eq!(robot.floating_starts(), [0]);
}

#[test]
fn links_are_ordered_root_first_whatever_the_file_order() {
    let text = doc(&format!(
        "<link name=\"tip\"/><link name=\"mid\"/><link name=\"root\"/>{}{}",
        revolute("j2", "mid", "tip"),
        revolute("j1", "root", "mid")
    ));
    let robot = load(&text).unwrap();
    let names: Vec<&str> = robot.links().iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["root", "mid", "tip"]);
    assert_eq!(robot.coordinates()[0].name, "j1");
}

#[test]
fn missing_parent_link_names_joint_and_link() {
    let text = doc(&format!(
        "<link name=\"a\"/>\n{}",
        revolute("j1", "ghost", "a")
    ));
    let err = load(&text).unwrap_err();
    assert!(
        matches!(&err, UrdfError::MissingLink { joint, role: "parent", link, line: 3, .. } if joint == "j1" && link == "ghost"),
        "{err:?}"
    );
    assert!(
        err.to_string().starts_with("test.urdf:3: joint \"j1\""),
        "{err}"
    );
}

#[test]
fn joint_cycle_lists_its_joints() {
    let text = doc(&format!(
        "<link name=\"root\"/><link name=\"a\"/><link name=\"b\"/>\n{}\n{}\n{}",
        revolute("ja", "b", "a"),
        revolute("jb", "a", "b"),
        "<link name=\"c\"/>"
    ));
    // root and c have no parents: two roots are reported before the cycle is reached.
    assert!(matches!(
        load(&text).unwrap_err(),
        UrdfError::MultipleRoots { .. }
    ));
    let text = doc(&format!(
        "<link name=\"root\"/><link name=\"a\"/><link name=\"b\"/>\n{}\n{}",
        revolute("ja", "b", "a"),
        revolute("jb", "a", "b")
    ));
    let err = load(&text).unwrap_err();
    let UrdfError::JointCycle { joints, .. } = &err else {
        panic!("{err:?}")
    };
    let mut sorted = joints.clone();
    sorted.sort();
    assert_eq!(sorted, ["ja", "jb"]);
    assert!(err.to_string().contains("form a cycle"), "{err}");
}

#[test]
fn a_cycle_through_every_link_is_found() {
    let text = doc(&format!(
        "<link name=\"a\"/><link name=\"b\"/>{}{}",
        revolute("ja", "b", "a"),
        revolute("jb", "a", "b")
    ));
    assert!(matches!(
        load(&text).unwrap_err(),
        UrdfError::JointCycle { .. }
    ));
}

#[test]
fn unknown_and_unsupported_joint_types() {
    let text = doc(
        "<link name=\"a\"/><link name=\"b\"/>\n<joint name=\"j\" type=\"ball\"><parent link=\"a\"/><child link=\"b\"/></joint>",
    );
    let err = load(&text).unwrap_err();
    assert!(
        matches!(&err, UrdfError::UnknownJointType { kind, line: 3, .. } if kind == "ball"),
        "{err:?}"
    );
    assert!(err.to_string().contains("joint \"j\""));
    let text = doc(
        "<link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"planar\"><parent link=\"a\"/><child link=\"b\"/></joint>",
    );
    assert!(matches!(
        load(&text).unwrap_err(),
        UrdfError::UnsupportedJointType { .. }
    ));
}

#[test]
fn missing_and_existing_mesh_files_name_the_link() {
    let text = doc(
        "<link name=\"base\">\n<collision><geometry><mesh filename=\"meshes/nowhere.stl\"/></geometry></collision></link>",
    );
    let err = load(&text).unwrap_err();
    assert!(
        matches!(&err, UrdfError::MissingMesh { link, .. } if link == "base"),
        "{err:?}"
    );
    assert!(err.to_string().contains("nowhere.stl"), "{err}");
    // A mesh that exists is rejected as unsupported (this test file itself stands in for it).
    let here = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/urdf_errors.rs");
    let text = doc(&format!(
        "<link name=\"base\"><collision><geometry><mesh filename=\"{here}\"/></geometry></collision></link>"
    ));
    let err = Robot::from_urdf_str(&text, "/elsewhere/t.urdf").unwrap_err();
    assert!(
        matches!(&err, UrdfError::UnsupportedMesh { link, .. } if link == "base"),
        "{err:?}"
    );
}

#[test]
fn non_finite_and_malformed_numbers_are_located() {
    for bad in ["0 nan 0", "0 inf 0", "0 0", "0 x 0 0"] {
        let text = doc(&format!(
            "<link name=\"a\"/><link name=\"b\"/>\n<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>\n<origin xyz=\"{bad}\"/></joint>"
        ));
        let err = load(&text).unwrap_err();
        assert!(
            matches!(&err, UrdfError::BadNumber { line: 4, attribute, element, .. } if attribute == "xyz" && element == "joint \"j\" <origin>"),
            "{bad}: {err:?}"
        );
    }
    let text = doc(
        "<link name=\"a\"><collision><geometry><sphere radius=\"-inf\"/></geometry></collision></link>",
    );
    assert!(matches!(
        load(&text).unwrap_err(),
        UrdfError::BadNumber { .. }
    ));
}

#[test]
fn multiple_roots_are_listed() {
    let err = load(&doc("<link name=\"a\"/><link name=\"b\"/>")).unwrap_err();
    assert!(
        matches!(&err, UrdfError::MultipleRoots { roots, .. } if roots == &["a", "b"]),
        "{err:?}"
    );
}

#[test]
fn tree_shape_errors() {
    let two_parents = doc(&format!(
        "<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>{}{}",
        revolute("j1", "a", "c"),
        revolute("j2", "b", "c")
    ));
    assert!(
        matches!(load(&two_parents).unwrap_err(), UrdfError::TwoParents { joint, other, .. } if joint == "j2" && other == "j1")
    );
    let dup = doc("<link name=\"a\"/>\n<link name=\"a\"/>");
    assert!(matches!(
        load(&dup).unwrap_err(),
        UrdfError::DuplicateName {
            what: "link",
            line: 3,
            ..
        }
    ));
    assert!(matches!(
        load("<robot name=\"t\"></robot>").unwrap_err(),
        UrdfError::NoLinks { .. }
    ));
    let missing_child = doc(&format!(
        "<link name=\"a\"/>{}",
        revolute("j", "a", "ghost")
    ));
    assert!(matches!(
        load(&missing_child).unwrap_err(),
        UrdfError::MissingLink { role: "child", .. }
    ));
}

#[test]
fn joint_detail_errors() {
    let joint = |inner: &str| {
        doc(&format!(
            "<link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>{inner}</joint>"
        ))
    };
    assert!(matches!(
        load(&joint("<axis xyz=\"0 0 1\"/>")).unwrap_err(),
        UrdfError::MissingLimit { .. }
    ));
    let limit = "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>";
    assert!(matches!(
        load(&joint(limit)).unwrap_err(),
        UrdfError::BadLimit { .. }
    ));
    let zero = "<axis xyz=\"0 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
    assert!(matches!(
        load(&joint(zero)).unwrap_err(),
        UrdfError::ZeroAxis { .. }
    ));
    let bad_box = doc(
        "<link name=\"a\"><collision><geometry><box size=\"1 0 1\"/></geometry></collision></link>",
    );
    assert!(
        matches!(load(&bad_box).unwrap_err(), UrdfError::BadGeometry { link, .. } if link == "a")
    );
}

#[test]
fn xml_and_io_errors() {
    let err = load("<robot name=\"t\">\n<link name=\"a\">\n</robot>").unwrap_err();
    assert!(matches!(err, UrdfError::Xml { line: 3, .. }), "{err:?}");
    let err = Robot::from_urdf_file("/no/such/robot.urdf").unwrap_err();
    assert!(matches!(err, UrdfError::Io { .. }));
    assert!(err.to_string().contains("/no/such/robot.urdf"));
    // A document urdf-rs rejects (a link without a name).
    assert!(matches!(
        load(&doc("<link/>")).unwrap_err(),
        UrdfError::Parse { .. }
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    /// Deleting or replacing a span of a shipped URDF gives a robot or an error, never a
    /// panic.
    #[test]
    fn mutated_shipped_urdfs_never_panic(robot in 0usize..3, at in 0.0f64..1.0, len in 0usize..40, with in "[ a-z0-9\"<>/=.-]{0,6}") {
        let name = shipped::names().nth(robot).unwrap();
        let text = shipped::urdf(name).unwrap();
        let start = ((text.len() as f64 * at) as usize).min(text.len());
        let end = (start + len).min(text.len());
        if text.is_char_boundary(start) && text.is_char_boundary(end) {
            let mutated = format!("{}{}{}", &text[..start], with, &text[end..]);
            let _ = Robot::from_urdf_str(&mutated, "mutated.urdf");
        }
    }
}
