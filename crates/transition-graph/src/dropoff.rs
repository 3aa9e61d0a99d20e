//! The update rule's geometry: a penalty lands on one (source cell,
//! destination cell) pair of an edge's table and, with exponential drop-off
//! over the cell-grid distance, on the pairs around it.
//!
//! A pair is a point of the joint `(d_A + d_B)`-dimensional integer grid
//! (the source cell's multi-index followed by the destination cell's); the
//! cell-grid distance is the Euclidean distance between two such points.
//! When the destination is "any cell" the destination axes do not count:
//! every destination cell gets the share of its source-cell distance.

use crate::{CellGrid, CellIndex, GridError, WeightConfig};

/// Largest squared distance whose shares are memoised per call.
const MEMO_LIMIT: u64 = 1 << 16;

/// Adds `penalty * config.drop_off(r)` to every entry of `table` (row-major,
/// `from.cell_count()` rows by `to.cell_count()` columns) at cell-grid
/// distance `r` from `(from_cell, to_cell)`.
pub(crate) fn spread_penalty(
    table: &mut [f64],
    from: &CellGrid,
    to: &CellGrid,
    from_cell: CellIndex,
    to_cell: Option<CellIndex>,
    penalty: f64,
    config: &WeightConfig,
) -> Result<(), GridError> {
    let (da, db) = (from.dim(), to.dim());
    let axes = da + db;
    let mut centre = vec![0u32; axes];
    from.multi_index(from_cell, &mut centre[..da])?;
    if let Some(cell) = to_cell {
        to.multi_index(cell, &mut centre[da..])?;
    }
    let counted = |axis: usize| axis < da || to_cell.is_some();
    let size = |axis: usize| {
        if axis < da {
            from.cells_per_dim()
        } else {
            to.cells_per_dim()
        }
    };
    // Offsets beyond the reach on any one axis are beyond it in the norm too.
    let reach = config.reach();
    let box_half = if reach.is_finite() {
        reach.ceil().min(f64::from(u32::MAX)) as u32
    } else {
        u32::MAX
    };
    let (mut lo, mut hi) = (vec![0u32; axes], vec![0u32; axes]);
    for axis in 0..axes {
        let last = size(axis) - 1;
        if counted(axis) {
            lo[axis] = centre[axis].saturating_sub(box_half);
            hi[axis] = centre[axis].saturating_add(box_half).min(last);
        } else {
            hi[axis] = last;
        }
    }
    // The squared distance is an integer: memoise the share per value.
    let max_r2: u64 = (0..axes)
        .filter(|&a| counted(a))
        .map(|a| {
            let d = u64::from((centre[a] - lo[a]).max(hi[a] - centre[a]));
            d * d
        })
        .sum();
    let mut memo = if max_r2 <= MEMO_LIMIT {
        vec![f64::NAN; max_r2 as usize + 1]
    } else {
        Vec::new()
    };
    let cols = to.cell_count() as usize;
    let mut at = lo.clone();
    loop {
        let mut r2: u64 = 0;
        for axis in (0..axes).filter(|&a| counted(a)) {
            let d = u64::from(at[axis].abs_diff(centre[axis]));
            r2 += d * d;
        }
        let factor = match memo.get_mut(r2 as usize) {
            Some(slot) if !slot.is_nan() => *slot,
            Some(slot) => {
                *slot = config.drop_off((r2 as f64).sqrt());
                *slot
            }
            None => config.drop_off((r2 as f64).sqrt()),
        };
        if factor > 0.0 {
            let row = at[..da].iter().fold(0usize, |acc, &k| {
                acc * from.cells_per_dim() as usize + k as usize
            });
            let col = at[da..].iter().fold(0usize, |acc, &k| {
                acc * to.cells_per_dim() as usize + k as usize
            });
            table[row * cols + col] += penalty * factor;
        }
        // Odometer step, last axis fastest.
        let mut axis = axes;
        loop {
            if axis == 0 {
                return Ok(());
            }
            axis -= 1;
            if at[axis] < hi[axis] {
                at[axis] += 1;
                break;
            }
            at[axis] = lo[axis];
        }
    }
}
