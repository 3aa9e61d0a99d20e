//! [`Tree`]: a search tree on one leaf for RRT-Connect — node states (in a k-d tree),
//! parents, and for each node the states walked from its parent, so that a path read back
//! in either direction consists of checked hops only.

use crate::nearest::KdTree;
use crate::space::Metric;

#[derive(Debug, Clone)]
pub(crate) struct Tree {
    pub(crate) nn: KdTree,
    parent: Vec<u32>,
    /// For node i: (first state, number of states) in `edge_states` of the walk from its
    /// parent (parent excluded, node included).
    edge: Vec<(u32, u32)>,
    edge_states: Vec<f64>,
}

impl Tree {
    pub(crate) fn new(dim: usize, metric: &Metric) -> Self {
        Self {
            nn: KdTree::with_metric(dim, metric.clone()),
            parent: Vec::new(),
            edge: Vec::new(),
            edge_states: Vec::new(),
        }
    }

    /// Clears the tree and puts `root` in it.
    pub(crate) fn reset(&mut self, root: &[f64]) {
        self.nn.clear();
        self.parent.clear();
        self.edge.clear();
        self.edge_states.clear();
        self.nn.insert(root);
        self.parent.push(u32::MAX);
        self.edge.push((0, 0));
    }

    pub(crate) fn len(&self) -> usize {
        self.parent.len()
    }

    /// Adds the node reached by `walk` (flat states after `parent`, the last is the new
    /// node; non-empty) and returns its index.
    pub(crate) fn add(&mut self, parent: usize, walk: &[f64]) -> usize {
        let n = self.nn.dim();
        let count = walk.len() / n;
        let first = self.edge_states.len() / n;
        self.edge_states.extend_from_slice(walk);
        self.parent.push(parent as u32);
        self.edge.push((first as u32, count as u32));
        self.nn.insert(&walk[(count - 1) * n..])
    }

    fn edge_state(&self, k: usize) -> &[f64] {
        let n = self.nn.dim();
        &self.edge_states[k * n..(k + 1) * n]
    }

    /// Appends the states from the root to `node` (both included) to `out`.
    pub(crate) fn emit_from_root(&self, node: usize, out: &mut Vec<Vec<f64>>) {
        let mut chain = Vec::new();
        let mut at = node;
        while self.parent[at] != u32::MAX {
            chain.push(at);
            at = self.parent[at] as usize;
        }
        out.push(self.nn.point(at).to_vec());
        for &j in chain.iter().rev() {
            let (first, count) = self.edge[j];
            for k in first..first + count {
                out.push(self.edge_state(k as usize).to_vec());
            }
        }
    }

    /// Appends the states from `node` (excluded) back to the root (included) to `out`.
    pub(crate) fn emit_to_root(&self, node: usize, out: &mut Vec<Vec<f64>>) {
        let mut at = node;
        while self.parent[at] != u32::MAX {
            let (first, count) = self.edge[at];
            // The walk's last state is `at` itself: skip it, go back over the rest.
            for k in (first..first + count - 1).rev() {
                out.push(self.edge_state(k as usize).to_vec());
            }
            at = self.parent[at] as usize;
            out.push(self.nn.point(at).to_vec());
        }
    }
}
