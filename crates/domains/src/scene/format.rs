//! The scene file format: plain serde structs mirroring the TOML, every table with
//! `deny_unknown_fields`, so that a misspelt key is an error and not a silent default.
//! Meaning and checks live in the loader (`build.rs`); see `domains/README.md` for a guide.

use serde::Deserialize;
use std::collections::BTreeMap;

/// A whole scene file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// The scene's name.
    pub name: String,
    /// One line saying what the scene is.
    pub description: String,
    /// The fewest mode transitions any solution needs (stated and argued in the header).
    pub min_transitions: u32,
    /// Co-parameter cells per dimension for families that do not say (default 10).
    #[serde(default)]
    pub cells: Option<u32>,
    /// The robot (and any movable objects, as bodies flagged `object`).
    pub robot: RobotFile,
    /// Static obstacles.
    #[serde(default)]
    pub obstacle: Vec<ShapeFile>,
    /// Graspable bars (segments in the world; not obstacles).
    #[serde(default)]
    pub bar: Vec<SegmentFile>,
    /// Surfaces objects can rest on (segments in the world; not obstacles).
    #[serde(default)]
    pub surface: Vec<SegmentFile>,
    /// Mode families written out one by one.
    #[serde(default)]
    pub family: Vec<FamilyFile>,
    /// Rules generating one `grasp_bar` family per bar for an end-effector.
    #[serde(default)]
    pub grasp_rule: Vec<GraspRuleFile>,
    /// The transition graph's edges.
    #[serde(default)]
    pub edges: EdgesFile,
    /// The start.
    pub start: StartFile,
    /// The goal.
    pub goal: GoalFile,
}

/// `[robot]`: bodies in parent-before-child order, and named end-effector points.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotFile {
    /// `[[robot.body]]` entries.
    pub body: Vec<BodyFile>,
    /// `[[robot.end_effector]]` entries.
    #[serde(default)]
    pub end_effector: Vec<EndEffectorFile>,
}

/// One body and the joint to its parent.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyFile {
    /// Unique name.
    pub name: String,
    /// Parent body's name, or "world" (the default).
    #[serde(default = "world")]
    pub parent: String,
    /// The joint.
    pub joint: JointFile,
    /// The joint frame in the parent's frame: [x, y, angle] (default zeros).
    #[serde(default)]
    pub origin: [f64; 3],
    /// Collision shapes in the body frame.
    #[serde(default)]
    pub shapes: Vec<ShapeFile>,
    /// Whether the body is a movable object rather than part of the robot.
    #[serde(default)]
    pub object: bool,
}

fn world() -> String {
    "world".into()
}

/// A joint: `{ type = "revolute" | "prismatic" | "planar" | "fixed", ... }`.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum JointFile {
    /// No motion.
    Fixed,
    /// Rotation; `limits = [lower, upper]`.
    Revolute {
        /// Angle limits.
        limits: [f64; 2],
    },
    /// Translation along `axis` (joint frame); `limits = [lower, upper]`.
    Prismatic {
        /// Axis (normalised by the loader; must be non-zero).
        axis: [f64; 2],
        /// Displacement limits.
        limits: [f64; 2],
    },
    /// Free planar motion; `limits = [[x_lo, x_hi], [y_lo, y_hi], [angle_lo, angle_hi]]`.
    Planar {
        /// Limits of x, y and the angle.
        limits: [[f64; 2]; 3],
    },
}

/// A shape: `{ type = "capsule" | "cuboid" | "ball", ... }`; `name` is optional (used in
/// messages and pictures).
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum ShapeFile {
    /// Points within `radius` of the segment `[from, to]`.
    Capsule {
        /// Optional name.
        #[serde(default)]
        name: Option<String>,
        /// One end.
        from: [f64; 2],
        /// The other end.
        to: [f64; 2],
        /// Radius.
        radius: f64,
    },
    /// A rectangle.
    Cuboid {
        /// Optional name.
        #[serde(default)]
        name: Option<String>,
        /// Centre.
        center: [f64; 2],
        /// Half-widths.
        half_extents: [f64; 2],
        /// Rotation (default 0).
        #[serde(default)]
        angle: f64,
    },
    /// A disc.
    Ball {
        /// Optional name.
        #[serde(default)]
        name: Option<String>,
        /// Centre.
        center: [f64; 2],
        /// Radius.
        radius: f64,
    },
}

/// A named point of a body.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EndEffectorFile {
    /// Unique name.
    pub name: String,
    /// The body.
    pub body: String,
    /// The point in the body frame.
    #[serde(default)]
    pub point: [f64; 2],
}

/// A named segment (a bar or a surface).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentFile {
    /// Unique name.
    pub name: String,
    /// Start point.
    pub from: [f64; 2],
    /// End point.
    pub to: [f64; 2],
}

/// A mode family: `kind = "grasp_bar" | "in_box" | "on_surface" | "held"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum FamilyFile {
    /// An end-effector point on a bar; co-parameter = position along the bar.
    GraspBar {
        /// Family name.
        name: String,
        /// The end-effector.
        end_effector: String,
        /// The bar.
        bar: String,
        /// Co-parameter cells (default: the scene's).
        #[serde(default)]
        cells: Option<u32>,
    },
    /// A body point in a box; co-parameter = position in the box.
    InBox {
        /// Family name.
        name: String,
        /// The body.
        body: String,
        /// The point in the body frame (default its origin).
        #[serde(default)]
        point: [f64; 2],
        /// Lower corner.
        min: [f64; 2],
        /// Upper corner.
        max: [f64; 2],
        /// Co-parameter cells (default: the scene's).
        #[serde(default)]
        cells: Option<u32>,
    },
    /// An object resting on a surface; co-parameter = position along the surface.
    OnSurface {
        /// Family name.
        name: String,
        /// The object (a body flagged `object`).
        object: String,
        /// The surface.
        surface: String,
        /// The object point that rests on the line (object frame; default its origin).
        #[serde(default)]
        point: [f64; 2],
        /// Signed distance of that point from the surface line (left of from -> to).
        #[serde(default)]
        offset: f64,
        /// The object's world angle while it rests.
        #[serde(default)]
        angle: f64,
        /// Co-parameter cells (default: the scene's).
        #[serde(default)]
        cells: Option<u32>,
    },
    /// An object held by an end-effector; co-parameter = where along the object.
    Held {
        /// Family name.
        name: String,
        /// The end-effector.
        end_effector: String,
        /// The object.
        object: String,
        /// Start of the grasp segment in the object frame.
        from: [f64; 2],
        /// End of the grasp segment in the object frame.
        to: [f64; 2],
        /// Signed distance of the end-effector point from the grasp segment's line.
        #[serde(default)]
        offset: f64,
        /// The end-effector body's angle relative to the object (omit to leave it free).
        #[serde(default)]
        angle: Option<f64>,
        /// Co-parameter cells (default: the scene's).
        #[serde(default)]
        cells: Option<u32>,
    },
}

/// One `grasp_bar` family per bar for an end-effector, named `prefix + bar name`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspRuleFile {
    /// The end-effector.
    pub end_effector: String,
    /// Prefix of the generated family names.
    pub prefix: String,
    /// Only these bars (default: all).
    #[serde(default)]
    pub bars: Option<Vec<String>>,
}

/// `[edges]`: explicit edges and named rules.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EdgesFile {
    /// Rules: "bars_within_reach", "pick_place_handoff".
    #[serde(default)]
    pub rules: Vec<String>,
    /// For "bars_within_reach": largest distance between two bars grasped at once.
    #[serde(default)]
    pub bar_reach: Option<f64>,
    /// For "bars_within_reach": largest distance between a bar and an `in_box` box.
    #[serde(default)]
    pub box_reach: Option<f64>,
    /// Explicit directed edges `[from, to]`.
    #[serde(default)]
    pub list: Vec<[String; 2]>,
}

/// `[start]`: the start family and joint values by body name.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StartFile {
    /// The start family.
    pub family: String,
    /// Joint values: a number for a 1-coordinate joint, a list for a planar joint.
    pub joints: BTreeMap<String, JointValue>,
}

/// A joint's value(s).
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum JointValue {
    /// One coordinate.
    One(f64),
    /// Several coordinates.
    Many(Vec<f64>),
}

/// `[goal]`: a family and a box of its co-parameters (default the whole [0, 1]^d).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalFile {
    /// The goal family.
    pub family: String,
    /// Lower corner of the co-parameter box.
    #[serde(default)]
    pub lower: Option<Vec<f64>>,
    /// Upper corner of the co-parameter box.
    #[serde(default)]
    pub upper: Option<Vec<f64>>,
}
