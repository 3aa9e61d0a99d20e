//! The second pass: urdf-rs's document turned into a [`Robot`]: links and joints resolved by
//! name, the tree checked (one root, one parent per link, no cycle), links ordered depth first from
//! the root, axes normalised, limits and geometry checked, meshes rejected by name.

use super::UrdfError;
use super::scan::Positions;
use crate::math::{Transform, norm, scale};
use crate::robot::{CollisionShape, Geometry, Joint, JointKind, Link, Robot};
use std::path::{Path, PathBuf};

/// Builds the robot of `doc` (read from `file`, positions from the scan).
pub(crate) fn build(
    doc: &urdf_rs::Robot,
    positions: &Positions,
    file: &Path,
) -> Result<Robot, UrdfError> {
    let ctx = Ctx { positions, file };
    if doc.links.is_empty() {
        return Err(UrdfError::NoLinks {
            file: file.to_path_buf(),
        });
    }
    let parent_of = resolve_joints(doc, &ctx)?;
    let root = find_root(doc, &parent_of, &ctx)?;
    let order = tree_order(doc, root, &parent_of, &ctx)?;
    let mut new_index = vec![0; doc.links.len()];
    for (new, &old) in order.iter().enumerate() {
        new_index[old] = new;
    }
    let mut links = Vec::with_capacity(order.len());
    let mut joints = Vec::with_capacity(order.len().saturating_sub(1));
    let mut next_coordinate = 0;
    for &old in &order {
        let link = &doc.links[old];
        let parent_joint = match parent_of[old] {
            Some(j) => {
                let joint = convert_joint(&doc.joints[j], &new_index, &doc.links, &ctx)?;
                let first = next_coordinate;
                next_coordinate += joint.kind.coordinates();
                joints.push(Joint {
                    first_coordinate: first,
                    ..joint
                });
                Some(joints.len() - 1)
            }
            None => None,
        };
        links.push(Link {
            name: link.name.clone(),
            parent_joint,
            collision: convert_collisions(link, &ctx)?,
        });
    }
    Ok(Robot::assemble(doc.name.clone(), links, joints))
}

/// The file and positions, for errors.
struct Ctx<'a> {
    positions: &'a Positions,
    file: &'a Path,
}

impl Ctx<'_> {
    fn file(&self) -> PathBuf {
        self.file.to_path_buf()
    }
}

/// For each link (document order), the joint whose child it is.
fn resolve_joints(doc: &urdf_rs::Robot, ctx: &Ctx) -> Result<Vec<Option<usize>>, UrdfError> {
    let mut parent_of: Vec<Option<usize>> = vec![None; doc.links.len()];
    for (j, joint) in doc.joints.iter().enumerate() {
        let line = ctx.positions.joint(&joint.name);
        let find = |role: &'static str, name: &str| {
            doc.links
                .iter()
                .position(|l| l.name == name)
                .ok_or_else(|| UrdfError::MissingLink {
                    file: ctx.file(),
                    line,
                    joint: joint.name.clone(),
                    role,
                    link: name.to_string(),
                })
        };
        find("parent", &joint.parent.link)?;
        let child = find("child", &joint.child.link)?;
        if let Some(other) = parent_of[child] {
            return Err(UrdfError::TwoParents {
                file: ctx.file(),
                line,
                joint: joint.name.clone(),
                link: joint.child.link.clone(),
                other: doc.joints[other].name.clone(),
            });
        }
        parent_of[child] = Some(j);
    }
    Ok(parent_of)
}

/// The one link without a parent joint.
fn find_root(
    doc: &urdf_rs::Robot,
    parent_of: &[Option<usize>],
    ctx: &Ctx,
) -> Result<usize, UrdfError> {
    let roots: Vec<usize> = (0..doc.links.len())
        .filter(|&l| parent_of[l].is_none())
        .collect();
    match roots.as_slice() {
        [root] => Ok(*root),
        [] => Err(cycle_error(doc, parent_of, 0, ctx)),
        _ => Err(UrdfError::MultipleRoots {
            file: ctx.file(),
            roots: roots.iter().map(|&l| doc.links[l].name.clone()).collect(),
        }),
    }
}

/// Links in depth-first preorder from the root (children in document order), so that the
/// coordinates of one branch (an arm) are contiguous; a link not reached lies on a cycle.
fn tree_order(
    doc: &urdf_rs::Robot,
    root: usize,
    parent_of: &[Option<usize>],
    ctx: &Ctx,
) -> Result<Vec<usize>, UrdfError> {
    let index_of = |name: &str| doc.links.iter().position(|l| l.name == name);
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); doc.links.len()];
    for (j, joint) in doc.joints.iter().enumerate() {
        let child = index_of(&joint.child.link);
        if let (Some(parent), Some(child)) = (index_of(&joint.parent.link), child) {
            if parent_of[child] == Some(j) {
                children[parent].push(child);
            }
        }
    }
    let mut order = Vec::with_capacity(doc.links.len());
    let mut stack = vec![root];
    let mut seen = vec![false; doc.links.len()];
    seen[root] = true;
    while let Some(l) = stack.pop() {
        order.push(l);
        for &c in children[l].iter().rev() {
            if !seen[c] {
                seen[c] = true;
                stack.push(c);
            }
        }
    }
    match seen.iter().position(|s| !s) {
        None => Ok(order),
        Some(unreached) => Err(cycle_error(doc, parent_of, unreached, ctx)),
    }
}

/// The cycle reached by walking up parent joints from `start` (every link on the walk has
/// a parent, so the walk repeats a link).
fn cycle_error(
    doc: &urdf_rs::Robot,
    parent_of: &[Option<usize>],
    start: usize,
    ctx: &Ctx,
) -> UrdfError {
    let index_of = |name: &str| doc.links.iter().position(|l| l.name == name);
    let mut visited = vec![usize::MAX; doc.links.len()];
    let mut path: Vec<usize> = Vec::new();
    let mut at = start;
    while let Some(j) = parent_of[at] {
        if visited[at] != usize::MAX {
            break;
        }
        visited[at] = path.len();
        path.push(j);
        match index_of(&doc.joints[j].parent.link) {
            Some(p) => at = p,
            None => break,
        }
    }
    let from = visited[at].min(path.len());
    let mut joints: Vec<String> = path[from..]
        .iter()
        .rev()
        .map(|&j| doc.joints[j].name.clone())
        .collect();
    if joints.is_empty() {
        joints.push(String::new());
    }
    UrdfError::JointCycle {
        file: ctx.file(),
        line: ctx.positions.joint(&joints[0]),
        joints,
    }
}

/// The joint with links renumbered; its first coordinate is set by the caller.
fn convert_joint(
    joint: &urdf_rs::Joint,
    new_index: &[usize],
    links: &[urdf_rs::Link],
    ctx: &Ctx,
) -> Result<Joint, UrdfError> {
    let line = ctx.positions.joint(&joint.name);
    let kind = match joint.joint_type {
        urdf_rs::JointType::Revolute => JointKind::Revolute,
        urdf_rs::JointType::Continuous => JointKind::Continuous,
        urdf_rs::JointType::Prismatic => JointKind::Prismatic,
        urdf_rs::JointType::Fixed => JointKind::Fixed,
        urdf_rs::JointType::Floating => JointKind::Floating,
        ref other => {
            return Err(UrdfError::UnsupportedJointType {
                file: ctx.file(),
                line,
                joint: joint.name.clone(),
                kind: format!("{other:?}").to_lowercase(),
            });
        }
    };
    let moving_axis = matches!(
        kind,
        JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic
    );
    let axis = *joint.axis.xyz;
    let length = norm(axis);
    if moving_axis && (length.is_nan() || length <= 1e-12) {
        return Err(UrdfError::ZeroAxis {
            file: ctx.file(),
            line,
            joint: joint.name.clone(),
        });
    }
    let axis = if length > 1e-12 {
        scale(axis, 1.0 / length)
    } else {
        [1.0, 0.0, 0.0]
    };
    let limits = match kind {
        JointKind::Revolute | JointKind::Prismatic => {
            let (lower, upper) = (joint.limit.lower, joint.limit.upper);
            if lower > upper || lower.is_nan() || upper.is_nan() {
                return Err(UrdfError::BadLimit {
                    file: ctx.file(),
                    line,
                    joint: joint.name.clone(),
                    lower,
                    upper,
                });
            }
            (lower, upper)
        }
        JointKind::Continuous => (-std::f64::consts::PI, std::f64::consts::PI),
        JointKind::Fixed | JointKind::Floating => (0.0, 0.0),
    };
    let index_of = |name: &str| {
        links
            .iter()
            .position(|l| l.name == name)
            .map(|i| new_index[i])
            .unwrap_or(0)
    };
    Ok(Joint {
        name: joint.name.clone(),
        kind,
        origin: pose(&joint.origin),
        axis,
        parent: index_of(&joint.parent.link),
        child: index_of(&joint.child.link),
        limits,
        first_coordinate: 0,
    })
}

fn pose(p: &urdf_rs::Pose) -> Transform {
    Transform::from_xyz_rpy(*p.xyz, *p.rpy)
}

/// The link's `<collision>` elements as shapes.
fn convert_collisions(link: &urdf_rs::Link, ctx: &Ctx) -> Result<Vec<CollisionShape>, UrdfError> {
    let line = ctx.positions.link(&link.name);
    let bad = |message: String| UrdfError::BadGeometry {
        file: ctx.file(),
        line,
        link: link.name.clone(),
        message,
    };
    let positive = |what: &str, v: f64| {
        if v > 0.0 {
            Ok(v)
        } else {
            Err(bad(format!("{what} must be positive, got {v}")))
        }
    };
    let mut shapes = Vec::with_capacity(link.collision.len());
    for collision in &link.collision {
        let geometry = match &collision.geometry {
            urdf_rs::Geometry::Box { size } => {
                for v in size.iter() {
                    positive("<box size>", *v)?;
                }
                Geometry::Box {
                    half_extents: scale(**size, 0.5),
                }
            }
            urdf_rs::Geometry::Cylinder { radius, length } => Geometry::Cylinder {
                radius: positive("<cylinder radius>", *radius)?,
                half_length: positive("<cylinder length>", *length)? / 2.0,
            },
            urdf_rs::Geometry::Sphere { radius } => Geometry::Sphere {
                radius: positive("<sphere radius>", *radius)?,
            },
            urdf_rs::Geometry::Capsule { radius, length } => {
                if length.is_nan() || *length < 0.0 {
                    return Err(bad(format!(
                        "<capsule length> must not be negative, got {length}"
                    )));
                }
                Geometry::Capsule {
                    radius: positive("<capsule radius>", *radius)?,
                    half_length: length / 2.0,
                }
            }
            urdf_rs::Geometry::Mesh { filename, .. } => {
                return Err(mesh_error(filename, link, line, ctx));
            }
        };
        shapes.push(CollisionShape {
            origin: pose(&collision.origin),
            geometry,
        });
    }
    Ok(shapes)
}

/// A missing mesh file, or an existing one (meshes are not supported).
fn mesh_error(filename: &str, link: &urdf_rs::Link, line: u32, ctx: &Ctx) -> UrdfError {
    let relative = filename.strip_prefix("file://").unwrap_or(filename);
    let folder = ctx.file.parent().unwrap_or(Path::new("."));
    let mesh = folder.join(relative);
    if mesh.is_file() {
        UrdfError::UnsupportedMesh {
            file: ctx.file(),
            line,
            link: link.name.clone(),
            mesh: filename.to_string(),
        }
    } else {
        UrdfError::MissingMesh {
            file: ctx.file(),
            line,
            link: link.name.clone(),
            mesh,
        }
    }
}
