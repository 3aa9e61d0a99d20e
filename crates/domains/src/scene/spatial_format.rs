//! The 3-D scene format: the planar format ([`format`](super::format)) extended, not
//! forked. A scene is 3-D when its `[robot]` table names a URDF (`urdf = "robots/x.urdf"`,
//! relative to the scene file); the top-level keys, `[edges]`, `[start]`, `[goal]`,
//! `[[grasp_rule]]` and the bar type ([`SegmentFile`], with three coordinates) are the
//! planar format's own. What differs is the robot (a URDF instead of `[[robot.body]]`),
//! obstacles (URDF's box, sphere and cylinder with a pose `xyz` / `rpy`), movable objects
//! (`[[object]]`: shapes of the same kinds, a start pose and a position box) and the family
//! kinds (`grasp_bar` and `in_box` with 3-D points, `on_rectangle` and `held` for objects).
//! Every table denies unknown keys and every fixed-length array is exact, as in the planar
//! format.

use super::constants::opt_num;
use super::format::{
    EdgesFile, Exact, GoalFile, GraspBarFile, GraspRuleFile, SegmentFile, StartFile, exact,
    exact_pairs,
};
use serde::Deserialize;
use std::collections::BTreeMap;

/// A whole 3-D scene file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpatialSceneFile {
    /// The scene's name.
    pub name: String,
    /// One line saying what the scene is.
    pub description: String,
    /// The fewest mode transitions any solution needs (stated and argued in the header).
    pub min_transitions: u32,
    /// Co-parameter cells per dimension for families that do not say (default 10).
    #[serde(default)]
    pub cells: Option<u32>,
    /// The deepest overlap allowed where a mode allows contact (a gripper link and the
    /// object it grasps at that grasp's transitions, a resting object and the obstacles
    /// under its rectangle), in metres; default 1e-3 of the scene's scale, as in a planar
    /// scene.
    #[serde(default, deserialize_with = "opt_num")]
    pub contact_tolerance: Option<f64>,
    /// `[constants]`, as in a planar scene.
    #[serde(default)]
    pub constants: BTreeMap<String, toml::Value>,
    /// The robot: a URDF file and the scene's additions to it.
    pub robot: UrdfRobotFile,
    /// Static obstacles.
    #[serde(default)]
    pub obstacle: Vec<SolidFile>,
    /// Graspable bars (3-D segments in the world; not obstacles).
    #[serde(default)]
    pub bar: Vec<SegmentFile<3>>,
    /// Movable rigid objects (each a free-floating body of the configuration).
    #[serde(default)]
    pub object: Vec<ObjectFile>,
    /// Mode families written out one by one.
    #[serde(default)]
    pub family: Vec<SpatialFamilyFile>,
    /// Rules generating one `grasp_bar` family per bar for an end-effector.
    #[serde(default)]
    pub grasp_rule: Vec<GraspRuleFile>,
    /// The transition graph's edges.
    #[serde(default)]
    pub edges: EdgesFile,
    /// The start: joint values by URDF joint name (seven, x y z qw qx qy qz, for a floating
    /// joint).
    pub start: StartFile,
    /// The goal.
    pub goal: GoalFile,
    /// `[planner]`: planner settings this scene is solved with by default (the fields of
    /// `PlannerConfig`, every one optional); read and checked by
    /// [`planner`](super::planner), not part of the scene's meaning.
    #[serde(default)]
    pub planner: Option<toml::Table>,
}

/// `[robot]` of a 3-D scene.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UrdfRobotFile {
    /// The URDF file, relative to the scene file (shipped scenes: `robots/NAME.urdf`, a
    /// robot shipped with `robot3d`).
    pub urdf: String,
    /// Named link points (grasp points).
    #[serde(default)]
    pub end_effector: Vec<LinkPointFile>,
    /// Link pairs never checked against each other (as an SRDF's disabled collisions),
    /// beyond the links joined by one joint.
    #[serde(default, deserialize_with = "exact_pairs")]
    pub disabled_collisions: Vec<[String; 2]>,
    /// The box of every floating joint's position, by joint name:
    /// `base = [[x_lo, x_hi], [y_lo, y_hi], [z_lo, z_hi]]` (required for each).
    #[serde(default)]
    pub floating_limits: BTreeMap<String, Exact<Exact<f64, 2>, 3>>,
}

/// A named point of a link.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinkPointFile {
    /// Unique name.
    pub name: String,
    /// The URDF link.
    pub link: String,
    /// The point in the link frame (default its origin).
    #[serde(default, deserialize_with = "exact")]
    pub point: [f64; 3],
    /// A link-frame axis kept perpendicular to a grasped bar (omit to leave it free).
    #[serde(default)]
    pub perpendicular: Option<Exact<f64, 3>>,
}

/// A movable rigid object: `[[object]] name = ..., shapes = [{ type = "box", ... }],
/// xyz = [..], rpy = [..], limits = [[x_lo, x_hi], [y_lo, y_hi], [z_lo, z_hi]]`. Its pose
/// is seven coordinates of the configuration (position, unit quaternion), as a floating
/// base's; the shapes are posed in the object's frame.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectFile {
    /// Unique name (among objects, and not a URDF link or joint).
    pub name: String,
    /// Collision shapes in the object's frame (their `name` is not used).
    pub shapes: Vec<SolidFile>,
    /// Start position of the object's frame.
    #[serde(deserialize_with = "exact")]
    pub xyz: [f64; 3],
    /// Start orientation (roll, pitch, yaw).
    #[serde(default, deserialize_with = "exact")]
    pub rpy: [f64; 3],
    /// The box of the object's position (the configuration bounds of x, y, z).
    pub limits: Exact<Exact<f64, 2>, 3>,
}

/// A 3-D obstacle: `{ type = "box" | "sphere" | "cylinder", name = ..., xyz = [..],
/// rpy = [..], <sizes> }`; the pose defaults to the identity, cylinders lie along their
/// local z axis (as in URDF).
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum SolidFile {
    /// A box.
    Box {
        /// Optional name.
        #[serde(default)]
        name: Option<String>,
        /// Half extents along the local x, y, z.
        #[serde(deserialize_with = "exact")]
        half_extents: [f64; 3],
        /// Position of its centre.
        #[serde(default, deserialize_with = "exact")]
        xyz: [f64; 3],
        /// Orientation (roll, pitch, yaw as in URDF).
        #[serde(default, deserialize_with = "exact")]
        rpy: [f64; 3],
    },
    /// A sphere.
    Sphere {
        /// Optional name.
        #[serde(default)]
        name: Option<String>,
        /// Radius.
        radius: f64,
        /// Position of its centre.
        #[serde(default, deserialize_with = "exact")]
        xyz: [f64; 3],
        /// Orientation (roll, pitch, yaw).
        #[serde(default, deserialize_with = "exact")]
        rpy: [f64; 3],
    },
    /// A cylinder along its local z axis.
    Cylinder {
        /// Optional name.
        #[serde(default)]
        name: Option<String>,
        /// Radius.
        radius: f64,
        /// Full length (as URDF's `length`).
        length: f64,
        /// Position of its centre.
        #[serde(default, deserialize_with = "exact")]
        xyz: [f64; 3],
        /// Orientation (roll, pitch, yaw).
        #[serde(default, deserialize_with = "exact")]
        rpy: [f64; 3],
    },
}

impl SolidFile {
    /// The name given in the file, if any.
    pub fn name(&self) -> Option<&str> {
        match self {
            SolidFile::Box { name, .. }
            | SolidFile::Sphere { name, .. }
            | SolidFile::Cylinder { name, .. } => name.as_deref(),
        }
    }

    /// The pose (xyz, rpy).
    pub fn pose(&self) -> ([f64; 3], [f64; 3]) {
        match self {
            SolidFile::Box { xyz, rpy, .. }
            | SolidFile::Sphere { xyz, rpy, .. }
            | SolidFile::Cylinder { xyz, rpy, .. } => (*xyz, *rpy),
        }
    }
}

/// A 3-D mode family: `kind = "grasp_bar" | "in_box" | "on_rectangle" | "held"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum SpatialFamilyFile {
    /// An end-effector point on a bar (its `perpendicular` axis, when given, perpendicular
    /// to the bar); co-parameter = position along the bar.
    GraspBar(GraspBarFile),
    /// A link point in an axis-aligned box; co-parameters = position in the box.
    InBox {
        /// Family name.
        name: String,
        /// The URDF link.
        link: String,
        /// The point in the link frame (default its origin).
        #[serde(default, deserialize_with = "exact")]
        point: [f64; 3],
        /// Lower corner.
        #[serde(deserialize_with = "exact")]
        min: [f64; 3],
        /// Upper corner.
        #[serde(deserialize_with = "exact")]
        max: [f64; 3],
        /// Co-parameter cells per dimension (default: the scene's).
        #[serde(default)]
        cells: Option<u32>,
    },
    /// An object resting on a planar rectangle: its `point` at `height` above the plane
    /// and its `up` axis along the plane's normal (edge1 x edge2); co-parameters = the
    /// point's position in the rectangle and the yaw of its `forward` axis.
    OnRectangle {
        /// Family name.
        name: String,
        /// The object.
        object: String,
        /// A corner of the rectangle.
        #[serde(deserialize_with = "exact")]
        corner: [f64; 3],
        /// The first edge from the corner.
        #[serde(deserialize_with = "exact")]
        edge1: [f64; 3],
        /// The second edge from the corner (perpendicular to the first).
        #[serde(deserialize_with = "exact")]
        edge2: [f64; 3],
        /// The object point at `height` above the plane (object frame; default its origin).
        #[serde(default, deserialize_with = "exact")]
        point: [f64; 3],
        /// The point's height above the plane (a small gap keeps the object off it).
        #[serde(default)]
        height: f64,
        /// The object axis kept along the normal (default z).
        #[serde(default)]
        up: Option<Exact<f64, 3>>,
        /// The object axis whose direction in the plane is the yaw (default x).
        #[serde(default)]
        forward: Option<Exact<f64, 3>>,
        /// Co-parameter cells per dimension (default: the scene's).
        #[serde(default)]
        cells: Option<u32>,
    },
    /// An object held by an end-effector: the end-effector point on the object's grasp
    /// segment and the hand's `axis` along it; co-parameters = where along the segment and
    /// the turn of the hand's `reference` axis about it.
    Held {
        /// Family name.
        name: String,
        /// The end-effector (its link and point).
        end_effector: String,
        /// The object.
        object: String,
        /// Start of the grasp segment (object frame).
        #[serde(deserialize_with = "exact")]
        from: [f64; 3],
        /// End of the grasp segment (object frame).
        #[serde(deserialize_with = "exact")]
        to: [f64; 3],
        /// The end-effector link's axis kept along the grasp segment.
        #[serde(deserialize_with = "exact")]
        axis: [f64; 3],
        /// An end-effector link axis perpendicular to `axis`: its turn about the segment is
        /// the second co-parameter.
        #[serde(deserialize_with = "exact")]
        reference: [f64; 3],
        /// Co-parameter cells per dimension (default: the scene's).
        #[serde(default)]
        cells: Option<u32>,
    },
}

impl SpatialFamilyFile {
    /// The family's name.
    pub fn name(&self) -> &str {
        match self {
            SpatialFamilyFile::GraspBar(GraspBarFile { name, .. })
            | SpatialFamilyFile::InBox { name, .. }
            | SpatialFamilyFile::OnRectangle { name, .. }
            | SpatialFamilyFile::Held { name, .. } => name,
        }
    }
}

/// Whether scene text is a 3-D scene: TOML whose `[robot]` table has a `urdf` key. Text
/// that is not TOML is not (the planar loader then reports where it breaks).
pub fn is_spatial(text: &str) -> bool {
    text.parse::<toml::Table>().is_ok_and(|t| {
        t.get("robot")
            .and_then(|r| r.as_table())
            .is_some_and(|r| r.contains_key("urdf"))
    })
}
