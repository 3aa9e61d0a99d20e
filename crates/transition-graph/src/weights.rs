//! The learnt transition weights: one table per family edge over (source
//! cell, destination cell) pairs, all starting at the base weight, and the
//! online update rule (DESIGN.md §3.4).
//!
//! All tables live in one flat `Vec<f64>`, edge after edge in [`EdgeId`]
//! order and row-major inside an edge (row = source cell, column =
//! destination cell). That order is a contract: a lead graph that adds its
//! edges in the same order can read its edge costs straight from
//! [`TransitionWeights::values`], and weight updates never touch it.
//! Memory is the sum over edges of `cells(A) * cells(B)`.

use serde::{Deserialize, Serialize};

use crate::dropoff::spread_penalty;
use crate::{
    CellGrid, CellIndex, EdgeId, FamilyId, GraphError, Outcome, TransitionGraph, WeightConfig,
    WeightError,
};

/// The memory budget of the weights of one planner and the lead searches over them, in
/// bytes (1 GiB). [`MAX_TABLE_ENTRIES`] and [`MAX_TOTAL_CELLS`] are chosen so that any
/// weights that can be built stay inside it, checked from the sizes before anything is
/// allocated ([`TransitionWeights::size_for`]):
/// - per table entry, 8 bytes of weight, 8 more for the copy a plan report returns, and
///   at most one 24-byte heap entry per lead search (an entry is pushed only when it
///   improves a vertex): 40 bytes x 2^24 = 640 MiB;
/// - per (family, cell) vertex, 21 bytes of lead-search state (rank, distance, steps,
///   predecessor, settled): 21 bytes x 2^22 = 84 MiB.
pub const MEMORY_BUDGET_BYTES: u64 = 1 << 30;

/// The most table entries one [`TransitionWeights`] may hold (2^24 = 16,777,216, i.e.
/// 128 MiB of weights; see [`MEMORY_BUDGET_BYTES`]). The sum over edges of
/// `cells(A) * cells(B)`.
pub const MAX_TABLE_ENTRIES: u64 = 1 << 24;

/// The most cells over all families one [`TransitionWeights`] may have (2^22 =
/// 4,194,304): the vertices of the lead graph (see [`MEMORY_BUDGET_BYTES`]).
pub const MAX_TOTAL_CELLS: u64 = 1 << 22;

/// The sizes of the weights of a graph in a layout.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TableSize {
    /// Cells over all families (lead-graph vertices).
    pub cells: u64,
    /// Table entries over all edges (lead-graph edges).
    pub entries: u64,
}

/// How the co-parameters of each family are discretised for the weights.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CellLayout {
    /// Each family's own grid (its `cells_per_dim` per dimension): Augmented leads.
    PerCell,
    /// One cell per family, so each table is 1 x 1 and learns per family edge: Dijkstra leads.
    OneCellPerFamily,
}

/// Where one edge's table sits in [`TransitionWeights::values`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TableInfo {
    /// The family edge.
    pub edge: EdgeId,
    /// Its source family.
    pub from: FamilyId,
    /// Its destination family.
    pub to: FamilyId,
    /// Number of source cells (rows).
    pub rows: u32,
    /// Number of destination cells (columns).
    pub cols: u32,
    /// Index of entry (0, 0) in the flat values.
    pub offset: usize,
}

impl TableInfo {
    /// Number of entries, `rows * cols`.
    #[must_use]
    pub fn len(&self) -> usize {
        self.rows as usize * self.cols as usize
    }

    /// Whether the table is empty (never: every grid has at least one cell).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Index in the flat values of the pair (`from_cell`, `to_cell`), unchecked.
    #[must_use]
    pub fn index(&self, from_cell: CellIndex, to_cell: CellIndex) -> usize {
        self.offset + from_cell.index() * self.cols as usize + to_cell.index()
    }
}

/// The transition weights of every edge of one graph.
#[derive(Debug, Clone, PartialEq)]
pub struct TransitionWeights {
    config: WeightConfig,
    layout: CellLayout,
    shape: u64,
    grids: Vec<CellGrid>,
    tables: Vec<TableInfo>,
    values: Vec<f64>,
}

impl TransitionWeights {
    /// Weights over each family's own cells ([`CellLayout::PerCell`]), all at the base weight.
    ///
    /// # Errors
    /// [`WeightError::Config`] for an invalid config; [`WeightError::TooLarge`].
    pub fn new(graph: &TransitionGraph, config: WeightConfig) -> Result<Self, WeightError> {
        Self::with_layout(graph, config, CellLayout::PerCell)
    }

    /// Weights with one cell per family ([`CellLayout::OneCellPerFamily`]).
    ///
    /// # Errors
    /// [`WeightError::Config`] for an invalid config.
    pub fn one_cell_per_family(
        graph: &TransitionGraph,
        config: WeightConfig,
    ) -> Result<Self, WeightError> {
        Self::with_layout(graph, config, CellLayout::OneCellPerFamily)
    }

    /// Weights for `graph` with the given layout, all at the base weight.
    ///
    /// # Errors
    /// [`WeightError::Config`] for an invalid config; [`WeightError::TooLarge`].
    pub fn with_layout(
        graph: &TransitionGraph,
        config: WeightConfig,
        layout: CellLayout,
    ) -> Result<Self, WeightError> {
        config.validate()?;
        Self::size_for(graph, layout)?;
        let grids: Vec<CellGrid> = graph
            .families()
            .iter()
            .map(|f| match layout {
                CellLayout::PerCell => *f.grid(),
                CellLayout::OneCellPerFamily => CellGrid::single_cell(f.dim()),
            })
            .collect();
        let mut tables = Vec::with_capacity(graph.edge_count());
        let mut total: u64 = 0;
        for (edge, from, to) in graph.edges() {
            let rows = grids[from.index()].cell_count();
            let cols = grids[to.index()].cell_count();
            let offset = total as usize;
            // Bounded by MAX_TABLE_ENTRIES (size_for above).
            total += u64::from(rows) * u64::from(cols);
            tables.push(TableInfo {
                edge,
                from,
                to,
                rows,
                cols,
                offset,
            });
        }
        Ok(Self {
            config,
            layout,
            shape: graph.shape_id(),
            grids,
            tables,
            values: vec![config.base_weight; total as usize],
        })
    }

    /// The sizes weights of `graph` in `layout` would have, computed without allocating.
    ///
    /// # Errors
    /// [`WeightError::TooManyCells`] past [`MAX_TOTAL_CELLS`], [`WeightError::TooLarge`]
    /// past [`MAX_TABLE_ENTRIES`].
    pub fn size_for(graph: &TransitionGraph, layout: CellLayout) -> Result<TableSize, WeightError> {
        let cells_of = |f: FamilyId| -> u64 {
            match layout {
                CellLayout::PerCell => graph
                    .family(f)
                    .map_or(1, |fam| u64::from(fam.grid().cell_count())),
                CellLayout::OneCellPerFamily => 1,
            }
        };
        let cells: u64 = graph.families().iter().map(|f| cells_of(f.id())).sum();
        if cells > MAX_TOTAL_CELLS {
            return Err(WeightError::TooManyCells {
                cells,
                limit: MAX_TOTAL_CELLS,
            });
        }
        let mut entries: u64 = 0;
        for (_, from, to) in graph.edges() {
            entries += cells_of(from) * cells_of(to);
            if entries > MAX_TABLE_ENTRIES {
                return Err(WeightError::TooLarge {
                    entries,
                    limit: MAX_TABLE_ENTRIES,
                });
            }
        }
        Ok(TableSize { cells, entries })
    }

    /// The configuration in force.
    #[must_use]
    pub fn config(&self) -> &WeightConfig {
        &self.config
    }

    /// The cell layout.
    #[must_use]
    pub fn layout(&self) -> CellLayout {
        self.layout
    }

    /// The [`TransitionGraph::shape_id`] of the graph these weights were built for.
    #[must_use]
    pub fn shape_id(&self) -> u64 {
        self.shape
    }

    /// Whether these weights were built for a graph of this shape.
    #[must_use]
    pub fn fits(&self, graph: &TransitionGraph) -> bool {
        self.shape == graph.shape_id()
    }

    /// The grid the weights use for a family (its own, or one cell).
    ///
    /// # Errors
    /// [`GraphError::UnknownFamily`].
    pub fn grid(&self, family: FamilyId) -> Result<&CellGrid, GraphError> {
        self.grids
            .get(family.index())
            .ok_or(GraphError::UnknownFamily(family))
    }

    /// The grids of all families, indexed by [`FamilyId::index`].
    #[must_use]
    pub fn grids(&self) -> &[CellGrid] {
        &self.grids
    }

    /// Where an edge's table sits.
    ///
    /// # Errors
    /// [`GraphError::UnknownEdge`].
    pub fn table_info(&self, edge: EdgeId) -> Result<TableInfo, GraphError> {
        self.tables
            .get(edge.index())
            .copied()
            .ok_or(GraphError::UnknownEdge(edge))
    }

    /// All tables in [`EdgeId`] order.
    #[must_use]
    pub fn tables(&self) -> &[TableInfo] {
        &self.tables
    }

    /// One edge's table, row-major (row = source cell, column = destination cell).
    ///
    /// # Errors
    /// [`GraphError::UnknownEdge`].
    pub fn table(&self, edge: EdgeId) -> Result<&[f64], GraphError> {
        let info = self.table_info(edge)?;
        Ok(&self.values[info.offset..info.offset + info.len()])
    }

    /// All weights, edge after edge in [`EdgeId`] order, each table row-major.
    #[must_use]
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    pub(crate) fn values_mut(&mut self) -> &mut [f64] {
        &mut self.values
    }

    /// The weight of the pair (`from_cell`, `to_cell`) of an edge.
    ///
    /// # Errors
    /// [`GraphError::UnknownEdge`]; [`GraphError::Grid`] for a cell out of range.
    pub fn weight(
        &self,
        edge: EdgeId,
        from_cell: CellIndex,
        to_cell: CellIndex,
    ) -> Result<f64, GraphError> {
        let info = self.checked(edge, from_cell, Some(to_cell))?;
        Ok(self.values[info.index(from_cell, to_cell)])
    }

    fn checked(
        &self,
        edge: EdgeId,
        from_cell: CellIndex,
        to_cell: Option<CellIndex>,
    ) -> Result<TableInfo, GraphError> {
        let info = self.table_info(edge)?;
        self.check_cell(info.from, from_cell)?;
        if let Some(cell) = to_cell {
            self.check_cell(info.to, cell)?;
        }
        Ok(info)
    }

    /// `cell` checked against the grid of `family`.
    fn check_cell(&self, family: FamilyId, cell: CellIndex) -> Result<(), GraphError> {
        self.grids[family.index()]
            .check_cell(cell)
            .map_err(|error| GraphError::Grid { family, error })
    }

    /// Records the outcome of an attempt along `edge` from source co-parameter
    /// `from_theta` to destination cell `to_cell` (cells of these weights'
    /// grids), or to any cell of the destination when `to_cell` is `None`:
    /// adds the outcome's penalty with drop-off (see [`WeightConfig`]).
    ///
    /// # Errors
    /// [`GraphError::UnknownEdge`]; [`GraphError::Grid`] for a bad theta or cell.
    pub fn record(
        &mut self,
        edge: EdgeId,
        from_theta: &[f64],
        to_cell: Option<CellIndex>,
        outcome: Outcome,
    ) -> Result<(), GraphError> {
        let info = self.table_info(edge)?;
        let from_cell = self.grids[info.from.index()]
            .cell_of(from_theta)
            .map_err(|error| GraphError::Grid {
                family: info.from,
                error,
            })?;
        self.record_cells(edge, from_cell, to_cell, outcome)
    }

    /// [`record`](Self::record) with the source given as a cell.
    ///
    /// # Errors
    /// [`GraphError::UnknownEdge`]; [`GraphError::Grid`] for a cell out of range.
    pub fn record_cells(
        &mut self,
        edge: EdgeId,
        from_cell: CellIndex,
        to_cell: Option<CellIndex>,
        outcome: Outcome,
    ) -> Result<(), GraphError> {
        let penalty = self.config.penalty(outcome);
        self.add_penalty(edge, from_cell, to_cell, penalty)
    }

    /// Adds an arbitrary non-negative `penalty` with the configured drop-off.
    /// A negative or non-finite penalty is ignored, so weights stay finite and
    /// strictly positive.
    ///
    /// # Errors
    /// [`GraphError::UnknownEdge`]; [`GraphError::Grid`] for a cell out of range.
    pub fn add_penalty(
        &mut self,
        edge: EdgeId,
        from_cell: CellIndex,
        to_cell: Option<CellIndex>,
        penalty: f64,
    ) -> Result<(), GraphError> {
        let info = self.checked(edge, from_cell, to_cell)?;
        if !(penalty.is_finite() && penalty > 0.0) {
            return Ok(());
        }
        let (from, to) = (self.grids[info.from.index()], self.grids[info.to.index()]);
        let table = &mut self.values[info.offset..info.offset + info.len()];
        spread_penalty(table, &from, &to, from_cell, to_cell, penalty, &self.config).map_err(
            |error| GraphError::Grid {
                family: info.from,
                error,
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn two_bars(cells: u32) -> (TransitionGraph, EdgeId) {
        let mut g = TransitionGraph::new();
        let a = g.add_family_with_cells("A", 1, cells).unwrap();
        let b = g.add_family_with_cells("B", 1, cells).unwrap();
        let e = g.add_edge(a, b).unwrap();
        g.add_edge(b, a).unwrap();
        (g, e)
    }

    fn close(got: f64, want: f64) {
        assert!((got - want).abs() < 1e-12, "got {got}, want {want}");
    }

    #[test]
    fn cells_1024_refused_before_allocation() {
        // 1024 cells per dimension: a 2-D family has 2^20 cells, an edge from a 1-D
        // family into it 2^30 entries (8 GiB). Refused from the sizes, nothing allocated.
        let mut g = TransitionGraph::with_default_cells(1024).unwrap();
        let a = g.add_family("A", 1).unwrap();
        let b = g.add_family("B", 2).unwrap();
        g.add_edge(a, b).unwrap();
        assert!(matches!(
            TransitionWeights::size_for(&g, CellLayout::PerCell),
            Err(WeightError::TooLarge { limit, .. }) if limit == MAX_TABLE_ENTRIES
        ));
        assert!(matches!(
            TransitionWeights::new(&g, WeightConfig::default()),
            Err(WeightError::TooLarge { .. })
        ));
        // One cell per family: 1 entry.
        assert_eq!(
            TransitionWeights::size_for(&g, CellLayout::OneCellPerFamily).unwrap(),
            TableSize {
                cells: 2,
                entries: 1
            }
        );
        // Five 2^20-cell families exceed the cells budget even without edges.
        let mut g = TransitionGraph::with_default_cells(1024).unwrap();
        for i in 0..5 {
            g.add_family(format!("F{i}"), 2).unwrap();
        }
        assert!(matches!(
            TransitionWeights::size_for(&g, CellLayout::PerCell),
            Err(WeightError::TooManyCells { cells, .. }) if cells == 5 << 20
        ));
    }

    #[test]
    fn starts_at_base_weight_with_edge_sized_tables() {
        let (g, f) = TransitionGraph::from_lists(
            &[("A", 2, 10), ("B", 1, 10), ("C", 0, 10)],
            &[(0, 1), (1, 2)],
        )
        .unwrap();
        let (ab, bc) = (g.edge(f[0], f[1]).unwrap(), g.edge(f[1], f[2]).unwrap());
        let cfg = WeightConfig {
            base_weight: 2.5,
            ..Default::default()
        };
        let w = TransitionWeights::new(&g, cfg).unwrap();
        assert_eq!(w.table(ab).unwrap().len(), 100 * 10);
        assert_eq!(w.table(bc).unwrap().len(), 10);
        assert_eq!(w.values().len(), 1010);
        assert!(w.values().iter().all(|&v| v == 2.5));
        assert_eq!(w.table_info(bc).unwrap().offset, 1000);
        let one = TransitionWeights::one_cell_per_family(&g, cfg).unwrap();
        assert_eq!(one.values().len(), 2);
        assert!(
            TransitionWeights::new(
                &g,
                WeightConfig {
                    spread: -1.0,
                    ..cfg
                }
            )
            .is_err()
        );
    }

    #[test]
    fn penalty_and_drop_off_on_a_hand_computed_table() {
        // 5 x 5 table, no transition (10) at pair (2, 2); spread 1, cutoff 1%.
        let (g, e) = two_bars(5);
        let mut w = TransitionWeights::new(&g, WeightConfig::default()).unwrap();
        w.record(e, &[0.5], Some(CellIndex(2)), Outcome::NoTransition)
            .unwrap();
        let t = w.table(e).unwrap();
        let at = |r: usize, c: usize| t[r * 5 + c];
        assert_eq!(at(2, 2), 11.0);
        close(at(2, 1), 4.678_794_411_714_423); // 1 + 10 e^-1
        close(at(1, 2), 4.678_794_411_714_423);
        close(at(1, 1), 3.431_167_344_342_141_8); // 1 + 10 e^-sqrt 2
        close(at(2, 0), 2.353_352_832_366_127_2); // 1 + 10 e^-2
        close(at(0, 1), 2.068_779_256_603_857_4); // 1 + 10 e^-sqrt 5
        close(at(0, 0), 1.591_057_465_619_562_2); // 1 + 10 e^-sqrt 8
        close(at(4, 4), 1.591_057_465_619_562_2);
        // The other edge is untouched.
        assert!(w.table(EdgeId(1)).unwrap().iter().all(|&v| v == 1.0));
    }

    #[test]
    fn the_cutoff_drops_shares_below_one_percent() {
        // 10 x 10 table, success (3) at (0, 0): e^-r >= 0.01 iff r <= ln 100 = 4.605.
        let (g, e) = two_bars(10);
        let mut w = TransitionWeights::new(&g, WeightConfig::default()).unwrap();
        w.record_cells(e, CellIndex(0), Some(CellIndex(0)), Outcome::Success)
            .unwrap();
        let t = w.table(e).unwrap();
        let at = |r: usize, c: usize| t[r * 10 + c];
        assert_eq!(at(0, 0), 4.0);
        close(at(4, 0), 1.0 + 3.0 * (-4.0f64).exp()); // r = 4
        close(at(4, 2), 1.0 + 3.0 * (-(20.0f64).sqrt()).exp()); // r = 4.47
        close(at(3, 3), 1.0 + 3.0 * (-(18.0f64).sqrt()).exp()); // r = 4.24
        assert_eq!(at(5, 0), 1.0); // r = 5: e^-5 = 0.0067 < 1%
        assert_eq!(at(4, 3), 1.0); // r = 5
        assert_eq!(at(9, 9), 1.0);
    }

    #[test]
    fn penalties_accumulate_and_outcomes_differ() {
        let (g, e) = two_bars(3);
        let cfg = WeightConfig {
            spread: 0.0,
            ..Default::default()
        };
        let mut w = TransitionWeights::new(&g, cfg).unwrap();
        let pair = (CellIndex(1), Some(CellIndex(2)));
        w.record_cells(e, pair.0, pair.1, Outcome::Success).unwrap();
        w.record_cells(e, pair.0, pair.1, Outcome::PlanningFailed)
            .unwrap();
        w.record_cells(e, pair.0, pair.1, Outcome::NoTransition)
            .unwrap();
        assert_eq!(w.weight(e, CellIndex(1), CellIndex(2)).unwrap(), 19.0);
        // spread 0: nothing else moved.
        assert_eq!(w.values().iter().filter(|&&v| v != 1.0).count(), 1);
    }

    #[test]
    fn mixed_dimensions_use_the_joint_grid() {
        // A: d = 0 (one cell); B: d = 2, 3 x 3. The distance is over B's axes only.
        let mut g = TransitionGraph::new();
        let a = g.add_family("A", 0).unwrap();
        let b = g.add_family_with_cells("B", 2, 3).unwrap();
        let e = g.add_edge(a, b).unwrap();
        let mut w = TransitionWeights::new(&g, WeightConfig::default()).unwrap();
        // Destination cell (1, 2) = linear 5.
        w.record(e, &[], Some(CellIndex(5)), Outcome::PlanningFailed)
            .unwrap();
        let t = w.table(e).unwrap();
        assert_eq!(t.len(), 9);
        assert_eq!(t[5], 6.0);
        close(t[2], 1.0 + 5.0 * (-1.0f64).exp()); // (0, 2): r = 1
        close(t[1], 1.0 + 5.0 * (-(2.0f64).sqrt()).exp()); // (0, 1): r = sqrt 2
        close(t[3], 1.0 + 5.0 * (-2.0f64).exp()); // (1, 0): r = 2
        close(t[6], 1.0 + 5.0 * (-(5.0f64).sqrt()).exp()); // (2, 0): r = sqrt 5
    }

    #[test]
    fn any_destination_spreads_over_source_distance_only() {
        let (g, e) = two_bars(4);
        let mut w = TransitionWeights::new(&g, WeightConfig::default()).unwrap();
        w.record_cells(e, CellIndex(1), None, Outcome::NoTransition)
            .unwrap();
        let t = w.table(e).unwrap();
        for col in 0..4 {
            assert_eq!(t[4 + col], 11.0);
            close(t[col], 1.0 + 10.0 * (-1.0f64).exp());
            close(t[12 + col], 1.0 + 10.0 * (-2.0f64).exp());
        }
    }

    #[test]
    fn bad_input_is_an_error_not_a_panic() {
        let (g, e) = two_bars(4);
        let mut w = TransitionWeights::new(&g, WeightConfig::default()).unwrap();
        assert!(w.record(EdgeId(5), &[0.5], None, Outcome::Success).is_err());
        assert!(w.record(e, &[f64::NAN], None, Outcome::Success).is_err());
        assert!(w.record(e, &[0.5, 0.5], None, Outcome::Success).is_err());
        assert!(
            w.record(e, &[0.5], Some(CellIndex(4)), Outcome::Success)
                .is_err()
        );
        assert!(w.weight(e, CellIndex(4), CellIndex(0)).is_err());
        w.add_penalty(e, CellIndex(0), None, f64::NAN).unwrap();
        w.add_penalty(e, CellIndex(0), None, -3.0).unwrap();
        assert!(w.values().iter().all(|&v| v == 1.0));
    }

    #[test]
    fn weights_stay_finite_and_positive_after_a_million_updates() {
        let mut g = TransitionGraph::new();
        let fams = [
            g.add_family_with_cells("A", 1, 10).unwrap(),
            g.add_family("B", 0).unwrap(),
            g.add_family_with_cells("C", 2, 3).unwrap(),
        ];
        for &a in &fams {
            for &b in &fams {
                if a != b {
                    g.add_edge(a, b).unwrap();
                }
            }
        }
        let mut w = TransitionWeights::new(&g, WeightConfig::default()).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let outcomes = [
            Outcome::Success,
            Outcome::PlanningFailed,
            Outcome::NoTransition,
        ];
        let mut theta = Vec::new();
        for _ in 0..1_000_000 {
            let edge = EdgeId(rng.random_range(0..g.edge_count() as u32));
            let (from, to) = g.edge_endpoints(edge).unwrap();
            theta.clear();
            theta.extend((0..g.family(from).unwrap().dim()).map(|_| rng.random::<f64>()));
            let cells = g.family(to).unwrap().cell_count();
            let to_cell = if rng.random_bool(0.9) {
                Some(CellIndex(rng.random_range(0..cells)))
            } else {
                None
            };
            let outcome = outcomes[rng.random_range(0..3)];
            w.record(edge, &theta, to_cell, outcome).unwrap();
        }
        assert!(w.values().iter().all(|v| v.is_finite() && *v > 0.0));
        assert!(w.values().iter().all(|&v| v >= 1.0));
    }
}
