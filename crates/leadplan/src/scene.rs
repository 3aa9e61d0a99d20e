//! Loading a scene by name or path (with the digest of its meaning, [`meaning_digest`]), the shipped scene list,
//! and the scene's drawable geometry (`domains`' one shape vocabulary, [`DrawItem`] of a
//! [`Role`](domains::Role) and a [`Shape`](domains::Shape), from the scene file to the
//! pictures).

use crate::error::Error;
use domains::{AnyScene, DrawItem, RobotFiles};
use multimodal_planner::{Mode, MultiModalProblem};
use std::path::Path;
use transition_graph::FamilyId;

/// A loaded scene with where it came from and the digest of its file.
#[derive(Debug)]
pub struct LoadedScene {
    /// The scene (a [`MultiModalProblem`]), planar or 3-D.
    pub scene: AnyScene,
    /// The scene's own name (from the file).
    pub name: String,
    /// Where it came from: `shipped scene 'NAME'` or the path.
    pub source: String,
    /// The digest of the scene's meaning ([`meaning_digest`]): what plan files record.
    pub digest: String,
    /// The digest of the file's bytes ([`bytes_digest`]), which plan files of earlier
    /// releases recorded; still accepted for the same file.
    pub bytes_digest: String,
}

pub use crate::scene_digest::{bytes_digest, meaning_digest, table_digest};

/// Loads `arg`: a shipped scene name first, else a path to a scene TOML file.
pub fn load(arg: &str) -> Result<LoadedScene, Error> {
    let err = |message: String, unknown: bool, fix: String| Error::Scene {
        scene: arg.to_string(),
        message,
        unknown,
        fix,
    };
    let (text, file, source, robots) = if let Some(text) = domains::shipped_scene_text(arg) {
        (
            text.to_string(),
            format!("{arg}.toml"),
            format!("shipped scene '{arg}'"),
            RobotFiles::Shipped,
        )
    } else if Path::new(arg).exists() {
        let text = std::fs::read_to_string(arg)
            .map_err(|e| Error::read("scene file", Path::new(arg), &e))?;
        (text, arg.to_string(), arg.to_string(), RobotFiles::Disk)
    } else {
        // Not shipped, no such file: the loader's own message lists the shipped names.
        return Err(match domains::load_scene(arg) {
            Err(e) => err(e.to_string(), true, e.fix()),
            Ok(_) => err(
                "the scene appeared while it was being loaded; try again".into(),
                false,
                "run the command again".into(),
            ),
        });
    };
    from_text_with(&text, &file, source, robots).map_err(|e| match e {
        Error::Scene { message, fix, .. } => err(message, false, fix),
        other => other,
    })
}

/// Parses scene text (TOML); `file` names it in errors (and locates a 3-D scene's URDF,
/// relative to its folder) and `source` says where it came from in reports.
pub fn from_text(text: &str, file: &str, source: String) -> Result<LoadedScene, Error> {
    from_text_with(text, file, source, RobotFiles::Disk)
}

/// [`from_text`] with a 3-D scene's URDF read from `robots`.
fn from_text_with(
    text: &str,
    file: &str,
    source: String,
    robots: RobotFiles,
) -> Result<LoadedScene, Error> {
    let scene_error = |e: domains::SceneError| Error::Scene {
        scene: file.to_string(),
        message: e.to_string(),
        unknown: false,
        fix: e.fix(),
    };
    let scene = domains::parse_any_scene_with(text, file, robots).map_err(scene_error)?;
    // The scene loaded, so its table (with its robot files) does too.
    let table = domains::scene_table(text, file, robots).map_err(scene_error)?;
    Ok(LoadedScene {
        name: scene.name().to_string(),
        digest: table_digest(&table),
        bytes_digest: bytes_digest(text.as_bytes()),
        scene,
        source,
    })
}

/// The shipped scenes, planar then 3-D, as (name, one-line description).
pub fn shipped() -> Vec<(&'static str, &'static str)> {
    let planar = domains::shipped_scenes().iter();
    planar
        .chain(domains::shipped_spatial_scenes())
        .copied()
        .collect()
}

impl LoadedScene {
    /// The one-line description from the scene file.
    pub fn description(&self) -> &str {
        self.scene.description()
    }

    /// The fewest transitions a solution needs, as the file states.
    pub fn min_transitions(&self) -> usize {
        self.scene.min_transitions()
    }

    /// The name of family `id` (or `#id` for an id the scene does not have).
    pub fn family_name(&self, id: FamilyId) -> String {
        self.scene
            .graph()
            .family(id)
            .map_or_else(|_| format!("#{}", id.0), |f| f.name().to_string())
    }

    /// The id of the family called `name`.
    pub fn family_id(&self, name: &str) -> Option<FamilyId> {
        self.scene.graph().family_by_name(name)
    }

    /// The start configuration.
    pub fn start(&self) -> Vec<f64> {
        self.scene.start_configuration().to_vec()
    }

    /// The start mode.
    pub fn start_mode(&self) -> Mode {
        self.scene.start_mode().clone()
    }

    /// The planner settings of the scene's `[planner]` table over the defaults (not part
    /// of its digest: plan files stay valid when only they change).
    pub fn planner(&self) -> &domains::PlannerSettings {
        self.scene.planner()
    }

    /// Whether the scene is 3-D (its pictures are not drawn yet: issue 13).
    pub fn is_spatial(&self) -> bool {
        self.scene.spatial().is_some()
    }

    /// Obstacles, bars, surfaces and regions, in world coordinates (empty for a 3-D scene).
    pub fn static_items(&self) -> Vec<DrawItem> {
        self.scene.static_geometry()
    }

    /// Robot and object shapes and end-effector points at configuration `q` (empty for a
    /// 3-D scene).
    pub fn shapes_at(&self, q: &[f64]) -> Vec<DrawItem> {
        self.scene.shapes_at(q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_reference_values() {
        // Published FNV-1a 64 test vectors.
        assert_eq!(bytes_digest(b""), "fnv1a64:cbf29ce484222325");
        assert_eq!(bytes_digest(b"a"), "fnv1a64:af63dc4c8601ec8c");
        assert_eq!(bytes_digest(b"foobar"), "fnv1a64:85944171f73967e8");
    }
}
