//! Step 2: the static world — obstacles (named solids, in collision form) and the named
//! segments that are not obstacles (bars, surfaces).

use super::Builder;
use crate::geometry::{length, sub};
use crate::problem::NamedSegment;
use crate::scene::SceneError;
use crate::scene::format::{SegmentFile, ShapeFile};
use crate::shapes::Collidable;

impl Builder<'_> {
    /// `[[obstacle]]` -> (name, solid); an unnamed obstacle is "obstacle <number>".
    pub(super) fn obstacles(
        &self,
        v: &[ShapeFile],
    ) -> Result<Vec<(String, Collidable)>, SceneError> {
        v.iter()
            .enumerate()
            .map(|(i, o)| {
                let default = format!("obstacle {}", i + 1);
                let item = o
                    .name
                    .as_ref()
                    .map_or(default.clone(), |n| format!("obstacle '{n}'"));
                let solid = self.solid(&item, &o.shape)?;
                Ok((o.name.clone().unwrap_or(default), solid))
            })
            .collect()
    }

    /// Named segments (`what` = "bar" or "surface"): unique names, finite, non-zero length.
    pub(super) fn segments(
        &self,
        what: &str,
        v: &[SegmentFile],
    ) -> Result<Vec<NamedSegment>, SceneError> {
        let checked = self.checked_segments(what, v, |from, to| length(sub(to, from)))?;
        Ok(checked
            .into_iter()
            .map(|s| NamedSegment {
                name: s.name.clone(),
                from: s.from,
                to: s.to,
            })
            .collect())
    }
}
