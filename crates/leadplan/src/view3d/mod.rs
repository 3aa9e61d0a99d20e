//! Pictures of 3-D plans: a [`Plan3d`] (a `robot3d` robot, its obstacles and a path as
//! plan-file segments) drawn as a three-view SVG ([`three_view`]: top, front and side
//! orthographic projections of the swept robot) and as a self-contained 3-D page
//! ([`page`]: the vendored three.js, an orbit view with play and a slider, the three views
//! beneath as the picture that needs no WebGL). This module owns the placing of the robot's
//! collision geometry along the path; the 2-D pictures are [`crate::svg`] and
//! [`crate::html`].

pub mod page;
pub mod three_view;

use crate::plan_file::SegmentRecord;
use robot3d::{Frames, Geometry, KinematicsError, Obstacle, Robot, Transform};

/// A 3-D plan to draw.
#[derive(Debug, Clone, Copy)]
pub struct Plan3d<'a> {
    /// The picture's title (scene, planner, seed).
    pub title: &'a str,
    /// The robot.
    pub robot: &'a Robot,
    /// The fixed obstacles.
    pub obstacles: &'a [Obstacle],
    /// The path, one segment per mode (may be empty: the scene alone, robot nowhere).
    pub segments: &'a [SegmentRecord],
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
