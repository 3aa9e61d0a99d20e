//! [`RrtConnect`]: bidirectional RRT on one leaf, extending by discrete geodesic.
//!
//! Each iteration samples a configuration on the manifold (uniform in the box, projected),
//! extends the current tree from its nearest node toward it by at most `range` of walked
//! length (keeping every good state walked, the last one becoming the new node), then walks
//! from the other tree's nearest node toward the new node as far as it can (OMPL's "connect",
//! in one walk); reaching it joins the trees. Then the trees swap roles. Queries go through
//! [`SingleModePlanner`].

use crate::budget::{Budget, PlanFailure};
use crate::context::LeafContext;
use crate::endpoints::{Query, begin_query, sample_once};
use crate::geodesic::{Geodesic, GeodesicConfig, WalkEnd};
use crate::motion::MotionValidator;
use crate::single_mode::SingleModePlanner;
use crate::space::Space;
use crate::stats::{PlanStats, SingleModePath};
use crate::tree::Tree;
use crate::validity::StateValidity;
use constraint_manifold::Constraint;
use rand::RngCore;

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
/// are rebuilt for every query). Plans through [`SingleModePlanner::plan`].
#[derive(Debug, Clone)]
pub struct RrtConnect {
    config: RrtConnectConfig,
    geodesic: Geodesic,
    trees: Option<[Tree; 2]>,
    sample: Vec<f64>,
    walk: Vec<f64>,
    total: PlanStats,
}

impl RrtConnect {
    /// A planner with the given settings, after validating them.
    pub fn new(config: RrtConnectConfig) -> Result<Self, PlanFailure> {
        if let Some(r) = config.range.filter(|r| !(r.is_finite() && *r > 0.0)) {
            return Err(PlanFailure::Config(format!(
                "range must be finite and > 0, got {r}"
            )));
        }
        let geodesic =
            Geodesic::new(config.geodesic).map_err(|e| PlanFailure::Config(e.to_string()))?;
        Ok(Self {
            config,
            geodesic,
            trees: None,
            sample: Vec::new(),
            walk: Vec::new(),
            total: PlanStats::default(),
        })
    }

    /// The settings in use.
    pub fn config(&self) -> &RrtConnectConfig {
        &self.config
    }

    /// Work of all queries so far, added up (tree sizes are those of the last query); the
    /// same as [`SingleModePlanner::total_stats`], callable without naming the leaf types.
    pub fn total_stats(&self) -> PlanStats {
        self.total
    }
}

impl<C, V, M> SingleModePlanner<C, V, M> for RrtConnect
where
    C: Constraint + ?Sized,
    V: StateValidity + ?Sized,
    M: MotionValidator,
{
    /// Grows a tree from each end until they meet (the trees of earlier queries are
    /// discarded). Failed queries add their work to [`total_stats`](Self::total_stats).
    fn plan(
        &mut self,
        context: &mut LeafContext<'_, C, V, M>,
        start: &[f64],
        goal: &[f64],
        budget: &Budget,
        rng: &mut dyn RngCore,
    ) -> Result<SingleModePath, PlanFailure> {
        let mut query = begin_query(context, start, goal, None)?;
        let result = self.grow(context, &mut query, [start, goal], budget, rng);
        let nodes = self.trees.as_ref().map_or(0, |t| t[0].len() + t[1].len());
        let stats = query.stats(context.projector, nodes, nodes.saturating_sub(2));
        self.total += stats;
        let states = result?;
        Ok(SingleModePath {
            length: path_length(context.space, &states),
            states,
            stats,
            elapsed: query.started.elapsed(),
        })
    }

    fn total_stats(&self) -> PlanStats {
        RrtConnect::total_stats(self)
    }
}

impl RrtConnect {
    /// The RRT-Connect loop of one query whose endpoints (`[start, goal]`) `begin_query`
    /// accepted: the path's states once the trees meet, or why the budget stopped it.
    fn grow<C, V, M>(
        &mut self,
        context: &mut LeafContext<'_, C, V, M>,
        query: &mut Query,
        [start, goal]: [&[f64]; 2],
        budget: &Budget,
        rng: &mut dyn RngCore,
    ) -> Result<Vec<Vec<f64>>, PlanFailure>
    where
        C: Constraint + ?Sized,
        V: StateValidity + ?Sized,
        M: MotionValidator,
    {
        let n = query.dim;
        let space = context.space;
        let range = self.config.range.unwrap_or(0.2 * space.extent());
        let trees = match &mut self.trees {
            Some(t) if t[0].nn.dim() == n && t[0].nn.weights() == space.weights() => t,
            slot => slot.insert([Tree::new(n, space.weights()), Tree::new(n, space.weights())]),
        };
        trees[0].reset(start);
        trees[1].reset(goal);
        self.sample.resize(n, 0.0);
        let work = &mut query.work;
        let mut a = 0usize;
        loop {
            budget.check(work, query.started)?;
            if !sample_once(context, rng, &mut self.sample, work) {
                continue;
            }
            let b = 1 - a;
            let [t0, t1] = &mut *trees;
            let (ta, tb) = if a == 0 { (t0, t1) } else { (t1, t0) };
            // Extend tree a toward the sample.
            work.nn_queries += 1;
            let Some((near, _)) = ta.nn.nearest(&self.sample) else {
                unreachable!("trees always hold their root")
            };
            self.walk.clear();
            let w = self.geodesic.walk(
                context,
                ta.nn.point(near),
                &self.sample,
                range,
                &mut self.walk,
                work,
            );
            if w.states > 0 {
                let x = ta.add(near, &self.walk);
                // Connect tree b toward the new node.
                work.nn_queries += 1;
                let Some((near_b, _)) = tb.nn.nearest(ta.nn.point(x)) else {
                    unreachable!("trees always hold their root")
                };
                self.walk.clear();
                let w = self.geodesic.walk(
                    context,
                    tb.nn.point(near_b),
                    ta.nn.point(x),
                    f64::INFINITY,
                    &mut self.walk,
                    work,
                );
                if w.end == WalkEnd::Reached {
                    return Ok(read_path(trees, a, x, near_b, &self.walk, n));
                }
                if w.states > 0 {
                    tb.add(near_b, &self.walk);
                }
            }
            a = b;
        }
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

/// Sum of the distances between consecutive states.
pub(crate) fn path_length(space: &Space, states: &[Vec<f64>]) -> f64 {
    states
        .windows(2)
        .map(|w| space.distance(&w[0], &w[1]))
        .sum()
}
