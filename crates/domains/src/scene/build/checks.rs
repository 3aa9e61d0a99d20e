//! The loader's shared checks: an error naming its item, numbers within the scene scale,
//! non-empty intervals, positive sizes, counts and cells within their limits
//! ([`limits`](crate::scene::limits)), and family names looked up in the graph.

use super::Builder;
use crate::problem::NamedSegment;
use crate::scene::SceneError;
use crate::scene::format::{EndEffectorFile, SegmentFile};
use crate::scene::limits::{MAX_CELLS_PER_DIM, MAX_COORDINATE};
use crate::scene::spatial_format::{LinkPointFile, ObjectFile};
use crate::spatial::Segment3;
use std::collections::HashSet;
use transition_graph::TransitionGraph;

/// A thing a scene refers to by name (a bar, a surface or an end-effector, in 2-D or 3-D,
/// as built or as written in the file).
pub(super) trait Named {
    /// Its name in the file.
    fn name(&self) -> &str;
}

/// `Named` for the types whose name is their `name` field.
macro_rules! named_by_field {
    ($($t:ty),*) => {$(
        impl Named for $t {
            fn name(&self) -> &str {
                &self.name
            }
        }
    )*};
}

named_by_field!(
    NamedSegment,
    Segment3,
    EndEffectorFile,
    LinkPointFile,
    ObjectFile
);

impl<const N: usize> Named for SegmentFile<N> {
    fn name(&self) -> &str {
        &self.name
    }
}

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

    /// The items of a list with unique names, each built by `build` from its item text
    /// (`"{what} '{name}'"`) and itself; an item whose name came before is "defined twice".
    pub(super) fn uniquely_named<'v, T: Named, U>(
        &self,
        what: &str,
        v: &'v [T],
        mut build: impl FnMut(&str, &'v T) -> Result<U, SceneError>,
    ) -> Result<Vec<U>, SceneError> {
        let mut seen = HashSet::new();
        v.iter()
            .map(|x| {
                let n = x.name();
                let item = format!("{what} '{n}'");
                if !seen.insert(n) {
                    return Err(self.err(&item, "defined twice"));
                }
                build(&item, x)
            })
            .collect()
    }

    /// Named segments of either dimension (`what` = "bar" or "surface"): unique names,
    /// finite end points, non-zero `length` (of `to - from`).
    pub(super) fn checked_segments<'v, const N: usize>(
        &self,
        what: &str,
        v: &'v [SegmentFile<N>],
        length: impl Fn([f64; N], [f64; N]) -> f64,
    ) -> Result<Vec<&'v SegmentFile<N>>, SceneError> {
        self.uniquely_named(what, v, |item, s| {
            self.finite(item, "end point", &[s.from, s.to].concat())?;
            if length(s.from, s.to) < 1e-9 {
                return Err(self.err(item, "has zero length (from == to)"));
            }
            Ok(s)
        })
    }

    /// The thing called `name` among `v` (`what` = "bar" or "surface").
    pub(super) fn named<'v, T: Named>(
        &self,
        item: &str,
        what: &str,
        v: &'v [T],
        name: &str,
    ) -> Result<&'v T, SceneError> {
        v.iter()
            .find(|s| s.name() == name)
            .ok_or_else(|| self.err(item, format!("unknown {what} '{name}'")))
    }

    /// The things of `v` a rule chooses by `names` (all of them when it names none).
    pub(super) fn chosen<'v, T: Named>(
        &self,
        item: &str,
        what: &str,
        v: &'v [T],
        names: Option<&[String]>,
    ) -> Result<Vec<&'v T>, SceneError> {
        match names {
            None => Ok(v.iter().collect()),
            Some(names) => names.iter().map(|n| self.named(item, what, v, n)).collect(),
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
