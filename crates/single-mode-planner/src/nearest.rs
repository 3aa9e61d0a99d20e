//! [`KdTree`]: an incremental bucket k-d tree over points of a runtime dimension, with the
//! [`Metric`] of a [`Space`](crate::Space) (weighted Euclidean, continuous coordinates on
//! the circle), for nearest and k-nearest queries. It also stores the points: planners use its indices as node ids.
//!
//! Why hand-written: leaf dimensions are runtime values, and `kiddo` (the well-kept crate)
//! fixes the dimension as a const generic. Points are inserted one by one (roadmaps grow
//! during queries) into leaf buckets of up to [`BUCKET`] points; a full bucket splits at the
//! median of its widest coordinate, so the tree adapts to the data (points on a surface,
//! trees growing outward from a root) without rebalancing. Every node keeps the tight
//! bounding box of its points, and queries prune by the distance to that box (much tighter
//! than the distance to a splitting plane when the query is far from the data, as RRT
//! samples usually are). Small sets are one bucket: a linear scan. Along a continuous
//! coordinate the distance to a box is the distance on the circle to the nearer end of
//! the box's arc (0 on the arc), so pruning stays exact when the short way round crosses
//! the seam of the turn.

use crate::space::Metric;

fn empty_box(dim: usize) -> impl Iterator<Item = f64> {
    std::iter::repeat_n(f64::INFINITY, dim).chain(std::iter::repeat_n(f64::NEG_INFINITY, dim))
}

/// Points per leaf bucket before it splits.
pub const BUCKET: usize = 12;

#[derive(Debug, Clone)]
enum KdNode {
    Split {
        axis: u32,
        value: f64,
        left: u32,
        right: u32,
    },
    Leaf(Vec<u32>),
}

/// An incremental bucket k-d tree; see the module documentation.
#[derive(Debug, Clone)]
pub struct KdTree {
    dim: usize,
    metric: Metric,
    points: Vec<f64>,
    len: usize,
    nodes: Vec<KdNode>,
    /// Tight bounding box of each node's points: lower then upper corner, `2 dim` values.
    boxes: Vec<f64>,
    stack: Vec<(u32, f64)>,
}

impl KdTree {
    /// An empty tree for points of `dim` coordinates, with optional per-coordinate distance
    /// weights (squared distance `sum_i w_i (a_i - b_i)^2`).
    pub fn new(dim: usize, weights: Option<&[f64]>) -> Self {
        Self::with_metric(dim, Metric::weighted(weights))
    }

    /// An empty tree for points of `dim` coordinates under `metric` (a
    /// [`Space::metric`](crate::Space::metric)).
    pub fn with_metric(dim: usize, metric: Metric) -> Self {
        Self {
            dim,
            metric,
            points: Vec::new(),
            len: 0,
            nodes: vec![KdNode::Leaf(Vec::new())],
            boxes: empty_box(dim).collect(),
            stack: Vec::new(),
        }
    }

    /// Dimension of the points.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The distance weights, `None` for the plain Euclidean distance.
    pub fn weights(&self) -> Option<&[f64]> {
        self.metric.weights()
    }

    /// The distance.
    pub fn metric(&self) -> &Metric {
        &self.metric
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the tree holds no point.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Removes every point (keeps the point storage's allocation).
    pub fn clear(&mut self) {
        self.points.clear();
        self.len = 0;
        self.nodes.clear();
        self.nodes.push(KdNode::Leaf(Vec::new()));
        self.boxes.clear();
        self.boxes.extend(empty_box(self.dim));
    }

    /// Squared (weighted) distance from `q` to the box of node `at` (0 inside).
    #[inline]
    fn box_dist_sq(&self, q: &[f64], at: u32) -> f64 {
        let d = self.dim;
        let b = &self.boxes[at as usize * 2 * d..(at as usize + 1) * 2 * d];
        let (lo, hi) = b.split_at(d);
        let mut sum = 0.0;
        for a in 0..d {
            sum += self.metric.interval_sq(a, q[a], lo[a], hi[a]);
        }
        sum
    }

    fn grow_box(&mut self, at: usize, p: &[f64]) {
        let d = self.dim;
        let b = &mut self.boxes[at * 2 * d..(at + 1) * 2 * d];
        for a in 0..d {
            b[a] = b[a].min(p[a]);
            b[d + a] = b[d + a].max(p[a]);
        }
    }

    /// Point `i` (in insertion order).
    ///
    /// # Panics
    /// Panics if `i >= len()`.
    #[inline]
    pub fn point(&self, i: usize) -> &[f64] {
        &self.points[i * self.dim..(i + 1) * self.dim]
    }

    #[inline]
    fn dist_sq(&self, a: &[f64], i: u32) -> f64 {
        self.metric.distance_sq(a, self.point(i as usize))
    }

    /// Adds a point (its first `dim` coordinates) and returns its index.
    pub fn insert(&mut self, p: &[f64]) -> usize {
        let index = self.len as u32;
        self.points.extend_from_slice(&p[..self.dim]);
        self.len += 1;
        let mut at = 0usize;
        loop {
            self.grow_box(at, p);
            match &mut self.nodes[at] {
                KdNode::Split {
                    axis,
                    value,
                    left,
                    right,
                } => {
                    at = if p[*axis as usize] < *value {
                        *left
                    } else {
                        *right
                    } as usize;
                }
                KdNode::Leaf(bucket) => {
                    bucket.push(index);
                    if bucket.len() > BUCKET {
                        self.split(at);
                    }
                    return index as usize;
                }
            }
        }
    }

    /// Splits leaf `at` at the median of its widest coordinate (no-op when all its points
    /// coincide).
    fn split(&mut self, at: usize) {
        let KdNode::Leaf(bucket) = &mut self.nodes[at] else {
            return;
        };
        let mut bucket = std::mem::take(bucket);
        let (dim, points) = (self.dim, &self.points);
        let coord = |i: u32, a: usize| points[i as usize * dim + a];
        let mut axis = 0;
        let mut widest = -1.0;
        for a in 0..dim {
            let (lo, hi) = bucket
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &i| {
                    (lo.min(coord(i, a)), hi.max(coord(i, a)))
                });
            let w = (hi - lo) * self.metric.axis_weight(a).sqrt();
            if w > widest {
                widest = w;
                axis = a;
            }
        }
        bucket.sort_by(|&a, &b| coord(a, axis).total_cmp(&coord(b, axis)).then(a.cmp(&b)));
        let mid = bucket.len() / 2;
        let value = coord(bucket[mid], axis);
        // Left: coordinate < value; right: >= value (the rule queries and inserts use).
        let cut = bucket.partition_point(|&i| coord(i, axis) < value);
        if !(widest > 0.0) || cut == 0 {
            // Every point has the same coordinate at the median: keep one (bigger) leaf.
            self.nodes[at] = KdNode::Leaf(bucket);
            return;
        }
        let right = bucket.split_off(cut);
        let l = self.nodes.len() as u32;
        for side in [&bucket, &right] {
            let first = self.boxes.len();
            self.boxes.extend(empty_box(dim));
            for &i in side.iter() {
                for a in 0..dim {
                    let x = self.points[i as usize * dim + a];
                    self.boxes[first + a] = self.boxes[first + a].min(x);
                    self.boxes[first + dim + a] = self.boxes[first + dim + a].max(x);
                }
            }
        }
        self.nodes.push(KdNode::Leaf(bucket));
        self.nodes.push(KdNode::Leaf(right));
        self.nodes[at] = KdNode::Split {
            axis: axis as u32,
            value,
            left: l,
            right: l + 1,
        };
    }

    /// The nearest point to `q` and its squared distance, `None` when empty. Ties go to the
    /// lowest index.
    pub fn nearest(&mut self, q: &[f64]) -> Option<(usize, f64)> {
        let mut best = (u32::MAX, f64::INFINITY);
        self.stack.clear();
        self.stack.push((0, 0.0));
        while let Some((at, bound)) = self.stack.pop() {
            if bound > best.1 {
                continue;
            }
            match &self.nodes[at as usize] {
                KdNode::Leaf(bucket) => {
                    for &i in bucket {
                        let d = self.dist_sq(q, i);
                        if d < best.1 || (d == best.1 && i < best.0) {
                            best = (i, d);
                        }
                    }
                }
                &KdNode::Split { left, right, .. } => self.push_children(q, left, right),
            }
        }
        (best.0 != u32::MAX).then_some((best.0 as usize, best.1))
    }

    /// Pushes both children, the nearer (by box distance) on top, each with its box
    /// distance as bound.
    #[inline]
    fn push_children(&mut self, q: &[f64], left: u32, right: u32) {
        let (dl, dr) = (self.box_dist_sq(q, left), self.box_dist_sq(q, right));
        if dl <= dr {
            self.stack.push((right, dr));
            self.stack.push((left, dl));
        } else {
            self.stack.push((left, dl));
            self.stack.push((right, dr));
        }
    }

    /// The `k` nearest points to `q`, nearest first, as (index, squared distance) in `out`
    /// (cleared first; fewer than `k` when the tree is smaller). Ties go to the lower index.
    pub fn k_nearest(&mut self, q: &[f64], k: usize, out: &mut Vec<(usize, f64)>) {
        out.clear();
        if k == 0 {
            return;
        }
        self.stack.clear();
        self.stack.push((0, 0.0));
        while let Some((at, bound)) = self.stack.pop() {
            if out.len() == k && bound > out[k - 1].1 {
                continue;
            }
            match &self.nodes[at as usize] {
                KdNode::Leaf(bucket) => {
                    for &i in bucket {
                        let d = self.dist_sq(q, i);
                        let i = i as usize;
                        if out.len() == k {
                            let (wi, wd) = out[k - 1];
                            if d > wd || (d == wd && i > wi) {
                                continue;
                            }
                            out.pop();
                        }
                        let pos = out.partition_point(|&(j, e)| e < d || (e == d && j < i));
                        out.insert(pos, (i, d));
                    }
                }
                &KdNode::Split { left, right, .. } => self.push_children(q, left, right),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn brute(points: &[Vec<f64>], q: &[f64], k: usize) -> Vec<usize> {
        let mut d: Vec<(f64, usize)> = points
            .iter()
            .enumerate()
            .map(|(i, p)| (p.iter().zip(q).map(|(a, b)| (a - b) * (a - b)).sum(), i))
            .collect();
        d.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        d.into_iter().take(k).map(|x| x.1).collect()
    }

    #[test]
    fn matches_brute_force_for_correlated_insertions() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for dim in [1, 3, 5] {
            let mut t = KdTree::new(dim, None);
            let mut pts = Vec::new();
            for i in 0..600 {
                // Correlated insertion order (a walk), as an RRT makes.
                let p: Vec<f64> = (0..dim)
                    .map(|j| {
                        if j == 0 {
                            i as f64 * 0.01
                        } else {
                            rng.random::<f64>()
                        }
                    })
                    .collect();
                t.insert(&p);
                pts.push(p);
            }
            let mut out = Vec::new();
            for _ in 0..100 {
                let q: Vec<f64> = (0..dim).map(|_| rng.random::<f64>() * 6.0).collect();
                t.k_nearest(&q, 7, &mut out);
                let got: Vec<usize> = out.iter().map(|x| x.0).collect();
                assert_eq!(got, brute(&pts, &q, 7));
                assert_eq!(t.nearest(&q).unwrap().0, brute(&pts, &q, 1)[0]);
            }
        }
    }

    #[test]
    fn duplicates_and_ties() {
        let mut t = KdTree::new(2, None);
        for _ in 0..50 {
            t.insert(&[1.0, 1.0]);
        }
        t.insert(&[0.0, 0.0]);
        assert_eq!(t.nearest(&[1.0, 1.0]), Some((0, 0.0)));
        let mut out = Vec::new();
        t.k_nearest(&[1.0, 1.0], 3, &mut out);
        assert_eq!(out, vec![(0, 0.0), (1, 0.0), (2, 0.0)]);
        t.k_nearest(&[0.0, 0.0], 2, &mut out);
        assert_eq!(out, vec![(50, 0.0), (0, 2.0)]);
        t.clear();
        assert!(t.is_empty() && t.nearest(&[0.0, 0.0]).is_none());
    }

    #[test]
    fn weights_change_the_metric() {
        let mut t = KdTree::new(2, Some(&[100.0, 1.0]));
        t.insert(&[0.5, 0.0]);
        t.insert(&[0.0, 2.0]);
        assert_eq!(t.nearest(&[0.0, 0.0]).unwrap().0, 1);
        assert!(KdTree::new(2, None).nearest(&[0.0, 0.0]).is_none());
    }

    #[test]
    fn distances_are_the_space_distances_bit_for_bit() {
        use crate::Space;
        use constraint_manifold::Bounds;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let bounds = Bounds::cube(3, -2.0, 2.0).unwrap();
        for weights in [None, Some(vec![0.3, 1.0, 7.0])] {
            let space = match &weights {
                None => Space::new(bounds.clone()),
                Some(w) => Space::with_weights(bounds.clone(), w.clone()).unwrap(),
            };
            let mut t = KdTree::new(3, space.weights());
            for _ in 0..100 {
                let p: Vec<f64> = (0..3).map(|_| rng.random_range(-2.0..2.0)).collect();
                t.insert(&p);
            }
            let q: Vec<f64> = (0..3).map(|_| rng.random_range(-2.0..2.0)).collect();
            let mut out = Vec::new();
            t.k_nearest(&q, 20, &mut out);
            let (i, d) = t.nearest(&q).unwrap();
            out.push((i, d));
            for (i, d) in out {
                assert_eq!(d.to_bits(), space.distance_sq(&q, t.point(i)).to_bits());
            }
        }
    }
}
