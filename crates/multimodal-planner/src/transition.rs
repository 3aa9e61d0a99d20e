//! Transition sampling (DESIGN §3.3): configurations on the intersection of the current
//! leaf and a leaf of the next family, found by the generic projection from a seed (the
//! expanding node's configuration, a point near it, or uniform in the bounds), with the
//! projection's step rule (damping, step limit, joint limits) from the settings. No
//! domain-specific sampler is involved.

use crate::leaf::{coparameter_of, leaf_of};
use crate::mode::Mode;
use crate::problem::MultiModalProblem;
use constraint_manifold::{Constraint, ProjectionOptions, Projector, Stacked, sample_interval};
use rand::Rng;
use transition_graph::{CellIndex, FamilyId, TransitionGraph};

/// Where the next family's co-parameter is drawn from.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum ThetaSource {
    /// Uniformly in this box (a lead cell, possibly narrowed to the goal box).
    Box { lower: Vec<f64>, upper: Vec<f64> },
    /// Exactly this value (the leaf of the goal configuration).
    Fixed(Vec<f64>),
}

impl ThetaSource {
    /// The box of `cell` of `family` (all of [0,1]^d for `None`). When the step aims at the
    /// goal (`to_goal`: the iteration's destination is the goal and this step enters the
    /// goal family), the box is narrowed to the goal box where the two overlap, or fixed to
    /// the goal configuration's leaf when one is given.
    pub(crate) fn for_step<P: MultiModalProblem + ?Sized>(
        problem: &P,
        graph: &TransitionGraph,
        family: FamilyId,
        cell: Option<CellIndex>,
        to_goal: bool,
    ) -> Option<Self> {
        let goal = problem.goal();
        let to_goal = to_goal && family == goal.family;
        if to_goal && let Some(q) = &goal.configuration {
            return Some(ThetaSource::Fixed(coparameter_of(problem, family, q)));
        }
        let d = graph.family(family).ok()?.dim();
        let (mut lower, mut upper) = match cell {
            Some(c) => graph.cell_bounds(family, c).ok()?,
            None => (vec![0.0; d], vec![1.0; d]),
        };
        if to_goal {
            let lo: Vec<f64> = lower
                .iter()
                .zip(&goal.theta_lower)
                .map(|(a, b)| a.max(*b))
                .collect();
            let hi: Vec<f64> = upper
                .iter()
                .zip(&goal.theta_upper)
                .map(|(a, b)| a.min(*b))
                .collect();
            if lo.iter().zip(&hi).all(|(l, h)| l <= h) {
                lower = lo;
                upper = hi;
            }
        }
        Some(ThetaSource::Box { lower, upper })
    }

    fn draw<R: Rng + ?Sized>(&self, rng: &mut R) -> Vec<f64> {
        match self {
            ThetaSource::Fixed(t) => t.clone(),
            ThetaSource::Box { lower, upper } => lower
                .iter()
                .zip(upper)
                .map(|(l, u)| sample_interval(rng, *l, *u))
                .collect(),
        }
    }
}

/// What a transition search needs besides the problem.
pub(crate) struct TransitionRequest<'a> {
    /// The expanding node's configuration.
    pub from_q: &'a [f64],
    /// The expanding node's mode.
    pub from_mode: &'a Mode,
    /// The family to transition into.
    pub to_family: FamilyId,
    /// Where its co-parameter is drawn from.
    pub theta: ThetaSource,
}

/// Settings of transition sampling (from the planner config).
#[derive(Debug, Clone, Copy)]
pub(crate) struct TransitionSettings {
    pub attempts: u32,
    pub node_probability: f64,
    pub near_probability: f64,
    pub near_radius: f64,
    pub damping: f64,
    pub max_step: Option<f64>,
    pub hold_limits: bool,
}

impl TransitionSettings {
    /// The settings of `config`.
    pub(crate) fn of(config: &crate::PlannerConfig) -> Self {
        Self {
            attempts: config.transition_attempts,
            node_probability: config.transition_node_probability,
            near_probability: config.transition_near_probability,
            near_radius: config.transition_near_radius,
            damping: config.transition_damping,
            max_step: config.transition_max_step,
            hold_limits: config.transition_hold_limits,
        }
    }
}

/// A transition found: the configuration and its mode in the next family (theta = pi(q),
/// or the fixed goal leaf's theta).
pub(crate) struct Transition {
    pub q: Vec<f64>,
    pub mode: Mode,
}

/// Work of one transition search.
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct TransitionWork {
    pub attempts: u64,
    pub validity_checks: u64,
}

/// Searches for a transition; `None` when every attempt failed.
pub(crate) fn sample_transition<P: MultiModalProblem + ?Sized, R: Rng + ?Sized>(
    problem: &P,
    from_leaf: &dyn Constraint,
    request: &TransitionRequest<'_>,
    settings: &TransitionSettings,
    projector: &mut Projector,
    rng: &mut R,
    work: &mut TransitionWork,
) -> Option<Transition> {
    let bounds = problem.bounds();
    let n = bounds.dim();
    let mut q = vec![0.0; n];
    let options = ProjectionOptions {
        damping: settings.damping,
        max_step: settings.max_step,
        limits: settings.hold_limits.then_some(bounds),
    };
    for _ in 0..settings.attempts {
        work.attempts += 1;
        let theta_b = request.theta.draw(rng);
        let target = Mode::new(request.to_family, theta_b);
        let to_leaf = leaf_of(problem, &target)?;
        let both = Stacked::new(from_leaf, to_leaf.as_ref()).ok()?;
        // Drawn only when asked for, so that probability 0 leaves the random stream as it was.
        if settings.node_probability > 0.0 && rng.random::<f64>() < settings.node_probability {
            q.copy_from_slice(request.from_q);
        } else if rng.random::<f64>() < settings.near_probability {
            bounds.sample_near(rng, request.from_q, settings.near_radius, &mut q);
        } else {
            bounds.sample_uniform(rng, &mut q);
        }
        if projector.project_with(&both, &mut q, &options).is_err() || !bounds.wrap_into(&mut q) {
            continue;
        }
        // The same pose with each quaternion on the node's side of the sphere: the other
        // side is another component of the leaf, out of reach of a motion from the node.
        bounds.align_to(&mut q, request.from_q);
        // The node's leaf: pi(q) exactly, or the fixed goal leaf it was projected onto (so
        // that every approach to the goal configuration shares that leaf's roadmap).
        let theta = match &request.theta {
            ThetaSource::Fixed(t) => t.clone(),
            ThetaSource::Box { .. } => coparameter_of(problem, request.to_family, &q),
        };
        if theta.iter().any(|t| !(0.0..=1.0).contains(t)) {
            continue;
        }
        let mode = Mode::new(request.to_family, theta);
        work.validity_checks += 1;
        if !problem.is_valid(&q, request.from_mode) {
            continue;
        }
        work.validity_checks += 1;
        if !problem.is_valid(&q, &mode) {
            continue;
        }
        return Some(Transition { q, mode });
    }
    None
}
