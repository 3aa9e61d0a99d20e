//! The loader's shared checks: an error naming its item, numbers within the scene scale,
//! non-empty intervals, positive sizes, counts and cells within their limits
//! ([`limits`](crate::scene::limits)), and family names looked up in the graph.

use super::Builder;
use crate::scene::SceneError;
use crate::scene::limits::{MAX_CELLS_PER_DIM, MAX_COORDINATE};
use transition_graph::TransitionGraph;

impl Builder<'_> {
    /// An [`SceneError::Invalid`] about `item` in this file.
    pub(super) fn err(&self, item: impl Into<String>, message: impl Into<String>) -> SceneError {
        SceneError::Invalid {
            file: self.file.to_string(),
            item: item.into(),
            message: message.into(),
        }
    }

    /// Every number of `v` (called `what`) is finite and within the scene scale,
    /// |x| <= [`MAX_COORDINATE`].
    pub(super) fn finite(&self, item: &str, what: &str, v: &[f64]) -> Result<(), SceneError> {
        // NaN fails `is_finite`, so it is caught with the infinities.
        match v
            .iter()
            .find(|x| !x.is_finite() || x.abs() > MAX_COORDINATE)
        {
            Some(x) if !x.is_finite() => {
                Err(self.err(item, format!("{what} must be a finite number, got {x}")))
            }
            Some(x) => Err(self.err(item, out_of_scale(what, *x))),
            None => Ok(()),
        }
    }

    /// `n` things called `what` are at most `limit`.
    pub(super) fn count(
        &self,
        item: &str,
        what: &str,
        n: usize,
        limit: usize,
    ) -> Result<(), SceneError> {
        if n <= limit {
            Ok(())
        } else {
            Err(self.err(item, format!("{n} {what}, at most {limit} are supported")))
        }
    }

    /// A number of cells per dimension (`None`: not given) is 1 to [`MAX_CELLS_PER_DIM`].
    pub(super) fn cells(&self, item: &str, cells: Option<u32>) -> Result<(), SceneError> {
        match cells {
            Some(c) if !(1..=MAX_CELLS_PER_DIM).contains(&c) => Err(self.err(
                item,
                format!("cells = {c}: cells per dimension must be 1 to {MAX_CELLS_PER_DIM}"),
            )),
            _ => Ok(()),
        }
    }

    /// `l` (called `what`) is a finite, non-empty interval.
    pub(super) fn interval(
        &self,
        item: &str,
        what: &str,
        l: [f64; 2],
    ) -> Result<(f64, f64), SceneError> {
        self.finite(item, what, &l)?;
        if l[0] > l[1] {
            return Err(self.err(
                item,
                format!("{what} [{}, {}] is empty (lower > upper)", l[0], l[1]),
            ));
        }
        Ok((l[0], l[1]))
    }

    /// `v` (called `what`) is a finite number > 0, at most [`MAX_COORDINATE`].
    pub(super) fn positive(&self, item: &str, what: &str, v: f64) -> Result<(), SceneError> {
        if !(v > 0.0 && v.is_finite()) {
            Err(self.err(item, format!("{what} must be a finite number > 0, got {v}")))
        } else if v > MAX_COORDINATE {
            Err(self.err(item, out_of_scale(what, v)))
        } else {
            Ok(())
        }
    }

    /// The index of the family called `name` in `graph`.
    pub(super) fn family(
        &self,
        graph: &TransitionGraph,
        item: &str,
        name: &str,
    ) -> Result<usize, SceneError> {
        graph
            .family_by_name(name)
            .map(|id| id.index())
            .ok_or_else(|| self.err(item, format!("unknown family '{name}'")))
    }
}

/// The message for a finite number `x` (called `what`) beyond the scene scale.
fn out_of_scale(what: &str, x: f64) -> String {
    format!(
        "{what} is {x:e}: numbers of a scene must be within ±{MAX_COORDINATE:e} (the scene \
         scale, so that the f32 collision geometry stays finite)"
    )
}
