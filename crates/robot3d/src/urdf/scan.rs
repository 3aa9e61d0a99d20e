//! The first pass over a URDF text (roxmltree): well-formedness with a position, the line of
//! every link and joint (urdf-rs reports none), duplicate names, joint types, the presence
//! of `<limit>`, the counts and every number the model reads checked against
//! [`limits`](super::limits): parsed strictly as finite f64 (urdf-rs accepts NaN and
//! infinity and silently skips unparsable tokens in vectors) within the documented range.

use super::UrdfError;
use super::error::RangeLimit;
use super::limits::{MAX_JOINTS, MAX_LINKS, MAX_SHAPES};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Joint types this crate models.
const SUPPORTED: [&str; 5] = ["revolute", "continuous", "prismatic", "fixed", "floating"];
/// URDF joint types it does not.
const UNSUPPORTED: [&str; 2] = ["planar", "spherical"];

/// (element, attribute, number of values, largest magnitude and its name) of every number
/// the model reads.
const NUMBERS: [(&str, &str, usize, RangeLimit); 11] = [
    ("origin", "xyz", 3, COORDINATE),
    ("origin", "rpy", 3, COORDINATE),
    ("axis", "xyz", 3, COORDINATE),
    ("limit", "lower", 1, COORDINATE),
    ("limit", "upper", 1, COORDINATE),
    ("box", "size", 3, SIZE),
    ("cylinder", "radius", 1, SIZE),
    ("cylinder", "length", 1, SIZE),
    ("capsule", "radius", 1, SIZE),
    ("capsule", "length", 1, SIZE),
    ("sphere", "radius", 1, SIZE),
];
const COORDINATE: RangeLimit = RangeLimit::MAX_COORDINATE;
const SIZE: RangeLimit = RangeLimit::MAX_SIZE;

/// Lines (1-based) of the links and joints, by name.
#[derive(Debug, Default)]
pub(crate) struct Positions {
    links: HashMap<String, u32>,
    joints: HashMap<String, u32>,
}

impl Positions {
    /// The line of link `name` (0 when unknown).
    pub(crate) fn link(&self, name: &str) -> u32 {
        self.links.get(name).copied().unwrap_or(0)
    }

    /// The line of joint `name` (0 when unknown).
    pub(crate) fn joint(&self, name: &str) -> u32 {
        self.joints.get(name).copied().unwrap_or(0)
    }
}

/// Checks `text` (from `file`) and returns the positions of its links and joints.
pub(crate) fn scan(text: &str, file: &Path) -> Result<Positions, UrdfError> {
    let doc = roxmltree::Document::parse(text).map_err(|e| UrdfError::Xml {
        file: file.to_path_buf(),
        line: e.pos().row,
        column: e.pos().col,
        message: e.to_string(),
    })?;
    check_counts(&doc, file)?;
    let line_of = |node: roxmltree::Node| doc.text_pos_at(node.range().start).row;
    let mut positions = Positions::default();
    for node in doc.root_element().children().filter(|n| n.is_element()) {
        let tag = node.tag_name().name();
        let name = node.attribute("name").unwrap_or("").to_string();
        let line = line_of(node);
        let table = match tag {
            "link" => &mut positions.links,
            "joint" => &mut positions.joints,
            _ => continue,
        };
        if table.insert(name.clone(), line).is_some() {
            return Err(UrdfError::DuplicateName {
                file: file.to_path_buf(),
                line,
                what: if tag == "link" { "link" } else { "joint" },
                name,
            });
        }
        if tag == "joint" {
            check_joint(node, &name, line, file)?;
        }
        check_numbers(node, tag, &name, &line_of, file)?;
    }
    Ok(positions)
}

/// At most [`MAX_LINKS`] links, [`MAX_JOINTS`] joints and [`MAX_SHAPES`] collision
/// elements.
fn check_counts(doc: &roxmltree::Document, file: &Path) -> Result<(), UrdfError> {
    let top = |tag: &str| {
        doc.root_element()
            .children()
            .filter(|n| n.has_tag_name(tag))
            .count()
    };
    let shapes = doc
        .root_element()
        .children()
        .filter(|n| n.has_tag_name("link"))
        .flat_map(|l| l.children().filter(|n| n.has_tag_name("collision")))
        .count();
    let counts = [
        ("link", top("link"), MAX_LINKS),
        ("joint", top("joint"), MAX_JOINTS),
        ("collision", shapes, MAX_SHAPES),
    ];
    match counts.into_iter().find(|&(_, count, limit)| count > limit) {
        Some((element, count, limit)) => Err(UrdfError::TooMany {
            file: file.to_path_buf(),
            element,
            count,
            limit,
        }),
        None => Ok(()),
    }
}

/// The constructor of a joint error: (file, line, joint, kind).
type JointFault = fn(PathBuf, u32, String, String) -> UrdfError;

/// The joint's type is known and modelled, and revolute and prismatic joints have limits.
fn check_joint(node: roxmltree::Node, name: &str, line: u32, file: &Path) -> Result<(), UrdfError> {
    let kind = node.attribute("type").unwrap_or("");
    let has_limit = node.children().any(|c| c.has_tag_name("limit"));
    let fault: Option<JointFault> = if UNSUPPORTED.contains(&kind) {
        Some(|file, line, joint, kind| UrdfError::UnsupportedJointType {
            file,
            line,
            joint,
            kind,
        })
    } else if !SUPPORTED.contains(&kind) {
        Some(|file, line, joint, kind| UrdfError::UnknownJointType {
            file,
            line,
            joint,
            kind,
        })
    } else if matches!(kind, "revolute" | "prismatic") && !has_limit {
        Some(|file, line, joint, kind| UrdfError::MissingLimit {
            file,
            line,
            joint,
            kind,
        })
    } else {
        None
    };
    match fault {
        Some(make) => Err(make(
            file.to_path_buf(),
            line,
            name.to_string(),
            kind.to_string(),
        )),
        None => Ok(()),
    }
}

/// Every number of [`NUMBERS`] below `top` is the right count of finite floats within
/// its range.
fn check_numbers(
    top: roxmltree::Node,
    what: &str,
    name: &str,
    line_of: &dyn Fn(roxmltree::Node) -> u32,
    file: &Path,
) -> Result<(), UrdfError> {
    for node in top.descendants().filter(|n| n.is_element()) {
        let tag = node.tag_name().name();
        for &(element, attribute, count, limit) in &NUMBERS {
            if tag != element {
                continue;
            }
            let Some(value) = node.attribute(attribute) else {
                continue;
            };
            let largest = finite_numbers(value, count);
            if largest.is_some_and(|l| l <= limit.value()) {
                continue;
            }
            let (file, line, value) = (file.to_path_buf(), line_of(node), value.to_string());
            let (element, attribute) =
                (format!("{what} \"{name}\" <{tag}>"), attribute.to_string());
            return Err(match largest {
                None => UrdfError::BadNumber {
                    expected: count,
                    file,
                    line,
                    element,
                    attribute,
                    value,
                },
                Some(_) => UrdfError::OutOfRange {
                    limit,
                    file,
                    line,
                    element,
                    attribute,
                    value,
                },
            });
        }
    }
    Ok(())
}

/// The largest magnitude of `text` when it is exactly `count` whitespace-separated finite
/// f64 values.
fn finite_numbers(text: &str, count: usize) -> Option<f64> {
    let mut n = 0;
    let mut largest = 0.0_f64;
    for token in text.split_whitespace() {
        match token.parse::<f64>() {
            Ok(v) if v.is_finite() => {
                n += 1;
                largest = largest.max(v.abs());
            }
            _ => return None,
        }
    }
    (n == count).then_some(largest)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_strict() {
        assert_eq!(finite_numbers(" 1 -2.5e-3  -3 ", 3), Some(3.0));
        for (bad, count) in [("1 2", 3), ("1 x 2 3", 3), ("1 nan 3", 3), ("inf", 1)] {
            assert_eq!(finite_numbers(bad, count), None, "{bad}");
        }
        assert_eq!(finite_numbers("1 2 3 4", 3), None);
        assert_eq!(finite_numbers("1e308", 1), Some(1e308));
    }

    #[test]
    fn positions_are_lines() {
        let text = "<robot name=\"r\">\n<link name=\"a\"/>\n\n<link name=\"b\"/>\n\
                    <joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>";
        let p = scan(text, Path::new("r.urdf")).unwrap();
        assert_eq!((p.link("a"), p.link("b"), p.joint("j")), (2, 4, 5));
        assert_eq!(p.link("nope"), 0);
    }
}
