//! An object resting on a planar rectangle (a table top, a shelf): three rows fix the height
//! of an object point above the plane and keep an object axis along the plane's normal (no
//! tilt); the co-parameters are the point's position in the rectangle and the object's yaw
//! about the normal, each normalised to [0, 1].

use super::point_on_segment::FamilyError;
use super::{CoparameterMap, Coparameters, check_links, col, unit, with_points};
use crate::math::{Vec3, cross, dot, norm, sub};
use crate::robot::Robot;
use constraint_manifold::Constraint;
use std::f64::consts::PI;
use std::ops::Deref;

/// The rectangle: a corner and two perpendicular edges from it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rectangle {
    /// A corner.
    pub corner: Vec3,
    /// The first edge from the corner (its direction and length).
    pub edge1: Vec3,
    /// The second edge, perpendicular to the first.
    pub edge2: Vec3,
}

/// The object frame's parts the family uses, all in the object link's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RestingFrame {
    /// The point that rests at `height` above the plane (e.g. the middle of the base).
    pub point: Vec3,
    /// The axis kept along the plane's normal e1 x e2 (e.g. the object's z).
    pub up: Vec3,
    /// An axis perpendicular to `up` whose direction in the plane is the yaw.
    pub forward: Vec3,
}

/// F(q) = [n . (p - c) - h, (R u) . e1, (R u) . e2], with p the object point, u its up axis,
/// c the corner, e1, e2 the unit edges and n = e1 x e2; the co-parameters are
/// ((p - c) . e1 / |edge1|, (p - c) . e2 / |edge2|, (atan2((R f) . e2, (R f) . e1) + pi) / 2 pi)
/// with f the forward axis. The rows also hold with the object upside down (u = -n); a
/// projection from near upright stays upright. The yaw co-parameter jumps from 1 to 0 where
/// the forward axis points along -e1.
#[derive(Debug, Clone)]
pub struct ObjectOnRectangle<R> {
    robot: R,
    link: usize,
    frame: RestingFrame,
    corner: Vec3,
    e: [Vec3; 2],
    normal: Vec3,
    lengths: [f64; 2],
    height: f64,
}

impl<R: Deref<Target = Robot>> ObjectOnRectangle<R> {
    /// The object `link` resting on `rectangle` with its `frame.point` at `height` above
    /// the plane (on the side of e1 x e2).
    pub fn new(
        robot: R,
        link: usize,
        frame: RestingFrame,
        rectangle: Rectangle,
        height: f64,
    ) -> Result<Self, FamilyError> {
        check_links(&robot, [link])?;
        let bad = FamilyError::Degenerate;
        let (e1, e2) = match (unit(rectangle.edge1), unit(rectangle.edge2)) {
            (Some(a), Some(b)) if dot(a, b).abs() < 1e-9 => (a, b),
            _ => {
                return Err(bad(
                    "the rectangle's edges must be nonzero and perpendicular",
                ));
            }
        };
        let (up, forward) = match (unit(frame.up), unit(frame.forward)) {
            (Some(u), Some(f)) if dot(u, f).abs() < 1e-9 => (u, f),
            _ => {
                return Err(bad(
                    "the up and forward axes must be nonzero and perpendicular",
                ));
            }
        };
        let finite = frame
            .point
            .iter()
            .chain(&rectangle.corner)
            .chain(&[height])
            .all(|v| v.is_finite());
        if !finite {
            return Err(bad("the point, corner and height must be finite"));
        }
        Ok(ObjectOnRectangle {
            robot,
            link,
            frame: RestingFrame {
                point: frame.point,
                up,
                forward,
            },
            corner: rectangle.corner,
            e: [e1, e2],
            normal: cross(e1, e2),
            lengths: [norm(rectangle.edge1), norm(rectangle.edge2)],
            height,
        })
    }

    /// Runs `f` with the object point, its up and forward axes in the world, and (when
    /// `jacobian`) the point's position and the link's orientation Jacobians.
    fn eval<T>(
        &self,
        q: &[f64],
        jacobian: bool,
        f: impl FnOnce([Vec3; 3], &[f64], &[f64]) -> T,
    ) -> T {
        with_points(
            &self.robot,
            q,
            [(self.link, self.frame.point)],
            jacobian,
            |fr, [(jp, jr)]| {
                let pose = fr.link(self.link);
                let axes = [
                    pose.transform_point(self.frame.point),
                    pose.transform_vector(self.frame.up),
                    pose.transform_vector(self.frame.forward),
                ];
                f(axes, jp, jr)
            },
        )
    }
}

impl<R: Deref<Target = Robot>> Constraint for ObjectOnRectangle<R> {
    fn ambient_dim(&self) -> usize {
        self.robot.dof()
    }

    fn codim(&self) -> usize {
        3
    }

    fn function(&self, q: &[f64], out: &mut [f64]) {
        self.eval(q, false, |[p, u, _], _, _| {
            out[0] = dot(self.normal, sub(p, self.corner)) - self.height;
            out[1] = dot(u, self.e[0]);
            out[2] = dot(u, self.e[1]);
        })
    }

    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        let n = self.robot.dof();
        self.eval(q, true, |[_, u, _], jp, jr| {
            // d (R u) . e / d q_j = (w_j x R u) . e = w_j . (R u x e).
            let levers = [cross(u, self.e[0]), cross(u, self.e[1])];
            for j in 0..n {
                let (v, w) = (col(jp, n, j), col(jr, n, j));
                out[j] = dot(self.normal, v);
                out[n + j] = dot(w, levers[0]);
                out[2 * n + j] = dot(w, levers[1]);
            }
        })
    }
}

/// The co-parameter map of an [`ObjectOnRectangle`]: position in the rectangle and yaw.
pub type RectanglePlacement<R> = CoparameterMap<ObjectOnRectangle<R>>;

impl<R: Deref<Target = Robot>> Coparameters for ObjectOnRectangle<R> {
    const DIM: usize = 3;

    fn map_function(&self, q: &[f64], out: &mut [f64]) {
        self.eval(q, false, |[p, _, f], _, _| {
            let r = sub(p, self.corner);
            out[0] = dot(r, self.e[0]) / self.lengths[0];
            out[1] = dot(r, self.e[1]) / self.lengths[1];
            out[2] = (dot(f, self.e[1]).atan2(dot(f, self.e[0])) + PI) / (2.0 * PI);
        })
    }

    fn map_jacobian(&self, q: &[f64], out: &mut [f64]) {
        let n = self.robot.dof();
        self.eval(q, true, |[_, _, f], jp, jr| {
            let (a, b) = (dot(f, self.e[0]), dot(f, self.e[1]));
            // d atan2(b, a) = (a db - b da) / (a^2 + b^2); da = w . (R f x e1), db likewise.
            let k = 1.0 / ((a * a + b * b) * 2.0 * PI);
            let (la, lb) = (cross(f, self.e[0]), cross(f, self.e[1]));
            for j in 0..n {
                let (v, w) = (col(jp, n, j), col(jr, n, j));
                out[j] = dot(v, self.e[0]) / self.lengths[0];
                out[n + j] = dot(v, self.e[1]) / self.lengths[1];
                out[2 * n + j] = (a * dot(w, lb) - b * dot(w, la)) * k;
            }
        })
    }
}
