//! Criterion micro-benchmarks of the hot paths of leadplan, one group per layer.
//!
//! Run with `cargo bench -p leadplan-bench --bench micro`.

use criterion::{Criterion, criterion_group, criterion_main};

mod projection {
    //! Projection and Newton-step benchmarks (constraint-manifold).
    use constraint_manifold::example_constraints::{ChainTarget, PlanarChain, Sphere};
    use constraint_manifold::{Projector, StepMethod, minimum_norm_step};
    use criterion::Criterion;
    use std::hint::black_box;

    /// A well-conditioned k x n Jacobian (a diagonally dominant deterministic pattern, full
    /// row rank) and a residual, for timing one linear-algebra step on the fast path.
    fn system(k: usize, n: usize) -> (Vec<f64>, Vec<f64>) {
        let jac = (0..k * n)
            .map(|idx| {
                let (i, j) = (idx / n, idx % n);
                let base = ((i * 7 + j * 3) as f64).sin() * 0.5;
                if i == j { base + 2.0 } else { base }
            })
            .collect();
        let f = (0..k).map(|i| 0.01 * (i as f64 + 1.0)).collect();
        (jac, f)
    }

    pub fn bench(c: &mut Criterion) {
        let mut g = c.benchmark_group("projection");
        for (k, n) in [(2, 9), (6, 15)] {
            let (jac, f) = system(k, n);
            let mut step = vec![0.0; n];
            assert_eq!(
                minimum_norm_step(k, n, &jac, &f, &mut step),
                StepMethod::Cholesky,
                "the benchmark system must take the fast path"
            );
            g.bench_function(format!("newton_step_{k}x{n}"), |b| {
                b.iter(|| {
                    minimum_norm_step(k, n, black_box(&jac), black_box(&f), &mut step);
                    black_box(&step);
                })
            });
        }
        let sphere = Sphere::unit(3);
        let mut p = Projector::default();
        g.bench_function("project_sphere", |b| {
            b.iter(|| {
                let mut q = black_box([0.3, 1.6, -0.4]);
                p.project(&sphere, &mut q).expect("projects");
                black_box(q)
            })
        });
        let chain = PlanarChain::new(9, 0.15, ChainTarget::AtPoint(0.6, 0.4)).expect("valid");
        g.bench_function("project_9d_2_constraints", |b| {
            b.iter(|| {
                let mut q = black_box([0.3, -0.2, 0.5, 0.1, -0.4, 0.2, 0.3, -0.1, 0.2]);
                p.project(&chain, &mut q).expect("projects");
                black_box(q)
            })
        });
        g.finish();
    }
}

mod geodesic {
    //! One discrete-geodesic step and nearest-neighbour queries (single-mode-planner).
    use constraint_manifold::Projector;
    use criterion::Criterion;
    use rand::{Rng, SeedableRng};
    use single_mode_planner::{
        AlwaysValid, Geodesic, GeodesicConfig, KdTree, LeafContext, WalkEnd, WorkCounters, parity,
    };
    use std::hint::black_box;

    pub fn bench(c: &mut Criterion) {
        let mut g = c.benchmark_group("geodesic");
        let sphere = parity::sphere();
        let mut p = Projector::default();
        let mut walker = Geodesic::new(GeodesicConfig::default()).expect("valid config");
        let mut out = Vec::with_capacity(64);
        let mut work = WorkCounters::default();
        // One step: a walk limited to one delta (projection, bounds, checks, midpoint).
        let (a, b) = ([1.0, 0.0, 0.0], [0.0, 0.6, 0.8]);
        g.bench_function("one_step_sphere_walls", |bch| {
            bch.iter(|| {
                out.clear();
                let w = walker.walk(
                    &mut sphere.context(&mut p),
                    black_box(&a),
                    black_box(&b),
                    1e-9,
                    &mut out,
                    &mut work,
                );
                debug_assert_eq!(w.end, WalkEnd::LengthLimit);
                black_box(w)
            })
        });
        let chain = parity::chain(5).expect("valid chain");
        let ca = chain.start.clone();
        let cb = chain.goal.clone();
        g.bench_function("one_step_chain5", |bch| {
            bch.iter(|| {
                out.clear();
                black_box(walker.walk(
                    &mut chain.context(&mut p),
                    black_box(&ca),
                    black_box(&cb),
                    1e-9,
                    &mut out,
                    &mut work,
                ))
            })
        });
        g.bench_function("full_walk_sphere_quarter_circle", |bch| {
            bch.iter(|| {
                out.clear();
                black_box(walker.walk(
                    &mut LeafContext::new(&sphere.constraint, &AlwaysValid, &sphere.space, &mut p),
                    black_box(&a),
                    black_box(&b),
                    f64::INFINITY,
                    &mut out,
                    &mut work,
                ))
            })
        });
        g.finish();

        let mut g = c.benchmark_group("nearest");
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        for (dim, n) in [(3, 10_000), (5, 10_000)] {
            let mut tree = KdTree::new(dim, None);
            let mut q = vec![0.0; dim];
            for _ in 0..n {
                q.iter_mut().for_each(|x| *x = rng.random_range(-1.0..1.0));
                tree.insert(&q);
            }
            let queries: Vec<Vec<f64>> = (0..256)
                .map(|_| (0..dim).map(|_| rng.random_range(-1.0..1.0)).collect())
                .collect();
            let mut i = 0;
            g.bench_function(format!("nearest_{dim}d_{n}"), |bch| {
                bch.iter(|| {
                    i = (i + 1) % queries.len();
                    black_box(tree.nearest(black_box(&queries[i])))
                })
            });
            let mut out = Vec::with_capacity(16);
            g.bench_function(format!("k10_nearest_{dim}d_{n}"), |bch| {
                bch.iter(|| {
                    i = (i + 1) % queries.len();
                    tree.k_nearest(black_box(&queries[i]), 10, &mut out);
                    black_box(&out);
                })
            });
        }
        g.finish();
    }
}

mod roadmap {
    //! The PRM's roadmap (single-mode-planner): a query answered from a grown roadmap (two
    //! nearest-neighbour lookups, the component check and A* with the path read back), and
    //! a fresh PRM query on OMPL's sphere.
    use constraint_manifold::{Projector, sample_on_manifold};
    use criterion::Criterion;
    use rand::SeedableRng;
    use single_mode_planner::{Budget, Prm, PrmConfig, SingleModePlanner, StateValidity, parity};
    use std::hint::black_box;

    pub fn bench(c: &mut Criterion) {
        let mut g = c.benchmark_group("roadmap");
        let p = parity::sphere();
        let mut projector = Projector::default();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        // A roadmap with cycles, grown by queries between random valid points.
        let config = PrmConfig {
            connect_within_component: true,
            ..PrmConfig::default()
        };
        let mut prm = Prm::new(config).expect("valid config");
        let mut ends = vec![p.start.clone(), p.goal.clone()];
        let mut q = vec![0.0; 3];
        while ends.len() < 40 {
            let bounds = p.space.bounds();
            if sample_on_manifold(&p.constraint, &mut projector, bounds, &mut rng, 10, &mut q)
                .is_ok()
                && p.validity.is_valid(&q)
            {
                ends.push(q.clone());
            }
        }
        let mut leaf = p.context(&mut projector);
        for pair in ends.chunks(2) {
            prm.plan(&mut leaf, &pair[0], &pair[1], &Budget::default(), &mut rng)
                .expect("the sphere is connected");
        }
        g.bench_function("query_from_grown_roadmap_sphere", |b| {
            b.iter(|| {
                let path = prm
                    .plan(&mut leaf, &p.start, &p.goal, &Budget::default(), &mut rng)
                    .expect("answered from the roadmap");
                debug_assert_eq!(path.stats.samples, 0);
                black_box(path.states.len())
            })
        });
        g.bench_function("fresh_prm_query_sphere", |b| {
            b.iter(|| {
                let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
                let mut fresh = Prm::new(PrmConfig::default()).expect("valid config");
                let path = fresh
                    .plan(&mut leaf, &p.start, &p.goal, &Budget::default(), &mut rng)
                    .expect("solves");
                black_box(path.states.len())
            })
        });
        g.finish();
    }
}

mod multimodal {
    //! The multi-modal layers on the monkey of `long-monkey-12`: the Jacobian of a leaf
    //! constraint, one transition-sampling attempt, a lead query per strategy, and one
    //! planner iteration (timed as a whole solve capped at `max_iterations: 1`, so it
    //! includes setting up the run: fresh tree, weights and roadmaps).
    use constraint_manifold::{Constraint, Intersection, Projector};
    use criterion::Criterion;
    use lead_planner::{LeadQuery, Target, build_strategy};
    use multimodal_planner::{
        Mode, MultiModalProblem, Planner, PlannerConfig, StrategyKind, coparameter_of, leaf_of,
    };
    use rand::{Rng, SeedableRng};
    use std::hint::black_box;

    pub fn bench(c: &mut Criterion) {
        let scene = match domains::load_scene("long-monkey-12") {
            Ok(s) => s,
            Err(e) => {
                eprintln!("multimodal benches skipped: long-monkey-12 does not load: {e}");
                return;
            }
        };
        let config = PlannerConfig::default();
        let Ok(planner) = Planner::new(&scene, config.clone(), StrategyKind::Augmented) else {
            eprintln!("multimodal benches skipped: long-monkey-12 is refused by the planner");
            return;
        };
        let graph = planner.graph();
        let start = scene.start_configuration().to_vec();
        let start_mode = scene.start_mode().clone();
        let Some(leaf) = leaf_of(&scene, &start_mode) else {
            return;
        };
        let mut g = c.benchmark_group("multimodal");

        let mut jac = vec![0.0; leaf.codim() * leaf.ambient_dim()];
        g.bench_function("jacobian_monkey_leaf", |b| {
            b.iter(|| {
                leaf.jacobian(black_box(&start), &mut jac);
                black_box(&jac);
            })
        });

        // One attempt of transition sampling (DESIGN 3.3) from the start into its first
        // neighbour family: draw theta, seed near the start, project onto both leaves,
        // check bounds and validity in both modes; as the planner does per attempt.
        let next = graph
            .edges()
            .find(|(_, a, _)| *a == start_mode.family)
            .map(|(_, _, b)| b);
        if let Some(next) = next {
            let bounds = scene.bounds();
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
            let mut projector = Projector::default();
            let mut q = vec![0.0; bounds.dim()];
            let d = graph.family(next).map(|f| f.dim()).unwrap_or(0);
            g.bench_function("transition_sample_attempt", |b| {
                b.iter(|| {
                    let theta: Vec<f64> = (0..d).map(|_| rng.random::<f64>()).collect();
                    let target = Mode::new(next, theta);
                    let Some(to_leaf) = leaf_of(&scene, &target) else {
                        return false;
                    };
                    let Ok(both) = Intersection::new(vec![leaf.as_ref(), to_leaf.as_ref()]) else {
                        return false;
                    };
                    bounds.sample_near(&mut rng, &start, 1.0, &mut q);
                    if projector.project(&both, &mut q).is_err() || !bounds.wrap_into(&mut q) {
                        return false;
                    }
                    let mode = Mode::new(next, coparameter_of(&scene, next, &q));
                    black_box(scene.is_valid(&q, &start_mode) && scene.is_valid(&q, &mode))
                })
            });
        }

        // A lead from the start mode to the goal, per strategy (fresh weights).
        let goal = scene.goal().clone();
        let goal_theta: Vec<f64> = goal
            .theta_lower
            .iter()
            .zip(&goal.theta_upper)
            .map(|(l, u)| 0.5 * (l + u))
            .collect();
        for kind in StrategyKind::ALL {
            let Ok(strategy) = build_strategy(kind, graph, config.weights) else {
                continue;
            };
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
            g.bench_function(format!("lead_query_{kind}"), |b| {
                b.iter(|| {
                    black_box(strategy.lead(
                        graph,
                        LeadQuery::new(
                            start_mode.family,
                            &start_mode.theta,
                            goal.family,
                            Target::Theta(&goal_theta),
                        ),
                        &mut rng,
                    ))
                })
            });
        }

        // One planner iteration: a solve capped at one iteration on a fixed seed.
        for kind in [StrategyKind::Dijkstra, StrategyKind::Augmented] {
            let one = PlannerConfig {
                max_iterations: 1,
                ..config.clone()
            };
            let Ok(p) = Planner::new(&scene, one, kind) else {
                continue;
            };
            g.bench_function(format!("solve_capped_at_1_iteration_{kind}"), |b| {
                b.iter(|| black_box(p.solve(black_box(11)).stats.iterations))
            });
        }
        g.finish();
    }
}

mod collision {
    //! One validity check of the 9-DOF monkey among 50 obstacles (domains): the target is
    //! at most 1 us. The scene is simple-monkey with 49 extra obstacles on a grid.
    use criterion::Criterion;
    use multimodal_planner::MultiModalProblem;
    use rand::SeedableRng;
    use std::hint::black_box;

    /// simple-monkey plus 49 obstacles (boxes and balls) spread over the scene, clear of
    /// the start: 50 obstacles in all.
    pub fn fifty_obstacle_monkey() -> domains::Scene {
        let mut text = domains::shipped_scene_text("simple-monkey")
            .expect("shipped")
            .to_string();
        let mut added = 0;
        'grid: for i in 0..12 {
            for j in 0..12 {
                let (x, y) = (-2.4 + 0.45 * i as f64, -2.4 + 0.5 * j as f64);
                let near_start = (x - 0.0f64).hypot(y + 0.5) < 1.7;
                let near_ledge = (x + 0.75f64).abs() < 0.6 && (y - 2.15f64).abs() < 0.7;
                if near_start || near_ledge || (i + j) % 2 == 1 {
                    continue;
                }
                text.push_str(&if added % 2 == 0 {
                    format!(
                        "\n[[obstacle]]\ntype = \"cuboid\"\ncenter = [{x}, {y}]\nhalf_extents = [0.08, 0.06]\nangle = {}\n",
                        0.3 * added as f64
                    )
                } else {
                    format!("\n[[obstacle]]\ntype = \"ball\"\ncenter = [{x}, {y}]\nradius = 0.07\n")
                });
                added += 1;
                if added == 49 {
                    break 'grid;
                }
            }
        }
        domains::parse_scene(&text, "fifty-obstacles.toml").expect("bench scene loads")
    }

    pub fn bench(c: &mut Criterion) {
        let scene = fifty_obstacle_monkey();
        assert_eq!(scene.obstacles().len(), 50);
        let mode = scene.start_mode().clone();
        let start = scene.start_configuration().to_vec();
        assert!(scene.is_valid(&start, &mode));
        // Valid configurations near the start (a valid check runs every test to the end).
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let mut valid = Vec::new();
        let mut q = start.clone();
        while valid.len() < 64 {
            scene.bounds().sample_near(&mut rng, &start, 0.4, &mut q);
            if scene.is_valid(&q, &mode) {
                valid.push(q.clone());
            }
        }
        let mut random = Vec::new();
        while random.len() < 64 {
            scene.bounds().sample_uniform(&mut rng, &mut q);
            random.push(q.clone());
        }
        let mut g = c.benchmark_group("collision");
        g.bench_function("monkey_50_obstacles_start", |b| {
            b.iter(|| black_box(scene.is_valid(black_box(&start), &mode)))
        });
        let mut i = 0;
        g.bench_function("monkey_50_obstacles_valid", |b| {
            b.iter(|| {
                i = (i + 1) % valid.len();
                black_box(scene.is_valid(black_box(&valid[i]), &mode))
            })
        });
        let mut k = 0;
        g.bench_function("monkey_50_obstacles_uniform", |b| {
            b.iter(|| {
                k = (k + 1) % random.len();
                black_box(scene.is_valid(black_box(&random[k]), &mode))
            })
        });
        g.finish();
    }
}

fn all(c: &mut Criterion) {
    projection::bench(c);
    geodesic::bench(c);
    roadmap::bench(c);
    multimodal::bench(c);
    collision::bench(c);
}

criterion_group!(micro, all);
criterion_main!(micro);
