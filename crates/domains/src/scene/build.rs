//! The loader: TOML text -> checked [`Scene`]. Every semantic check names the item it is
//! about; the start is projected onto its leaf (small errors are corrected, large ones
//! reported) and checked for bounds and collisions.

use super::error::{SceneError, line_column};
use super::format::{
    BodyFile, FamilyFile, JointFile, JointValue, SceneFile, SegmentFile, ShapeFile,
};
use super::rules::{self, EDGE_RULES, RuleInfo};
use crate::collision::{BodyShape, Collider, MAX_SHAPES};
use crate::families::{FrameInBox, NoRows, SegmentContact, SegmentContactSpec};
use crate::geometry::{Aabb, Pose, length, sub};
use crate::kinematics::{BodySpec, Joint, JointKind, KinematicTree};
use crate::problem::{
    EndEffector, Family, FamilyKind, FusedLeaf, NamedSegment, Scene, SharedConstraint,
};
use crate::shapes::{Collidable, ShapeSpec};
use crate::shipped::{shipped_scene_text, shipped_scenes};
use constraint_manifold::{Bounds, Constraint, Projector, norm};
use multimodal_planner::{Goal, Mode};
use std::collections::{HashMap, HashSet};
use std::path::Path;
use std::sync::Arc;
use transition_graph::{DEFAULT_CELLS_PER_DIM, FamilyId, TransitionGraph};

/// How far (Euclidean, in configuration space) the loader moves a start onto its leaf
/// before calling it an error.
pub const START_CORRECTION: f64 = 1e-2;

/// Loads a shipped scene by name (e.g. `"long-monkey-6"`), or else the file at that path.
pub fn load_scene(name_or_path: &str) -> Result<Scene, SceneError> {
    if let Some(text) = shipped_scene_text(name_or_path) {
        return parse_scene(text, &format!("{name_or_path}.toml"));
    }
    let path = Path::new(name_or_path);
    if path.exists() {
        return load_scene_file(path);
    }
    Err(SceneError::UnknownScene {
        name: name_or_path.to_string(),
        available: shipped_scenes()
            .iter()
            .map(|(n, _)| *n)
            .collect::<Vec<_>>()
            .join(", "),
    })
}

/// Loads the scene file at `path`.
pub fn load_scene_file(path: &Path) -> Result<Scene, SceneError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| SceneError::Io {
        file: file.clone(),
        message: e.to_string(),
    })?;
    parse_scene(&text, &file)
}

/// Parses and checks scene text; `file` names it in errors.
pub fn parse_scene(text: &str, file: &str) -> Result<Scene, SceneError> {
    let raw: SceneFile = toml::from_str(text).map_err(|e| {
        let (line, column) = e.span().map_or((1, 1), |s| line_column(text, s.start));
        SceneError::Parse {
            file: file.to_string(),
            line,
            column,
            message: e.message().trim().to_string(),
        }
    })?;
    Builder { file }.build(raw)
}

struct Builder<'a> {
    file: &'a str,
}

/// Everything about a family the later steps need.
struct FamilyBuild {
    name: String,
    kind: FamilyKind,
    rows: SharedConstraint,
    map: SharedConstraint,
    fused: FusedLeaf,
    cells: Option<u32>,
    exempt: Vec<(usize, usize)>,
    rule: RuleInfo,
}

impl Builder<'_> {
    fn err(&self, item: impl Into<String>, message: impl Into<String>) -> SceneError {
        SceneError::Invalid {
            file: self.file.to_string(),
            item: item.into(),
            message: message.into(),
        }
    }

    fn finite(&self, item: &str, what: &str, v: &[f64]) -> Result<(), SceneError> {
        match v.iter().find(|x| !x.is_finite()) {
            Some(x) => Err(self.err(item, format!("{what} must be a finite number, got {x}"))),
            None => Ok(()),
        }
    }

    fn interval(&self, item: &str, what: &str, l: [f64; 2]) -> Result<(f64, f64), SceneError> {
        self.finite(item, what, &l)?;
        if l[0] > l[1] {
            return Err(self.err(
                item,
                format!("{what} [{}, {}] is empty (lower > upper)", l[0], l[1]),
            ));
        }
        Ok((l[0], l[1]))
    }

    fn shape(&self, item: &str, s: &ShapeFile) -> Result<(Option<String>, ShapeSpec), SceneError> {
        let positive = |what: &str, v: f64| {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(self.err(item, format!("{what} must be a finite number > 0, got {v}")))
            }
        };
        Ok(match s {
            ShapeFile::Capsule {
                name,
                from,
                to,
                radius,
            } => {
                self.finite(item, "capsule end", &[from[0], from[1], to[0], to[1]])?;
                positive("capsule radius", *radius)?;
                (
                    name.clone(),
                    ShapeSpec::Capsule {
                        from: *from,
                        to: *to,
                        radius: *radius,
                    },
                )
            }
            ShapeFile::Cuboid {
                name,
                center,
                half_extents,
                angle,
            } => {
                self.finite(
                    item,
                    "cuboid centre and angle",
                    &[center[0], center[1], *angle],
                )?;
                positive("cuboid half extent", half_extents[0])?;
                positive("cuboid half extent", half_extents[1])?;
                (
                    name.clone(),
                    ShapeSpec::Cuboid {
                        center: *center,
                        half_extents: *half_extents,
                        angle: *angle,
                    },
                )
            }
            ShapeFile::Ball {
                name,
                center,
                radius,
            } => {
                self.finite(item, "ball centre", center)?;
                positive("ball radius", *radius)?;
                (
                    name.clone(),
                    ShapeSpec::Ball {
                        center: *center,
                        radius: *radius,
                    },
                )
            }
        })
    }

    fn joint(&self, item: &str, b: &BodyFile) -> Result<Joint, SceneError> {
        self.finite(item, "origin", &b.origin)?;
        let origin = Pose::new(b.origin[0], b.origin[1], b.origin[2]);
        let (kind, limits) = match &b.joint {
            JointFile::Fixed => (JointKind::Fixed, vec![]),
            JointFile::Revolute { limits } => (
                JointKind::Revolute,
                vec![self.interval(item, "joint limits", *limits)?],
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

    fn segments(&self, what: &str, v: &[SegmentFile]) -> Result<Vec<NamedSegment>, SceneError> {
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

    fn family(&self, graph: &TransitionGraph, item: &str, name: &str) -> Result<usize, SceneError> {
        graph
            .family_by_name(name)
            .map(|id| id.index())
            .ok_or_else(|| self.err(item, format!("unknown family '{name}'")))
    }

    fn build(&self, raw: SceneFile) -> Result<Scene, SceneError> {
        // Bodies and shapes.
        let mut body_index: HashMap<&str, usize> = HashMap::new();
        let mut specs = Vec::new();
        let mut shapes = Vec::new();
        let mut objects = Vec::new();
        for (i, b) in raw.robot.body.iter().enumerate() {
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
            for s in &b.shapes {
                let (_, spec) = self.shape(&item, s)?;
                shapes.push(BodyShape {
                    body: i,
                    shape: Collidable::new(spec),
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
        let n = tree.dof();
        if n == 0 {
            return Err(self.err("robot", "has no joint coordinates"));
        }
        let (lower, upper) = tree.limits();
        let bounds = Bounds::new(lower, upper).map_err(|e| self.err("robot", e.to_string()))?;

        // End-effectors.
        let mut end_effectors: Vec<EndEffector> = Vec::new();
        for e in &raw.robot.end_effector {
            let item = format!("end-effector '{}'", e.name);
            if end_effectors.iter().any(|x| x.name == e.name) {
                return Err(self.err(&item, "defined twice"));
            }
            let body = *body_index
                .get(e.body.as_str())
                .ok_or_else(|| self.err(&item, format!("unknown body '{}'", e.body)))?;
            self.finite(&item, "point", &e.point)?;
            end_effectors.push(EndEffector {
                name: e.name.clone(),
                body,
                point: e.point,
            });
        }

        // Static geometry.
        let mut obstacles = Vec::new();
        for (i, o) in raw.obstacle.iter().enumerate() {
            let default = format!("obstacle {}", i + 1);
            let item = match o {
                ShapeFile::Capsule { name, .. }
                | ShapeFile::Cuboid { name, .. }
                | ShapeFile::Ball { name, .. } => name
                    .as_ref()
                    .map_or(default.clone(), |n| format!("obstacle '{n}'")),
            };
            let (name, spec) = self.shape(&item, o)?;
            obstacles.push((name.unwrap_or(default), spec));
        }
        let bars = self.segments("bar", &raw.bar)?;
        let surfaces = self.segments("surface", &raw.surface)?;

        // Families.
        let ee = |item: &str, name: &str| {
            end_effectors
                .iter()
                .position(|e| e.name == name)
                .ok_or_else(|| self.err(item, format!("unknown end-effector '{name}'")))
        };
        let object = |item: &str, name: &str| {
            let b = *body_index
                .get(name)
                .ok_or_else(|| self.err(item, format!("unknown object '{name}'")))?;
            if objects.contains(&b) {
                Ok(b)
            } else {
                Err(self.err(
                    item,
                    format!("body '{name}' is not an object (set object = true on it)"),
                ))
            }
        };
        let find = |item: &str, what: &str, v: &[NamedSegment], name: &str| {
            v.iter()
                .find(|s| s.name == name)
                .cloned()
                .ok_or_else(|| self.err(item, format!("unknown {what} '{name}'")))
        };
        let contact = |spec: SegmentContactSpec| {
            let (r, m) = SegmentContact::pair(tree.clone(), spec);
            let fused = FusedLeaf::Contact(r.clone());
            (
                Box::new(r) as SharedConstraint,
                Box::new(m) as SharedConstraint,
                fused,
            )
        };
        let grasp_bar = |name: &str, e: usize, bar: &NamedSegment, cells| {
            let eff = &end_effectors[e];
            let (rows, map, fused) = contact(SegmentContactSpec {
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
                exempt: vec![],
                rule: RuleInfo::Bar {
                    ee: e,
                    from: bar.from,
                    to: bar.to,
                },
            }
        };
        let mut families: Vec<FamilyBuild> = Vec::new();
        for f in &raw.family {
            let built = match f {
                FamilyFile::GraspBar {
                    name,
                    end_effector,
                    bar,
                    cells,
                } => {
                    let item = format!("family '{name}'");
                    let e = ee(&item, end_effector)?;
                    let b = find(&item, "bar", &bars, bar)?;
                    grasp_bar(name, e, &b, *cells)
                }
                FamilyFile::InBox {
                    name,
                    body,
                    point,
                    min,
                    max,
                    cells,
                } => {
                    let item = format!("family '{name}'");
                    let b = *body_index
                        .get(body.as_str())
                        .ok_or_else(|| self.err(&item, format!("unknown body '{body}'")))?;
                    self.finite(
                        &item,
                        "point and box corners",
                        &[point[0], point[1], min[0], min[1], max[0], max[1]],
                    )?;
                    if !(min[0] < max[0] && min[1] < max[1]) {
                        return Err(self.err(&item, "empty box (need min < max in x and y)"));
                    }
                    let in_box = FrameInBox::new(tree.clone(), b, *point, *min, *max);
                    FamilyBuild {
                        name: name.clone(),
                        kind: FamilyKind::InBox {
                            body: body.clone(),
                            min: *min,
                            max: *max,
                        },
                        rows: Box::new(NoRows { n }),
                        map: Box::new(in_box.clone()),
                        fused: FusedLeaf::InBox(in_box),
                        cells: *cells,
                        exempt: vec![],
                        rule: RuleInfo::Box(Aabb {
                            min: *min,
                            max: *max,
                        }),
                    }
                }
                FamilyFile::OnSurface {
                    name,
                    object: obj,
                    surface,
                    point,
                    offset,
                    angle,
                    cells,
                } => {
                    let item = format!("family '{name}'");
                    let o = object(&item, obj)?;
                    let s = find(&item, "surface", &surfaces, surface)?;
                    self.finite(
                        &item,
                        "point, offset and angle",
                        &[point[0], point[1], *offset, *angle],
                    )?;
                    let (rows, map, fused) = contact(SegmentContactSpec {
                        point_body: o,
                        point: *point,
                        segment_body: None,
                        from: s.from,
                        to: s.to,
                        offset: *offset,
                        angle: Some(*angle),
                    });
                    FamilyBuild {
                        name: name.clone(),
                        kind: FamilyKind::OnSurface {
                            object: obj.clone(),
                            surface: surface.clone(),
                        },
                        rows,
                        map,
                        fused,
                        cells: *cells,
                        exempt: vec![],
                        rule: RuleInfo::Surface { object: o },
                    }
                }
                FamilyFile::Held {
                    name,
                    end_effector,
                    object: obj,
                    from,
                    to,
                    offset,
                    angle,
                    cells,
                } => {
                    let item = format!("family '{name}'");
                    let e = ee(&item, end_effector)?;
                    let o = object(&item, obj)?;
                    self.finite(
                        &item,
                        "grasp segment and offset",
                        &[from[0], from[1], to[0], to[1], *offset],
                    )?;
                    if let Some(a) = angle {
                        self.finite(&item, "angle", &[*a])?;
                    }
                    if length(sub(*to, *from)) < 1e-9 {
                        return Err(self.err(&item, "grasp segment has zero length (from == to)"));
                    }
                    let eff = &end_effectors[e];
                    if eff.body == o {
                        return Err(self.err(&item, "an object cannot hold itself"));
                    }
                    let (rows, map, fused) = contact(SegmentContactSpec {
                        point_body: eff.body,
                        point: eff.point,
                        segment_body: Some(o),
                        from: *from,
                        to: *to,
                        offset: *offset,
                        angle: *angle,
                    });
                    FamilyBuild {
                        name: name.clone(),
                        kind: FamilyKind::Held {
                            end_effector: end_effector.clone(),
                            object: obj.clone(),
                        },
                        rows,
                        map,
                        fused,
                        cells: *cells,
                        exempt: vec![(eff.body, o)],
                        rule: RuleInfo::Held { ee: e, object: o },
                    }
                }
            };
            families.push(built);
        }
        for r in &raw.grasp_rule {
            let item = format!("grasp rule for '{}'", r.end_effector);
            let e = ee(&item, &r.end_effector)?;
            let chosen: Vec<NamedSegment> = match &r.bars {
                None => bars.clone(),
                Some(names) => names
                    .iter()
                    .map(|b| find(&item, "bar", &bars, b))
                    .collect::<Result<_, _>>()?,
            };
            for b in &chosen {
                families.push(grasp_bar(&format!("{}{}", r.prefix, b.name), e, b, None));
            }
        }
        if families.is_empty() {
            return Err(self.err("families", "the scene has no mode families"));
        }

        // Collision pairs per family.
        let collider = Collider::new(shapes, &obstacles.iter().map(|o| o.1).collect::<Vec<_>>());

        // Graph.
        let default_cells = raw.cells.unwrap_or(DEFAULT_CELLS_PER_DIM);
        let mut graph = TransitionGraph::with_default_cells(default_cells)
            .map_err(|e| self.err("cells", e.to_string()))?;
        for f in &families {
            let item = format!("family '{}'", f.name);
            let dim = f.map.codim();
            graph
                .add_family_with_cells(f.name.clone(), dim, f.cells.unwrap_or(default_cells))
                .map_err(|e| self.err(&item, e.to_string()))?;
        }
        let mut edges: Vec<(usize, usize)> = Vec::new();
        let info: Vec<RuleInfo> = families.iter().map(|f| f.rule.clone()).collect();
        for rule in &raw.edges.rules {
            match rule.as_str() {
                "bars_within_reach" => {
                    let reach = raw.edges.bar_reach.ok_or_else(|| {
                        self.err("edges", "rule 'bars_within_reach' needs bar_reach")
                    })?;
                    self.finite("edges", "bar_reach", &[reach])?;
                    if let Some(r) = raw.edges.box_reach {
                        self.finite("edges", "box_reach", &[r])?;
                    }
                    edges.extend(rules::bars_within_reach(&info, reach, raw.edges.box_reach));
                }
                "pick_place_handoff" => edges.extend(rules::pick_place_handoff(&info)),
                other => {
                    return Err(self.err(
                        "edges",
                        format!("unknown rule '{other}' (known: {})", EDGE_RULES.join(", ")),
                    ));
                }
            }
        }
        for [a, b] in &raw.edges.list {
            let item = format!("edge {a} -> {b}");
            let (x, y) = (
                self.family(&graph, &item, a)?,
                self.family(&graph, &item, b)?,
            );
            if x == y {
                return Err(self.err(&item, "an edge cannot lead from a family to itself"));
            }
            edges.push((x, y));
        }
        let mut seen = HashSet::new();
        for (a, b) in edges {
            if seen.insert((a, b)) {
                graph
                    .add_edge(FamilyId(a as u32), FamilyId(b as u32))
                    .map_err(|e| self.err("edges", e.to_string()))?;
            }
        }

        let families: Vec<Family> = families
            .into_iter()
            .map(|f| Family {
                pairs: collider.self_pairs(&tree, &f.exempt),
                name: f.name,
                kind: f.kind,
                rows: f.rows,
                map: f.map,
                fused: f.fused,
            })
            .collect();

        // Goal.
        let goal_family = self.family(&graph, "goal", &raw.goal.family)?;
        let gdim = families[goal_family].map.codim();
        let lower = raw.goal.lower.clone().unwrap_or_else(|| vec![0.0; gdim]);
        let upper = raw.goal.upper.clone().unwrap_or_else(|| vec![1.0; gdim]);
        for (what, v) in [("lower", &lower), ("upper", &upper)] {
            if v.len() != gdim {
                return Err(self.err(
                    "goal",
                    format!(
                        "{what} has {} entries, family '{}' has {gdim} co-parameters",
                        v.len(),
                        raw.goal.family
                    ),
                ));
            }
            if v.iter()
                .any(|x| !(x.is_finite() && (0.0..=1.0).contains(x)))
            {
                return Err(self.err("goal", format!("{what} must lie in [0, 1]")));
            }
        }
        if lower.iter().zip(&upper).any(|(l, u)| l > u) {
            return Err(self.err("goal", "empty co-parameter box (lower > upper)"));
        }

        // Start.
        let start_family = self.family(&graph, "start", &raw.start.family)?;
        for k in raw.start.joints.keys() {
            if !body_index.contains_key(k.as_str()) {
                return Err(self.err("start", format!("unknown body '{k}' in joints")));
            }
        }
        let mut q0 = vec![0.0; n];
        for b in 0..tree.body_count() {
            let name = tree.body_name(b).unwrap_or("?");
            let dof = tree.joint(b).map_or(0, |j| j.kind.dof());
            let off = tree.coordinate_offset(b).unwrap_or(0);
            let values: Vec<f64> = match raw.start.joints.get(name) {
                None if dof == 0 => vec![],
                None => return Err(self.err("start", format!("no joint value for body '{name}'"))),
                Some(JointValue::One(v)) => vec![*v],
                Some(JointValue::Many(v)) => v.clone(),
            };
            if values.len() != dof {
                return Err(self.err(
                    "start",
                    format!(
                        "body '{name}' needs {dof} joint value(s), got {}",
                        values.len()
                    ),
                ));
            }
            self.finite("start", &format!("joint value of '{name}'"), &values)?;
            q0[off..off + dof].copy_from_slice(&values);
        }
        let fam = &families[start_family];
        let mut q = q0.clone();
        if fam.rows.codim() > 0 {
            Projector::default()
                .project(&*fam.rows, &mut q)
                .map_err(|e| {
                    self.err(
                        "start",
                        format!("cannot be put on a leaf of family '{}': {e}", fam.name),
                    )
                })?;
            let moved = norm(&q.iter().zip(&q0).map(|(a, b)| a - b).collect::<Vec<_>>());
            if moved > START_CORRECTION {
                return Err(self.err(
                    "start",
                    format!(
                        "off its leaf: the joint values are {moved:.3} away from family '{}' \
                         (at most {START_CORRECTION} is corrected)",
                        fam.name
                    ),
                ));
            }
        }
        let mut theta = vec![0.0; fam.map.codim()];
        fam.map.function(&q, &mut theta);
        if theta
            .iter()
            .any(|t| !(t.is_finite() && (-1e-9..=1.0 + 1e-9).contains(t)))
        {
            return Err(self.err(
                "start",
                format!(
                    "off its leaf: co-parameter {theta:?} of family '{}' is outside [0, 1] \
                     (e.g. past the end of its bar)",
                    fam.name
                ),
            ));
        }
        theta.iter_mut().for_each(|t| *t = t.clamp(0.0, 1.0));
        let (lo, hi) = (bounds.lower(), bounds.upper());
        if let Some(i) = (0..n).find(|&i| q[i] < lo[i] || q[i] > hi[i]) {
            let body = (0..tree.body_count())
                .rev()
                .find(|&b| tree.coordinate_offset(b).is_some_and(|o| o <= i))
                .unwrap_or(0);
            let k = i - tree.coordinate_offset(body).unwrap_or(0);
            return Err(self.err(
                "start",
                format!(
                    "body '{}' coordinate {} = {} is outside its joint limits [{}, {}]",
                    tree.body_name(body).unwrap_or("?"),
                    k + 1,
                    q[i],
                    lo[i],
                    hi[i]
                ),
            ));
        }
        let start_mode = Mode::new(FamilyId(start_family as u32), theta);
        let goal = Goal {
            family: FamilyId(goal_family as u32),
            theta_lower: lower,
            theta_upper: upper,
            configuration: None,
        };
        let fallback = Family {
            name: String::new(),
            kind: FamilyKind::InBox {
                body: String::new(),
                min: [0.0; 2],
                max: [1.0; 2],
            },
            rows: Box::new(NoRows { n }),
            map: Box::new(NoRows { n }),
            fused: FusedLeaf::None,
            pairs: vec![],
        };
        let scene = Scene {
            name: raw.name,
            description: raw.description,
            min_transitions: raw.min_transitions as usize,
            tree,
            end_effectors,
            objects,
            collider,
            families,
            graph,
            bounds,
            start: q,
            start_mode,
            goal,
            obstacles,
            bars,
            surfaces,
            fallback,
        };
        if !scene.is_collision_free(&scene.start, scene.start_mode.family) {
            let why = scene.collision_report(&scene.start, scene.start_mode.family);
            return Err(self.err("start", format!("in collision: {}", why.join("; "))));
        }
        let reachable = scene
            .graph
            .is_reachable(scene.start_mode.family, scene.goal.family)
            .unwrap_or(false);
        if !reachable {
            return Err(self.err(
                "goal",
                format!(
                    "family '{}' cannot be reached from the start family '{}' in the transition graph",
                    raw.goal.family, raw.start.family
                ),
            ));
        }
        Ok(scene)
    }
}
