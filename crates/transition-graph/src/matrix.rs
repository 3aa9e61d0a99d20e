//! Export of one edge's weight table as a matrix for plotting (the paper's Fig. 2b).

use serde::{Deserialize, Serialize};

use crate::{EdgeId, FamilyId, GraphError, TransitionWeights};

/// One edge's weights as a dense matrix: row = source cell, column =
/// destination cell (linear cell indices; for 1-D families these run along
/// the co-parameter, so row `i` is the source interval `[i/n, (i+1)/n)`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EdgeMatrix {
    /// Source family (the x-axis of Fig. 2b).
    pub from: FamilyId,
    /// Destination family (the y-axis of Fig. 2b).
    pub to: FamilyId,
    /// Number of rows (source cells).
    pub rows: u32,
    /// Number of columns (destination cells).
    pub cols: u32,
    /// `rows * cols` weights, row-major.
    pub values: Vec<f64>,
}

impl EdgeMatrix {
    /// The weight at (`row`, `col`), or `None` out of range.
    #[must_use]
    pub fn get(&self, row: u32, col: u32) -> Option<f64> {
        (row < self.rows && col < self.cols)
            .then(|| self.values[row as usize * self.cols as usize + col as usize])
    }

    /// One row (all destination cells of one source cell), or `None` out of range.
    #[must_use]
    pub fn row(&self, row: u32) -> Option<&[f64]> {
        let cols = self.cols as usize;
        (row < self.rows).then(|| &self.values[row as usize * cols..(row as usize + 1) * cols])
    }

    /// The matrix as nested rows.
    #[must_use]
    pub fn to_rows(&self) -> Vec<Vec<f64>> {
        (0..self.rows)
            .filter_map(|r| self.row(r).map(<[f64]>::to_vec))
            .collect()
    }

    /// The matrix as CSV: one line per source cell, one column per destination cell.
    #[must_use]
    pub fn to_csv(&self) -> String {
        let mut out = String::new();
        for r in 0..self.rows {
            if let Some(row) = self.row(r) {
                let line: Vec<String> = row.iter().map(f64::to_string).collect();
                out.push_str(&line.join(","));
                out.push('\n');
            }
        }
        out
    }
}

impl TransitionWeights {
    /// One edge's table as a matrix for plotting.
    ///
    /// # Errors
    /// [`GraphError::UnknownEdge`].
    pub fn edge_matrix(&self, edge: EdgeId) -> Result<EdgeMatrix, GraphError> {
        let info = self.table_info(edge)?;
        Ok(EdgeMatrix {
            from: info.from,
            to: info.to,
            rows: info.rows,
            cols: info.cols,
            values: self.table(edge)?.to_vec(),
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::{CellIndex, EdgeId, Outcome, TransitionGraph, TransitionWeights, WeightConfig};

    #[test]
    fn matrix_matches_the_table() {
        let (g, f) = TransitionGraph::from_lists(&[("A", 1, 3), ("B", 1, 2)], &[(0, 1)]).unwrap();
        let (a, b) = (f[0], f[1]);
        let e = g.edge(a, b).unwrap();
        let cfg = WeightConfig {
            spread: 0.0,
            ..Default::default()
        };
        let mut w = TransitionWeights::new(&g, cfg).unwrap();
        w.record_cells(e, CellIndex(2), Some(CellIndex(1)), Outcome::NoTransition)
            .unwrap();
        let m = w.edge_matrix(e).unwrap();
        assert_eq!((m.rows, m.cols), (3, 2));
        assert_eq!(m.get(2, 1), Some(11.0));
        assert_eq!(m.get(3, 0), None);
        assert_eq!(
            m.to_rows(),
            vec![vec![1.0, 1.0], vec![1.0, 1.0], vec![1.0, 11.0]]
        );
        assert_eq!(m.to_csv(), "1,1\n1,1\n1,11\n");
        assert!(w.edge_matrix(EdgeId(1)).is_err());
    }
}
