//! The plan file: a solve's outcome as JSON, tied to its scene by name and by the digest of
//! the scene file, so that a plan is never validated against the wrong scene by accident.
//!
//! ```json
//! {
//!   "format_version": 1,
//!   "scene": "simple-monkey",
//!   "scene_digest": "scene-fnv1a64:0123456789abcdef",
//!   "planner": "augmented",
//!   "seed": 1,
//!   "solved": true,
//!   "failure": null,
//!   "stats": {"iterations": 12, "tree_nodes": 9, ...},
//!   "simplification": {"mode_changes_before": 5, "mode_changes_after": 3, ...},
//!   "validator": {"tolerance": 0.0001, ...},
//!   "path": [
//!     {
//!       "family": "Right_Bar1",
//!       "theta": [0.5],
//!       "configurations": [
//!         [0.1, 0.2, ...],
//!         ...
//!       ]
//!     }
//!   ]
//! }
//! ```
//!
//! `simplification` (absent in files written without it, and by earlier versions) records
//! the planner's first solution's mode changes and length beside those of the path in the
//! file, which is the simplified one. Families are named, not numbered. Nothing in the file depends on the clock (times are
//! printed by `solve`, not saved), so the same scene, planner, settings and seed write a
//! byte-identical file. One configuration per line keeps it readable and diffable.

use crate::error::Error;
use crate::json_file::{self, PLAN_FILE};
use crate::scene::LoadedScene;
use multimodal_planner::{
    Mode, MultiModalPath, PathSegment, PlanReport, Query, Simplified, SimplifyOutcome,
    ValidatorConfig,
};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::Path;

/// The format version this crate writes and reads.
pub const FORMAT_VERSION: u32 = 1;

/// A plan file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanFile {
    /// [`FORMAT_VERSION`].
    pub format_version: u32,
    /// The scene's name.
    pub scene: String,
    /// The digest of the scene's meaning ([`crate::scene::meaning_digest`]).
    pub scene_digest: String,
    /// The lead strategy (`uniform`, `dijkstra`, `augmented`).
    pub planner: String,
    /// The seed.
    pub seed: u64,
    /// Whether a path was found.
    pub solved: bool,
    /// Why not, when unsolved.
    pub failure: Option<String>,
    /// The deterministic work counts of the solve (`mode_changes`: of the path in this
    /// file).
    pub stats: StatsSummary,
    /// Before and after simplification, when the path was simplified; absent (and not
    /// written) otherwise, so files of earlier versions still read.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub simplification: Option<SimplificationRecord>,
    /// The tolerances the planner guaranteed (informational; `validate` uses its own).
    pub validator: ValidatorConfig,
    /// The path (absent when unsolved).
    pub path: Option<Vec<SegmentRecord>>,
    /// The start and goal solved for, when they are not the scene's own
    /// ([`Setup::solve_query`](crate::Setup::solve_query)); absent (and not written) for
    /// the scene's own query, so such files are those of earlier versions.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub query: Option<Query>,
}

/// The deterministic counts of a solve (no times: they would break byte identity).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StatsSummary {
    /// Tree-search iterations.
    pub iterations: u64,
    /// Tree nodes.
    pub tree_nodes: u64,
    /// Transition searches started.
    pub transitions_attempted: u64,
    /// Transition searches that found a transition.
    pub transitions_found: u64,
    /// Single-mode planning queries.
    pub single_mode_attempted: u64,
    /// Single-mode queries that found a path.
    pub single_mode_succeeded: u64,
    /// Mode changes of the path.
    pub mode_changes: u64,
}

/// The deterministic before and after of a simplification (no time: it would break byte
/// identity).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimplificationRecord {
    /// Mode changes of the planner's first solution.
    pub mode_changes_before: u64,
    /// Mode changes of the path in the file.
    pub mode_changes_after: u64,
    /// Weighted length of the planner's first solution
    /// ([`multimodal_planner::path_length`]).
    pub length_before: f64,
    /// Weighted length of the path in the file.
    pub length_after: f64,
    /// `improved`, `unchanged`, or `rejected: <violation>` (the simplified path failed
    /// the validator and the first solution was kept).
    pub outcome: String,
}

impl SimplificationRecord {
    /// The record of `simplified`.
    pub fn of(simplified: &Simplified) -> Self {
        let r = &simplified.report;
        Self {
            mode_changes_before: r.mode_changes_before as u64,
            mode_changes_after: r.mode_changes_after as u64,
            length_before: r.length_before,
            length_after: r.length_after,
            outcome: match &r.outcome {
                SimplifyOutcome::Improved => "improved".to_string(),
                SimplifyOutcome::Unchanged => "unchanged".to_string(),
                SimplifyOutcome::Rejected { violation } => format!("rejected: {violation}"),
            },
        }
    }
}

/// One segment: a mode (family by name) and its configurations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentRecord {
    /// The family's name.
    pub family: String,
    /// The co-parameter.
    pub theta: Vec<f64>,
    /// Configurations in path order.
    pub configurations: Vec<Vec<f64>>,
}

impl PlanFile {
    /// The plan file of `report`, solved on `scene` with `planner`.
    pub fn from_report(
        scene: &LoadedScene,
        planner: &str,
        report: &PlanReport,
        validator: ValidatorConfig,
    ) -> Self {
        let s = &report.stats;
        Self {
            format_version: FORMAT_VERSION,
            scene: scene.name.clone(),
            scene_digest: scene.digest.clone(),
            planner: planner.to_string(),
            seed: report.seed,
            solved: report.solved(),
            failure: report.failure().map(ToString::to_string),
            stats: StatsSummary {
                iterations: s.iterations,
                tree_nodes: s.tree_nodes,
                transitions_attempted: s.transitions_attempted,
                transitions_found: s.transitions_found,
                single_mode_attempted: s.single_mode_attempted,
                single_mode_succeeded: s.single_mode_succeeded,
                mode_changes: s.mode_changes,
            },
            simplification: None,
            validator,
            path: report.path().map(|p| segment_records(scene, p)),
            query: None,
        }
    }

    /// This plan with the path of `simplified` (a simplification of its path) and the
    /// record of before and after.
    #[must_use]
    pub fn with_simplification(mut self, scene: &LoadedScene, simplified: &Simplified) -> Self {
        self.path = Some(segment_records(scene, &simplified.path));
        self.stats.mode_changes = simplified.path.mode_changes() as u64;
        self.simplification = Some(SimplificationRecord::of(simplified));
        self
    }

    /// This plan with `query` recorded, unless it is the scene's own.
    #[must_use]
    pub fn with_query(mut self, query: &Query) -> Self {
        self.query = (!query.is_default()).then(|| query.clone());
        self
    }

    /// The file text: pretty JSON with one configuration per line, ending in a newline.
    pub fn to_json(&self) -> String {
        fn j<T: Serialize + ?Sized>(v: &T) -> String {
            // Plain data (numbers, strings, flat structs): serialising cannot fail.
            serde_json::to_string(v).unwrap_or_else(|_| "null".to_string())
        }
        let mut o = String::new();
        let _ = writeln!(o, "{{");
        let _ = writeln!(o, "  \"format_version\": {},", self.format_version);
        let _ = writeln!(o, "  \"scene\": {},", j(&self.scene));
        let _ = writeln!(o, "  \"scene_digest\": {},", j(&self.scene_digest));
        let _ = writeln!(o, "  \"planner\": {},", j(&self.planner));
        let _ = writeln!(o, "  \"seed\": {},", self.seed);
        let _ = writeln!(o, "  \"solved\": {},", self.solved);
        let _ = writeln!(o, "  \"failure\": {},", j(&self.failure));
        let _ = writeln!(o, "  \"stats\": {},", j(&self.stats));
        if let Some(record) = &self.simplification {
            let _ = writeln!(o, "  \"simplification\": {},", j(record));
        }
        let _ = writeln!(o, "  \"validator\": {},", j(&self.validator));
        if let Some(query) = &self.query {
            let _ = writeln!(o, "  \"query\": {},", j(query));
        }
        match &self.path {
            None => {
                let _ = writeln!(o, "  \"path\": null");
            }
            Some(segments) => {
                let _ = writeln!(o, "  \"path\": [");
                for (i, seg) in segments.iter().enumerate() {
                    let _ = writeln!(o, "    {{");
                    let _ = writeln!(o, "      \"family\": {},", j(&seg.family));
                    let _ = writeln!(o, "      \"theta\": {},", j(&seg.theta));
                    let _ = writeln!(o, "      \"configurations\": [");
                    for (k, q) in seg.configurations.iter().enumerate() {
                        let comma = if k + 1 < seg.configurations.len() {
                            ","
                        } else {
                            ""
                        };
                        let _ = writeln!(o, "        {}{comma}", j(q));
                    }
                    let _ = writeln!(o, "      ]");
                    let comma = if i + 1 < segments.len() { "," } else { "" };
                    let _ = writeln!(o, "    }}{comma}");
                }
                let _ = writeln!(o, "  ]");
            }
        }
        let _ = writeln!(o, "}}");
        o
    }

    /// Parses plan-file text; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Self, Error> {
        json_file::parse(&PLAN_FILE, text, file)
    }

    /// Reads and parses the plan file at `path`.
    pub fn read(path: &Path) -> Result<Self, Error> {
        json_file::read(&PLAN_FILE, path)
    }

    /// Checks that this plan was made for `scene`: same name and the digest of the scene's
    /// meaning (or, for plan files of earlier releases, of the same file's bytes).
    pub fn check_scene(&self, scene: &LoadedScene, file: &str) -> Result<(), Error> {
        let same_digest =
            self.scene_digest == scene.digest || self.scene_digest == scene.bytes_digest;
        if self.scene == scene.name && same_digest {
            Ok(())
        } else {
            Err(Error::WrongScene {
                plan: file.to_string(),
                plan_scene: self.scene.clone(),
                plan_digest: self.scene_digest.clone(),
                given_scene: scene.name.clone(),
                given_digest: scene.digest.clone(),
            })
        }
    }

    /// The path as the planner's type, resolving family names in `scene`; `Ok(None)` when
    /// the plan holds no path.
    pub fn to_path(
        &self,
        scene: &LoadedScene,
        file: &str,
    ) -> Result<Option<MultiModalPath>, Error> {
        let Some(segments) = &self.path else {
            return Ok(None);
        };
        let mut out = Vec::with_capacity(segments.len());
        for (i, seg) in segments.iter().enumerate() {
            let family = scene
                .family_id(&seg.family)
                .ok_or_else(|| Error::Malformed {
                    what: "plan file",
                    location: format!("{file}: path segment {i}"),
                    message: format!(
                        "family '{}' is not a family of scene '{}'",
                        seg.family, scene.name
                    ),
                    fix: "give a file written by `leadplan solve` for this scene".to_string(),
                })?;
            out.push(PathSegment {
                mode: Mode::new(family, seg.theta.clone()),
                configurations: seg.configurations.clone(),
            });
        }
        Ok(Some(MultiModalPath { segments: out }))
    }
}

/// The segments of `path` with family names of `scene`.
fn segment_records(scene: &LoadedScene, path: &MultiModalPath) -> Vec<SegmentRecord> {
    path.segments
        .iter()
        .map(|seg| SegmentRecord {
            family: scene.family_name(seg.mode.family),
            theta: seg.mode.theta.clone(),
            configurations: seg.configurations.clone(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(path: Option<Vec<SegmentRecord>>) -> PlanFile {
        PlanFile {
            format_version: FORMAT_VERSION,
            scene: "s \"quoted\"".to_string(),
            scene_digest: crate::scene::bytes_digest(b"x"),
            planner: "augmented".to_string(),
            seed: 7,
            solved: path.is_some(),
            failure: path
                .is_none()
                .then(|| "time limit of 1 s reached".to_string()),
            stats: StatsSummary {
                iterations: 3,
                tree_nodes: 4,
                transitions_attempted: 5,
                transitions_found: 2,
                single_mode_attempted: 2,
                single_mode_succeeded: 1,
                mode_changes: 1,
            },
            simplification: None,
            validator: ValidatorConfig::default(),
            path,
            query: None,
        }
    }

    #[test]
    fn json_round_trips_exactly() {
        let path = vec![
            SegmentRecord {
                family: "A".to_string(),
                theta: vec![0.1 + 0.2],
                configurations: vec![vec![1.0 / 3.0, -2.5e-17], vec![std::f64::consts::PI, 0.0]],
            },
            SegmentRecord {
                family: "B".to_string(),
                theta: vec![],
                configurations: vec![vec![std::f64::consts::PI, 0.0]],
            },
        ];
        let mut simplified = sample(Some(path.clone()));
        simplified.simplification = Some(SimplificationRecord {
            mode_changes_before: 3,
            mode_changes_after: 1,
            length_before: 2.0 / 3.0,
            length_after: 0.1 + 0.2,
            outcome: "improved".to_string(),
        });
        for plan in [sample(Some(path)), sample(None), simplified] {
            let text = plan.to_json();
            assert_eq!(PlanFile::parse(&text, "t.json").expect("parses"), plan);
            assert!(text.ends_with("}\n"));
        }
    }

    #[test]
    fn files_without_a_simplification_record_still_read() {
        let text = sample(None).to_json();
        assert!(!text.contains("simplification"));
        let plan = PlanFile::parse(&text, "t.json").expect("parses");
        assert_eq!(plan.simplification, None);
    }

    #[test]
    fn other_versions_and_unknown_keys_are_refused() {
        let text = sample(None).to_json();
        let newer = text.replace("\"format_version\": 1", "\"format_version\": 2");
        let e = PlanFile::parse(&newer, "t.json").expect_err("version");
        assert!(e.to_string().contains("format_version 2"), "{e}");
        let extra = text.replacen('{', "{\"colour\": 1,", 1);
        let e = PlanFile::parse(&extra, "t.json").expect_err("unknown key");
        assert!(e.to_string().contains("t.json:1:"), "{e}");
    }
}
