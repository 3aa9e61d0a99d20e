//! Plain world-space descriptions of a scene for renderers: [`DrawItem`] (a [`Role`], a
//! name and a [`Shape`]), the static geometry (obstacles, bars, surfaces, goal boxes) and
//! the shapes of every body at a configuration.

use crate::problem::{FamilyKind, NamedSegment, Scene};
use crate::shapes::Shape;

/// What a drawn item is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// A static obstacle.
    Obstacle,
    /// A graspable bar.
    Bar,
    /// A surface objects rest on.
    Surface,
    /// The box of an `in_box` family (e.g. the goal region).
    Region,
    /// A shape of a robot body.
    Robot,
    /// A shape of a movable object.
    Object,
    /// An end-effector point.
    EndEffector,
}

/// One item to draw.
#[derive(Debug, Clone, PartialEq)]
pub struct DrawItem {
    /// What it is.
    pub role: Role,
    /// Its name (the obstacle's, bar's, family's or body's).
    pub name: String,
    /// Where it is.
    pub shape: Shape,
}

impl Scene {
    /// Obstacles, bars, surfaces and the boxes of `in_box` families, in world coordinates.
    pub fn static_geometry(&self) -> Vec<DrawItem> {
        let mut out: Vec<DrawItem> = self
            .obstacles
            .iter()
            .map(|(name, s)| DrawItem {
                role: Role::Obstacle,
                name: name.clone(),
                shape: *s,
            })
            .collect();
        let segs = |role, v: &[NamedSegment]| {
            v.iter()
                .map(|b| DrawItem {
                    role,
                    name: b.name.clone(),
                    shape: Shape::Segment {
                        from: b.from,
                        to: b.to,
                    },
                })
                .collect::<Vec<_>>()
        };
        out.extend(segs(Role::Bar, &self.bars));
        out.extend(segs(Role::Surface, &self.surfaces));
        for f in &self.families {
            if let FamilyKind::InBox { min, max, .. } = &f.kind {
                out.push(DrawItem {
                    role: Role::Region,
                    name: f.name.clone(),
                    shape: Shape::Region {
                        min: *min,
                        max: *max,
                    },
                });
            }
        }
        out
    }

    /// Every body shape (robot and objects) and end-effector point at configuration `q`
    /// (missing coordinates count as 0), in world coordinates.
    pub fn shapes_at(&self, q: &[f64]) -> Vec<DrawItem> {
        let frames = self.tree.forward(q);
        let mut out: Vec<DrawItem> = self
            .collider
            .shapes()
            .iter()
            .map(|s| DrawItem {
                role: if self.objects.contains(&s.body) {
                    Role::Object
                } else {
                    Role::Robot
                },
                name: self.tree.body_name(s.body).unwrap_or("?").to_string(),
                shape: s.shape.spec().placed(&frames.body(s.body)),
            })
            .collect();
        out.extend(self.end_effectors.iter().map(|e| DrawItem {
            role: Role::EndEffector,
            name: e.name.clone(),
            shape: Shape::Point {
                at: frames.body(e.body).transform_point(e.point),
            },
        }));
        out
    }
}
