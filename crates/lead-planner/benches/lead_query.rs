//! Lead queries on a graph the size of the 12-bar long monkey: 25 families of
//! 10 cells and ~150 family edges (~15 000 lead-graph edges).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use lead_planner::{
    Attempt, Augmented, Dijkstra, LeadQuery, LeadStrategy, Outcome, Target, Uniform,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use transition_graph::{CellIndex, FamilyId, TransitionGraph, WeightConfig};

/// The 12-bar long monkey's family graph (bars at most 3 apart).
fn monkey12() -> (TransitionGraph, FamilyId, FamilyId) {
    lead_planner::graphs::long_monkey(12, 3)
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
        s.record(g, Attempt::new(a, &[rng.random::<f64>()], b, Some(cell), o))
            .unwrap();
    }
}

/// Benchmarks one strategy's lead from `Right_Bar1` at 0.35 to the goal at `target`.
fn bench_bar1_to_goal(
    c: &mut Criterion,
    name: &str,
    (strategy, g): (&dyn LeadStrategy, &TransitionGraph),
    (start, goal): (FamilyId, FamilyId),
    target: Target<'_>,
    rng: &mut ChaCha8Rng,
) {
    c.bench_function(name, |b| {
        b.iter(|| {
            strategy
                .lead(
                    g,
                    LeadQuery::new(
                        black_box(start),
                        black_box(&[0.35]),
                        black_box(goal),
                        target,
                    ),
                    rng,
                )
                .unwrap()
        });
    });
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
    for (name, outcomes) in [("fresh", 0), ("learnt", 10_000)] {
        learn(&mut aug, &g, outcomes);
        bench_bar1_to_goal(
            c,
            &format!("lead_query/augmented/bar1_to_goal/{name}"),
            (&aug, &g),
            (start, goal),
            Target::Theta(&[0.5]),
            &mut rng,
        );
    }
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
                aug.lead(
                    &g,
                    LeadQuery::new(from, &[ta], to, Target::Theta(&[tb])),
                    &mut rng,
                )
                .ok(),
            )
        });
    });
    c.bench_function("lead_query/augmented/record_then_query", |b| {
        b.iter(|| {
            let lead = aug
                .lead(
                    &g,
                    LeadQuery::new(start, &[0.35], goal, Target::AnyCell),
                    &mut rng,
                )
                .unwrap();
            let step = lead.steps[0];
            aug.record(
                &g,
                Attempt::new(
                    start,
                    &[0.35],
                    step.family,
                    step.cell,
                    Outcome::PlanningFailed,
                ),
            )
            .unwrap();
        });
    });

    let mut dij = Dijkstra::new(&g, cfg).unwrap();
    learn(&mut dij, &g, 10_000);
    bench_bar1_to_goal(
        c,
        "lead_query/dijkstra/bar1_to_goal/learnt",
        (&dij, &g),
        (start, goal),
        Target::AnyCell,
        &mut rng,
    );

    let uni = Uniform::new(&g);
    bench_bar1_to_goal(
        c,
        "lead_query/uniform",
        (&uni, &g),
        (start, goal),
        Target::AnyCell,
        &mut rng,
    );
}

criterion_group!(benches, lead_query);
criterion_main!(benches);
