//! The scene file format: plain serde structs mirroring the TOML, every table with
//! `deny_unknown_fields`, so that a misspelt key is an error and not a silent default, and
//! every fixed-length array read by [`Exact`], so that `to = [1, 2, 3.1]` for a point is an
//! error too (serde's arrays ignore extra elements of a TOML array).
//! Every number is read as a [`Num`]: a TOML number, or an expression string (`"pi/2"`)
//! over `pi` and the scene's `[constants]` ([`constants`](super::constants)). A `[robot]`
//! may `include` a robot file ([`include`](super::include)) and set its joints' `limits`.
//! Meaning and checks live in the loader (`build/`); see `domains/README.md` for a guide.
//! A 3-D scene (one whose `[robot]` names a URDF) shares the top-level keys, the edges,
//! start, goal and grasp rules, and the segment type, and is read by
//! [`spatial_format`](super::spatial_format).

use super::constants::{Num, num, opt_num, opt_nums};
use crate::shapes::Shape;
use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer};
use std::collections::BTreeMap;
use std::fmt;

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
    /// The deepest overlap allowed where a mode allows contact (a holder and the object it
    /// grasps at that grasp's transitions, a resting object and its surface's supports), in
    /// scene length units; default 1e-3 of the scene's scale.
    #[serde(default, deserialize_with = "opt_num")]
    pub contact_tolerance: Option<f64>,
    /// `[constants]`: named numbers and expressions, read by
    /// [`Constants`](super::constants::Constants) before the rest of the file.
    #[serde(default)]
    pub constants: BTreeMap<String, toml::Value>,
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
    /// `[planner]`: planner settings this scene is solved with by default (the fields of
    /// `PlannerConfig`, every one optional); read and checked by
    /// [`planner`](super::planner), not part of the scene's meaning.
    #[serde(default)]
    pub planner: Option<toml::Table>,
}

/// `[robot]`: bodies in parent-before-child order, and named end-effector points; a robot
/// file has the same keys at its top level.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotFile {
    /// A robot file whose bodies and end-effectors come first, relative to this file
    /// (resolved by the loader before the scene is read; see [`include`](super::include)).
    #[serde(default)]
    pub include: Option<String>,
    /// Joint limits replacing an included body's, by body name (same form as the joint's
    /// `limits`); applied when the include is resolved.
    #[serde(default)]
    pub limits: BTreeMap<String, toml::Value>,
    /// `[[robot.body]]` entries.
    #[serde(default)]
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
    #[serde(default, deserialize_with = "exact")]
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
    /// Rotation; `limits = [lower, upper]`, or `continuous = true` for a joint without
    /// limits (its angle on the circle, `limits` one turn, [-pi, pi] when left out).
    Revolute {
        /// Angle limits (required unless `continuous`).
        #[serde(default, deserialize_with = "exact_some")]
        limits: Option<[f64; 2]>,
        /// Whether the joint turns without limits: its angle wraps (see
        /// [`CoordinateKind::Continuous`](constraint_manifold::CoordinateKind::Continuous)).
        #[serde(default)]
        continuous: bool,
    },
    /// Translation along `axis` (joint frame); `limits = [lower, upper]`.
    Prismatic {
        /// Axis (normalised by the loader; must be non-zero).
        #[serde(deserialize_with = "exact")]
        axis: [f64; 2],
        /// Displacement limits.
        #[serde(deserialize_with = "exact")]
        limits: [f64; 2],
    },
    /// Free planar motion; `limits = [[x_lo, x_hi], [y_lo, y_hi], [angle_lo, angle_hi]]`.
    Planar {
        /// Limits of x, y and the angle.
        #[serde(deserialize_with = "exact_rows")]
        limits: [[f64; 2]; 3],
    },
}

/// A solid as a scene file writes it: `{ type = "capsule" | "cuboid" | "ball", name = ...,
/// <the fields of that [`Shape`]> }`. `name` is optional (used in messages and pictures), a
/// cuboid's `angle` defaults to 0, and any other key is an error.
///
/// The shape itself is the crate's one [`Shape`]; only the file's syntax lives here, in
/// [`ShapeFile`]'s `Deserialize`, which reads the table the way serde's derive reads an
/// internally tagged enum (so errors keep the same locations and messages).
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeFile {
    /// Optional name.
    pub name: Option<String>,
    /// The solid (a capsule, cuboid or ball).
    pub shape: Shape,
}

/// The `type`s a file may give a shape (only solids), and the keys each one takes.
const SOLIDS: &[(&str, &[&str])] = &[
    ("capsule", &["name", "from", "to", "radius"]),
    ("cuboid", &["name", "center", "half_extents", "angle"]),
    ("ball", &["name", "center", "radius"]),
];
const SOLID_NAMES: &[&str] = &["capsule", "cuboid", "ball"];

/// The value of a shape's `type` key: an index into [`SOLIDS`].
struct SolidKind(usize);

impl<'de> Deserialize<'de> for SolidKind {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Kind;
        impl Visitor<'_> for Kind {
            type Value = SolidKind;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("variant identifier")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<SolidKind, E> {
                SOLID_NAMES
                    .iter()
                    .position(|k| *k == v)
                    .map(SolidKind)
                    .ok_or_else(|| E::unknown_variant(v, SOLID_NAMES))
            }
        }
        d.deserialize_identifier(Kind)
    }
}

impl<'de> Deserialize<'de> for ShapeFile {
    /// Like serde's derive for an internally tagged enum: the table is collected first (an
    /// error in `type`, or its absence, is located inside the table), then read as the
    /// kind it names (an error there is located where the table stands).
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let Tagged { kind, entries } = d.deserialize_any(TaggedVisitor)?;
        let (_, keys) = SOLIDS[kind];
        // Every kind's keys are `name`, one or two points, then one number.
        let mut name = None;
        let mut points: [Option<[f64; 2]>; 2] = [None; 2];
        let mut number = None;
        for (key, value) in entries {
            let Some(k) = keys.iter().position(|k| *k == key) else {
                return Err(de::Error::unknown_field(&key, keys));
            };
            match key.as_str() {
                "name" => name = Some(value_as::<String, D::Error>(value)?),
                "radius" | "angle" => number = Some(value_as::<Num, D::Error>(value)?.0),
                _ => {
                    let point = value_as::<Exact<Num, 2>, D::Error>(value)?.0;
                    points[k - 1] = Some(point.map(|n| n.0));
                }
            }
        }
        let need = |i: usize| de::Error::missing_field(keys[i]);
        let shape = match kind {
            0 => Shape::Capsule {
                from: points[0].ok_or_else(|| need(1))?,
                to: points[1].ok_or_else(|| need(2))?,
                radius: number.ok_or_else(|| need(3))?,
            },
            1 => Shape::Cuboid {
                center: points[0].ok_or_else(|| need(1))?,
                half_extents: points[1].ok_or_else(|| need(2))?,
                angle: number.unwrap_or(0.0),
            },
            _ => Shape::Ball {
                center: points[0].ok_or_else(|| need(1))?,
                radius: number.ok_or_else(|| need(2))?,
            },
        };
        Ok(ShapeFile { name, shape })
    }
}

/// A shape table as collected: its kind and its other entries in file order.
struct Tagged {
    kind: usize,
    entries: Vec<(String, toml::Value)>,
}

struct TaggedVisitor;

impl<'de> Visitor<'de> for TaggedVisitor {
    type Value = Tagged;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("internally tagged enum ShapeFile")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Tagged, A::Error> {
        let mut kind = None;
        let mut entries = Vec::new();
        while let Some(key) = map.next_key::<String>()? {
            if key == "type" {
                kind = Some(map.next_value::<SolidKind>()?.0);
            } else {
                entries.push((key, map.next_value()?));
            }
        }
        let kind = kind.ok_or_else(|| de::Error::missing_field("type"))?;
        Ok(Tagged { kind, entries })
    }
}

/// `value` as a `T`, with the parser's message (the caller's deserializer adds the place).
fn value_as<T: serde::de::DeserializeOwned, E: de::Error>(value: toml::Value) -> Result<T, E> {
    T::deserialize(value).map_err(|e| E::custom(e.message()))
}

/// An array of exactly `N` elements: like serde's `[T; N]`, except that extra elements are
/// an error ("invalid length 3, expected an array of length 2") instead of being dropped.
#[derive(Debug, Clone, PartialEq)]
pub struct Exact<T, const N: usize>(pub [T; N]);

/// What an [`Exact`] expects, for serde's messages.
struct ArrayOf(usize);

impl de::Expected for ArrayOf {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "an array of length {}", self.0)
    }
}

impl<'de, T: Deserialize<'de>, const N: usize> Deserialize<'de> for Exact<T, N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Vec::<T>::deserialize(d)?;
        let len = v.len();
        <[T; N]>::try_from(v)
            .map(Exact)
            .map_err(|_| de::Error::invalid_length(len, &ArrayOf(N)))
    }
}

/// `deserialize_with` for a `[f64; N]` field read as an [`Exact`] of [`Num`]s.
pub(crate) fn exact<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<[f64; N], D::Error> {
    Exact::<Num, N>::deserialize(d).map(|e| e.0.map(|n| n.0))
}

/// `deserialize_with` for an optional `[f64; N]` field (absent: `None`, by `default`).
fn exact_some<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Option<[f64; N]>, D::Error> {
    exact(d).map(Some)
}

/// `deserialize_with` for planar limits, `[[f64; 2]; 3]`, every level exact.
fn exact_rows<'de, D: Deserializer<'de>>(d: D) -> Result<[[f64; 2]; 3], D::Error> {
    Exact::<Exact<Num, 2>, 3>::deserialize(d).map(|e| e.0.map(|row| row.0.map(|n| n.0)))
}

/// `deserialize_with` for a list of `[from, to]` pairs, each exactly two names.
pub(crate) fn exact_pairs<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<[String; 2]>, D::Error> {
    Vec::<Exact<String, 2>>::deserialize(d).map(|v| v.into_iter().map(|e| e.0).collect())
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
    #[serde(default, deserialize_with = "exact")]
    pub point: [f64; 2],
}

/// A named segment (a bar or a surface) with end points of `N` coordinates: 2 in planar
/// scenes, 3 in 3-D ones.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentFile<const N: usize = 2> {
    /// Unique name.
    pub name: String,
    /// Start point.
    #[serde(deserialize_with = "exact")]
    pub from: [f64; N],
    /// End point.
    #[serde(deserialize_with = "exact")]
    pub to: [f64; N],
}

/// A `grasp_bar` family, the same in 2-D and 3-D scenes: an end-effector point on a bar;
/// co-parameter = position along the bar.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspBarFile {
    /// Family name.
    pub name: String,
    /// The end-effector.
    pub end_effector: String,
    /// The bar.
    pub bar: String,
    /// Co-parameter cells (default: the scene's).
    #[serde(default)]
    pub cells: Option<u32>,
}

/// A mode family: `kind = "grasp_bar" | "in_box" | "on_surface" | "held"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum FamilyFile {
    /// An end-effector point on a bar; co-parameter = position along the bar.
    GraspBar(GraspBarFile),
    /// A body point in a box; co-parameter = position in the box.
    InBox {
        /// Family name.
        name: String,
        /// The body.
        body: String,
        /// The point in the body frame (default its origin).
        #[serde(default, deserialize_with = "exact")]
        point: [f64; 2],
        /// Lower corner.
        #[serde(deserialize_with = "exact")]
        min: [f64; 2],
        /// Upper corner.
        #[serde(deserialize_with = "exact")]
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
        #[serde(default, deserialize_with = "exact")]
        point: [f64; 2],
        /// Signed distance of that point from the surface line (left of from -> to).
        #[serde(default, deserialize_with = "num")]
        offset: f64,
        /// The object's world angle while it rests.
        #[serde(default, deserialize_with = "num")]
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
        #[serde(deserialize_with = "exact")]
        from: [f64; 2],
        /// End of the grasp segment in the object frame.
        #[serde(deserialize_with = "exact")]
        to: [f64; 2],
        /// Signed distance of the end-effector point from the grasp segment's line.
        #[serde(default, deserialize_with = "num")]
        offset: f64,
        /// The end-effector body's angle relative to the object (omit to leave it free).
        #[serde(default, deserialize_with = "opt_num")]
        angle: Option<f64>,
        /// Co-parameter cells (default: the scene's).
        #[serde(default)]
        cells: Option<u32>,
    },
}

impl FamilyFile {
    /// The family's name.
    pub fn name(&self) -> &str {
        match self {
            FamilyFile::GraspBar(GraspBarFile { name, .. })
            | FamilyFile::InBox { name, .. }
            | FamilyFile::OnSurface { name, .. }
            | FamilyFile::Held { name, .. } => name,
        }
    }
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
    #[serde(default, deserialize_with = "opt_num")]
    pub bar_reach: Option<f64>,
    /// For "bars_within_reach": largest distance between a bar and an `in_box` box.
    #[serde(default, deserialize_with = "opt_num")]
    pub box_reach: Option<f64>,
    /// For "bars_within_reach", instead of `bar_reach` and `box_reach`: each
    /// end-effector's reach by name. Two bars are within reach of two end-effectors when
    /// they are at most the sum of their reaches apart; a box is within reach of a bar
    /// when it is at most the reach of the end-effector holding that bar from it.
    #[serde(default)]
    pub reach: BTreeMap<String, Num>,
    /// Explicit directed edges `[from, to]`.
    #[serde(default, deserialize_with = "exact_pairs")]
    pub list: Vec<[String; 2]>,
    /// Directed edges `[from, to]` a rule made that the graph must not have.
    #[serde(default, deserialize_with = "exact_pairs")]
    pub exclude: Vec<[String; 2]>,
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

/// A joint's value(s), each a [`Num`].
#[derive(Debug, Clone, PartialEq)]
pub enum JointValue {
    /// One coordinate.
    One(f64),
    /// Several coordinates.
    Many(Vec<f64>),
}

impl<'de> Deserialize<'de> for JointValue {
    /// A list is [`JointValue::Many`], anything else one [`Num`] (so that a bad number or
    /// expression is reported as itself, not as "no variant matched").
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        match toml::Value::deserialize(d)? {
            toml::Value::Array(items) => items
                .into_iter()
                .map(|v| value_as::<Num, D::Error>(v).map(|n| n.0))
                .collect::<Result<_, _>>()
                .map(JointValue::Many),
            one => value_as::<Num, D::Error>(one).map(|n| JointValue::One(n.0)),
        }
    }
}

/// `[goal]`: a family and a box of its co-parameters (default the whole [0, 1]^d).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalFile {
    /// The goal family.
    pub family: String,
    /// Lower corner of the co-parameter box.
    #[serde(default, deserialize_with = "opt_nums")]
    pub lower: Option<Vec<f64>>,
    /// Upper corner of the co-parameter box.
    #[serde(default, deserialize_with = "opt_nums")]
    pub upper: Option<Vec<f64>>,
}
