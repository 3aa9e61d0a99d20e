//! [`Scene`]: a loaded scene, and its implementation of
//! [`MultiModalProblem`](multimodal_planner::MultiModalProblem) — bounds, families
//! (constraint and co-parameter map), validity per mode, the transition graph, start and
//! goal. The planner's generic projection does all sampling; nothing here samples.

use crate::collision::{Collider, ModeContacts};
use crate::families::{FrameInBox, SegmentContact};
use crate::geometry::Vec2;
use crate::kinematics::KinematicTree;
use crate::scene::PlannerSettings;
use crate::shapes::Shape;
use constraint_manifold::{Bounds, Constraint};
use multimodal_planner::{Mode, MultiModalProblem, Task};
use std::sync::Arc;
use transition_graph::{FamilyId, TransitionGraph};

/// A constraint that may be shared between threads.
pub(crate) type SharedConstraint = Box<dyn Constraint + Send + Sync>;

/// What a family constrains, by name (for reports and pictures).
#[derive(Debug, Clone, PartialEq)]
pub enum FamilyKind {
    /// An end-effector on a bar.
    GraspBar {
        /// The end-effector.
        end_effector: String,
        /// The bar.
        bar: String,
    },
    /// A body point in a box.
    InBox {
        /// The body.
        body: String,
        /// Lower corner.
        min: Vec2,
        /// Upper corner.
        max: Vec2,
    },
    /// An object on a surface.
    OnSurface {
        /// The object.
        object: String,
        /// The surface.
        surface: String,
    },
    /// An object held by an end-effector.
    Held {
        /// The end-effector.
        end_effector: String,
        /// The object.
        object: String,
    },
}

impl FamilyKind {
    /// The scene-file name of the kind.
    pub fn kind_name(&self) -> &'static str {
        match self {
            FamilyKind::GraspBar { .. } => "grasp_bar",
            FamilyKind::InBox { .. } => "in_box",
            FamilyKind::OnSurface { .. } => "on_surface",
            FamilyKind::Held { .. } => "held",
        }
    }
}

/// The primitive a family's fused leaf is evaluated from.
pub(crate) enum FusedLeaf {
    /// A segment contact (either part: both carry the whole contact).
    Contact(SegmentContact),
    /// A point in a box (the family has no rows).
    InBox(FrameInBox),
    /// No fused leaf (the fallback family): the planner uses the generic leaf.
    None,
}

/// One mode family of a scene.
pub(crate) struct Family {
    pub(crate) name: String,
    pub(crate) kind: FamilyKind,
    pub(crate) rows: SharedConstraint,
    pub(crate) map: SharedConstraint,
    /// The same family as one primitive, for [`MultiModalProblem::leaf_constraint`].
    pub(crate) fused: FusedLeaf,
    /// The collision rule of this family's modes: the shape pairs checked against each
    /// other, and what may touch (see [`crate::contact`]).
    pub(crate) contacts: ModeContacts,
}

/// A named end-effector point.
#[derive(Debug, Clone, PartialEq)]
pub struct EndEffector {
    /// Name.
    pub name: String,
    /// Body index.
    pub body: usize,
    /// Point in the body frame.
    pub point: Vec2,
}

/// A named world segment (bar or surface).
#[derive(Debug, Clone, PartialEq)]
pub struct NamedSegment {
    /// Name.
    pub name: String,
    /// Start.
    pub from: Vec2,
    /// End.
    pub to: Vec2,
}

/// A loaded scene: a multi-modal planning problem.
pub struct Scene {
    pub(crate) name: String,
    pub(crate) description: String,
    pub(crate) min_transitions: usize,
    pub(crate) tree: Arc<KinematicTree>,
    pub(crate) end_effectors: Vec<EndEffector>,
    pub(crate) objects: Vec<usize>,
    pub(crate) collider: Collider,
    pub(crate) families: Vec<Family>,
    pub(crate) graph: TransitionGraph,
    pub(crate) bounds: Bounds,
    pub(crate) task: Task,
    pub(crate) obstacles: Vec<(String, Shape)>,
    pub(crate) bars: Vec<NamedSegment>,
    pub(crate) surfaces: Vec<NamedSegment>,
    pub(crate) fallback: Family,
    /// The deepest overlap allowed where a mode allows contact (scene length units).
    pub(crate) contact_tolerance: f64,
    /// The `[planner]` settings of the file (none set: the defaults).
    pub(crate) planner: PlannerSettings,
}

impl std::fmt::Debug for Scene {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Scene")
            .field("name", &self.name)
            .field("dof", &self.tree.dof())
            .field("families", &self.families.len())
            .field("edges", &self.graph.edge_count())
            .field("obstacles", &self.obstacles.len())
            .finish_non_exhaustive()
    }
}

impl Scene {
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

    /// The kinematic tree (robot and objects).
    pub fn tree(&self) -> &KinematicTree {
        &self.tree
    }

    /// Number of configuration coordinates.
    pub fn dof(&self) -> usize {
        self.tree.dof()
    }

    /// The end-effectors.
    pub fn end_effectors(&self) -> &[EndEffector] {
        &self.end_effectors
    }

    /// Body indices of the movable objects.
    pub fn objects(&self) -> &[usize] {
        &self.objects
    }

    /// The collision checker.
    pub fn collider(&self) -> &Collider {
        &self.collider
    }

    /// Family names in id order.
    pub fn family_names(&self) -> impl Iterator<Item = &str> {
        self.families.iter().map(|f| f.name.as_str())
    }

    /// What family `id` constrains (`None` for an id not in the graph).
    pub fn family_kind(&self, id: FamilyId) -> Option<&FamilyKind> {
        self.families.get(id.index()).map(|f| &f.kind)
    }

    /// The static obstacles with their names.
    pub fn obstacles(&self) -> &[(String, Shape)] {
        &self.obstacles
    }

    /// The bars.
    pub fn bars(&self) -> &[NamedSegment] {
        &self.bars
    }

    /// The surfaces.
    pub fn surfaces(&self) -> &[NamedSegment] {
        &self.surfaces
    }

    /// The deepest overlap allowed between a pair that may touch (a holder and the object
    /// at its grasp's transitions, a resting object and its surface's supports), in scene
    /// length units: the file's `contact_tolerance`, by default 1e-3 of the scene's scale.
    pub fn contact_tolerance(&self) -> f64 {
        self.contact_tolerance
    }

    fn family(&self, id: FamilyId) -> &Family {
        self.families.get(id.index()).unwrap_or(&self.fallback)
    }

    /// Whether `q` is collision-free in the modes of `family` (also false for a `q` of the
    /// wrong length or with a non-finite entry).
    pub fn is_collision_free(&self, q: &[f64], family: FamilyId) -> bool {
        if q.len() != self.tree.dof() || q.iter().any(|x| !x.is_finite()) {
            return false;
        }
        // The frames of a projection that just converged to `q` (the leaf constraint's
        // bodies) are reused: only the other bodies are computed.
        let contacts = &self.family(family).contacts;
        !self.tree.with_frames(q, self.tree.body_count(), |frames| {
            self.collider.collides(frames, contacts)
        })
    }

    /// Human-readable reasons why `q` collides in `family` (empty when it does not).
    pub fn collision_report(&self, q: &[f64], family: FamilyId) -> Vec<String> {
        let frames = self.tree.forward(q);
        let contacts = &self.family(family).contacts;
        let mut out = Vec::new();
        for (i, s) in self.collider.shapes().iter().enumerate() {
            for o in self.collider.obstacle_hits(&frames, i, contacts) {
                out.push(format!(
                    "body '{}' hits obstacle '{}'",
                    self.body_name(s.body),
                    self.obstacle_name(o)
                ));
            }
        }
        let shapes = self.collider.shapes();
        for (i, j) in self.collider.colliding_pairs(&frames, contacts) {
            if let (Some(a), Some(b)) = (shapes.get(i as usize), shapes.get(j as usize)) {
                out.push(format!(
                    "body '{}' hits body '{}'",
                    self.body_name(a.body),
                    self.body_name(b.body)
                ));
            }
        }
        out
    }

    /// The bodies at `q` closer than the contact tolerance to an obstacle they may not
    /// touch in `family`'s modes, without hitting it: (body, obstacle, distance), by name.
    /// Such a configuration is valid, but only just (the start's preflight warning).
    pub fn near_misses(&self, q: &[f64], family: FamilyId) -> Vec<(String, String, f64)> {
        if q.len() != self.tree.dof() || q.iter().any(|x| !x.is_finite()) {
            return Vec::new();
        }
        let frames = self.tree.forward(q);
        let shapes = self.collider.shapes();
        self.collider
            .near_misses(
                &frames,
                &self.family(family).contacts,
                self.contact_tolerance,
            )
            .into_iter()
            .map(|(s, o, d)| {
                let body = shapes
                    .get(s)
                    .map_or("?".to_string(), |s| self.body_name(s.body));
                (body, self.obstacle_name(o), d)
            })
            .collect()
    }

    fn body_name(&self, b: usize) -> String {
        self.tree.body_name(b).unwrap_or("?").to_string()
    }

    fn obstacle_name(&self, o: usize) -> String {
        self.obstacles
            .get(o)
            .map_or("?", |x| x.0.as_str())
            .to_string()
    }
}

impl MultiModalProblem for Scene {
    fn name(&self) -> &str {
        &self.name
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn graph(&self) -> &TransitionGraph {
        &self.graph
    }

    fn family_constraint(&self, family: FamilyId) -> &dyn Constraint {
        &*self.family(family).rows
    }

    fn coparameter_map(&self, family: FamilyId) -> &dyn Constraint {
        &*self.family(family).map
    }

    /// The fused leaf of `mode`: rows [F(q); pi(q) - theta] in the generic leaf's order and
    /// with its values, from one forward-kinematics pass per evaluation instead of one per
    /// part. `None` (the planner then builds the generic leaf, which refuses it too) when
    /// theta has the wrong length or the family is not in the graph.
    fn leaf_constraint(&self, mode: &Mode) -> Option<Box<dyn Constraint + '_>> {
        let family = self.families.get(mode.family.index())?;
        match (&family.fused, mode.theta.as_slice()) {
            (FusedLeaf::Contact(c), &[t]) => Some(Box::new(c.leaf(t))),
            (FusedLeaf::InBox(m), &[a, b]) => Some(Box::new(m.leaf([a, b]))),
            _ => None,
        }
    }

    fn is_valid(&self, q: &[f64], mode: &Mode) -> bool {
        self.is_collision_free(q, mode.family)
    }

    fn task(&self) -> &Task {
        &self.task
    }
}
