//! One trial: the seed rule, running one (scene, planner, seed) with a time limit, checking
//! the plan with the independent validator, simplifying it (when asked: after the time to
//! the first solution is taken, so the paper's metric is untouched), and the
//! [`TrialRecord`] that becomes a row of `trials.csv`. Shared by the figure protocol and
//! the CI gate (which does not simplify: its counts are the planner's alone).

use crate::profile::CollisionTimer;
use multimodal_planner::{
    Experience, LeafPlannerKind, MultiModalProblem, PlanOutcome, PlanReport, Planner,
    PlannerConfig, SearchFailure, Simplifier, SimplifyConfig, StrategyKind, ValidatorConfig,
    path_length, validate,
};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// The seed of trial `trial` of `scene`: FNV-1a (64 bit) of the scene name, XORed with the
/// trial index, through the SplitMix64 finaliser. It depends on the scene name and trial
/// index only, so the three planners of one trial index start from the same seed.
#[must_use]
pub fn seed_for(scene: &str, trial: u32) -> u64 {
    let mut z = transition_graph::fnv1a64(scene.as_bytes()) ^ u64::from(trial);
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// Everything recorded about one trial (one row of `trials.csv`).
#[derive(Debug, Clone, PartialEq)]
pub struct TrialRecord {
    /// Scene name.
    pub scene: String,
    /// Lead strategy.
    pub planner: StrategyKind,
    /// Trial index, 0-based.
    pub trial: u32,
    /// The seed ([`seed_for`]).
    pub seed: u64,
    /// A path was returned.
    pub solved: bool,
    /// The path passed the independent validator (false when unsolved).
    pub valid: bool,
    /// Planning time in seconds; the time limit for a failed trial.
    pub time_s: f64,
    /// Tree-search iterations.
    pub iterations: u64,
    /// Tree nodes at the end.
    pub nodes: u64,
    /// Mode changes of the returned path (0 when unsolved).
    pub transitions_in_path: u64,
    /// Projections.
    pub projections: u64,
    /// Validity checks (as the planner counts them).
    pub validity_checks: u64,
    /// Newton steps.
    pub newton_steps: u64,
    /// Lead steps attempted.
    pub transitions_attempted: u64,
    /// Transitions found.
    pub transitions_found: u64,
    /// Single-mode queries.
    pub single_mode_attempted: u64,
    /// Single-mode queries that succeeded.
    pub single_mode_succeeded: u64,
    /// Seconds in lead queries.
    pub lead_s: f64,
    /// Seconds in transition sampling (collision checks included).
    pub transition_s: f64,
    /// Seconds in single-mode planning (collision checks included).
    pub single_mode_s: f64,
    /// Seconds in validity checks, wherever they happened.
    pub collision_s: f64,
    /// The wall-clock limit the trial ran under.
    pub time_limit_s: f64,
    /// Why it failed (`time_limit`, `iteration_budget`, `invalid_plan`, `setup: ...`,
    /// `internal: ...`, `panic: ...`, `simplify: ...`), empty when solved and valid.
    pub failure: String,
    /// Weighted length ([`path_length`]) of the planner's first solution (`None` when
    /// unsolved, and in rows written before this column).
    pub path_length: Option<f64>,
    /// Mode changes of the simplified plan (`None` when unsolved or not simplified).
    pub simplified_transitions: Option<u64>,
    /// Weighted length of the simplified plan.
    pub simplified_length: Option<f64>,
    /// Seconds spent simplifying (not part of `time_s`).
    pub simplify_s: Option<f64>,
}

impl TrialRecord {
    /// Solved with a plan that passed the validator: what the summary counts as success.
    #[must_use]
    pub fn success(&self) -> bool {
        self.solved && self.valid
    }

    /// This record with its wall-clock columns zeroed (`time_s` of a solved trial, the
    /// per-layer seconds, `simplify_s`): what is the same for a seed however the trial was
    /// scheduled, so two runs of one trial compare equal on it (while no trial hit the
    /// time limit, the only wall-clock budget).
    #[must_use]
    pub fn without_timing(&self) -> TrialRecord {
        TrialRecord {
            time_s: if self.solved { 0.0 } else { self.time_s },
            lead_s: 0.0,
            transition_s: 0.0,
            single_mode_s: 0.0,
            collision_s: 0.0,
            simplify_s: self.simplify_s.map(|_| 0.0),
            ..self.clone()
        }
    }

    /// An unsolved record with zero work (setup failures, panics).
    fn failed(scene: &str, planner: StrategyKind, trial: u32, seed: u64, limit: f64) -> Self {
        Self {
            scene: scene.to_owned(),
            planner,
            trial,
            seed,
            solved: false,
            valid: false,
            time_s: limit,
            iterations: 0,
            nodes: 0,
            transitions_in_path: 0,
            projections: 0,
            validity_checks: 0,
            newton_steps: 0,
            transitions_attempted: 0,
            transitions_found: 0,
            single_mode_attempted: 0,
            single_mode_succeeded: 0,
            lead_s: 0.0,
            transition_s: 0.0,
            single_mode_s: 0.0,
            collision_s: 0.0,
            time_limit_s: limit,
            failure: String::new(),
            path_length: None,
            simplified_transitions: None,
            simplified_length: None,
            simplify_s: None,
        }
    }
}

/// What to run in one trial.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrialSpec<'a> {
    /// Scene name (for the record).
    pub scene: &'a str,
    /// Lead strategy.
    pub planner: StrategyKind,
    /// Trial index.
    pub trial: u32,
    /// Seed.
    pub seed: u64,
    /// Wall-clock limit in seconds.
    pub time_limit_s: f64,
    /// The single-mode planner of every leaf: the protocol's, or the scene's own when its
    /// `[planner]` table names one ([`Scene::leaf_planner`](crate::scenes::Scene::leaf_planner)).
    pub leaf_planner: LeafPlannerKind,
    /// The scene's own planner settings (its `[planner]` table over the defaults), which
    /// the trial's configuration starts from ([`trial_config`]).
    pub base: &'a PlannerConfig,
    /// Whether a valid plan is then simplified (default settings, the trial's seed).
    pub simplify: bool,
}

/// The configuration of a trial: the scene's settings (`spec.base`) with the protocol's
/// time limit and the trial's leaf planner (`spec.leaf_planner`). A scene without a `[planner]` table (every planar scene,
/// `monkey-3d`) runs on `PlannerConfig::default()` with those two, as before scenes
/// carried settings.
#[must_use]
pub fn trial_config(spec: &TrialSpec<'_>) -> PlannerConfig {
    PlannerConfig {
        time_limit_s: Some(spec.time_limit_s),
        leaf_planner: spec.leaf_planner,
        ..spec.base.clone()
    }
}

/// Runs one trial on the calling thread: [`trial_config`], `Planner::new`, `solve_with_experience(seed)` on a fresh experience (the
/// run `solve(seed)` makes), then the independent validator and (with
/// `spec.simplify`) the simplifier, whose plan is validated again. A panic
/// inside the planner or the scene is caught and recorded as a failure, so one bad trial
/// never ends a run.
pub fn run_trial<P: MultiModalProblem + ?Sized>(problem: &P, spec: &TrialSpec<'_>) -> TrialRecord {
    let mut rec = TrialRecord::failed(
        spec.scene,
        spec.planner,
        spec.trial,
        spec.seed,
        spec.time_limit_s,
    );
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        solve_and_check(problem, spec, &mut rec)
    }));
    if let Err(panic) = outcome {
        let msg = leadplan::panic::message(panic.as_ref());
        let mut failed = TrialRecord::failed(
            spec.scene,
            spec.planner,
            spec.trial,
            spec.seed,
            spec.time_limit_s,
        );
        failed.failure = format!("panic: {msg}");
        return failed;
    }
    rec
}

fn solve_and_check<P: MultiModalProblem + ?Sized>(
    problem: &P,
    spec: &TrialSpec<'_>,
    rec: &mut TrialRecord,
) {
    let config = trial_config(spec);
    let timed = CollisionTimer::new(problem);
    let planner = match Planner::new(&timed, config.clone(), spec.planner) {
        Ok(p) => p,
        Err(e) => {
            rec.failure = format!("setup: {e}");
            return;
        }
    };
    // On a fresh experience (which replays `solve` bit for bit) so that the simplification
    // plans on the solve's roadmaps, as the front door does.
    let mut experience = match planner.experience() {
        Ok(e) => e,
        Err(e) => {
            rec.failure = format!("setup: {e}");
            return;
        }
    };
    let report = match planner.solve_with_experience(spec.seed, &mut experience) {
        Ok(r) => r,
        Err(e) => {
            rec.failure = format!("setup: {e}");
            return;
        }
    };
    let s = &report.stats;
    rec.iterations = s.iterations;
    rec.nodes = s.tree_nodes;
    rec.transitions_in_path = s.mode_changes;
    rec.projections = s.projections;
    rec.validity_checks = s.validity_checks;
    rec.newton_steps = s.newton_steps;
    rec.transitions_attempted = s.transitions_attempted;
    rec.transitions_found = s.transitions_found;
    rec.single_mode_attempted = s.single_mode_attempted;
    rec.single_mode_succeeded = s.single_mode_succeeded;
    rec.lead_s = s.lead_time.as_secs_f64();
    rec.transition_s = s.transition_time.as_secs_f64();
    rec.single_mode_s = s.single_mode_time.as_secs_f64();
    rec.collision_s = timed.time().as_secs_f64();
    match &report.outcome {
        PlanOutcome::Solved(path) => {
            rec.solved = true;
            rec.time_s = s.total_time.as_secs_f64();
            rec.path_length = Some(path_length(problem, path));
            // Validate against the unwrapped problem: the validator sees the scene itself.
            match validate(problem, path, &ValidatorConfig::for_planner(&config)) {
                Ok(()) => rec.valid = true,
                Err(v) => {
                    rec.valid = false;
                    rec.failure = format!("invalid_plan: {v}");
                }
            }
            if rec.valid && spec.simplify {
                let budget = SimplifyConfig::default().for_solve(s);
                let trial = SimplifyTrial {
                    planner: &planner,
                    experience: &mut experience,
                    seed: spec.seed,
                };
                simplify_and_check(problem, trial, &report, budget, rec);
            }
        }
        PlanOutcome::Failed(failure) => {
            rec.time_s = spec.time_limit_s;
            rec.failure = match failure {
                SearchFailure::TimeLimit { .. } => "time_limit".to_owned(),
                SearchFailure::IterationBudget { .. } => "iteration_budget".to_owned(),
                SearchFailure::Stopped => "stopped".to_owned(),
                SearchFailure::Internal(m) => format!("internal: {m}"),
                SearchFailure::InvalidPlan { violation } => format!("invalid_plan: {violation}"),
            };
        }
    }
}

/// The solve a simplification continues: its planner, the experience it solved on (its
/// roadmaps) and its seed.
struct SimplifyTrial<'a, 'p, Q: MultiModalProblem + ?Sized> {
    planner: &'a Planner<'p, Q>,
    experience: &'a mut Experience,
    seed: u64,
}

/// Simplifies the valid path of `report` (the planner validated it; so did the trial,
/// on the unwrapped problem) with `settings` (the defaults with the budget of the
/// solve's work) and `seed`, and checks the
/// result with the validator on the unwrapped problem; fills the simplification columns
/// (a failure of either step is recorded in `failure`, and the trial stays a success of
/// the planner: its first solution was valid).
fn simplify_and_check<P: MultiModalProblem + ?Sized, Q: MultiModalProblem + ?Sized>(
    problem: &P,
    trial: SimplifyTrial<'_, '_, Q>,
    report: &PlanReport,
    settings: SimplifyConfig,
    rec: &mut TrialRecord,
) {
    let SimplifyTrial {
        planner,
        experience,
        seed,
    } = trial;
    let config = ValidatorConfig::for_planner(planner.config());
    let simplified = Simplifier::new(planner, settings)
        .and_then(|s| s.simplify_solution(report, seed, experience));
    let out = match simplified {
        Ok(Some(out)) => out,
        Ok(None) => {
            rec.failure = "simplify: the solved report has no path".into();
            return;
        }
        Err(e) => {
            rec.failure = format!("simplify: {e}");
            return;
        }
    };
    if let Err(v) = validate(problem, &out.path, &config) {
        rec.failure = format!("simplify: invalid simplified plan: {v}");
        return;
    }
    rec.simplified_transitions = Some(out.path.mode_changes() as u64);
    rec.simplified_length = Some(out.report.length_after);
    rec.simplify_s = Some(out.report.time.as_secs_f64());
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::toy::ToyLines;

    #[test]
    fn seeds_depend_on_scene_and_trial_only() {
        assert_eq!(seed_for("a", 0), seed_for("a", 0));
        assert_ne!(seed_for("a", 0), seed_for("a", 1));
        assert_ne!(seed_for("a", 0), seed_for("b", 0));
        // Pinned: changing the rule changes every published result.
        // (Checked against an independent Python implementation of the rule.)
        assert_eq!(seed_for("long-monkey-6", 0), 0x9603_7356_ba33_98ca);
    }

    #[test]
    fn a_trial_starts_from_the_scene_settings() {
        let handoff = crate::scenes::load("dual-arm-handoff").expect("shipped");
        let base = handoff.config();
        assert!(base.transition_hold_limits && base.transition_damping > 0.0);
        let spec = TrialSpec {
            scene: "dual-arm-handoff",
            planner: StrategyKind::Augmented,
            trial: 0,
            seed: seed_for("dual-arm-handoff", 0),
            time_limit_s: 12.5,
            leaf_planner: LeafPlannerKind::RrtConnect,
            base,
            simplify: false,
        };
        let config = trial_config(&spec);
        assert_eq!(config.time_limit_s, Some(12.5));
        assert_eq!(config.leaf_planner, LeafPlannerKind::RrtConnect);
        assert_eq!(
            PlannerConfig {
                time_limit_s: base.time_limit_s,
                leaf_planner: base.leaf_planner,
                ..config
            },
            *base
        );
        // A scene without a [planner] table runs on the defaults, as the gate expects.
        let planar = crate::scenes::load("long-monkey-6").expect("shipped");
        let spec = TrialSpec {
            base: planar.config(),
            ..spec
        };
        let expected = PlannerConfig {
            time_limit_s: Some(12.5),
            leaf_planner: LeafPlannerKind::RrtConnect,
            ..PlannerConfig::default()
        };
        assert_eq!(trial_config(&spec), expected);
    }

    #[test]
    fn a_toy_trial_solves_validates_and_replays() {
        let toy = ToyLines::new();
        let spec = TrialSpec {
            scene: "toy-lines",
            planner: StrategyKind::Augmented,
            trial: 0,
            seed: seed_for("toy-lines", 0),
            time_limit_s: 30.0,
            leaf_planner: LeafPlannerKind::Prm,
            base: &PlannerConfig::default(),
            simplify: true,
        };
        let a = run_trial(&toy, &spec);
        assert!(a.success(), "{a:?}");
        assert!(a.failure.is_empty(), "{a:?}");
        let after = a.simplified_transitions.expect("simplified");
        assert!(after >= 3 && after <= a.transitions_in_path, "{a:?}");
        let (before, len) = (
            a.path_length.expect("length"),
            a.simplified_length.expect("len"),
        );
        assert!(after < a.transitions_in_path || len <= before, "{a:?}");
        assert!(a.transitions_in_path >= 3 && a.projections > 0);
        assert!(a.time_s < 30.0 && a.collision_s <= a.time_s);
        let b = run_trial(&toy, &spec);
        assert_eq!(
            (a.iterations, a.projections, a.validity_checks),
            (b.iterations, b.projections, b.validity_checks)
        );
        assert_eq!(
            (a.simplified_transitions, a.simplified_length),
            (b.simplified_transitions, b.simplified_length)
        );
        assert_eq!(a.without_timing(), b.without_timing());
        assert_eq!(a.without_timing().without_timing(), a.without_timing());
        let other = run_trial(
            &toy,
            &TrialSpec {
                trial: 1,
                seed: seed_for("toy-lines", 1),
                ..spec
            },
        );
        assert_ne!(a.without_timing(), other.without_timing());
    }
}
