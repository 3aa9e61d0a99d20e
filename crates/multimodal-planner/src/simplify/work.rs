//! The simplifier's workbench: the planner's own machinery (the discrete geodesic in a
//! [`LeafContext`], the per-leaf single-mode planners of [`LeafPlanners`] (the solve's own
//! roadmaps when it was given them), transition
//! sampling by the generic projection of [`sample_transition`]) bound to one problem, one
//! projector and one seeded RNG, with the counts of one simplification. The three passes
//! (mode shortcuts, leaf shortcuts, relocation) only call these steps.

use super::{SimplifyConfig, SimplifyCounts};
use crate::config::PlannerConfig;
use crate::leaf::leaf_of;
use crate::leaves::{LeafPlanners, LeafQuery};
use crate::mode::Mode;
use crate::planner::Planner;
use crate::problem::MultiModalProblem;
use crate::transition::{
    ThetaSource, Transition, TransitionRequest, TransitionSettings, TransitionWork,
    sample_transition,
};
use constraint_manifold::Projector;
use rand_chacha::ChaCha8Rng;
use single_mode_planner::{LeafContext, Space, StateValidity, discrete_geodesic};
use std::time::Instant;
use transition_graph::{FamilyId, TransitionGraph};

/// Everything a pass works with (see the [module documentation](self)).
pub(super) struct Work<'a, P: MultiModalProblem + ?Sized> {
    pub problem: &'a P,
    pub space: &'a Space,
    pub graph: &'a TransitionGraph,
    pub config: &'a SimplifyConfig,
    pub planner_config: &'a PlannerConfig,
    pub projector: Projector,
    leaves: &'a mut LeafPlanners,
    pub rng: ChaCha8Rng,
    deadline: Option<Instant>,
    /// Projections at which the work budget is spent (see [`reserve`](Self::reserve)).
    limit: Option<u64>,
    pub counts: SimplifyCounts,
}

impl<'a, P: MultiModalProblem + ?Sized> Work<'a, P> {
    /// A workbench for `planner`'s problem (its space, graph, settings and a fresh
    /// projector) planning on `leaves` (leaf planners of the planner's settings: fresh
    /// ones, or the solve's with the roadmaps it grew).
    pub fn new(
        planner: &'a Planner<'_, P>,
        config: &'a SimplifyConfig,
        leaves: &'a mut LeafPlanners,
        rng: ChaCha8Rng,
        deadline: Option<Instant>,
    ) -> Self {
        Self {
            problem: planner.problem(),
            space: planner.space(),
            graph: planner.graph(),
            config,
            planner_config: planner.config(),
            projector: planner.fresh_projector(),
            leaves,
            rng,
            deadline,
            limit: config.max_projections,
            counts: SimplifyCounts::default(),
        }
    }

    /// Runs `f` on the leaf planners with family `f` standing for `alias[f]` (see
    /// [`LeafPlanners::set_alias`]): a problem over copies of the families (the re-plan's
    /// unrolled graph) plans on the same roadmaps.
    pub fn on_aliased_leaves<R>(
        &mut self,
        alias: Vec<FamilyId>,
        f: impl FnOnce(&mut LeafPlanners) -> R,
    ) -> R {
        self.leaves.set_alias(alias);
        let out = f(self.leaves);
        self.leaves.set_alias(Vec::new());
        out
    }

    /// Whether the outer wall-clock limit (if any) has passed.
    pub fn out_of_time(&self) -> bool {
        self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// Seconds left before the outer wall-clock limit, if there is one.
    pub fn remaining_s(&self) -> Option<f64> {
        self.deadline
            .map(|d| d.saturating_duration_since(Instant::now()).as_secs_f64())
    }

    /// Whether the work budget (projections, see [`SimplifyConfig::max_projections`]) or the
    /// outer wall-clock limit is spent.
    pub fn spent(&self) -> bool {
        self.spent_share(1.0)
    }

    /// Whether `share` of the work budget (or the outer wall-clock limit) is spent: the
    /// mode shortcuts stop at half of it, so that the length passes always get their turn.
    pub fn spent_share(&self, share: f64) -> bool {
        self.limit
            .is_some_and(|m| self.projector.stats().projections as f64 >= share * m as f64)
            || self.out_of_time()
    }

    /// Makes sure `share` of the work budget is left from now on (the mode shortcuts may
    /// overrun their half by one leaf plan; the length passes still get theirs).
    pub fn reserve(&mut self, share: f64) {
        if let Some(m) = self.config.max_projections {
            let left = self.projector.stats().projections + (share * m as f64).ceil() as u64;
            self.limit = self.limit.map(|l| l.max(left));
        }
    }

    /// The weighted length of a run of states ([`super::path_length`]'s metric).
    pub fn length(&self, states: &[Vec<f64>]) -> f64 {
        super::states_length(self.problem, states)
    }

    /// The discrete geodesic from `a` to `b` on the leaf of `mode` (both included), or
    /// `None` when the walk stops short. `a` must be a good state of that leaf.
    pub fn geodesic(&mut self, mode: &Mode, a: &[f64], b: &[f64]) -> Option<Vec<Vec<f64>>> {
        let problem = self.problem;
        let leaf = leaf_of(problem, mode)?;
        let validity = |q: &[f64]| problem.is_valid(q, mode);
        let validity: &dyn StateValidity = &validity;
        let mut context =
            LeafContext::new(leaf.as_ref(), validity, self.space, &mut self.projector);
        discrete_geodesic(&mut context, self.planner_config.geodesic(), a, b).ok()
    }

    /// A path from `a` to `b` on the leaf of `mode`: the geodesic, else (when the settings
    /// allow it) the leaf's single-mode planner with the planner's sample budget. Both
    /// endpoints are kept bit for bit.
    pub fn connect(&mut self, mode: &Mode, a: &[f64], b: &[f64]) -> Option<Vec<Vec<f64>>> {
        if let Some(states) = self.geodesic(mode, a, b) {
            return Some(states);
        }
        if !self.config.plan_on_leaves || self.spent() {
            return None;
        }
        self.counts.leaf_plans += 1;
        let problem = self.problem;
        let leaf = leaf_of(problem, mode)?;
        let query = LeafQuery {
            problem,
            space: self.space,
            mode,
            leaf: leaf.as_ref(),
            start: a,
            goal: b,
        };
        let Ok(planned) =
            self.leaves
                .plan(query, &mut self.projector, &mut self.rng, self.deadline)
        else {
            self.counts.leaf_plans_failed += 1;
            return None;
        };
        let states = planned.states;
        let ends_kept = states.first().is_some_and(|s| s.as_slice() == a)
            && states.last().is_some_and(|s| s.as_slice() == b);
        ends_kept.then_some(states)
    }

    /// A transition from the leaf of `from` into `to_family`, its co-parameter drawn from
    /// `theta` (fixed to keep a leaf of the path), valid in both modes, found by the
    /// planner's transition sampling from `seeds` around `near`.
    pub fn transition(
        &mut self,
        from: &Mode,
        to_family: FamilyId,
        theta: ThetaSource,
        near: &[f64],
        seeds: Seeds,
    ) -> Option<Transition> {
        let from_leaf = leaf_of(self.problem, from)?;
        let request = TransitionRequest {
            from_q: near,
            from_mode: from,
            to_family,
            theta,
        };
        let settings = TransitionSettings {
            attempts: seeds.attempts,
            near_probability: seeds.near_probability,
            near_radius: seeds.radius,
            // The seed and step rule of the planner's own transitions.
            ..TransitionSettings::of(self.planner_config)
        };
        let mut work = TransitionWork::default();
        let found = sample_transition(
            self.problem,
            from_leaf.as_ref(),
            &request,
            &settings,
            &mut self.projector,
            &mut self.rng,
            &mut work,
        );
        self.counts.transition_samples += work.attempts;
        found
    }

    /// A transition onto the leaf of `to` exactly (see [`transition`](Self::transition)):
    /// its configuration.
    pub fn transition_to_leaf(
        &mut self,
        from: &Mode,
        to: &Mode,
        near: &[f64],
        seeds: Seeds,
    ) -> Option<Vec<f64>> {
        let theta = ThetaSource::Fixed(to.theta.clone());
        self.transition(from, to.family, theta, near, seeds)
            .map(|t| t.q)
    }
}

/// Where transition seeds come from.
#[derive(Debug, Clone, Copy)]
pub(super) struct Seeds {
    /// Projection attempts.
    pub attempts: u32,
    /// Probability of a seed near the given configuration.
    pub near_probability: f64,
    /// Half-width of the box of near seeds.
    pub radius: f64,
}

/// Whether two modes are the same leaf: same family and the same co-parameter bits (the
/// planner's leaf identity).
pub(super) fn same_leaf(a: &Mode, b: &Mode) -> bool {
    a.family == b.family
        && a.theta.len() == b.theta.len()
        && a.theta
            .iter()
            .zip(&b.theta)
            .all(|(x, y)| x.to_bits() == y.to_bits())
}
