//! An object held by an end-effector: the grasp frame is fixed to the hand up to a slide
//! along the object's grasp axis and a turn about it. Four rows keep the hand point on the
//! grasp axis and a hand axis along it; the co-parameters are where along the grasp segment
//! and the turn about it, each normalised to [0, 1].

use super::point_on_segment::{FamilyError, normals_of};
use super::{CoparameterMap, Coparameters, check_links, col, unit, with_points};
use crate::math::{Vec3, cross, dot, norm, scale, sub};
use crate::robot::Robot;
use constraint_manifold::Constraint;
use std::f64::consts::PI;
use std::ops::Deref;

/// The hand's parts the family uses, in the hand link's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grip {
    /// The hand link.
    pub link: usize,
    /// The point kept on the object's grasp axis (between the fingers).
    pub point: Vec3,
    /// The hand axis kept along the grasp axis (e.g. the finger-closing normal's
    /// perpendicular).
    pub axis: Vec3,
    /// An axis perpendicular to `axis` whose direction about the grasp axis is the turn.
    pub reference: Vec3,
}

/// With d = p_H - o_O (hand point minus object origin, world), G, N1, N2 the object's grasp
/// direction and two unit normals of it (rotated into the world), K and M the hand's axis and
/// reference: F(q) = [d . N1 - a . n1, d . N2 - a . n2, K . N1, K . N2] (the hand point on
/// the grasp axis, the hand axis along it; a = the segment's start, object frame). The
/// co-parameters are ((d . G - a . g) / |b - a|, (atan2(M . N2, M . N1) + pi) / 2 pi); the
/// turn jumps from 1 to 0 where M points along -N1.
#[derive(Debug, Clone)]
pub struct ObjectHeld<R> {
    robot: R,
    grip: Grip,
    object: usize,
    a: Vec3,
    length: f64,
    /// Grasp direction g and normals n1, n2, in the object frame.
    g: Vec3,
    normals: [Vec3; 2],
}

/// The world quantities of one evaluation.
struct Held {
    d: Vec3,
    g: Vec3,
    n: [Vec3; 2],
    k: Vec3,
    m: Vec3,
}

impl<R: Deref<Target = Robot>> ObjectHeld<R> {
    /// `object` (a link) held by `grip` along the grasp segment `(a, b)` of the object's
    /// frame.
    pub fn new(
        robot: R,
        grip: Grip,
        object: usize,
        (a, b): (Vec3, Vec3),
    ) -> Result<Self, FamilyError> {
        check_links(&robot, [grip.link, object])?;
        let bad = FamilyError::Degenerate;
        let d = sub(b, a);
        let length = norm(d);
        let finite = grip.point.iter().chain(&a).all(|v| v.is_finite());
        if !(length > 1e-12 && length.is_finite() && finite) {
            return Err(bad("the grasp segment must have a positive, finite length"));
        }
        let (axis, reference) = match (unit(grip.axis), unit(grip.reference)) {
            (Some(k), Some(m)) if dot(k, m).abs() < 1e-9 => (k, m),
            _ => {
                return Err(bad(
                    "the hand axis and reference must be nonzero and perpendicular",
                ));
            }
        };
        if grip.link == object {
            return Err(bad("a link cannot hold itself"));
        }
        let g = scale(d, 1.0 / length);
        Ok(ObjectHeld {
            robot,
            grip: Grip {
                axis,
                reference,
                ..grip
            },
            object,
            a,
            length,
            g,
            normals: normals_of(g),
        })
    }

    /// Runs `f` with the world quantities and (when `jacobian`) the Jacobians of the hand
    /// point and of the object's origin, each (position, orientation).
    fn eval<T>(
        &self,
        q: &[f64],
        jacobian: bool,
        f: impl FnOnce(&Held, [(&[f64], &[f64]); 2]) -> T,
    ) -> T {
        let points = [(self.grip.link, self.grip.point), (self.object, [0.0; 3])];
        with_points(&self.robot, q, points, jacobian, |fr, jac| {
            let (hand, object) = (fr.link(self.grip.link), fr.link(self.object));
            let held = Held {
                d: sub(hand.transform_point(self.grip.point), object.translation),
                g: object.transform_vector(self.g),
                n: self.normals.map(|n| object.transform_vector(n)),
                k: hand.transform_vector(self.grip.axis),
                m: hand.transform_vector(self.grip.reference),
            };
            f(&held, jac)
        })
    }
}

impl<R: Deref<Target = Robot>> Constraint for ObjectHeld<R> {
    fn ambient_dim(&self) -> usize {
        self.robot.dof()
    }

    fn codim(&self) -> usize {
        4
    }

    fn function(&self, q: &[f64], out: &mut [f64]) {
        self.eval(q, false, |h, _| {
            for i in 0..2 {
                out[i] = dot(h.d, h.n[i]) - dot(self.a, self.normals[i]);
                out[2 + i] = dot(h.k, h.n[i]);
            }
        })
    }

    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        let n = self.robot.dof();
        self.eval(q, true, |h, [(hp, hr), (op, or)]| {
            for j in 0..n {
                let v = sub(col(hp, n, j), col(op, n, j));
                let (wh, wo) = (col(hr, n, j), col(or, n, j));
                for i in 0..2 {
                    // d (d . N) = (v_H - v_O) . N + d . (w_O x N) = v . N + w_O . (N x d).
                    out[i * n + j] = dot(v, h.n[i]) + dot(wo, cross(h.n[i], h.d));
                    // d (K . N) = (w_H x K) . N + K . (w_O x N) = (w_H - w_O) . (K x N).
                    out[(2 + i) * n + j] = dot(sub(wh, wo), cross(h.k, h.n[i]));
                }
            }
        })
    }
}

/// The co-parameter map of an [`ObjectHeld`]: where along the grasp segment, and the turn.
pub type GraspPosition<R> = CoparameterMap<ObjectHeld<R>>;

impl<R: Deref<Target = Robot>> Coparameters for ObjectHeld<R> {
    const DIM: usize = 2;

    fn map_function(&self, q: &[f64], out: &mut [f64]) {
        self.eval(q, false, |h, _| {
            out[0] = (dot(h.d, h.g) - dot(self.a, self.g)) / self.length;
            out[1] = (dot(h.m, h.n[1]).atan2(dot(h.m, h.n[0])) + PI) / (2.0 * PI);
        })
    }

    fn map_jacobian(&self, q: &[f64], out: &mut [f64]) {
        let n = self.robot.dof();
        self.eval(q, true, |h, [(hp, hr), (op, or)]| {
            let (c1, c2) = (dot(h.m, h.n[0]), dot(h.m, h.n[1]));
            let k = 1.0 / ((c1 * c1 + c2 * c2) * 2.0 * PI);
            for j in 0..n {
                let v = sub(col(hp, n, j), col(op, n, j));
                let (wh, wo) = (col(hr, n, j), col(or, n, j));
                out[j] = (dot(v, h.g) + dot(wo, cross(h.g, h.d))) / self.length;
                let dw = sub(wh, wo);
                let (dc1, dc2) = (dot(dw, cross(h.m, h.n[0])), dot(dw, cross(h.m, h.n[1])));
                out[n + j] = (c1 * dc2 - c2 * dc1) * k;
            }
        })
    }
}
