//! The independent plan validator (DESIGN §4). It evaluates the problem's own definitions
//! (family constraint, co-parameter map, validity, graph, goal) and shares no code path with
//! the planner's geodesic, projection or sampling, so a planner bug cannot hide behind it.

use crate::config::PlannerConfig;
use crate::mode::{Mode, MultiModalPath};
use crate::problem::MultiModalProblem;
use constraint_manifold::{Bounds, CoordinateKind, short_way};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// What the validator demands.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ValidatorConfig {
    /// Every configuration must satisfy its leaf with ||[F; pi - theta]|| <= tolerance
    /// (default 1e-4).
    pub tolerance: f64,
    /// Consecutive configurations at most this far apart in the problem's weighted distance
    /// (default lambda * delta = 0.1).
    pub max_step: f64,
    /// The straight segment between consecutive configurations is checked for validity at
    /// points spaced at most this far apart (default delta / 2 = 0.025).
    pub resolution: f64,
    /// The first configuration must equal the start, and the last the goal configuration
    /// when one is given, within this distance (default 1e-9).
    pub endpoint_tolerance: f64,
}

impl Default for ValidatorConfig {
    fn default() -> Self {
        Self::for_planner(&PlannerConfig::default())
    }
}

impl ValidatorConfig {
    /// The check that paths planned with `config` must pass.
    pub fn for_planner(config: &PlannerConfig) -> Self {
        Self {
            tolerance: config.tolerance,
            max_step: config.lambda * config.delta,
            resolution: config.delta / 2.0,
            endpoint_tolerance: 1e-9,
        }
    }
}

/// Where in a path a violation is: segment index and configuration index in the segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct PathLocation {
    /// Index of the segment.
    pub segment: usize,
    /// Index of the configuration within the segment.
    pub index: usize,
}

impl std::fmt::Display for PathLocation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "segment {}, configuration {}", self.segment, self.index)
    }
}

/// The first thing wrong with a multi-modal path.
#[derive(Debug, Clone, PartialEq, Error, Serialize, Deserialize)]
#[serde(tag = "violation", rename_all = "snake_case")]
pub enum Violation {
    /// The path has no segments, or a segment has no configurations.
    #[error("the path is empty (or segment {segment} has no configurations)")]
    Empty {
        /// The empty segment (0 for a path without segments).
        segment: usize,
    },
    /// A segment's mode names a family that the graph does not have, or its co-parameter
    /// has the wrong length or lies outside [0, 1]^d.
    #[error("segment {segment}: mode is not a leaf of the problem ({detail})")]
    BadMode {
        /// The segment.
        segment: usize,
        /// What is wrong.
        detail: String,
    },
    /// A configuration has the wrong length or a non-finite coordinate.
    #[error("{at}: configuration is malformed ({detail})")]
    Malformed {
        /// Where.
        at: PathLocation,
        /// What is wrong.
        detail: String,
    },
    /// The first configuration is not the start, or the first mode is not the start mode.
    #[error("the path does not begin at the start ({detail})")]
    WrongStart {
        /// What differs.
        detail: String,
    },
    /// A configuration is off its segment's leaf.
    #[error("{at}: off the leaf of its mode (residual {residual:.3e} > {tolerance:.1e})")]
    OffLeaf {
        /// Where.
        at: PathLocation,
        /// ||[F; pi - theta]||.
        residual: f64,
        /// The allowed residual.
        tolerance: f64,
    },
    /// A configuration is outside the bounds.
    #[error("{at}: out of bounds")]
    OutOfBounds {
        /// Where.
        at: PathLocation,
    },
    /// A configuration is invalid (in collision) in its mode.
    #[error("{at}: invalid (in collision) in its mode")]
    Invalid {
        /// Where.
        at: PathLocation,
    },
    /// Two consecutive configurations are too far apart.
    #[error("{at}: step of {length:.4} from the previous configuration exceeds {max:.4}")]
    Gap {
        /// Where (the later configuration).
        at: PathLocation,
        /// The distance.
        length: f64,
        /// The allowed maximum.
        max: f64,
    },
    /// The straight motion into a configuration is invalid somewhere.
    #[error("{at}: motion from the previous configuration is invalid at fraction {fraction:.3}")]
    MotionInvalid {
        /// Where (the later configuration).
        at: PathLocation,
        /// Fraction along the straight segment of the invalid point.
        fraction: f64,
    },
    /// Segment `segment` does not begin where segment `segment - 1` ended.
    #[error(
        "segment {segment} does not begin at the transition configuration that ends segment {previous}"
    )]
    Disconnected {
        /// The later segment.
        segment: usize,
        /// The earlier segment.
        previous: usize,
    },
    /// The transition configuration is not on the next leaf.
    #[error("transition into segment {segment} is off the next leaf (residual {residual:.3e})")]
    TransitionOffLeaf {
        /// The later segment.
        segment: usize,
        /// Residual on the next leaf.
        residual: f64,
    },
    /// A mode change that is not an edge of the transition graph.
    #[error(
        "segment {segment}: change from family {from:?} to {to:?} is not an edge of the transition graph"
    )]
    NotAnEdge {
        /// The later segment.
        segment: usize,
        /// Family name before.
        from: String,
        /// Family name after.
        to: String,
    },
    /// The path ends outside the goal.
    #[error("the path does not end in the goal ({detail})")]
    NotInGoal {
        /// What is wrong.
        detail: String,
    },
}

/// The family's name, for messages (its id when the graph does not know it).
pub(crate) fn family_name<P: MultiModalProblem + ?Sized>(
    p: &P,
    f: transition_graph::FamilyId,
) -> String {
    p.graph()
        .family(f)
        .map(|fam| fam.name().to_owned())
        .unwrap_or_else(|_| f.to_string())
}

/// The problem's weighted Euclidean distance, sqrt(sum w_i d_i^2) (weights 1 when the
/// problem gives none), with `d_i = a_i - b_i`, or for a continuous coordinate of the
/// bounds the angle between them on the circle: the metric of the validator's step check
/// and of path lengths.
pub(crate) fn distance<P: MultiModalProblem + ?Sized>(problem: &P, a: &[f64], b: &[f64]) -> f64 {
    let (bounds, weights) = (problem.bounds(), problem.distance_weights());
    let mut s = 0.0;
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        let w = weights.and_then(|w| w.get(i)).copied().unwrap_or(1.0);
        let d = step(bounds, i, *x, *y);
        s += w * d * d;
    }
    s.sqrt()
}

/// The signed change `b - a` of coordinate `i`: the short way round for a continuous one.
fn step(bounds: &Bounds, i: usize, a: f64, b: f64) -> f64 {
    if bounds.kind(i) == CoordinateKind::Continuous {
        short_way(a, b)
    } else {
        b - a
    }
}

/// The leaf residual ||[F(q); pi(q) - theta]||, computed from the problem's definitions
/// (NaN counts as infinite). The mode must be well formed (see [`mode_fault`]).
pub(crate) fn leaf_residual<P: MultiModalProblem + ?Sized>(p: &P, mode: &Mode, q: &[f64]) -> f64 {
    let fam = p.family_constraint(mode.family);
    let map = p.coparameter_map(mode.family);
    let mut f = vec![0.0; fam.codim()];
    fam.function(q, &mut f);
    let mut t = vec![0.0; map.codim()];
    map.function(q, &mut t);
    let sq: f64 = f.iter().map(|x| x * x).sum::<f64>()
        + t.iter()
            .zip(&mode.theta)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>();
    let r = sq.sqrt();
    if r.is_nan() { f64::INFINITY } else { r }
}

/// What is wrong with a mode: an unknown family, a co-parameter of the wrong length, or
/// one outside [0, 1]^d.
pub(crate) fn mode_fault<P: MultiModalProblem + ?Sized>(p: &P, mode: &Mode) -> Option<String> {
    let fam = match p.graph().family(mode.family) {
        Ok(f) => f,
        Err(e) => return Some(e.to_string()),
    };
    if mode.theta.len() != fam.dim() {
        return Some(format!(
            "co-parameter has {} entries, family {:?} has dimension {}",
            mode.theta.len(),
            fam.name(),
            fam.dim()
        ));
    }
    if mode.theta.iter().any(|t| !(0.0..=1.0).contains(t)) {
        return Some(format!("co-parameter {:?} is outside [0, 1]", mode.theta));
    }
    None
}

/// What is malformed in configuration `q` (at `at`) of a problem of dimension `n`: a
/// wrong count of coordinates or a non-finite one.
pub(crate) fn malformed(q: &[f64], n: usize, at: PathLocation) -> Option<Violation> {
    let detail = if q.len() != n {
        format!("{} coordinates, expected {n}", q.len())
    } else if q.iter().any(|x| !x.is_finite()) {
        "non-finite coordinate".into()
    } else {
        return None;
    };
    Some(Violation::Malformed { at, detail })
}

/// Whether `a` precedes `b` lexicographically: segment checks interpolate from the smaller
/// endpoint, so a motion and its reverse are checked at bit-identical points.
fn lexicographically_less(a: &[f64], b: &[f64]) -> bool {
    for (x, y) in a.iter().zip(b) {
        if x != y {
            return x < y;
        }
    }
    false
}

/// Checks a multi-modal path against `problem` and returns the first violation (DESIGN §4):
/// the path begins at the start in the start mode; every configuration of a segment is
/// finite, on its leaf within tolerance, in bounds and valid in its mode; consecutive
/// configurations are at most `max_step` apart (continuous angles measured on the circle)
/// and the straight motion between them (the short way round for those) is
/// valid at `resolution`; each segment begins at the configuration that ended the previous
/// one, which lies on both leaves; every family change is a graph edge; the last mode is
/// in the goal (and the last configuration is the goal configuration, when given).
pub fn validate<P: MultiModalProblem + ?Sized>(
    problem: &P,
    path: &MultiModalPath,
    config: &ValidatorConfig,
) -> Result<(), Violation> {
    let segments = &path.segments;
    let first = segments.first().ok_or(Violation::Empty { segment: 0 })?;
    let bounds = problem.bounds();
    let n = bounds.dim();
    let start = problem.start_configuration();
    let start_mode = problem.start_mode();
    if first.mode.family != start_mode.family || first.mode.theta != start_mode.theta {
        return Err(Violation::WrongStart {
            detail: "first mode differs from the start mode".into(),
        });
    }
    let mut point = vec![0.0; n];
    for (s, seg) in segments.iter().enumerate() {
        if let Some(detail) = mode_fault(problem, &seg.mode) {
            return Err(Violation::BadMode { segment: s, detail });
        }
        let Some(head) = seg.configurations.first() else {
            return Err(Violation::Empty { segment: s });
        };
        if s == 0 {
            if head.len() != start.len()
                || distance(problem, head, start) > config.endpoint_tolerance
            {
                return Err(Violation::WrongStart {
                    detail: "first configuration differs from the start configuration".into(),
                });
            }
        } else {
            let prev = &segments[s - 1];
            let tail = prev
                .configurations
                .last()
                .ok_or(Violation::Empty { segment: s - 1 })?;
            if tail != head {
                return Err(Violation::Disconnected {
                    segment: s,
                    previous: s - 1,
                });
            }
            if problem
                .graph()
                .edge(prev.mode.family, seg.mode.family)
                .is_none()
            {
                return Err(Violation::NotAnEdge {
                    segment: s,
                    from: family_name(problem, prev.mode.family),
                    to: family_name(problem, seg.mode.family),
                });
            }
            let residual = leaf_residual(problem, &seg.mode, head);
            if residual > config.tolerance {
                return Err(Violation::TransitionOffLeaf {
                    segment: s,
                    residual,
                });
            }
        }
        for (i, q) in seg.configurations.iter().enumerate() {
            let at = PathLocation {
                segment: s,
                index: i,
            };
            if let Some(fault) = malformed(q, n, at) {
                return Err(fault);
            }
            let residual = leaf_residual(problem, &seg.mode, q);
            if residual > config.tolerance {
                return Err(Violation::OffLeaf {
                    at,
                    residual,
                    tolerance: config.tolerance,
                });
            }
            if !bounds.contains(q) {
                return Err(Violation::OutOfBounds { at });
            }
            if !problem.is_valid(q, &seg.mode) {
                return Err(Violation::Invalid { at });
            }
            if i == 0 {
                continue;
            }
            let p = &seg.configurations[i - 1];
            let length = distance(problem, p, q);
            if length > config.max_step {
                return Err(Violation::Gap {
                    at,
                    length,
                    max: config.max_step,
                });
            }
            let pieces = (length / config.resolution).ceil().min(1e6) as usize;
            let reversed = lexicographically_less(q, p);
            let (from, to) = if reversed { (q, p) } else { (p, q) };
            for k in 1..pieces {
                let t = k as f64 / pieces as f64;
                for (i, ((o, a), b)) in point.iter_mut().zip(from).zip(to).enumerate() {
                    *o = a + t * step(bounds, i, *a, *b);
                }
                bounds.wrap_continuous(&mut point);
                if !problem.is_valid(&point, &seg.mode) {
                    let fraction = if reversed { 1.0 - t } else { t };
                    return Err(Violation::MotionInvalid { at, fraction });
                }
            }
        }
    }
    let last = segments.last().ok_or(Violation::Empty { segment: 0 })?;
    let goal = problem.goal();
    if last.mode.family != goal.family {
        return Err(Violation::NotInGoal {
            detail: format!(
                "last family is {:?}, the goal family is {:?}",
                family_name(problem, last.mode.family),
                family_name(problem, goal.family)
            ),
        });
    }
    if !goal.contains_theta(&last.mode.theta) {
        return Err(Violation::NotInGoal {
            detail: format!("co-parameter {:?} is outside the goal box", last.mode.theta),
        });
    }
    if let Some(gq) = &goal.configuration {
        let end = last.configurations.last().ok_or(Violation::Empty {
            segment: segments.len() - 1,
        })?;
        if end.len() != gq.len() || distance(problem, end, gq) > config.endpoint_tolerance {
            return Err(Violation::NotInGoal {
                detail: "last configuration is not the goal configuration".into(),
            });
        }
    }
    Ok(())
}
