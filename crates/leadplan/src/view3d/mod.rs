//! Pictures of 3-D plans: a [`Plan3d`] (a `robot3d` robot, its obstacles and a path as
//! plan-file segments) drawn as a three-view SVG ([`three_view`]: top, front and side
//! orthographic projections of the swept robot) and as a self-contained 3-D page
//! ([`page`]: the vendored three.js, an orbit view with play and a slider, the three views
//! beneath as the picture that needs no WebGL). This module owns the placing of the robot's
//! collision geometry along the path (movable objects are links of the robot, so they move
//! with the plan; they are drawn in their own colour); the 2-D pictures are [`crate::svg`]
//! and [`crate::html`].

pub mod page;
pub mod scene;
pub mod three_view;

use crate::plan_file::SegmentRecord;
use robot3d::math::{add, cross, norm, scale, sub};
use robot3d::{Frames, Geometry, KinematicsError, Mat3, Obstacle, Robot, Transform, Vec3};

/// A 3-D plan to draw.
#[derive(Debug, Clone, Copy)]
pub struct Plan3d<'a> {
    /// The picture's title (scene, planner, seed).
    pub title: &'a str,
    /// The robot.
    pub robot: &'a Robot,
    /// The fixed obstacles.
    pub obstacles: &'a [Obstacle],
    /// What the robot grasps and where it must go: bars and goal regions.
    pub markers: &'a [Marker],
    /// The links of `robot` that are movable objects (drawn in [`OBJECT_COLOUR`] at every
    /// configuration, so they move with the plan and with the hand that holds them).
    pub objects: &'a [usize],
    /// The path, one segment per mode (may be empty: the scene alone, robot nowhere).
    pub segments: &'a [SegmentRecord],
}

/// A part of the scene that is not an obstacle, drawn in its own colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Marker {
    /// A bar (a segment the robot grasps), drawn green.
    Bar {
        /// One end.
        from: Vec3,
        /// The other end.
        to: Vec3,
    },
    /// A region (a goal box), drawn orange and translucent.
    Region {
        /// Lower corner.
        min: Vec3,
        /// Upper corner.
        max: Vec3,
    },
}

/// The colour of bars (as in the 2-D pictures).
pub const BAR_COLOUR: &str = "#2e8b57";
/// The colour of regions.
pub const REGION_COLOUR: &str = "#f39c12";
/// The colour of movable objects (purple, as the rod of the 2-D handoff).
pub const OBJECT_COLOUR: &str = "#8e44ad";

impl Marker {
    /// The marker as geometry at its pose: a bar as a thin capsule of radius `bar_radius`
    /// from end to end, a region as a box.
    pub fn placed(&self, bar_radius: f64) -> Placed {
        match *self {
            Marker::Bar { from, to } => {
                let d = sub(to, from);
                Placed {
                    geometry: Geometry::Capsule {
                        radius: bar_radius,
                        half_length: norm(d) / 2.0,
                    },
                    pose: Transform {
                        rotation: z_along(d),
                        translation: scale(add(from, to), 0.5),
                    },
                }
            }
            Marker::Region { min, max } => Placed {
                geometry: Geometry::Box {
                    half_extents: scale(sub(max, min), 0.5).map(f64::abs),
                },
                pose: Transform {
                    rotation: Transform::IDENTITY.rotation,
                    translation: scale(add(min, max), 0.5),
                },
            },
        }
    }

    /// Its colour.
    pub fn colour(&self) -> &'static str {
        match self {
            Marker::Bar { .. } => BAR_COLOUR,
            Marker::Region { .. } => REGION_COLOUR,
        }
    }
}

/// A rotation whose z axis points along `d` (the identity for a zero `d`).
fn z_along(d: Vec3) -> Mat3 {
    let n = norm(d);
    if n == 0.0 || !n.is_finite() {
        return Transform::IDENTITY.rotation;
    }
    let z = scale(d, 1.0 / n);
    // Any unit vector not along z, made perpendicular to it.
    let seed = if z[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let x = cross(seed, z);
    let x = scale(x, 1.0 / norm(x));
    let y = cross(z, x);
    Mat3([[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]])
}

/// The radius bars are drawn with: a hundredth of the scene's extent, at least 5 mm.
pub fn bar_radius(plan: &Plan3d<'_>) -> f64 {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for m in plan.markers {
        let (a, b) = match *m {
            Marker::Bar { from, to } => (from, to),
            Marker::Region { min, max } => (min, max),
        };
        for i in 0..3 {
            lo[i] = lo[i].min(a[i].min(b[i]));
            hi[i] = hi[i].max(a[i].max(b[i]));
        }
    }
    let extent = (0..3)
        .map(|i| hi[i] - lo[i])
        .filter(|e| e.is_finite())
        .fold(0.0, f64::max);
    (extent / 100.0).max(0.005)
}

/// One geometry at its world pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placed {
    /// The geometry.
    pub geometry: Geometry,
    /// Its world pose.
    pub pose: Transform,
}

/// Every collision shape of `robot` at configuration `q`, in link order then shape order
/// (the same order for every `q`), using `frames` as the workspace.
///
/// # Errors
/// [`KinematicsError`] when `q` does not fit the robot (wrong length, not finite).
pub fn robot_shapes_at(
    robot: &Robot,
    frames: &mut Frames,
    q: &[f64],
) -> Result<Vec<Placed>, KinematicsError> {
    robot.forward_kinematics(q, frames)?;
    Ok(robot
        .links()
        .iter()
        .enumerate()
        .flat_map(|(i, link)| {
            let at = *frames.link(i);
            link.collision.iter().map(move |s| Placed {
                geometry: s.geometry,
                pose: at.compose(&s.origin),
            })
        })
        .collect())
}

/// For every collision shape of `plan.robot`, in the order of [`robot_shapes_at`], whether
/// it belongs to one of `plan.objects`.
pub fn object_shapes(plan: &Plan3d<'_>) -> Vec<bool> {
    plan.robot
        .links()
        .iter()
        .enumerate()
        .flat_map(|(i, link)| std::iter::repeat_n(plan.objects.contains(&i), link.collision.len()))
        .collect()
}

/// The obstacles as placed geometry.
pub fn obstacle_shapes(obstacles: &[Obstacle]) -> Vec<Placed> {
    obstacles
        .iter()
        .map(|o| Placed {
            geometry: o.geometry,
            pose: o.pose,
        })
        .collect()
}

/// The configurations to draw of `segments`: (segment, index) pairs sub-sampled to at most
/// `most` (every segment's first and last always kept: the transitions).
pub fn key_frames(segments: &[SegmentRecord], most: usize) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let total: usize = segments.iter().map(|s| s.configurations.len()).sum();
    let stride = total.div_ceil(most.max(1)).max(1);
    for (s, seg) in segments.iter().enumerate() {
        let n = seg.configurations.len();
        for k in 0..n {
            if k == 0 || k + 1 == n || k % stride == 0 {
                out.push((s, k));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_arm_has_its_shapes_placed_by_forward_kinematics() {
        let arm = robot3d::shipped::load("arm7").unwrap().unwrap();
        let mut frames = Frames::new(&arm);
        let zero = robot_shapes_at(&arm, &mut frames, &vec![0.0; arm.dof()]).unwrap();
        let count: usize = arm.links().iter().map(|l| l.collision.len()).sum();
        assert_eq!(zero.len(), count);
        let mut bent = vec![0.0; arm.dof()];
        bent[1] = 1.0;
        let moved = robot_shapes_at(&arm, &mut frames, &bent).unwrap();
        assert_eq!(moved.len(), count);
        assert!(zero.iter().zip(&moved).any(|(a, b)| a.pose != b.pose));
        assert!(robot_shapes_at(&arm, &mut frames, &[0.0]).is_err());
    }

    #[test]
    fn a_bar_marker_is_a_capsule_from_end_to_end() {
        let bar = Marker::Bar {
            from: [1.0, 2.0, 3.0],
            to: [1.0, 4.0, 3.0],
        }
        .placed(0.01);
        let Geometry::Capsule { half_length, .. } = bar.geometry else {
            panic!("a capsule");
        };
        assert!((half_length - 1.0).abs() < 1e-12);
        let end = bar.pose.transform_point([0.0, 0.0, half_length]);
        assert!((end[1] - 4.0).abs() < 1e-12 && (end[0] - 1.0).abs() < 1e-12);
        let region = Marker::Region {
            min: [0.0; 3],
            max: [2.0, 2.0, 4.0],
        }
        .placed(0.01);
        assert_eq!(
            region.geometry,
            Geometry::Box {
                half_extents: [1.0, 1.0, 2.0]
            }
        );
        assert_eq!(region.pose.translation, [1.0, 1.0, 2.0]);
    }

    #[test]
    fn key_frames_keep_every_transition() {
        let seg = |n: usize| SegmentRecord {
            family: "F".into(),
            theta: vec![],
            configurations: vec![vec![0.0]; n],
        };
        let segments = [seg(100), seg(1), seg(50)];
        let frames = key_frames(&segments, 20);
        assert!(frames.len() <= 20 + 2 * segments.len());
        for (s, seg) in segments.iter().enumerate() {
            assert!(
                frames.contains(&(s, 0)) && frames.contains(&(s, seg.configurations.len() - 1))
            );
        }
    }
}
