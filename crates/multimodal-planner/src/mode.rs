//! Modes, goals and multi-modal paths: the data a problem and a plan are made of.

use serde::{Deserialize, Serialize};
use transition_graph::FamilyId;

/// A mode: a family and the co-parameter theta in [0,1]^d that selects one of its leaves.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mode {
    /// The mode family.
    pub family: FamilyId,
    /// The co-parameter (length = the family's co-parameter dimension).
    pub theta: Vec<f64>,
}

impl Mode {
    /// The mode of `family` with co-parameter `theta`.
    pub fn new(family: FamilyId, theta: Vec<f64>) -> Self {
        Self { family, theta }
    }
}

/// The goal: a family, a box of its co-parameters, and optionally a configuration that the
/// path must end at.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Goal {
    /// The goal family.
    pub family: FamilyId,
    /// Lower corner of the goal co-parameter box (each entry in [0, 1]).
    pub theta_lower: Vec<f64>,
    /// Upper corner of the goal co-parameter box (each entry in [0, 1], >= lower).
    pub theta_upper: Vec<f64>,
    /// A configuration the path must reach (within the planner's step), if given. It must
    /// lie on a goal leaf.
    pub configuration: Option<Vec<f64>>,
}

impl Goal {
    /// Whether `theta` lies in the goal box (limits included).
    pub fn contains_theta(&self, theta: &[f64]) -> bool {
        theta.len() == self.theta_lower.len()
            && theta
                .iter()
                .zip(self.theta_lower.iter().zip(&self.theta_upper))
                .all(|(t, (l, u))| *t >= *l && *t <= *u)
    }
}

/// One segment of a multi-modal path: a mode and configurations on its leaf, in order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PathSegment {
    /// The mode every configuration of the segment is on.
    pub mode: Mode,
    /// Configurations, in path order; the last one is also the first of the next segment
    /// (the transition configuration), which therefore lies on both leaves.
    pub configurations: Vec<Vec<f64>>,
}

/// A multi-modal path: segments whose modes change along edges of the transition graph.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct MultiModalPath {
    /// The segments in order.
    pub segments: Vec<PathSegment>,
}

impl MultiModalPath {
    /// Number of mode changes (segments minus one; 0 for an empty path).
    pub fn mode_changes(&self) -> usize {
        self.segments.len().saturating_sub(1)
    }

    /// Total number of configurations over all segments (shared boundaries counted twice).
    pub fn configuration_count(&self) -> usize {
        self.segments.iter().map(|s| s.configurations.len()).sum()
    }

    /// The sequence of families visited.
    pub fn families(&self) -> Vec<FamilyId> {
        self.segments.iter().map(|s| s.mode.family).collect()
    }
}
