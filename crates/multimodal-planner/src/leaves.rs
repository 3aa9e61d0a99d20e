//! The single-mode planners of all leaves planned on so far, one per leaf (per mode), of
//! the kind [`PlannerConfig::leaf_planner`] chooses, each reused by every expansion that
//! plans on its leaf: the planner's single-mode layer. They are held as
//! [`SingleModePlanner`] trait objects; the PRM keeps its roadmap across the queries in its
//! leaf, RRT-Connect rebuilds its trees per query.

use crate::config::{LeafPlannerKind, PlannerConfig};
use crate::mode::Mode;
use crate::problem::MultiModalProblem;
use constraint_manifold::{Constraint, Projector};
use rand::RngCore;
use single_mode_planner::{
    Budget, LeafContext, PlanFailure, Prm, PrmConfig, RrtConnect, RrtConnectConfig,
    SingleModePlanner, Space, StateValidity,
};
use std::collections::HashMap;
use std::collections::hash_map::Entry;
use std::time::Instant;
use transition_graph::FamilyId;

/// A leaf's identity: family and the exact bits of its co-parameter.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
struct LeafKey {
    family: u32,
    theta: Vec<u64>,
}

impl LeafKey {
    /// The key of `mode`'s leaf, its family read through `alias` when one is set.
    fn of(mode: &Mode, alias: &[FamilyId]) -> Self {
        Self {
            family: alias.get(mode.family.index()).unwrap_or(&mode.family).0,
            theta: mode.theta.iter().map(|t| t.to_bits()).collect(),
        }
    }
}

/// A single-mode path and the validity checks spent on it.
pub(crate) struct LeafPath {
    pub states: Vec<Vec<f64>>,
    pub validity_checks: u64,
}

/// One single-mode query of the planner: from `start` to `goal` on `leaf`, the leaf of
/// `mode` in `problem`, in `space`.
pub(crate) struct LeafQuery<'a, P: ?Sized> {
    /// The problem (its validity in `mode` is the query's state validity).
    pub problem: &'a P,
    /// The ambient space.
    pub space: &'a Space,
    /// The mode planned in (its family and co-parameter identify the leaf).
    pub mode: &'a Mode,
    /// The leaf's constraint.
    pub leaf: &'a dyn Constraint,
    /// Start configuration, on the leaf.
    pub start: &'a [f64],
    /// Goal configuration, on the leaf.
    pub goal: &'a [f64],
}

/// A leaf's planner: any single-mode planner over the planner's `dyn` leaf types (for any
/// lifetime of the leaf and validity borrowed per query).
type LeafPlanner =
    Box<dyn for<'q> SingleModePlanner<dyn Constraint + 'q, dyn StateValidity + 'q> + Send>;

/// What a new leaf planner is built from: the kind and its validated settings.
#[derive(Debug, Clone, PartialEq)]
struct LeafPlannerSettings {
    kind: LeafPlannerKind,
    prm: PrmConfig,
    rrt_connect: RrtConnectConfig,
}

impl LeafPlannerSettings {
    /// A fresh planner of the configured kind.
    fn build(&self) -> Result<LeafPlanner, PlanFailure> {
        Ok(match self.kind {
            LeafPlannerKind::Prm => Box::new(Prm::new(self.prm)?),
            LeafPlannerKind::RrtConnect => Box::new(RrtConnect::new(self.rrt_connect)?),
        })
    }
}

/// The planners of all leaves planned on so far. Looked up by key; iterated only for
/// order-independent totals, so hash order never reaches a run.
pub(crate) struct LeafPlanners {
    planners: HashMap<LeafKey, LeafPlanner>,
    settings: LeafPlannerSettings,
    samples: u64,
    /// The family each family id stands for (empty: itself); see [`Self::set_alias`].
    alias: Vec<FamilyId>,
}

impl std::fmt::Debug for LeafPlanners {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LeafPlanners")
            .field("leaves", &self.planners.len())
            .field("settings", &self.settings)
            .field("samples", &self.samples)
            .finish()
    }
}

impl LeafPlanners {
    /// Leaf-planner settings from a validated planner config.
    pub fn new(config: &PlannerConfig) -> Self {
        Self {
            planners: HashMap::new(),
            settings: LeafPlannerSettings {
                kind: config.leaf_planner,
                prm: PrmConfig {
                    k: config.roadmap_neighbours,
                    max_edge_length: config.roadmap_max_edge.unwrap_or(f64::INFINITY),
                    geodesic: config.geodesic(),
                    ..PrmConfig::default()
                },
                rrt_connect: RrtConnectConfig {
                    geodesic: config.geodesic(),
                    ..RrtConnectConfig::default()
                },
            },
            samples: config.single_mode_samples,
            alias: Vec::new(),
        }
    }

    /// Makes family `f` of later queries stand for family `alias[f]` (empty: every family
    /// for itself), so that a problem whose families are copies of another's (the
    /// simplifier's graph unrolled by mode changes) plans on the same leaves' roadmaps.
    /// Valid only when the copies' leaves and validity are the originals'.
    pub fn set_alias(&mut self, alias: Vec<FamilyId>) {
        self.alias = alias;
    }

    /// Whether `other` plans with the same settings (so its roadmaps may be reused here).
    pub fn same_settings(&self, other: &LeafPlanners) -> bool {
        self.settings == other.settings && self.samples == other.samples
    }

    /// Leaves planned on so far (one planner each).
    pub fn len(&self) -> usize {
        self.planners.len()
    }

    /// Nodes the leaf planners hold now (roadmap nodes; for RRT-Connect the trees of each
    /// leaf's last query).
    pub fn total_nodes(&self) -> usize {
        self.planners
            .values()
            .map(|p| p.total_stats().roadmap_nodes)
            .sum()
    }

    /// Runs `query` with the planner of its leaf (created on first use), which for the PRM
    /// grows that leaf's roadmap. On failure returns the validity checks spent.
    pub fn plan<P: MultiModalProblem + ?Sized>(
        &mut self,
        query: LeafQuery<'_, P>,
        projector: &mut Projector,
        rng: &mut dyn RngCore,
        deadline: Option<Instant>,
    ) -> Result<LeafPath, u64> {
        let LeafQuery {
            problem,
            space,
            mode,
            leaf,
            start,
            goal,
        } = query;
        let planner = match self.planners.entry(LeafKey::of(mode, &self.alias)) {
            Entry::Occupied(e) => e.into_mut(),
            // Settings come from a validated PlannerConfig, so this cannot fail; if it
            // did, the leaf simply cannot be planned on.
            Entry::Vacant(e) => e.insert(self.settings.build().map_err(|_| 0u64)?),
        };
        let budget = Budget {
            max_samples: self.samples,
            max_extensions: None,
            time_limit: deadline.map(|d| d.saturating_duration_since(Instant::now())),
        };
        let before = planner.total_stats().validity_checks;
        let validity = |q: &[f64]| problem.is_valid(q, mode);
        let validity: &dyn StateValidity = &validity;
        let mut context = LeafContext::new(leaf, validity, space, projector);
        let out = planner.plan(&mut context, start, goal, &budget, rng);
        let checks = planner.total_stats().validity_checks - before;
        match out {
            Ok(p) => Ok(LeafPath {
                states: p.states,
                validity_checks: checks,
            }),
            Err(_) => Err(checks),
        }
    }
}
