//! Benchmark graphs: the family-graph shape of the paper's long-monkey scenes, public on
//! purpose because it is the problem of this crate's lead-query benchmark and of its
//! acceptance tests (and a realistic graph for a user's own experiments with leads).

use transition_graph::{FamilyId, TransitionGraph};

/// The family graph of a long monkey with `bars` bars: `Left_Bar1..bars` and
/// `Right_Bar1..bars` (co-parameter dimension 1 each) and `Base_Goal` (dimension 1),
/// hand-over-hand edges from every left bar to every right bar at most `reach` bars away
/// and back, and the goal reached from the last two bars by either hand. Returns the graph,
/// the start family (`Right_Bar1`, or the goal when `bars == 0`) and the goal family.
#[must_use]
pub fn long_monkey(bars: usize, reach: usize) -> (TransitionGraph, FamilyId, FamilyId) {
    let mut g = TransitionGraph::new();
    let mut add = |name: String| g.add_family(name, 1).expect("distinct names");
    let left: Vec<_> = (1..=bars).map(|k| add(format!("Left_Bar{k}"))).collect();
    let right: Vec<_> = (1..=bars).map(|k| add(format!("Right_Bar{k}"))).collect();
    let goal = add("Base_Goal".to_owned());
    let mut edge = |a, b| g.add_edge(a, b).expect("new edge between known families");
    for i in 0..bars {
        for j in 0..bars {
            if i.abs_diff(j) <= reach {
                edge(left[i], right[j]);
                edge(right[i], left[j]);
            }
        }
    }
    for k in bars.saturating_sub(2)..bars {
        edge(left[k], goal);
        edge(right[k], goal);
    }
    (g, right.first().copied().unwrap_or(goal), goal)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twelve_bars_have_the_expected_size() {
        let (g, start, goal) = long_monkey(12, 3);
        assert_eq!(g.family_count(), 25);
        // Pairs (i, j) with |i - j| <= 3 among 12: 12 + 2 * (11 + 10 + 9) = 72, both hands.
        assert_eq!(g.edge_count(), 2 * 72 + 4);
        assert_eq!(g.family(start).unwrap().name(), "Right_Bar1");
        assert_eq!(g.family(goal).unwrap().name(), "Base_Goal");
    }
}
