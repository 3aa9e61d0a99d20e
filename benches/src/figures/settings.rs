//! The settings an output directory's trials were run with, kept beside them in
//! `settings.toml`, so that resuming a run never mixes trials of another leaf planner,
//! time limit or shard into one `trials.csv`, and so that `merge` can check that its
//! shards belong to one protocol.

use super::FiguresError;
use super::shard::Shard;
use multimodal_planner::{LeafPlannerKind, StrategyKind};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The file name inside the output directory.
pub const SETTINGS_FILE: &str = "settings.toml";

/// The share of a sharded run (`--shard`): which shard, of which protocol. Recorded as the
/// `[sharding]` table of a shard's `settings.toml`; an unsharded directory has none.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sharding {
    /// This directory's shard.
    pub shard: Shard,
    /// Trials per (scene, planner) of the whole protocol.
    pub trials: u32,
    /// The scenes of the whole protocol, in run order.
    pub scenes: Vec<String>,
    /// The planners of the whole protocol, in run order.
    pub planners: Vec<StrategyKind>,
}

impl Sharding {
    /// The first way in which `other` is of another protocol than `self` (anything but the
    /// shard's index), as `what: ours vs theirs`; `None` when they are shards of one.
    #[must_use]
    pub fn differs_from(&self, other: &Sharding) -> Option<String> {
        let names = |p: &[StrategyKind]| p.iter().map(|k| k.name()).collect::<Vec<_>>().join(",");
        if self.shard.count() != other.shard.count() {
            Some(format!(
                "shard count: {} vs {}",
                self.shard.count(),
                other.shard.count()
            ))
        } else if self.trials != other.trials {
            Some(format!("trials: {} vs {}", self.trials, other.trials))
        } else if self.scenes != other.scenes {
            Some(format!(
                "scenes: {} vs {}",
                self.scenes.join(","),
                other.scenes.join(",")
            ))
        } else if self.planners != other.planners {
            Some(format!(
                "planners: {} vs {}",
                names(&self.planners),
                names(&other.planners)
            ))
        } else {
            None
        }
    }
}

/// What every trial of one output directory shares besides the scene, strategy and seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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
    /// The shard of a `--shard` run, `None` for an unsharded one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sharding: Option<Sharding>,
}

impl RunSettings {
    /// The settings recorded in `out_dir`, `None` when it has no `settings.toml`.
    ///
    /// # Errors
    /// [`FiguresError::Option`] for a file that does not parse; [`FiguresError::Write`]
    /// for I/O.
    pub fn read(out_dir: &Path) -> Result<Option<RunSettings>, FiguresError> {
        let path = out_dir.join(SETTINGS_FILE);
        match std::fs::read_to_string(&path) {
            Ok(text) => toml::from_str(&text)
                .map(Some)
                .map_err(|e| FiguresError::Option(format!("{}: {}", path.display(), e.message()))),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(source) => Err(FiguresError::Write { path, source }),
        }
    }

    /// The shard, `None` when unsharded.
    #[must_use]
    pub fn shard(&self) -> Option<Shard> {
        self.sharding.as_ref().map(|s| s.shard)
    }

    /// Checks these settings against those recorded in `out_dir`, or records them there
    /// when the directory has none. A directory whose `trials.csv` predates the settings
    /// file was run with the PRM leaf planner (the only one then), and its rows carry their
    /// time limit, so it is adopted when the leaf planner is the PRM.
    ///
    /// # Errors
    /// [`FiguresError::Option`] when the directory was run with other settings or as
    /// another shard (naming both and the way out: another `--out`);
    /// [`FiguresError::Write`] for I/O. A directory from before the settings file is never
    /// adopted by a sharded run.
    pub fn check_or_record(&self, out_dir: &Path) -> Result<(), FiguresError> {
        let path = out_dir.join(SETTINGS_FILE);
        match Self::read(out_dir)? {
            Some(recorded) => self.agrees_with(&recorded, out_dir),
            None => {
                let older = out_dir.join("trials.csv").exists();
                if older && let Some(shard) = self.shard() {
                    return Err(FiguresError::Option(format!(
                        "{} holds unsharded trials (it predates {SETTINGS_FILE}); run --shard \
                         {shard} into another --out directory",
                        out_dir.display()
                    )));
                }
                if older && self.leaf_planner != LeafPlannerKind::Prm {
                    return Err(FiguresError::Option(format!(
                        "{} holds trials of the PRM leaf planner (it predates {SETTINGS_FILE}); \
                         run --leaf-planner {} into another --out directory",
                        out_dir.display(),
                        self.leaf_planner
                    )));
                }
                let text = toml::to_string(self)
                    .map_err(|e| FiguresError::Option(format!("{}: {e}", path.display())))?;
                std::fs::write(&path, text).map_err(|source| FiguresError::Write { path, source })
            }
        }
    }

    fn agrees_with(&self, recorded: &RunSettings, out_dir: &Path) -> Result<(), FiguresError> {
        if self.leaf_planner == recorded.leaf_planner && self.time_limit_s == recorded.time_limit_s
        {
            return match (&recorded.sharding, &self.sharding) {
                (None, None) => Ok(()),
                (Some(r), Some(s)) if r == s => Ok(()),
                (r, s) => Err(FiguresError::Option(format!(
                    "{} holds {}; this run asks for {}: resume with the same --shard, --trials, \
                     --scenes and --planners or choose another --out directory",
                    out_dir.display(),
                    describe(r.as_ref()),
                    describe(s.as_ref())
                ))),
            };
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

/// "shard 2/3 of 30 trials x a,b x uniform,augmented", or "an unsharded run".
fn describe(s: Option<&Sharding>) -> String {
    match s {
        None => "an unsharded run".to_owned(),
        Some(s) => format!(
            "shard {} of {} trials x {} x {}",
            s.shard,
            s.trials,
            s.scenes.join(","),
            s.planners
                .iter()
                .map(|p| p.name())
                .collect::<Vec<_>>()
                .join(",")
        ),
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
        sharding: None,
    };
    const RRT: RunSettings = RunSettings {
        leaf_planner: LeafPlannerKind::RrtConnect,
        time_limit_s: 10.0,
        simplify: true,
        sharding: None,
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
            ..RRT.clone()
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

    fn sharded(index: u32, trials: u32) -> RunSettings {
        RunSettings {
            sharding: Some(Sharding {
                shard: Shard::new(index, 3).unwrap(),
                trials,
                scenes: vec!["a".into(), "b".into()],
                planners: StrategyKind::ALL.to_vec(),
            }),
            ..PRM
        }
    }

    #[test]
    fn a_shard_directory_keeps_its_shard() {
        let d = dir("shard");
        sharded(2, 4).check_or_record(&d).unwrap();
        sharded(2, 4).check_or_record(&d).unwrap();
        let read = RunSettings::read(&d).unwrap().expect("recorded");
        assert_eq!(read.sharding, sharded(2, 4).sharding);
        let text = std::fs::read_to_string(d.join(SETTINGS_FILE)).unwrap();
        assert!(
            text.contains("[sharding]") && text.contains("shard = \"2/3\""),
            "{text}"
        );
        for other in [sharded(1, 4), sharded(2, 5), PRM] {
            let e = other.check_or_record(&d).unwrap_err().to_string();
            assert!(
                e.contains("holds shard 2/3 of 4 trials x a,b x uniform,dijkstra,augmented")
                    && e.contains("another --out"),
                "{e}"
            );
        }
        // An unsharded directory refuses a shard, and an older one is never adopted.
        let d = dir("unsharded");
        PRM.check_or_record(&d).unwrap();
        let e = sharded(1, 4).check_or_record(&d).unwrap_err().to_string();
        assert!(e.contains("holds an unsharded run"), "{e}");
        let d = dir("older-shard");
        std::fs::write(d.join("trials.csv"), "scene\n").unwrap();
        let e = sharded(1, 4).check_or_record(&d).unwrap_err().to_string();
        assert!(e.contains("predates") && e.contains("--shard 1/3"), "{e}");
    }

    #[test]
    fn shards_of_one_protocol_differ_in_their_index_only() {
        let of = |r: RunSettings| r.sharding.unwrap();
        assert_eq!(of(sharded(1, 4)).differs_from(&of(sharded(3, 4))), None);
        assert_eq!(
            of(sharded(1, 4))
                .differs_from(&of(sharded(1, 5)))
                .as_deref(),
            Some("trials: 4 vs 5")
        );
    }
}
