//! The loader of 3-D scenes: the planar loader's steps and checks (the same [`Builder`],
//! errors, limits, graph step, goal and start projection), with a URDF robot:
//!
//! 1. [`robot`]: the URDF (resolved against the scene file, or a shipped robot for a
//!    shipped scene) -> the robot, its configuration box (the floating joints' position
//!    limits from the file) and the named link points; [`objects`]: the movable objects,
//!    added to the robot as links on floating joints.
//! 2. [`world`]: obstacles (box, sphere, cylinder with a pose) and bars; the collider with
//!    the disabled pairs.
//! 3. [`families`]: the file's families and the grasp rules' ones, each with the
//!    unit-quaternion rows; with objects, every family must rest or hold each of them, so
//!    that no object is free in any mode.
//! 4. the planar graph step, with the 3-D distances of the reach rule.
//! 5. the planar goal step; [`start`]: joint values by URDF joint name, onto the start leaf.
//! 6. here: the start checked for collisions and the goal for reachability.

mod families;
mod objects;
mod robot;
mod start;
mod world;

pub use robot::RobotFiles;

use super::Builder;
use crate::contact::touches_per_family;
use crate::families::NoRows;
use crate::scene::spatial_format::SpatialSceneFile;
use crate::scene::{PlannerSettings, SceneError};
use crate::spatial::{
    SPATIAL, Segment3, SpatialFamily, SpatialFamilyKind, SpatialObject, SpatialScene,
};
use multimodal_planner::{QueryStart, Task};
use robot3d::Collider;
use robot3d::math::add;

impl Builder<'_> {
    /// The steps in order, for a 3-D scene whose URDF is read from `robots`.
    pub(super) fn build_spatial(
        &self,
        raw: SpatialSceneFile,
        robots: RobotFiles,
        planner: PlannerSettings,
    ) -> Result<SpatialScene, SceneError> {
        self.check_spatial_counts(&raw)?;
        let urdf = self.urdf_robot(&raw.robot, robots)?;
        let urdf_bounds = self.spatial_bounds(&urdf, &raw.robot)?;
        let end_effectors = self.link_points(&urdf, &raw.robot.end_effector)?;
        let bars = self.bars(&raw.bar)?;
        let with = self.spatial_objects(urdf.clone(), urdf_bounds, &raw.object)?;
        let robot = with.robot.clone();
        let collider =
            self.spatial_collider(&robot, &raw.obstacle, &raw.robot.disabled_collisions)?;
        let families = self.spatial_families(
            &families::Context {
                builder: self,
                robot: &robot,
                end_effectors: &end_effectors,
                bars: &bars,
                objects: &with.objects,
            },
            &raw.family,
            &raw.grasp_rule,
        )?;
        self.every_object_fixed(&families, &with.objects)?;
        let vertices: Vec<_> = families.iter().map(|f| f.vertex()).collect();
        let ees = &raw.robot.end_effector;
        let graph = self.graph(raw.cells, &raw.edges, &vertices, &SPATIAL, ees)?;
        let tolerance = self.checked_tolerance(raw.contact_tolerance, || {
            world_extent(&collider, &bars, &families)
        })?;
        let own: Vec<_> = families
            .iter()
            .map(|f| f.own_touches(&collider, tolerance))
            .collect();
        let touches = touches_per_family(&graph, &own);
        let families = families
            .into_iter()
            .zip(touches)
            .map(|(f, t)| {
                let item = format!("family '{}'", f.name);
                f.into_family(&collider, &t, tolerance)
                    .map_err(|e| self.err(item, e.to_string()))
            })
            .collect::<Result<Vec<SpatialFamily>, SceneError>>()?;
        let goal = self.goal(&raw.goal, &graph)?;
        let (start, start_mode) =
            self.spatial_start(&raw.start, &urdf, &with, &graph, &families)?;
        let n = robot.dof();
        let scene = SpatialScene {
            name: raw.name,
            description: raw.description,
            min_transitions: raw.min_transitions as usize,
            urdf: raw.robot.urdf,
            robot,
            collider,
            end_effectors,
            bars,
            objects: with.objects,
            families,
            no_rows: NoRows { n },
            graph,
            bounds: with.bounds,
            task: Task {
                start: QueryStart {
                    configuration: start,
                    mode: start_mode,
                },
                goal,
            },
            contact_tolerance: tolerance,
            planner,
        };
        let start = &scene.task.start;
        let (q, family) = (&start.configuration, start.mode.family);
        self.check_start_and_goal(
            scene.is_collision_free(q, family),
            || scene.collision_report(q, family),
            &scene.graph,
            &scene.task,
            (&raw.start.family, &raw.goal.family),
        )?;
        Ok(scene)
    }

    /// In a scene with objects, every family rests or holds each object (a family of
    /// another kind, or of one object among several, would leave an object free to drift
    /// in its modes). Families fixing several objects at once are not in the format yet.
    fn every_object_fixed(
        &self,
        families: &[families::SpatialFamilyBuild],
        objects: &[SpatialObject],
    ) -> Result<(), SceneError> {
        for f in families {
            let fixed = f.kind.object();
            if let Some(o) = objects.iter().find(|o| fixed != Some(o.name.as_str())) {
                return Err(self.err(
                    format!("family '{}'", f.name),
                    format!(
                        "leaves object '{}' free: in a scene with objects every family must \
                         rest (on_rectangle) or hold (held) each object, and a family fixes \
                         one object",
                        o.name
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The counts of the file's lists and its default cells, within their limits.
    fn check_spatial_counts(&self, raw: &SpatialSceneFile) -> Result<(), SceneError> {
        let lists = [
            raw.robot.end_effector.len(),
            raw.obstacle.len(),
            raw.bar.len(),
        ];
        self.check_list_counts(lists, None, raw.family.len(), raw.cells)
    }
}

/// The larger side of the box holding the obstacles, bars and resting rectangles (`None`
/// without any): the scale of the default contact tolerance.
fn world_extent(
    collider: &Collider,
    bars: &[Segment3],
    families: &[families::SpatialFamilyBuild],
) -> Option<f64> {
    let rectangles = families.iter().filter_map(|f| match &f.kind {
        SpatialFamilyKind::OnRectangle { rectangle: r, .. } => Some([
            r.corner,
            add(r.corner, r.edge1),
            add(r.corner, r.edge2),
            add(add(r.corner, r.edge1), r.edge2),
        ]),
        _ => None,
    });
    let points = bars
        .iter()
        .flat_map(|b| [b.from, b.to])
        .chain(rectangles.flatten());
    let boxes = collider
        .obstacle_bounds()
        .into_iter()
        .chain(points.map(|p| (p, p)));
    boxes
        .reduce(|(a0, a1), (b0, b1)| {
            (
                std::array::from_fn(|i| a0[i].min(b0[i])),
                std::array::from_fn(|i| a1[i].max(b1[i])),
            )
        })
        .map(|(lo, hi)| (0..3).map(|i| hi[i] - lo[i]).fold(0.0, f64::max))
}
