//! [`Roadmap`]: the persistent graph of a PRM — node states (in a k-d tree), edges that keep
//! the states walked along them, connected components (union-find) and shortest paths (A*
//! with the straight-line distance as heuristic).

use crate::nearest::KdTree;
use crate::space::{Metric, Space};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

#[derive(Debug, Clone, Copy)]
struct Edge {
    from: u32,
    to: u32,
    /// First state in `edge_states` of the walk from `from` (excluded) to `to` (included).
    first: u32,
    count: u32,
    length: f64,
}

/// A roadmap on one leaf; see the module documentation.
#[derive(Debug, Clone)]
pub struct Roadmap {
    pub(crate) nn: KdTree,
    adjacency: Vec<Vec<(u32, u32)>>,
    edges: Vec<Edge>,
    edge_states: Vec<f64>,
    component: Vec<u32>,
    // A* scratch.
    cost: Vec<f64>,
    came: Vec<u32>,
    heap: BinaryHeap<Open>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Open {
    f: f64,
    node: u32,
}

impl Eq for Open {}

impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        // Min-heap on f, ties by node index (deterministic).
        other.f.total_cmp(&self.f).then(other.node.cmp(&self.node))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Roadmap {
    /// An empty roadmap for states of `dim` coordinates and the given distance.
    pub fn new(dim: usize, metric: &Metric) -> Self {
        Self {
            nn: KdTree::with_metric(dim, metric.clone()),
            adjacency: Vec::new(),
            edges: Vec::new(),
            edge_states: Vec::new(),
            component: Vec::new(),
            cost: Vec::new(),
            came: Vec::new(),
            heap: BinaryHeap::new(),
        }
    }

    /// Dimension of the states.
    pub fn dim(&self) -> usize {
        self.nn.dim()
    }

    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.adjacency.len()
    }

    /// Number of edges.
    pub fn edge_count(&self) -> usize {
        self.edges.len()
    }

    /// State of node `i`.
    ///
    /// # Panics
    /// Panics if `i >= node_count()`.
    pub fn node(&self, i: usize) -> &[f64] {
        self.nn.point(i)
    }

    /// Neighbours of node `i` in the roadmap.
    pub fn neighbours(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        self.adjacency[i].iter().map(|&(j, _)| j as usize)
    }

    /// Adds an isolated node and returns its index.
    pub(crate) fn add_node(&mut self, q: &[f64]) -> usize {
        let i = self.nn.insert(q);
        self.adjacency.push(Vec::new());
        self.component.push(i as u32);
        i
    }

    fn root(&mut self, mut i: u32) -> u32 {
        while self.component[i as usize] != i {
            let up = self.component[self.component[i as usize] as usize];
            self.component[i as usize] = up;
            i = up;
        }
        i
    }

    /// Whether nodes `a` and `b` are in the same connected component.
    pub(crate) fn connected(&mut self, a: usize, b: usize) -> bool {
        self.root(a as u32) == self.root(b as u32)
    }

    /// Adds the edge from `from` to `to` whose walk (states after `from`, the last being
    /// `to`) is `walk`, of walked length `length`.
    pub(crate) fn add_edge(&mut self, from: usize, to: usize, walk: &[f64], length: f64) {
        let n = self.dim();
        let e = self.edges.len() as u32;
        self.edges.push(Edge {
            from: from as u32,
            to: to as u32,
            first: (self.edge_states.len() / n) as u32,
            count: (walk.len() / n) as u32,
            length,
        });
        self.edge_states.extend_from_slice(walk);
        self.adjacency[from].push((to as u32, e));
        self.adjacency[to].push((from as u32, e));
        let (ra, rb) = (self.root(from as u32), self.root(to as u32));
        if ra != rb {
            // Union by index keeps the result independent of hashing or timing.
            let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
            self.component[hi as usize] = lo;
        }
    }

    fn edge_state(&self, k: u32) -> &[f64] {
        let n = self.dim();
        &self.edge_states[k as usize * n..(k as usize + 1) * n]
    }

    /// The shortest path from `s` to `g` (by walked length) as states, `s` first and `g`
    /// last, or `None` when they are not connected.
    pub(crate) fn shortest_path(
        &mut self,
        space: &Space,
        s: usize,
        g: usize,
    ) -> Option<Vec<Vec<f64>>> {
        let count = self.node_count();
        self.cost.clear();
        self.cost.resize(count, f64::INFINITY);
        self.came.clear();
        self.came.resize(count, u32::MAX);
        self.heap.clear();
        self.cost[s] = 0.0;
        let goal = self.nn.point(g).to_vec();
        self.heap.push(Open {
            f: space.distance(self.nn.point(s), &goal),
            node: s as u32,
        });
        let mut found = s == g;
        while let Some(Open { f, node }) = self.heap.pop() {
            let u = node as usize;
            if u == g {
                found = true;
                break;
            }
            let h = space.distance(self.nn.point(u), &goal);
            if f > self.cost[u] + h {
                continue; // stale entry
            }
            for &(v, e) in &self.adjacency[u] {
                let c = self.cost[u] + self.edges[e as usize].length;
                if c < self.cost[v as usize] {
                    self.cost[v as usize] = c;
                    self.came[v as usize] = e;
                    let hv = space.distance(self.nn.point(v as usize), &goal);
                    self.heap.push(Open { f: c + hv, node: v });
                }
            }
        }
        if !found {
            return None;
        }
        // Walk back from g collecting edges, then emit them forward.
        let mut chain = Vec::new();
        let mut at = g;
        while at != s {
            let e = self.edges[self.came[at] as usize];
            chain.push(self.came[at]);
            at = if e.to as usize == at {
                e.from as usize
            } else {
                e.to as usize
            };
        }
        let mut out = vec![self.nn.point(s).to_vec()];
        let mut at = s;
        for &ei in chain.iter().rev() {
            let e = self.edges[ei as usize];
            if e.from as usize == at {
                for k in e.first..e.first + e.count {
                    out.push(self.edge_state(k).to_vec());
                }
                at = e.to as usize;
            } else {
                // Traversed backwards: the walk reversed, without its last state (`to`,
                // already emitted), then `from`.
                for k in (e.first..e.first + e.count - 1).rev() {
                    out.push(self.edge_state(k).to_vec());
                }
                at = e.from as usize;
                out.push(self.nn.point(at).to_vec());
            }
        }
        Some(out)
    }
}
