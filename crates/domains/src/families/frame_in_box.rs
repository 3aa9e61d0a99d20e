//! A body point inside an axis-aligned box: the co-parameter map (x, y) -> position in the
//! box, normalised to [0, 1]^2 (the `in_box` family kind, e.g. the monkey's `Base_Goal`).

use crate::geometry::Vec2;
use crate::kinematics::{KinematicTree, MAX_DOF};
use constraint_manifold::Constraint;
use std::sync::Arc;

/// The co-parameter map of a point of `body` in the box `[min, max]`:
/// ((x - min_x) / (max_x - min_x), (y - min_y) / (max_y - min_y)). Two rows, affine in the
/// point, so smooth everywhere; its values lie in [0, 1]^2 exactly when the point is in
/// the box.
#[derive(Debug, Clone)]
pub struct FrameInBox {
    tree: Arc<KinematicTree>,
    body: usize,
    point: Vec2,
    min: Vec2,
    max: Vec2,
}

impl FrameInBox {
    /// The map for `point` (in `body`'s frame) and the box `[min, max]`, which must have
    /// `min < max` in both coordinates (the loader checks).
    pub fn new(tree: Arc<KinematicTree>, body: usize, point: Vec2, min: Vec2, max: Vec2) -> Self {
        Self {
            tree,
            body,
            point,
            min,
            max,
        }
    }

    /// The box.
    pub fn bounds(&self) -> (Vec2, Vec2) {
        (self.min, self.max)
    }

    /// The fused leaf [pi(q) - `theta`] of this map (the `in_box` family has no rows of
    /// its own): the same values, bit for bit, as the generic leaf, without its dynamic
    /// dispatch through the empty family constraint.
    pub fn leaf(&self, theta: [f64; 2]) -> FrameInBoxLeaf<'_> {
        FrameInBoxLeaf { map: self, theta }
    }

    /// The map's two values at `q`.
    fn values(&self, q: &[f64]) -> [f64; 2] {
        let p = self.tree.with_frames(q, self.body + 1, |f| {
            f.body(self.body).transform_point(self.point)
        });
        let s = self.scale();
        [(p[0] - self.min[0]) * s[0], (p[1] - self.min[1]) * s[1]]
    }

    fn scale(&self) -> Vec2 {
        [
            1.0 / (self.max[0] - self.min[0]),
            1.0 / (self.max[1] - self.min[1]),
        ]
    }
}

impl Constraint for FrameInBox {
    fn ambient_dim(&self) -> usize {
        self.tree.dof()
    }
    fn codim(&self) -> usize {
        2
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        let v = self.values(q);
        out[..2].copy_from_slice(&v);
    }
    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        let n = self.tree.dof().min(MAX_DOF);
        let (rx, ry) = out.split_at_mut(n);
        self.tree.with_frames(q, self.body + 1, |f| {
            let p = f.body(self.body).transform_point(self.point);
            self.tree.point_jacobian(f, self.body, p, rx, &mut ry[..n]);
        });
        let s = self.scale();
        rx.iter_mut().for_each(|x| *x *= s[0]);
        ry[..n].iter_mut().for_each(|x| *x *= s[1]);
    }
}

/// The leaf of an `in_box` family at one co-parameter: the two rows pi(q) - theta, from one
/// forward-kinematics pass (see [`FrameInBox::leaf`]). Allocation-free.
#[derive(Debug, Clone, Copy)]
pub struct FrameInBoxLeaf<'a> {
    map: &'a FrameInBox,
    theta: [f64; 2],
}

impl Constraint for FrameInBoxLeaf<'_> {
    fn ambient_dim(&self) -> usize {
        self.map.ambient_dim()
    }
    fn codim(&self) -> usize {
        2
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        let v = self.map.values(q);
        out[0] = v[0] - self.theta[0];
        out[1] = v[1] - self.theta[1];
    }
    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        self.map.jacobian(q, out);
    }
}
