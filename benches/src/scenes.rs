//! The harness's scene list: the shipped scenes (loaded through the library door,
//! [`leadplan::scene::load`]) and the built-in toy, and which figure of the paper each
//! scene belongs to. Everything else in the harness sees a scene only as a shared
//! [`MultiModalProblem`].

use multimodal_planner::MultiModalProblem;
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

/// A figure of the paper's experiments section.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Figure {
    /// Fig. 3: long monkey, 6 / 9 / 12 bars.
    Fig3,
    /// Fig. 4: lateral monkey, three clutter levels.
    Fig4,
    /// Fig. 5: tall handoff.
    Fig5,
}

impl Figure {
    /// All figures, in order.
    pub const ALL: [Figure; 3] = [Figure::Fig3, Figure::Fig4, Figure::Fig5];

    /// The output file stem (`fig3`, ...).
    #[must_use]
    pub fn stem(self) -> &'static str {
        match self {
            Figure::Fig3 => "fig3",
            Figure::Fig4 => "fig4",
            Figure::Fig5 => "fig5",
        }
    }

    /// The scenes of the figure, one panel each, left to right.
    #[must_use]
    pub fn scenes(self) -> &'static [&'static str] {
        match self {
            Figure::Fig3 => &PAPER_SCENES[0..3],
            Figure::Fig4 => &PAPER_SCENES[3..6],
            Figure::Fig5 => &PAPER_SCENES[6..7],
        }
    }

    /// The figure's title.
    #[must_use]
    pub fn title(self) -> &'static str {
        match self {
            Figure::Fig3 => "Fig. 3: long monkey (6, 9, 12 bars)",
            Figure::Fig4 => "Fig. 4: lateral monkey (clutter 1, 2, 3)",
            Figure::Fig5 => "Fig. 5: tall handoff",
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
    /// The fewest mode changes a plan of this scene needs, when the scene states it.
    pub min_transitions: Option<usize>,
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
            min_transitions: Some(3),
        });
    }
    if !domain_scenes().iter().any(|(n, _)| n == name) {
        return Err(SceneError::Unknown {
            name: name.to_owned(),
            known: known_scenes().join(", "),
        });
    }
    load_domain_scene(name).map(|(problem, min_transitions)| Scene {
        name: name.to_owned(),
        problem,
        min_transitions,
    })
}

/// (name, description) of the shipped scenes of the `domains` crate.
fn domain_scenes() -> Vec<(String, String)> {
    leadplan::scene::shipped()
        .into_iter()
        .map(|(n, d)| (n.to_owned(), d.to_owned()))
        .collect()
}

/// Loads a shipped scene through the library door.
fn load_domain_scene(name: &str) -> Result<(SharedProblem, Option<usize>), SceneError> {
    match leadplan::scene::load(name) {
        Ok(loaded) => {
            let min = Some(loaded.min_transitions()).filter(|m| *m > 0);
            Ok((Arc::new(loaded.scene), min))
        }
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
    fn toy_loads_and_figures_cover_paper_scenes() {
        assert_eq!(load(TOY_SCENE).expect("built in").name, TOY_SCENE);
        let in_figures: usize = Figure::ALL.iter().map(|f| f.scenes().len()).sum();
        assert_eq!(
            in_figures, 7,
            "every paper scene but simple-monkey has a panel"
        );
    }
}
