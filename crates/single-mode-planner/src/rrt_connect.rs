//! [`RrtConnect`]: bidirectional RRT on one leaf, extending by discrete geodesic.
//!
//! Each iteration samples a configuration on the manifold (uniform in the box, projected),
//! extends the current tree from its nearest node toward it by at most `range` of walked
//! length (keeping every good state walked, the last one becoming the new node), then walks
//! from the other tree's nearest node toward the new node as far as it can (OMPL's "connect",
//! in one walk); reaching it joins the trees. Then the trees swap roles.

use crate::budget::{Budget, PlanFailure};
use crate::endpoints::{begin_query, sample_once};
use crate::geodesic::{Geodesic, GeodesicConfig, WalkEnd};
use crate::space::Space;
use crate::stats::SingleModePath;
use crate::tree::Tree;
use crate::validity::StateValidity;
use constraint_manifold::{Constraint, Projector};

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
/// are rebuilt for every query).
#[derive(Debug, Clone)]
pub struct RrtConnect {
    config: RrtConnectConfig,
    geodesic: Geodesic,
    trees: Option<[Tree; 2]>,
    sample: Vec<f64>,
    walk: Vec<f64>,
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
        })
    }

    /// The settings in use.
    pub fn config(&self) -> &RrtConnectConfig {
        &self.config
    }

    /// Plans from `start` to `goal` on the leaf `constraint`, both on the leaf, in bounds and
    /// valid. Deterministic for a given `rng` state unless `budget.time_limit` stops it.
    #[allow(clippy::too_many_arguments)]
    pub fn query<C, V, R>(
        &mut self,
        constraint: &C,
        validity: &V,
        space: &Space,
        projector: &mut Projector,
        start: &[f64],
        goal: &[f64],
        budget: &Budget,
        rng: &mut R,
    ) -> Result<SingleModePath, PlanFailure>
    where
        C: Constraint + ?Sized,
        V: StateValidity + ?Sized,
        R: rand::Rng + ?Sized,
    {
        let mut query = begin_query(constraint, validity, space, projector, start, goal, None)?;
        let n = query.dim;
        let range = self.config.range.unwrap_or(0.2 * space.extent());
        let trees = match &mut self.trees {
            Some(t) if t[0].nn.dim() == n && t[0].nn.weights() == space.weights() => t,
            slot => slot.insert([Tree::new(n, space.weights()), Tree::new(n, space.weights())]),
        };
        trees[0].reset(start);
        trees[1].reset(goal);
        self.sample.resize(n, 0.0);
        let mut a = 0usize;
        loop {
            budget.check(&query.work, query.started)?;
            if !sample_once(
                constraint,
                space,
                projector,
                rng,
                &mut self.sample,
                &mut query.work,
            ) {
                continue;
            }
            let b = 1 - a;
            let [t0, t1] = trees;
            let (ta, tb) = if a == 0 { (t0, t1) } else { (t1, t0) };
            // Extend tree a toward the sample.
            query.work.nn_queries += 1;
            let Some((near, _)) = ta.nn.nearest(&self.sample) else {
                unreachable!("trees always hold their root")
            };
            self.walk.clear();
            let w = self.geodesic.walk(
                constraint,
                validity,
                space,
                projector,
                ta.nn.point(near),
                &self.sample,
                range,
                &mut self.walk,
                &mut query.work,
            );
            if w.states > 0 {
                let x = ta.add(near, &self.walk);
                // Connect tree b toward the new node.
                query.work.nn_queries += 1;
                let Some((near_b, _)) = tb.nn.nearest(ta.nn.point(x)) else {
                    unreachable!("trees always hold their root")
                };
                self.walk.clear();
                let w = self.geodesic.walk(
                    constraint,
                    validity,
                    space,
                    projector,
                    tb.nn.point(near_b),
                    ta.nn.point(x),
                    f64::INFINITY,
                    &mut self.walk,
                    &mut query.work,
                );
                if w.end == WalkEnd::Reached {
                    let states = read_path(trees, a, x, near_b, &self.walk, n);
                    let length = path_length(space, &states);
                    let nodes = trees[0].len() + trees[1].len();
                    return Ok(SingleModePath {
                        states,
                        length,
                        stats: query.stats(projector, nodes, nodes - 2),
                        elapsed: query.started.elapsed(),
                    });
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
