//! Step 2: the static world — obstacles (named solids, in collision form) and the named
//! segments that are not obstacles (bars, surfaces).

use super::Builder;
use crate::geometry::{length, sub};
use crate::problem::NamedSegment;
use crate::scene::SceneError;
use crate::scene::format::{SegmentFile, ShapeFile};
use crate::shapes::Collidable;
use std::collections::HashSet;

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
        let mut seen = HashSet::new();
        v.iter()
            .map(|s| {
                let item = format!("{what} '{}'", s.name);
                if !seen.insert(s.name.as_str()) {
                    return Err(self.err(&item, "defined twice"));
                }
                self.finite(
                    &item,
                    "end point",
                    &[s.from[0], s.from[1], s.to[0], s.to[1]],
                )?;
                if length(sub(s.to, s.from)) < 1e-9 {
                    return Err(self.err(&item, "has zero length (from == to)"));
                }
                Ok(NamedSegment {
                    name: s.name.clone(),
                    from: s.from,
                    to: s.to,
                })
            })
            .collect()
    }
}
