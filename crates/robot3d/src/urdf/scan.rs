//! The first pass over a URDF text (roxmltree): well-formedness with a position, the line of
//! every link and joint (urdf-rs reports none), duplicate names, joint types, the presence
//! of `<limit>`, and every number the model reads parsed strictly as finite f64 (urdf-rs
//! accepts NaN and infinity and silently skips unparsable tokens in vectors).

use super::UrdfError;
use std::collections::HashMap;
use std::path::Path;

/// Joint types this crate models.
const SUPPORTED: [&str; 5] = ["revolute", "continuous", "prismatic", "fixed", "floating"];
/// URDF joint types it does not.
const UNSUPPORTED: [&str; 2] = ["planar", "spherical"];

/// (element, attribute, number of values) of every number the model reads.
const NUMBERS: [(&str, &str, usize); 11] = [
    ("origin", "xyz", 3),
    ("origin", "rpy", 3),
    ("axis", "xyz", 3),
    ("limit", "lower", 1),
    ("limit", "upper", 1),
    ("box", "size", 3),
    ("cylinder", "radius", 1),
    ("cylinder", "length", 1),
    ("capsule", "radius", 1),
    ("capsule", "length", 1),
    ("sphere", "radius", 1),
];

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

/// The joint's type is known and modelled, and revolute and prismatic joints have limits.
fn check_joint(node: roxmltree::Node, name: &str, line: u32, file: &Path) -> Result<(), UrdfError> {
    let kind = node.attribute("type").unwrap_or("");
    let named = |kind: &str| (file.to_path_buf(), line, name.to_string(), kind.to_string());
    if UNSUPPORTED.contains(&kind) {
        let (file, line, joint, kind) = named(kind);
        return Err(UrdfError::UnsupportedJointType {
            file,
            line,
            joint,
            kind,
        });
    }
    if !SUPPORTED.contains(&kind) {
        let (file, line, joint, kind) = named(kind);
        return Err(UrdfError::UnknownJointType {
            file,
            line,
            joint,
            kind,
        });
    }
    let has_limit = node.children().any(|c| c.has_tag_name("limit"));
    if matches!(kind, "revolute" | "prismatic") && !has_limit {
        let (file, line, joint, kind) = named(kind);
        return Err(UrdfError::MissingLimit {
            file,
            line,
            joint,
            kind,
        });
    }
    Ok(())
}

/// Every number of [`NUMBERS`] below `top` is the right count of finite floats.
fn check_numbers(
    top: roxmltree::Node,
    what: &str,
    name: &str,
    line_of: &dyn Fn(roxmltree::Node) -> u32,
    file: &Path,
) -> Result<(), UrdfError> {
    for node in top.descendants().filter(|n| n.is_element()) {
        let tag = node.tag_name().name();
        for &(element, attribute, count) in &NUMBERS {
            if tag != element {
                continue;
            }
            let Some(value) = node.attribute(attribute) else {
                continue;
            };
            if !finite_numbers(value, count) {
                return Err(UrdfError::BadNumber {
                    file: file.to_path_buf(),
                    line: line_of(node),
                    element: format!("{what} \"{name}\" <{tag}>"),
                    attribute: attribute.to_string(),
                    value: value.to_string(),
                    expected: count,
                });
            }
        }
    }
    Ok(())
}

/// Whether `text` is exactly `count` whitespace-separated finite f64 values.
fn finite_numbers(text: &str, count: usize) -> bool {
    let mut n = 0;
    for token in text.split_whitespace() {
        match token.parse::<f64>() {
            Ok(v) if v.is_finite() => n += 1,
            _ => return false,
        }
    }
    n == count
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_strict() {
        assert!(finite_numbers(" 1 -2.5e-3  3 ", 3));
        assert!(!finite_numbers("1 2", 3));
        assert!(!finite_numbers("1 x 2 3", 3));
        assert!(!finite_numbers("1 nan 3", 3));
        assert!(!finite_numbers("inf", 1));
        assert!(!finite_numbers("1 2 3 4", 3));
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
