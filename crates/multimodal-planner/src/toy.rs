//! A tiny built-in multi-modal problem, [`Lines`], for examples, tests and smoke
//! benchmarks (not one of the paper's scenes). It is a real benchmark problem, not a test
//! hook: the CI gate of `leadplan-bench` runs it as its `toy-lines` case, so it stays
//! public (as `single_mode_planner::parity` keeps OMPL's sphere and chain).
//!
//! A point in the unit square slides along horizontal lines (family `H`, y = theta) or
//! vertical lines (family `V`, x = theta), switching where the lines cross. A wall at
//! x in [0.45, 0.55], y < 0.7 forces the plan up a vertical line before it can cross to
//! the right, where the goal is a vertical line with x in [0.85, 0.95]: at least three
//! mode changes. Every field is public so that tests can vary the problem.

use crate::mode::{Goal, Mode};
use crate::problem::MultiModalProblem;
use crate::query::{QueryStart, Task};
use constraint_manifold::{Bounds, Constraint};
use transition_graph::{FamilyId, TransitionGraph};

/// No equations: the family constraint of a family whose leaves are fixed by theta alone.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoRows;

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

/// The co-parameter map pi(q) = q[axis] in the plane.
#[derive(Debug, Clone, Copy)]
pub struct Coordinate(pub usize);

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
#[derive(Debug, Clone)]
pub struct Lines {
    /// Name in reports (default `toy-lines`).
    pub name: &'static str,
    /// The unit square.
    pub bounds: Bounds,
    /// Families `H` and `V` with edges both ways.
    pub graph: TransitionGraph,
    /// The horizontal-line family.
    pub h: FamilyId,
    /// The vertical-line family.
    pub v: FamilyId,
    /// Start configuration (0.1, 0.1) in mode `H` at theta 0.1; goal `V` with theta in
    /// [0.85, 0.95].
    pub task: Task,
    /// Whether the wall at x in [0.45, 0.55], y < 0.7 is there (default true).
    pub wall: bool,
    /// An extra box obstacle [x0, x1] x [y0, y1] (default none).
    pub obstacle: Option<[f64; 4]>,
    none: NoRows,
    x: Coordinate,
    y: Coordinate,
}

impl Default for Lines {
    fn default() -> Self {
        Self::new()
    }
}

impl Lines {
    /// The problem with the wall and no extra obstacle.
    pub fn new() -> Self {
        let mut graph = TransitionGraph::new();
        // A fresh graph with two distinct names and one edge each way cannot fail.
        let h = graph.add_family("H", 1).unwrap_or(FamilyId(0));
        let v = graph.add_family("V", 1).unwrap_or(FamilyId(1));
        let _ = graph.add_edge(h, v);
        let _ = graph.add_edge(v, h);
        Self {
            name: "toy-lines",
            bounds: Bounds::cube(2, 0.0, 1.0)
                .unwrap_or_else(|_| unreachable!("the unit square is a valid box")),
            graph,
            h,
            v,
            task: Task {
                start: QueryStart {
                    configuration: vec![0.1, 0.1],
                    mode: Mode::new(h, vec![0.1]),
                },
                goal: Goal {
                    family: v,
                    theta_lower: vec![0.85],
                    theta_upper: vec![0.95],
                    configuration: None,
                },
            },
            wall: true,
            obstacle: None,
            none: NoRows,
            x: Coordinate(0),
            y: Coordinate(1),
        }
    }

    /// Whether `q` is inside the wall (when present) or the extra obstacle.
    pub fn in_wall(&self, q: &[f64]) -> bool {
        let in_box = |b: &[f64; 4]| (b[0]..=b[1]).contains(&q[0]) && (b[2]..=b[3]).contains(&q[1]);
        (self.wall && (0.45..=0.55).contains(&q[0]) && q[1] < 0.7)
            || self.obstacle.as_ref().is_some_and(in_box)
    }
}

impl MultiModalProblem for Lines {
    fn name(&self) -> &str {
        self.name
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
        !self.in_wall(q)
    }
    fn task(&self) -> &Task {
        &self.task
    }
}
