//! A point of a link inside an axis-aligned box (a goal region): the family has no rows of
//! its own, and the co-parameter map is the point's position in the box, normalised to
//! [0, 1]^3.

use super::point_on_segment::FamilyError;
use super::{check_links, with_kinematics};
use crate::math::Vec3;
use crate::robot::Robot;
use constraint_manifold::Constraint;
use std::ops::Deref;

/// The co-parameter map theta(q) = ((p(q) - min) / (max - min)) per axis, p the link point
/// in the world: three rows, affine in the point, so smooth everywhere; its values lie in
/// [0, 1]^3 exactly when the point is in the box.
///
/// Generic over how the robot is held, like
/// [`PointOnSegmentOf`](super::PointOnSegmentOf): `FrameInBox<&Robot>` borrows it,
/// `FrameInBox<Arc<Robot>>` owns a share.
#[derive(Debug, Clone)]
pub struct FrameInBox<R> {
    robot: R,
    link: usize,
    point: Vec3,
    min: Vec3,
    /// 1 / (max - min) per axis.
    scale: Vec3,
}

impl<R: Deref<Target = Robot>> FrameInBox<R> {
    /// `point` (in the frame of `link`; the link's origin for `[0, 0, 0]`) in the box
    /// `[min, max]`, which must be finite with `min < max` on every axis.
    pub fn new(
        robot: R,
        link: usize,
        point: Vec3,
        (min, max): (Vec3, Vec3),
    ) -> Result<Self, FamilyError> {
        check_links(&robot, [link])?;
        let finite = point.iter().chain(&min).chain(&max).all(|v| v.is_finite());
        if !finite || (0..3).any(|i| min[i] >= max[i]) {
            return Err(FamilyError::Degenerate(
                "the box must be finite with min < max on every axis",
            ));
        }
        let scale = [0, 1, 2].map(|i| 1.0 / (max[i] - min[i]));
        if scale.iter().any(|s| !s.is_finite()) {
            return Err(FamilyError::Degenerate("the box is too thin"));
        }
        Ok(FrameInBox {
            robot,
            link,
            point,
            min,
            scale,
        })
    }

    /// The box as (min, max).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let max = [0, 1, 2].map(|i| self.min[i] + 1.0 / self.scale[i]);
        (self.min, max)
    }

    /// The co-parameter dimension (3).
    pub fn coparameter_dim(&self) -> usize {
        3
    }
}

impl<R: Deref<Target = Robot>> Constraint for FrameInBox<R> {
    fn ambient_dim(&self) -> usize {
        self.robot.dof()
    }

    fn codim(&self) -> usize {
        3
    }

    fn function(&self, q: &[f64], out: &mut [f64]) {
        with_kinematics(&self.robot, q, self.link, self.point, false, |f, _, _| {
            let p = f.link(self.link).transform_point(self.point);
            for i in 0..3 {
                out[i] = (p[i] - self.min[i]) * self.scale[i];
            }
        })
    }

    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        let n = self.robot.dof();
        with_kinematics(&self.robot, q, self.link, self.point, true, |_, jp, _| {
            for i in 0..3 {
                for j in 0..n {
                    out[i * n + j] = jp[i * n + j] * self.scale[i];
                }
            }
        })
    }
}
