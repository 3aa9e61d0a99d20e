//! [`RrtConnect`]: bidirectional RRT on one leaf, extending by discrete geodesic.
//!
//! Each iteration samples a configuration on the manifold (uniform in the box, projected),
//! extends the current tree from its nearest node toward it by at most `range` of walked
//! length (keeping every good state walked, the last one becoming the new node), then walks
//! from the other tree's nearest node toward the new node as far as it can (OMPL's "connect",
//! in one walk); reaching it joins the trees. Then the trees swap roles. Queries go through
//! [`SingleModePlanner`](crate::SingleModePlanner).

use crate::budget::PlanFailure;
use crate::geodesic::{GeodesicConfig, WalkEnd};
use crate::run::{Outcome, PlannerCore, QueryLoop, QueryOps};
use crate::stats::PlanStats;
use crate::tree::Tree;

/// Settings of [`RrtConnect`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RrtConnectConfig {
    /// Longest walk of one extension; `None` (default) means OMPL's default, 0.2 times the
    /// space's extent (the length of its box diagonal).
    pub range: Option<f64>,
    /// Discrete-geodesic settings.
    pub geodesic: GeodesicConfig,
}

/// Constrained RRT-Connect; reuse one value across queries to reuse its buffers (its trees
/// are rebuilt for every query). Plans through
/// [`SingleModePlanner::plan`](crate::SingleModePlanner::plan).
#[derive(Debug, Clone)]
pub struct RrtConnect {
    config: RrtConnectConfig,
    core: PlannerCore,
    trees: Option<[Tree; 2]>,
}

impl RrtConnect {
    /// A planner with the given settings, after validating them.
    pub fn new(config: RrtConnectConfig) -> Result<Self, PlanFailure> {
        if let Some(r) = config.range.filter(|r| !(r.is_finite() && *r > 0.0)) {
            return Err(PlanFailure::Config(format!(
                "range must be finite and > 0, got {r}"
            )));
        }
        let core = PlannerCore::new(config.geodesic)?;
        Ok(Self {
            config,
            core,
            trees: None,
        })
    }

    /// The settings in use.
    pub fn config(&self) -> &RrtConnectConfig {
        &self.config
    }

    /// Work of all queries so far, added up (tree sizes are those of the last query); the
    /// same as [`SingleModePlanner::total_stats`](crate::SingleModePlanner::total_stats),
    /// callable without naming the leaf types.
    pub fn total_stats(&self) -> PlanStats {
        self.core.total
    }
}

impl QueryLoop for RrtConnect {
    fn bound_dim(&self) -> Option<usize> {
        None
    }

    /// The RRT-Connect loop: grows a tree from each end until they meet (the trees of
    /// earlier queries are discarded).
    fn run<R: QueryOps>(&mut self, run: &mut R, ends: [&[f64]; 2]) -> Outcome {
        let [start, goal] = ends;
        let n = run.dim();
        let space = run.space();
        let range = self.config.range.unwrap_or(0.2 * space.extent());
        let metric = space.metric();
        let trees = match &mut self.trees {
            Some(t) if t[0].nn.dim() == n && t[0].nn.metric() == metric => t,
            slot => slot.insert([Tree::new(n, metric), Tree::new(n, metric)]),
        };
        trees[0].reset(start);
        trees[1].reset(goal);
        self.core.sample.resize(n, 0.0);
        let mut a = 0usize;
        loop {
            run.go_on()?;
            if !run.sample(&mut self.core.sample) {
                continue;
            }
            let b = 1 - a;
            let [t0, t1] = &mut *trees;
            let (ta, tb) = if a == 0 { (t0, t1) } else { (t1, t0) };
            // Extend tree a toward the sample.
            run.count_nn_query();
            let Some((near, _)) = ta.nn.nearest(&self.core.sample) else {
                unreachable!("trees always hold their root")
            };
            self.core.walk.clear();
            let ends = [ta.nn.point(near), &self.core.sample];
            let w = run.walk(&mut self.core.geodesic, ends, range, &mut self.core.walk);
            if w.states > 0 {
                let x = ta.add(near, &self.core.walk);
                // Connect tree b toward the new node.
                run.count_nn_query();
                let Some((near_b, _)) = tb.nn.nearest(ta.nn.point(x)) else {
                    unreachable!("trees always hold their root")
                };
                self.core.walk.clear();
                let ends = [tb.nn.point(near_b), ta.nn.point(x)];
                let w = run.walk(
                    &mut self.core.geodesic,
                    ends,
                    f64::INFINITY,
                    &mut self.core.walk,
                );
                if w.end == WalkEnd::Reached {
                    return Ok(read_path(trees, a, x, near_b, &self.core.walk, n));
                }
                if w.states > 0 {
                    tb.add(near_b, &self.core.walk);
                }
            }
            a = b;
        }
    }

    fn size(&self) -> (usize, usize) {
        let nodes = self.trees.as_ref().map_or(0, |t| t[0].len() + t[1].len());
        (nodes, nodes.saturating_sub(2))
    }

    fn core(&self) -> &PlannerCore {
        &self.core
    }

    fn core_mut(&mut self) -> &mut PlannerCore {
        &mut self.core
    }
}

/// The path start -> goal when tree `a`'s node `x` was reached by a walk `walk` from tree
/// `b`'s node `y` (walk: states after y, the last being x; empty when y == x).
fn read_path(
    trees: &[Tree; 2],
    a: usize,
    x: usize,
    y: usize,
    walk: &[f64],
    n: usize,
) -> Vec<Vec<f64>> {
    let (start_tree, goal_tree) = (&trees[0], &trees[1]);
    let mut out = Vec::new();
    let count = walk.len() / n;
    let state = |k: usize| walk[k * n..(k + 1) * n].to_vec();
    if a == 0 {
        // start ... x, then back along the walk to y, then y ... goal.
        start_tree.emit_from_root(x, &mut out);
        if count > 0 {
            for k in (0..count - 1).rev() {
                out.push(state(k));
            }
            out.push(goal_tree.nn.point(y).to_vec());
        }
        goal_tree.emit_to_root(y, &mut out);
    } else {
        // start ... y, then along the walk to x, then x ... goal.
        start_tree.emit_from_root(y, &mut out);
        for k in 0..count {
            out.push(state(k));
        }
        goal_tree.emit_to_root(x, &mut out);
    }
    out
}
