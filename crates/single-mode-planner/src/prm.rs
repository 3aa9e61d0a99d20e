//! [`Prm`]: the persistent constrained PRM of one leaf. It keeps its [`Roadmap`] between
//! queries: a query inserts its start and goal (or reuses identical nodes), connects them to
//! their k nearest neighbours, and grows the same roadmap with samples on the manifold until
//! they are in one component or this query's budget runs out. Queries go through
//! [`SingleModePlanner`](crate::SingleModePlanner).

use crate::budget::PlanFailure;
use crate::geodesic::{Geodesic, GeodesicConfig, StepLimit, WalkEnd};
use crate::roadmap::Roadmap;
use crate::run::{Outcome, PlannerCore, QueryLoop, QueryOps};
use crate::stats::PlanStats;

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
    /// How many steps a connection walk may take ([`StepLimit`]). The default,
    /// [`StepLimit::Times`]`(2.0)`, allows twice the `lambda * d / delta` full steps of the
    /// longest walk allowed, and refuses walks that creep: on the chain parity problem,
    /// walks that crept on (steps of 0.0004-0.03 for a `delta` of 0.05) until they made no
    /// progress were 83% of the states walked, and the cap saves 37% of them. Measured with
    /// no cap, the connection walks that reached their neighbour took at most 1.73 times
    /// `lambda * d / delta` steps (chain and sphere problems, long, lateral and 3-D monkey
    /// scenes); between random chain configurations without collisions, 2 of 137 reached
    /// walks needed more. [`StepLimit::None`] keeps OMPL's limits only.
    pub step_limit: StepLimit,
    /// Discrete-geodesic settings.
    pub geodesic: GeodesicConfig,
}

impl Default for PrmConfig {
    fn default() -> Self {
        Self {
            k: 10,
            connect_within_component: false,
            max_edge_length: f64::INFINITY,
            step_limit: StepLimit::Times(2.0),
            geodesic: GeodesicConfig::default(),
        }
    }
}

/// A persistent constrained PRM: one per leaf, reused across queries. It stores only states
/// and edges; the leaf's [`LeafContext`](crate::LeafContext) is passed to every query
/// through [`SingleModePlanner::plan`](crate::SingleModePlanner::plan) (it must be the same
/// leaf each time). Deterministic for a given roadmap and RNG state unless the budget's
/// wall-clock cap stops a query.
#[derive(Debug, Clone)]
pub struct Prm {
    config: PrmConfig,
    core: PlannerCore,
    roadmap: Option<Roadmap>,
    neighbours: Vec<(usize, f64)>,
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
        if let StepLimit::Times(f) = config.step_limit
            && !(f.is_finite() && f > 0.0)
        {
            return Err(PlanFailure::Config(format!(
                "PRM step limit factor must be finite and > 0, got {f}"
            )));
        }
        let core = PlannerCore::new(config.geodesic)?;
        Ok(Self {
            config,
            core,
            roadmap: None,
            neighbours: Vec::new(),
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
    /// same as [`SingleModePlanner::total_stats`](crate::SingleModePlanner::total_stats),
    /// callable without naming the leaf types.
    pub fn total_stats(&self) -> PlanStats {
        self.core.total
    }
}

impl QueryLoop for Prm {
    fn bound_dim(&self) -> Option<usize> {
        self.roadmap.as_ref().map(Roadmap::dim)
    }

    /// Grows the roadmap until start and goal (which may be new to it) are in one
    /// component. Failed queries keep what they added.
    fn run<R: QueryOps>(&mut self, run: &mut R, ends: [&[f64]; 2]) -> Outcome {
        let [start, goal] = ends;
        let n = run.dim();
        self.core.sample.resize(n, 0.0);
        let metric = run.space().metric();
        let mut grower = Grower {
            config: &self.config,
            geodesic: &mut self.core.geodesic,
            roadmap: self.roadmap.get_or_insert_with(|| Roadmap::new(n, metric)),
            walk: &mut self.core.walk,
            neighbours: &mut self.neighbours,
        };
        let s = grower.find_or_add(run, start);
        let g = grower.find_or_add(run, goal);
        loop {
            if grower.roadmap.connected(s, g) {
                return grower
                    .roadmap
                    .shortest_path(run.space(), s, g)
                    .ok_or_else(|| PlanFailure::Config("roadmap inconsistent".into()));
            }
            run.go_on()?;
            if run.sample(&mut self.core.sample) && run.is_valid(&self.core.sample) {
                grower.add_milestone(run, &self.core.sample);
            }
        }
    }

    fn size(&self) -> (usize, usize) {
        self.roadmap
            .as_ref()
            .map_or((0, 0), |r| (r.node_count(), r.edge_count()))
    }

    fn core(&self) -> &PlannerCore {
        &self.core
    }

    fn core_mut(&mut self) -> &mut PlannerCore {
        &mut self.core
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
    fn find_or_add<R: QueryOps>(&mut self, run: &mut R, q: &[f64]) -> usize {
        run.count_nn_query();
        if let Some((i, _)) = self
            .roadmap
            .nn
            .nearest(q)
            .filter(|&(i, _)| self.roadmap.node(i) == q)
        {
            return i;
        }
        self.add_milestone(run, q)
    }

    /// Adds `q` (good: on the leaf, in bounds, valid) and connects it to its k nearest
    /// neighbours by geodesic walks from `q` ([`Geodesic::connect`]: an edge is all or
    /// nothing, so the hops are checked once a walk has reached its neighbour).
    fn add_milestone<R: QueryOps>(&mut self, run: &mut R, q: &[f64]) -> usize {
        run.count_nn_query();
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
            let ends = [q, self.roadmap.node(j)];
            let w = run.connect(self.geodesic, ends, self.config.step_limit, self.walk);
            if w.end == WalkEnd::Reached && w.states > 0 {
                self.roadmap.add_edge(m, j, self.walk, w.length);
            }
        }
        m
    }
}
