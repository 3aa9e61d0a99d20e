//! Re-planning within a mode-change limit, for paths that mode shortcuts cannot bring down:
//! when cutting a regrasp needs every later leaf to change (a monkey that must swap the
//! hand it climbs with), no local shortcut helps. The planner itself then solves the
//! problem unrolled by mode changes ([`Layered`]), so any path it finds has at most the
//! limit. The limit is the target: the fewest mode changes the transition graph allows
//! from the start to the goal, d, plus max(1, [`replan_slack`](super::SimplifyConfig::replan_slack)
//! x d); when that finds nothing within half the iterations, halfway from it to the path's
//! mode changes with the rest. The search
//! is the Augmented strategy's (it learns which co-parameters lead on, which a limited
//! search needs most) with the planner's settings, its iterations counted against
//! [`replan_iterations`](super::SimplifyConfig::replan_iterations) and its validity checks
//! against [`replan_validity_checks`](super::SimplifyConfig::replan_validity_checks) (the
//! unrolled problem counts them and stops its planner when they are spent; the target
//! attempt may spend all of them), seeded from the simplifier's RNG: a seed replays it.
//! It plans on the simplifier's leaf planners, the solve's roadmaps when the simplifier was
//! given them (each unrolled family's leaves are its original's), so a leaf the solve
//! planned on is not sampled again from scratch.

use super::layered::Layered;
use super::work::Work;
use crate::mode::PathSegment;
use crate::planner::Planner;
use crate::problem::MultiModalProblem;
use lead_planner::StrategyKind;
use rand::Rng;

/// Re-plans `segments` (a path of `planner`'s problem) when they have more mode changes
/// than the target; whether a path with fewer was found (it replaces them).
pub(super) fn run<P: MultiModalProblem + ?Sized>(
    planner: &Planner<'_, P>,
    work: &mut Work<'_, P>,
    segments: &mut Vec<PathSegment>,
) -> bool {
    let config = work.config;
    if !config.replan {
        return false;
    }
    let problem = work.problem;
    let graph = planner.graph();
    let Some(Some(fewest)) = graph
        .edges_to(problem.goal().family)
        .get(problem.start_mode().family.index())
        .copied()
    else {
        return false;
    };
    let target = fewest + ((config.replan_slack * fewest as f64).floor() as usize).max(1);
    let mut changed = false;
    let mut limit = target;
    let mut left = config
        .replan_iterations
        .saturating_sub(work.counts.replan_iterations);
    let mut checks_left = config.replan_validity_checks;
    // Its budget is its own (iterations), not the local passes' projections.
    while limit < segments.len() - 1 && left > 0 && checks_left != Some(0) && !work.out_of_time() {
        work.counts.replans += 1;
        let seed = work.rng.random::<u64>();
        // The target may be out of reach (the graph's fewest ignore geometry): it gets half.
        let allowed = if limit == target {
            left.div_ceil(2)
        } else {
            left
        };
        let budget = Budget {
            iterations: allowed,
            validity_checks: checks_left,
            time_limit_s: work.remaining_s(),
        };
        let Some(found) = solve_within(planner, work, limit, budget, seed) else {
            break;
        };
        work.counts.replan_iterations += found.iterations;
        work.counts.replan_projections += found.projections;
        work.counts.replan_validity_checks += found.validity_checks;
        left = left.saturating_sub(found.iterations);
        checks_left = checks_left.map(|c| c.saturating_sub(found.validity_checks));
        match found.path {
            Some(path) if path.mode_changes() < segments.len() - 1 => {
                *segments = path.segments;
                changed = true;
                break;
            }
            _ if limit == target => limit = limit.midpoint(segments.len() - 1),
            _ => break,
        }
    }
    changed
}

/// What one re-plan may spend.
struct Budget {
    /// Tree-search iterations.
    iterations: u64,
    /// Validity checks, if limited.
    validity_checks: Option<u64>,
    /// The outer wall-clock limit, if any.
    time_limit_s: Option<f64>,
}

/// What one re-plan did.
struct Replanned {
    /// The path found (of the problem, not the unrolled one), if any.
    path: Option<crate::mode::MultiModalPath>,
    /// Iterations the search ran.
    iterations: u64,
    /// Projections it made.
    projections: u64,
    /// Validity checks it made.
    validity_checks: u64,
}

/// Solves `planner`'s problem again with at most `max_changes` mode changes within
/// `budget`, seeded with `seed`, on `work`'s leaf planners; `None` when the graph has no such path or the unrolled
/// problem cannot be planned on.
fn solve_within<P: MultiModalProblem + ?Sized>(
    planner: &Planner<'_, P>,
    work: &mut Work<'_, P>,
    max_changes: usize,
    budget: Budget,
    seed: u64,
) -> Option<Replanned> {
    let mut layered = Layered::new(planner.problem(), planner.graph(), max_changes)?;
    if let Some(checks) = budget.validity_checks {
        layered = layered.with_check_budget(checks);
    }
    let mut config = planner.config().clone();
    config.max_iterations = budget.iterations.max(1);
    config.cells_per_dim = None;
    if let Some(limit) = budget.time_limit_s {
        config.time_limit_s = Some(config.time_limit_s.map_or(limit, |t| t.min(limit)));
    }
    let inner = Planner::new(&layered, config, StrategyKind::Augmented)
        .ok()?
        .with_stop_flag(layered.stop_flag());
    let alias = layered.originals().to_vec();
    let report = work.on_aliased_leaves(alias, |leaves| inner.solve_on_leaves(seed, leaves));
    let (iterations, projections) = (report.stats.iterations, report.stats.projections);
    let path = report.into_path().map(|p| layered.original_path(p));
    Some(Replanned {
        path,
        iterations,
        projections,
        validity_checks: layered.checks(),
    })
}
