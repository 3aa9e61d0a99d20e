//! The shape check of a path the planner has already validated: what the simplifier's
//! passes index by (the start, every mode a family of the problem with a co-parameter of
//! its dimension in [0, 1], every configuration finite and of the problem's dimension), so
//! a planner's report of another problem is a typed error, never a panic, without walking
//! the validator's collision and motion checks a second time. The validator's own
//! [`Violation`]s are reported.

use crate::mode::MultiModalPath;
use crate::problem::MultiModalProblem;
use crate::validate::{PathLocation, ValidatorConfig, Violation, distance, malformed, mode_fault};

/// Checks the shape of `path` for `problem`; the first fault as the validator reports it.
pub(super) fn check_shape<P: MultiModalProblem + ?Sized>(
    problem: &P,
    path: &MultiModalPath,
    config: &ValidatorConfig,
) -> Result<(), Violation> {
    let first = path
        .segments
        .first()
        .ok_or(Violation::Empty { segment: 0 })?;
    let start_mode = problem.start_mode();
    if first.mode.family != start_mode.family || first.mode.theta != start_mode.theta {
        return Err(Violation::WrongStart {
            detail: "first mode differs from the start mode".into(),
        });
    }
    let n = problem.bounds().dim();
    for (s, seg) in path.segments.iter().enumerate() {
        if let Some(detail) = mode_fault(problem, &seg.mode) {
            return Err(Violation::BadMode { segment: s, detail });
        }
        if seg.configurations.is_empty() {
            return Err(Violation::Empty { segment: s });
        }
        for (i, q) in seg.configurations.iter().enumerate() {
            let at = PathLocation {
                segment: s,
                index: i,
            };
            if let Some(fault) = malformed(q, n, at) {
                return Err(fault);
            }
        }
    }
    let start = problem.start_configuration();
    let head = &first.configurations[0];
    if head.len() != start.len() || distance(problem, head, start) > config.endpoint_tolerance {
        return Err(Violation::WrongStart {
            detail: "first configuration differs from the start configuration".into(),
        });
    }
    Ok(())
}
