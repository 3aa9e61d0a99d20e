//! The counts of one (scene, strategy) pooled over its trials: per-trial totals for
//! medians, the lead steps per direction of their edge (towards the goal, level, away, by
//! the graph distance of its families to the goal family), per (edge, destination cell),
//! and per family.

use multimodal_planner::{CellProgress, EdgeProgress, FamilyProgress, SearchProgress, SearchStats};
use std::collections::BTreeMap;
use transition_graph::{FamilyId, TransitionGraph};

use leadplan::StrategyKind;

/// What one trial left: its strategy, whether it solved, its statistics and progress.
#[derive(Debug, Clone)]
pub struct TrialWork {
    /// The lead strategy.
    pub planner: StrategyKind,
    /// A path was found (the planner validated it).
    pub solved: bool,
    /// Work and time.
    pub stats: SearchStats,
    /// Per edge, cell and family.
    pub progress: SearchProgress,
}

/// Which way a family edge leads, by the family-edge distance of its ends to the goal
/// family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Direction {
    /// The destination is nearer the goal family than the source.
    Toward,
    /// As near.
    Level,
    /// Farther (or cannot reach it).
    Away,
}

impl Direction {
    /// All directions, in table order.
    pub const ALL: [Direction; 3] = [Self::Toward, Self::Level, Self::Away];

    /// The direction of `from -> to` given each family's distance to the goal.
    #[must_use]
    pub fn of(distance: &[Option<usize>], from: FamilyId, to: FamilyId) -> Self {
        let at = |f: FamilyId| distance.get(f.index()).copied().flatten();
        match (at(from), at(to)) {
            (Some(a), Some(b)) if b < a => Self::Toward,
            (Some(a), Some(b)) if b == a => Self::Level,
            _ => Self::Away,
        }
    }

    /// Its name in tables.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Toward => "toward the goal",
            Self::Level => "level",
            Self::Away => "away",
        }
    }
}

/// One (scene, strategy) pooled over its trials.
#[derive(Debug, Clone)]
pub struct Pooled {
    /// The scene.
    pub scene: String,
    /// The strategy.
    pub planner: StrategyKind,
    /// Per trial, in trial order.
    pub trials: Vec<TrialTotals>,
    /// Lead steps per direction of their edge (the families of the entry are unused).
    pub by_direction: BTreeMap<Direction, EdgeProgress<()>>,
    /// Per (edge, destination cell), summed over trials, in (source family, destination
    /// family, cell) order, with the edge's direction.
    pub cells: Vec<(CellProgress<String>, Direction)>,
    /// Per family, summed over trials, in family order, with its distance to the goal.
    pub families: Vec<(FamilyProgress<String>, Option<usize>)>,
    /// Where the lead steps toward the goal that carried a cell went.
    pub focus: CellFocus,
    /// The number of cells of each family's grid, by family name.
    pub cell_counts: BTreeMap<String, u32>,
}

/// Where the lead steps toward the goal that aimed at (or landed in) a cell went, per
/// destination family's grid, summed over the families with co-parameters.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CellFocus {
    /// Those steps.
    pub steps: u64,
    /// The part of them in cells on the boundary of their family's grid (an index 0 or
    /// last on some axis).
    pub boundary: u64,
    /// The share of boundary cells among the cells of those families, weighted by the
    /// steps into each family: what `boundary / steps` would be if the steps spread evenly.
    pub boundary_share_if_even: f64,
}

impl CellFocus {
    /// The focus of `cells` (pooled per (edge, cell)) on the grids of `graph`.
    fn of(cells: &[(CellProgress<FamilyId>, Direction)], graph: &TransitionGraph) -> Self {
        // Per destination family: the steps per cell.
        let mut per: BTreeMap<FamilyId, Vec<u64>> = BTreeMap::new();
        for (c, dir) in cells {
            let (Direction::Toward, Some(cell)) = (dir, c.cell) else {
                continue;
            };
            let Ok(grid) = graph.grid(c.edge.to) else {
                continue;
            };
            if grid.dim() == 0 {
                continue;
            }
            let slots = per
                .entry(c.edge.to)
                .or_insert_with(|| vec![0; grid.cell_count() as usize]);
            if let Some(slot) = slots.get_mut(cell as usize) {
                *slot += c.edge.attempts;
            }
        }
        let mut focus = CellFocus::default();
        let mut even = 0.0;
        for (family, slots) in per {
            let Ok(grid) = graph.grid(family) else {
                continue;
            };
            let steps: u64 = slots.iter().sum();
            focus.steps += steps;
            let mut index = vec![0u32; grid.dim()];
            let mut boundary_cells = 0;
            for (cell, slot) in slots.iter().enumerate() {
                let on_boundary = grid
                    .multi_index(transition_graph::CellIndex(cell as u32), &mut index)
                    .is_ok()
                    && index
                        .iter()
                        .any(|&k| k == 0 || k + 1 == grid.cells_per_dim());
                if on_boundary {
                    boundary_cells += 1;
                    focus.boundary += slot;
                }
            }
            even += steps as f64 * f64::from(boundary_cells) / slots.len() as f64;
        }
        focus.boundary_share_if_even = even / focus.steps.max(1) as f64;
        focus
    }
}

/// The totals of one trial.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrialTotals {
    /// Solved.
    pub solved: bool,
    /// Planning time, seconds.
    pub time_s: f64,
    /// Iterations.
    pub iterations: u64,
    /// Lead steps (transition searches).
    pub lead_steps: u64,
    /// Transitions found.
    pub transitions_found: u64,
    /// Single-mode queries.
    pub single_mode_attempted: u64,
    /// Those that succeeded.
    pub single_mode_succeeded: u64,
    /// Validity checks of the whole solve.
    pub validity_checks: u64,
    /// Validity checks of single-mode queries, and of those that failed.
    pub single_mode_checks: u64,
    /// The part of `single_mode_checks` spent by failed queries.
    pub failed_single_mode_checks: u64,
}

impl Pooled {
    /// Pools `trials` of `planner` on `scene`, whose planning graph is `graph`, goal
    /// family `goal` and family names `name`.
    #[must_use]
    pub fn new(
        (scene, planner): (&str, StrategyKind),
        (graph, goal): (&TransitionGraph, FamilyId),
        name: impl Fn(FamilyId) -> String,
        trials: &[&TrialWork],
    ) -> Self {
        let goal_distance = graph.edges_to(goal);
        let name = |f: &FamilyId| name(*f);
        let mut by_direction = BTreeMap::new();
        let mut cells: BTreeMap<(FamilyId, FamilyId, Option<u32>), EdgeProgress> = BTreeMap::new();
        let mut families: Vec<FamilyProgress> = Vec::new();
        for t in trials {
            for c in &t.progress.cells {
                let e = &c.edge;
                let dir = Direction::of(&goal_distance, e.from, e.to);
                add(
                    by_direction
                        .entry(dir)
                        .or_insert_with(|| EdgeProgress::new((), ())),
                    e,
                );
                add(
                    cells
                        .entry((e.from, e.to, c.cell))
                        .or_insert_with(|| EdgeProgress::new(e.from, e.to)),
                    e,
                );
            }
            if families.is_empty() {
                families = t.progress.families.clone();
            } else {
                for (sum, f) in families.iter_mut().zip(&t.progress.families) {
                    sum.iterations += f.iterations;
                    sum.single_mode_attempted += f.single_mode_attempted;
                    sum.single_mode_succeeded += f.single_mode_succeeded;
                    sum.single_mode_checks += f.single_mode_checks;
                    sum.failed_single_mode_checks += f.failed_single_mode_checks;
                }
            }
        }
        let cells: Vec<(CellProgress, Direction)> = cells
            .into_iter()
            .map(|((from, to, cell), edge)| {
                let dir = Direction::of(&goal_distance, from, to);
                (CellProgress { edge, cell }, dir)
            })
            .collect();
        Self {
            scene: scene.to_owned(),
            planner,
            trials: trials.iter().map(|t| totals(t)).collect(),
            by_direction,
            focus: CellFocus::of(&cells, graph),
            cell_counts: graph
                .families()
                .iter()
                .map(|f| (name(&f.id()), f.grid().cell_count()))
                .collect(),
            cells: cells.iter().map(|(c, d)| (c.named(name), *d)).collect(),
            families: families
                .iter()
                .map(|f| {
                    let d = goal_distance.get(f.family.index()).copied().flatten();
                    (f.named(name), d)
                })
                .collect(),
        }
    }
}

/// Adds the counts of `e` to `sum`.
fn add<F, G>(sum: &mut EdgeProgress<F>, e: &EdgeProgress<G>) {
    sum.attempts += e.attempts;
    sum.transitions_found += e.transitions_found;
    sum.plans_succeeded += e.plans_succeeded;
}

fn totals(t: &TrialWork) -> TrialTotals {
    let s = &t.stats;
    let (checks, failed) = t.progress.families.iter().fold((0, 0), |(c, f), x| {
        (c + x.single_mode_checks, f + x.failed_single_mode_checks)
    });
    TrialTotals {
        solved: t.solved,
        time_s: s.total_time.as_secs_f64(),
        iterations: s.iterations,
        lead_steps: s.transitions_attempted,
        transitions_found: s.transitions_found,
        single_mode_attempted: s.single_mode_attempted,
        single_mode_succeeded: s.single_mode_succeeded,
        validity_checks: s.validity_checks,
        single_mode_checks: checks,
        failed_single_mode_checks: failed,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A -> B -> G and B -> A; G is the goal. One trial of each outcome on A -> B.
    fn pooled() -> Pooled {
        let (g, f) = TransitionGraph::from_lists(
            &[("A", 1, 4), ("B", 1, 4), ("G", 0, 1)],
            &[(0, 1), (1, 2), (1, 0)],
        )
        .unwrap();
        let cell = |from, to, cell, (a, t, p)| CellProgress {
            edge: EdgeProgress {
                from,
                to,
                attempts: a,
                transitions_found: t,
                plans_succeeded: p,
            },
            cell,
        };
        let family = |family, iterations| FamilyProgress {
            iterations,
            ..FamilyProgress::new(family)
        };
        let trial = |cells| TrialWork {
            planner: StrategyKind::Augmented,
            solved: true,
            stats: SearchStats::default(),
            progress: SearchProgress {
                cells,
                families: vec![family(f[0], 2), family(f[1], 1), family(f[2], 0)],
                ..SearchProgress::default()
            },
        };
        let one = trial(vec![
            cell(f[0], f[1], Some(1), (3, 2, 1)),
            cell(f[1], f[0], Some(0), (1, 1, 1)),
        ]);
        let two = trial(vec![
            cell(f[0], f[1], None, (2, 0, 0)),
            cell(f[0], f[1], Some(1), (1, 1, 0)),
        ]);
        let name = |id: FamilyId| g.family(id).unwrap().name().to_owned();
        Pooled::new(
            ("abg", StrategyKind::Augmented),
            (&g, f[2]),
            name,
            &[&one, &two],
        )
    }

    #[test]
    fn directions_follow_the_distance_to_the_goal() {
        let d = [Some(2), Some(1), Some(0), None];
        let f = |i| FamilyId(i);
        assert_eq!(Direction::of(&d, f(0), f(1)), Direction::Toward);
        assert_eq!(Direction::of(&d, f(1), f(0)), Direction::Away);
        assert_eq!(Direction::of(&d, f(1), f(1)), Direction::Level);
        assert_eq!(Direction::of(&d, f(3), f(2)), Direction::Away);
    }

    #[test]
    fn trials_are_pooled_per_direction_cell_and_family() {
        let p = pooled();
        let toward = &p.by_direction[&Direction::Toward];
        assert_eq!(
            (
                toward.attempts,
                toward.transitions_found,
                toward.plans_succeeded
            ),
            (6, 3, 1)
        );
        assert_eq!(p.by_direction[&Direction::Away].attempts, 1);
        let keys: Vec<_> = p
            .cells
            .iter()
            .map(|(c, d)| {
                (
                    c.edge.from.as_str(),
                    c.edge.to.as_str(),
                    c.cell,
                    c.edge.attempts,
                    *d,
                )
            })
            .collect();
        assert_eq!(
            keys,
            vec![
                ("A", "B", None, 2, Direction::Toward),
                ("A", "B", Some(1), 4, Direction::Toward),
                ("B", "A", Some(0), 1, Direction::Away),
            ]
        );
        let fams: Vec<_> = p
            .families
            .iter()
            .map(|(f, d)| (f.family.as_str(), f.iterations, *d))
            .collect();
        assert_eq!(
            fams,
            vec![("A", 4, Some(2)), ("B", 2, Some(1)), ("G", 0, Some(0))]
        );
        let default = leadplan::PlannerConfig::default();
        let configs = [("abg", &default)];
        let text = super::super::tables::markdown(std::slice::from_ref(&p), 2, &configs);
        // Toward: 6 steps of 7, 3 found (50.0%), 1 planned (33.3%); of the 3 transitions
        // into (A -> B, 1), that pair was planned to once.
        assert!(
            text.contains("| abg | augmented | toward the goal | 85.7% | 50.0% | 33.3% |"),
            "{text}"
        );
        // Toward cells of B (4 cells, 1-D): only cell 1, 4 steps, planned to once; the
        // better half (cells 1 and 0) holds all 3 transitions, no step is on the boundary
        // (cells 0 and 3).
        assert!(
            text.contains("| abg | augmented | 1 | 1 | 100.0% | 0.0% (50.0%) |"),
            "{text}"
        );
        assert_eq!(p.focus.steps, 4);
        let csv = super::super::tables::cells_csv(&[p]);
        assert!(
            csv.contains("abg,augmented,A,B,toward the goal,,2,0,0\n"),
            "{csv}"
        );
    }
}
