//! Checks made before the first iteration, so that a bad start or an unreachable goal fails
//! at once with a clear error instead of after the time limit.

use crate::config::PlannerConfig;
use crate::leaf::coparameter_of;
use crate::mode::Mode;
use crate::problem::MultiModalProblem;
use crate::report::ProblemError;
use crate::validate::{self, family_name, mode_fault};

/// ||[F(q); pi(q) - theta]|| for a mode, or an error text when the mode is malformed.
fn leaf_residual<P: MultiModalProblem + ?Sized>(
    p: &P,
    mode: &Mode,
    q: &[f64],
) -> Result<f64, String> {
    match mode_fault(p, mode) {
        Some(fault) => Err(fault),
        None => Ok(validate::leaf_residual(p, mode, q)),
    }
}

fn check_configuration<P: MultiModalProblem + ?Sized>(p: &P, q: &[f64]) -> Result<(), String> {
    let n = p.bounds().dim();
    if q.len() != n {
        return Err(format!("has {} coordinates, the space has {n}", q.len()));
    }
    if let Some(i) = q.iter().position(|x| !x.is_finite()) {
        return Err(format!("coordinate {i} is not finite"));
    }
    if !p.bounds().contains(q) {
        return Err("is outside the bounds".into());
    }
    Ok(())
}

/// Checks start, goal and reachability of `problem` under `config`.
pub(crate) fn check_problem<P: MultiModalProblem + ?Sized>(
    problem: &P,
    config: &PlannerConfig,
) -> Result<(), ProblemError> {
    let tol = config.tolerance;
    let q0 = problem.start_configuration();
    let m0 = problem.start_mode();
    check_configuration(problem, q0).map_err(ProblemError::StartMalformed)?;
    let residual = leaf_residual(problem, m0, q0).map_err(ProblemError::StartMode)?;
    if residual > tol {
        return Err(ProblemError::StartOffLeaf {
            residual,
            tolerance: tol,
        });
    }
    if !problem.is_valid(q0, m0) {
        return Err(ProblemError::StartInvalid);
    }
    let goal = problem.goal();
    let gfam = problem
        .graph()
        .family(goal.family)
        .map_err(|e| ProblemError::Goal(e.to_string()))?;
    let d = gfam.dim();
    if goal.theta_lower.len() != d || goal.theta_upper.len() != d {
        return Err(ProblemError::Goal(format!(
            "co-parameter box has {} / {} entries, family {:?} has dimension {d}",
            goal.theta_lower.len(),
            goal.theta_upper.len(),
            gfam.name()
        )));
    }
    for (i, (l, u)) in goal.theta_lower.iter().zip(&goal.theta_upper).enumerate() {
        if !(0.0..=1.0).contains(l) || !(0.0..=1.0).contains(u) || l > u {
            return Err(ProblemError::Goal(format!(
                "co-parameter box [{l}, {u}] in dimension {i} is not an interval inside [0, 1]"
            )));
        }
    }
    if let Some(gq) = &goal.configuration {
        check_configuration(problem, gq)
            .map_err(|e| ProblemError::Goal(format!("goal configuration {e}")))?;
        let theta = coparameter_of(problem, goal.family, gq);
        if !goal.contains_theta(&theta) {
            return Err(ProblemError::Goal(format!(
                "goal configuration has co-parameter {theta:?}, outside the goal box"
            )));
        }
        let mode = Mode::new(goal.family, theta);
        let r = leaf_residual(problem, &mode, gq).map_err(ProblemError::Goal)?;
        if r > tol {
            return Err(ProblemError::Goal(format!(
                "goal configuration is off the goal family (residual {r:.3e})"
            )));
        }
        if !problem.is_valid(gq, &mode) {
            return Err(ProblemError::Goal(
                "goal configuration is invalid (in collision)".into(),
            ));
        }
    }
    let reachable = problem
        .graph()
        .is_reachable(m0.family, goal.family)
        .map_err(|e| ProblemError::StartMode(e.to_string()))?;
    if !reachable {
        return Err(ProblemError::GoalUnreachable {
            start: family_name(problem, m0.family),
            goal: family_name(problem, goal.family),
        });
    }
    Ok(())
}
