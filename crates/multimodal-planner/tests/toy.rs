//! The planner on the toy "lines" problem: every strategy solves it with fixed seeds, every
//! path passes the validator, runs are reproducible, and a transition penalised many times
//! is still taken when it is the only way.

mod common;

use lead_planner::{Attempt, Augmented, LeadStrategy};
use multimodal_planner::{
    LeafPlannerKind, MultiModalProblem, Planner, PlannerConfig, ProblemError, StrategyKind,
    ValidatorConfig, validate,
};
use transition_graph::Outcome;

fn config() -> PlannerConfig {
    PlannerConfig {
        time_limit_s: Some(20.0),
        max_iterations: 20_000,
        ..PlannerConfig::default()
    }
}

#[test]
fn every_strategy_solves_and_paths_validate() {
    let p = common::lines();
    for kind in StrategyKind::ALL {
        let planner = Planner::new(&p, config(), kind).unwrap();
        for seed in 0..5 {
            let r = planner.solve(seed);
            let path = r
                .path()
                .unwrap_or_else(|| panic!("{kind} seed {seed}: {:?}", r.failure()));
            validate(&p, path, &ValidatorConfig::for_planner(&config())).unwrap();
            assert!(
                path.mode_changes() >= 3,
                "the wall forces three mode changes"
            );
            assert_eq!(r.stats.mode_changes, path.mode_changes() as u64);
            assert!(r.stats.tree_nodes >= 4);
            assert!(r.stats.projections > 0 && r.stats.validity_checks > 0);
            // Every intermediate transition crosses the wall's top or stays clear of it.
            for seg in &path.segments {
                for q in &seg.configurations {
                    assert!(!p.in_wall(q));
                }
            }
        }
    }
}

#[test]
fn rrt_connect_leaf_planner_solves_and_paths_validate() {
    let p = common::lines();
    let config = PlannerConfig {
        leaf_planner: LeafPlannerKind::RrtConnect,
        ..config()
    };
    let planner = Planner::new(&p, config.clone(), StrategyKind::Augmented).unwrap();
    for seed in 0..5 {
        let r = planner.solve(seed);
        let path = r
            .path()
            .unwrap_or_else(|| panic!("rrt-connect seed {seed}: {:?}", r.failure()));
        validate(&p, path, &ValidatorConfig::for_planner(&config)).unwrap();
        assert!(path.mode_changes() >= 3);
        assert!(r.stats.single_mode_succeeded > 0);
        assert_eq!(planner.solve(seed).path(), r.path(), "seed {seed} replays");
    }
}

#[test]
fn same_seed_same_run_different_seed_different_run() {
    let p = common::lines();
    let planner = Planner::new(&p, config(), StrategyKind::Augmented).unwrap();
    let a = planner.solve(42);
    let b = planner.solve(42);
    let c = planner.solve(43);
    assert_eq!(a.path(), b.path());
    let strip = |s: &multimodal_planner::SearchStats| {
        let mut s = s.clone();
        s.lead_time = Default::default();
        s.transition_time = Default::default();
        s.single_mode_time = Default::default();
        s.total_time = Default::default();
        s
    };
    assert_eq!(strip(&a.stats), strip(&b.stats));
    assert_ne!(a.path(), c.path());
}

#[test]
fn a_transition_that_failed_many_times_is_still_taken() {
    // Without the wall the direct route H(0.1) -> V(goal) is one transition. Penalise every
    // V cell heavily from the start's H cell: the lead must still come back to it.
    let mut p = common::lines();
    p.wall = false;
    let planner = Planner::new(&p, config(), StrategyKind::Augmented).unwrap();
    let graph = planner.graph();
    let mut strategy = Augmented::new(graph, config().weights).unwrap();
    for _ in 0..200 {
        for cell in 0..10 {
            strategy
                .record(
                    graph,
                    Attempt::new(
                        p.h,
                        &[0.1],
                        p.v,
                        Some(transition_graph::CellIndex(cell)),
                        Outcome::NoTransition,
                    ),
                )
                .unwrap();
        }
    }
    let r = planner.solve_with(7, &mut strategy);
    let path = r.into_path().expect("still solves");
    validate(&p, &path, &ValidatorConfig::default()).unwrap();
}

#[test]
fn bad_start_and_unreachable_goal_fail_before_search() {
    let mut p = common::lines();
    p.task.start.configuration = vec![0.5, 0.5];
    p.task.start.mode.theta = vec![0.5];
    assert!(matches!(
        Planner::new(&p, config(), StrategyKind::Uniform),
        Err(ProblemError::StartInvalid)
    ));
    let mut p = common::lines();
    p.task.start.mode.theta = vec![0.3];
    assert!(matches!(
        Planner::new(&p, config(), StrategyKind::Uniform),
        Err(ProblemError::StartOffLeaf { .. })
    ));
    let mut p = common::lines();
    p.task.start.configuration = vec![0.1, 1.5];
    assert!(matches!(
        Planner::new(&p, config(), StrategyKind::Uniform),
        Err(ProblemError::StartMalformed(_))
    ));
    let mut p = common::lines();
    p.task.goal.theta_lower = vec![0.9];
    p.task.goal.theta_upper = vec![0.8];
    assert!(matches!(
        Planner::new(&p, config(), StrategyKind::Uniform),
        Err(ProblemError::Goal(_))
    ));
    // A graph without the edge V <- H: the goal family is unreachable.
    let mut p = common::lines();
    let mut g = transition_graph::TransitionGraph::new();
    p.h = g.add_family("H", 1).unwrap();
    p.v = g.add_family("V", 1).unwrap();
    g.add_edge(p.v, p.h).unwrap();
    p.graph = g;
    let e = Planner::new(&p, config(), StrategyKind::Dijkstra)
        .err()
        .unwrap();
    assert!(matches!(e, ProblemError::GoalUnreachable { .. }), "{e}");
    assert!(e.to_string().contains("\"V\""));
    assert_eq!(p.name(), "lines");
}

#[test]
fn iteration_budget_is_reported() {
    let p = common::lines();
    let cfg = PlannerConfig {
        max_iterations: 1,
        ..config()
    };
    let r = Planner::new(&p, cfg, StrategyKind::Uniform)
        .unwrap()
        .solve(0);
    assert!(!r.solved());
    assert_eq!(
        r.failure(),
        Some(&multimodal_planner::SearchFailure::IterationBudget { iterations: 1 })
    );
    assert_eq!(r.stats.iterations, 1);
}

#[test]
fn a_goal_configuration_is_reached_exactly() {
    let mut p = common::lines();
    p.task.goal.configuration = Some(vec![0.9, 0.8]);
    for kind in StrategyKind::ALL {
        let planner = Planner::new(&p, config(), kind).unwrap();
        let r = planner.solve(11);
        let path = r
            .path()
            .cloned()
            .unwrap_or_else(|| panic!("{kind}: {:?}", r.failure()));
        let end = path.segments.last().unwrap();
        assert_eq!(end.configurations.last().unwrap(), &vec![0.9, 0.8]);
        assert_eq!(
            end.mode.theta,
            vec![0.9],
            "the goal leaf is the goal configuration's"
        );
        validate(&p, &path, &ValidatorConfig::for_planner(&config())).unwrap();
    }
    // A goal configuration off the goal family's box is refused before search.
    p.task.goal.configuration = Some(vec![0.5, 0.8]);
    assert!(matches!(
        Planner::new(&p, config(), StrategyKind::Augmented),
        Err(ProblemError::Goal(_))
    ));
}

#[test]
fn cells_can_be_overridden() {
    let p = common::lines();
    let keep = Planner::new(&p, config(), StrategyKind::Augmented).unwrap();
    assert_eq!(keep.graph().family(p.h).unwrap().cell_count(), 10);
    let cfg = PlannerConfig {
        cells_per_dim: Some(4),
        ..config()
    };
    let four = Planner::new(&p, cfg, StrategyKind::Augmented).unwrap();
    assert_eq!(four.graph().family(p.v).unwrap().cell_count(), 4);
    assert_eq!(four.graph().edge_count(), p.graph.edge_count());
    assert!(four.solve(1).solved());
}
