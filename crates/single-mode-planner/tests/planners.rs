//! Integration tests of the planners on OMPL's parity problems: they solve with fixed seeds,
//! paths pass `check_path` in path order (and reversed), a seed gives the same path bit for
//! bit, the PRM grows one roadmap across queries, and bad queries are typed failures.

use constraint_manifold::{Constraint, Projector, sample_on_manifold};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use single_mode_planner::parity::{self, ParityProblem};
use single_mode_planner::{
    Budget, Endpoint, EndpointFault, LeafContext, PathCheck, PlanFailure, PlanStats, Prm,
    PrmConfig, RrtConnect, RrtConnectConfig, SingleModePath, SingleModePlanner, StateValidity,
    check_path,
};

/// One query of `planner` on `p` from `start` to `goal` with the default budget.
fn query<C, V>(
    planner: &mut impl SingleModePlanner<C, V>,
    p: &ParityProblem<C, V>,
    projector: &mut Projector,
    (start, goal): (&[f64], &[f64]),
    rng: &mut ChaCha8Rng,
) -> Result<SingleModePath, PlanFailure>
where
    C: Constraint,
    V: StateValidity,
{
    planner.plan(
        &mut p.context(projector),
        start,
        goal,
        &Budget::default(),
        rng,
    )
}

/// One seeded query of `planner` on `p` from its start to its goal.
fn solve<C, V>(
    mut planner: impl SingleModePlanner<C, V>,
    p: &ParityProblem<C, V>,
    seed: u64,
) -> SingleModePath
where
    C: Constraint,
    V: StateValidity,
{
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let ends = (p.start.as_slice(), p.goal.as_slice());
    query(&mut planner, p, &mut Projector::default(), ends, &mut rng).unwrap()
}

fn rrt<C: Constraint, V: StateValidity>(p: &ParityProblem<C, V>, seed: u64) -> SingleModePath {
    solve(
        RrtConnect::new(RrtConnectConfig::default()).unwrap(),
        p,
        seed,
    )
}

fn prm<C: Constraint, V: StateValidity>(p: &ParityProblem<C, V>, seed: u64) -> SingleModePath {
    solve(Prm::new(PrmConfig::default()).unwrap(), p, seed)
}

fn assert_good<C: Constraint, V: StateValidity>(p: &ParityProblem<C, V>, path: &SingleModePath) {
    assert_eq!(path.states.first(), Some(&p.start));
    assert_eq!(path.states.last(), Some(&p.goal));
    let check = PathCheck::default();
    assert_eq!(
        check_path(&p.constraint, &p.validity, &p.space, &check, &path.states),
        Ok(())
    );
    let back: Vec<_> = path.states.iter().rev().cloned().collect();
    assert_eq!(
        check_path(&p.constraint, &p.validity, &p.space, &check, &back),
        Ok(())
    );
    assert!(path.stats.projections > 0 && path.stats.geodesic_calls > 0);
}

#[test]
fn rrt_connect_and_prm_solve_sphere_and_chain() {
    let sphere = parity::sphere();
    let chain = parity::chain(5).unwrap();
    for seed in 0..5 {
        assert_good(&sphere, &rrt(&sphere, seed));
        assert_good(&sphere, &prm(&sphere, seed));
        assert_good(&chain, &rrt(&chain, seed));
        assert_good(&chain, &prm(&chain, seed));
    }
}

#[test]
fn longer_chains_solve() {
    let chain = parity::chain(8).unwrap();
    assert_good(&chain, &rrt(&chain, 1));
    assert_good(&chain, &prm(&chain, 1));
}

#[test]
fn same_seed_same_path_bit_for_bit() {
    let sphere = parity::sphere();
    let (a, b) = (rrt(&sphere, 7), rrt(&sphere, 7));
    assert_eq!(a.states, b.states);
    assert_eq!(a.stats, b.stats);
    let (a, b) = (prm(&sphere, 7), prm(&sphere, 7));
    assert_eq!(a.states, b.states);
    assert_eq!(a.stats, b.stats);
    assert_ne!(rrt(&sphere, 8).states, rrt(&sphere, 7).states);
}

#[test]
fn prm_second_query_grows_the_same_roadmap() {
    let p = parity::sphere();
    let mut planner = Prm::new(PrmConfig::default()).unwrap();
    let mut projector = Projector::default();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let (start, goal) = (p.start.as_slice(), p.goal.as_slice());
    let first = query(&mut planner, &p, &mut projector, (start, goal), &mut rng).unwrap();
    assert_good(&p, &first);
    let roadmap = planner.roadmap().unwrap();
    let nodes = roadmap.node_count();
    let edges = roadmap.edge_count();
    let old: Vec<Vec<f64>> = (0..nodes).map(|i| roadmap.node(i).to_vec()).collect();
    assert_eq!(first.stats.roadmap_nodes, nodes);

    // Same endpoints: answered from the roadmap, no sampling.
    let again = query(&mut planner, &p, &mut projector, (goal, start), &mut rng).unwrap();
    assert_eq!(again.stats.samples, 0);
    assert_eq!(planner.roadmap().unwrap().node_count(), nodes);

    // New endpoints on the leaf: inserted into the same roadmap, which grows.
    let bounds = p.space.bounds().clone();
    let mut new_ends = Vec::new();
    while new_ends.len() < 2 {
        let mut q = vec![0.0; 3];
        sample_on_manifold(&p.constraint, &mut projector, &bounds, &mut rng, 10, &mut q).unwrap();
        if p.validity.is_valid(&q) {
            new_ends.push(q);
        }
    }
    let ends = (new_ends[0].as_slice(), new_ends[1].as_slice());
    let third = query(&mut planner, &p, &mut projector, ends, &mut rng).unwrap();
    assert_eq!(third.states.first(), Some(&new_ends[0]));
    assert_eq!(third.states.last(), Some(&new_ends[1]));
    let roadmap = planner.roadmap().unwrap();
    assert!(roadmap.node_count() >= nodes + 2);
    assert!(roadmap.edge_count() > edges);
    for (i, q) in old.iter().enumerate() {
        assert_eq!(roadmap.node(i), q.as_slice(), "node {i} changed");
    }
    assert!(third.stats.samples < first.stats.samples.max(1) * 10);
    let total = planner.total_stats();
    assert_eq!(
        total.samples,
        first.stats.samples + again.stats.samples + third.stats.samples
    );
    let sum = |f: fn(&PlanStats) -> u64| f(&first.stats) + f(&again.stats) + f(&third.stats);
    assert_eq!(total.projections, sum(|s| s.projections));
    assert_eq!(total.newton_steps, sum(|s| s.newton_steps));
    assert_eq!(total.validity_checks, sum(|s| s.validity_checks));
    assert_eq!(total.geodesic_calls, sum(|s| s.geodesic_calls));
    assert_eq!(total.nn_queries, sum(|s| s.nn_queries));
    assert_eq!(total.roadmap_nodes, roadmap.node_count());
    assert_eq!(total.roadmap_edges, roadmap.edge_count());
}

#[test]
fn bad_queries_are_typed_failures() {
    let p = parity::sphere();
    let mut rrt_connect = RrtConnect::new(RrtConnectConfig::default()).unwrap();
    let mut prm = Prm::new(PrmConfig::default()).unwrap();
    let mut projector = Projector::default();
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let budget = Budget::default();
    let validity: &dyn StateValidity = &p.validity;
    // The failures of both planners, RRT-Connect first, for one query.
    let mut run = |start: &[f64], goal: &[f64], budget: &Budget| {
        let planners: [&mut dyn SingleModePlanner<_, dyn StateValidity>; 2] =
            [&mut rrt_connect, &mut prm];
        planners.map(|planner| {
            let mut context = LeafContext::new(&p.constraint, validity, &p.space, &mut projector);
            planner
                .plan(&mut context, start, goal, budget, &mut rng)
                .unwrap_err()
        })
    };
    for e in run(&[0.0, 0.0, 1.1], &p.goal, &budget) {
        assert!(matches!(
            e,
            PlanFailure::BadEndpoint {
                which: Endpoint::Start,
                fault: EndpointFault::OffManifold { .. }
            }
        ));
    }
    // (0, 1, 0): y > 0 in the middle wall, invalid.
    for e in run(&p.start, &[0.0, 1.0, 0.0], &budget) {
        assert_eq!(
            e,
            PlanFailure::BadEndpoint {
                which: Endpoint::Goal,
                fault: EndpointFault::Invalid
            }
        );
    }
    for e in run(&[0.0, 0.0], &p.goal, &budget) {
        assert!(matches!(e, PlanFailure::DimensionMismatch { .. }));
    }
    for e in run(&[f64::NAN, 0.0, 1.0], &p.goal, &budget) {
        assert!(matches!(
            e,
            PlanFailure::BadEndpoint {
                fault: EndpointFault::NonFinite,
                ..
            }
        ));
    }
    let tiny = Budget::samples(3);
    for e in run(&p.start, &p.goal, &tiny) {
        assert!(matches!(e, PlanFailure::BudgetExhausted { samples: 3, .. }));
    }
    let walks = Budget {
        max_extensions: Some(2),
        ..Budget::default()
    };
    for e in run(&p.start, &p.goal, &walks) {
        assert!(
            matches!(e, PlanFailure::BudgetExhausted { extensions, .. } if extensions >= 2),
            "{e:?}"
        );
    }
    assert!(
        Prm::new(PrmConfig {
            k: 0,
            ..PrmConfig::default()
        })
        .is_err()
    );
    assert!(
        RrtConnect::new(RrtConnectConfig {
            range: Some(-1.0),
            ..RrtConnectConfig::default()
        })
        .is_err()
    );
}

/// Both planners behind one `Box<dyn SingleModePlanner>` over `dyn` leaf types: the same
/// paths and work as the monomorphised calls, and both total_stats agree.
#[test]
fn planners_work_as_trait_objects() {
    let p = parity::sphere();
    let constraint: &dyn Constraint = &p.constraint;
    let validity: &dyn StateValidity = &p.validity;
    type DynPlanner = Box<dyn SingleModePlanner<dyn Constraint, dyn StateValidity>>;
    let planners: Vec<(DynPlanner, SingleModePath)> = vec![
        (
            Box::new(RrtConnect::new(RrtConnectConfig::default()).unwrap()),
            rrt(&p, 4),
        ),
        (
            Box::new(Prm::new(PrmConfig::default()).unwrap()),
            prm(&p, 4),
        ),
    ];
    for (mut planner, expected) in planners {
        let mut projector = Projector::default();
        let mut context = LeafContext::new(constraint, validity, &p.space, &mut projector);
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let path = planner
            .plan(
                &mut context,
                &p.start,
                &p.goal,
                &Budget::default(),
                &mut rng,
            )
            .unwrap();
        assert_eq!(path.states, expected.states);
        assert_eq!(path.stats, expected.stats);
        assert_eq!(planner.total_stats(), path.stats);
    }
}
