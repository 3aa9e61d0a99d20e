//! The co-parameter grid of one family: [0, 1]^d split into `cells_per_dim`
//! equal intervals per axis, the map theta -> cell, and the box of a cell.
//!
//! Cell `k` of an axis with `n` cells is `[k / n, (k + 1) / n)`, and the last
//! cell also holds `1`. The boundaries are computed once, as `k as f64 / n as
//! f64`, and [`CellGrid::cell_of`] is exact with respect to them: a theta
//! inside [`CellGrid::cell_bounds`] always maps back to that cell. A grid of
//! dimension 0 has exactly one cell, [`CellIndex(0)`](CellIndex).

use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::{CellIndex, GridError};

/// The most cells one family may have (`cells_per_dim ^ dim`).
pub const MAX_CELLS_PER_FAMILY: u32 = 1 << 20;

/// The co-parameter grid of a family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "GridSpec", into = "GridSpec")]
pub struct CellGrid {
    dim: u32,
    cells_per_dim: u32,
    cell_count: u32,
}

/// The serialised form of a [`CellGrid`]: validated on the way in.
#[derive(Serialize, Deserialize)]
struct GridSpec {
    dim: u32,
    cells_per_dim: u32,
}

impl TryFrom<GridSpec> for CellGrid {
    type Error = GridError;
    fn try_from(spec: GridSpec) -> Result<Self, GridError> {
        CellGrid::new(spec.dim as usize, spec.cells_per_dim)
    }
}

impl From<CellGrid> for GridSpec {
    fn from(grid: CellGrid) -> Self {
        GridSpec {
            dim: grid.dim,
            cells_per_dim: grid.cells_per_dim,
        }
    }
}

impl CellGrid {
    /// A grid of dimension `dim` with `cells_per_dim` cells per axis.
    ///
    /// # Errors
    /// [`GridError::ZeroCells`] when `dim > 0` and `cells_per_dim == 0`;
    /// [`GridError::TooManyCells`] past [`MAX_CELLS_PER_FAMILY`].
    pub fn new(dim: usize, cells_per_dim: u32) -> Result<Self, GridError> {
        let too_many = GridError::TooManyCells {
            dim,
            cells_per_dim,
            limit: MAX_CELLS_PER_FAMILY,
        };
        if dim > 0 && cells_per_dim == 0 {
            return Err(GridError::ZeroCells);
        }
        let dim_u32 = u32::try_from(dim).map_err(|_| too_many.clone())?;
        let mut count: u64 = 1;
        for _ in 0..dim {
            count *= u64::from(cells_per_dim);
            if count > u64::from(MAX_CELLS_PER_FAMILY) {
                return Err(too_many);
            }
        }
        Ok(Self {
            dim: dim_u32,
            cells_per_dim,
            // Bounded by MAX_CELLS_PER_FAMILY above.
            cell_count: count as u32,
        })
    }

    /// A grid of dimension `dim` with a single cell covering all of [0, 1]^d.
    #[must_use]
    pub fn single_cell(dim: usize) -> Self {
        Self {
            dim: u32::try_from(dim).unwrap_or(u32::MAX),
            cells_per_dim: 1,
            cell_count: 1,
        }
    }

    /// The co-parameter dimension d.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.dim as usize
    }

    /// Cells per axis.
    #[must_use]
    pub fn cells_per_dim(&self) -> u32 {
        self.cells_per_dim
    }

    /// Number of cells, `cells_per_dim ^ dim` (1 when `dim == 0`).
    #[must_use]
    pub fn cell_count(&self) -> u32 {
        self.cell_count
    }

    /// Whether `cell` is a cell of this grid.
    #[must_use]
    pub fn contains(&self, cell: CellIndex) -> bool {
        cell.0 < self.cell_count
    }

    /// Checks `cell` is a cell of this grid.
    ///
    /// # Errors
    /// [`GridError::CellOutOfRange`].
    pub fn check_cell(&self, cell: CellIndex) -> Result<(), GridError> {
        if self.contains(cell) {
            Ok(())
        } else {
            Err(GridError::CellOutOfRange {
                cell,
                count: self.cell_count,
            })
        }
    }

    /// The lower boundary of interval `k` on any axis (`k = cells_per_dim` gives 1).
    fn boundary(&self, k: u32) -> f64 {
        f64::from(k) / f64::from(self.cells_per_dim)
    }

    /// The interval of one coordinate already known to be in [0, 1].
    fn axis_cell(&self, t: f64) -> u32 {
        let n = self.cells_per_dim;
        // Truncation is the floor here: t * n is in [0, n].
        let mut k = ((t * f64::from(n)) as u32).min(n - 1);
        // Make the result exact with respect to `boundary`.
        while k > 0 && t < self.boundary(k) {
            k -= 1;
        }
        while k + 1 < n && t >= self.boundary(k + 1) {
            k += 1;
        }
        k
    }

    /// The cell holding co-parameter `theta`.
    ///
    /// # Errors
    /// [`GridError::ThetaLength`] when `theta.len() != dim`;
    /// [`GridError::ThetaOutOfRange`] when a coordinate is outside [0, 1] or NaN.
    pub fn cell_of(&self, theta: &[f64]) -> Result<CellIndex, GridError> {
        if theta.len() != self.dim() {
            return Err(GridError::ThetaLength {
                expected: self.dim(),
                got: theta.len(),
            });
        }
        let mut linear: u32 = 0;
        for (axis, &t) in theta.iter().enumerate() {
            if !(0.0..=1.0).contains(&t) {
                return Err(GridError::ThetaOutOfRange { axis, value: t });
            }
            linear = linear * self.cells_per_dim + self.axis_cell(t);
        }
        Ok(CellIndex(linear))
    }

    /// Writes the per-axis multi-index of `cell` into `out` (length `dim`); axis 0 varies slowest.
    ///
    /// # Errors
    /// [`GridError::CellOutOfRange`]; [`GridError::ThetaLength`] when `out.len() != dim`.
    pub fn multi_index(&self, cell: CellIndex, out: &mut [u32]) -> Result<(), GridError> {
        self.check_cell(cell)?;
        if out.len() != self.dim() {
            return Err(GridError::ThetaLength {
                expected: self.dim(),
                got: out.len(),
            });
        }
        let mut rest = cell.0;
        for slot in out.iter_mut().rev() {
            *slot = rest % self.cells_per_dim;
            rest /= self.cells_per_dim;
        }
        Ok(())
    }

    /// The box `[lower, upper]` of `cell`, one entry per axis. Points in
    /// `[lower, upper)` (and `upper == 1` on the last interval) belong to the cell.
    ///
    /// # Errors
    /// [`GridError::CellOutOfRange`].
    pub fn cell_bounds(&self, cell: CellIndex) -> Result<(Vec<f64>, Vec<f64>), GridError> {
        let mut index = vec![0; self.dim()];
        self.multi_index(cell, &mut index)?;
        let lower = index.iter().map(|&k| self.boundary(k)).collect();
        let upper = index.iter().map(|&k| self.boundary(k + 1)).collect();
        Ok((lower, upper))
    }

    /// A co-parameter drawn uniformly from `cell` (or from all of [0, 1]^d when
    /// `cell` is `None`). The result always maps back to `cell` by [`cell_of`](Self::cell_of).
    ///
    /// # Errors
    /// [`GridError::CellOutOfRange`].
    pub fn sample<R: Rng + ?Sized>(
        &self,
        cell: Option<CellIndex>,
        rng: &mut R,
    ) -> Result<Vec<f64>, GridError> {
        let Some(cell) = cell else {
            return Ok((0..self.dim()).map(|_| rng.random::<f64>()).collect());
        };
        let mut index = vec![0; self.dim()];
        self.multi_index(cell, &mut index)?;
        Ok(index
            .iter()
            .map(|&k| {
                let (lo, hi) = (self.boundary(k), self.boundary(k + 1));
                let t = lo + (hi - lo) * rng.random::<f64>();
                // Rounding may land on the upper boundary: keep the point in its cell.
                if self.axis_cell(t) == k { t } else { lo }
            })
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn dimension_zero_has_one_cell() {
        let grid = CellGrid::new(0, 10).unwrap();
        assert_eq!(grid.cell_count(), 1);
        assert_eq!(grid.cell_of(&[]).unwrap(), CellIndex(0));
        assert_eq!(grid.cell_bounds(CellIndex(0)).unwrap(), (vec![], vec![]));
        assert!(grid.cell_bounds(CellIndex(1)).is_err());
        assert_eq!(CellGrid::new(0, 0).unwrap().cell_count(), 1);
    }

    #[test]
    fn one_is_in_the_last_cell_and_boundaries_go_up() {
        let grid = CellGrid::new(1, 10).unwrap();
        assert_eq!(grid.cell_of(&[1.0]).unwrap(), CellIndex(9));
        assert_eq!(grid.cell_of(&[0.0]).unwrap(), CellIndex(0));
        assert_eq!(grid.cell_of(&[0.1]).unwrap(), CellIndex(1));
        assert_eq!(grid.cell_of(&[0.3]).unwrap(), CellIndex(3));
        assert_eq!(grid.cell_of(&[0.7]).unwrap(), CellIndex(7));
        assert_eq!(grid.cell_of(&[0.099_999]).unwrap(), CellIndex(0));
    }

    #[test]
    fn out_of_range_theta_is_an_error_not_a_clamp() {
        let grid = CellGrid::new(2, 10).unwrap();
        for bad in [-0.0001, 1.0001, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(matches!(
                grid.cell_of(&[0.5, bad]),
                Err(GridError::ThetaOutOfRange { axis: 1, .. })
            ));
        }
        assert!(matches!(
            grid.cell_of(&[0.5]),
            Err(GridError::ThetaLength {
                expected: 2,
                got: 1
            })
        ));
    }

    #[test]
    fn two_dimensional_cells_are_row_major() {
        let grid = CellGrid::new(2, 10).unwrap();
        assert_eq!(grid.cell_count(), 100);
        assert_eq!(grid.cell_of(&[0.25, 0.95]).unwrap(), CellIndex(29));
        let (lo, hi) = grid.cell_bounds(CellIndex(29)).unwrap();
        assert_eq!(lo, vec![0.2, 0.9]);
        assert_eq!(hi, vec![0.3, 1.0]);
    }

    #[test]
    fn boundaries_map_to_their_own_cell_for_awkward_counts() {
        // 1/49 * 49 != 1 in floating point: the naive floor would be wrong.
        for n in 1..200u32 {
            let grid = CellGrid::new(1, n).unwrap();
            for k in 0..n {
                let (lo, _) = grid.cell_bounds(CellIndex(k)).unwrap();
                assert_eq!(grid.cell_of(&lo).unwrap(), CellIndex(k), "n={n} k={k}");
            }
        }
    }

    #[test]
    fn limits_are_checked() {
        assert_eq!(CellGrid::new(1, 0), Err(GridError::ZeroCells));
        assert!(matches!(
            CellGrid::new(7, 10),
            Err(GridError::TooManyCells { .. })
        ));
        assert_eq!(CellGrid::new(6, 10).unwrap().cell_count(), 1_000_000);
    }

    #[test]
    fn samples_stay_in_their_cell() {
        let grid = CellGrid::new(2, 7).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for cell in 0..grid.cell_count() {
            for _ in 0..20 {
                let theta = grid.sample(Some(CellIndex(cell)), &mut rng).unwrap();
                assert_eq!(grid.cell_of(&theta).unwrap(), CellIndex(cell));
            }
        }
        let any = grid.sample(None, &mut rng).unwrap();
        assert!(grid.cell_of(&any).is_ok());
        assert!(grid.sample(Some(CellIndex(49)), &mut rng).is_err());
    }

    #[test]
    fn serde_validates_grids() {
        let grid: CellGrid = serde_json::from_str(r#"{"dim":2,"cells_per_dim":4}"#).unwrap();
        assert_eq!(grid.cell_count(), 16);
        assert!(serde_json::from_str::<CellGrid>(r#"{"dim":1,"cells_per_dim":0}"#).is_err());
    }

    proptest! {
        #[test]
        fn cell_of_lies_in_its_bounds(
            theta in proptest::collection::vec(0.0f64..=1.0, 0..4),
            n in 1u32..25,
        ) {
            let grid = CellGrid::new(theta.len(), n).unwrap();
            let cell = grid.cell_of(&theta).unwrap();
            prop_assert!(grid.contains(cell));
            let (lo, hi) = grid.cell_bounds(cell).unwrap();
            for (axis, &t) in theta.iter().enumerate() {
                prop_assert!(lo[axis] <= t);
                prop_assert!(t < hi[axis] || (t == 1.0 && hi[axis] == 1.0));
            }
            let mut index = vec![0; theta.len()];
            grid.multi_index(cell, &mut index).unwrap();
            let relinear = index.iter().fold(0u32, |acc, &k| acc * n + k);
            prop_assert_eq!(relinear, cell.0);
        }
    }
}
