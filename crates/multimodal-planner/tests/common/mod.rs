//! A toy multi-modal problem: a point in the unit square that can only slide along
//! horizontal lines (family `H`, y = theta) or vertical lines (family `V`, x = theta),
//! switching where the lines cross. A wall at x in [0.45, 0.55], y < 0.7 forces the plan
//! up a vertical line before it can cross to the right, where the goal is a vertical line
//! with x in [0.85, 0.95]: at least three mode changes.

#![allow(dead_code)]

use constraint_manifold::{Bounds, Constraint};
use multimodal_planner::{Goal, Mode, MultiModalProblem};
use transition_graph::{FamilyId, TransitionGraph};

/// No equations: the family constraint of a family whose leaves are fixed by theta alone.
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

/// pi(q) = q[axis].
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

pub struct Lines {
    pub bounds: Bounds,
    pub graph: TransitionGraph,
    pub h: FamilyId,
    pub v: FamilyId,
    pub start: Vec<f64>,
    pub start_mode: Mode,
    pub goal: Goal,
    pub wall: bool,
    /// An extra box obstacle [x0, x1] x [y0, y1], for validator tests.
    pub obstacle: Option<[f64; 4]>,
    pub none: NoRows,
    pub x: Coordinate,
    pub y: Coordinate,
}

impl Lines {
    pub fn new() -> Self {
        let mut graph = TransitionGraph::new();
        let h = graph.add_family("H", 1).unwrap();
        let v = graph.add_family("V", 1).unwrap();
        graph.add_edge(h, v).unwrap();
        graph.add_edge(v, h).unwrap();
        Self {
            bounds: Bounds::cube(2, 0.0, 1.0).unwrap(),
            graph,
            h,
            v,
            start: vec![0.1, 0.1],
            start_mode: Mode::new(h, vec![0.1]),
            goal: Goal {
                family: v,
                theta_lower: vec![0.85],
                theta_upper: vec![0.95],
                configuration: None,
            },
            wall: true,
            obstacle: None,
            none: NoRows,
            x: Coordinate(0),
            y: Coordinate(1),
        }
    }

    pub fn in_wall(&self, q: &[f64]) -> bool {
        let in_box = |b: &[f64; 4]| (b[0]..=b[1]).contains(&q[0]) && (b[2]..=b[3]).contains(&q[1]);
        (self.wall && (0.45..=0.55).contains(&q[0]) && q[1] < 0.7)
            || self.obstacle.as_ref().is_some_and(in_box)
    }
}

impl MultiModalProblem for Lines {
    fn name(&self) -> &str {
        "lines"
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
