//! Preflight warnings: impossibilities that a quick, seeded probe finds before any search,
//! so a scene author hears about them at once instead of after the time limit. Two are
//! the planner's own ([`preflight_warnings`]): a family edge with no transition at any
//! probed co-parameter, and a goal box with no valid configuration at any probed
//! co-parameter. A domain adds its own (a start that only just clears an obstacle,
//! [`PreflightWarning::StartTouching`]). A probe is a count of projections from a fixed
//! seed, so the warnings of a scene are the same on every run; finding nothing is no proof
//! (the probe is small), which is why these are warnings and not errors.

use crate::config::PlannerConfig;
use crate::leaf::{coparameter_of, leaf_of};
use crate::mode::Mode;
use crate::problem::MultiModalProblem;
use crate::report::ProblemError;
use crate::validate::family_name;
use constraint_manifold::{Constraint, ProjectionConfig, Projector, Stacked, sample_interval};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::fmt;
use transition_graph::FamilyId;

/// How hard the probe looks: `count` tries per family edge and for the goal box, from a
/// random number generator seeded with `seed` (and the edge's index).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ProbeConfig {
    /// Tries per family edge and for the goal box (default 512).
    pub count: u32,
    /// The probe's seed (default 17); independent of any solve's seed.
    pub seed: u64,
}

impl Default for ProbeConfig {
    fn default() -> Self {
        Self {
            count: 512,
            seed: 17,
        }
    }
}

/// A by-construction impossibility found before search, with the names an author needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "warning", rename_all = "snake_case")]
pub enum PreflightWarning {
    /// No configuration on both families' leaves was valid in both modes at any probed
    /// pair of co-parameters: the edge most likely never yields a transition.
    ImpossibleEdge {
        /// The edge's source family.
        from: String,
        /// The edge's destination family.
        to: String,
        /// Tries made.
        probes: u32,
    },
    /// No valid configuration of the goal family was found with a co-parameter in the
    /// goal box: no leaf of the goal can be reached.
    GoalBoxUnreachable {
        /// The goal family.
        family: String,
        /// Tries made.
        probes: u32,
    },
    /// The start is closer than the contact tolerance to an obstacle it may not touch:
    /// valid, but most motions from it collide.
    StartTouching {
        /// The start family.
        family: String,
        /// The body (or link) that only just clears the obstacle.
        body: String,
        /// The obstacle.
        obstacle: String,
        /// Their distance.
        distance: f64,
        /// The scene's contact tolerance.
        tolerance: f64,
    },
}

impl PreflightWarning {
    /// A concrete change to the scene that removes the cause.
    pub fn fix(&self) -> String {
        match self {
            PreflightWarning::ImpossibleEdge { from, to, .. } => format!(
                "check that {from} and {to} can hold at once (reach, obstacles, the grasp's \
                 offset against the shapes' sizes); if they cannot, remove the edge \
                 {from} -> {to} (or narrow the rule's reach)"
            ),
            PreflightWarning::GoalBoxUnreachable { family, .. } => format!(
                "widen the goal box of {family} (goal.lower / goal.upper) or move what blocks \
                 it; a co-parameter box of [0, 1] per dimension is all of the family"
            ),
            PreflightWarning::StartTouching {
                body,
                obstacle,
                distance,
                tolerance,
                ..
            } => format!(
                "move the start so that '{body}' keeps at least {tolerance:.3e} from \
                 '{obstacle}' (it is {distance:.3e} away), or, if it rests there, make the \
                 obstacle the support of its surface"
            ),
        }
    }

    /// The warning's kind, as its JSON form tags it: `impossible_edge`,
    /// `goal_box_unreachable` or `start_touching`.
    pub fn kind(&self) -> &'static str {
        match self {
            PreflightWarning::ImpossibleEdge { .. } => "impossible_edge",
            PreflightWarning::GoalBoxUnreachable { .. } => "goal_box_unreachable",
            PreflightWarning::StartTouching { .. } => "start_touching",
        }
    }

    /// The family names the warning is about.
    pub fn families(&self) -> Vec<&str> {
        match self {
            PreflightWarning::ImpossibleEdge { from, to, .. } => vec![from, to],
            PreflightWarning::GoalBoxUnreachable { family, .. }
            | PreflightWarning::StartTouching { family, .. } => vec![family],
        }
    }
}

impl fmt::Display for PreflightWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PreflightWarning::ImpossibleEdge { from, to, probes } => write!(
                f,
                "family edge {from} -> {to}: no transition at any of {probes} probed \
                 co-parameters (no configuration on both leaves is valid in both modes)"
            ),
            PreflightWarning::GoalBoxUnreachable { family, probes } => write!(
                f,
                "goal family {family}: no valid configuration with a co-parameter in the goal \
                 box at any of {probes} probes"
            ),
            PreflightWarning::StartTouching {
                family,
                body,
                obstacle,
                distance,
                ..
            } => write!(
                f,
                "start (in {family}): '{body}' is {distance:.3e} from obstacle '{obstacle}', \
                 closer than the contact tolerance: it touches it"
            ),
        }
    }
}

/// The planner's preflight warnings for `problem`: every family edge with no transition
/// at any of `probe.count` tries, then the goal box if no valid configuration in it was
/// found. A try draws both co-parameters uniformly (the goal's within the goal box) and a
/// configuration uniformly in the bounds, projects it onto both leaves (and, for an edge,
/// failing that onto the source leaf and the destination family with its co-parameter
/// free), and asks the problem's validity in both modes.
///
/// # Errors
/// [`ProblemError::Projection`] when `config`'s projection settings are unusable.
pub fn preflight_warnings<P: MultiModalProblem + ?Sized>(
    problem: &P,
    config: &PlannerConfig,
    probe: &ProbeConfig,
) -> Result<Vec<PreflightWarning>, ProblemError> {
    let mut prober = Prober {
        problem,
        projector: Projector::new(ProjectionConfig {
            tolerance: config.tolerance,
            max_iterations: config.projection_iterations,
            ..ProjectionConfig::default()
        })
        .map_err(|e| ProblemError::Projection(e.to_string()))?,
        q: vec![0.0; problem.bounds().dim()],
        sample: vec![0.0; problem.bounds().dim()],
    };
    let mut out = Vec::new();
    for (k, (_, a, b)) in problem.graph().edges().enumerate() {
        let mut rng = ChaCha8Rng::seed_from_u64(probe.seed ^ (k as u64).wrapping_mul(PHI));
        if !(0..probe.count).any(|_| prober.edge_try(a, b, &mut rng)) {
            out.push(PreflightWarning::ImpossibleEdge {
                from: family_name(problem, a),
                to: family_name(problem, b),
                probes: probe.count,
            });
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(probe.seed ^ u64::MAX);
    if !(0..probe.count).any(|_| prober.goal_try(&mut rng)) {
        out.push(PreflightWarning::GoalBoxUnreachable {
            family: family_name(problem, problem.goal().family),
            probes: probe.count,
        });
    }
    Ok(out)
}

/// Spreads the edges' seeds (the golden ratio in 64 bits).
const PHI: u64 = 0x9E37_79B9_7F4A_7C15;

/// The probe's state: the problem, a projector and configuration buffers (the one being
/// projected, and the try's uniform sample, kept for the second projection).
struct Prober<'p, P: ?Sized> {
    problem: &'p P,
    projector: Projector,
    q: Vec<f64>,
    sample: Vec<f64>,
}

impl<P: MultiModalProblem + ?Sized> Prober<'_, P> {
    /// One try at a transition along the edge `a` -> `b`.
    fn edge_try(&mut self, a: FamilyId, b: FamilyId, rng: &mut ChaCha8Rng) -> bool {
        let (Some(mode_a), Some(mode_b)) = (self.random_mode(a, rng), self.random_mode(b, rng))
        else {
            return false;
        };
        let problem = self.problem;
        let (Some(leaf_a), Some(leaf_b)) = (leaf_of(problem, &mode_a), leaf_of(problem, &mode_b))
        else {
            return false;
        };
        problem.bounds().sample_uniform(rng, &mut self.q);
        self.sample.copy_from_slice(&self.q);
        if self.lands(leaf_a.as_ref(), leaf_b.as_ref(), &mode_a, Some(&mode_b)) {
            return true;
        }
        // The destination's co-parameter free: wherever on its family the projection lands.
        let family_b = problem.family_constraint(b);
        if family_b.codim() == 0 {
            return false;
        }
        self.q.copy_from_slice(&self.sample);
        self.lands(leaf_a.as_ref(), family_b, &mode_a, None) && {
            let theta = coparameter_of(problem, b, &self.q);
            theta.iter().all(|t| (0.0..=1.0).contains(t))
                && problem.is_valid(&self.q, &Mode::new(b, theta))
        }
    }

    /// One try at a valid configuration of the goal family inside the goal box.
    fn goal_try(&mut self, rng: &mut ChaCha8Rng) -> bool {
        let problem = self.problem;
        let goal = problem.goal();
        let theta: Vec<f64> = goal
            .theta_lower
            .iter()
            .zip(&goal.theta_upper)
            .map(|(l, u)| sample_interval(rng, *l, *u))
            .collect();
        let mode = Mode::new(goal.family, theta);
        let Some(leaf) = leaf_of(problem, &mode) else {
            return false;
        };
        problem.bounds().sample_uniform(rng, &mut self.q);
        self.projector.project(leaf.as_ref(), &mut self.q).is_ok()
            && problem.bounds().wrap_into(&mut self.q)
            && problem.is_valid(&self.q, &mode)
    }

    /// `family`'s mode at a uniform co-parameter (`None` for a family not in the graph).
    fn random_mode(&self, family: FamilyId, rng: &mut ChaCha8Rng) -> Option<Mode> {
        let d = self.problem.graph().family(family).ok()?.dim();
        Some(Mode::new(
            family,
            (0..d).map(|_| sample_interval(rng, 0.0, 1.0)).collect(),
        ))
    }

    /// Projects the buffer onto `first` and `second` together: true when it lands in the
    /// bounds (angles wrapped by whole turns, as the planner does) and is valid in `mode_a` (and `mode_b`, when given).
    fn lands(
        &mut self,
        first: &dyn Constraint,
        second: &dyn Constraint,
        mode_a: &Mode,
        mode_b: Option<&Mode>,
    ) -> bool {
        let Ok(both) = Stacked::new(first, second) else {
            return false;
        };
        self.projector.project(&both, &mut self.q).is_ok()
            && self.problem.bounds().wrap_into(&mut self.q)
            && self.problem.is_valid(&self.q, mode_a)
            && mode_b.is_none_or(|m| self.problem.is_valid(&self.q, m))
    }
}
