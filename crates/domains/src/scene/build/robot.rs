//! Step 1: bodies and joints -> the kinematic tree (with each body's solids, the movable
//! objects and the configuration bounds); then the named end-effector points.

use super::Builder;
use crate::collision::{BodyShape, MAX_SHAPES};
use crate::geometry::{Pose, length};
use crate::kinematics::{BodySpec, Joint, JointKind, KinematicTree};
use crate::problem::EndEffector;
use crate::scene::SceneError;
use crate::scene::format::{BodyFile, EndEffectorFile, JointFile};
use crate::shapes::{Collidable, Shape};
use constraint_manifold::{Bounds, CoordinateKind};
use std::collections::HashMap;
use std::f64::consts::{PI, TAU};
use std::sync::Arc;

/// The robot (and objects) as built from `[[robot.body]]`.
pub(super) struct Robot<'f> {
    /// Body index by name.
    pub(super) body_index: HashMap<&'f str, usize>,
    /// The tree.
    pub(super) tree: Arc<KinematicTree>,
    /// Every body's solids, in file order.
    pub(super) shapes: Vec<BodyShape>,
    /// Body indices of the movable objects.
    pub(super) objects: Vec<usize>,
    /// The joint limits as a configuration box.
    pub(super) bounds: Bounds,
}

/// What the coordinates of `joint` are, in order: a continuous joint's angle is on the
/// circle; every other coordinate of a planar robot is a plain number, a revolute angle
/// included (its limits are an interval, as they always were: planar scenes written
/// before continuous joints gave a full turn of limits instead, and keep their results
/// bit for bit).
fn coordinate_kinds(joint: &JointFile) -> Vec<CoordinateKind> {
    match joint {
        JointFile::Fixed => vec![],
        JointFile::Revolute { continuous, .. } => vec![if *continuous {
            CoordinateKind::Continuous
        } else {
            CoordinateKind::Linear
        }],
        JointFile::Prismatic { .. } => vec![CoordinateKind::Linear],
        JointFile::Planar { .. } => vec![CoordinateKind::Linear; 3],
    }
}

impl Builder<'_> {
    /// Bodies in parent-before-child order -> the tree, its shapes and bounds.
    pub(super) fn robot<'f>(&self, bodies: &'f [BodyFile]) -> Result<Robot<'f>, SceneError> {
        let mut body_index: HashMap<&str, usize> = HashMap::new();
        let mut specs = Vec::new();
        let mut shapes = Vec::new();
        let mut objects = Vec::new();
        let mut kinds = Vec::new();
        for (i, b) in bodies.iter().enumerate() {
            let item = format!("body '{}'", b.name);
            if b.name == "world" {
                return Err(self.err(&item, "'world' is reserved for the fixed frame"));
            }
            if body_index.insert(b.name.as_str(), i).is_some() {
                return Err(self.err(&item, "defined twice"));
            }
            let parent = match b.parent.as_str() {
                "world" => None,
                p => Some(*body_index.get(p).filter(|&&j| j < i).ok_or_else(|| {
                    self.err(
                        &item,
                        format!(
                            "unknown parent '{p}' (a parent must be listed before its children)"
                        ),
                    )
                })?),
            };
            let joint = self.joint(&item, b)?;
            kinds.extend(coordinate_kinds(&b.joint));
            for s in &b.shapes {
                shapes.push(BodyShape {
                    body: i,
                    shape: self.solid(&item, &s.shape)?,
                });
            }
            if b.object {
                objects.push(i);
            }
            specs.push(BodySpec {
                name: b.name.clone(),
                parent,
                joint,
            });
        }
        if shapes.len() > MAX_SHAPES {
            return Err(self.err(
                "robot",
                format!(
                    "{} shapes, at most {MAX_SHAPES} are supported",
                    shapes.len()
                ),
            ));
        }
        let tree =
            Arc::new(KinematicTree::new(specs).map_err(|e| self.err("robot", e.to_string()))?);
        if tree.dof() == 0 {
            return Err(self.err("robot", "has no joint coordinates"));
        }
        let (lower, upper) = tree.limits();
        let bounds = Bounds::new(lower, upper)
            .and_then(|b| b.with_kinds(kinds))
            .map_err(|e| self.err("robot", e.to_string()))?;
        Ok(Robot {
            body_index,
            tree,
            shapes,
            objects,
            bounds,
        })
    }

    /// A checked solid (finite, with positive sizes) of `item`, in collision form.
    pub(super) fn solid(&self, item: &str, shape: &Shape) -> Result<Collidable, SceneError> {
        match *shape {
            Shape::Capsule { from, to, radius } => {
                self.finite(item, "capsule end", &[from[0], from[1], to[0], to[1]])?;
                self.positive(item, "capsule radius", radius)?;
            }
            Shape::Cuboid {
                center,
                half_extents,
                angle,
            } => {
                self.finite(
                    item,
                    "cuboid centre and angle",
                    &[center[0], center[1], angle],
                )?;
                self.positive(item, "cuboid half extent", half_extents[0])?;
                self.positive(item, "cuboid half extent", half_extents[1])?;
            }
            Shape::Ball { center, radius } => {
                self.finite(item, "ball centre", &center)?;
                self.positive(item, "ball radius", radius)?;
            }
            // A file's shapes are solids; should one not be, `Collidable` says so.
            Shape::Segment { .. } | Shape::Region { .. } | Shape::Point { .. } => {}
        }
        Collidable::new(*shape).map_err(|e| self.err(item, e.to_string()))
    }

    /// The joint of body `b` (origin, kind, checked limits; a prismatic axis normalised).
    fn joint(&self, item: &str, b: &BodyFile) -> Result<Joint, SceneError> {
        self.finite(item, "origin", &b.origin)?;
        let origin = Pose::new(b.origin[0], b.origin[1], b.origin[2]);
        let (kind, limits) = match &b.joint {
            JointFile::Fixed => (JointKind::Fixed, vec![]),
            JointFile::Revolute { limits, continuous } => (
                JointKind::Revolute,
                vec![self.revolute_limits(item, *limits, *continuous)?],
            ),
            JointFile::Prismatic { axis, limits } => {
                self.finite(item, "prismatic axis", axis)?;
                let l = length(*axis);
                if l < 1e-9 {
                    return Err(self.err(item, "prismatic axis must not be zero"));
                }
                (
                    JointKind::Prismatic {
                        axis: [axis[0] / l, axis[1] / l],
                    },
                    vec![self.interval(item, "joint limits", *limits)?],
                )
            }
            JointFile::Planar { limits } => (
                JointKind::Planar,
                limits
                    .iter()
                    .map(|l| self.interval(item, "joint limits", *l))
                    .collect::<Result<_, _>>()?,
            ),
        };
        Ok(Joint {
            kind,
            origin,
            limits,
        })
    }

    /// A revolute joint's checked limits: given, or one turn [-pi, pi] for a continuous
    /// joint without them; a continuous joint's limits must span one turn.
    fn revolute_limits(
        &self,
        item: &str,
        limits: Option<[f64; 2]>,
        continuous: bool,
    ) -> Result<(f64, f64), SceneError> {
        let Some(limits) = limits else {
            if continuous {
                return Ok((-PI, PI));
            }
            return Err(self.err(
                item,
                "a revolute joint needs `limits = [lower, upper]` (or `continuous = true` \
                 for one that turns without limits)",
            ));
        };
        let (lo, hi) = self.interval(item, "joint limits", limits)?;
        if continuous && (hi - lo - TAU).abs() > 1e-9 {
            return Err(self.err(
                item,
                format!(
                    "a continuous joint's limits must span one turn, e.g. [\"-pi\", \"pi\"] \
                     (got [{lo}, {hi}]); leave `limits` out for [-pi, pi]"
                ),
            ));
        }
        Ok((lo, hi))
    }

    /// The named end-effector points, each on a known body.
    pub(super) fn end_effectors(
        &self,
        robot: &Robot<'_>,
        v: &[EndEffectorFile],
    ) -> Result<Vec<EndEffector>, SceneError> {
        self.uniquely_named("end-effector", v, |item, e| {
            let body = *robot
                .body_index
                .get(e.body.as_str())
                .ok_or_else(|| self.err(item, format!("unknown body '{}'", e.body)))?;
            self.finite(item, "point", &e.point)?;
            Ok(EndEffector {
                name: e.name.clone(),
                body,
                point: e.point,
            })
        })
    }
}
