//! One weight update (penalty with drop-off) on the table sizes of the monkey domains.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use transition_graph::{CellIndex, Outcome, TransitionGraph, TransitionWeights, WeightConfig};

fn weight_update(c: &mut Criterion) {
    let mut graph = TransitionGraph::new();
    let bar_a = graph.add_family("Right_Bar1", 1).unwrap();
    let bar_b = graph.add_family("Left_Bar2", 1).unwrap();
    let goal = graph.add_family("Base_Goal", 2).unwrap();
    let bar_to_bar = graph.add_edge(bar_a, bar_b).unwrap();
    let bar_to_goal = graph.add_edge(bar_b, goal).unwrap();
    let goal_to_goal_like = graph.add_edge(goal, bar_a).unwrap();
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
