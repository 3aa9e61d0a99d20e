//! [`PlannerConfig`]: every constant of the multi-modal planner in one serde struct, with
//! documented defaults and validation.

use constraint_manifold::finite_above;
use serde::{Deserialize, Serialize};
use single_mode_planner::GeodesicConfig;
use thiserror::Error;
use transition_graph::WeightConfig;

/// Which single-mode planner plans on each leaf ([`PlannerConfig::leaf_planner`]); serde
/// names `"prm"` and `"rrt-connect"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LeafPlannerKind {
    /// The persistent constrained PRM: one roadmap per leaf, grown across the queries in
    /// that leaf (the paper's choice, the default).
    #[default]
    Prm,
    /// Constrained RRT-Connect: one planner per leaf whose trees are rebuilt for every
    /// query (nothing is learnt across queries).
    RrtConnect,
}

impl LeafPlannerKind {
    /// Both kinds, the default first.
    pub const ALL: [LeafPlannerKind; 2] = [Self::Prm, Self::RrtConnect];

    /// The name in files and on command lines (`prm`, `rrt-connect`).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Prm => "prm",
            Self::RrtConnect => "rrt-connect",
        }
    }
}

impl std::fmt::Display for LeafPlannerKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A leaf-planner name that is not `prm` or `rrt-connect`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown leaf planner {0:?}: expected prm or rrt-connect")]
pub struct UnknownLeafPlanner(pub String);

impl std::str::FromStr for LeafPlannerKind {
    type Err = UnknownLeafPlanner;
    fn from_str(s: &str) -> Result<Self, UnknownLeafPlanner> {
        match s.to_ascii_lowercase().as_str() {
            "prm" => Ok(Self::Prm),
            "rrt-connect" => Ok(Self::RrtConnect),
            _ => Err(UnknownLeafPlanner(s.to_owned())),
        }
    }
}

/// All settings of the multi-modal planner. Budgets are counts so that a seed replays a
/// run bit for bit; `time_limit_s` only bounds the whole solve from outside.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerConfig {
    /// Probability that an iteration's destination is the goal (default 0.1).
    pub goal_bias: f64,
    /// Iterations of the tree search before giving up (default 100 000).
    pub max_iterations: u64,
    /// Wall-clock limit of one solve in seconds (default 60). Reaching it makes the run
    /// irreproducible, so deterministic benchmarks keep it above the time they need.
    pub time_limit_s: Option<f64>,
    /// Projection attempts when sampling one transition (default 20).
    pub transition_attempts: u32,
    /// Probability that a transition seed is drawn near the expanding node rather than
    /// uniformly in the bounds (default 0.5).
    pub transition_near_probability: f64,
    /// Half-width (per coordinate) of the box around the node that near seeds come from
    /// (default 1.0).
    pub transition_near_radius: f64,
    /// Probability that a transition seed is the expanding node's configuration itself,
    /// checked before `transition_near_probability` (default 0). An arm that is already
    /// near the next grasp is then projected from where it is, not from a perturbed pose.
    pub transition_node_probability: f64,
    /// Relative damping of the transition projection's steps where the Newton step would
    /// need the SVD: more than 8 rows or dependent ones, as in a 3-D pick, where two
    /// leaves fixing the object's pose and the hand's grasp share the unit-quaternion row
    /// (Levenberg-Marquardt, see `constraint_manifold::ProjectionOptions`; default 0: the
    /// SVD). 1e-3 makes a 7-DoF grasp's projection about 5x cheaper per attempt and
    /// converge more often (docs/RESULTS.md, 3-D section); it is off by default because
    /// it also changes the rank-deficient projections of `tall-handoff` and `monkey-3d`.
    pub transition_damping: f64,
    /// Longest step of the transition projection (default `None`: no limit).
    pub transition_max_step: Option<f64>,
    /// Whether the transition projection keeps revolute joints within their limits during
    /// the iteration (clamping, and leaving a joint at a limit out of a step that pushes
    /// past it) rather than only bringing them in by whole turns after it (default false).
    /// Without revolute coordinates (every planar scene) it changes nothing.
    pub transition_hold_limits: bool,
    /// The single-mode planner of every leaf (default `"prm"`; `"rrt-connect"` for
    /// constrained RRT-Connect). With the PRM, `roadmap_neighbours` and `roadmap_max_edge`
    /// apply; both planners use `single_mode_samples`, `delta` and `lambda`.
    pub leaf_planner: LeafPlannerKind,
    /// Sampling attempts of one single-mode query (default 100). The leaf's roadmap keeps
    /// what it learnt, so later queries in the same leaf continue where this one stopped.
    pub single_mode_samples: u64,
    /// Neighbours a new roadmap node tries to connect to (default 10, as OMPL's PRM).
    pub roadmap_neighbours: usize,
    /// Roadmap neighbours farther than this (weighted distance) are not tried (default
    /// `None`: no limit, as OMPL).
    pub roadmap_max_edge: Option<f64>,
    /// Ambient step of the discrete geodesic (default 0.05).
    pub delta: f64,
    /// Geodesic slack factor, > 1 (default 2.0).
    pub lambda: f64,
    /// Constraint tolerance on ||F|| (default 1e-4).
    pub tolerance: f64,
    /// Newton iterations of one projection (default 50).
    pub projection_iterations: usize,
    /// Lead steps followed per iteration at most (default 0 = the whole lead, as in the
    /// paper).
    pub max_lead_steps: usize,
    /// Transition-weight constants: base weight, penalties 3 / 5 / 10, spread, cut-off.
    /// (`weights.cells_per_dim` is the default of graph builders such as the scene
    /// loader; the planner uses the cells of the problem's graph, or `cells_per_dim`.)
    pub weights: WeightConfig,
    /// Co-parameter cells per dimension for every family, overriding the cells of the
    /// problem's graph (default `None`: keep the problem's, 10 unless its author chose).
    pub cells_per_dim: Option<u32>,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        Self {
            goal_bias: 0.1,
            max_iterations: 100_000,
            time_limit_s: Some(60.0),
            transition_attempts: 20,
            transition_near_probability: 0.5,
            transition_near_radius: 1.0,
            transition_node_probability: 0.0,
            transition_damping: 0.0,
            transition_max_step: None,
            transition_hold_limits: false,
            leaf_planner: LeafPlannerKind::Prm,
            single_mode_samples: 100,
            roadmap_neighbours: 10,
            roadmap_max_edge: None,
            delta: 0.05,
            lambda: 2.0,
            tolerance: 1e-4,
            projection_iterations: 50,
            max_lead_steps: 0,
            weights: WeightConfig::default(),
            cells_per_dim: None,
        }
    }
}

/// A [`PlannerConfig`] field that cannot be used.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ConfigError {
    /// A probability outside [0, 1] (or NaN).
    #[error("{field} must be a probability in [0, 1], got {value}")]
    Probability {
        /// The field.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A quantity that must be finite and strictly positive.
    #[error("{field} must be finite and > 0, got {value}")]
    NotPositive {
        /// The field.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A quantity that must be finite and at least 0.
    #[error("{field} must be finite and >= 0, got {value}")]
    NotNegative {
        /// The field.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A count that must be at least 1.
    #[error("{field} must be at least 1")]
    ZeroCount {
        /// The field.
        field: &'static str,
    },
    /// lambda must exceed 1.
    #[error("lambda must be finite and > 1, got {0}")]
    Lambda(f64),
    /// delta, lambda and the derived resolution delta / 2 do not make a usable geodesic.
    #[error("geodesic: {0}")]
    Geodesic(String),
    /// The transition-weight constants are invalid.
    #[error("weights: {0}")]
    Weights(#[from] transition_graph::ConfigError),
}

impl ConfigError {
    /// The field of [`PlannerConfig`] the error is about, as files name it (`weights` for
    /// any of the transition-weight constants, `delta` for an unusable geodesic).
    #[must_use]
    pub fn field(&self) -> &'static str {
        match self {
            ConfigError::Probability { field, .. }
            | ConfigError::NotPositive { field, .. }
            | ConfigError::NotNegative { field, .. }
            | ConfigError::ZeroCount { field } => field,
            ConfigError::Lambda(_) => "lambda",
            ConfigError::Geodesic(_) => "delta",
            ConfigError::Weights(_) => "weights",
        }
    }
}

fn probability(field: &'static str, value: f64) -> Result<(), ConfigError> {
    if (0.0..=1.0).contains(&value) {
        Ok(())
    } else {
        Err(ConfigError::Probability { field, value })
    }
}

fn positive(field: &'static str, value: f64) -> Result<(), ConfigError> {
    finite_above(value, 0.0, |value| ConfigError::NotPositive {
        field,
        value,
    })
}

fn count(field: &'static str, value: u64) -> Result<(), ConfigError> {
    if value >= 1 {
        Ok(())
    } else {
        Err(ConfigError::ZeroCount { field })
    }
}

impl PlannerConfig {
    /// The discrete-geodesic settings of single-mode planning: delta, lambda, and the
    /// segment-check resolution delta / 2.
    pub fn geodesic(&self) -> GeodesicConfig {
        GeodesicConfig {
            delta: self.delta,
            lambda: self.lambda,
            resolution: self.delta / 2.0,
        }
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), ConfigError> {
        probability("goal_bias", self.goal_bias)?;
        probability(
            "transition_near_probability",
            self.transition_near_probability,
        )?;
        count("max_iterations", self.max_iterations)?;
        if let Some(t) = self.time_limit_s {
            positive("time_limit_s", t)?;
        }
        count("transition_attempts", u64::from(self.transition_attempts))?;
        positive("transition_near_radius", self.transition_near_radius)?;
        probability(
            "transition_node_probability",
            self.transition_node_probability,
        )?;
        if !(self.transition_damping >= 0.0 && self.transition_damping.is_finite()) {
            return Err(ConfigError::NotNegative {
                field: "transition_damping",
                value: self.transition_damping,
            });
        }
        if let Some(m) = self.transition_max_step {
            positive("transition_max_step", m)?;
        }
        count("single_mode_samples", self.single_mode_samples)?;
        count("roadmap_neighbours", self.roadmap_neighbours as u64)?;
        if let Some(e) = self.roadmap_max_edge {
            positive("roadmap_max_edge", e)?;
        }
        positive("delta", self.delta)?;
        finite_above(self.lambda, 1.0, ConfigError::Lambda)?;
        self.geodesic()
            .validate()
            .map_err(|e| ConfigError::Geodesic(e.to_string()))?;
        positive("tolerance", self.tolerance)?;
        if let Some(c) = self.cells_per_dim {
            count("cells_per_dim", u64::from(c))?;
        }
        count("projection_iterations", self.projection_iterations as u64)?;
        self.weights.validate()?;
        Ok(())
    }
}

/// The instant `limit_s` seconds after `started` (`None` without a limit). A limit too
/// long for a `Duration` or an `Instant` (say 1e300 s) is no deadline: converting it
/// unchecked panicked (issue 18).
pub(crate) fn deadline(
    started: std::time::Instant,
    limit_s: Option<f64>,
) -> Option<std::time::Instant> {
    let limit = std::time::Duration::try_from_secs_f64(limit_s?).ok()?;
    started.checked_add(limit)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_time_limit_of_1e300_seconds_is_no_deadline() {
        let now = std::time::Instant::now();
        assert_eq!(deadline(now, None), None);
        assert_eq!(deadline(now, Some(1e300)), None);
        assert_eq!(deadline(now, Some(f64::MAX)), None);
        let in_a_second = deadline(now, Some(1.0)).unwrap();
        assert_eq!(in_a_second - now, std::time::Duration::from_secs(1));
    }

    #[test]
    fn leaf_planner_names_parse_back_and_match_serde() {
        for kind in LeafPlannerKind::ALL {
            assert_eq!(kind.name().parse::<LeafPlannerKind>(), Ok(kind));
            let json = serde_json::to_string(&kind).unwrap();
            assert_eq!(json, format!("\"{kind}\""));
        }
        assert!("rrt".parse::<LeafPlannerKind>().is_err());
    }

    #[test]
    fn defaults_are_valid_and_round_trip() {
        let c = PlannerConfig::default();
        c.validate().unwrap();
        let text = serde_json::to_string(&c).unwrap();
        let back: PlannerConfig = serde_json::from_str(&text).unwrap();
        assert_eq!(c, back);
        let partial: PlannerConfig = serde_json::from_str(r#"{"goal_bias": 0.2}"#).unwrap();
        assert_eq!(partial.goal_bias, 0.2);
        assert_eq!(partial.delta, 0.05);
        assert!(serde_json::from_str::<PlannerConfig>(r#"{"goal_bais": 0.2}"#).is_err());
    }

    #[test]
    fn leaf_planner_names() {
        assert_eq!(PlannerConfig::default().leaf_planner, LeafPlannerKind::Prm);
        for (name, kind) in [
            ("prm", LeafPlannerKind::Prm),
            ("rrt-connect", LeafPlannerKind::RrtConnect),
        ] {
            let text = format!(r#"{{"leaf_planner": "{name}"}}"#);
            let c: PlannerConfig = serde_json::from_str(&text).unwrap();
            assert_eq!(c.leaf_planner, kind);
            assert_eq!(
                serde_json::to_string(&kind).unwrap(),
                format!(r#""{name}""#)
            );
        }
        assert!(serde_json::from_str::<PlannerConfig>(r#"{"leaf_planner": "rrt"}"#).is_err());
    }

    #[test]
    fn each_bad_field_is_named() {
        type Mutation = fn(&mut PlannerConfig);
        let cases: Vec<(Mutation, &str)> = vec![
            (|c| c.goal_bias = 1.5, "goal_bias"),
            (|c| c.goal_bias = f64::NAN, "goal_bias"),
            (|c| c.max_iterations = 0, "max_iterations"),
            (|c| c.time_limit_s = Some(-1.0), "time_limit_s"),
            (|c| c.transition_attempts = 0, "transition_attempts"),
            (|c| c.delta = 0.0, "delta"),
            (|c| c.lambda = 1.0, "lambda"),
            (|c| c.tolerance = f64::INFINITY, "tolerance"),
            (|c| c.weights.success_penalty = -3.0, "weights"),
            (|c| c.delta = 5e-324, "geodesic"),
            (|c| c.cells_per_dim = Some(0), "cells_per_dim"),
            (|c| c.roadmap_neighbours = 0, "roadmap_neighbours"),
            (|c| c.roadmap_max_edge = Some(-1.0), "roadmap_max_edge"),
            (
                |c| c.transition_node_probability = 2.0,
                "transition_node_probability",
            ),
            (|c| c.transition_damping = -1.0, "transition_damping"),
            (|c| c.transition_damping = f64::NAN, "transition_damping"),
            (|c| c.transition_max_step = Some(0.0), "transition_max_step"),
        ];
        for (mutate, field) in cases {
            let mut c = PlannerConfig::default();
            mutate(&mut c);
            let e = c.validate().unwrap_err();
            // An unusable geodesic is reported where its step is set.
            let named = if field == "geodesic" { "delta" } else { field };
            assert_eq!(e.field(), named);
            let e = e.to_string();
            assert!(e.contains(field), "{e} should name {field}");
        }
    }
}
