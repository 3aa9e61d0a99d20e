//! Experience kept between queries on the toy "lines" problem: a fresh experience replays
//! the plain solve bit for bit, a kept one grows its roadmaps and still gives valid plans,
//! another goal is answered on the same experience, and experience of another strategy or
//! settings is refused.

mod common;

use multimodal_planner::MultiModalProblem;
use multimodal_planner::{
    Goal, Planner, PlannerConfig, ProblemError, Query, StrategyKind, ValidatorConfig, WithQuery,
    validate,
};

fn config() -> PlannerConfig {
    PlannerConfig {
        time_limit_s: Some(20.0),
        ..PlannerConfig::default()
    }
}

#[test]
fn a_fresh_experience_replays_the_plain_solve() {
    let p = common::lines();
    let planner = Planner::new(&p, config(), StrategyKind::Augmented).unwrap();
    let plain = planner.solve(11);
    let mut experience = planner.experience().unwrap();
    let first = planner.solve_with_experience(11, &mut experience).unwrap();
    assert_eq!(plain.path(), first.path());
    assert_eq!(plain.stats.projections, first.stats.projections);
    assert_eq!(plain.stats.validity_checks, first.stats.validity_checks);
    assert_eq!(plain.weights, first.weights);
}

#[test]
fn kept_experience_grows_and_answers_another_goal() {
    let p = common::lines();
    let planner = Planner::new(&p, config(), StrategyKind::Augmented).unwrap();
    let mut experience = planner.experience().unwrap();
    let first = planner.solve_with_experience(1, &mut experience).unwrap();
    assert!(first.solved());
    let nodes = experience.roadmap_nodes();
    assert!(nodes > 0 && experience.roadmaps() > 0);
    // The same problem, another goal box of the goal family.
    let mut goal: Goal = p.goal().clone();
    goal.theta_lower = vec![0.6];
    goal.theta_upper = vec![0.7];
    let query = Query {
        start: None,
        goal: Some(goal),
    };
    let other = WithQuery::new(&p, &query);
    let planner2 = Planner::new(&other, config(), StrategyKind::Augmented).unwrap();
    let second = planner2.solve_with_experience(2, &mut experience).unwrap();
    let path = second.path().expect("solves the other goal");
    validate(&other, path, &ValidatorConfig::for_planner(&config())).unwrap();
    let end = path.segments.last().expect("segments").mode.theta[0];
    assert!((0.6..=0.7).contains(&end), "ends at theta {end}");
    assert_eq!(experience.queries(), 2);
    assert!(experience.roadmap_nodes() >= nodes);
}

#[test]
fn experience_of_another_strategy_or_settings_is_refused() {
    let p = common::lines();
    let augmented = Planner::new(&p, config(), StrategyKind::Augmented).unwrap();
    let dijkstra = Planner::new(&p, config(), StrategyKind::Dijkstra).unwrap();
    let mut experience = augmented.experience().unwrap();
    assert!(matches!(
        dijkstra.solve_with_experience(1, &mut experience),
        Err(ProblemError::Experience(_))
    ));
    let finer = PlannerConfig {
        delta: 0.02,
        ..config()
    };
    let other = Planner::new(&p, finer, StrategyKind::Augmented).unwrap();
    assert!(matches!(
        other.solve_with_experience(1, &mut experience),
        Err(ProblemError::Experience(_))
    ));
    let weights = experience.weights().unwrap().clone();
    assert!(matches!(
        dijkstra.experience_from_prior(weights),
        Err(ProblemError::Experience(_))
    ));
}
