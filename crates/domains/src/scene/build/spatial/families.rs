//! Step 3 of a 3-D scene: mode families — the file's `[[family]]` entries in order (an
//! end-effector on a bar, a link point in a box, an object on a rectangle, an object
//! held), then one `grasp_bar` family per chosen bar for each `[[grasp_rule]]`. Every family's rows are stacked over the unit-quaternion
//! rows of the robot's floating joints, so that every leaf keeps them unit.

use crate::contact::{TaskContact, Touch, Toucher};
use crate::problem::SharedConstraint;
use crate::scene::SceneError;
use crate::scene::build::Builder;
use crate::scene::build::graph::Vertex;
use crate::scene::format::{GraspBarFile, GraspRuleFile};
use crate::scene::rules::RuleInfo;
use crate::scene::spatial_format::SpatialFamilyFile;
use crate::spatial::{LinkPoint, Segment3, SpatialFamily, SpatialFamilyKind, SpatialObject};
use constraint_manifold::{Constraint, Stacked};
use robot3d::families::{
    Coparameters, FamilyError, FrameInBox, Grip, ObjectHeld, ObjectOnRectangle, PointOnSegmentOf,
    Rectangle, RestingFrame,
};
use robot3d::{Collider, CollisionError, ContactRule, ContactSpec, Robot, UnitQuaternions, Vec3};
use std::sync::Arc;

/// A family and what the graph step and the contact rule need to know about it.
pub(super) struct SpatialFamilyBuild {
    pub(super) name: String,
    pub(super) kind: SpatialFamilyKind,
    rows: SharedConstraint,
    map: SharedConstraint,
    cells: Option<u32>,
    rule: RuleInfo<Vec3, (Vec3, Vec3)>,
    /// What the family's task touches (see [`crate::contact`]): a link grasping an object,
    /// or an object resting on a rectangle.
    contact: Option<TaskContact<Rectangle>>,
}

impl SpatialFamilyBuild {
    /// The family with the contact its task makes.
    fn with_contact(self, contact: TaskContact<Rectangle>) -> Self {
        Self {
            contact: Some(contact),
            ..self
        }
    }

    /// The family as the graph step sees it.
    pub(super) fn vertex(&self) -> Vertex<'_, Vec3, (Vec3, Vec3)> {
        Vertex {
            name: &self.name,
            dim: self.map.codim(),
            cells: self.cells,
            rule: &self.rule,
        }
    }

    /// What this family's task touches: a grasp its end-effector's link and the object, a
    /// rest its object and every obstacle within `tolerance` of the rectangle.
    pub(super) fn own_touches(&self, collider: &Collider, tolerance: f64) -> Vec<Touch> {
        self.contact.as_ref().map_or_else(Vec::new, |c| {
            c.touches(|r| collider.obstacles_near_rectangle(r, tolerance))
        })
    }

    /// The scene's family, with the collision rule of its modes: `touches` (links and
    /// obstacles, within `tolerance`) may touch, and a grasp's link and object are exempt
    /// from each other.
    pub(super) fn into_family(
        self,
        collider: &Collider,
        touches: &[Touch],
        tolerance: f64,
    ) -> Result<SpatialFamily, CollisionError> {
        let exempt = self
            .contact
            .as_ref()
            .map_or_else(Vec::new, TaskContact::exempt);
        let (mut touching, mut touching_obstacles) = (Vec::new(), Vec::new());
        for t in touches {
            match t.other {
                Toucher::Body(b) => touching.push((t.body, b)),
                Toucher::Obstacle(o) => touching_obstacles.push((t.body, o)),
            }
        }
        let contacts: ContactRule = collider.contact_rule(&ContactSpec {
            exempt: &exempt,
            touching: &touching,
            touching_obstacles: &touching_obstacles,
            tolerance,
        })?;
        Ok(SpatialFamily {
            name: self.name,
            kind: self.kind,
            rows: self.rows,
            map: self.map,
            contacts,
        })
    }
}

/// What families are built from: the earlier steps' results.
pub(super) struct Context<'a> {
    pub(super) builder: &'a Builder<'a>,
    pub(super) robot: &'a Arc<Robot>,
    pub(super) end_effectors: &'a [LinkPoint],
    pub(super) bars: &'a [Segment3],
    pub(super) objects: &'a [SpatialObject],
}

impl Builder<'_> {
    /// The file's families in order, then the grasp rules' ones; at least one.
    pub(super) fn spatial_families(
        &self,
        cx: &Context<'_>,
        listed: &[SpatialFamilyFile],
        grasp_rules: &[GraspRuleFile],
    ) -> Result<Vec<SpatialFamilyBuild>, SceneError> {
        self.listed_then_ruled(listed.iter().map(|f| cx.family(f)), grasp_rules, |r| {
            cx.grasp_rule(r)
        })
    }
}

impl Context<'_> {
    /// One `[[family]]` entry.
    fn family(&self, f: &SpatialFamilyFile) -> Result<SpatialFamilyBuild, SceneError> {
        let item = format!("family '{}'", f.name());
        match f {
            SpatialFamilyFile::GraspBar(GraspBarFile {
                name,
                end_effector,
                bar,
                cells,
            }) => {
                let e = self.end_effector(&item, end_effector)?;
                let b = self.builder.named(&item, "bar", self.bars, bar)?;
                self.grasp_bar(&item, name, e, b, *cells)
            }
            SpatialFamilyFile::InBox {
                name,
                link,
                point,
                min,
                max,
                cells,
            } => {
                let l = self.robot.link_index(link).ok_or_else(|| {
                    self.builder
                        .err(&item, format!("the URDF has no link '{link}'"))
                })?;
                self.builder.finite(
                    &item,
                    "point and box corners",
                    &[*point, *min, *max].concat(),
                )?;
                if (0..3).any(|i| min[i] >= max[i]) {
                    return Err(self
                        .builder
                        .err(&item, "empty box (need min < max in x, y and z)"));
                }
                let map = FrameInBox::new(self.robot.clone(), l, *point, (*min, *max))
                    .map_err(|e| self.family_error(&item, e))?;
                Ok(SpatialFamilyBuild {
                    name: name.clone(),
                    kind: SpatialFamilyKind::InBox {
                        link: link.clone(),
                        min: *min,
                        max: *max,
                    },
                    rows: Box::new(UnitQuaternions::new(self.robot)),
                    map: Box::new(map),
                    cells: *cells,
                    rule: RuleInfo::Box((*min, *max)),
                    contact: None,
                })
            }
            SpatialFamilyFile::OnRectangle {
                name,
                object,
                corner,
                edge1,
                edge2,
                point,
                height,
                up,
                forward,
                cells,
            } => {
                let o = self.object(&item, object)?;
                let up = up.as_ref().map_or([0.0, 0.0, 1.0], |a| a.0);
                let forward = forward.as_ref().map_or([1.0, 0.0, 0.0], |a| a.0);
                self.builder.finite(
                    &item,
                    "corner, edges, point, height and axes",
                    &[*corner, *edge1, *edge2, *point, up, forward, [*height; 3]].concat(),
                )?;
                let rectangle = Rectangle {
                    corner: *corner,
                    edge1: *edge1,
                    edge2: *edge2,
                };
                let frame = RestingFrame {
                    point: *point,
                    up,
                    forward,
                };
                let rows =
                    ObjectOnRectangle::new(self.robot.clone(), o.link, frame, rectangle, *height)
                        .map_err(|e| self.family_error(&item, e))?;
                let kind = SpatialFamilyKind::OnRectangle {
                    object: object.clone(),
                    rectangle,
                };
                let rule = RuleInfo::Surface { object: o.link };
                let rest = TaskContact::Rest {
                    object: o.link,
                    surface: rectangle,
                };
                self.coparameter_family(&item, name, kind, rows, *cells, rule)
                    .map(|f| f.with_contact(rest))
            }
            SpatialFamilyFile::Held {
                name,
                end_effector,
                object,
                from,
                to,
                axis,
                reference,
                cells,
            } => {
                let e = self.end_effector(&item, end_effector)?;
                let o = self.object(&item, object)?;
                self.builder.finite(
                    &item,
                    "grasp segment and axes",
                    &[*from, *to, *axis, *reference].concat(),
                )?;
                let eff = &self.end_effectors[e];
                let grip = Grip {
                    link: eff.link,
                    point: eff.point,
                    axis: *axis,
                    reference: *reference,
                };
                let rows = ObjectHeld::new(self.robot.clone(), grip, o.link, (*from, *to))
                    .map_err(|e| self.family_error(&item, e))?;
                let kind = SpatialFamilyKind::Held {
                    end_effector: end_effector.clone(),
                    object: object.clone(),
                };
                let rule = RuleInfo::Held {
                    ee: e,
                    object: o.link,
                };
                let grasp = TaskContact::Grasp {
                    holder: eff.link,
                    object: o.link,
                };
                self.coparameter_family(&item, name, kind, rows, *cells, rule)
                    .map(|f| f.with_contact(grasp))
            }
        }
    }

    /// The object called `name`.
    fn object(&self, item: &str, name: &str) -> Result<&SpatialObject, SceneError> {
        self.objects
            .iter()
            .find(|o| o.name == name)
            .ok_or_else(|| self.builder.err(item, format!("unknown object '{name}'")))
    }

    /// One `grasp_bar` family, named `prefix + bar name`, per chosen bar (default all).
    fn grasp_rule(&self, r: &GraspRuleFile) -> Result<Vec<SpatialFamilyBuild>, SceneError> {
        let item = format!("grasp rule for '{}'", r.end_effector);
        let e = self.end_effector(&item, &r.end_effector)?;
        let chosen = self
            .builder
            .chosen(&item, "bar", self.bars, r.bars.as_deref())?;
        chosen
            .into_iter()
            .map(|b| self.grasp_bar(&item, &format!("{}{}", r.prefix, b.name), e, b, None))
            .collect()
    }

    /// A `grasp_bar` family: end-effector `e`'s point on `bar` (its perpendicular axis,
    /// if any, perpendicular to the bar).
    fn grasp_bar(
        &self,
        item: &str,
        name: &str,
        e: usize,
        bar: &Segment3,
        cells: Option<u32>,
    ) -> Result<SpatialFamilyBuild, SceneError> {
        let eff = &self.end_effectors[e];
        let contact = PointOnSegmentOf::new(
            self.robot.clone(),
            eff.link,
            eff.point,
            (bar.from, bar.to),
            eff.perpendicular,
        )
        .map_err(|err| self.family_error(item, err))?;
        let kind = SpatialFamilyKind::GraspBar {
            end_effector: eff.name.clone(),
            bar: bar.name.clone(),
        };
        let rule = RuleInfo::Bar {
            ee: e,
            from: bar.from,
            to: bar.to,
        };
        self.coparameter_family(item, name, kind, contact, cells, rule)
    }

    /// Family `name` (of file entry `item`) of `kind`: the rows of `family` stacked over
    /// the robot's unit-quaternion rows, and the family's co-parameter map.
    fn coparameter_family<F>(
        &self,
        item: &str,
        name: &str,
        kind: SpatialFamilyKind,
        family: F,
        cells: Option<u32>,
        rule: RuleInfo<Vec3, (Vec3, Vec3)>,
    ) -> Result<SpatialFamilyBuild, SceneError>
    where
        F: Coparameters + Clone + Send + Sync + 'static,
    {
        let map = family.coparameter_map();
        Ok(SpatialFamilyBuild {
            name: name.to_string(),
            kind,
            rows: self.with_unit_quaternions(item, family)?,
            map: Box::new(map),
            cells,
            rule,
            contact: None,
        })
    }

    /// `rows` (of family `item`) stacked over the robot's unit-quaternion rows.
    fn with_unit_quaternions<C>(&self, item: &str, rows: C) -> Result<SharedConstraint, SceneError>
    where
        C: Constraint + Send + Sync + 'static,
    {
        let stacked = Stacked::new(rows, UnitQuaternions::new(self.robot))
            .map_err(|e| self.builder.err(item, e.to_string()))?;
        Ok(Box::new(stacked))
    }

    fn family_error(&self, item: &str, e: FamilyError) -> SceneError {
        self.builder.err(item, e.to_string())
    }

    /// The index of the end-effector called `name`.
    fn end_effector(&self, item: &str, name: &str) -> Result<usize, SceneError> {
        self.end_effectors
            .iter()
            .position(|e| e.name == name)
            .ok_or_else(|| {
                self.builder
                    .err(item, format!("unknown end-effector '{name}'"))
            })
    }
}
