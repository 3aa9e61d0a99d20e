//! Acceptance tests of issue 4 across the three strategies: avoiding and
//! returning to a penalised cell pair, Dijkstra = Augmented on one-cell
//! families, typed "no lead", save -> load through a strategy, and the
//! monkey-sized graph.

use lead_planner::{
    Attempt, Augmented, Dijkstra, LeadError, LeadQuery, LeadStrategy, Outcome, StrategyKind,
    Target, build_strategy,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use transition_graph::{CellIndex, FamilyId, TransitionGraph, TransitionWeights, WeightConfig};

fn rng() -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(4)
}

/// S (d = 0) -> M (d = 1, 3 cells) -> G (d = 0): the lead's only choice is M's cell.
fn one_choice() -> (TransitionGraph, [FamilyId; 3]) {
    let mut g = TransitionGraph::new();
    let s = g.add_family("S", 0).unwrap();
    let m = g.add_family_with_cells("M", 1, 3).unwrap();
    let goal = g.add_family("G", 0).unwrap();
    g.add_edge(s, m).unwrap();
    g.add_edge(m, goal).unwrap();
    (g, [s, m, goal])
}

fn middle_cell(s: &Augmented, g: &TransitionGraph, f: [FamilyId; 3]) -> CellIndex {
    let lead = s
        .lead(
            g,
            LeadQuery::new(f[0], &[], f[2], Target::AnyCell),
            &mut rng(),
        )
        .unwrap();
    assert_eq!(lead.families().collect::<Vec<_>>(), vec![f[1], f[2]]);
    lead.steps[0].cell.unwrap()
}

#[test]
fn equally_cheap_cells_are_chosen_uniformly() {
    // Untouched weights: every middle cell is equally cheap. The tie-break must not always
    // pick the lowest-indexed cell; over many RNG states each cell is chosen about 1/3 of
    // the time (3 cells, 3000 queries: a 5-sigma band is +-130 around 1000).
    let (g, f) = one_choice();
    let s = Augmented::new(&g, WeightConfig::default()).unwrap();
    let mut r = rng();
    let mut counts = [0u32; 3];
    for _ in 0..3000 {
        let lead = s
            .lead(&g, LeadQuery::new(f[0], &[], f[2], Target::AnyCell), &mut r)
            .unwrap();
        counts[lead.steps[0].cell.unwrap().index()] += 1;
    }
    for c in counts {
        assert!((870..=1130).contains(&c), "{counts:?}");
    }
}

#[test]
fn augmented_avoids_a_penalised_pair_then_returns_to_it() {
    let (g, f) = one_choice();
    let [s_fam, m, _] = f;
    let mut s = Augmented::new(&g, WeightConfig::default()).unwrap();
    // All ties: some cell, chosen by the random tie-break of this RNG state.
    let first = middle_cell(&s, &g, f);
    for _ in 0..5 {
        s.record(
            &g,
            Attempt::new(s_fam, &[], m, Some(first), Outcome::NoTransition),
        )
        .unwrap();
        assert_ne!(middle_cell(&s, &g, f), first);
    }
    // The alternatives fail too, until they cost more than the first: it comes back.
    let mut rounds = 0;
    loop {
        let cell = middle_cell(&s, &g, f);
        if cell == first {
            break;
        }
        s.record(
            &g,
            Attempt::new(s_fam, &[], m, Some(cell), Outcome::NoTransition),
        )
        .unwrap();
        rounds += 1;
        assert!(rounds < 100, "the first cell was ruled out");
    }
    let edge = g.edge(s_fam, m).unwrap();
    let w = s.weights().unwrap();
    let w0 = w.weight(edge, CellIndex(0), CellIndex(0)).unwrap();
    for c in 1..3 {
        assert!(w.weight(edge, CellIndex(0), CellIndex(c)).unwrap() >= w0);
    }
    assert!(w.values().iter().all(|v| v.is_finite()));
}

/// A random graph whose families all have exactly one cell (d = 0, or d = 1 with one cell).
fn one_cell_graph(seed: u64) -> TransitionGraph {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    let mut g = TransitionGraph::new();
    let n = 8;
    for i in 0..n {
        if r.random_bool(0.5) {
            g.add_family(format!("F{i}"), 0).unwrap();
        } else {
            g.add_family_with_cells(format!("F{i}"), 1, 1).unwrap();
        }
    }
    for a in 0..n {
        for b in 0..n {
            if a != b && r.random_bool(0.3) {
                g.add_edge(FamilyId(a), FamilyId(b)).unwrap();
            }
        }
    }
    g
}

#[test]
fn dijkstra_and_augmented_agree_when_every_family_has_one_cell() {
    for seed in 0..10 {
        let g = one_cell_graph(seed);
        let cfg = WeightConfig::default();
        let mut dij = Dijkstra::new(&g, cfg).unwrap();
        let mut aug = Augmented::new(&g, cfg).unwrap();
        let mut r = ChaCha8Rng::seed_from_u64(seed + 100);
        let outcomes = [
            Outcome::Success,
            Outcome::PlanningFailed,
            Outcome::NoTransition,
        ];
        let edges: Vec<_> = g.edges().collect();
        let theta = |f: FamilyId| vec![0.5; g.family(f).unwrap().dim()];
        for round in 0..30 {
            if !edges.is_empty() {
                let (_, a, b) = edges[r.random_range(0..edges.len())];
                let o = outcomes[r.random_range(0..3)];
                let cell = r.random_bool(0.5).then_some(CellIndex(0));
                dij.record(&g, Attempt::new(a, &theta(a), b, cell, o))
                    .unwrap();
                aug.record(&g, Attempt::new(a, &theta(a), b, cell, o))
                    .unwrap();
            }
            if round % 5 != 0 {
                continue;
            }
            for from in 0..g.family_count() as u32 {
                for to in 0..g.family_count() as u32 {
                    let (from, to) = (FamilyId(from), FamilyId(to));
                    let t = theta(to);
                    // The same RNG state for both, so ties break the same way.
                    let mut same = r.clone();
                    let d = dij.lead(
                        &g,
                        LeadQuery::new(from, &theta(from), to, Target::Theta(&t)),
                        &mut same,
                    );
                    let a = aug.lead(
                        &g,
                        LeadQuery::new(from, &theta(from), to, Target::Theta(&t)),
                        &mut r,
                    );
                    match (d, a) {
                        (Ok(d), Ok(a)) => {
                            assert_eq!(
                                d.families().collect::<Vec<_>>(),
                                a.families().collect::<Vec<_>>()
                            );
                            assert_eq!(d.cost, a.cost);
                            assert!(!d.is_empty(), "a lead always has a step");
                        }
                        (Err(d), Err(a)) => assert!(d.is_no_lead() && a.is_no_lead()),
                        (d, a) => panic!("disagree: {d:?} vs {a:?}"),
                    }
                }
            }
        }
        assert_eq!(
            dij.weights().unwrap().values(),
            aug.weights().unwrap().values()
        );
    }
}

#[test]
fn unreachable_destination_is_a_typed_no_lead() {
    let (g, [s, m, goal]) = one_choice();
    for kind in [StrategyKind::Dijkstra, StrategyKind::Augmented] {
        let strategy = build_strategy(kind, &g, WeightConfig::default()).unwrap();
        let err = strategy
            .lead(
                &g,
                LeadQuery::new(goal, &[], s, Target::AnyCell),
                &mut rng(),
            )
            .unwrap_err();
        assert!(
            matches!(err, LeadError::NoLead { from, to } if from == goal && to == s),
            "{err:?}"
        );
        assert!(!g.is_reachable(goal, s).unwrap());
        assert!(g.is_reachable(s, goal).unwrap());
        // Bad input is an error, not a panic.
        let bad = [
            LeadQuery::new(m, &[f64::NAN], goal, Target::AnyCell),
            LeadQuery::new(FamilyId(7), &[], goal, Target::AnyCell),
            LeadQuery::new(s, &[], m, Target::Cell(CellIndex(3))),
            LeadQuery::new(s, &[], m, Target::Theta(&[1.5])),
        ];
        for query in bad {
            assert!(strategy.lead(&g, query, &mut rng()).is_err(), "{query:?}");
        }
    }
}

#[test]
fn strategies_refuse_another_graph() {
    let (g, [s, _, goal]) = one_choice();
    let (mut other, _) = one_choice();
    other.add_family("extra", 0).unwrap();
    let mut aug = Augmented::new(&g, WeightConfig::default()).unwrap();
    assert!(matches!(
        aug.lead(
            &other,
            LeadQuery::new(s, &[], goal, Target::AnyCell),
            &mut rng()
        ),
        Err(LeadError::GraphMismatch { .. })
    ));
    assert!(
        aug.record(
            &other,
            Attempt::new(s, &[], FamilyId(1), None, Outcome::Success)
        )
        .is_err()
    );
    assert!(
        aug.record(&g, Attempt::new(s, &[], goal, None, Outcome::Success))
            .is_err()
    ); // no edge S -> G
}

#[test]
fn learnt_weights_save_load_and_drive_a_new_strategy() {
    let (g, f) = one_choice();
    let mut s = Augmented::new(&g, WeightConfig::default()).unwrap();
    s.record(
        &g,
        Attempt::new(f[0], &[], f[1], Some(CellIndex(0)), Outcome::NoTransition),
    )
    .unwrap();
    s.record(&g, Attempt::new(f[1], &[0.9], f[2], None, Outcome::Success))
        .unwrap();
    let text = s.weights().unwrap().to_toml(&g).unwrap();
    let loaded = TransitionWeights::from_toml(&g, &text).unwrap();
    assert_eq!(&loaded, s.weights().unwrap());
    let again = Augmented::with_weights(&g, loaded.clone()).unwrap();
    assert_eq!(middle_cell(&again, &g, f), middle_cell(&s, &g, f));
    assert!(matches!(
        Dijkstra::with_weights(&g, loaded),
        Err(LeadError::WrongLayout { .. })
    ));
    let mut d = Dijkstra::new(&g, WeightConfig::default()).unwrap();
    d.record(
        &g,
        Attempt::new(f[0], &[], f[1], Some(CellIndex(2)), Outcome::PlanningFailed),
    )
    .unwrap();
    let json = d.weights().unwrap().to_json(&g).unwrap();
    let back = TransitionWeights::from_json(&g, &json).unwrap();
    assert_eq!(&back, d.weights().unwrap());
    Dijkstra::with_weights(&g, back).unwrap();
}

/// The 12-bar long monkey's family graph (bars at most 3 apart).
fn monkey12() -> (TransitionGraph, FamilyId, FamilyId) {
    lead_planner::graphs::long_monkey(12, 3)
}

#[test]
fn monkey_sized_leads_cross_the_bars() {
    let (g, start, goal) = monkey12();
    assert_eq!(g.family_count(), 25);
    assert!((140..=160).contains(&g.edge_count()));
    let mut aug = Augmented::new(&g, WeightConfig::default()).unwrap();
    // The same query before and after learning.
    let query = LeadQuery::new(start, &[0.5], goal, Target::Theta(&[0.5]));
    let lead = aug.lead(&g, query, &mut rng()).unwrap();
    // Bar 1 -> 4 -> 7 -> 10 -> 11 or 12 -> goal: at least 5 steps.
    assert!(lead.len() >= 5, "{lead:?}");
    assert_eq!(lead.steps.last().unwrap().family, goal);
    assert_eq!(lead.steps.last().unwrap().cell, Some(CellIndex(5)));
    // Learning changes the lead without rebuilding anything.
    let first = lead.steps[0];
    for _ in 0..10 {
        aug.record(
            &g,
            Attempt::new(
                start,
                &[0.5],
                first.family,
                first.cell,
                Outcome::NoTransition,
            ),
        )
        .unwrap();
    }
    let next = aug.lead(&g, query, &mut rng()).unwrap();
    assert_ne!(next.steps[0], first);
}
