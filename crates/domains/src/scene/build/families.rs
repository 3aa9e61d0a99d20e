//! Step 3: mode families — the file's `[[family]]` entries in order (grasp a bar, a body
//! point in a box, an object on a surface, an object held), then one `grasp_bar` family
//! per chosen bar for each `[[grasp_rule]]`.

use super::Builder;
use super::graph::Vertex;
use super::robot::Robot;
use crate::collision::Collider;
use crate::contact::{TaskContact, Touch};
use crate::families::{FrameInBox, NoRows, SegmentContact, SegmentContactSpec};
use crate::geometry::{Aabb, Vec2, length, sub};
use crate::kinematics::KinematicTree;
use crate::problem::{EndEffector, Family, FamilyKind, FusedLeaf, NamedSegment, SharedConstraint};
use crate::scene::SceneError;
use crate::scene::format::{FamilyFile, GraspBarFile, GraspRuleFile};
use crate::scene::limits::MAX_FAMILIES;
use crate::scene::rules::RuleInfo;

/// Everything about a family the later steps need.
pub(super) struct FamilyBuild {
    pub(super) name: String,
    kind: FamilyKind,
    rows: SharedConstraint,
    pub(super) map: SharedConstraint,
    fused: FusedLeaf,
    pub(super) cells: Option<u32>,
    /// What the family's task touches (see [`crate::contact`]); a surface is a segment.
    contact: Option<TaskContact<(Vec2, Vec2)>>,
    pub(super) rule: RuleInfo,
}

impl FamilyBuild {
    /// The family as the graph step sees it.
    pub(super) fn vertex(&self) -> Vertex<'_, Vec2, Aabb> {
        Vertex {
            name: &self.name,
            dim: self.map.codim(),
            cells: self.cells,
            rule: &self.rule,
        }
    }

    /// What this family's task touches: a grasp its holder and object, a rest its object
    /// and every obstacle within `tolerance` of the surface (its supports).
    pub(super) fn own_touches(&self, collider: &Collider, tolerance: f64) -> Vec<Touch> {
        self.contact.as_ref().map_or_else(Vec::new, |c| {
            c.touches(|&(from, to)| collider.obstacles_near_segment(from, to, tolerance))
        })
    }

    /// The scene's family, with the collision rule of its modes: the shape pairs
    /// `collider` checks, and `touches` (within `tolerance`).
    pub(super) fn into_family(
        self,
        collider: &Collider,
        tree: &KinematicTree,
        touches: &[Touch],
        tolerance: f64,
    ) -> Family {
        let exempt = self
            .contact
            .as_ref()
            .map_or_else(Vec::new, TaskContact::exempt);
        Family {
            contacts: collider.mode_contacts(tree, &exempt, touches, tolerance),
            name: self.name,
            kind: self.kind,
            rows: self.rows,
            map: self.map,
            fused: self.fused,
        }
    }
}

/// What families are built from: the earlier steps' results.
pub(super) struct Context<'a> {
    pub(super) builder: &'a Builder<'a>,
    pub(super) robot: &'a Robot<'a>,
    pub(super) end_effectors: &'a [EndEffector],
    pub(super) bars: &'a [NamedSegment],
    pub(super) surfaces: &'a [NamedSegment],
}

impl Builder<'_> {
    /// The file's families in order, then the grasp rules' ones; at least one.
    pub(super) fn families(
        &self,
        cx: &Context<'_>,
        listed: &[FamilyFile],
        grasp_rules: &[GraspRuleFile],
    ) -> Result<Vec<FamilyBuild>, SceneError> {
        self.listed_then_ruled(listed.iter().map(|f| cx.family(f)), grasp_rules, |r| {
            cx.grasp_rule(r)
        })
    }

    /// The families of both kinds of scene: the `listed` ones in order, then those each
    /// grasp rule makes (`rule`), counted against [`MAX_FAMILIES`] as they are made; at
    /// least one.
    pub(super) fn listed_then_ruled<F>(
        &self,
        listed: impl Iterator<Item = Result<F, SceneError>>,
        grasp_rules: &[GraspRuleFile],
        mut rule: impl FnMut(&GraspRuleFile) -> Result<Vec<F>, SceneError>,
    ) -> Result<Vec<F>, SceneError> {
        let mut families = listed.collect::<Result<Vec<_>, _>>()?;
        for r in grasp_rules {
            families.extend(rule(r)?);
            self.count("families", "families", families.len(), MAX_FAMILIES)?;
        }
        if families.is_empty() {
            return Err(self.err("families", "the scene has no mode families"));
        }
        Ok(families)
    }
}

impl Context<'_> {
    /// One `[[family]]` entry.
    fn family(&self, f: &FamilyFile) -> Result<FamilyBuild, SceneError> {
        let item = format!("family '{}'", f.name());
        match f {
            FamilyFile::GraspBar(GraspBarFile {
                name,
                end_effector,
                bar,
                cells,
            }) => self.listed_grasp_bar(&item, name, end_effector, bar, *cells),
            FamilyFile::InBox {
                name,
                body,
                point,
                min,
                max,
                cells,
            } => self.in_box(&item, name, body, *point, [*min, *max], *cells),
            FamilyFile::OnSurface {
                name,
                object,
                surface,
                point,
                offset,
                angle,
                cells,
            } => {
                let o = self.object(&item, object)?;
                let s = self.find(&item, "surface", self.surfaces, surface)?;
                self.builder.finite(
                    &item,
                    "point, offset and angle",
                    &[point[0], point[1], *offset, *angle],
                )?;
                let (rows, map, fused) = self.contact(SegmentContactSpec {
                    point_body: o,
                    point: *point,
                    segment_body: None,
                    from: s.from,
                    to: s.to,
                    offset: *offset,
                    angle: Some(*angle),
                });
                Ok(FamilyBuild {
                    name: name.clone(),
                    kind: FamilyKind::OnSurface {
                        object: object.clone(),
                        surface: surface.clone(),
                    },
                    rows,
                    map,
                    fused,
                    cells: *cells,
                    contact: Some(TaskContact::Rest {
                        object: o,
                        surface: (s.from, s.to),
                    }),
                    rule: RuleInfo::Surface { object: o },
                })
            }
            FamilyFile::Held {
                name,
                end_effector,
                object,
                from,
                to,
                offset,
                angle,
                cells,
            } => {
                let e = self.end_effector(&item, end_effector)?;
                let o = self.object(&item, object)?;
                self.builder.finite(
                    &item,
                    "grasp segment and offset",
                    &[from[0], from[1], to[0], to[1], *offset],
                )?;
                if let Some(a) = angle {
                    self.builder.finite(&item, "angle", &[*a])?;
                }
                if length(sub(*to, *from)) < 1e-9 {
                    return Err(self
                        .builder
                        .err(&item, "grasp segment has zero length (from == to)"));
                }
                let eff = &self.end_effectors[e];
                if eff.body == o {
                    return Err(self.builder.err(&item, "an object cannot hold itself"));
                }
                let (rows, map, fused) = self.contact(SegmentContactSpec {
                    point_body: eff.body,
                    point: eff.point,
                    segment_body: Some(o),
                    from: *from,
                    to: *to,
                    offset: *offset,
                    angle: *angle,
                });
                Ok(FamilyBuild {
                    name: name.clone(),
                    kind: FamilyKind::Held {
                        end_effector: end_effector.clone(),
                        object: object.clone(),
                    },
                    rows,
                    map,
                    fused,
                    cells: *cells,
                    contact: Some(TaskContact::Grasp {
                        holder: eff.body,
                        object: o,
                    }),
                    rule: RuleInfo::Held { ee: e, object: o },
                })
            }
        }
    }

    /// A listed `grasp_bar` family: a known end-effector on a known bar.
    fn listed_grasp_bar(
        &self,
        item: &str,
        name: &str,
        end_effector: &str,
        bar: &str,
        cells: Option<u32>,
    ) -> Result<FamilyBuild, SceneError> {
        let e = self.end_effector(item, end_effector)?;
        let b = self.find(item, "bar", self.bars, bar)?;
        Ok(self.grasp_bar(name, e, &b, cells))
    }

    /// An `in_box` family: a point of `body` in the box `[min, max]`.
    fn in_box(
        &self,
        item: &str,
        name: &str,
        body: &str,
        point: Vec2,
        [min, max]: [Vec2; 2],
        cells: Option<u32>,
    ) -> Result<FamilyBuild, SceneError> {
        let b = *self
            .robot
            .body_index
            .get(body)
            .ok_or_else(|| self.builder.err(item, format!("unknown body '{body}'")))?;
        self.builder.finite(
            item,
            "point and box corners",
            &[point[0], point[1], min[0], min[1], max[0], max[1]],
        )?;
        if !(min[0] < max[0] && min[1] < max[1]) {
            return Err(self
                .builder
                .err(item, "empty box (need min < max in x and y)"));
        }
        let in_box = FrameInBox::new(self.robot.tree.clone(), b, point, min, max);
        Ok(FamilyBuild {
            name: name.to_string(),
            kind: FamilyKind::InBox {
                body: body.to_string(),
                min,
                max,
            },
            rows: Box::new(NoRows {
                n: self.robot.tree.dof(),
            }),
            map: Box::new(in_box.clone()),
            fused: FusedLeaf::InBox(in_box),
            cells,
            contact: None,
            rule: RuleInfo::Box(Aabb { min, max }),
        })
    }

    /// One `grasp_bar` family, named `prefix + bar name`, per chosen bar (default all).
    fn grasp_rule(&self, r: &GraspRuleFile) -> Result<Vec<FamilyBuild>, SceneError> {
        let item = format!("grasp rule for '{}'", r.end_effector);
        let e = self.end_effector(&item, &r.end_effector)?;
        let chosen = self
            .builder
            .chosen(&item, "bar", self.bars, r.bars.as_deref())?;
        Ok(chosen
            .into_iter()
            .map(|b| self.grasp_bar(&format!("{}{}", r.prefix, b.name), e, b, None))
            .collect())
    }

    /// A `grasp_bar` family: end-effector `e`'s point on `bar`.
    fn grasp_bar(
        &self,
        name: &str,
        e: usize,
        bar: &NamedSegment,
        cells: Option<u32>,
    ) -> FamilyBuild {
        let eff = &self.end_effectors[e];
        let (rows, map, fused) = self.contact(SegmentContactSpec {
            point_body: eff.body,
            point: eff.point,
            segment_body: None,
            from: bar.from,
            to: bar.to,
            offset: 0.0,
            angle: None,
        });
        FamilyBuild {
            name: name.to_string(),
            kind: FamilyKind::GraspBar {
                end_effector: eff.name.clone(),
                bar: bar.name.clone(),
            },
            rows,
            map,
            fused,
            cells,
            contact: None,
            rule: RuleInfo::Bar {
                ee: e,
                from: bar.from,
                to: bar.to,
            },
        }
    }

    /// A segment contact's rows, co-parameter map and fused leaf.
    fn contact(&self, spec: SegmentContactSpec) -> (SharedConstraint, SharedConstraint, FusedLeaf) {
        let (r, m) = SegmentContact::pair(self.robot.tree.clone(), spec);
        let fused = FusedLeaf::Contact(r.clone());
        (Box::new(r), Box::new(m), fused)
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

    /// The body index of the object called `name` (a body flagged `object`).
    fn object(&self, item: &str, name: &str) -> Result<usize, SceneError> {
        let b = *self
            .robot
            .body_index
            .get(name)
            .ok_or_else(|| self.builder.err(item, format!("unknown object '{name}'")))?;
        if self.robot.objects.contains(&b) {
            Ok(b)
        } else {
            Err(self.builder.err(
                item,
                format!("body '{name}' is not an object (set object = true on it)"),
            ))
        }
    }

    /// The segment called `name` among `v` (`what` = "bar" or "surface").
    fn find(
        &self,
        item: &str,
        what: &str,
        v: &[NamedSegment],
        name: &str,
    ) -> Result<NamedSegment, SceneError> {
        self.builder.named(item, what, v, name).cloned()
    }
}
