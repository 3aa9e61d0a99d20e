//! The cooperative stop: a raised [`StopFlag`] ends a solve as `SearchFailure::Stopped`
//! before more work, and a flag that is never raised changes nothing (same path, same
//! work counts), so seeds replay bit for bit with or without one.

mod common;

use multimodal_planner::{
    PlanReport, Planner, PlannerConfig, SearchFailure, StopFlag, StrategyKind,
};
use std::time::Duration;

/// The report with its wall-clock times zeroed: what must replay exactly.
fn deterministic(
    mut r: PlanReport,
) -> (
    Option<multimodal_planner::MultiModalPath>,
    multimodal_planner::SearchStats,
) {
    r.stats.lead_time = Duration::ZERO;
    r.stats.transition_time = Duration::ZERO;
    r.stats.single_mode_time = Duration::ZERO;
    r.stats.total_time = Duration::ZERO;
    (r.path().cloned(), r.stats)
}

#[test]
fn a_raised_flag_stops_before_the_first_iteration() {
    let p = common::lines();
    let stop = StopFlag::new();
    stop.stop();
    let planner = Planner::new(&p, PlannerConfig::default(), StrategyKind::Augmented)
        .expect("valid problem")
        .with_stop_flag(stop);
    let r = planner.solve(1);
    assert_eq!(r.failure(), Some(&SearchFailure::Stopped));
    assert!(!r.failure().is_some_and(SearchFailure::is_internal));
    assert_eq!(r.stats.iterations, 0);
}

#[test]
fn a_flag_never_raised_changes_nothing() {
    let p = common::lines();
    for kind in StrategyKind::ALL {
        let plain = Planner::new(&p, PlannerConfig::default(), kind).expect("valid problem");
        let watched = Planner::new(&p, PlannerConfig::default(), kind)
            .expect("valid problem")
            .with_stop_flag(StopFlag::new());
        for seed in 0..3 {
            let a = deterministic(plain.solve(seed));
            let b = deterministic(watched.solve(seed));
            assert!(a.0.is_some(), "{kind} seed {seed} solves");
            assert_eq!(a, b, "{kind} seed {seed}");
        }
    }
}
