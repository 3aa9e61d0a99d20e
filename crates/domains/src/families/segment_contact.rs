//! A point of one body on a segment attached to another body (or the world): the family
//! constraint "perpendicular offset = c (and relative angle = a)" and the co-parameter map
//! "position along the segment in [0, 1]".
//!
//! With `p` the contact point expressed in the segment body's frame, `d` the unit direction
//! from `from` to `to`, `n = (-d_y, d_x)` its left normal and `L` the segment's length:
//!
//! - family rows: `n . (p - from) - offset` and, when an angle is given,
//!   `phi_point_body - phi_segment_body - angle` (angles unwrapped, as the joints give them);
//! - co-parameter: `d . (p - from) / L`, in [0, 1] when the point is over the segment.
//!
//! Every evaluation takes its forward kinematics from [`KinematicTree::with_frames`], so
//! the collision check of the configuration a projection converged to reuses them.

use crate::geometry::{Vec2, dot, length, sub};
use crate::kinematics::{Frames, KinematicTree, MAX_DOF};
use constraint_manifold::{Constraint, norm};
use std::sync::Arc;

/// What touches what, in body-local coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentContactSpec {
    /// The body carrying the contact point (an end-effector's link, or an object).
    pub point_body: usize,
    /// The contact point in `point_body`'s frame.
    pub point: Vec2,
    /// The body carrying the segment, or `None` for the world.
    pub segment_body: Option<usize>,
    /// Segment start, in the segment body's frame.
    pub from: Vec2,
    /// Segment end (different from `from`: the loader checks).
    pub to: Vec2,
    /// Required signed distance of the point from the segment's line (positive on the left
    /// of `from -> to`).
    pub offset: f64,
    /// Required angle of `point_body` relative to the segment body, if constrained.
    pub angle: Option<f64>,
}

/// Which of the two maps a [`SegmentContact`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactPart {
    /// The family constraint (1 or 2 rows).
    Rows,
    /// The co-parameter map (1 row).
    Coparameter,
}

/// The family constraint or the co-parameter map of a segment contact.
#[derive(Debug, Clone)]
pub struct SegmentContact {
    tree: Arc<KinematicTree>,
    spec: SegmentContactSpec,
    part: ContactPart,
    dir: Vec2,
    normal: Vec2,
    len: f64,
}

/// The contact point in the segment body's frame, with its Jacobian rows when asked for.
struct Local {
    w: Vec2,
    jx: [f64; MAX_DOF],
    jy: [f64; MAX_DOF],
}

impl Local {
    fn zero() -> Self {
        Self {
            w: [0.0; 2],
            jx: [0.0; MAX_DOF],
            jy: [0.0; MAX_DOF],
        }
    }
}

impl SegmentContact {
    /// One part of the contact `spec` for robot `tree`.
    pub fn new(tree: Arc<KinematicTree>, spec: SegmentContactSpec, part: ContactPart) -> Self {
        let v = sub(spec.to, spec.from);
        let len = length(v).max(f64::MIN_POSITIVE);
        let dir = [v[0] / len, v[1] / len];
        Self {
            tree,
            spec,
            part,
            dir,
            normal: [-dir[1], dir[0]],
            len,
        }
    }

    /// Both parts of `spec`: (family constraint, co-parameter map).
    pub fn pair(tree: Arc<KinematicTree>, spec: SegmentContactSpec) -> (Self, Self) {
        (
            Self::new(tree.clone(), spec, ContactPart::Rows),
            Self::new(tree, spec, ContactPart::Coparameter),
        )
    }

    /// The contact's description.
    pub fn spec(&self) -> &SegmentContactSpec {
        &self.spec
    }

    fn rows(&self) -> usize {
        1 + usize::from(self.spec.angle.is_some())
    }

    /// Calls `f` with the forward kinematics at `q` of the bodies the contact depends on
    /// (the point's body, the segment's body and, bodies being parent first, everything
    /// before them), shared with the next evaluation at the same `q` on this thread (the
    /// collision check of a converged projection: [`KinematicTree::with_frames`]).
    fn with_frames<R>(&self, q: &[f64], f: impl FnOnce(&Frames) -> R) -> R {
        let last = self
            .spec
            .point_body
            .max(self.spec.segment_body.unwrap_or(0));
        self.tree.with_frames(q, last + 1, f)
    }

    /// The contact point in the segment body's frame (the world's when there is none).
    fn point(&self, f: &Frames) -> Vec2 {
        let p = f
            .body(self.spec.point_body)
            .transform_point(self.spec.point);
        match self.spec.segment_body {
            Some(b) => f.body(b).inverse_transform_point(p),
            None => p,
        }
    }

    /// The contact point with its Jacobian rows, into `out`.
    fn local(&self, f: &Frames, out: &mut Local) {
        let n = self.tree.dof().min(MAX_DOF);
        let a = self.spec.point_body;
        let p = f.body(a).transform_point(self.spec.point);
        out.w = p;
        self.tree
            .point_jacobian(f, a, p, &mut out.jx[..n], &mut out.jy[..n]);
        let Some(b) = self.spec.segment_body else {
            return;
        };
        let pb = f.body(b);
        let w = pb.inverse_transform_point(p);
        out.w = w;
        let mut ox = [0.0; MAX_DOF];
        let mut oy = [0.0; MAX_DOF];
        let mut phi = [0.0; MAX_DOF];
        self.tree
            .point_jacobian(f, b, pb.origin(), &mut ox[..n], &mut oy[..n]);
        self.tree.angle_jacobian(b, &mut phi[..n]);
        for j in 0..n {
            let r = pb.inverse_rotate([out.jx[j] - ox[j], out.jy[j] - oy[j]]);
            out.jx[j] = r[0] + phi[j] * w[1];
            out.jy[j] = r[1] - phi[j] * w[0];
        }
    }

    /// Forward kinematics and [`local`](Self::local) at `q`, for the Jacobians.
    fn local_at(&self, q: &[f64]) -> Local {
        let mut l = Local::zero();
        self.with_frames(q, |f| self.local(f, &mut l));
        l
    }

    fn relative_angle(&self, f: &Frames) -> f64 {
        let b = self.spec.segment_body.map_or(0.0, |b| f.body(b).angle);
        f.body(self.spec.point_body).angle - b
    }
}

impl SegmentContact {
    /// The family rows at the contact point `w` (1 or 2 values into `out`).
    fn row_values(&self, f: &Frames, w: Vec2, out: &mut [f64]) {
        let rel = sub(w, self.spec.from);
        out[0] = dot(self.normal, rel) - self.spec.offset;
        if let Some(a) = self.spec.angle {
            out[1] = self.relative_angle(f) - a;
        }
    }

    /// The co-parameter at the contact point `w`.
    fn coparameter_value(&self, w: Vec2) -> f64 {
        dot(self.dir, sub(w, self.spec.from)) / self.len
    }

    /// One Jacobian row `scale * axis . d(local point)/dq` into `out` (length n).
    fn axis_row(l: &Local, axis: Vec2, scale: f64, out: &mut [f64]) {
        for ((o, x), y) in out.iter_mut().zip(&l.jx).zip(&l.jy) {
            *o = (axis[0] * x + axis[1] * y) * scale;
        }
    }

    /// The Jacobian of the family rows into `out` (rows x n, row major).
    fn rows_jacobian(&self, l: &Local, n: usize, out: &mut [f64]) {
        Self::axis_row(l, self.normal, 1.0, &mut out[..n]);
        if self.spec.angle.is_some() {
            let mut pa = [0.0; MAX_DOF];
            let mut pb = [0.0; MAX_DOF];
            self.tree.angle_jacobian(self.spec.point_body, &mut pa[..n]);
            if let Some(b) = self.spec.segment_body {
                self.tree.angle_jacobian(b, &mut pb[..n]);
            }
            for ((o, a), b) in out[n..2 * n].iter_mut().zip(&pa[..n]).zip(&pb[..n]) {
                *o = a - b;
            }
        }
    }

    /// The Jacobian of the leaf [family rows; co-parameter] at `l` into `out`.
    fn leaf_jacobian(&self, l: &Local, out: &mut [f64]) {
        let k = self.rows();
        let n = self.tree.dof().min(MAX_DOF);
        let (rows, cop) = out.split_at_mut(k * n);
        self.rows_jacobian(l, n, rows);
        self.coparameter_jacobian(l, &mut cop[..n]);
    }

    /// The Jacobian row of the co-parameter into `out` (length n).
    fn coparameter_jacobian(&self, l: &Local, out: &mut [f64]) {
        Self::axis_row(l, self.dir, 1.0 / self.len, out);
    }

    /// The fused leaf [family rows; co-parameter - `theta`] of this contact (either part
    /// gives the same leaf): one forward-kinematics pass and one contact point per
    /// evaluation, with the same values, bit for bit, as the family constraint stacked
    /// over the co-parameter map minus `theta`.
    pub fn leaf(&self, theta: f64) -> SegmentContactLeaf<'_> {
        SegmentContactLeaf {
            contact: self,
            theta,
        }
    }
}

impl Constraint for SegmentContact {
    fn ambient_dim(&self) -> usize {
        self.tree.dof()
    }

    fn codim(&self) -> usize {
        match self.part {
            ContactPart::Rows => self.rows(),
            ContactPart::Coparameter => 1,
        }
    }

    fn function(&self, q: &[f64], out: &mut [f64]) {
        self.with_frames(q, |f| {
            let w = self.point(f);
            match self.part {
                ContactPart::Rows => self.row_values(f, w, out),
                ContactPart::Coparameter => out[0] = self.coparameter_value(w),
            }
        });
    }

    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        let n = self.tree.dof().min(MAX_DOF);
        let l = self.local_at(q);
        match self.part {
            ContactPart::Rows => self.rows_jacobian(&l, n, out),
            ContactPart::Coparameter => self.coparameter_jacobian(&l, &mut out[..n]),
        }
    }
}

/// The leaf of a segment-contact family at one co-parameter: the rows
/// [family rows; co-parameter - theta] (2 or 3 rows), evaluated from one forward-kinematics
/// pass and one contact point (see [`SegmentContact::leaf`]). Allocation-free.
#[derive(Debug, Clone, Copy)]
pub struct SegmentContactLeaf<'a> {
    contact: &'a SegmentContact,
    theta: f64,
}

impl SegmentContactLeaf<'_> {
    /// The leaf's values at the frames `f`.
    fn values(&self, f: &Frames, out: &mut [f64]) {
        let c = self.contact;
        let k = c.rows();
        let w = c.point(f);
        c.row_values(f, w, &mut out[..k]);
        out[k] = c.coparameter_value(w) - self.theta;
    }
}

impl Constraint for SegmentContactLeaf<'_> {
    fn ambient_dim(&self) -> usize {
        self.contact.tree.dof()
    }

    fn codim(&self) -> usize {
        self.contact.rows() + 1
    }

    fn function(&self, q: &[f64], out: &mut [f64]) {
        self.contact.with_frames(q, |f| self.values(f, out));
    }

    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        let l = self.contact.local_at(q);
        self.contact.leaf_jacobian(&l, out);
    }

    /// Both from one forward-kinematics pass (no residual is within a tolerance of -inf).
    fn function_and_jacobian(&self, q: &[f64], out: &mut [f64], jacobian: &mut [f64]) -> bool {
        self.function_and_jacobian_unless_within(q, out, jacobian, f64::NEG_INFINITY)
    }

    /// One forward-kinematics pass; the contact point's Jacobian rows only when the leaf's
    /// residual is above `tolerance` (a converged projection does not use them).
    fn function_and_jacobian_unless_within(
        &self,
        q: &[f64],
        out: &mut [f64],
        jacobian: &mut [f64],
        tolerance: f64,
    ) -> bool {
        let c = self.contact;
        let k = self.codim();
        c.with_frames(q, |f| {
            self.values(f, out);
            if norm(&out[..k]) <= tolerance {
                return false;
            }
            let mut l = Local::zero();
            c.local(f, &mut l);
            c.leaf_jacobian(&l, jacobian);
            true
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Pose;
    use crate::kinematics::{BodySpec, Joint, JointKind};
    use constraint_manifold::check_jacobian;
    use rand::{Rng, SeedableRng};

    /// An arm (planar base + two revolute links) and a free object (planar joint).
    fn tree() -> Arc<KinematicTree> {
        let body = |name: &str, parent, kind, origin, n| BodySpec {
            name: name.into(),
            parent,
            joint: Joint {
                kind,
                origin,
                limits: vec![(-5.0, 5.0); n],
            },
        };
        Arc::new(
            KinematicTree::new(vec![
                body("base", None, JointKind::Planar, Pose::IDENTITY, 3),
                body(
                    "l1",
                    Some(0),
                    JointKind::Revolute,
                    Pose::new(0.1, 0.0, 0.0),
                    1,
                ),
                body(
                    "l2",
                    Some(1),
                    JointKind::Revolute,
                    Pose::new(0.4, 0.0, 0.0),
                    1,
                ),
                body("obj", None, JointKind::Planar, Pose::new(1.0, 0.0, 0.2), 3),
            ])
            .unwrap(),
        )
    }

    fn specs() -> Vec<SegmentContactSpec> {
        vec![
            // A hand on a world bar, no angle.
            SegmentContactSpec {
                point_body: 2,
                point: [0.4, 0.0],
                segment_body: None,
                from: [-1.0, 1.0],
                to: [1.0, 1.2],
                offset: 0.0,
                angle: None,
            },
            // An object resting on a surface, with an angle.
            SegmentContactSpec {
                point_body: 3,
                point: [0.0, -0.1],
                segment_body: None,
                from: [0.0, 0.0],
                to: [2.0, 0.0],
                offset: 0.05,
                angle: Some(0.3),
            },
            // A hand holding the object.
            SegmentContactSpec {
                point_body: 2,
                point: [0.4, 0.0],
                segment_body: Some(3),
                from: [0.0, -0.5],
                to: [0.0, 0.5],
                offset: -0.09,
                angle: Some(0.0),
            },
        ]
    }

    #[test]
    fn jacobians_match_finite_differences() {
        let t = tree();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        for spec in specs() {
            let (rows, map) = SegmentContact::pair(t.clone(), spec);
            for _ in 0..100 {
                let q: Vec<f64> = (0..t.dof()).map(|_| rng.random_range(-2.0..2.0)).collect();
                for c in [&rows, &map] {
                    let r = check_jacobian(c, &q).unwrap();
                    assert!(r.within(1e-6), "{r}");
                }
            }
        }
    }

    #[test]
    fn fused_leaf_evaluations_are_bit_identical_to_the_separate_calls() {
        let t = tree();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(12);
        let n = t.dof();
        for spec in specs() {
            let (rows, _) = SegmentContact::pair(t.clone(), spec);
            let leaf = rows.leaf(0.4);
            let k = leaf.codim();
            for _ in 0..50 {
                let q: Vec<f64> = (0..n).map(|_| rng.random_range(-2.0..2.0)).collect();
                let (mut f, mut j) = (vec![0.0; k], vec![0.0; k * n]);
                leaf.function(&q, &mut f);
                leaf.jacobian(&q, &mut j);
                let (mut f2, mut j2) = (vec![9.0; k], vec![9.0; k * n]);
                assert!(leaf.function_and_jacobian(&q, &mut f2, &mut j2));
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!((bits(&f), bits(&j)), (bits(&f2), bits(&j2)));
                // Within a tolerance of the residual: F only, the same F; below it, F and J.
                let r = norm(&f);
                let mut f3 = vec![9.0; k];
                assert!(!leaf.function_and_jacobian_unless_within(&q, &mut f3, &mut [], r));
                assert_eq!(bits(&f), bits(&f3));
                let (mut f4, mut j4) = (vec![9.0; k], vec![9.0; k * n]);
                assert!(leaf.function_and_jacobian_unless_within(&q, &mut f4, &mut j4, r / 2.0));
                assert_eq!((bits(&f), bits(&j)), (bits(&f4), bits(&j4)));
            }
        }
    }

    #[test]
    fn values_by_hand() {
        let t = tree();
        // Base at (0.5, 0.3), arm straight along x: hand at (0.5 + 0.1 + 0.4 + 0.4, 0.3).
        let q = [0.5, 0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let spec = SegmentContactSpec {
            point_body: 2,
            point: [0.4, 0.0],
            segment_body: None,
            from: [0.0, 0.0],
            to: [2.0, 0.0],
            offset: 0.0,
            angle: None,
        };
        let (rows, map) = SegmentContact::pair(t, spec);
        let mut f = [0.0];
        rows.function(&q, &mut f);
        assert!((f[0] - 0.3).abs() < 1e-12);
        map.function(&q, &mut f);
        assert!((f[0] - 1.4 / 2.0).abs() < 1e-12);
    }
}
