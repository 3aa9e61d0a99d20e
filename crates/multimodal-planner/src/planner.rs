//! The synergistic multi-modal tree search (DESIGN §3.6): one planner, parameterised by the
//! lead strategy (Uniform, Dijkstra or Augmented).

use crate::config::PlannerConfig;
use crate::leaf::{coparameter_of, leaf_of};
use crate::leaves::LeafPlanners;
use crate::mode::MultiModalPath;
use crate::preflight::check_problem;
use crate::problem::MultiModalProblem;
use crate::report::{PlanReport, ProblemError, SearchFailure, SearchStats};
use crate::transition::{
    ThetaSource, TransitionRequest, TransitionSettings, TransitionWork, sample_transition,
};
use crate::tree::{NodeEnd, SearchTree};
use crate::validate::{ValidatorConfig, validate};
use constraint_manifold::{ProjectionConfig, Projector};
use lead_planner::{LeadError, LeadStrategy, StrategyKind, Target, build_strategy};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use single_mode_planner::Space;
use std::time::{Duration, Instant};
use transition_graph::{CellIndex, FamilyId, Outcome, TransitionGraph};

/// The multi-modal planner for one problem: checks the problem once, then solves it for
/// any number of seeds. Each [`solve`](Self::solve) starts from scratch (fresh tree, fresh
/// weights, fresh roadmaps), so the same seed always gives the same run.
pub struct Planner<'p, P: MultiModalProblem + ?Sized> {
    problem: &'p P,
    graph: TransitionGraph,
    config: PlannerConfig,
    kind: StrategyKind,
    space: Space,
    /// A fresh projector with the configured tolerance; each solve starts from a copy.
    projector: Projector,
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
        let graph = match config.cells_per_dim {
            Some(cells) => regrid(problem.graph(), cells)?,
            None => problem.graph().clone(),
        };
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
        })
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

    /// Solves with a fresh strategy of the planner's kind, seeded with `seed`.
    pub fn solve(&self, seed: u64) -> PlanReport {
        match build_strategy(self.kind, &self.graph, self.config.weights) {
            Ok(mut s) => self.solve_with(seed, s.as_mut()),
            Err(e) => PlanReport {
                path: None,
                failure: Some(SearchFailure::Internal(e.to_string())),
                stats: SearchStats::default(),
                weights: None,
                seed,
            },
        }
    }

    /// Solves with the given strategy (which keeps what it learns: pass one that was used
    /// before to start from its weights).
    pub fn solve_with(&self, seed: u64, strategy: &mut dyn LeadStrategy) -> PlanReport {
        let mut run = Run::new(self, seed);
        let outcome = run.search(strategy);
        let mut stats = run.stats;
        stats.projections = run.projector.stats().projections;
        stats.newton_steps = run.projector.stats().newton_steps;
        stats.roadmaps = run.leaves.len() as u64;
        stats.roadmap_nodes = run.leaves.total_nodes() as u64;
        stats.tree_nodes = run.tree.len() as u64;
        stats.total_time = run.started.elapsed();
        let weights = strategy.weights().cloned();
        match outcome {
            Ok(path) => {
                stats.mode_changes = path.mode_changes() as u64;
                // The planner's own guarantee, checked independently before returning.
                if let Err(v) = validate(
                    self.problem,
                    &path,
                    &ValidatorConfig::for_planner(&self.config),
                ) {
                    return PlanReport {
                        path: None,
                        failure: Some(SearchFailure::Internal(format!(
                            "planned path failed validation: {v}"
                        ))),
                        stats,
                        weights,
                        seed,
                    };
                }
                PlanReport {
                    path: Some(path),
                    failure: None,
                    stats,
                    weights,
                    seed,
                }
            }
            Err(failure) => PlanReport {
                path: None,
                failure: Some(failure),
                stats,
                weights,
                seed,
            },
        }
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
    leaves: LeafPlanners,
    stats: SearchStats,
    started: Instant,
    deadline: Option<Instant>,
}

impl<'a, 'p, P: MultiModalProblem + ?Sized> Run<'a, 'p, P> {
    fn new(planner: &'a Planner<'p, P>, seed: u64) -> Self {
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
            leaves: LeafPlanners::new(c),
            stats: SearchStats::default(),
            started,
            deadline: c.time_limit_s.map(|s| started + Duration::from_secs_f64(s)),
        }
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
            if self.out_of_time() {
                return Err(SearchFailure::TimeLimit {
                    seconds: cfg.time_limit_s.unwrap_or(0.0),
                });
            }
            self.stats.iterations += 1;
            let dest = self.sample_destination();
            let space = &self.planner.space;
            let node = self.tree.nearest(&dest.q, |a, b| space.distance_sq(a, b));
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
        let problem = self.planner.problem;
        let graph = &self.planner.graph;
        let bounds = problem.bounds();
        let mut q = vec![0.0; bounds.dim()];
        if self.rng.random::<f64>() < self.planner.config.goal_bias {
            let goal = problem.goal();
            let theta = match &goal.configuration {
                Some(gq) => {
                    q.copy_from_slice(gq);
                    coparameter_of(problem, goal.family, gq)
                }
                None => {
                    bounds.sample_uniform(&mut self.rng, &mut q);
                    goal.theta_lower
                        .iter()
                        .zip(&goal.theta_upper)
                        .map(|(l, u)| {
                            if l < u {
                                self.rng.random_range(*l..=*u)
                            } else {
                                *l
                            }
                        })
                        .collect()
                }
            };
            return Destination {
                is_goal: true,
                family: goal.family,
                theta,
                q,
            };
        }
        let count = graph.family_count() as u32;
        let family = FamilyId(self.rng.random_range(0..count));
        let d = graph.family(family).map(|f| f.dim()).unwrap_or(0);
        let theta = (0..d).map(|_| self.rng.random::<f64>()).collect();
        bounds.sample_uniform(&mut self.rng, &mut q);
        Destination {
            is_goal: false,
            family,
            theta,
            q,
        }
    }

    /// Steps 3-5: ask for a lead from `node` and follow it.
    fn expand(
        &mut self,
        node: usize,
        dest: &Destination,
        strategy: &mut dyn LeadStrategy,
    ) -> Result<Option<MultiModalPath>, SearchFailure> {
        let graph = &self.planner.graph;
        let problem = self.planner.problem;
        let cfg = &self.planner.config;
        let t0 = Instant::now();
        self.stats.lead_queries += 1;
        let from = self.tree.node(node);
        let lead = strategy.lead(
            graph,
            from.mode.family,
            &from.mode.theta,
            dest.family,
            Target::Theta(&dest.theta),
            &mut self.rng,
        );
        self.stats.lead_time += t0.elapsed();
        let lead = match lead {
            Ok(l) => l,
            Err(e) if e.is_no_lead() => {
                self.stats.no_leads += 1;
                return Ok(None);
            }
            Err(e) => return Err(internal(e)),
        };
        let limit = if cfg.max_lead_steps == 0 {
            usize::MAX
        } else {
            cfg.max_lead_steps
        };
        let settings = TransitionSettings {
            attempts: cfg.transition_attempts,
            near_probability: cfg.transition_near_probability,
            near_radius: cfg.transition_near_radius,
        };
        let mut current = node;
        let last = lead.steps.len().min(limit).saturating_sub(1);
        for (k, step) in lead.steps.iter().take(limit).enumerate() {
            if self.out_of_time() {
                break;
            }
            // Only the configuration and mode: the node's path from its parent stays put.
            let from = self.tree.node(current).endpoint();
            let Some(theta_source) = ThetaSource::for_step(
                problem,
                graph,
                step.family,
                step.cell,
                dest.is_goal && k == last,
            ) else {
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
            // Transition sampling (§3.3).
            let t1 = Instant::now();
            self.stats.transitions_attempted += 1;
            let mut work = TransitionWork::default();
            let request = TransitionRequest {
                from_q: &from.q,
                from_mode: &from.mode,
                to_family: step.family,
                theta: theta_source,
            };
            let found = sample_transition(
                problem,
                from_leaf.as_ref(),
                &request,
                &settings,
                &mut self.projector,
                &mut self.rng,
                &mut work,
            );
            self.stats.transition_samples += work.attempts;
            self.stats.validity_checks += work.validity_checks;
            self.stats.transition_time += t1.elapsed();
            let Some(transition) = found else {
                record(
                    strategy,
                    graph,
                    &from,
                    step.family,
                    step.cell,
                    Outcome::NoTransition,
                )?;
                return Ok(None);
            };
            self.stats.transitions_found += 1;
            let to_cell = match step.cell {
                Some(c) => Some(c),
                None => graph.cell_of(step.family, &transition.mode.theta).ok(),
            };
            // Single-mode planning on the current leaf (§3.6 step 4).
            let t2 = Instant::now();
            self.stats.single_mode_attempted += 1;
            let planned = self.leaves.plan(
                crate::leaves::LeafQuery {
                    problem,
                    space: &self.planner.space,
                    mode: &from.mode,
                    leaf: from_leaf.as_ref(),
                    start: &from.q,
                    goal: &transition.q,
                },
                &mut self.projector,
                &mut self.rng,
                self.deadline,
            );
            self.stats.single_mode_time += t2.elapsed();
            let path = match planned {
                Ok(p) => {
                    self.stats.validity_checks += p.validity_checks;
                    p.states
                }
                Err(checks) => {
                    self.stats.validity_checks += checks;
                    record(
                        strategy,
                        graph,
                        &from,
                        step.family,
                        to_cell,
                        Outcome::PlanningFailed,
                    )?;
                    return Ok(None);
                }
            };
            self.stats.single_mode_succeeded += 1;
            record(
                strategy,
                graph,
                &from,
                step.family,
                to_cell,
                Outcome::Success,
            )?;
            current = self.tree.add(current, transition.q, transition.mode, path);
            if let Some(path) = self.try_finish(current) {
                return Ok(Some(path));
            }
        }
        Ok(None)
    }

    /// If node `i` is in the goal, the path to it (planning the last stretch to the goal
    /// configuration on its leaf when one is given).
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
        self.stats.single_mode_attempted += 1;
        let t = Instant::now();
        let planned = self.leaves.plan(
            crate::leaves::LeafQuery {
                problem,
                space: &self.planner.space,
                mode: &node.mode,
                leaf: leaf.as_ref(),
                start: &node.q,
                goal: gq,
            },
            &mut self.projector,
            &mut self.rng,
            self.deadline,
        );
        self.stats.single_mode_time += t.elapsed();
        match planned {
            Ok(p) => {
                self.stats.validity_checks += p.validity_checks;
                self.stats.single_mode_succeeded += 1;
                Some(self.tree.path_to(i, p.states))
            }
            Err(checks) => {
                self.stats.validity_checks += checks;
                None
            }
        }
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
            from.mode.family,
            &from.mode.theta,
            to,
            to_cell,
            outcome,
        )
        .map_err(internal)
}

fn internal(e: LeadError) -> SearchFailure {
    SearchFailure::Internal(e.to_string())
}
