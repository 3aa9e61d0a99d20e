//! One persistent PRM per leaf (per mode), reused by every expansion that plans on that
//! leaf; the planner's single-mode layer.

use crate::config::PlannerConfig;
use crate::mode::Mode;
use crate::problem::MultiModalProblem;
use constraint_manifold::{Constraint, Projector};
use single_mode_planner::{Budget, Prm, PrmConfig, Space};
use std::collections::HashMap;
use std::collections::hash_map::Entry;
use std::time::Instant;

/// A leaf's identity: family and the exact bits of its co-parameter.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
struct LeafKey {
    family: u32,
    theta: Vec<u64>,
}

impl LeafKey {
    fn of(mode: &Mode) -> Self {
        Self {
            family: mode.family.0,
            theta: mode.theta.iter().map(|t| t.to_bits()).collect(),
        }
    }
}

/// A single-mode path and the validity checks spent on it.
pub(crate) struct LeafPath {
    pub states: Vec<Vec<f64>>,
    pub validity_checks: u64,
}

/// The roadmaps of all leaves planned on so far (empty, with the default settings, by
/// [`Default`]). Looked up by key; iterated only for
/// order-independent totals, so hash order never reaches a run.
#[derive(Debug)]
pub(crate) struct LeafPlanners {
    roadmaps: HashMap<LeafKey, Prm>,
    prm: PrmConfig,
    samples: u64,
}

impl Default for LeafPlanners {
    fn default() -> Self {
        Self::new(&PlannerConfig::default())
    }
}

impl LeafPlanners {
    /// Roadmap settings from a validated planner config.
    pub fn new(config: &PlannerConfig) -> Self {
        Self {
            roadmaps: HashMap::new(),
            prm: PrmConfig {
                k: config.roadmap_neighbours,
                max_edge_length: config.roadmap_max_edge.unwrap_or(f64::INFINITY),
                geodesic: config.geodesic(),
                ..PrmConfig::default()
            },
            samples: config.single_mode_samples,
        }
    }

    /// Whether `other` plans with the same settings (so its roadmaps may be reused here).
    pub fn same_settings(&self, other: &LeafPlanners) -> bool {
        self.prm == other.prm && self.samples == other.samples
    }

    pub fn len(&self) -> usize {
        self.roadmaps.len()
    }

    pub fn total_nodes(&self) -> usize {
        self.roadmaps
            .values()
            .map(|p| p.roadmap().map_or(0, |r| r.node_count()))
            .sum()
    }

    /// Plans on the leaf of `mode` from `start` to `goal`, growing that leaf's roadmap. On
    /// failure returns the validity checks spent.
    #[allow(clippy::too_many_arguments)]
    pub fn plan<P: MultiModalProblem + ?Sized, R: rand::Rng + ?Sized>(
        &mut self,
        problem: &P,
        space: &Space,
        mode: &Mode,
        leaf: &dyn Constraint,
        start: &[f64],
        goal: &[f64],
        projector: &mut Projector,
        rng: &mut R,
        deadline: Option<Instant>,
    ) -> Result<LeafPath, u64> {
        let prm = match self.roadmaps.entry(LeafKey::of(mode)) {
            Entry::Occupied(e) => e.into_mut(),
            // Settings come from a validated PlannerConfig, so this cannot fail; if it
            // did, the leaf simply cannot be planned on.
            Entry::Vacant(e) => e.insert(Prm::new(self.prm).map_err(|_| 0u64)?),
        };
        let budget = Budget {
            max_samples: self.samples,
            max_extensions: None,
            time_limit: deadline.map(|d| d.saturating_duration_since(Instant::now())),
        };
        let before = prm.total_stats().validity_checks;
        let validity = |q: &[f64]| problem.is_valid(q, mode);
        let out = prm.query(leaf, &validity, space, projector, start, goal, &budget, rng);
        let checks = prm.total_stats().validity_checks - before;
        match out {
            Ok(p) => Ok(LeafPath {
                states: p.states,
                validity_checks: checks,
            }),
            Err(_) => Err(checks),
        }
    }
}
