//! Property tests: on random graphs with random learnt weights, every
//! Augmented lead follows graph edges, its cost is the sum of the weights
//! it crosses, and no cheaper (family, cell) path exists (checked against an
//! independent Bellman-Ford over all cell pairs).

use lead_planner::{Attempt, Augmented, LeadQuery, LeadStrategy, Outcome, Target};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use transition_graph::{CellIndex, FamilyId, TransitionGraph, WeightConfig};

fn random_graph(r: &mut ChaCha8Rng) -> TransitionGraph {
    let mut g = TransitionGraph::new();
    let n = r.random_range(2..7u32);
    for i in 0..n {
        let dim = r.random_range(0..3usize);
        let cells = r.random_range(1..4u32);
        g.add_family_with_cells(format!("F{i}"), dim, cells)
            .unwrap();
    }
    for a in 0..n {
        for b in 0..n {
            if a != b && r.random_bool(0.4) {
                g.add_edge(FamilyId(a), FamilyId(b)).unwrap();
            }
        }
    }
    g
}

/// Cheapest cost from (from, from_cell) to every (family, cell), by Bellman-Ford.
fn bellman_ford(
    g: &TransitionGraph,
    s: &Augmented,
    from: FamilyId,
    from_cell: CellIndex,
) -> Vec<Vec<f64>> {
    let w = s.weights().unwrap();
    let mut dist: Vec<Vec<f64>> = g
        .families()
        .iter()
        .map(|f| vec![f64::INFINITY; f.cell_count() as usize])
        .collect();
    dist[from.index()][from_cell.index()] = 0.0;
    for _ in 0..dist.iter().map(Vec::len).sum::<usize>() {
        let mut changed = false;
        for (e, a, b) in g.edges() {
            let info = w.table_info(e).unwrap();
            for ca in 0..info.rows {
                let da = dist[a.index()][ca as usize];
                if da.is_infinite() {
                    continue;
                }
                for cb in 0..info.cols {
                    let c = da + w.weight(e, CellIndex(ca), CellIndex(cb)).unwrap();
                    if c < dist[b.index()][cb as usize] - 1e-12 {
                        dist[b.index()][cb as usize] = c;
                        changed = true;
                    }
                }
            }
        }
        if !changed {
            break;
        }
    }
    dist
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn augmented_leads_are_valid_and_optimal(seed in any::<u64>()) {
        let mut r = ChaCha8Rng::seed_from_u64(seed);
        let g = random_graph(&mut r);
        let mut s = Augmented::new(&g, WeightConfig::default()).unwrap();
        let edges: Vec<_> = g.edges().collect();
        let outcomes = [Outcome::Success, Outcome::PlanningFailed, Outcome::NoTransition];
        for _ in 0..r.random_range(0..40) {
            if edges.is_empty() {
                break;
            }
            let (_, a, b) = edges[r.random_range(0..edges.len())];
            let theta = g.sample_theta(a, None, &mut r).unwrap();
            let cells = g.family(b).unwrap().cell_count();
            let cell = r.random_bool(0.8).then(|| CellIndex(r.random_range(0..cells)));
            s.record(&g, Attempt::new(a, &theta, b, cell, outcomes[r.random_range(0..3)])).unwrap();
        }
        let w = s.weights().unwrap();
        for _ in 0..8 {
            let from = FamilyId(r.random_range(0..g.family_count() as u32));
            let to = FamilyId(r.random_range(0..g.family_count() as u32));
            let theta = g.sample_theta(from, None, &mut r).unwrap();
            let from_cell = g.cell_of(from, &theta).unwrap();
            let to_cell = CellIndex(r.random_range(0..g.family(to).unwrap().cell_count()));
            let dist = bellman_ford(&g, &s, from, from_cell);
            // From a vertex to itself the lead is the cheapest cycle: the best way into it
            // from any other vertex (there are no self edges).
            let best = if (from, from_cell) == (to, to_cell) {
                g.edges()
                    .filter(|&(_, _, b)| b == to)
                    .flat_map(|(e, a, _)| {
                        let rows = w.table_info(e).unwrap().rows;
                        let dist = &dist;
                        (0..rows).map(move |ca| {
                            dist[a.index()][ca as usize]
                                + w.weight(e, CellIndex(ca), to_cell).unwrap()
                        })
                    })
                    .fold(f64::INFINITY, f64::min)
            } else {
                dist[to.index()][to_cell.index()]
            };
            match s.lead(&g, LeadQuery::new(from, &theta, to, Target::Cell(to_cell)), &mut r) {
                Ok(lead) => {
                    let (mut fam, mut cell, mut cost) = (from, from_cell, 0.0);
                    for step in &lead.steps {
                        let e = g.edge(fam, step.family);
                        prop_assert!(e.is_some(), "step {fam} -> {} is no edge", step.family);
                        let next = step.cell.unwrap();
                        cost += w.weight(e.unwrap(), cell, next).unwrap();
                        (fam, cell) = (step.family, next);
                    }
                    prop_assert_eq!((fam, cell), (to, to_cell));
                    prop_assert!((cost - lead.cost).abs() < 1e-9);
                    prop_assert!(!lead.is_empty());
                    prop_assert!((lead.cost - best).abs() < 1e-9, "{} vs {}", lead.cost, best);
                }
                Err(err) => {
                    prop_assert!(err.is_no_lead(), "{err:?}");
                    prop_assert!(best.is_infinite());
                }
            }
        }
    }
}
