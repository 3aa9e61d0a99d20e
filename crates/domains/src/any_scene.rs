//! [`AnyScene`]: a loaded scene of either kind — planar ([`Scene`]) or 3-D
//! ([`SpatialScene`]) — as one [`MultiModalProblem`], which is what the front door holds.
//! Each problem method is the inner scene's; nothing is computed here.

use crate::draw::DrawItem;
use crate::problem::Scene;
use crate::scene::PlannerSettings;
use crate::spatial::SpatialScene;
use constraint_manifold::{Bounds, Constraint};
use multimodal_planner::{Mode, MultiModalProblem, Task};
use transition_graph::{FamilyId, TransitionGraph};

/// A planar or a 3-D scene.
#[derive(Debug)]
pub enum AnyScene {
    /// A planar robot of hand-written bodies (parry2d).
    Planar(Scene),
    /// A URDF robot in 3-D (robot3d, parry3d).
    Spatial(SpatialScene),
}

impl From<Scene> for AnyScene {
    fn from(s: Scene) -> Self {
        AnyScene::Planar(s)
    }
}

impl From<SpatialScene> for AnyScene {
    fn from(s: SpatialScene) -> Self {
        AnyScene::Spatial(s)
    }
}

impl AnyScene {
    /// The problem itself, of either kind.
    fn problem(&self) -> &dyn MultiModalProblem {
        match self {
            AnyScene::Planar(s) => s,
            AnyScene::Spatial(s) => s,
        }
    }

    /// The planar scene, if it is one.
    pub fn planar(&self) -> Option<&Scene> {
        match self {
            AnyScene::Planar(s) => Some(s),
            AnyScene::Spatial(_) => None,
        }
    }

    /// The 3-D scene, if it is one.
    pub fn spatial(&self) -> Option<&SpatialScene> {
        match self {
            AnyScene::Spatial(s) => Some(s),
            AnyScene::Planar(_) => None,
        }
    }

    /// The one-line description from the file.
    pub fn description(&self) -> &str {
        match self {
            AnyScene::Planar(s) => s.description(),
            AnyScene::Spatial(s) => s.description(),
        }
    }

    /// The fewest mode transitions a solution needs, as the file states.
    pub fn min_transitions(&self) -> usize {
        match self {
            AnyScene::Planar(s) => s.min_transitions(),
            AnyScene::Spatial(s) => s.min_transitions(),
        }
    }

    /// The planner settings of the scene's `[planner]` table over the defaults (see
    /// [`PlannerSettings`]).
    pub fn planner(&self) -> &PlannerSettings {
        match self {
            AnyScene::Planar(s) => s.planner(),
            AnyScene::Spatial(s) => s.planner(),
        }
    }

    /// Number of configuration coordinates.
    pub fn dof(&self) -> usize {
        self.bounds().dim()
    }

    /// The static geometry for planar pictures (empty for a 3-D scene: its pictures are
    /// not drawn yet).
    pub fn static_geometry(&self) -> Vec<DrawItem> {
        self.planar().map_or_else(Vec::new, Scene::static_geometry)
    }

    /// The robot's planar shapes at `q` (empty for a 3-D scene).
    pub fn shapes_at(&self, q: &[f64]) -> Vec<DrawItem> {
        self.planar().map_or_else(Vec::new, |s| s.shapes_at(q))
    }
}

impl MultiModalProblem for AnyScene {
    fn name(&self) -> &str {
        self.problem().name()
    }

    fn bounds(&self) -> &Bounds {
        self.problem().bounds()
    }

    fn distance_weights(&self) -> Option<&[f64]> {
        self.problem().distance_weights()
    }

    fn graph(&self) -> &TransitionGraph {
        self.problem().graph()
    }

    fn family_constraint(&self, family: FamilyId) -> &dyn Constraint {
        self.problem().family_constraint(family)
    }

    fn coparameter_map(&self, family: FamilyId) -> &dyn Constraint {
        self.problem().coparameter_map(family)
    }

    fn leaf_constraint(&self, mode: &Mode) -> Option<Box<dyn Constraint + '_>> {
        self.problem().leaf_constraint(mode)
    }

    fn is_valid(&self, q: &[f64], mode: &Mode) -> bool {
        self.problem().is_valid(q, mode)
    }

    fn task(&self) -> &Task {
        self.problem().task()
    }
}
