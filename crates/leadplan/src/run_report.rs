//! [`RunReport`]: how far a solve got, by family name, as a file (`leadplan solve --report
//! report.json`) and as a short diagnosis (printed when a solve fails, and by `leadplan
//! explain report.json`): the family sequence that came nearest the goal, per family edge
//! the transitions tried and found and the single-mode plans tried and succeeded, and the
//! most-failed edges with what their counts suggest.

use crate::error::Error;
use crate::json_file::{self, RUN_REPORT};
use crate::setup::{Setup, Solution};
use multimodal_planner::{EdgeProgress, MultiModalProblem};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::Path;

/// The version of the run-report format this leadplan writes and reads.
pub const RUN_REPORT_VERSION: u32 = 1;

/// How many of the most-failed edges a diagnosis names.
const MOST_FAILED: usize = 3;

/// The attempts on one family edge, by family name.
pub type EdgeRecord = EdgeProgress<String>;

/// What the counts of an edge with failures suggest, as one sentence.
pub fn hint(edge: &EdgeRecord) -> &'static str {
    if edge.transitions_found == 0 {
        "no transition configuration was ever found: the two families' leaves may not \
             meet within the robot's reach, or every meeting point is in collision (touching \
             is allowed only within the scene's contact_tolerance, between a grasp and \
             what it grasps or an object and its surface)"
    } else if edge.plans_succeeded == 0 {
        "transitions were found but no single-mode plan reached one: the source leaf may \
             be cut off from them by obstacles or joint limits"
    } else {
        "some attempts succeeded: this edge is hard, not impossible"
    }
}

/// A solve's progress by family name: what `solve --report` writes and `explain` reads.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunReport {
    /// [`RUN_REPORT_VERSION`].
    pub format_version: u32,
    /// The scene's name.
    pub scene: String,
    /// The lead strategy.
    pub planner: String,
    /// The seed.
    pub seed: u64,
    /// Whether a path was found.
    pub solved: bool,
    /// Why not, when unsolved.
    pub failure: Option<String>,
    /// Tree-search iterations.
    pub iterations: u64,
    /// Nodes in the tree.
    pub tree_nodes: u64,
    /// The goal family.
    pub goal_family: String,
    /// The families from the start to the tree node nearest the goal, start first.
    pub reached: Vec<String>,
    /// Family edges left from the last of `reached` to the goal family (`None`: the goal
    /// family cannot be reached from there).
    pub edges_left: Option<usize>,
    /// Every family edge of the planning graph, in edge order.
    pub edges: Vec<EdgeRecord>,
}

impl RunReport {
    /// The report of `solution`, solved by `setup`.
    pub fn new(setup: &Setup, solution: &Solution) -> Self {
        let scene = setup.scene();
        let progress = &solution.report.progress;
        let plan = &solution.plan;
        Self {
            format_version: RUN_REPORT_VERSION,
            scene: plan.scene.clone(),
            planner: plan.planner.clone(),
            seed: plan.seed,
            solved: plan.solved,
            failure: plan.failure.clone(),
            iterations: solution.report.stats.iterations,
            tree_nodes: solution.report.stats.tree_nodes,
            goal_family: scene.family_name(scene.scene.goal().family),
            reached: progress
                .closest_families
                .iter()
                .map(|&f| scene.family_name(f))
                .collect(),
            edges_left: progress.edges_left,
            edges: progress
                .edges
                .iter()
                .map(|e| e.named(|&f| scene.family_name(f)))
                .collect(),
        }
    }

    /// The report as pretty JSON.
    pub fn to_json(&self) -> String {
        let mut text = serde_json::to_string_pretty(self)
            .unwrap_or_else(|e| unreachable!("a run report always serializes: {e}"));
        text.push('\n');
        text
    }

    /// Parses run-report text; `file` names it in errors.
    ///
    /// # Errors
    /// [`Error::Malformed`] for text that is not a run report of this version.
    pub fn parse(text: &str, file: &str) -> Result<Self, Error> {
        json_file::parse(&RUN_REPORT, text, file)
    }

    /// Reads and parses the run report at `path`.
    ///
    /// # Errors
    /// [`Error::Read`], [`Error::Malformed`].
    pub fn read(path: &Path) -> Result<Self, Error> {
        let text =
            std::fs::read_to_string(path).map_err(|e| Error::read("run report", path, &e))?;
        Self::parse(&text, &path.display().to_string())
    }

    /// The edges with the most failed attempts, most first (ties in edge order).
    pub fn most_failed(&self, n: usize) -> Vec<&EdgeRecord> {
        multimodal_planner::most_failed(&self.edges, n)
    }

    /// The short diagnosis: how the run ended, how far it got, the most-failed edges with
    /// their hint, and how many edges were never tried.
    pub fn diagnosis(&self) -> String {
        let mut o = String::new();
        let ended = match (&self.failure, self.solved) {
            (_, true) => "solved".to_string(),
            (Some(why), false) => format!("not solved: {why}"),
            (None, false) => "not solved".to_string(),
        };
        let _ = writeln!(
            o,
            "diagnosis    {ended} ({} iterations, {} tree nodes)",
            self.iterations, self.tree_nodes
        );
        let _ = writeln!(o, "reached      {}", self.reached_text());
        let failed = self.most_failed(MOST_FAILED);
        for (i, e) in failed.iter().enumerate() {
            let label = if i == 0 { "most failed" } else { "" };
            let _ = writeln!(
                o,
                "{label:<12} {} -> {}: {} attempts, {} transitions found, {} plans succeeded",
                e.from, e.to, e.attempts, e.transitions_found, e.plans_succeeded
            );
            for line in wrap(hint(e), 76) {
                let _ = writeln!(o, "{:<12}   {line}", "");
            }
        }
        if failed.is_empty() {
            let _ = writeln!(o, "most failed  none: no lead step failed");
        }
        let untried = self.edges.iter().filter(|e| e.attempts == 0).count();
        let _ = writeln!(
            o,
            "never tried  {untried} of {} family edges",
            self.edges.len()
        );
        o
    }

    /// "A -> B -> C (2 family edges short of G)".
    fn reached_text(&self) -> String {
        let path = self.reached.join(" -> ");
        match self.edges_left {
            Some(0) if self.solved => format!("{path} (the goal)"),
            Some(0) => format!("{path} (the goal family; the goal box itself not reached)"),
            Some(1) => format!("{path} (1 family edge short of {})", self.goal_family),
            Some(n) => format!("{path} ({n} family edges short of {})", self.goal_family),
            None => format!(
                "{path} (the goal family {} is out of reach)",
                self.goal_family
            ),
        }
    }
}

/// `text` broken at spaces into lines of at most `width` characters (a longer word stands
/// alone).
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        match lines.last_mut() {
            Some(line) if line.len() + 1 + word.len() <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    fn report() -> RunReport {
        let edge = |from: &str, to: &str, attempts, found, plans| EdgeRecord {
            from: from.into(),
            to: to.into(),
            attempts,
            transitions_found: found,
            plans_succeeded: plans,
        };
        RunReport {
            format_version: RUN_REPORT_VERSION,
            scene: "s".into(),
            planner: "augmented".into(),
            seed: 1,
            solved: false,
            failure: Some("time limit of 1 s reached".into()),
            iterations: 10,
            tree_nodes: 4,
            goal_family: "G".into(),
            reached: vec!["A".into(), "B".into()],
            edges_left: Some(1),
            edges: vec![
                edge("A", "B", 5, 4, 3),
                edge("B", "G", 9, 0, 0),
                edge("B", "A", 0, 0, 0),
            ],
        }
    }

    #[test]
    fn diagnosis_names_the_impossible_edge_first_with_its_hint() {
        let text = report().diagnosis();
        assert!(
            text.contains("not solved: time limit of 1 s reached"),
            "{text}"
        );
        assert!(text.contains("A -> B (1 family edge short of G)"), "{text}");
        let first = text.lines().find(|l| l.starts_with("most failed")).unwrap();
        assert!(
            first.contains("B -> G: 9 attempts, 0 transitions found"),
            "{text}"
        );
        assert!(
            text.contains("no transition configuration was ever found"),
            "{text}"
        );
        assert!(text.contains("never tried  1 of 3 family edges"), "{text}");
    }

    #[test]
    fn hints_wrap_at_spaces() {
        assert_eq!(wrap("aa bb cc", 5), vec!["aa bb", "cc"]);
        assert_eq!(wrap("toolongword x", 4), vec!["toolongword", "x"]);
        assert!(wrap("", 4).is_empty());
    }

    #[test]
    fn json_round_trips_and_other_versions_are_refused() {
        let r = report();
        assert_eq!(RunReport::parse(&r.to_json(), "r.json").unwrap(), r);
        let newer = r
            .to_json()
            .replace("\"format_version\": 1", "\"format_version\": 2");
        let err = RunReport::parse(&newer, "r.json").unwrap_err();
        assert!(matches!(err, Error::Malformed { .. }), "{err:?}");
        assert!(RunReport::parse("{", "r.json").is_err());
    }
}
