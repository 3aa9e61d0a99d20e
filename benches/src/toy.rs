//! `toy-lines`: a tiny built-in multi-modal problem, the benchmark harness's fast stand-in
//! scene for tests and smoke runs (it is not one of the paper's scenes).
//!
//! A point in the unit square slides along horizontal lines (family `H`, y = theta) or
//! vertical lines (family `V`, x = theta), switching where the lines cross. A wall at
//! x in [0.45, 0.55], y < 0.7 forces the plan up a vertical line before it can cross to
//! the right, where the goal is a vertical line with x in [0.85, 0.95]: at least three
//! mode changes. The same problem as the multimodal-planner's own toy test.

use constraint_manifold::{Bounds, Constraint};
use multimodal_planner::{Goal, Mode, MultiModalProblem};
use transition_graph::{FamilyId, TransitionGraph};

/// The name the harness knows the toy scene by.
pub const TOY_SCENE: &str = "toy-lines";

/// No equations: the family constraint of a family whose leaves are fixed by theta alone.
struct NoRows;

impl Constraint for NoRows {
    fn ambient_dim(&self) -> usize {
        2
    }
    fn codim(&self) -> usize {
        0
    }
    fn function(&self, _q: &[f64], _out: &mut [f64]) {}
    fn jacobian(&self, _q: &[f64], _out: &mut [f64]) {}
}

/// pi(q) = q[axis].
struct Coordinate(usize);

impl Constraint for Coordinate {
    fn ambient_dim(&self) -> usize {
        2
    }
    fn codim(&self) -> usize {
        1
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        out[0] = q[self.0];
    }
    fn jacobian(&self, _q: &[f64], out: &mut [f64]) {
        out[0] = if self.0 == 0 { 1.0 } else { 0.0 };
        out[1] = if self.0 == 1 { 1.0 } else { 0.0 };
    }
}

/// The toy problem (see the module documentation).
pub struct ToyLines {
    bounds: Bounds,
    graph: TransitionGraph,
    h: FamilyId,
    start: Vec<f64>,
    start_mode: Mode,
    goal: Goal,
    none: NoRows,
    x: Coordinate,
    y: Coordinate,
}

impl ToyLines {
    /// Builds the problem.
    ///
    /// # Panics
    /// Never: the graph and bounds are fixed and valid (checked by the unit test).
    #[must_use]
    pub fn new() -> Self {
        let mut graph = TransitionGraph::new();
        let h = graph.add_family("H", 1).expect("fresh graph");
        let v = graph.add_family("V", 1).expect("fresh graph");
        graph.add_edge(h, v).expect("known families");
        graph.add_edge(v, h).expect("known families");
        Self {
            bounds: Bounds::cube(2, 0.0, 1.0).expect("valid box"),
            graph,
            h,
            start: vec![0.1, 0.1],
            start_mode: Mode::new(h, vec![0.1]),
            goal: Goal {
                family: v,
                theta_lower: vec![0.85],
                theta_upper: vec![0.95],
                configuration: None,
            },
            none: NoRows,
            x: Coordinate(0),
            y: Coordinate(1),
        }
    }
}

impl Default for ToyLines {
    fn default() -> Self {
        Self::new()
    }
}

impl MultiModalProblem for ToyLines {
    fn name(&self) -> &str {
        TOY_SCENE
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn graph(&self) -> &TransitionGraph {
        &self.graph
    }
    fn family_constraint(&self, _family: FamilyId) -> &dyn Constraint {
        &self.none
    }
    fn coparameter_map(&self, family: FamilyId) -> &dyn Constraint {
        if family == self.h { &self.y } else { &self.x }
    }
    fn is_valid(&self, q: &[f64], _mode: &Mode) -> bool {
        !((0.45..=0.55).contains(&q[0]) && q[1] < 0.7)
    }
    fn start_configuration(&self) -> &[f64] {
        &self.start
    }
    fn start_mode(&self) -> &Mode {
        &self.start_mode
    }
    fn goal(&self) -> &Goal {
        &self.goal
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use multimodal_planner::{Planner, PlannerConfig, StrategyKind};

    #[test]
    fn builds_and_solves() {
        let p = ToyLines::new();
        let planner = Planner::new(&p, PlannerConfig::default(), StrategyKind::Augmented)
            .expect("well-formed");
        assert!(planner.solve(1).solved());
    }
}
