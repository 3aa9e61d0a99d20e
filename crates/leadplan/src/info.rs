//! What a scene is, for its author: the robot (bodies, joints, coordinates, end-effectors),
//! the families with their co-parameter dimension and cells, the family edges after the
//! rules expanded, and the graph distance from the start family to the goal family next to
//! the scene's stated `min_transitions`, and the planner settings its `[planner]` table sets
//! ([`SceneInfo`], printed by `leadplan info`).

use crate::scene::LoadedScene;
use domains::kinematics::JointKind;
use domains::{AnyScene, Scene, SpatialScene};
use multimodal_planner::MultiModalProblem;
use std::fmt;
use transition_graph::{FamilyId, TransitionGraph};

/// One body of the robot.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyInfo {
    /// Its name.
    pub name: String,
    /// Its parent's name (`None`: attached to the world).
    pub parent: Option<String>,
    /// The joint's kind (`fixed`, `revolute`, `prismatic`, `planar`; for a 3-D robot's
    /// link, URDF's kinds and `root`).
    pub joint: &'static str,
    /// The joint's coordinates' limits.
    pub limits: Vec<(f64, f64)>,
}

/// One mode family.
#[derive(Debug, Clone, PartialEq)]
pub struct FamilyInfo {
    /// Its name.
    pub name: String,
    /// Its kind as the scene file names it (`grasp_bar`, `in_box`, ...).
    pub kind: &'static str,
    /// Co-parameter dimension.
    pub dim: usize,
    /// Cells of its co-parameter grid (per dimension, and in all).
    pub cells_per_dim: u32,
    /// Cells in all.
    pub cells: u32,
}

/// A scene's structure, from the loaded scene alone (nothing is planned).
#[derive(Debug, Clone, PartialEq)]
pub struct SceneInfo {
    /// The scene's name.
    pub name: String,
    /// Its one-line description.
    pub description: String,
    /// Where it came from.
    pub source: String,
    /// The digest plan files record.
    pub digest: String,
    /// The robot's bodies, in tree order.
    pub bodies: Vec<BodyInfo>,
    /// Configuration coordinates.
    pub dof: usize,
    /// End-effectors by name, with the body they are on.
    pub end_effectors: Vec<(String, String)>,
    /// The families.
    pub families: Vec<FamilyInfo>,
    /// The family edges (from, to), by name, as the planner sees them.
    pub edges: Vec<(String, String)>,
    /// The start family.
    pub start: String,
    /// The goal family.
    pub goal: String,
    /// Fewest family edges from start to goal (`None`: the goal family is unreachable).
    pub graph_distance: Option<usize>,
    /// The scene's stated lower bound on mode changes.
    pub min_transitions: usize,
    /// The planner settings the scene's `[planner]` table sets to other than the defaults,
    /// as `(dotted key, TOML value)` ([`domains::PlannerSettings::non_default`]).
    pub planner: Vec<(String, String)>,
}

impl SceneInfo {
    /// The structure of `loaded`.
    pub fn of(loaded: &LoadedScene) -> Self {
        let scene = &loaded.scene;
        let graph = scene.graph();
        let (bodies, end_effectors) = match scene {
            AnyScene::Planar(s) => planar_robot(s),
            AnyScene::Spatial(s) => spatial_robot(s),
        };
        let kind = |id: FamilyId| match scene {
            AnyScene::Planar(s) => s.family_kind(id).map_or("?", |k| k.kind_name()),
            AnyScene::Spatial(s) => s.family_kind(id).map_or("?", |k| k.kind_name()),
        };
        let family_name = |id: FamilyId| {
            graph
                .family(id)
                .map_or_else(|_| format!("#{}", id.0), |f| f.name().to_owned())
        };
        let families = graph
            .families()
            .iter()
            .map(|f| FamilyInfo {
                name: f.name().to_owned(),
                kind: kind(f.id()),
                dim: f.dim(),
                cells_per_dim: f.grid().cells_per_dim(),
                cells: f.cell_count(),
            })
            .collect();
        let start = scene.start_mode().family;
        let goal = scene.goal().family;
        Self {
            name: loaded.name.clone(),
            description: loaded.description().to_owned(),
            source: loaded.source.clone(),
            digest: loaded.digest.clone(),
            bodies,
            dof: scene.dof(),
            end_effectors,
            families,
            edges: graph
                .edges()
                .map(|(_, a, b)| (family_name(a), family_name(b)))
                .collect(),
            start: family_name(start),
            goal: family_name(goal),
            graph_distance: graph_distance(graph, start, goal),
            min_transitions: scene.min_transitions(),
            planner: loaded.planner().non_default(),
        }
    }

    /// Remarks an author should read: an unreachable goal, or a stated bound below what
    /// the graph alone already needs.
    pub fn warnings(&self) -> Vec<String> {
        match self.graph_distance {
            None => vec![format!(
                "the goal family {} cannot be reached from the start family {} over the \
                 family edges: no plan exists; add an edge (or a reach rule) towards {}",
                self.goal, self.start, self.goal
            )],
            Some(d) if d > self.min_transitions => vec![format!(
                "min_transitions = {} but the family graph alone needs {d} mode changes: \
                 raise min_transitions to {d} (or more, if geometry needs more)",
                self.min_transitions
            )],
            Some(_) => Vec::new(),
        }
    }
}

/// The bodies and end-effectors (name, body) of a planar scene.
fn planar_robot(scene: &Scene) -> (Vec<BodyInfo>, Vec<(String, String)>) {
    let tree = scene.tree();
    let name_of = |i: usize| tree.body_name(i).unwrap_or("?").to_owned();
    let bodies = (0..tree.body_count())
        .map(|i| {
            let joint = tree.joint(i);
            BodyInfo {
                name: name_of(i),
                parent: tree.parent(i).map(name_of),
                joint: joint.map_or("fixed", |j| joint_name(&j.kind)),
                limits: joint.map(|j| j.limits.clone()).unwrap_or_default(),
            }
        })
        .collect();
    let end_effectors = scene
        .end_effectors()
        .iter()
        .map(|e| (e.name.clone(), name_of(e.body)))
        .collect();
    (bodies, end_effectors)
}

/// The links (as bodies, with their joint's kind and coordinate limits) and end-effectors
/// (name, link) of a 3-D scene.
fn spatial_robot(scene: &SpatialScene) -> (Vec<BodyInfo>, Vec<(String, String)>) {
    let robot = scene.robot();
    let (lower, upper) = (scene.bounds().lower(), scene.bounds().upper());
    let bodies = robot
        .links()
        .iter()
        .map(|link| {
            let joint = link.parent_joint.and_then(|j| robot.joints().get(j));
            BodyInfo {
                name: link.name.clone(),
                parent: joint
                    .and_then(|j| robot.links().get(j.parent))
                    .map(|p| p.name.clone()),
                joint: joint.map_or("root", |j| urdf_joint_name(j.kind)),
                limits: joint.map_or_else(Vec::new, |j| {
                    let first = j.first_coordinate;
                    (first..first + j.kind.coordinates())
                        .map(|i| (lower[i], upper[i]))
                        .collect()
                }),
            }
        })
        .collect();
    let end_effectors = scene
        .end_effectors()
        .iter()
        .map(|e| {
            let link = robot.links().get(e.link).map_or("?", |l| l.name.as_str());
            (e.name.clone(), link.to_owned())
        })
        .collect();
    (bodies, end_effectors)
}

/// A URDF joint kind as URDF names it.
fn urdf_joint_name(kind: robot3d::JointKind) -> &'static str {
    use robot3d::JointKind as K;
    match kind {
        K::Fixed => "fixed",
        K::Revolute => "revolute",
        K::Continuous => "continuous",
        K::Prismatic => "prismatic",
        K::Floating => "floating",
    }
}

/// Fewest family edges from `start` to `goal` (`Some(0)` when start is the goal family).
fn graph_distance(graph: &TransitionGraph, start: FamilyId, goal: FamilyId) -> Option<usize> {
    if start == goal {
        return Some(0);
    }
    graph
        .shortest_family_path(start, goal, usize::MAX)
        .map(|path| path.len() - 1)
}

fn joint_name(kind: &JointKind) -> &'static str {
    match kind {
        JointKind::Fixed => "fixed",
        JointKind::Revolute => "revolute",
        JointKind::Prismatic { .. } => "prismatic",
        JointKind::Planar => "planar",
    }
}

impl fmt::Display for SceneInfo {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "scene {}: {}", self.name, self.description)?;
        writeln!(f, "  from {} ({})", self.source, self.digest)?;
        writeln!(
            f,
            "robot: {} bodies, {} coordinates",
            self.bodies.len(),
            self.dof
        )?;
        for b in &self.bodies {
            let parent = b.parent.as_deref().unwrap_or("world");
            let limits: Vec<String> = b
                .limits
                .iter()
                .map(|(lo, hi)| format!("[{lo}, {hi}]"))
                .collect();
            writeln!(
                f,
                "  {} <- {parent}: {} {}",
                b.name,
                b.joint,
                limits.join(" ")
            )?;
        }
        for (name, body) in &self.end_effectors {
            writeln!(f, "  end-effector {name} on {body}")?;
        }
        writeln!(f, "families: {}", self.families.len())?;
        for fam in &self.families {
            writeln!(
                f,
                "  {} ({}): co-parameter dimension {}, {} cells ({} per dimension)",
                fam.name, fam.kind, fam.dim, fam.cells, fam.cells_per_dim
            )?;
        }
        writeln!(f, "edges: {}", self.edges.len())?;
        for (a, b) in &self.edges {
            writeln!(f, "  {a} -> {b}")?;
        }
        let distance = self
            .graph_distance
            .map_or_else(|| "unreachable".to_owned(), |d| d.to_string());
        writeln!(
            f,
            "start {} -> goal {}: graph distance {distance}; the scene states min_transitions = {}",
            self.start, self.goal, self.min_transitions
        )?;
        if self.planner.is_empty() {
            writeln!(
                f,
                "planner settings: the defaults (no [planner] table sets any)"
            )?;
        } else {
            writeln!(
                f,
                "planner settings the scene sets (other than the defaults): {}",
                self.planner.len()
            )?;
            for (key, value) in &self.planner {
                writeln!(f, "  {key} = {value}")?;
            }
        }
        for w in self.warnings() {
            writeln!(f, "warning: {w}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_count_hops_and_see_unreachable_goals() {
        let (g, start, goal) = chain(4);
        assert_eq!(graph_distance(&g, start, goal), Some(3));
        assert_eq!(graph_distance(&g, start, start), Some(0));
        assert_eq!(graph_distance(&g, goal, start), None);
    }

    fn chain(n: usize) -> (TransitionGraph, FamilyId, FamilyId) {
        let mut g = TransitionGraph::new();
        let ids: Vec<_> = (0..n)
            .map(|i| g.add_family(format!("F{i}"), 0).unwrap())
            .collect();
        for w in ids.windows(2) {
            g.add_edge(w[0], w[1]).unwrap();
        }
        (g, ids[0], ids[n - 1])
    }
}
