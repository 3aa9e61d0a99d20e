//! [`SpatialScene`]: a loaded 3-D scene (a URDF robot among parry3d obstacles, bars in
//! space) and its implementation of [`MultiModalProblem`]. The robot, its kinematics,
//! collision checking and family constraints are `robot3d`'s; this module holds them
//! together as a problem, as [`Scene`](crate::Scene) does for planar robots. Every
//! family's rows end with the unit-norm rows of the floating joints' quaternions
//! ([`robot3d::UnitQuaternions`]), so every leaf and transition keeps them unit. Validity
//! is the collider's check under the mode family's contact rule (see [`crate::contact`]:
//! what the family's task and its neighbours' may touch, within the scene's contact
//! tolerance). Nothing here samples: the planner's generic projection does.

mod reach;

pub(crate) use reach::SPATIAL;

use crate::families::NoRows;
use crate::problem::SharedConstraint;
use crate::scene::PlannerSettings;
use constraint_manifold::{Bounds, Constraint};
use multimodal_planner::{Mode, MultiModalProblem, Task};
use robot3d::families::Rectangle;
use robot3d::{Collider, Contact, ContactRule, Robot, Vec3};
use std::sync::Arc;
use transition_graph::{FamilyId, TransitionGraph};

/// What a 3-D family constrains, by name (for reports).
#[derive(Debug, Clone, PartialEq)]
pub enum SpatialFamilyKind {
    /// An end-effector on a bar.
    GraspBar {
        /// The end-effector.
        end_effector: String,
        /// The bar.
        bar: String,
    },
    /// A link point in an axis-aligned box.
    InBox {
        /// The link.
        link: String,
        /// Lower corner.
        min: Vec3,
        /// Upper corner.
        max: Vec3,
    },
    /// An object resting on a rectangle.
    OnRectangle {
        /// The object.
        object: String,
        /// The rectangle (a corner and two edges).
        rectangle: Rectangle,
    },
    /// An object held by an end-effector.
    Held {
        /// The end-effector.
        end_effector: String,
        /// The object.
        object: String,
    },
}

impl SpatialFamilyKind {
    /// The scene-file name of the kind.
    pub fn kind_name(&self) -> &'static str {
        match self {
            SpatialFamilyKind::GraspBar { .. } => "grasp_bar",
            SpatialFamilyKind::InBox { .. } => "in_box",
            SpatialFamilyKind::OnRectangle { .. } => "on_rectangle",
            SpatialFamilyKind::Held { .. } => "held",
        }
    }

    /// The object the family rests or holds, if any.
    pub fn object(&self) -> Option<&str> {
        match self {
            SpatialFamilyKind::OnRectangle { object, .. }
            | SpatialFamilyKind::Held { object, .. } => Some(object),
            SpatialFamilyKind::GraspBar { .. } | SpatialFamilyKind::InBox { .. } => None,
        }
    }
}

/// One mode family of a 3-D scene.
pub(crate) struct SpatialFamily {
    pub(crate) name: String,
    pub(crate) kind: SpatialFamilyKind,
    /// The family's rows stacked over the unit-quaternion rows.
    pub(crate) rows: SharedConstraint,
    pub(crate) map: SharedConstraint,
    /// The collision rule of this family's modes: what may touch, and which pairs are
    /// exempt (see [`crate::contact`]).
    pub(crate) contacts: ContactRule,
}

/// A named link point of a 3-D scene.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkPoint {
    /// Name.
    pub name: String,
    /// Link index in the robot.
    pub link: usize,
    /// Point in the link frame.
    pub point: Vec3,
    /// Link-frame axis kept perpendicular to a grasped bar, if any.
    pub perpendicular: Option<Vec3>,
}

/// A movable object of a 3-D scene: a link of the scene's robot on a floating joint (its
/// seven coordinates start at `first_coordinate`).
#[derive(Debug, Clone, PartialEq)]
pub struct SpatialObject {
    /// Name (its link's and joint's).
    pub name: String,
    /// Link index in the robot.
    pub link: usize,
    /// Index of its first coordinate (x; then y, z, qw, qx, qy, qz).
    pub first_coordinate: usize,
}

/// A named 3-D segment (a bar).
#[derive(Debug, Clone, PartialEq)]
pub struct Segment3 {
    /// Name.
    pub name: String,
    /// Start.
    pub from: Vec3,
    /// End.
    pub to: Vec3,
}

/// A loaded 3-D scene: a multi-modal planning problem of a URDF robot.
pub struct SpatialScene {
    pub(crate) name: String,
    pub(crate) description: String,
    pub(crate) min_transitions: usize,
    /// The URDF as the scene file names it.
    pub(crate) urdf: String,
    pub(crate) robot: Arc<Robot>,
    pub(crate) collider: Collider,
    pub(crate) end_effectors: Vec<LinkPoint>,
    pub(crate) bars: Vec<Segment3>,
    pub(crate) objects: Vec<SpatialObject>,
    pub(crate) families: Vec<SpatialFamily>,
    /// The rows and the map of a family id outside the graph: none.
    pub(crate) no_rows: NoRows,
    pub(crate) graph: TransitionGraph,
    pub(crate) bounds: Bounds,
    pub(crate) task: Task,
    /// The deepest overlap allowed where a mode allows contact (metres).
    pub(crate) contact_tolerance: f64,
    /// The `[planner]` settings of the file (none set: the defaults).
    pub(crate) planner: PlannerSettings,
}

impl std::fmt::Debug for SpatialScene {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SpatialScene")
            .field("name", &self.name)
            .field("urdf", &self.urdf)
            .field("dof", &self.robot.dof())
            .field("families", &self.families.len())
            .field("edges", &self.graph.edge_count())
            .finish_non_exhaustive()
    }
}

impl SpatialScene {
    /// The one-line description from the file.
    pub fn description(&self) -> &str {
        &self.description
    }

    /// The fewest mode transitions a solution needs, as the file states.
    pub fn min_transitions(&self) -> usize {
        self.min_transitions
    }

    /// The planner settings the file's `[planner]` table sets over the defaults: the base
    /// configuration of a solve of this scene.
    pub fn planner(&self) -> &PlannerSettings {
        &self.planner
    }

    /// The URDF file as the scene names it (relative to the scene file).
    pub fn urdf(&self) -> &str {
        &self.urdf
    }

    /// The robot, with the scene's objects as links on floating joints after the URDF's.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// Number of configuration coordinates.
    pub fn dof(&self) -> usize {
        self.robot.dof()
    }

    /// The collision checker (robot, objects and obstacles).
    pub fn collider(&self) -> &Collider {
        &self.collider
    }

    /// The named link points.
    pub fn end_effectors(&self) -> &[LinkPoint] {
        &self.end_effectors
    }

    /// The bars.
    pub fn bars(&self) -> &[Segment3] {
        &self.bars
    }

    /// The movable objects.
    pub fn objects(&self) -> &[SpatialObject] {
        &self.objects
    }

    /// What family `id` constrains (`None` for an id not in the graph).
    pub fn family_kind(&self, id: FamilyId) -> Option<&SpatialFamilyKind> {
        self.families.get(id.index()).map(|f| &f.kind)
    }

    /// The deepest overlap allowed between a pair that may touch (a gripper link and the
    /// object at its grasp's transitions, a resting object and the obstacles under its
    /// rectangle), in metres: the file's `contact_tolerance`, by default 1e-3 of the
    /// scene's scale.
    pub fn contact_tolerance(&self) -> f64 {
        self.contact_tolerance
    }

    /// The collision rule of `family`'s modes (the strict rule for an id not in the
    /// graph).
    pub fn contact_rule(&self, family: FamilyId) -> &ContactRule {
        self.families
            .get(family.index())
            .map_or(self.collider.strict_rule(), |f| &f.contacts)
    }

    /// Whether `q` is collision-free in the modes of `family` (false for a `q` of the wrong
    /// length or with a non-finite entry).
    pub fn is_collision_free(&self, q: &[f64], family: FamilyId) -> bool {
        self.collider.is_valid_with(q, self.contact_rule(family))
    }

    /// Human-readable collisions at `q` in the modes of `family` (empty when it is
    /// collision-free there).
    pub fn collision_report(&self, q: &[f64], family: FamilyId) -> Vec<String> {
        match self.collider.collisions_with(q, self.contact_rule(family)) {
            Err(e) => vec![e.to_string()],
            Ok(contacts) => contacts
                .into_iter()
                .map(|c| match c {
                    Contact::Obstacle { link, obstacle } => {
                        format!("link '{link}' hits obstacle '{obstacle}'")
                    }
                    Contact::SelfCollision { a, b } => format!("link '{a}' hits link '{b}'"),
                })
                .collect(),
        }
    }
}

impl SpatialScene {
    /// The links at `q` closer than the contact tolerance to an obstacle they may not touch
    /// in `family`'s modes, without hitting it: (link, obstacle, distance), by name. Such a
    /// configuration is valid, but only just (the start's preflight warning, as for planar
    /// scenes). Nothing for a configuration the robot cannot place.
    pub fn near_misses(&self, q: &[f64], family: FamilyId) -> Vec<(String, String, f64)> {
        self.collider
            .near_misses(q, self.contact_rule(family), self.contact_tolerance)
            .map(|m| {
                m.into_iter()
                    .map(|m| (m.link, m.obstacle, m.distance))
                    .collect()
            })
            .unwrap_or_default()
    }
}

impl MultiModalProblem for SpatialScene {
    fn name(&self) -> &str {
        &self.name
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn graph(&self) -> &TransitionGraph {
        &self.graph
    }

    /// The family's rows; none for an id not in the graph.
    fn family_constraint(&self, family: FamilyId) -> &dyn Constraint {
        let none: &dyn Constraint = &self.no_rows;
        self.families.get(family.index()).map_or(none, |f| &*f.rows)
    }

    /// The family's co-parameter map; no rows for an id not in the graph.
    fn coparameter_map(&self, family: FamilyId) -> &dyn Constraint {
        let none: &dyn Constraint = &self.no_rows;
        self.families.get(family.index()).map_or(none, |f| &*f.map)
    }

    /// Collision-free among the obstacles and with itself, objects included, under the
    /// mode family's contact rule ([`is_collision_free`](SpatialScene::is_collision_free)).
    /// False for a `q` of the wrong length or with a non-finite entry.
    fn is_valid(&self, q: &[f64], mode: &Mode) -> bool {
        self.is_collision_free(q, mode.family)
    }

    fn task(&self) -> &Task {
        &self.task
    }
}
