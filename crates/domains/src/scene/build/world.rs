//! Step 2: the static world — obstacles (named solids, in collision form) and the named
//! segments that are not obstacles (bars, surfaces).

use super::Builder;
use crate::collision::Collider;
use crate::contact::default_tolerance;
use crate::geometry::{Aabb, length, sub};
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

impl Builder<'_> {
    /// The contact tolerance: the file's `contact_tolerance` (>= 0, within the scene
    /// scale), or by default [`default_tolerance`] of the larger side of the box holding
    /// the obstacles, bars and surfaces.
    pub(super) fn contact_tolerance(
        &self,
        given: Option<f64>,
        collider: &Collider,
        segments: [&[NamedSegment]; 2],
    ) -> Result<f64, SceneError> {
        self.checked_tolerance(given, || {
            let segment_boxes = segments.into_iter().flatten().map(|s| Aabb {
                min: [s.from[0].min(s.to[0]), s.from[1].min(s.to[1])],
                max: [s.from[0].max(s.to[0]), s.from[1].max(s.to[1])],
            });
            let world = collider
                .obstacle_box()
                .into_iter()
                .chain(segment_boxes)
                .reduce(|a, b| a.union(&b));
            world.map(|w| (w.max[0] - w.min[0]).max(w.max[1] - w.min[1]))
        })
    }

    /// The file's `contact_tolerance` if given (0, or a finite number > 0 within the scene
    /// scale: an error located at the key otherwise), else [`default_tolerance`] of the
    /// scene's `extent` (the larger side of the box holding its static items; both
    /// dimensions' loaders).
    pub(super) fn checked_tolerance(
        &self,
        given: Option<f64>,
        extent: impl FnOnce() -> Option<f64>,
    ) -> Result<f64, SceneError> {
        const ITEM: &str = "contact_tolerance";
        if let Some(t) = given {
            if t != 0.0 {
                self.positive(ITEM, "the contact tolerance", t)?;
            }
            return Ok(t);
        }
        Ok(default_tolerance(extent()))
    }
}
