//! The multi-modal search tree: (configuration, mode) nodes, each reached from its parent
//! by a single-mode path on the parent's leaf, and reading a path back from a node.

use crate::mode::{Mode, MultiModalPath, PathSegment};

/// A node: a configuration, its mode, and how it was reached.
#[derive(Debug, Clone)]
pub(crate) struct Node {
    pub q: Vec<f64>,
    pub mode: Mode,
    pub parent: Option<usize>,
    /// States on the parent's leaf from the parent's configuration to `q` (empty for the
    /// root).
    pub path_from_parent: Vec<Vec<f64>>,
}

/// A node's configuration and mode, without its path.
#[derive(Debug, Clone)]
pub(crate) struct NodeEnd {
    /// The node's configuration.
    pub q: Vec<f64>,
    pub mode: Mode,
}

impl Node {
    /// A copy of the configuration and mode.
    pub fn endpoint(&self) -> NodeEnd {
        NodeEnd {
            q: self.q.clone(),
            mode: self.mode.clone(),
        }
    }
}

/// The tree, rooted at the start.
#[derive(Debug, Clone, Default)]
pub(crate) struct SearchTree {
    nodes: Vec<Node>,
}

impl SearchTree {
    pub fn new(root_q: Vec<f64>, root_mode: Mode) -> Self {
        Self {
            nodes: vec![Node {
                q: root_q,
                mode: root_mode,
                parent: None,
                path_from_parent: Vec::new(),
            }],
        }
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn node(&self, i: usize) -> &Node {
        &self.nodes[i]
    }

    pub fn add(&mut self, parent: usize, q: Vec<f64>, mode: Mode, path: Vec<Vec<f64>>) -> usize {
        self.nodes.push(Node {
            q,
            mode,
            parent: Some(parent),
            path_from_parent: path,
        });
        self.nodes.len() - 1
    }

    /// The node nearest to `target` under `distance_sq` (lowest index on ties).
    pub fn nearest(&self, target: &[f64], distance_sq: impl Fn(&[f64], &[f64]) -> f64) -> usize {
        let mut best = 0;
        let mut best_d = f64::INFINITY;
        for (i, n) in self.nodes.iter().enumerate() {
            let d = distance_sq(&n.q, target);
            if d < best_d {
                best = i;
                best_d = d;
            }
        }
        best
    }

    /// The path from the root to node `end`, with `tail` (states on `end`'s leaf starting
    /// at its configuration; `[q]` alone when nothing follows) as the last segment.
    pub fn path_to(&self, end: usize, tail: Vec<Vec<f64>>) -> MultiModalPath {
        let mut chain = vec![end];
        let mut i = end;
        while let Some(p) = self.nodes[i].parent {
            chain.push(p);
            i = p;
        }
        chain.reverse();
        let mut segments = Vec::with_capacity(chain.len());
        for w in chain.windows(2) {
            let (from, to) = (&self.nodes[w[0]], &self.nodes[w[1]]);
            segments.push(PathSegment {
                mode: from.mode.clone(),
                configurations: to.path_from_parent.clone(),
            });
        }
        segments.push(PathSegment {
            mode: self.nodes[end].mode.clone(),
            configurations: tail,
        });
        MultiModalPath { segments }
    }
}
