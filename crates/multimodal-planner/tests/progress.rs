//! The run's progress on the toy "lines" problem adds up: the per-cell and per-family
//! counts sum to the per-edge counts and to the run's statistics, Augmented steps always
//! carry their cell, and the same seed gives the same progress.

mod common;

use multimodal_planner::{MultiModalProblem, PlanReport, Planner, PlannerConfig, StrategyKind};

fn solve(kind: StrategyKind, seed: u64) -> PlanReport {
    let p = common::lines();
    let config = PlannerConfig {
        time_limit_s: Some(20.0),
        max_iterations: 20_000,
        ..PlannerConfig::default()
    };
    Planner::new(&p, config, kind).unwrap().solve(seed)
}

#[test]
fn cells_and_families_add_up_to_the_edges_and_the_stats() {
    for kind in StrategyKind::ALL {
        for seed in 0..4 {
            let r = solve(kind, seed);
            assert!(r.solved(), "{kind} seed {seed}");
            let (p, s) = (&r.progress, &r.stats);
            for edge in &p.edges {
                let cells = p
                    .cells
                    .iter()
                    .filter(|c| (c.edge.from, c.edge.to) == (edge.from, edge.to));
                let sums = cells.fold((0, 0, 0), |(a, f, ok), c| {
                    (
                        a + c.edge.attempts,
                        f + c.edge.transitions_found,
                        ok + c.edge.plans_succeeded,
                    )
                });
                assert_eq!(
                    sums,
                    (edge.attempts, edge.transitions_found, edge.plans_succeeded),
                    "{kind} seed {seed}: {edge:?}"
                );
            }
            // A cell is unknown only for a step that aimed at none and found nothing.
            for c in &p.cells {
                if c.cell.is_none() {
                    assert_ne!(kind, StrategyKind::Augmented, "{c:?}");
                    assert_eq!(c.edge.transitions_found, 0, "{c:?}");
                }
            }
            let attempts: u64 = p.cells.iter().map(|c| c.edge.attempts).sum();
            assert_eq!(attempts, s.transitions_attempted);
            let fam = |f: fn(&multimodal_planner::FamilyProgress) -> u64| {
                p.families.iter().map(f).sum::<u64>()
            };
            assert_eq!(fam(|f| f.iterations), s.iterations);
            assert_eq!(fam(|f| f.single_mode_attempted), s.single_mode_attempted);
            assert_eq!(fam(|f| f.single_mode_succeeded), s.single_mode_succeeded);
            assert!(fam(|f| f.single_mode_checks) <= s.validity_checks);
            assert!(fam(|f| f.failed_single_mode_checks) <= fam(|f| f.single_mode_checks));
            assert_eq!(p.families.len(), common::lines().graph().family_count());
        }
    }
}

#[test]
fn the_same_seed_gives_the_same_progress() {
    for kind in StrategyKind::ALL {
        assert_eq!(solve(kind, 3).progress, solve(kind, 3).progress, "{kind}");
    }
}
