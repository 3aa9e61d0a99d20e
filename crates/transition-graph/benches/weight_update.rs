//! One weight update (penalty with drop-off) on the table sizes of the monkey domains.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use transition_graph::{CellIndex, Outcome, TransitionGraph, TransitionWeights, WeightConfig};

fn weight_update(c: &mut Criterion) {
    // Two bars and the goal, at the monkey scenes' 10 cells per dimension.
    let families = [
        ("Right_Bar1", 1, 10),
        ("Left_Bar2", 1, 10),
        ("Base_Goal", 2, 10),
    ];
    let (graph, f) = TransitionGraph::from_lists(&families, &[(0, 1), (1, 2), (2, 0)]).unwrap();
    let edge = |a: usize, b: usize| graph.edge(f[a], f[b]).unwrap();
    let (bar_to_bar, bar_to_goal, goal_to_goal_like) = (edge(0, 1), edge(1, 2), edge(2, 0));
    let mut weights = TransitionWeights::new(&graph, WeightConfig::default()).unwrap();

    let cases = [
        (
            "weight_update/1d_to_1d (10x10)",
            bar_to_bar,
            &[0.45][..],
            Some(CellIndex(5)),
            Outcome::NoTransition,
        ),
        (
            "weight_update/1d_to_2d (10x100)",
            bar_to_goal,
            &[0.45][..],
            Some(CellIndex(55)),
            Outcome::PlanningFailed,
        ),
        (
            "weight_update/2d_to_1d_any (100x10)",
            goal_to_goal_like,
            &[0.45, 0.55][..],
            None,
            Outcome::Success,
        ),
    ];
    for (name, edge, from_theta, to_cell, outcome) in cases {
        c.bench_function(name, |b| {
            b.iter(|| {
                weights
                    .record(
                        black_box(edge),
                        black_box(from_theta),
                        black_box(to_cell),
                        outcome,
                    )
                    .unwrap();
            });
        });
    }
    black_box(weights.values().len());
}

criterion_group!(benches, weight_update);
criterion_main!(benches);
