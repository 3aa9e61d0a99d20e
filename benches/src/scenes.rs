//! The harness's scene list: the shipped scenes (loaded through the library door,
//! [`leadplan::scene::load`]) and the built-in toy, and which figure each scene belongs
//! to: the paper's Figs. 3-5, and the 3-D figure beyond the paper, whose scenes are
//! every shipped 3-D scene ([`spatial_scenes`]: a 3-D scene `domains` ships joins it
//! without an edit here). Everything else in the harness sees a scene only as a shared
//! [`MultiModalProblem`] and its planner settings ([`Scene::config`]).

use domains::PlannerSettings;
use multimodal_planner::{LeafPlannerKind, MultiModalProblem, PlannerConfig};
use std::sync::Arc;
use thiserror::Error;

use crate::toy::{TOY_SCENE, ToyLines};

/// A loaded scene, shareable across the rayon workers of a run.
pub type SharedProblem = Arc<dyn MultiModalProblem>;

/// The scenes of the full protocol, in the order of the paper's figures.
pub const PAPER_SCENES: [&str; 8] = [
    "long-monkey-6",
    "long-monkey-9",
    "long-monkey-12",
    "lateral-monkey-1",
    "lateral-monkey-2",
    "lateral-monkey-3",
    "tall-handoff",
    "simple-monkey",
];

/// The shipped 3-D scenes (URDF robots in parry3d scenes), in `domains`' order: the
/// scenes of [`Figure::Spatial`]. The list is `domains::shipped_spatial_scenes`, the one
/// place a shipped 3-D scene is named.
#[must_use]
pub fn spatial_scenes() -> Vec<&'static str> {
    domains::shipped_spatial_scenes()
        .iter()
        .map(|(name, _)| *name)
        .collect()
}

/// The scenes of the default protocol: the paper's ([`PAPER_SCENES`]), then the 3-D ones
/// ([`spatial_scenes`]).
#[must_use]
pub fn protocol_scenes() -> Vec<&'static str> {
    PAPER_SCENES
        .iter()
        .copied()
        .chain(spatial_scenes())
        .collect()
}

/// A figure: one of the paper's experiments section, or the 3-D one beyond the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Figure {
    /// Fig. 3: long monkey, 6 / 9 / 12 bars.
    Fig3,
    /// Fig. 4: lateral monkey, three clutter levels.
    Fig4,
    /// Fig. 5: tall handoff.
    Fig5,
    /// Beyond the paper: every shipped 3-D scene.
    Spatial,
}

impl Figure {
    /// All figures, in order.
    pub const ALL: [Figure; 4] = [Figure::Fig3, Figure::Fig4, Figure::Fig5, Figure::Spatial];

    /// The output file stem (`fig3`, ..., `fig3d`).
    #[must_use]
    pub fn stem(self) -> &'static str {
        match self {
            Figure::Fig3 => "fig3",
            Figure::Fig4 => "fig4",
            Figure::Fig5 => "fig5",
            Figure::Spatial => "fig3d",
        }
    }

    /// The scenes of the figure, one panel each, left to right.
    #[must_use]
    pub fn scenes(self) -> Vec<&'static str> {
        match self {
            Figure::Fig3 => PAPER_SCENES[0..3].to_vec(),
            Figure::Fig4 => PAPER_SCENES[3..6].to_vec(),
            Figure::Fig5 => PAPER_SCENES[6..7].to_vec(),
            Figure::Spatial => spatial_scenes(),
        }
    }

    /// The figure's title.
    #[must_use]
    pub fn title(self) -> &'static str {
        match self {
            Figure::Fig3 => "Fig. 3: long monkey (6, 9, 12 bars)",
            Figure::Fig4 => "Fig. 4: lateral monkey (clutter 1, 2, 3)",
            Figure::Fig5 => "Fig. 5: tall handoff",
            Figure::Spatial => "Beyond the paper: 3-D scenes (URDF robots)",
        }
    }
}

/// A scene could not be loaded.
#[derive(Debug, Error)]
pub enum SceneError {
    /// No scene of that name.
    #[error("unknown scene {name:?}; known scenes: {known}")]
    Unknown {
        /// The name asked for.
        name: String,
        /// The known names, comma separated.
        known: String,
    },
    /// The scene exists but failed to load.
    #[error("scene {name:?} failed to load: {reason}")]
    Load {
        /// The scene.
        name: String,
        /// Why.
        reason: String,
    },
}

/// A loaded scene.
pub struct Scene {
    /// Its name.
    pub name: String,
    /// The problem.
    pub problem: SharedProblem,
    /// The scene's planner settings (its `[planner]` table over the defaults; nothing set
    /// for the toy): what its trials start from ([`Scene::config`]).
    pub settings: PlannerSettings,
    /// The fewest mode changes a plan of this scene needs, when the scene states it.
    pub min_transitions: Option<usize>,
}

impl Scene {
    /// The planner configuration of the scene's settings.
    #[must_use]
    pub fn config(&self) -> &PlannerConfig {
        self.settings.config()
    }

    /// Whether the scene's `[planner]` table names its leaf planner (`leaf_planner`): then
    /// its trials keep it over the protocol's `--leaf-planner` ([`Scene::leaf_planner`]).
    #[must_use]
    pub fn chooses_leaf_planner(&self) -> bool {
        self.settings.table().contains_key("leaf_planner")
    }

    /// The leaf planner of this scene's trials in a protocol whose leaf planner is
    /// `protocol`: the scene's own when its `[planner]` table names one (a scene author's
    /// choice, like its other settings: `arm-regrasp` needs RRT-Connect leaves), else
    /// `protocol`.
    #[must_use]
    pub fn leaf_planner(&self, protocol: LeafPlannerKind) -> LeafPlannerKind {
        if self.chooses_leaf_planner() {
            self.config().leaf_planner
        } else {
            protocol
        }
    }
}

/// The names of every scene the harness can load: the shipped scenes of `domains` and
/// the built-in toy scene.
#[must_use]
pub fn known_scenes() -> Vec<String> {
    let mut names: Vec<String> = domain_scenes().into_iter().map(|(n, _)| n).collect();
    names.push(TOY_SCENE.to_owned());
    names
}

/// Loads the scene `name` (a shipped scene or `toy-lines`).
///
/// # Errors
/// [`SceneError::Unknown`] (listing the known scenes) or [`SceneError::Load`].
pub fn load(name: &str) -> Result<Scene, SceneError> {
    if name == TOY_SCENE {
        return Ok(Scene {
            name: name.to_owned(),
            problem: Arc::new(ToyLines::new()),
            settings: PlannerSettings::default(),
            min_transitions: Some(3),
        });
    }
    if !domain_scenes().iter().any(|(n, _)| n == name) {
        return Err(SceneError::Unknown {
            name: name.to_owned(),
            known: known_scenes().join(", "),
        });
    }
    load_domain_scene(name)
}

/// (name, description) of the shipped scenes of the `domains` crate.
fn domain_scenes() -> Vec<(String, String)> {
    leadplan::scene::shipped()
        .into_iter()
        .map(|(n, d)| (n.to_owned(), d.to_owned()))
        .collect()
}

/// Loads a shipped scene through the library door, with its planner settings.
fn load_domain_scene(name: &str) -> Result<Scene, SceneError> {
    match leadplan::scene::load(name) {
        Ok(loaded) => Ok(Scene {
            name: name.to_owned(),
            settings: loaded.planner().clone(),
            min_transitions: Some(loaded.min_transitions()).filter(|m| *m > 0),
            problem: Arc::new(loaded.scene),
        }),
        Err(e) => Err(SceneError::Load {
            name: name.to_owned(),
            reason: e.to_string(),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_scene_lists_known_ones() {
        let e = load("no-such-scene").err().expect("unknown");
        let text = e.to_string();
        assert!(
            text.contains("no-such-scene") && text.contains(TOY_SCENE),
            "{text}"
        );
    }

    #[test]
    fn a_scene_that_names_its_leaf_planner_keeps_it_in_a_protocol() {
        let regrasp = load("arm-regrasp").expect("shipped");
        assert!(regrasp.chooses_leaf_planner());
        for protocol in [LeafPlannerKind::Prm, LeafPlannerKind::RrtConnect] {
            assert_eq!(regrasp.leaf_planner(protocol), LeafPlannerKind::RrtConnect);
        }
        let handoff = load("dual-arm-handoff").expect("shipped");
        assert!(
            !handoff.chooses_leaf_planner(),
            "its table leaves the leaf planner"
        );
        for protocol in [LeafPlannerKind::Prm, LeafPlannerKind::RrtConnect] {
            assert_eq!(handoff.leaf_planner(protocol), protocol);
        }
    }

    #[test]
    fn toy_loads_and_figures_cover_paper_scenes() {
        assert_eq!(load(TOY_SCENE).expect("built in").name, TOY_SCENE);
        let paper: usize = Figure::ALL[..3].iter().map(|f| f.scenes().len()).sum();
        assert_eq!(paper, 7, "every paper scene but simple-monkey has a panel");
    }

    #[test]
    fn every_shipped_3d_scene_is_in_the_3d_figure_and_the_protocol() {
        let spatial = Figure::Spatial.scenes();
        assert!(spatial.contains(&"monkey-3d"), "{spatial:?}");
        for name in &spatial {
            let scene = load(name).unwrap_or_else(|e| panic!("{e}"));
            assert!(scene.min_transitions.is_some(), "{name} states its minimum");
            assert!(!PAPER_SCENES.contains(name));
        }
        let protocol = protocol_scenes();
        assert_eq!(protocol.len(), PAPER_SCENES.len() + spatial.len());
        assert!(spatial.iter().all(|s| protocol.contains(s)));
    }
}
