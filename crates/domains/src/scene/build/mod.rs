//! The loader: TOML text -> checked [`Scene`], in named steps, each in its own file:
//!
//! 1. [`robot`]: bodies and joints -> the kinematic tree, body shapes and bounds; the
//!    end-effectors.
//! 2. [`world`]: obstacles -> their solids; bars and surfaces; the contact tolerance.
//! 3. [`families`]: the file's families and the grasp rules' families.
//! 4. [`graph`]: families and edge rules -> the transition graph.
//! 5. [`start_goal`]: the goal box; the start, projected onto its leaf (small errors are
//!    corrected, large ones reported) and checked for bounds.
//! 6. here: the scene, its start checked for collisions and its goal for reachability.
//!
//! Before step 1 the file is read: its `[constants]` first ([`Constants`]), then the
//! whole file with them in scope (errors located by line and column), then, when its robot
//! includes a robot file, the scene table with the include resolved
//! ([`scene_table`]).
//!
//! Every semantic check names the item it is about ([`checks`]); the steps run in the
//! order above, so the first error of a file is always the same one. A 3-D scene (its
//! `[robot]` names a URDF) goes through the same builder with a URDF robot instead of
//! steps 1 and 2 ([`spatial`]); [`parse_any_scene`] tells the two apart. Both kinds read
//! their `[planner]` table the same way, right after the file
//! ([`planner`](super::planner)).

mod checks;
mod families;
mod graph;
mod robot;
mod spatial;
mod start_goal;
mod world;

pub use spatial::RobotFiles;

use super::constants::{Constants, with_constants};
use super::error::{SceneError, parse_toml};
use super::format::SceneFile;
use super::include::scene_table;
use super::limits::{
    MAX_BODIES, MAX_END_EFFECTORS, MAX_FAMILIES, MAX_FILE_BYTES, MAX_OBSTACLES, MAX_SEGMENTS,
};
use super::planner::{Place, PlannerSettings};
use super::spatial_format::{SpatialSceneFile, is_spatial};
use crate::any_scene::AnyScene;
use crate::collision::{Collider, ModeContacts};
use crate::contact::touches_per_family;
use crate::families::NoRows;
use crate::problem::{Family, FamilyKind, FusedLeaf, Scene};
use crate::scene::rules;
use crate::shipped::{shipped_scene_text, shipped_scenes, shipped_spatial_scenes};
use multimodal_planner::{QueryStart, Task};
use std::path::Path;
use transition_graph::TransitionGraph;

/// Loads a shipped scene by name (e.g. `"long-monkey-6"`), or else the file at that path.
pub fn load_scene(name_or_path: &str) -> Result<Scene, SceneError> {
    if let Some(text) = shipped_scene_text(name_or_path) {
        return parse_scene_with(text, &format!("{name_or_path}.toml"), RobotFiles::Shipped);
    }
    let path = Path::new(name_or_path);
    if path.exists() {
        return load_scene_file(path);
    }
    Err(SceneError::UnknownScene {
        name: name_or_path.to_string(),
        available: shipped_scenes()
            .iter()
            .chain(shipped_spatial_scenes())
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

/// Loads a shipped scene by name, or else the file at that path, planar or 3-D (a 3-D
/// file's URDF is read relative to it; a shipped scene's is a robot shipped with
/// `robot3d`).
pub fn load_any_scene(name_or_path: &str) -> Result<AnyScene, SceneError> {
    if let Some(text) = shipped_scene_text(name_or_path) {
        return parse_any_scene_with(text, &format!("{name_or_path}.toml"), RobotFiles::Shipped);
    }
    let path = Path::new(name_or_path);
    if path.exists() {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| SceneError::Io {
            file: file.clone(),
            message: e.to_string(),
        })?;
        return parse_any_scene(&text, &file);
    }
    load_scene(name_or_path).map(AnyScene::from)
}

/// Parses and checks scene text of either kind; `file` names it in errors and locates a
/// 3-D scene's URDF (relative to `file`'s folder).
pub fn parse_any_scene(text: &str, file: &str) -> Result<AnyScene, SceneError> {
    parse_any_scene_with(text, file, RobotFiles::Disk)
}

/// [`parse_any_scene`] with the URDF (or a planar robot's included robot files) read from
/// `robots`.
pub fn parse_any_scene_with(
    text: &str,
    file: &str,
    robots: RobotFiles,
) -> Result<AnyScene, SceneError> {
    if is_spatial(text) {
        check_size(text, file)?;
        let constants = Constants::from_text(text, file)?;
        let raw: SpatialSceneFile = with_constants(&constants, || parse_toml(text, file))?;
        let planner = scene_planner(text, file)?;
        Builder { file }
            .build_spatial(raw, robots, planner)
            .map(AnyScene::from)
    } else {
        parse_scene_with(text, file, robots).map(AnyScene::from)
    }
}

/// Parses and checks planar scene text; `file` names it in errors and locates its robot
/// includes (relative to its folder). A 3-D scene is an error here (load it with
/// [`parse_any_scene`]).
pub fn parse_scene(text: &str, file: &str) -> Result<Scene, SceneError> {
    parse_scene_with(text, file, RobotFiles::Disk)
}

/// [`parse_scene`] with included robot files read from `robots`.
pub fn parse_scene_with(text: &str, file: &str, robots: RobotFiles) -> Result<Scene, SceneError> {
    if text.len() <= MAX_FILE_BYTES && is_spatial(text) {
        return Err(SceneError::Invalid {
            file: file.to_string(),
            item: "robot.urdf".to_string(),
            message: "a 3-D scene (its robot is a URDF): load it with                       domains::parse_any_scene or load_any_scene"
                .to_string(),
        });
    }
    let raw = read_scene_file(text, file, robots)?;
    let planner = scene_planner(text, file)?;
    Builder { file }.build(raw, planner)
}

/// The scene's `[planner]` settings over the defaults ([`PlannerSettings::layered`], the
/// one reader of planner settings), read the same for both kinds of scene; an error is
/// located in `file`.
fn scene_planner(text: &str, file: &str) -> Result<PlannerSettings, SceneError> {
    PlannerSettings::default()
        .layered(text, Place::SceneTable)
        .map_err(|e| {
            let message = format!("[planner] {}", e.message);
            match e.at {
                Some((line, column)) => SceneError::Parse {
                    file: file.to_string(),
                    line,
                    column,
                    message,
                },
                None => SceneError::Invalid {
                    file: file.to_string(),
                    item: "planner".to_string(),
                    message,
                },
            }
        })
}

/// The planar scene file of `text`: its constants, then the file with them in scope (errors
/// located), then, if its robot includes a robot file or sets limits, the scene with the
/// include resolved ([`scene_table`], errors located in the file that has them).
fn read_scene_file(text: &str, file: &str, robots: RobotFiles) -> Result<SceneFile, SceneError> {
    check_size(text, file)?;
    let constants = Constants::from_text(text, file)?;
    let raw: SceneFile = with_constants(&constants, || parse_toml(text, file))?;
    if raw.robot.include.is_none() && raw.robot.limits.is_empty() {
        return Ok(raw);
    }
    let table = scene_table(text, file, robots)?;
    with_constants(&constants, || {
        <SceneFile as serde::Deserialize>::deserialize(table)
    })
    .map_err(|e| SceneError::Invalid {
        file: file.to_string(),
        item: "robot".to_string(),
        message: format!("with its include and limits: {}", e.message().trim()),
    })
}

/// Scene text within the file-size limit.
fn check_size(text: &str, file: &str) -> Result<(), SceneError> {
    if text.len() > MAX_FILE_BYTES {
        return Err(SceneError::Invalid {
            file: file.to_string(),
            item: "file".to_string(),
            message: format!(
                "{} bytes, at most {MAX_FILE_BYTES} are supported",
                text.len()
            ),
        });
    }
    Ok(())
}

/// Builds a scene from a parsed file; `file` names it in errors.
struct Builder<'a> {
    file: &'a str,
}

impl Builder<'_> {
    /// The steps in order.
    fn build(&self, raw: SceneFile, planner: PlannerSettings) -> Result<Scene, SceneError> {
        self.check_counts(&raw)?;
        let robot = self.robot(&raw.robot.body)?;
        let end_effectors = self.end_effectors(&robot, &raw.robot.end_effector)?;
        let obstacles = self.obstacles(&raw.obstacle)?;
        let bars = self.segments("bar", &raw.bar)?;
        let surfaces = self.segments("surface", &raw.surface)?;
        let families = self.families(
            &families::Context {
                builder: self,
                robot: &robot,
                end_effectors: &end_effectors,
                bars: &bars,
                surfaces: &surfaces,
            },
            &raw.family,
            &raw.grasp_rule,
        )?;
        let collider = Collider::new(
            robot.shapes.clone(),
            obstacles.iter().map(|(_, s)| s.clone()).collect(),
        );
        let vertices: Vec<_> = families.iter().map(|f| f.vertex()).collect();
        let ees = &raw.robot.end_effector;
        let graph = self.graph(raw.cells, &raw.edges, &vertices, &rules::PLANAR, ees)?;
        let tolerance =
            self.contact_tolerance(raw.contact_tolerance, &collider, [&bars, &surfaces])?;
        let own: Vec<_> = families
            .iter()
            .map(|f| f.own_touches(&collider, tolerance))
            .collect();
        let touches = touches_per_family(&graph, &own);
        let families: Vec<Family> = families
            .into_iter()
            .zip(touches)
            .map(|(f, t)| f.into_family(&collider, &robot.tree, &t, tolerance))
            .collect();
        let goal = self.goal(&raw.goal, &graph)?;
        let (start, start_mode) = self.start(&raw.start, &robot, &graph, &families)?;
        let n = robot.tree.dof();
        let scene = Scene {
            name: raw.name,
            description: raw.description,
            min_transitions: raw.min_transitions as usize,
            tree: robot.tree,
            end_effectors,
            objects: robot.objects,
            collider,
            families,
            graph,
            bounds: robot.bounds,
            task: Task {
                start: QueryStart {
                    configuration: start,
                    mode: start_mode,
                },
                goal,
            },
            obstacles: obstacles
                .into_iter()
                .map(|(name, s)| (name, *s.spec()))
                .collect(),
            bars,
            surfaces,
            fallback: fallback_family(n),
            contact_tolerance: tolerance,
            planner,
        };
        let start = &scene.task.start;
        self.check_start_and_goal(
            scene.is_collision_free(&start.configuration, start.mode.family),
            || scene.collision_report(&start.configuration, start.mode.family),
            &scene.graph,
            &scene.task,
            (&raw.start.family, &raw.goal.family),
        )?;
        Ok(scene)
    }

    /// The counts of the file's lists and its default cells, within their
    /// [`limits`](crate::scene::limits), before anything is built from them (the families
    /// and edges the rules generate are counted as they are made).
    fn check_counts(&self, raw: &SceneFile) -> Result<(), SceneError> {
        if raw.robot.body.is_empty() {
            return Err(self.err(
                "robot",
                "no bodies: give [[robot.body]] entries or include a robot file",
            ));
        }
        self.count("robot", "bodies", raw.robot.body.len(), MAX_BODIES)?;
        let lists = [
            raw.robot.end_effector.len(),
            raw.obstacle.len(),
            raw.bar.len(),
        ];
        let (surfaces, families) = (Some(raw.surface.len()), raw.family.len());
        self.check_list_counts(lists, surfaces, families, raw.cells)
    }

    /// The counts both kinds of scene check, in this order: `[end-effectors, obstacles,
    /// bars]`, the surfaces (planar scenes only), the families; then the default cells.
    fn check_list_counts(
        &self,
        [end_effectors, obstacles, bars]: [usize; 3],
        surfaces: Option<usize>,
        families: usize,
        cells: Option<u32>,
    ) -> Result<(), SceneError> {
        self.count("robot", "end-effectors", end_effectors, MAX_END_EFFECTORS)?;
        self.count("obstacles", "obstacles", obstacles, MAX_OBSTACLES)?;
        self.count("bars", "bars", bars, MAX_SEGMENTS)?;
        if let Some(surfaces) = surfaces {
            self.count("surfaces", "surfaces", surfaces, MAX_SEGMENTS)?;
        }
        self.count("families", "families", families, MAX_FAMILIES)?;
        self.cells("cells", cells)
    }

    /// The start must be collision-free in its mode (`free`; `why` lists the contacts),
    /// and the goal family reachable from the start family in the graph.
    fn check_start_and_goal(
        &self,
        free: bool,
        why: impl FnOnce() -> Vec<String>,
        graph: &TransitionGraph,
        task: &Task,
        (start_family, goal_family): (&str, &str),
    ) -> Result<(), SceneError> {
        if !free {
            return Err(self.err("start", format!("in collision: {}", why().join("; "))));
        }
        let reachable = graph
            .is_reachable(task.start.mode.family, task.goal.family)
            .unwrap_or(false);
        if !reachable {
            return Err(self.err(
                "goal",
                format!(
                    "family '{goal_family}' cannot be reached from the start family '{start_family}' in the transition graph"
                ),
            ));
        }
        Ok(())
    }
}

/// The family a scene answers for an id outside its graph: no rows, no fused leaf, no pairs.
fn fallback_family(n: usize) -> Family {
    Family {
        name: String::new(),
        kind: FamilyKind::InBox {
            body: String::new(),
            min: [0.0; 2],
            max: [1.0; 2],
        },
        rows: Box::new(NoRows { n }),
        map: Box::new(NoRows { n }),
        fused: FusedLeaf::None,
        contacts: ModeContacts::default(),
    }
}
