//! [`Prm`]: the persistent constrained PRM of one leaf. It keeps its [`Roadmap`] between
//! queries: a query inserts its start and goal (or reuses identical nodes), connects them to
//! their k nearest neighbours, and grows the same roadmap with samples on the manifold until
//! they are in one component or this query's budget runs out. Queries go through
//! [`SingleModePlanner`].

use crate::budget::{Budget, PlanFailure};
use crate::context::LeafContext;
use crate::endpoints::{begin_query, sample_once};
use crate::geodesic::{Geodesic, GeodesicConfig, WalkEnd};
use crate::motion::MotionValidator;
use crate::roadmap::Roadmap;
use crate::rrt_connect::path_length;
use crate::single_mode::SingleModePlanner;
use crate::stats::{PlanStats, SingleModePath, WorkCounters};
use crate::validity::StateValidity;
use constraint_manifold::Constraint;
use rand::RngCore;

/// Settings of [`Prm`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrmConfig {
    /// Neighbours a new node tries to connect to (default 10, as OMPL's PRM).
    pub k: usize,
    /// When false (the default), a new node does not try neighbours that are already in its
    /// component: the roadmap then grows as a forest plus few cycles, which is much cheaper
    /// (most connection attempts of a dense roadmap are redundant). Set it for roadmaps
    /// with more cycles (shorter paths, OMPL's behaviour).
    pub connect_within_component: bool,
    /// Neighbours farther than this are not tried (default: no limit).
    pub max_edge_length: f64,
    /// Discrete-geodesic settings.
    pub geodesic: GeodesicConfig,
}

impl Default for PrmConfig {
    fn default() -> Self {
        Self {
            k: 10,
            connect_within_component: false,
            max_edge_length: f64::INFINITY,
            geodesic: GeodesicConfig::default(),
        }
    }
}

/// A persistent constrained PRM: one per leaf, reused across queries. It stores only states
/// and edges; the leaf's [`LeafContext`] is passed to every query through
/// [`SingleModePlanner::plan`] (it must be the same leaf each time).
#[derive(Debug, Clone)]
pub struct Prm {
    config: PrmConfig,
    geodesic: Geodesic,
    roadmap: Option<Roadmap>,
    sample: Vec<f64>,
    walk: Vec<f64>,
    neighbours: Vec<(usize, f64)>,
    total: PlanStats,
}

impl Prm {
    /// An empty PRM with the given settings, after validating them.
    pub fn new(config: PrmConfig) -> Result<Self, PlanFailure> {
        if config.k == 0 {
            return Err(PlanFailure::Config("PRM k must be at least 1".into()));
        }
        if !(config.max_edge_length > 0.0) {
            return Err(PlanFailure::Config(format!(
                "PRM max_edge_length must be > 0, got {}",
                config.max_edge_length
            )));
        }
        let geodesic =
            Geodesic::new(config.geodesic).map_err(|e| PlanFailure::Config(e.to_string()))?;
        Ok(Self {
            config,
            geodesic,
            roadmap: None,
            sample: Vec::new(),
            walk: Vec::new(),
            neighbours: Vec::new(),
            total: PlanStats::default(),
        })
    }

    /// The settings in use.
    pub fn config(&self) -> &PrmConfig {
        &self.config
    }

    /// The roadmap, once a query has created it.
    pub fn roadmap(&self) -> Option<&Roadmap> {
        self.roadmap.as_ref()
    }

    /// Work of all queries so far, added up (roadmap sizes are the current ones); the
    /// same as [`SingleModePlanner::total_stats`], callable without naming the leaf types.
    pub fn total_stats(&self) -> PlanStats {
        self.total
    }
}

impl<C, V, M> SingleModePlanner<C, V, M> for Prm
where
    C: Constraint + ?Sized,
    V: StateValidity + ?Sized,
    M: MotionValidator,
{
    /// Plans by growing the roadmap; start and goal may be new to the roadmap. Failed
    /// queries keep what they added. Deterministic for a given roadmap and `rng` state
    /// unless `budget.time_limit` stops it.
    fn plan(
        &mut self,
        context: &mut LeafContext<'_, C, V, M>,
        start: &[f64],
        goal: &[f64],
        budget: &Budget,
        rng: &mut dyn RngCore,
    ) -> Result<SingleModePath, PlanFailure> {
        let mut query = begin_query(
            context,
            start,
            goal,
            self.roadmap.as_ref().map(Roadmap::dim),
        )?;
        let n = query.dim;
        let work = &mut query.work;
        self.sample.resize(n, 0.0);
        let space = context.space;
        let mut grower = Grower {
            config: &self.config,
            geodesic: &mut self.geodesic,
            roadmap: self
                .roadmap
                .get_or_insert_with(|| Roadmap::new(n, space.weights())),
            walk: &mut self.walk,
            neighbours: &mut self.neighbours,
        };
        let s = grower.find_or_add(context, start, work);
        let g = grower.find_or_add(context, goal, work);
        let result = loop {
            if grower.roadmap.connected(s, g) {
                let states = grower
                    .roadmap
                    .shortest_path(space, s, g)
                    .ok_or_else(|| PlanFailure::Config("roadmap inconsistent".into()))?;
                break Ok(states);
            }
            if let Err(e) = budget.check(work, query.started) {
                break Err(e);
            }
            if !sample_once(context, rng, &mut self.sample, work) {
                continue;
            }
            work.validity_checks += 1;
            if !context.validity.is_valid(&self.sample) {
                continue;
            }
            grower.add_milestone(context, &self.sample, work);
        };
        let stats = query.stats(
            context.projector,
            grower.roadmap.node_count(),
            grower.roadmap.edge_count(),
        );
        self.total += stats;
        let states = result?;
        Ok(SingleModePath {
            length: path_length(space, &states),
            states,
            stats,
            elapsed: query.started.elapsed(),
        })
    }

    fn total_stats(&self) -> PlanStats {
        Prm::total_stats(self)
    }
}

/// The borrowed pieces of a [`Prm`] that grow its roadmap during one query.
struct Grower<'a> {
    config: &'a PrmConfig,
    geodesic: &'a mut Geodesic,
    roadmap: &'a mut Roadmap,
    walk: &'a mut Vec<f64>,
    neighbours: &'a mut Vec<(usize, f64)>,
}

impl Grower<'_> {
    /// The node identical to `q`, or a new node for it connected to its neighbours.
    fn find_or_add<C, V, M>(
        &mut self,
        context: &mut LeafContext<'_, C, V, M>,
        q: &[f64],
        work: &mut WorkCounters,
    ) -> usize
    where
        C: Constraint + ?Sized,
        V: StateValidity + ?Sized,
        M: MotionValidator,
    {
        work.nn_queries += 1;
        if let Some((i, _)) = self
            .roadmap
            .nn
            .nearest(q)
            .filter(|&(i, _)| self.roadmap.node(i) == q)
        {
            return i;
        }
        self.add_milestone(context, q, work)
    }

    /// Adds `q` (good: on the leaf, in bounds, valid) and connects it to its k nearest
    /// neighbours by geodesic walks from `q`.
    fn add_milestone<C, V, M>(
        &mut self,
        context: &mut LeafContext<'_, C, V, M>,
        q: &[f64],
        work: &mut WorkCounters,
    ) -> usize
    where
        C: Constraint + ?Sized,
        V: StateValidity + ?Sized,
        M: MotionValidator,
    {
        work.nn_queries += 1;
        self.roadmap.nn.k_nearest(q, self.config.k, self.neighbours);
        let m = self.roadmap.add_node(q);
        let max_sq = self.config.max_edge_length * self.config.max_edge_length;
        for &(j, d_sq) in self.neighbours.iter() {
            if d_sq > max_sq {
                break;
            }
            if !self.config.connect_within_component && self.roadmap.connected(m, j) {
                continue;
            }
            self.walk.clear();
            let w = self.geodesic.walk(
                context,
                q,
                self.roadmap.node(j),
                f64::INFINITY,
                self.walk,
                work,
            );
            if w.end == WalkEnd::Reached && w.states > 0 {
                self.roadmap.add_edge(m, j, self.walk, w.length);
            }
        }
        m
    }
}
