//! Every URDF loading error, from small hand-written documents: the right variant, naming
//! the file, the line and the element; and mutated shipped files never panic.

use proptest::prelude::*;
use robot3d::{JointKind, RangeLimit, Robot, UrdfError, shipped};

fn load(text: &str) -> Result<Robot, UrdfError> {
    Robot::from_urdf_str(text, "test.urdf")
}

/// Asserts that `text` is refused with an error matching the pattern; returns the error.
macro_rules! refused {
    ($text:expr, $pattern:pat $(if $guard:expr)?) => {{
        let err = load(&$text).unwrap_err();
        assert!(matches!(&err, $pattern $(if $guard)?), "{err:?}");
        err
    }};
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

/// A robot document of the named links (on one line) joined by revolute joints
/// (name, parent, child), each joint on a line of its own after the links.
fn tree(links: &[&str], joints: &[(&str, &str, &str)]) -> String {
    let links: String = links
        .iter()
        .map(|l| format!("<link name=\"{l}\"/>"))
        .collect();
    let joints: String = joints
        .iter()
        .map(|&(name, parent, child)| format!("\n{}", revolute(name, parent, child)))
        .collect();
    doc(&format!("{links}{joints}"))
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
    let text = tree(
        &["tip", "mid", "root"],
        &[("j2", "mid", "tip"), ("j1", "root", "mid")],
    );
    let robot = load(&text).unwrap();
    let names: Vec<&str> = robot.links().iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["root", "mid", "tip"]);
    assert_eq!(robot.coordinates()[0].name, "j1");
}

#[test]
fn missing_parent_link_names_joint_and_link() {
    let text = tree(&["a"], &[("j1", "ghost", "a")]);
    let err = refused!(text, UrdfError::MissingLink { joint, role: "parent", link, line: 3, .. } if joint == "j1" && link == "ghost");
    assert!(
        err.to_string().starts_with("test.urdf:3: joint \"j1\""),
        "{err}"
    );
}

#[test]
fn joint_cycle_lists_its_joints() {
    let cycle = [("ja", "b", "a"), ("jb", "a", "b")];
    let text = tree(&["root", "a", "b", "c"], &cycle);
    // root and c have no parents: two roots are reported before the cycle is reached.
    refused!(text, UrdfError::MultipleRoots { .. });
    let text = tree(&["root", "a", "b"], &cycle);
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
    let text = tree(&["a", "b"], &[("ja", "b", "a"), ("jb", "a", "b")]);
    refused!(text, UrdfError::JointCycle { .. });
}

#[test]
fn unknown_and_unsupported_joint_types() {
    let text = doc(
        "<link name=\"a\"/><link name=\"b\"/>\n<joint name=\"j\" type=\"ball\"><parent link=\"a\"/><child link=\"b\"/></joint>",
    );
    let err = refused!(text, UrdfError::UnknownJointType { kind, line: 3, .. } if kind == "ball");
    assert!(err.to_string().contains("joint \"j\""));
    let text = doc(
        "<link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"planar\"><parent link=\"a\"/><child link=\"b\"/></joint>",
    );
    refused!(text, UrdfError::UnsupportedJointType { .. });
}

#[test]
fn missing_and_existing_mesh_files_name_the_link() {
    let text = doc(
        "<link name=\"base\">\n<collision><geometry><mesh filename=\"meshes/nowhere.stl\"/></geometry></collision></link>",
    );
    let err = refused!(text, UrdfError::MissingMesh { link, .. } if link == "base");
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
        refused!(text, UrdfError::BadNumber { line: 4, attribute, element, .. } if attribute == "xyz" && element == "joint \"j\" <origin>");
    }
    let text = doc(
        "<link name=\"a\"><collision><geometry><sphere radius=\"-inf\"/></geometry></collision></link>",
    );
    refused!(text, UrdfError::BadNumber { .. });
}

#[test]
fn multiple_roots_are_listed() {
    refused!(doc("<link name=\"a\"/><link name=\"b\"/>"), UrdfError::MultipleRoots { roots, .. } if roots == &["a", "b"]);
}

#[test]
fn tree_shape_errors() {
    let two_parents = tree(&["a", "b", "c"], &[("j1", "a", "c"), ("j2", "b", "c")]);
    refused!(two_parents, UrdfError::TwoParents { joint, other, .. } if joint == "j2" && other == "j1");
    let dup = doc("<link name=\"a\"/>\n<link name=\"a\"/>");
    refused!(
        dup,
        UrdfError::DuplicateName {
            what: "link",
            line: 3,
            ..
        }
    );
    refused!("<robot name=\"t\"></robot>", UrdfError::NoLinks { .. });
    let missing_child = tree(&["a"], &[("j", "a", "ghost")]);
    refused!(missing_child, UrdfError::MissingLink { role: "child", .. });
}

#[test]
fn joint_detail_errors() {
    let joint = |inner: &str| {
        doc(&format!(
            "<link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>{inner}</joint>"
        ))
    };
    refused!(
        joint("<axis xyz=\"0 0 1\"/>"),
        UrdfError::MissingLimit { .. }
    );
    let limit = "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>";
    refused!(joint(limit), UrdfError::BadLimit { .. });
    let zero = "<axis xyz=\"0 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
    refused!(joint(zero), UrdfError::ZeroAxis { .. });
    let bad_box = doc(
        "<link name=\"a\"><collision><geometry><box size=\"1 0 1\"/></geometry></collision></link>",
    );
    refused!(bad_box, UrdfError::BadGeometry { link, .. } if link == "a");
}

#[test]
fn xml_and_io_errors() {
    refused!(
        "<robot name=\"t\">\n<link name=\"a\">\n</robot>",
        UrdfError::Xml { line: 3, .. }
    );
    let err = Robot::from_urdf_file("/no/such/robot.urdf").unwrap_err();
    assert!(matches!(err, UrdfError::Io { .. }));
    assert!(err.to_string().contains("/no/such/robot.urdf"));
    // A document urdf-rs rejects (a link without a name).
    refused!(doc("<link/>"), UrdfError::Parse { .. });
}

#[test]
fn numbers_beyond_the_scene_scale_are_out_of_range() {
    // Finite numbers that would overflow parry3d's f32 narrow phase (1e50) or make a joint
    // range infinite (upper - lower of +-1e308), as issue 18 found in the 2-D scenes.
    let joint = |inner: &str| {
        doc(&format!(
            "<link name=\"a\"/><link name=\"b\"/>\n<joint name=\"j\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>\n{inner}</joint>"
        ))
    };
    let axis = "<axis xyz=\"1 0 0\"/>";
    let limit = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
    for (inner, attribute) in [
        (format!("<origin xyz=\"0 1e50 0\"/>{axis}{limit}"), "xyz"),
        (format!("<origin rpy=\"0 0 1000001\"/>{axis}{limit}"), "rpy"),
        (format!("<axis xyz=\"1e50 0 0\"/>{limit}"), "xyz"),
        (
            format!("{axis}<limit lower=\"-1e308\" upper=\"1e308\" effort=\"1\" velocity=\"1\"/>"),
            "lower",
        ),
    ] {
        let err = refused!(joint(&inner), UrdfError::OutOfRange { line: 4, attribute: a, limit: RangeLimit::MAX_COORDINATE, .. } if a == attribute);
        assert!(err.to_string().contains("MAX_COORDINATE"), "{err}");
    }
    let shape = |geometry: &str| {
        doc(&format!(
            "<link name=\"a\"><collision><geometry>{geometry}</geometry></collision></link>"
        ))
    };
    for geometry in [
        "<box size=\"1 1e50 1\"/>",
        "<sphere radius=\"1e308\"/>",
        "<cylinder radius=\"1\" length=\"2e6\"/>",
        "<capsule radius=\"1e7\" length=\"1\"/>",
    ] {
        let err = refused!(
            shape(geometry),
            UrdfError::OutOfRange {
                limit: RangeLimit::MAX_SIZE,
                ..
            }
        );
        assert!(
            err.to_string().starts_with("test.urdf:2: link \"a\""),
            "{err}"
        );
    }
    // At the limit is accepted.
    load(&joint(&format!(
        "<origin xyz=\"1e6 -1e6 0\"/>{axis}{limit}"
    )))
    .unwrap();
}

#[test]
fn more_links_joints_or_shapes_than_the_limits_are_refused() {
    use robot3d::urdf_limits::{MAX_LINKS, MAX_SHAPES};
    let links: String = (0..=MAX_LINKS)
        .map(|i| format!("<link name=\"l{i}\"/>"))
        .collect();
    refused!(doc(&links), UrdfError::TooMany { element: "link", count, .. } if *count == MAX_LINKS + 1);
    let sphere = "<collision><geometry><sphere radius=\"1\"/></geometry></collision>";
    let shapes = format!("<link name=\"a\">{}</link>", sphere.repeat(MAX_SHAPES + 1));
    refused!(
        doc(&shapes),
        UrdfError::TooMany {
            element: "collision",
            ..
        }
    );
    // A chain of MAX_LINKS links loads.
    let chain: String = (1..MAX_LINKS)
        .map(|i| {
            format!(
                "<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"fixed\"><parent link=\"l{}\"/><child link=\"l{i}\"/></joint>",
                i - 1
            )
        })
        .collect();
    let robot = load(&doc(&format!("<link name=\"l0\"/>{chain}"))).unwrap();
    assert_eq!(robot.links().len(), MAX_LINKS);
}

#[test]
fn a_file_larger_than_max_file_bytes_is_refused_before_parsing() {
    use robot3d::urdf_limits::MAX_FILE_BYTES;
    let text = doc(&format!("<!--{}-->", " ".repeat(MAX_FILE_BYTES)));
    refused!(text, UrdfError::TooLarge { bytes, .. } if *bytes as usize == text.len());
    let dir = std::env::temp_dir().join(format!("robot3d-large-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("large.urdf");
    std::fs::write(&path, &text).unwrap();
    let err = Robot::from_urdf_file(&path).unwrap_err();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(matches!(err, UrdfError::TooLarge { .. }), "{err:?}");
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
