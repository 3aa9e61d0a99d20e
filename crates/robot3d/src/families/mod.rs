//! Mode-family constraints of 3-D robots, as `constraint_manifold::Constraint`s with
//! analytic Jacobians and co-parameter maps into [0, 1]^d: a link point on a segment
//! ([`PointOnSegment`], grasp a bar; its co-parameter map [`SegmentPosition`]) and a link
//! point in an axis-aligned box ([`FrameInBox`], a goal region; no rows, the map is the
//! position in the box). Each is generic over how it holds the robot (`&Robot` or
//! `Arc<Robot>`), so a problem can own its families.

mod frame_in_box;
mod point_on_segment;

pub use frame_in_box::FrameInBox;
pub use point_on_segment::{FamilyError, PointOnSegment, PointOnSegmentOf, SegmentPosition};

use crate::kinematics::Frames;
use crate::robot::Robot;
use std::cell::RefCell;

/// Per-thread buffers for a family's evaluation: frames and two 3 x dof Jacobian blocks.
#[derive(Debug, Default)]
struct Scratch {
    frames: Option<Frames>,
    position: Vec<f64>,
    orientation: Vec<f64>,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// Runs `f` with the forward kinematics of `q` (and, when `jacobian` is set, the point
/// Jacobian of `point` on `link`) in per-thread buffers, so evaluations allocate only on
/// a thread's first call for a robot of a new size.
fn with_kinematics<R>(
    robot: &Robot,
    q: &[f64],
    link: usize,
    point: crate::math::Vec3,
    jacobian: bool,
    f: impl FnOnce(&Frames, &[f64], &[f64]) -> R,
) -> R {
    SCRATCH.with(|cell| {
        let mut fresh = Scratch::default();
        let mut guard = cell.try_borrow_mut();
        let s: &mut Scratch = match guard.as_deref_mut() {
            Ok(s) => s,
            Err(_) => &mut fresh,
        };
        let frames = match &mut s.frames {
            Some(fr) if fr.poses.len() == robot.links().len() => fr,
            slot => slot.insert(Frames::new(robot)),
        };
        robot.fk_into(q, &mut frames.poses);
        let n = 3 * robot.dof();
        s.position.resize(n, 0.0);
        s.orientation.resize(n, 0.0);
        if jacobian {
            // Lengths were set just above, so this cannot fail.
            let _ =
                robot.point_jacobian(q, frames, link, point, &mut s.position, &mut s.orientation);
        }
        f(frames, &s.position, &s.orientation)
    })
}
