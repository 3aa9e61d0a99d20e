//! A 3-D scene's pictures: the robot, its movable objects, obstacles, bars and goal boxes of a
//! [`SpatialScene`](domains::SpatialScene) and a plan file's path (or the robot at the start
//! when there is no plan) as a [`Plan3d`], drawn by [`three_view`] and [`page`]. What
//! [`Setup::svg`](crate::Setup::svg) and [`Setup::html`](crate::Setup::html) call for a 3-D
//! scene.

use super::{Marker, Plan3d, page, three_view};
use crate::plan_file::{PlanFile, SegmentRecord};
use crate::scene::LoadedScene;
use domains::SpatialScene;
use domains::spatial::SpatialFamilyKind;
use multimodal_planner::MultiModalProblem;
use robot3d::Obstacle;

/// The three-view SVG of `plan` on `scene` (the 3-D scene of `loaded`) (the scene with the robot at the start when
/// `plan` is `None` or holds no path).
pub fn svg(loaded: &LoadedScene, scene: &SpatialScene, plan: Option<&PlanFile>) -> String {
    let parts = Parts::of(loaded, scene, plan);
    three_view::render(&parts.plan3d(scene))
}

/// The 3-D page of `plan` on `scene` (the robot at the start when the plan holds no path).
pub fn html(loaded: &LoadedScene, scene: &SpatialScene, plan: &PlanFile) -> String {
    let parts = Parts::of(loaded, scene, Some(plan));
    page::render(&parts.plan3d(scene))
}

/// What a [`Plan3d`] borrows, owned.
struct Parts {
    title: String,
    obstacles: Vec<Obstacle>,
    markers: Vec<Marker>,
    objects: Vec<usize>,
    segments: Vec<SegmentRecord>,
}

impl Parts {
    fn of(loaded: &LoadedScene, scene: &SpatialScene, plan: Option<&PlanFile>) -> Self {
        let path = plan.and_then(|p| p.path.clone()).filter(|s| !s.is_empty());
        let title = match (plan, &path) {
            (Some(p), Some(segments)) => format!(
                "{} \u{2014} {}, seed {}, {} mode changes",
                p.scene,
                p.planner,
                p.seed,
                segments.len().saturating_sub(1)
            ),
            (Some(p), None) => format!("{} \u{2014} not solved", p.scene),
            (None, _) => scene.name().to_string(),
        };
        let segments = path.unwrap_or_else(|| vec![start_segment(loaded, scene)]);
        Self {
            title,
            obstacles: scene.collider().obstacles().cloned().collect(),
            markers: markers(scene),
            objects: scene.objects().iter().map(|o| o.link).collect(),
            segments,
        }
    }

    fn plan3d<'a>(&'a self, scene: &'a SpatialScene) -> Plan3d<'a> {
        Plan3d {
            title: &self.title,
            robot: scene.robot(),
            obstacles: &self.obstacles,
            markers: &self.markers,
            objects: &self.objects,
            segments: &self.segments,
        }
    }
}

/// The start configuration as a one-configuration segment of the start family.
fn start_segment(loaded: &LoadedScene, scene: &SpatialScene) -> SegmentRecord {
    let mode = scene.start_mode();
    SegmentRecord {
        family: loaded.family_name(mode.family),
        theta: mode.theta.clone(),
        configurations: vec![scene.start_configuration().to_vec()],
    }
}

/// The bars and the boxes of the in-box families (the goal regions).
fn markers(scene: &SpatialScene) -> Vec<Marker> {
    let bars = scene.bars().iter().map(|b| Marker::Bar {
        from: b.from,
        to: b.to,
    });
    let boxes =
        scene
            .graph()
            .families()
            .iter()
            .filter_map(|f| match scene.family_kind(f.id())? {
                SpatialFamilyKind::InBox { min, max, .. } => Some(Marker::Region {
                    min: *min,
                    max: *max,
                }),
                SpatialFamilyKind::GraspBar { .. }
                | SpatialFamilyKind::OnRectangle { .. }
                | SpatialFamilyKind::Held { .. } => None,
            });
    bars.chain(boxes).collect()
}
