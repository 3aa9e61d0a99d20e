//! Lead queries on a graph the size of the 12-bar long monkey: 25 families of
//! 10 cells and ~150 family edges (~15 000 lead-graph edges).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use lead_planner::{Augmented, Dijkstra, LeadStrategy, Outcome, Target, Uniform};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use transition_graph::{CellIndex, FamilyId, TransitionGraph, WeightConfig};

/// Left/Right_Bar1..12 (d = 1) and Base_Goal (d = 1); hand-over-hand edges
/// between bars at most 3 apart; the goal is reached from bars 11 and 12.
fn monkey12() -> (TransitionGraph, FamilyId, FamilyId) {
    let mut g = TransitionGraph::new();
    let left: Vec<_> = (1..=12)
        .map(|k| g.add_family(format!("Left_Bar{k}"), 1).unwrap())
        .collect();
    let right: Vec<_> = (1..=12)
        .map(|k| g.add_family(format!("Right_Bar{k}"), 1).unwrap())
        .collect();
    let goal = g.add_family("Base_Goal", 1).unwrap();
    for i in 0..12usize {
        for j in 0..12usize {
            if i.abs_diff(j) <= 3 {
                g.add_edge(left[i], right[j]).unwrap();
                g.add_edge(right[i], left[j]).unwrap();
            }
        }
    }
    for k in [10, 11] {
        g.add_edge(left[k], goal).unwrap();
        g.add_edge(right[k], goal).unwrap();
    }
    (g, right[0], goal)
}

/// Applies `n` random outcomes so that the weights are no longer all equal.
fn learn(s: &mut dyn LeadStrategy, g: &TransitionGraph, n: usize) {
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let edges: Vec<_> = g.edges().collect();
    let outcomes = [
        Outcome::Success,
        Outcome::PlanningFailed,
        Outcome::NoTransition,
    ];
    for _ in 0..n {
        let (_, a, b) = edges[rng.random_range(0..edges.len())];
        let cell = CellIndex(rng.random_range(0..g.family(b).unwrap().cell_count()));
        let o = outcomes[rng.random_range(0..3)];
        s.record(g, a, &[rng.random::<f64>()], b, Some(cell), o)
            .unwrap();
    }
}

fn lead_query(c: &mut Criterion) {
    let (g, start, goal) = monkey12();
    eprintln!(
        "monkey12: {} families, {} family edges",
        g.family_count(),
        g.edge_count()
    );
    let cfg = WeightConfig::default();
    let mut rng = ChaCha8Rng::seed_from_u64(1);

    let mut aug = Augmented::new(&g, cfg).unwrap();
    c.bench_function("lead_query/augmented/bar1_to_goal/fresh", |b| {
        b.iter(|| {
            aug.lead(
                &g,
                black_box(start),
                black_box(&[0.35]),
                black_box(goal),
                Target::Theta(&[0.5]),
                &mut rng,
            )
            .unwrap()
        });
    });
    learn(&mut aug, &g, 10_000);
    c.bench_function("lead_query/augmented/bar1_to_goal/learnt", |b| {
        b.iter(|| {
            aug.lead(
                &g,
                black_box(start),
                black_box(&[0.35]),
                black_box(goal),
                Target::Theta(&[0.5]),
                &mut rng,
            )
            .unwrap()
        });
    });
    let mut qrng = ChaCha8Rng::seed_from_u64(2);
    let queries: Vec<_> = (0..64)
        .map(|_| {
            let from = FamilyId(qrng.random_range(0..25));
            let to = FamilyId(qrng.random_range(0..25));
            (from, qrng.random::<f64>(), to, qrng.random::<f64>())
        })
        .collect();
    let mut qi = 0;
    c.bench_function("lead_query/augmented/random_pairs/learnt", |b| {
        b.iter(|| {
            let (from, ta, to, tb) = queries[qi % queries.len()];
            qi += 1;
            // Some random pairs are unreachable (the goal has no out-edges): that is a result too.
            black_box(
                aug.lead(&g, from, &[ta], to, Target::Theta(&[tb]), &mut rng)
                    .ok(),
            )
        });
    });
    c.bench_function("lead_query/augmented/record_then_query", |b| {
        b.iter(|| {
            let lead = aug
                .lead(&g, start, &[0.35], goal, Target::AnyCell, &mut rng)
                .unwrap();
            let step = lead.steps[0];
            aug.record(
                &g,
                start,
                &[0.35],
                step.family,
                step.cell,
                Outcome::PlanningFailed,
            )
            .unwrap();
        });
    });

    let mut dij = Dijkstra::new(&g, cfg).unwrap();
    learn(&mut dij, &g, 10_000);
    c.bench_function("lead_query/dijkstra/bar1_to_goal/learnt", |b| {
        b.iter(|| {
            dij.lead(
                &g,
                black_box(start),
                black_box(&[0.35]),
                black_box(goal),
                Target::AnyCell,
                &mut rng,
            )
            .unwrap()
        });
    });

    let uni = Uniform::new(&g);
    c.bench_function("lead_query/uniform", |b| {
        b.iter(|| {
            uni.lead(
                &g,
                black_box(start),
                &[0.35],
                goal,
                Target::AnyCell,
                &mut rng,
            )
            .unwrap()
        });
    });
}

criterion_group!(benches, lead_query);
criterion_main!(benches);
