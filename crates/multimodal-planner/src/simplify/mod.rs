//! Multi-modal path simplification: takes a validated path of a problem and returns one
//! that passes the same independent validator with no more mode changes and, at equal
//! mode changes, no greater weighted length. It owns the passes and their order:
//!
//! - **mode shortcuts** ([`mode_shortcut`]): for leaves i < j of the path that are the same
//!   leaf or can be joined with fewer mode changes ([`lead`]: through a shorter
//!   subsequence of the leaves the path visits between them, or along a shorter family
//!   sequence of the transition graph), transitions are sampled by the planner's generic
//!   projection, seeded at the path's own, and each leaf is planned on from where the new
//!   path enters it to where it leaves it; leaf i keeps its entry and leaf j its exit, and
//!   everything in between is cut out. Same-leaf pairs are tried first, then the others
//!   narrowest first;
//! - **re-planning within a mode-change limit** ([`replan`], once, after the first mode
//!   shortcuts, when the path still has more mode changes than the target: the graph's
//!   fewest from start to goal plus max(1, a quarter of them)): the planner itself solves
//!   the problem with its graph unrolled by mode changes ([`layered`]), so whatever it
//!   finds is that short. This is what removes regrasps that no local shortcut can (a
//!   regrasp whose removal changes every later leaf);
//! - **leaf shortcuts** ([`leaf_shortcut`]): within each segment, the discrete geodesic
//!   between two of its configurations replaces the stretch between them when it is
//!   shorter (the constrained analogue of OMPL's `shortcutPath`; short spans are OMPL's
//!   vertex reduction), each segment's end to end first;
//! - **relocation** ([`relocate`]): a transition configuration moves along the
//!   intersection of its two leaves (seeds near it or near the chord of its neighbours,
//!   projected onto both leaves) when the two adjacent stretches get shorter.
//!
//! Everything reuses the planner's machinery (geodesic, per-leaf planners, transition
//! sampling, the tree search, validator). Budgets are counts and the RNG is seeded, so a
//! seed replays a simplification bit for bit; [`SimplifyConfig::for_solve`] sets them in
//! proportion to the solve's own work (projections for the local passes, of which the mode
//! shortcuts get half; iterations and validity checks for the re-plan); a wall-clock limit
//! only from outside
//! ([`SimplifyConfig::time_limit_s`]). The weighted length is [`path_length`]: the sum, over
//! consecutive configurations of every segment, of the problem's weighted distance (the
//! metric of the validator's step check).

mod error;
mod layered;
mod lead;
mod leaf_shortcut;
mod mode_shortcut;
mod relocate;
mod replan;
mod shape;
mod work;

#[cfg(test)]
mod tests;

pub use error::SimplifyError;

use crate::experience::Experience;
use crate::leaves::LeafPlanners;
use crate::mode::{MultiModalPath, PathSegment};
use crate::planner::Planner;
use crate::problem::MultiModalProblem;
use crate::report::{PlanReport, SearchStats};
use crate::validate::{ValidatorConfig, Violation, distance, validate};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::time::{Duration, Instant};
use work::Work;

/// The budgets of one simplification (all counts, so a seed replays it), with documented
/// defaults.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimplifyConfig {
    /// Rounds of the three passes at most (default 3); a round that changes nothing ends
    /// the simplification.
    pub rounds: u32,
    /// Mode-shortcut attempts (pairs of leaves tried) over the whole simplification
    /// (default 150).
    pub mode_shortcut_attempts: u32,
    /// Mode changes a mode shortcut may put in place of the ones it cuts, at most (default
    /// 3): the length of the shortest family sequence it follows.
    pub max_lead_steps: usize,
    /// Half-width of the box the co-parameter of a new intermediate leaf is drawn from,
    /// around the family's co-parameter at the seed (default 0.2; 1 draws it anywhere).
    pub lead_theta_window: f64,
    /// Tries per mode-shortcut attempt (default 3); each samples the transitions of the
    /// family sequence afresh and plans on every leaf, the intermediate leaves the path's
    /// own first, then new ones near them, then anywhere in their families' boxes.
    pub transitions_per_shortcut: u32,
    /// Whether a path still above the target mode changes after the mode shortcuts is
    /// planned again within that limit (default true; see [`replan_slack`](Self::replan_slack)).
    pub replan: bool,
    /// The target of the re-plan: the fewest mode changes the transition graph allows from
    /// the start to the goal, d, plus max(1, this share of d) (default 0.25). A re-plan that
    /// finds nothing within it tries once more halfway to the path's mode changes.
    pub replan_slack: f64,
    /// Tree-search iterations all re-plans may spend together (default 2000; set by
    /// [`SimplifyConfig::for_solve`] in proportion to the solve's).
    pub replan_iterations: u64,
    /// Iterations [`SimplifyConfig::for_solve`] gives the re-plans per iteration of the
    /// solve (default 16; at least `replan_iterations_min`).
    pub replan_iteration_share: f64,
    /// Iterations [`SimplifyConfig::for_solve`] gives the re-plans at least (default 1000).
    pub replan_iterations_min: u64,
    /// Validity checks all re-plans may make together (default `None`: no limit besides
    /// the iterations; set by [`SimplifyConfig::for_solve`] in proportion to the solve's).
    /// A re-plan iteration costs very different work from scene to scene, and a re-plan
    /// whose limit is out of reach spends its whole budget: this bounds what it wastes.
    pub replan_validity_checks: Option<u64>,
    /// Share of the solve's validity checks that [`SimplifyConfig::for_solve`] allows the
    /// re-plans (default 0.6: planning on the solve's roadmaps, the re-plans that reached
    /// the bound on the lateral monkeys spent 0.52-0.55 of the solve's checks; 0.2 left
    /// most of them above it; one whose limit is out of reach wastes no more than this).
    pub replan_check_share: f64,
    /// Projection attempts of one transition search (default 20, the planner's default
    /// `transition_attempts`).
    pub transition_samples: u32,
    /// Random leaf shortcuts per round, over all segments (default 100), after one
    /// end-to-end attempt per segment.
    pub leaf_shortcut_attempts: u32,
    /// Relocation samples per transition and round (default 4).
    pub relocation_samples: u32,
    /// Half-width of the box relocation seeds are drawn from (default 0.25).
    pub relocation_radius: f64,
    /// Configurations on each side of a transition that a relocation replans (default 10).
    pub relocation_window: usize,
    /// Whether a mode shortcut whose geodesic fails may plan on the leaf with the leaf's
    /// single-mode planner (the planner's kind and sample budget; default true).
    pub plan_on_leaves: bool,
    /// Projections the whole simplification may spend at most (default `None`: no limit
    /// besides the other budgets); see [`SimplifyConfig::for_solve`] for a limit in
    /// proportion to the solve's own work. A count, so a seed still replays.
    pub max_projections: Option<u64>,
    /// Share of the solve's projections that [`SimplifyConfig::for_solve`] allows the
    /// simplification (default 0.2).
    pub work_share: f64,
    /// Projections [`SimplifyConfig::for_solve`] allows at least, however cheap the solve
    /// and however few mode changes its path has (default 250).
    pub min_projections: u64,
    /// Projections [`SimplifyConfig::for_solve`] allows at least per mode change of the
    /// solve's path (default 125): the work a path needs grows with its mode changes (each
    /// a pair of leaves to shortcut, a transition to move, a segment to smooth), so a cheap
    /// solve of a long path still gets its share (a long-monkey-12 path of 16 mode changes
    /// the 2000 the floor was before), and a short one does not pay for a long one's.
    pub min_projections_per_change: u64,
    /// An outer wall-clock limit in seconds (default `None`). Reaching it makes the result
    /// depend on the machine.
    pub time_limit_s: Option<f64>,
}

impl Default for SimplifyConfig {
    fn default() -> Self {
        Self {
            rounds: 3,
            mode_shortcut_attempts: 150,
            max_lead_steps: 3,
            lead_theta_window: 0.2,
            transitions_per_shortcut: 3,
            replan: true,
            replan_slack: 0.25,
            replan_iterations: 2000,
            replan_iteration_share: 16.0,
            replan_iterations_min: 1000,
            replan_validity_checks: None,
            replan_check_share: 0.6,
            transition_samples: 20,
            leaf_shortcut_attempts: 100,
            relocation_samples: 4,
            relocation_radius: 0.25,
            relocation_window: 10,
            plan_on_leaves: true,
            max_projections: None,
            work_share: 0.2,
            min_projections: 250,
            min_projections_per_change: 125,
            time_limit_s: None,
        }
    }
}

impl SimplifyConfig {
    /// These settings with budgets in proportion to a solve's work:
    /// [`max_projections`](Self::max_projections) `work_share` of its projections, at
    /// least `min_projections_per_change` per mode change of its path and at least
    /// `min_projections` (and no more than an explicit limit already set), and
    /// [`replan_iterations`](Self::replan_iterations) `replan_iteration_share` of its
    /// iterations, at least `replan_iterations_min`, and
    /// [`replan_validity_checks`](Self::replan_validity_checks) `replan_check_share` of
    /// its validity checks (no more than a limit already set). The budgets are counts, so the
    /// simplification of a seed's plan still replays.
    #[must_use]
    pub fn for_solve(mut self, stats: &SearchStats) -> Self {
        let share = (self.work_share * stats.projections as f64).ceil() as u64;
        let per_path = self
            .min_projections_per_change
            .saturating_mul(stats.mode_changes);
        let limit = share.max(per_path).max(self.min_projections);
        self.max_projections = Some(self.max_projections.map_or(limit, |m| m.min(limit)));
        let iterations = (self.replan_iteration_share * stats.iterations as f64).ceil() as u64;
        self.replan_iterations = iterations.max(self.replan_iterations_min);
        let checks = (self.replan_check_share * stats.validity_checks as f64).ceil() as u64;
        self.replan_validity_checks = Some(
            self.replan_validity_checks
                .map_or(checks, |c| c.min(checks))
                .max(1),
        );
        self
    }

    /// Checks the fields that can be out of range.
    ///
    /// # Errors
    /// [`SimplifyError::Config`] naming the field.
    pub fn validate(&self) -> Result<(), SimplifyError> {
        let bad = |field, detail: String| Err(SimplifyError::Config { field, detail });
        if !(self.relocation_radius.is_finite() && self.relocation_radius > 0.0) {
            return bad(
                "relocation_radius",
                format!("must be finite and > 0, got {}", self.relocation_radius),
            );
        }
        if !(self.lead_theta_window.is_finite() && self.lead_theta_window >= 0.0) {
            return bad(
                "lead_theta_window",
                format!("must be finite and >= 0, got {}", self.lead_theta_window),
            );
        }
        for (field, value) in [
            ("work_share", self.work_share),
            ("replan_slack", self.replan_slack),
            ("replan_iteration_share", self.replan_iteration_share),
            ("replan_check_share", self.replan_check_share),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return bad(field, format!("must be finite and >= 0, got {value}"));
            }
        }
        if let Some(t) = self.time_limit_s
            && !(t.is_finite() && t > 0.0)
        {
            return bad(
                "time_limit_s",
                format!("must be a positive number of seconds, got {t}"),
            );
        }
        Ok(())
    }
}

/// How a simplification ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "outcome", rename_all = "snake_case")]
pub enum SimplifyOutcome {
    /// A better path (fewer mode changes, or as many and shorter) that passed the
    /// validator.
    Improved,
    /// Nothing better was found within the budgets: the input is returned.
    Unchanged,
    /// The simplified path failed the independent validator (a bug, never a property of
    /// the problem); the input is returned.
    Rejected {
        /// What the validator found.
        violation: Violation,
    },
}

/// Attempts and successes of the three passes of one simplification (deterministic for a
/// seed).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct SimplifyCounts {
    /// Mode shortcuts tried (pairs of leaves).
    pub mode_shortcut_attempts: u64,
    /// Mode shortcuts taken.
    pub mode_shortcuts: u64,
    /// Pairs of leaves passed over because no family sequence of the transition graph
    /// joins them in fewer mode changes (within `max_lead_steps`).
    pub mode_shortcut_no_lead: u64,
    /// Mode shortcuts that failed for want of a transition (their last try).
    pub mode_shortcut_no_transition: u64,
    /// Mode shortcuts that failed because a leaf could not be planned on (geodesic and,
    /// when allowed, the leaf planner; their last try).
    pub mode_shortcut_no_connection: u64,
    /// Mode shortcuts cut short by the work budget.
    pub mode_shortcut_out_of_budget: u64,
    /// Projections the mode shortcuts made.
    pub mode_shortcut_projections: u64,
    /// Leaf shortcuts tried.
    pub leaf_shortcut_attempts: u64,
    /// Leaf shortcuts taken.
    pub leaf_shortcuts: u64,
    /// Transition relocations tried.
    pub relocation_attempts: u64,
    /// Transition relocations taken.
    pub relocations: u64,
    /// Projection attempts of transition sampling.
    pub transition_samples: u64,
    /// Single-mode planner queries (mode shortcuts whose geodesic failed).
    pub leaf_plans: u64,
    /// Of those, the ones that found no path.
    pub leaf_plans_failed: u64,
    /// Re-plans within a mode-change limit run.
    pub replans: u64,
    /// Tree-search iterations of the re-plans.
    pub replan_iterations: u64,
    /// Projections of the re-plans (not in the report's `projections`).
    pub replan_projections: u64,
    /// Validity checks of the re-plans.
    pub replan_validity_checks: u64,
}

/// Before and after of one simplification, and the work it did (everything but `time` is
/// deterministic for a seed).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimplifyReport {
    /// Mode changes of the input path.
    pub mode_changes_before: usize,
    /// Mode changes of the returned path.
    pub mode_changes_after: usize,
    /// Weighted length ([`path_length`]) of the input path.
    pub length_before: f64,
    /// Weighted length of the returned path.
    pub length_after: f64,
    /// How it ended.
    pub outcome: SimplifyOutcome,
    /// Rounds run.
    pub rounds: u32,
    /// Attempts and successes of the three passes.
    #[serde(flatten)]
    pub counts: SimplifyCounts,
    /// Projections over the whole simplification.
    pub projections: u64,
    /// Wall-clock time of the simplification (validation included).
    #[serde(skip)]
    pub time: Duration,
}

/// A simplified path and its report.
#[derive(Debug, Clone, PartialEq)]
pub struct Simplified {
    /// The returned path: the simplified one, or the input when nothing better passed.
    pub path: MultiModalPath,
    /// Before and after.
    pub report: SimplifyReport,
}

/// What is known of a path to simplify.
#[derive(Debug, Clone, Copy)]
enum Input {
    /// Nothing: it is validated first.
    Unchecked,
    /// The planner validated it with its own settings (a [`PlanReport`]'s path): only its
    /// shape is checked.
    PlannerValidated,
}

/// Share of the work budget kept for the length passes after the first mode shortcuts.
const LENGTH_SHARE: f64 = 0.5;

/// The weighted length of `path`: over every segment, the sum of the problem's weighted
/// distances between consecutive configurations (the metric of the validator's step
/// check). The length reported and compared by the simplifier.
pub fn path_length<P: MultiModalProblem + ?Sized>(problem: &P, path: &MultiModalPath) -> f64 {
    path.segments
        .iter()
        .map(|s| states_length(problem, &s.configurations))
        .sum()
}

/// The weighted length of a run of configurations (see [`path_length`]).
fn states_length<P: MultiModalProblem + ?Sized>(problem: &P, states: &[Vec<f64>]) -> f64 {
    states
        .windows(2)
        .map(|w| distance(problem, &w[0], &w[1]))
        .sum()
}

/// Whether (mode changes, length) `a` is strictly better than `b`: fewer mode changes, or
/// as many and shorter.
fn better(a: (usize, f64), b: (usize, f64)) -> bool {
    a.0 < b.0 || (a.0 == b.0 && a.1 < b.1)
}

/// The simplifier of one planner's problem: see the [module documentation](self).
pub struct Simplifier<'a, 'p, P: MultiModalProblem + ?Sized> {
    planner: &'a Planner<'p, P>,
    config: SimplifyConfig,
}

impl<'a, 'p, P: MultiModalProblem + ?Sized> Simplifier<'a, 'p, P> {
    /// A simplifier that plans with `planner`'s problem, settings and leaf planner kind.
    ///
    /// # Errors
    /// [`SimplifyError::Config`] for unusable settings.
    pub fn new(planner: &'a Planner<'p, P>, config: SimplifyConfig) -> Result<Self, SimplifyError> {
        config.validate()?;
        Ok(Self { planner, config })
    }

    /// The settings in use.
    pub fn config(&self) -> &SimplifyConfig {
        &self.config
    }

    /// Simplifies `path` (a path of the planner's problem) with the RNG seeded by `seed`.
    /// The result is never worse than the input and has passed the validator with the
    /// planner's tolerances.
    ///
    /// # Errors
    /// [`SimplifyError::InvalidPath`] when `path` does not pass the validator for this
    /// problem (not valid, or planned for another problem).
    pub fn simplify(&self, path: &MultiModalPath, seed: u64) -> Result<Simplified, SimplifyError> {
        self.simplify_on(
            path,
            seed,
            &mut LeafPlanners::new(self.planner.config()),
            Input::Unchecked,
        )
    }

    /// As [`simplify`](Self::simplify), but planning on the roadmaps of `experience` (the
    /// one `path` was solved on with
    /// [`Planner::solve_with_experience`](crate::Planner::solve_with_experience)): a leaf
    /// the solve planned on is not sampled again from scratch, by the local passes or the
    /// re-plan, and the roadmaps grown here stay in `experience`. A fresh experience
    /// replays [`Planner::solve`](crate::Planner::solve) bit for bit, so solving on one and
    /// simplifying with it is the cheap way to do both; for a seed it still replays.
    ///
    /// # Errors
    /// As [`simplify`](Self::simplify), and [`SimplifyError::Experience`] when the
    /// experience's roadmaps were grown with other single-mode settings than the planner's.
    pub fn simplify_with_experience(
        &self,
        path: &MultiModalPath,
        seed: u64,
        experience: &mut Experience,
    ) -> Result<Simplified, SimplifyError> {
        self.simplify_in(path, seed, experience, Input::Unchecked)
    }

    /// As [`simplify_with_experience`](Self::simplify_with_experience), for the path of
    /// `report`, a report of this simplifier's planner solved on `experience` (`None` when
    /// it is not solved). Its path passed the validator with the planner's own settings
    /// before the planner returned it ([`PlanOutcome::Solved`](crate::PlanOutcome)), the
    /// check [`simplify`](Self::simplify) makes of its input, so it is not walked again
    /// (on long monkey that second walk was a quarter of the simplification's time); only
    /// its shape is checked (start, modes, dimensions), so a report of another problem is
    /// still a typed error. The result is validated as always. For a seed it returns what
    /// [`simplify_with_experience`](Self::simplify_with_experience) returns for the path.
    ///
    /// # Errors
    /// As [`simplify_with_experience`](Self::simplify_with_experience), the
    /// [`SimplifyError::InvalidPath`] only for a path of another shape.
    pub fn simplify_solution(
        &self,
        report: &PlanReport,
        seed: u64,
        experience: &mut Experience,
    ) -> Result<Option<Simplified>, SimplifyError> {
        report
            .path()
            .map(|path| self.simplify_in(path, seed, experience, Input::PlannerValidated))
            .transpose()
    }

    /// [`simplify_with_experience`](Self::simplify_with_experience) of an `input` path.
    fn simplify_in(
        &self,
        path: &MultiModalPath,
        seed: u64,
        experience: &mut Experience,
        input: Input,
    ) -> Result<Simplified, SimplifyError> {
        let leaves = experience.leaves_mut();
        if !leaves.same_settings(&LeafPlanners::new(self.planner.config())) {
            return Err(SimplifyError::Experience);
        }
        self.simplify_on(path, seed, leaves, input)
    }

    /// [`simplify`](Self::simplify) of an `input` path on the leaf planners `leaves`.
    fn simplify_on(
        &self,
        path: &MultiModalPath,
        seed: u64,
        leaves: &mut LeafPlanners,
        input: Input,
    ) -> Result<Simplified, SimplifyError> {
        let started = Instant::now();
        let problem = self.planner.problem();
        let validator = ValidatorConfig::for_planner(self.planner.config());
        match input {
            Input::Unchecked => validate(problem, path, &validator),
            Input::PlannerValidated => shape::check_shape(problem, path, &validator),
        }
        .map_err(|violation| SimplifyError::InvalidPath { violation })?;
        let before = (path.mode_changes(), path_length(problem, path));
        let mut work = Work::new(
            self.planner,
            &self.config,
            leaves,
            ChaCha8Rng::seed_from_u64(seed),
            crate::config::deadline(started, self.config.time_limit_s),
        );
        let mut segments = path.segments.clone();
        let rounds = self.run_rounds(&mut work, &mut segments);
        let candidate = MultiModalPath { segments };
        let after = (candidate.mode_changes(), path_length(problem, &candidate));
        let (path, outcome) = if !better(after, before) {
            (path.clone(), SimplifyOutcome::Unchanged)
        } else {
            match validate(problem, &candidate, &validator) {
                Ok(()) => (candidate, SimplifyOutcome::Improved),
                Err(violation) => (path.clone(), SimplifyOutcome::Rejected { violation }),
            }
        };
        let report = SimplifyReport {
            mode_changes_before: before.0,
            mode_changes_after: path.mode_changes(),
            length_before: before.1,
            length_after: path_length(problem, &path),
            outcome,
            rounds,
            counts: work.counts,
            projections: work.projector.stats().projections,
            time: started.elapsed(),
        };
        Ok(Simplified { path, report })
    }

    /// The passes, round after round, until a round changes nothing or the rounds run out;
    /// returns the rounds run.
    fn run_rounds(&self, work: &mut Work<'_, P>, segments: &mut Vec<PathSegment>) -> u32 {
        let mut shortcuts = mode_shortcut::ModeShortcuts::new(self.config.mode_shortcut_attempts);
        let mut rounds = 0;
        for _ in 0..self.config.rounds {
            if work.spent() {
                break;
            }
            rounds += 1;
            let projections = work.projector.stats().projections;
            let mut cut = shortcuts.run(work, segments);
            work.counts.mode_shortcut_projections +=
                work.projector.stats().projections - projections;
            if rounds == 1 {
                cut |= replan::run(self.planner, work, segments);
                work.reserve(LENGTH_SHARE);
            }
            let smoothed = leaf_shortcut::run(work, segments);
            let moved = relocate::run(work, segments);
            if !(cut || smoothed || moved) {
                break;
            }
        }
        rounds
    }
}

/// Simplifies `path` of `planner`'s problem with `config` and `seed`: see
/// [`Simplifier::simplify`].
///
/// # Errors
/// As [`Simplifier::new`] and [`Simplifier::simplify`].
pub fn simplify<P: MultiModalProblem + ?Sized>(
    planner: &Planner<'_, P>,
    path: &MultiModalPath,
    config: SimplifyConfig,
    seed: u64,
) -> Result<Simplified, SimplifyError> {
    Simplifier::new(planner, config)?.simplify(path, seed)
}
