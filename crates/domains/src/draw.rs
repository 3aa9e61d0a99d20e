//! Plain world-space descriptions of a scene for renderers: the static geometry
//! (obstacles, bars, surfaces, goal boxes) and the shapes of every body at a configuration.

use crate::geometry::{Pose, Vec2};
use crate::problem::{FamilyKind, Scene};
use crate::shapes::ShapeSpec;

/// A world-space shape to draw.
#[derive(Debug, Clone, PartialEq)]
pub enum DrawShape {
    /// Points within `radius` of `[from, to]`.
    Capsule {
        /// One end.
        from: Vec2,
        /// The other end.
        to: Vec2,
        /// Radius.
        radius: f64,
    },
    /// A rotated rectangle.
    Cuboid {
        /// Centre.
        center: Vec2,
        /// Half-widths along its own axes.
        half_extents: Vec2,
        /// Rotation in radians.
        angle: f64,
    },
    /// A disc.
    Ball {
        /// Centre.
        center: Vec2,
        /// Radius.
        radius: f64,
    },
    /// A line segment (bars, surfaces).
    Segment {
        /// Start.
        from: Vec2,
        /// End.
        to: Vec2,
    },
    /// An axis-aligned region (goal boxes).
    Region {
        /// Lower corner.
        min: Vec2,
        /// Upper corner.
        max: Vec2,
    },
    /// A point (end-effectors).
    Point {
        /// Position.
        at: Vec2,
    },
}

/// What a drawn item is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DrawRole {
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
    pub role: DrawRole,
    /// Its name (the obstacle's, bar's, family's or body's).
    pub name: String,
    /// Where it is.
    pub shape: DrawShape,
}

fn world_shape(spec: &ShapeSpec, frame: &Pose) -> DrawShape {
    match *spec {
        ShapeSpec::Capsule { from, to, radius } => DrawShape::Capsule {
            from: frame.transform_point(from),
            to: frame.transform_point(to),
            radius,
        },
        ShapeSpec::Cuboid {
            center,
            half_extents,
            angle,
        } => DrawShape::Cuboid {
            center: frame.transform_point(center),
            half_extents,
            angle: frame.angle + angle,
        },
        ShapeSpec::Ball { center, radius } => DrawShape::Ball {
            center: frame.transform_point(center),
            radius,
        },
    }
}

impl Scene {
    /// Obstacles, bars, surfaces and the boxes of `in_box` families, in world coordinates.
    pub fn static_geometry(&self) -> Vec<DrawItem> {
        let mut out: Vec<DrawItem> = self
            .obstacles
            .iter()
            .map(|(name, s)| DrawItem {
                role: DrawRole::Obstacle,
                name: name.clone(),
                shape: world_shape(s, &Pose::IDENTITY),
            })
            .collect();
        let segs = |role, v: &[crate::problem::NamedSegment]| {
            v.iter()
                .map(|b| DrawItem {
                    role,
                    name: b.name.clone(),
                    shape: DrawShape::Segment {
                        from: b.from,
                        to: b.to,
                    },
                })
                .collect::<Vec<_>>()
        };
        out.extend(segs(DrawRole::Bar, &self.bars));
        out.extend(segs(DrawRole::Surface, &self.surfaces));
        for f in &self.families {
            if let FamilyKind::InBox { min, max, .. } = &f.kind {
                out.push(DrawItem {
                    role: DrawRole::Region,
                    name: f.name.clone(),
                    shape: DrawShape::Region {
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
                    DrawRole::Object
                } else {
                    DrawRole::Robot
                },
                name: self.tree.body_name(s.body).unwrap_or("?").to_string(),
                shape: world_shape(s.shape.spec(), &frames.body(s.body)),
            })
            .collect();
        out.extend(self.end_effectors.iter().map(|e| DrawItem {
            role: DrawRole::EndEffector,
            name: e.name.clone(),
            shape: DrawShape::Point {
                at: frames.body(e.body).transform_point(e.point),
            },
        }));
        out
    }
}
