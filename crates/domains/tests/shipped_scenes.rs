//! Every shipped scene loads; its start is valid, in bounds and on its leaf; the goal family
//! is reachable in the graph and no nearer than the file's stated lower bound allows; and
//! every family's constraint and co-parameter map has a correct analytic Jacobian.

use constraint_manifold::{Projector, check_jacobian};
use domains::{Scene, load_scene, shipped_scenes};
use multimodal_planner::{MultiModalProblem, leaf_of};
use rand::{Rng, SeedableRng};
use std::collections::VecDeque;
use transition_graph::FamilyId;

fn all() -> Vec<Scene> {
    shipped_scenes()
        .iter()
        .map(|(name, _)| load_scene(name).unwrap_or_else(|e| panic!("{name}: {e}")))
        .collect()
}

/// Fewest edges from the start family to the goal family.
fn graph_distance(s: &Scene) -> Option<usize> {
    let g = s.graph();
    let mut dist = vec![usize::MAX; g.family_count()];
    let start = s.start_mode().family.index();
    dist[start] = 0;
    let mut queue = VecDeque::from([start]);
    while let Some(a) = queue.pop_front() {
        for b in g.out_neighbours(FamilyId(a as u32)).unwrap() {
            if dist[b.index()] == usize::MAX {
                dist[b.index()] = dist[a] + 1;
                queue.push_back(b.index());
            }
        }
    }
    let d = dist[s.goal().family.index()];
    (d != usize::MAX).then_some(d)
}

#[test]
fn every_shipped_scene_loads_with_a_valid_start_on_its_leaf() {
    for s in all() {
        let q = s.start_configuration();
        let mode = s.start_mode();
        assert!(s.bounds().contains(q), "{}", s.name());
        assert!(s.is_valid(q, mode), "{}", s.name());
        let leaf = leaf_of(&s, mode).unwrap();
        let mut p = Projector::default();
        assert!(p.residual_norm(&leaf, q) <= 1e-4, "{}", s.name());
        assert!(mode.theta.iter().all(|t| (0.0..=1.0).contains(t)));
        let d = graph_distance(&s).unwrap_or_else(|| panic!("{}: goal unreachable", s.name()));
        // The graph distance is a lower bound on transitions; the stated bound may be
        // higher (geometry), never lower than what the graph already forces.
        assert!(
            s.min_transitions() >= d,
            "{}: stated {} < graph distance {d}",
            s.name(),
            s.min_transitions()
        );
        assert!(!s.description().is_empty());
    }
}

#[test]
fn monkey_scenes_have_the_paper_structure() {
    for s in all().iter().filter(|s| s.name().contains("monkey")) {
        assert_eq!(s.dof(), 9, "{}", s.name());
        assert!(s.graph().family_by_name("Base_Goal").is_some());
        // Never an edge between two families of the same hand.
        for (_, a, b) in s.graph().edges() {
            let (na, nb) = (
                s.graph().family(a).unwrap().name().to_string(),
                s.graph().family(b).unwrap().name().to_string(),
            );
            let hand = |n: &str| n.split('_').next().unwrap_or("").to_string();
            if nb != "Base_Goal" {
                assert_ne!(hand(&na), hand(&nb), "{}: {na} -> {nb}", s.name());
            }
        }
    }
    let long: Vec<(usize, usize)> = all()
        .iter()
        .filter(|s| s.name().starts_with("long-monkey"))
        .map(|s| (s.min_transitions(), graph_distance(s).unwrap()))
        .collect();
    assert_eq!(long, vec![(7, 7), (10, 10), (13, 13)]);
    let tall = load_scene("tall-handoff").unwrap();
    assert_eq!(tall.graph().family_count(), 7);
}

#[test]
fn every_family_has_correct_jacobians_and_coparameters_in_range_on_leaves() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    for s in all() {
        let b = s.bounds();
        let n = s.dof();
        let mut q = vec![0.0; n];
        for f in 0..s.graph().family_count() {
            let id = FamilyId(f as u32);
            let rows = s.family_constraint(id);
            let map = s.coparameter_map(id);
            assert_eq!(rows.ambient_dim(), n);
            assert_eq!(map.codim(), s.graph().family(id).unwrap().dim());
            for _ in 0..5 {
                b.sample_uniform(&mut rng, &mut q);
                for c in [rows, map] {
                    let r = check_jacobian(c, &q).unwrap();
                    assert!(r.within(1e-6), "{} family {f}: {r}", s.name());
                }
            }
            // Project random configurations onto a random leaf: the map then gives theta.
            let mut p = Projector::default();
            let mut hits = 0;
            for _ in 0..20 {
                let theta: Vec<f64> = (0..map.codim())
                    .map(|_| rng.random_range(0.0..=1.0))
                    .collect();
                let mode = multimodal_planner::Mode::new(id, theta.clone());
                let leaf = leaf_of(&s, &mode).unwrap();
                b.sample_near(&mut rng, s.start_configuration(), 0.5, &mut q);
                if p.project(&leaf, &mut q).is_ok() {
                    hits += 1;
                    let mut t = vec![0.0; map.codim()];
                    map.function(&q, &mut t);
                    for (a, b) in t.iter().zip(&theta) {
                        assert!((a - b).abs() <= 1e-4 && (-1e-4..=1.0 + 1e-4).contains(a));
                    }
                }
            }
            assert!(
                hits > 0,
                "{} family {f}: no projection onto a leaf succeeded",
                s.name()
            );
        }
    }
}

#[test]
fn drawing_lists_cover_the_scene() {
    use domains::Role;
    for s in all() {
        let stat = s.static_geometry();
        assert_eq!(
            stat.iter().filter(|d| d.role == Role::Obstacle).count(),
            s.obstacles().len()
        );
        assert!(
            stat.iter()
                .any(|d| matches!(d.role, Role::Bar | Role::Surface))
        );
        let at = s.shapes_at(s.start_configuration());
        assert_eq!(
            at.iter()
                .filter(|d| matches!(d.role, Role::Robot | Role::Object))
                .count(),
            s.collider().shapes().len()
        );
        assert_eq!(
            at.iter().filter(|d| d.role == Role::EndEffector).count(),
            s.end_effectors().len()
        );
    }
}

#[test]
fn a_held_object_may_touch_its_holder_only() {
    let s = load_scene("tall-handoff").unwrap();
    let g = s.graph();
    let (on_s0, held_red, held_blue) = (
        g.family_by_name("On_S0").unwrap(),
        g.family_by_name("Held_Red").unwrap(),
        g.family_by_name("Held_Blue").unwrap(),
    );
    // red_x, red, blue_x, blue, rod (x, y, angle): red's tip pressed into the rod's left side
    // through window L0, blue out of the way.
    let q = [-0.05, 0.6, 1.0, 2.2, 0.0, 0.6, 0.0];
    assert!(!s.is_collision_free(&q, on_s0));
    assert!(s.is_collision_free(&q, held_red));
    assert!(!s.is_collision_free(&q, held_blue));
    let why = s.collision_report(&q, on_s0).join("; ");
    assert!(why.contains("body 'red' hits body 'rod'"), "{why}");
    // Walls still count while held.
    let into_wall = [-0.05, 1.2, 1.0, 2.2, 0.0, 1.2, 0.0];
    assert!(!s.is_collision_free(&into_wall, held_red));
}
