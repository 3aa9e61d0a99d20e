//! The settings an output directory's trials were run with, kept beside them in
//! `settings.toml`, so that resuming a run never mixes trials of another leaf planner or
//! time limit into one `trials.csv`.

use super::FiguresError;
use multimodal_planner::LeafPlannerKind;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The file name inside the output directory.
pub const SETTINGS_FILE: &str = "settings.toml";

/// What every trial of one output directory shares besides the scene, strategy and seed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSettings {
    /// The single-mode planner of every leaf.
    pub leaf_planner: LeafPlannerKind,
    /// Wall-clock limit per trial, seconds.
    pub time_limit_s: f64,
    /// Whether valid plans are simplified. Not recorded and not compared: rows with and
    /// without the simplification cells mix harmlessly (the cells are empty when off).
    #[serde(skip)]
    pub simplify: bool,
}

impl RunSettings {
    /// Checks these settings against those recorded in `out_dir`, or records them there
    /// when the directory has none. A directory whose `trials.csv` predates the settings
    /// file was run with the PRM leaf planner (the only one then), and its rows carry their
    /// time limit, so it is adopted when the leaf planner is the PRM.
    ///
    /// # Errors
    /// [`FiguresError::Option`] when the directory was run with other settings (naming
    /// both and the way out: another `--out`); [`FiguresError::Write`] for I/O.
    pub fn check_or_record(&self, out_dir: &Path) -> Result<(), FiguresError> {
        let path = out_dir.join(SETTINGS_FILE);
        let io = |source| FiguresError::Write {
            path: path.clone(),
            source,
        };
        match std::fs::read_to_string(&path) {
            Ok(text) => {
                let recorded: RunSettings = toml::from_str(&text).map_err(|e| {
                    FiguresError::Option(format!("{}: {}", path.display(), e.message()))
                })?;
                self.agrees_with(&recorded, out_dir)
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                if out_dir.join("trials.csv").exists() && self.leaf_planner != LeafPlannerKind::Prm
                {
                    return Err(FiguresError::Option(format!(
                        "{} holds trials of the PRM leaf planner (it predates {SETTINGS_FILE}); \
                         run --leaf-planner {} into another --out directory",
                        out_dir.display(),
                        self.leaf_planner
                    )));
                }
                let text = toml::to_string(self)
                    .map_err(|e| FiguresError::Option(format!("{}: {e}", path.display())))?;
                std::fs::write(&path, text).map_err(io)
            }
            Err(e) => Err(io(e)),
        }
    }

    fn agrees_with(&self, recorded: &RunSettings, out_dir: &Path) -> Result<(), FiguresError> {
        if self.leaf_planner == recorded.leaf_planner && self.time_limit_s == recorded.time_limit_s
        {
            return Ok(());
        }
        Err(FiguresError::Option(format!(
            "{} was run with leaf planner {} and time limit {} s; this run asks for {} and \
             {} s: resume with the same settings or choose another --out directory",
            out_dir.display(),
            recorded.leaf_planner,
            recorded.time_limit_s,
            self.leaf_planner,
            self.time_limit_s
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> std::path::PathBuf {
        let d =
            std::env::temp_dir().join(format!("leadplan-settings-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    const PRM: RunSettings = RunSettings {
        leaf_planner: LeafPlannerKind::Prm,
        time_limit_s: 10.0,
        simplify: true,
    };
    const RRT: RunSettings = RunSettings {
        leaf_planner: LeafPlannerKind::RrtConnect,
        time_limit_s: 10.0,
        simplify: true,
    };

    #[test]
    fn a_directory_keeps_its_settings() {
        let d = dir("keep");
        RRT.check_or_record(&d).unwrap();
        RRT.check_or_record(&d).unwrap();
        let err = PRM.check_or_record(&d).unwrap_err().to_string();
        assert!(
            err.contains("rrt-connect") && err.contains("another --out"),
            "{err}"
        );
        let longer = RunSettings {
            time_limit_s: 20.0,
            ..RRT
        };
        assert!(longer.check_or_record(&d).is_err());
    }

    #[test]
    fn an_older_directory_is_a_prm_directory() {
        let d = dir("older");
        std::fs::write(d.join("trials.csv"), "scene\n").unwrap();
        assert!(RRT.check_or_record(&d).is_err());
        PRM.check_or_record(&d).unwrap();
        assert!(d.join(SETTINGS_FILE).exists());
    }
}
