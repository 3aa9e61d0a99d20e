//! [`KdTree`]: an incremental k-d tree over points of a runtime dimension, with the
//! weighted Euclidean distance of a [`Space`](crate::Space), for nearest and k-nearest
//! queries. It also stores the points: planners use its indices as node ids.
//!
//! Why hand-written: leaf dimensions are runtime values, and `kiddo` (the well-kept crate)
//! fixes the dimension as a const generic. Points are inserted one by one (the roadmap grows
//! during queries); when an insertion makes the tree deeper than `2 log2(n) + 16` the tree is
//! rebuilt with median splits, so queries stay logarithmic even for correlated insertion
//! orders (an RRT grows outward from its root).

const NONE: u32 = u32::MAX;

#[derive(Debug, Clone, Copy)]
struct KdNode {
    left: u32,
    right: u32,
    axis: u32,
}

/// An incremental k-d tree; see the module documentation.
#[derive(Debug, Clone)]
pub struct KdTree {
    dim: usize,
    weights: Option<Vec<f64>>,
    points: Vec<f64>,
    nodes: Vec<KdNode>,
    root: u32,
    stack: Vec<(u32, f64)>,
    order: Vec<u32>,
}

impl KdTree {
    /// An empty tree for points of `dim` coordinates, with optional per-coordinate distance
    /// weights (squared distance `sum_i w_i (a_i - b_i)^2`).
    pub fn new(dim: usize, weights: Option<&[f64]>) -> Self {
        Self {
            dim,
            weights: weights.map(<[f64]>::to_vec),
            points: Vec::new(),
            nodes: Vec::new(),
            root: NONE,
            stack: Vec::new(),
            order: Vec::new(),
        }
    }

    /// Dimension of the points.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The distance weights, `None` for the plain Euclidean distance.
    pub fn weights(&self) -> Option<&[f64]> {
        self.weights.as_deref()
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the tree holds no point.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Removes every point (keeps the allocations).
    pub fn clear(&mut self) {
        self.points.clear();
        self.nodes.clear();
        self.root = NONE;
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
        let b = self.point(i as usize);
        match &self.weights {
            None => a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum(),
            Some(w) => a
                .iter()
                .zip(b)
                .zip(w)
                .map(|((x, y), w)| w * (x - y) * (x - y))
                .sum(),
        }
    }

    #[inline]
    fn axis_weight(&self, axis: usize) -> f64 {
        self.weights.as_ref().map_or(1.0, |w| w[axis])
    }

    /// Adds a point (its first `dim` coordinates) and returns its index.
    pub fn insert(&mut self, p: &[f64]) -> usize {
        let index = self.nodes.len() as u32;
        self.points.extend_from_slice(&p[..self.dim]);
        self.nodes.push(KdNode {
            left: NONE,
            right: NONE,
            axis: 0,
        });
        if self.root == NONE {
            self.root = index;
            return index as usize;
        }
        let mut at = self.root;
        let mut depth = 1usize;
        loop {
            let node = self.nodes[at as usize];
            let axis = node.axis as usize;
            let go_left = p[axis] < self.points[at as usize * self.dim + axis];
            let child = if go_left { node.left } else { node.right };
            if child == NONE {
                let next_axis = ((axis + 1) % self.dim.max(1)) as u32;
                let n = &mut self.nodes[at as usize];
                if go_left {
                    n.left = index;
                } else {
                    n.right = index;
                }
                self.nodes[index as usize].axis = next_axis;
                break;
            }
            at = child;
            depth += 1;
        }
        let n = self.nodes.len();
        if n >= 64 && depth > 2 * (usize::BITS - n.leading_zeros()) as usize + 16 {
            self.rebuild();
        }
        index as usize
    }

    /// Rebuilds the whole tree with median splits (balanced).
    pub fn rebuild(&mut self) {
        let mut order = std::mem::take(&mut self.order);
        order.clear();
        order.extend(0..self.nodes.len() as u32);
        self.root = self.build(&mut order, 0);
        self.order = order;
    }

    fn build(&mut self, idx: &mut [u32], depth: usize) -> u32 {
        if idx.is_empty() {
            return NONE;
        }
        let axis = depth % self.dim.max(1);
        let mid = idx.len() / 2;
        let (dim, points) = (self.dim, &self.points);
        idx.select_nth_unstable_by(mid, |&a, &b| {
            points[a as usize * dim + axis]
                .total_cmp(&points[b as usize * dim + axis])
                .then(a.cmp(&b))
        });
        let me = idx[mid];
        // Points equal to the median on the axis may sit left of it; insertion sends equal
        // coordinates right, and queries handle both sides, so correctness does not depend
        // on the tie rule (only pruning efficiency does).
        let (lo, rest) = idx.split_at_mut(mid);
        let left = self.build(lo, depth + 1);
        let right = self.build(&mut rest[1..], depth + 1);
        self.nodes[me as usize] = KdNode {
            left,
            right,
            axis: axis as u32,
        };
        me
    }

    /// The nearest point to `q` and its squared distance, `None` when empty.
    pub fn nearest(&mut self, q: &[f64]) -> Option<(usize, f64)> {
        let mut best = (NONE, f64::INFINITY);
        self.stack.clear();
        if self.root != NONE {
            self.stack.push((self.root, 0.0));
        }
        while let Some((at, bound)) = self.stack.pop() {
            if bound >= best.1 {
                continue;
            }
            let d = self.dist_sq(q, at);
            if d < best.1 {
                best = (at, d);
            }
            self.push_children(q, at, bound);
        }
        (best.0 != NONE).then_some((best.0 as usize, best.1))
    }

    #[inline]
    fn push_children(&mut self, q: &[f64], at: u32, bound: f64) {
        let node = self.nodes[at as usize];
        let axis = node.axis as usize;
        let diff = q[axis] - self.points[at as usize * self.dim + axis];
        let (near, far) = if diff < 0.0 {
            (node.left, node.right)
        } else {
            (node.right, node.left)
        };
        if far != NONE {
            let far_bound = bound.max(self.axis_weight(axis) * diff * diff);
            self.stack.push((far, far_bound));
        }
        if near != NONE {
            self.stack.push((near, bound));
        }
    }

    /// The `k` nearest points to `q`, nearest first, as (index, squared distance) in `out`
    /// (cleared first; fewer than `k` when the tree is smaller). Ties keep insertion order.
    pub fn k_nearest(&mut self, q: &[f64], k: usize, out: &mut Vec<(usize, f64)>) {
        out.clear();
        if k == 0 || self.root == NONE {
            return;
        }
        self.stack.clear();
        self.stack.push((self.root, 0.0));
        while let Some((at, bound)) = self.stack.pop() {
            let worst = if out.len() == k {
                out[k - 1].1
            } else {
                f64::INFINITY
            };
            if bound >= worst {
                continue;
            }
            let d = self.dist_sq(q, at);
            if d < worst {
                let pos = out.partition_point(|&(i, e)| e < d || (e == d && i < at as usize));
                if out.len() == k {
                    out.pop();
                }
                out.insert(pos, (at as usize, d));
            }
            self.push_children(q, at, bound);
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
    fn matches_brute_force_including_after_rebuilds() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for dim in [1, 3, 5] {
            let mut t = KdTree::new(dim, None);
            let mut pts = Vec::new();
            for i in 0..600 {
                // Correlated insertion order (a walk) to force rebuilds.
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
    fn weights_change_the_metric() {
        let mut t = KdTree::new(2, Some(&[100.0, 1.0]));
        t.insert(&[0.5, 0.0]);
        t.insert(&[0.0, 2.0]);
        assert_eq!(t.nearest(&[0.0, 0.0]).unwrap().0, 1);
        assert!(KdTree::new(2, None).nearest(&[0.0, 0.0]).is_none());
    }
}
