//! A point of a link on a segment (grasp a bar or a handle): two rows keep the point on the
//! segment's line, an optional third keeps a link axis perpendicular to the segment, and the
//! co-parameter is the point's position along the segment in [0, 1].

use super::{CoparameterMap, Coparameters, check_links, col, unit, with_kinematics};
use crate::math::{Vec3, cross, dot, norm, scale, sub};
use crate::robot::Robot;
use constraint_manifold::Constraint;
use std::ops::Deref;

/// Why a family could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FamilyError {
    /// The link index is out of range.
    #[error("link {0} does not exist")]
    NoLink(usize),
    /// The segment has zero length, or a vector is zero or not finite.
    #[error("{0}")]
    Degenerate(&'static str),
}

/// F(q) = [n1 . (p(q) - a), n2 . (p(q) - a), (optionally) (R(q) g) . u], with p the link
/// point in the world, u the unit segment direction and n1, n2 unit normals of it; the
/// co-parameter is theta(q) = (p(q) - a) . u / |b - a|.
///
/// Generic over how the robot is held: [`PointOnSegment`] borrows it, and
/// `PointOnSegmentOf<Arc<Robot>>` owns a share of it (for problems that outlive a borrow).
#[derive(Debug, Clone)]
pub struct PointOnSegmentOf<R> {
    robot: R,
    link: usize,
    point: Vec3,
    a: Vec3,
    length: f64,
    u: Vec3,
    normals: [Vec3; 2],
    /// A unit axis in the link frame kept perpendicular to the segment.
    perpendicular: Option<Vec3>,
}

/// Two unit normals of the unit vector `u`, perpendicular to each other: the first from the
/// coordinate axis least aligned with `u`, the second by cross product.
pub(super) fn normals_of(u: Vec3) -> [Vec3; 2] {
    let k = (0..3)
        .min_by(|&i, &j| u[i].abs().total_cmp(&u[j].abs()))
        .unwrap_or(0);
    let mut e = [0.0; 3];
    e[k] = 1.0;
    let n1 = cross(u, e);
    let n1 = scale(n1, 1.0 / norm(n1));
    [n1, cross(u, n1)]
}

/// A point on a segment of a borrowed robot.
pub type PointOnSegment<'r> = PointOnSegmentOf<&'r Robot>;

impl<R: Deref<Target = Robot>> PointOnSegmentOf<R> {
    /// `point` (in the frame of `link`) on the segment from `a` to `b`; with
    /// `perpendicular`, that link-frame axis stays perpendicular to the segment.
    pub fn new(
        robot: R,
        link: usize,
        point: Vec3,
        (a, b): (Vec3, Vec3),
        perpendicular: Option<Vec3>,
    ) -> Result<Self, FamilyError> {
        check_links(&robot, [link])?;
        let d = sub(b, a);
        let length = norm(d);
        let finite = length.is_finite() && a.iter().chain(&point).all(|v| v.is_finite());
        if !(length > 1e-12 && finite) {
            return Err(FamilyError::Degenerate(
                "the segment must have a positive, finite length",
            ));
        }
        let u = scale(d, 1.0 / length);
        let [n1, n2] = normals_of(u);
        let perpendicular = perpendicular
            .map(|g| {
                unit(g).ok_or(FamilyError::Degenerate(
                    "the perpendicular axis must be nonzero",
                ))
            })
            .transpose()?;
        Ok(PointOnSegmentOf {
            robot,
            link,
            point,
            a,
            length,
            u,
            normals: [n1, n2],
            perpendicular,
        })
    }

    /// The co-parameter dimension (1).
    pub fn coparameter_dim(&self) -> usize {
        1
    }

    /// theta(q): the point's position along the segment, 0 at a and 1 at b (outside [0, 1]
    /// when the point is beyond an end).
    pub fn coparameter(&self, q: &[f64]) -> f64 {
        with_kinematics(&self.robot, q, self.link, self.point, false, |f, _, _| {
            let p = f.link(self.link).transform_point(self.point);
            dot(sub(p, self.a), self.u) / self.length
        })
    }

    /// d theta / d q into `out` (length dof).
    pub fn coparameter_jacobian(&self, q: &[f64], out: &mut [f64]) {
        let n = self.robot.dof();
        with_kinematics(&self.robot, q, self.link, self.point, true, |_, jp, _| {
            for (j, o) in out.iter_mut().enumerate().take(n) {
                *o = dot(col(jp, n, j), self.u) / self.length;
            }
        })
    }
}

/// The co-parameter map of a [`PointOnSegmentOf`] as a one-row constraint: theta(q).
pub type SegmentPosition<R> = CoparameterMap<PointOnSegmentOf<R>>;

impl<R: Deref<Target = Robot>> Coparameters for PointOnSegmentOf<R> {
    const DIM: usize = 1;

    fn map_function(&self, q: &[f64], out: &mut [f64]) {
        out[0] = self.coparameter(q);
    }

    fn map_jacobian(&self, q: &[f64], out: &mut [f64]) {
        self.coparameter_jacobian(q, out);
    }
}

impl<R: Deref<Target = Robot>> Constraint for PointOnSegmentOf<R> {
    fn ambient_dim(&self) -> usize {
        self.robot.dof()
    }

    fn codim(&self) -> usize {
        2 + usize::from(self.perpendicular.is_some())
    }

    fn function(&self, q: &[f64], out: &mut [f64]) {
        with_kinematics(&self.robot, q, self.link, self.point, false, |f, _, _| {
            let frame = f.link(self.link);
            let r = sub(frame.transform_point(self.point), self.a);
            out[0] = dot(self.normals[0], r);
            out[1] = dot(self.normals[1], r);
            if let Some(g) = self.perpendicular {
                out[2] = dot(frame.transform_vector(g), self.u);
            }
        })
    }

    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        let n = self.robot.dof();
        with_kinematics(&self.robot, q, self.link, self.point, true, |f, jp, jr| {
            // d (R g) . u / d q_j = (w_j x R g) . u = w_j . (R g x u).
            let lever = self
                .perpendicular
                .map(|g| cross(f.link(self.link).transform_vector(g), self.u));
            for j in 0..n {
                let v = col(jp, n, j);
                out[j] = dot(self.normals[0], v);
                out[n + j] = dot(self.normals[1], v);
                if let Some(l) = lever {
                    out[2 * n + j] = dot(col(jr, n, j), l);
                }
            }
        })
    }
}
