//! Mode-family constraints of 3-D robots, as `constraint_manifold::Constraint`s with
//! analytic Jacobians and co-parameter maps into [0, 1]^d: a link point on a segment
//! ([`PointOnSegment`], grasp a bar; its co-parameter map [`SegmentPosition`]) and a link
//! point in an axis-aligned box ([`FrameInBox`], a goal region; no rows, the map is the
//! position in the box), an object resting on a planar rectangle ([`ObjectOnRectangle`]:
//! height and tilt fixed; the map [`RectanglePlacement`] is the position and yaw) and an
//! object held by a hand ([`ObjectHeld`]: the grasp frame fixed up to a slide along and a
//! turn about the object's grasp axis, the map [`GraspPosition`]). Each is generic over how
//! it holds the robot (`&Robot` or `Arc<Robot>`), so a problem can own its families.

mod coparameter_map;
mod frame_in_box;
mod held;
mod on_rectangle;
mod point_on_segment;

pub use coparameter_map::{CoparameterMap, Coparameters};
pub use frame_in_box::FrameInBox;
pub use held::{GraspPosition, Grip, ObjectHeld};
pub use on_rectangle::{ObjectOnRectangle, Rectangle, RectanglePlacement, RestingFrame};
pub use point_on_segment::{FamilyError, PointOnSegment, PointOnSegmentOf, SegmentPosition};

use crate::kinematics::{Frames, with_memo};
use crate::math::{Vec3, norm, scale};
use crate::robot::Robot;

/// Refuses the first of `links` out of range of `robot` (a family's constructor check).
fn check_links<const K: usize>(robot: &Robot, links: [usize; K]) -> Result<(), FamilyError> {
    match links.into_iter().find(|&l| l >= robot.links().len()) {
        Some(link) => Err(FamilyError::NoLink(link)),
        None => Ok(()),
    }
}

/// A unit vector along `v`, if `v` is finite and nonzero.
fn unit(v: Vec3) -> Option<Vec3> {
    let n = norm(v);
    (n > 1e-12 && n.is_finite()).then(|| scale(v, 1.0 / n))
}

/// Column `j` of a 3 x n block (a point Jacobian's position or orientation part).
fn col(m: &[f64], n: usize, j: usize) -> Vec3 {
    [m[j], m[n + j], m[2 * n + j]]
}

/// Runs `f` with the forward kinematics of `q` (and, when `jacobian` is set, the point
/// Jacobian of `point` on `link`) from the per-thread memo (shared by a leaf's rows), so
/// evaluations allocate only on a thread's first call for a robot of a new size.
fn with_kinematics<R>(
    robot: &Robot,
    q: &[f64],
    link: usize,
    point: Vec3,
    jacobian: bool,
    f: impl FnOnce(&Frames, &[f64], &[f64]) -> R,
) -> R {
    with_points(robot, q, [(link, point)], jacobian, |fr, [(jp, jr)]| {
        f(fr, jp, jr)
    })
}

/// [`with_kinematics`] for `K` points at once: `f` gets the frames and, per (link, point),
/// its (position, orientation) Jacobian blocks (empty unless `jacobian`).
fn with_points<T, const K: usize>(
    robot: &Robot,
    q: &[f64],
    points: [(usize, Vec3); K],
    jacobian: bool,
    f: impl FnOnce(&Frames, [(&[f64], &[f64]); K]) -> T,
) -> T {
    with_memo(|memo| {
        memo.frames(robot, q);
        let index = points
            .map(|(link, point)| jacobian.then(|| memo.point_jacobian(robot, q, link, point)));
        let memo = &*memo;
        let blocks = index.map(|i| i.map_or((&[][..], &[][..]), |i| memo.jacobian(i)));
        f(memo.last_frames(), blocks)
    })
}
