//! The synergistic multi-modal tree search (DESIGN §3.6): one planner, parameterised by the
//! lead strategy (Uniform, Dijkstra or Augmented).

use crate::config::PlannerConfig;
use crate::experience::Experience;
use crate::leaf::{coparameter_of, leaf_of};
use crate::leaves::LeafPlanners;
use crate::mode::{Mode, MultiModalPath};
use crate::preflight::check_problem;
use crate::problem::MultiModalProblem;
use crate::progress::ProgressTracker;
use crate::report::{PlanOutcome, PlanReport, ProblemError, SearchFailure, SearchStats};
use crate::stop::StopFlag;
use crate::transition::{
    ThetaSource, Transition, TransitionRequest, TransitionSettings, TransitionWork,
    sample_transition,
};
use crate::tree::{NodeEnd, SearchTree};
use crate::validate::{ValidatorConfig, validate};
use constraint_manifold::{Constraint, ProjectionConfig, Projector, sample_interval};
use lead_planner::{
    Attempt, Lead, LeadError, LeadQuery, LeadStep, LeadStrategy, StrategyKind, Target,
    build_strategy, strategy_with_weights,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use single_mode_planner::Space;
use std::time::Instant;
use transition_graph::{CellIndex, FamilyId, Outcome, TransitionGraph, TransitionWeights};

/// The multi-modal planner for one problem: checks the problem once, then solves it for
/// any number of seeds. Each [`solve`](Self::solve) starts from scratch (fresh tree, fresh
/// weights, fresh roadmaps), so the same seed always gives the same run;
/// [`solve_with_experience`](Self::solve_with_experience) keeps weights and roadmaps
/// between queries.
pub struct Planner<'p, P: MultiModalProblem + ?Sized> {
    problem: &'p P,
    graph: TransitionGraph,
    config: PlannerConfig,
    kind: StrategyKind,
    space: Space,
    /// A fresh projector with the configured tolerance; each solve starts from a copy.
    projector: Projector,
    /// Raised from outside to end a solve early ([`SearchFailure::Stopped`]).
    stop: StopFlag,
}

/// A destination of one iteration: a family, a co-parameter and a configuration.
struct Destination {
    is_goal: bool,
    family: FamilyId,
    theta: Vec<f64>,
    q: Vec<f64>,
}

impl<'p, P: MultiModalProblem + ?Sized> Planner<'p, P> {
    /// Checks the configuration, the start and the goal (see [`ProblemError`]) and prepares
    /// the graph with the configured cells.
    pub fn new(
        problem: &'p P,
        config: PlannerConfig,
        kind: StrategyKind,
    ) -> Result<Self, ProblemError> {
        config.validate()?;
        let graph = planning_graph(problem, &config)?;
        let space = match problem.distance_weights() {
            Some(w) => Space::with_weights(problem.bounds().clone(), w.to_vec())
                .map_err(|e| ProblemError::DistanceWeights(e.to_string()))?,
            None => Space::new(problem.bounds().clone()),
        };
        let projector = Projector::new(ProjectionConfig {
            tolerance: config.tolerance,
            max_iterations: config.projection_iterations,
            ..ProjectionConfig::default()
        })
        .map_err(|e| ProblemError::Projection(e.to_string()))?;
        check_problem(problem, &config)?;
        build_strategy(kind, &graph, config.weights)
            .map_err(|e| ProblemError::Strategy(e.to_string()))?;
        Ok(Self {
            problem,
            graph,
            config,
            kind,
            space,
            projector,
            stop: StopFlag::default(),
        })
    }

    /// This planner, stopping its solves when `stop` is raised (checked with the deadline).
    #[must_use]
    pub fn with_stop_flag(mut self, stop: StopFlag) -> Self {
        self.stop = stop;
        self
    }

    /// The strategy this planner uses.
    pub fn strategy(&self) -> StrategyKind {
        self.kind
    }

    /// The configuration in use.
    pub fn config(&self) -> &PlannerConfig {
        &self.config
    }

    /// The transition graph with the configured cells.
    pub fn graph(&self) -> &TransitionGraph {
        &self.graph
    }

    /// The problem planned on (for the simplifier, which plans on its leaves).
    pub(crate) fn problem(&self) -> &'p P {
        self.problem
    }

    /// The ambient space with the problem's distance weights.
    pub(crate) fn space(&self) -> &Space {
        &self.space
    }

    /// A fresh projector with the configured tolerance (the one each solve starts from).
    pub(crate) fn fresh_projector(&self) -> Projector {
        self.projector.clone()
    }

    /// Solves from scratch (fresh tree, fresh weights, fresh roadmaps) with a strategy of
    /// the planner's kind, seeded with `seed`: the same seed replays the same run.
    pub fn solve(&self, seed: u64) -> PlanReport {
        self.solve_on_leaves(seed, &mut LeafPlanners::new(&self.config))
    }

    /// Solves with the given strategy (which keeps what it learns: pass one that was used
    /// before to start from its weights) and fresh roadmaps.
    pub fn solve_with(&self, seed: u64, strategy: &mut dyn LeadStrategy) -> PlanReport {
        let mut leaves = LeafPlanners::new(&self.config);
        self.run(seed, strategy, &mut leaves)
    }

    /// Solves from scratch but on `leaves` (fresh weights, a fresh tree; the roadmaps
    /// `leaves` already hold, which this solve extends): the simplifier's re-plan, on the
    /// solve's roadmaps.
    pub(crate) fn solve_on_leaves(&self, seed: u64, leaves: &mut LeafPlanners) -> PlanReport {
        match build_strategy(self.kind, &self.graph, self.config.weights) {
            Ok(mut s) => self.run(seed, s.as_mut(), leaves),
            Err(e) => PlanReport::failed(SearchFailure::Internal(e.to_string()), seed),
        }
    }

    /// Solves on top of `experience`: its learnt weights and the roadmaps of every leaf it
    /// planned on, which this solve extends. Use one experience for several queries (other
    /// seeds, or other starts and goals of the same scene through
    /// [`WithQuery`](crate::WithQuery)); a fresh one ([`Planner::experience`]) replays
    /// [`solve`](Self::solve) bit for bit.
    ///
    /// # Errors
    /// [`ProblemError::Experience`] when the experience was made for another strategy,
    /// graph or single-mode settings.
    pub fn solve_with_experience(
        &self,
        seed: u64,
        experience: &mut Experience,
    ) -> Result<PlanReport, ProblemError> {
        experience.check_fits(self.kind, &self.graph, &LeafPlanners::new(&self.config))?;
        let report = experience.run_query(|strategy, leaves| self.run(seed, strategy, leaves));
        Ok(report)
    }

    /// A fresh experience for this planner: base weights, no roadmaps.
    ///
    /// # Errors
    /// [`ProblemError::Strategy`] when the strategy cannot be built.
    pub fn experience(&self) -> Result<Experience, ProblemError> {
        let strategy = build_strategy(self.kind, &self.graph, self.config.weights)
            .map_err(|e| ProblemError::Strategy(e.to_string()))?;
        Ok(Experience::new(strategy, LeafPlanners::new(&self.config)))
    }

    /// An experience that starts from `prior` (weights learnt before, e.g. loaded from a
    /// saved file) and no roadmaps.
    ///
    /// # Errors
    /// [`ProblemError::Experience`] when the weights do not fit this planner's graph or
    /// strategy (Uniform learns no weights).
    pub fn experience_from_prior(
        &self,
        prior: TransitionWeights,
    ) -> Result<Experience, ProblemError> {
        let strategy = strategy_with_weights(self.kind, &self.graph, prior)
            .map_err(|e| ProblemError::Experience(format!("the prior weights: {e}")))?;
        Ok(Experience::new(strategy, LeafPlanners::new(&self.config)))
    }

    /// One search with `strategy` and `leaves`, then the planner's own validation of the
    /// path it found.
    fn run(
        &self,
        seed: u64,
        strategy: &mut dyn LeadStrategy,
        leaves: &mut LeafPlanners,
    ) -> PlanReport {
        let mut run = Run::new(self, seed, leaves);
        // The time limit reaches into the lead search too (over millions of cells it
        // would otherwise run on); a kept strategy must not carry it to the next query.
        strategy.set_deadline(run.deadline);
        let outcome = run.search(strategy);
        strategy.set_deadline(None);
        let mut stats = run.finish_stats();
        let progress = run.progress.finish(&run.tree);
        let outcome = match outcome {
            Ok(path) => self.self_validated(path),
            Err(failure) => PlanOutcome::Failed(failure),
        };
        if let PlanOutcome::Solved(path) = &outcome {
            stats.mode_changes = path.mode_changes() as u64;
        }
        PlanReport {
            outcome,
            stats,
            weights: strategy.weights().cloned(),
            progress,
            seed,
        }
    }

    /// The planner's own guarantee: a found path is checked independently before it is
    /// returned, and a rejected one keeps the validator's typed [`Violation`](crate::Violation).
    fn self_validated(&self, path: MultiModalPath) -> PlanOutcome {
        match validate(
            self.problem,
            &path,
            &ValidatorConfig::for_planner(&self.config),
        ) {
            Ok(()) => PlanOutcome::Solved(path),
            Err(violation) => PlanOutcome::Failed(SearchFailure::InvalidPlan { violation }),
        }
    }
}

/// The transition graph a planner with `config` plans over: the problem's, or a copy with
/// `config.cells_per_dim` cells for every family. Weights learnt (or saved) by such a
/// planner fit this graph.
///
/// # Errors
/// [`ProblemError::Strategy`] when the graph cannot be rebuilt with those cells.
pub fn planning_graph<P: MultiModalProblem + ?Sized>(
    problem: &P,
    config: &PlannerConfig,
) -> Result<TransitionGraph, ProblemError> {
    match config.cells_per_dim {
        Some(cells) => regrid(problem.graph(), cells),
        None => Ok(problem.graph().clone()),
    }
}

/// Copies `graph` with `cells` cells per dimension for every family (same ids, names,
/// dimensions and edges).
fn regrid(graph: &TransitionGraph, cells: u32) -> Result<TransitionGraph, ProblemError> {
    let err = |e: transition_graph::GraphError| ProblemError::Strategy(e.to_string());
    let mut out = TransitionGraph::with_default_cells(cells).map_err(err)?;
    for f in graph.families() {
        out.add_family(f.name(), f.dim()).map_err(err)?;
    }
    for (_, a, b) in graph.edges() {
        out.add_edge(a, b).map_err(err)?;
    }
    Ok(out)
}

/// The state of one solve.
struct Run<'a, 'p, P: MultiModalProblem + ?Sized> {
    planner: &'a Planner<'p, P>,
    rng: ChaCha8Rng,
    projector: Projector,
    tree: SearchTree,
    leaves: &'a mut LeafPlanners,
    stats: SearchStats,
    progress: ProgressTracker,
    started: Instant,
    deadline: Option<Instant>,
}

/// How following one lead step ended.
enum StepEnd {
    /// A new tree node (its index).
    Reached(usize),
    /// The step failed (recorded with the strategy); the lead stops here.
    Failed,
}

impl<'a, 'p, P: MultiModalProblem + ?Sized> Run<'a, 'p, P> {
    fn new(planner: &'a Planner<'p, P>, seed: u64, leaves: &'a mut LeafPlanners) -> Self {
        let c = &planner.config;
        let projector = planner.projector.clone();
        let started = Instant::now();
        let problem = planner.problem;
        Self {
            planner,
            rng: ChaCha8Rng::seed_from_u64(seed),
            projector,
            tree: SearchTree::new(
                problem.start_configuration().to_vec(),
                problem.start_mode().clone(),
            ),
            leaves,
            stats: SearchStats::default(),
            progress: ProgressTracker::new(
                &planner.graph,
                problem.goal().family,
                problem.start_mode().family,
            ),
            started,
            deadline: crate::config::deadline(started, c.time_limit_s),
        }
    }

    /// The run's statistics with the totals that are read off its parts at the end.
    fn finish_stats(&mut self) -> SearchStats {
        let mut stats = std::mem::take(&mut self.stats);
        stats.projections = self.projector.stats().projections;
        stats.newton_steps = self.projector.stats().newton_steps;
        stats.roadmaps = self.leaves.len() as u64;
        stats.roadmap_nodes = self.leaves.total_nodes() as u64;
        stats.tree_nodes = self.tree.len() as u64;
        stats.total_time = self.started.elapsed();
        stats
    }

    fn out_of_time(&self) -> bool {
        self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    fn search(&mut self, strategy: &mut dyn LeadStrategy) -> Result<MultiModalPath, SearchFailure> {
        if let Some(path) = self.try_finish(0) {
            return Ok(path);
        }
        let cfg = &self.planner.config;
        for _ in 0..cfg.max_iterations {
            if self.planner.stop.is_stopped() {
                return Err(SearchFailure::Stopped);
            }
            if self.out_of_time() {
                return Err(SearchFailure::TimeLimit {
                    seconds: cfg.time_limit_s.unwrap_or(0.0),
                });
            }
            self.stats.iterations += 1;
            let dest = self.sample_destination();
            let space = &self.planner.space;
            let node = self.tree.nearest(&dest.q, |a, b| space.distance_sq(a, b));
            self.progress.expanded(self.tree.node(node).mode.family);
            if let Some(path) = self.expand(node, &dest, strategy)? {
                return Ok(path);
            }
        }
        Err(SearchFailure::IterationBudget {
            iterations: cfg.max_iterations,
        })
    }

    /// Step 1 of an iteration: the goal with probability goal_bias, else a random family
    /// and co-parameter; always a configuration to select the nearest node by.
    fn sample_destination(&mut self) -> Destination {
        if self.rng.random::<f64>() < self.planner.config.goal_bias {
            return self.sample_goal_destination();
        }
        let problem = self.planner.problem;
        let graph = &self.planner.graph;
        let mut q = vec![0.0; problem.bounds().dim()];
        let count = graph.family_count() as u32;
        let family = FamilyId(self.rng.random_range(0..count));
        let d = graph.family(family).map(|f| f.dim()).unwrap_or(0);
        let theta = (0..d).map(|_| self.rng.random::<f64>()).collect();
        problem.bounds().sample_uniform(&mut self.rng, &mut q);
        Destination {
            is_goal: false,
            family,
            theta,
            q,
        }
    }

    /// The goal as a destination: its configuration and leaf when it has one, else a
    /// random configuration and a co-parameter uniform in the goal box.
    fn sample_goal_destination(&mut self) -> Destination {
        let problem = self.planner.problem;
        let goal = problem.goal();
        let mut q = vec![0.0; problem.bounds().dim()];
        let theta = match &goal.configuration {
            Some(gq) => {
                q.copy_from_slice(gq);
                coparameter_of(problem, goal.family, gq)
            }
            None => {
                problem.bounds().sample_uniform(&mut self.rng, &mut q);
                goal.theta_lower
                    .iter()
                    .zip(&goal.theta_upper)
                    .map(|(l, u)| sample_interval(&mut self.rng, *l, *u))
                    .collect()
            }
        };
        Destination {
            is_goal: true,
            family: goal.family,
            theta,
            q,
        }
    }

    /// Steps 3-5: ask for a lead from `node` and follow it step by step until a step
    /// fails, the lead ends, or a node reaches the goal.
    fn expand(
        &mut self,
        node: usize,
        dest: &Destination,
        strategy: &mut dyn LeadStrategy,
    ) -> Result<Option<MultiModalPath>, SearchFailure> {
        let Some(lead) = self.ask_lead(node, dest, strategy)? else {
            return Ok(None);
        };
        let cfg = &self.planner.config;
        let limit = if cfg.max_lead_steps == 0 {
            usize::MAX
        } else {
            cfg.max_lead_steps
        };
        let last = lead.steps.len().min(limit).saturating_sub(1);
        let mut current = node;
        for (k, step) in lead.steps.iter().take(limit).enumerate() {
            if self.out_of_time() || self.planner.stop.is_stopped() {
                break;
            }
            let aims_at_goal = dest.is_goal && k == last;
            match self.follow_step(current, step, aims_at_goal, strategy)? {
                StepEnd::Reached(next) => current = next,
                StepEnd::Failed => return Ok(None),
            }
            if let Some(path) = self.try_finish(current) {
                return Ok(Some(path));
            }
        }
        Ok(None)
    }

    /// Step 3: the strategy's lead from `node`'s mode to the destination; `None` when the
    /// destination is unreachable from there.
    fn ask_lead(
        &mut self,
        node: usize,
        dest: &Destination,
        strategy: &mut dyn LeadStrategy,
    ) -> Result<Option<Lead>, SearchFailure> {
        let started = Instant::now();
        self.stats.lead_queries += 1;
        let from = &self.tree.node(node).mode;
        let lead = strategy.lead(
            &self.planner.graph,
            LeadQuery::new(
                from.family,
                &from.theta,
                dest.family,
                Target::Theta(&dest.theta),
            ),
            &mut self.rng,
        );
        self.stats.lead_time += started.elapsed();
        match lead {
            Ok(l) => Ok(Some(l)),
            Err(e) if e.is_no_lead() => {
                self.stats.no_leads += 1;
                Ok(None)
            }
            Err(LeadError::TimedOut) => Err(SearchFailure::TimeLimit {
                seconds: self.planner.config.time_limit_s.unwrap_or(0.0),
            }),
            Err(e) => Err(internal(e)),
        }
    }

    /// Step 4 for one lead step from tree node `current`: sample a transition into the
    /// step's family, plan to it on the current leaf, record the outcome with the strategy
    /// (3 / 5 / 10) and add the new node.
    fn follow_step(
        &mut self,
        current: usize,
        step: &LeadStep,
        aims_at_goal: bool,
        strategy: &mut dyn LeadStrategy,
    ) -> Result<StepEnd, SearchFailure> {
        let problem = self.planner.problem;
        let graph = &self.planner.graph;
        // Only the configuration and mode: the node's path from its parent stays put.
        let from = self.tree.node(current).endpoint();
        let Some(theta_source) =
            ThetaSource::for_step(problem, graph, step.family, step.cell, aims_at_goal)
        else {
            return Err(SearchFailure::Internal(format!(
                "lead step into unknown family {}",
                step.family
            )));
        };
        let Some(from_leaf) = leaf_of(problem, &from.mode) else {
            return Err(SearchFailure::Internal(
                "node mode has a malformed co-parameter".into(),
            ));
        };
        let request = TransitionRequest {
            from_q: &from.q,
            from_mode: &from.mode,
            to_family: step.family,
            theta: theta_source,
        };
        // Tells the strategy how this step's attempt ended (3 / 5 / 10), and counts it.
        let mut tell = |progress: &mut ProgressTracker, cell: Option<CellIndex>, outcome| {
            progress.record(graph, (from.mode.family, step.family), cell, outcome);
            record(strategy, graph, &from, step.family, cell, outcome)
        };
        let Some(transition) = self.find_transition(from_leaf.as_ref(), &request) else {
            tell(&mut self.progress, step.cell, Outcome::NoTransition)?;
            return Ok(StepEnd::Failed);
        };
        let to_cell = match step.cell {
            Some(c) => Some(c),
            None => graph.cell_of(step.family, &transition.mode.theta).ok(),
        };
        let Some(path) = self.plan_on_leaf(&from.mode, from_leaf.as_ref(), &from.q, &transition.q)
        else {
            tell(&mut self.progress, to_cell, Outcome::PlanningFailed)?;
            return Ok(StepEnd::Failed);
        };
        tell(&mut self.progress, to_cell, Outcome::Success)?;
        let family = transition.mode.family;
        let next = self.tree.add(current, transition.q, transition.mode, path);
        self.progress.reached(next, family);
        Ok(StepEnd::Reached(next))
    }

    /// Transition sampling (paper §3.3), timed and counted.
    fn find_transition(
        &mut self,
        from_leaf: &dyn Constraint,
        request: &TransitionRequest<'_>,
    ) -> Option<Transition> {
        let cfg = &self.planner.config;
        let settings = TransitionSettings::of(cfg);
        let started = Instant::now();
        self.stats.transitions_attempted += 1;
        let mut work = TransitionWork::default();
        let found = sample_transition(
            self.planner.problem,
            from_leaf,
            request,
            &settings,
            &mut self.projector,
            &mut self.rng,
            &mut work,
        );
        self.stats.transition_samples += work.attempts;
        self.stats.validity_checks += work.validity_checks;
        self.stats.transition_time += started.elapsed();
        if found.is_some() {
            self.stats.transitions_found += 1;
        }
        found
    }

    /// Single-mode planning on the leaf of `mode` from `start` to `goal` with that leaf's
    /// persistent planner, timed and counted; `None` when it fails within its budget.
    fn plan_on_leaf(
        &mut self,
        mode: &Mode,
        leaf: &dyn Constraint,
        start: &[f64],
        goal: &[f64],
    ) -> Option<Vec<Vec<f64>>> {
        let started = Instant::now();
        self.stats.single_mode_attempted += 1;
        let planned = self.leaves.plan(
            crate::leaves::LeafQuery {
                problem: self.planner.problem,
                space: &self.planner.space,
                mode,
                leaf,
                start,
                goal,
            },
            &mut self.projector,
            &mut self.rng,
            self.deadline,
        );
        self.stats.single_mode_time += started.elapsed();
        let (succeeded, checks) = match &planned {
            Ok(p) => (true, p.validity_checks),
            Err(checks) => (false, *checks),
        };
        self.stats.validity_checks += checks;
        self.progress.planned(mode.family, succeeded, checks);
        match planned {
            Ok(p) => {
                self.stats.single_mode_succeeded += 1;
                Some(p.states)
            }
            Err(_) => None,
        }
    }

    /// Step 5: if node `i` is in the goal, the path to it (planning the last stretch to the
    /// goal configuration on its leaf when one is given).
    fn try_finish(&mut self, i: usize) -> Option<MultiModalPath> {
        let problem = self.planner.problem;
        let goal = problem.goal();
        let node = self.tree.node(i).endpoint();
        if node.mode.family != goal.family || !goal.contains_theta(&node.mode.theta) {
            return None;
        }
        let Some(gq) = &goal.configuration else {
            return Some(self.tree.path_to(i, vec![node.q.clone()]));
        };
        let goal_theta = coparameter_of(problem, goal.family, gq);
        let same_leaf = goal_theta
            .iter()
            .zip(&node.mode.theta)
            .all(|(a, b)| (a - b).abs() <= self.planner.config.tolerance);
        if !same_leaf {
            return None;
        }
        let leaf = leaf_of(problem, &node.mode)?;
        let tail = self.plan_on_leaf(&node.mode, leaf.as_ref(), &node.q, gq)?;
        Some(self.tree.path_to(i, tail))
    }
}

/// Tells the strategy how an attempt from `from` into `to` (aimed at `to_cell`) ended.
fn record(
    strategy: &mut dyn LeadStrategy,
    graph: &TransitionGraph,
    from: &NodeEnd,
    to: FamilyId,
    to_cell: Option<CellIndex>,
    outcome: Outcome,
) -> Result<(), SearchFailure> {
    strategy
        .record(
            graph,
            Attempt::new(from.mode.family, &from.mode.theta, to, to_cell, outcome),
        )
        .map_err(internal)
}

fn internal(e: LeadError) -> SearchFailure {
    SearchFailure::Internal(e.to_string())
}
