//! The loader's shared checks: an error naming its item, finite numbers, non-empty
//! intervals, positive sizes, and family names looked up in the graph.

use super::Builder;
use crate::scene::SceneError;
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

    /// Every number of `v` (called `what`) is finite.
    pub(super) fn finite(&self, item: &str, what: &str, v: &[f64]) -> Result<(), SceneError> {
        match v.iter().find(|x| !x.is_finite()) {
            Some(x) => Err(self.err(item, format!("{what} must be a finite number, got {x}"))),
            None => Ok(()),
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

    /// `v` (called `what`) is a finite number > 0.
    pub(super) fn positive(&self, item: &str, what: &str, v: f64) -> Result<(), SceneError> {
        if v > 0.0 && v.is_finite() {
            Ok(())
        } else {
            Err(self.err(item, format!("{what} must be a finite number > 0, got {v}")))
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
