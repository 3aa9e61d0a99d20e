//! The directed family graph (on petgraph): families, edges, neighbours,
//! reachability, and co-parameter cell helpers per family.
//!
//! An edge `A -> B` says a transition from a mode of `A` to a mode of `B`
//! may exist. There is never an edge from a family to itself, and at most
//! one edge per ordered pair. Families and edges are only ever added, so
//! ids are stable insertion indices.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use petgraph::algo::{dijkstra, has_path_connecting};
use petgraph::graph::{DiGraph, NodeIndex};
use petgraph::visit::Reversed;
use rand::Rng;

use crate::{
    CellGrid, CellIndex, DEFAULT_CELLS_PER_DIM, EdgeId, FamilyId, Fnv1a64, GraphError, GridError,
    ModeFamily,
};

/// The mode transition graph: families and the directed edges between them.
#[derive(Debug, Clone)]
pub struct TransitionGraph {
    families: Vec<ModeFamily>,
    by_name: HashMap<String, FamilyId>,
    graph: DiGraph<FamilyId, EdgeId, u32>,
    out: Vec<Vec<FamilyId>>,
    endpoints: Vec<(FamilyId, FamilyId)>,
    /// The edge of each ordered pair: the duplicate check and [`edge`](Self::edge) in
    /// O(1), where petgraph's `find_edge` walks the out-edges (O(n^2) over a dense graph).
    edge_index: HashMap<(FamilyId, FamilyId), EdgeId, BuildHasherDefault<PairHasher>>,
    default_cells_per_dim: u32,
    shape: u64,
}

impl Default for TransitionGraph {
    fn default() -> Self {
        Self::new()
    }
}

fn mix(hash: u64, value: u64) -> u64 {
    Fnv1a64::resume(hash).write_u64(value).finish()
}

impl TransitionGraph {
    /// An empty graph; families added with [`add_family`](Self::add_family) get
    /// [`DEFAULT_CELLS_PER_DIM`] cells per dimension.
    #[must_use]
    pub fn new() -> Self {
        Self {
            families: Vec::new(),
            by_name: HashMap::new(),
            graph: DiGraph::default(),
            out: Vec::new(),
            endpoints: Vec::new(),
            edge_index: HashMap::default(),
            default_cells_per_dim: DEFAULT_CELLS_PER_DIM,
            shape: Fnv1a64::OFFSET,
        }
    }

    /// An empty graph whose families get `cells_per_dim` cells per dimension
    /// unless they say otherwise (pass [`WeightConfig::cells_per_dim`](crate::WeightConfig)).
    ///
    /// # Errors
    /// [`GridError::ZeroCells`] (inside [`GraphError::Grid`]) when `cells_per_dim == 0`.
    pub fn with_default_cells(cells_per_dim: u32) -> Result<Self, GraphError> {
        if cells_per_dim == 0 {
            return Err(GraphError::Grid {
                family: FamilyId(0),
                error: GridError::ZeroCells,
            });
        }
        Ok(Self {
            default_cells_per_dim: cells_per_dim,
            ..Self::new()
        })
    }

    /// The cells per dimension given to families that do not choose their own.
    #[must_use]
    pub fn default_cells_per_dim(&self) -> u32 {
        self.default_cells_per_dim
    }

    /// Adds a family of co-parameter dimension `dim` with the graph's default cells per dimension.
    ///
    /// # Errors
    /// [`GraphError::DuplicateName`], [`GraphError::Grid`] (too many cells), [`GraphError::Full`].
    pub fn add_family(
        &mut self,
        name: impl Into<String>,
        dim: usize,
    ) -> Result<FamilyId, GraphError> {
        self.add_family_with_cells(name, dim, self.default_cells_per_dim)
    }

    /// Adds a family with its own number of cells per dimension.
    ///
    /// # Errors
    /// [`GraphError::DuplicateName`], [`GraphError::Grid`] (zero or too many cells), [`GraphError::Full`].
    pub fn add_family_with_cells(
        &mut self,
        name: impl Into<String>,
        dim: usize,
        cells_per_dim: u32,
    ) -> Result<FamilyId, GraphError> {
        let name = name.into();
        let id = FamilyId(u32::try_from(self.families.len()).map_err(|_| GraphError::Full)?);
        if id.0 == u32::MAX {
            return Err(GraphError::Full);
        }
        if self.by_name.contains_key(&name) {
            return Err(GraphError::DuplicateName(name));
        }
        let grid = CellGrid::new(dim, cells_per_dim)
            .map_err(|error| GraphError::Grid { family: id, error })?;
        let node = self.graph.add_node(id);
        debug_assert_eq!(node.index(), id.index());
        self.shape = mix(
            mix(mix(self.shape, 1), dim as u64),
            u64::from(grid.cells_per_dim()),
        );
        self.by_name.insert(name.clone(), id);
        self.families.push(ModeFamily::new(id, name, grid));
        self.out.push(Vec::new());
        Ok(id)
    }

    /// A graph from lists: families as (name, co-parameter dimension, cells per dimension),
    /// and edges as pairs of positions in that list. Returns the graph and the families' ids
    /// in list order. Handy for small hand-made graphs (examples, tests, benchmarks).
    ///
    /// ```
    /// use transition_graph::TransitionGraph;
    /// let (g, f) = TransitionGraph::from_lists(&[("A", 1, 4), ("B", 0, 1)], &[(0, 1), (1, 0)])?;
    /// assert_eq!(g.family_count(), 2);
    /// assert!(g.edge(f[1], f[0]).is_some());
    /// # Ok::<(), transition_graph::GraphError>(())
    /// ```
    ///
    /// # Errors
    /// As [`add_family_with_cells`](Self::add_family_with_cells) and
    /// [`add_edge`](Self::add_edge); an edge naming a position past the list is
    /// [`GraphError::UnknownFamily`].
    pub fn from_lists(
        families: &[(&str, usize, u32)],
        edges: &[(usize, usize)],
    ) -> Result<(Self, Vec<FamilyId>), GraphError> {
        let mut graph = Self::new();
        let ids = families
            .iter()
            .map(|&(name, dim, cells)| graph.add_family_with_cells(name, dim, cells))
            .collect::<Result<Vec<_>, _>>()?;
        let id = |i: usize| FamilyId(u32::try_from(i).unwrap_or(u32::MAX));
        for &(from, to) in edges {
            graph.add_edge(id(from), id(to))?;
        }
        Ok((graph, ids))
    }

    /// Adds the edge `from -> to`.
    ///
    /// # Errors
    /// [`GraphError::UnknownFamily`], [`GraphError::SelfLoop`], [`GraphError::DuplicateEdge`], [`GraphError::Full`].
    pub fn add_edge(&mut self, from: FamilyId, to: FamilyId) -> Result<EdgeId, GraphError> {
        self.family(from)?;
        self.family(to)?;
        if from == to {
            return Err(GraphError::SelfLoop(from));
        }
        if self.edge(from, to).is_some() {
            return Err(GraphError::DuplicateEdge { from, to });
        }
        let id = EdgeId(u32::try_from(self.endpoints.len()).map_err(|_| GraphError::Full)?);
        if id.0 == u32::MAX {
            return Err(GraphError::Full);
        }
        self.graph.add_edge(node(from), node(to), id);
        self.endpoints.push((from, to));
        self.edge_index.insert((from, to), id);
        self.out[from.index()].push(to);
        self.shape = mix(mix(mix(self.shape, 2), u64::from(from.0)), u64::from(to.0));
        Ok(id)
    }

    /// The family with this id.
    ///
    /// # Errors
    /// [`GraphError::UnknownFamily`].
    pub fn family(&self, id: FamilyId) -> Result<&ModeFamily, GraphError> {
        self.families
            .get(id.index())
            .ok_or(GraphError::UnknownFamily(id))
    }

    /// The id of the family with this name, if any.
    #[must_use]
    pub fn family_by_name(&self, name: &str) -> Option<FamilyId> {
        self.by_name.get(name).copied()
    }

    /// All families, indexed by [`FamilyId::index`].
    #[must_use]
    pub fn families(&self) -> &[ModeFamily] {
        &self.families
    }

    /// Number of families.
    #[must_use]
    pub fn family_count(&self) -> usize {
        self.families.len()
    }

    /// Number of edges.
    #[must_use]
    pub fn edge_count(&self) -> usize {
        self.endpoints.len()
    }

    /// Per family (in id order), the fewest edges from it to `goal`: `Some(0)` for the goal
    /// itself, `None` where the goal cannot be reached (all `None` for an unknown goal).
    /// Breadth first over the reversed edges, by petgraph's Dijkstra with unit weights.
    pub fn edges_to(&self, goal: FamilyId) -> Vec<Option<usize>> {
        let mut distance = vec![None; self.family_count()];
        if goal.index() < distance.len() {
            let found = dijkstra(Reversed(&self.graph), node(goal), None, |_| 1usize);
            for (n, d) in found {
                distance[n.index()] = Some(d);
            }
        }
        distance
    }

    /// A path of fewest edges (at least one) from `from` to `to` with at most `limit`
    /// edges, both ends included (breadth first, neighbours in the graph's order); with
    /// `from == to`, the shortest cycle through it. `None` when there is none or a family is
    /// unknown.
    pub fn shortest_family_path(
        &self,
        from: FamilyId,
        to: FamilyId,
        limit: usize,
    ) -> Option<Vec<FamilyId>> {
        let n = self.family_count();
        let mut parent: Vec<Option<FamilyId>> = vec![None; n];
        let mut depth = vec![usize::MAX; n];
        let mut queue = std::collections::VecDeque::from([(from, 0usize)]);
        while let Some((f, d)) = queue.pop_front() {
            if d == limit {
                continue;
            }
            for &g in self.out_neighbours(f).ok()? {
                if g == to {
                    let mut path = vec![to, f];
                    let mut at = f;
                    while let Some(p) = parent[at.0 as usize] {
                        path.push(p);
                        at = p;
                    }
                    path.reverse();
                    return Some(path);
                }
                let gi = g.0 as usize;
                if g != from && depth.get(gi) == Some(&usize::MAX) {
                    depth[gi] = d + 1;
                    parent[gi] = Some(f);
                    queue.push_back((g, d + 1));
                }
            }
        }
        None
    }

    /// The families `B` with an edge `family -> B`, in the order the edges were added.
    ///
    /// # Errors
    /// [`GraphError::UnknownFamily`].
    pub fn out_neighbours(&self, family: FamilyId) -> Result<&[FamilyId], GraphError> {
        self.out
            .get(family.index())
            .map(Vec::as_slice)
            .ok_or(GraphError::UnknownFamily(family))
    }

    /// The edge `from -> to`, if the graph has it (unknown families give `None`).
    #[must_use]
    pub fn edge(&self, from: FamilyId, to: FamilyId) -> Option<EdgeId> {
        self.edge_index.get(&(from, to)).copied()
    }

    /// The edge `from -> to`, or an error saying it does not exist.
    ///
    /// # Errors
    /// [`GraphError::UnknownFamily`], [`GraphError::NoSuchEdge`].
    pub fn require_edge(&self, from: FamilyId, to: FamilyId) -> Result<EdgeId, GraphError> {
        self.family(from)?;
        self.family(to)?;
        self.edge(from, to)
            .ok_or(GraphError::NoSuchEdge { from, to })
    }

    /// The `(from, to)` families of an edge.
    ///
    /// # Errors
    /// [`GraphError::UnknownEdge`].
    pub fn edge_endpoints(&self, edge: EdgeId) -> Result<(FamilyId, FamilyId), GraphError> {
        self.endpoints
            .get(edge.index())
            .copied()
            .ok_or(GraphError::UnknownEdge(edge))
    }

    /// All edges as `(id, from, to)`, in id order.
    pub fn edges(&self) -> impl ExactSizeIterator<Item = (EdgeId, FamilyId, FamilyId)> + '_ {
        self.endpoints
            .iter()
            .enumerate()
            .map(|(i, &(a, b))| (EdgeId(i as u32), a, b))
    }

    /// Whether a path of edges leads from `from` to `to` (a family reaches itself).
    ///
    /// # Errors
    /// [`GraphError::UnknownFamily`].
    pub fn is_reachable(&self, from: FamilyId, to: FamilyId) -> Result<bool, GraphError> {
        self.family(from)?;
        self.family(to)?;
        Ok(from == to || has_path_connecting(&self.graph, node(from), node(to), None))
    }

    /// The co-parameter grid of a family.
    ///
    /// # Errors
    /// [`GraphError::UnknownFamily`].
    pub fn grid(&self, family: FamilyId) -> Result<&CellGrid, GraphError> {
        self.family(family).map(ModeFamily::grid)
    }

    /// The cell of `family` holding co-parameter `theta` (see [`CellGrid::cell_of`]).
    ///
    /// # Errors
    /// [`GraphError::UnknownFamily`]; [`GraphError::Grid`] for a wrong length or a
    /// coordinate outside [0, 1] (NaN included).
    pub fn cell_of(&self, family: FamilyId, theta: &[f64]) -> Result<CellIndex, GraphError> {
        self.grid(family)?
            .cell_of(theta)
            .map_err(|error| GraphError::Grid { family, error })
    }

    /// The box `(lower, upper)` of a cell of `family` (see [`CellGrid::cell_bounds`]).
    ///
    /// # Errors
    /// [`GraphError::UnknownFamily`]; [`GraphError::Grid`] for a cell out of range.
    pub fn cell_bounds(
        &self,
        family: FamilyId,
        cell: CellIndex,
    ) -> Result<(Vec<f64>, Vec<f64>), GraphError> {
        self.grid(family)?
            .cell_bounds(cell)
            .map_err(|error| GraphError::Grid { family, error })
    }

    /// A co-parameter of `family` drawn uniformly from `cell`, or from all of
    /// [0, 1]^d when `cell` is `None`; it always maps back to `cell`.
    ///
    /// # Errors
    /// [`GraphError::UnknownFamily`]; [`GraphError::Grid`] for a cell out of range.
    pub fn sample_theta<R: Rng + ?Sized>(
        &self,
        family: FamilyId,
        cell: Option<CellIndex>,
        rng: &mut R,
    ) -> Result<Vec<f64>, GraphError> {
        self.grid(family)?
            .sample(cell, rng)
            .map_err(|error| GraphError::Grid { family, error })
    }

    /// A fingerprint of the graph's shape (families, their grids, edges, in
    /// order). Structures built from a graph (weight tables, lead graphs) keep
    /// it to detect being used with another graph.
    #[must_use]
    pub fn shape_id(&self) -> u64 {
        self.shape
    }

    /// The underlying petgraph graph: node weights are family ids, edge weights edge ids.
    #[must_use]
    pub fn petgraph(&self) -> &DiGraph<FamilyId, EdgeId, u32> {
        &self.graph
    }
}

/// A hasher for the edge index's (family, family) keys: a multiplicative mix of the ids
/// (the keys are small dense integers chosen by the graph, not by an adversary, and
/// SipHash made the index a third of a 2-million-edge scene's load time).
#[derive(Debug, Default, Clone, Copy)]
struct PairHasher(u64);

impl Hasher for PairHasher {
    fn finish(&self) -> u64 {
        // Fold the well-mixed high half into the low bits the table indexes by.
        self.0 ^ (self.0 >> 32)
    }

    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }

    fn write_u32(&mut self, v: u32) {
        self.write_u64(u64::from(v));
    }

    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(29) ^ v).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
}

fn node(id: FamilyId) -> NodeIndex<u32> {
    NodeIndex::new(id.index())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shortest_family_paths_respect_the_limit_and_find_cycles() {
        let families = [("F0", 0, 1), ("F1", 0, 1), ("F2", 0, 1), ("F3", 0, 1)];
        let (g, f) =
            TransitionGraph::from_lists(&families, &[(0, 1), (1, 2), (2, 3), (0, 3), (3, 0)])
                .unwrap();
        assert_eq!(
            g.shortest_family_path(f[0], f[3], 9),
            Some(vec![f[0], f[3]])
        );
        assert_eq!(
            g.shortest_family_path(f[0], f[2], 9),
            Some(vec![f[0], f[1], f[2]])
        );
        assert_eq!(g.shortest_family_path(f[0], f[2], 1), None);
        assert_eq!(
            g.shortest_family_path(f[0], f[0], 9),
            Some(vec![f[0], f[3], f[0]])
        );
        assert_eq!(
            g.shortest_family_path(f[2], f[1], 9),
            Some(vec![f[2], f[3], f[0], f[1]])
        );
    }

    fn chain() -> (TransitionGraph, [FamilyId; 4]) {
        let mut g = TransitionGraph::new();
        let a = g.add_family("A", 1).unwrap();
        let b = g.add_family("B", 0).unwrap();
        let c = g.add_family_with_cells("C", 2, 4).unwrap();
        let d = g.add_family("D", 1).unwrap();
        g.add_edge(a, b).unwrap();
        g.add_edge(b, c).unwrap();
        g.add_edge(a, c).unwrap();
        (g, [a, b, c, d])
    }

    #[test]
    fn families_and_edges() {
        let (g, [a, b, c, d]) = chain();
        assert_eq!(g.family_count(), 4);
        assert_eq!(g.edge_count(), 3);
        assert_eq!(g.family(c).unwrap().cell_count(), 16);
        assert_eq!(g.family(a).unwrap().cell_count(), 10);
        assert_eq!(g.family(b).unwrap().cell_count(), 1);
        assert_eq!(g.family_by_name("C"), Some(c));
        assert_eq!(g.out_neighbours(a).unwrap(), &[b, c]);
        assert!(g.out_neighbours(d).unwrap().is_empty());
        assert_eq!(g.edge(a, c), Some(EdgeId(2)));
        assert_eq!(g.edge(c, a), None);
        assert_eq!(g.edge_endpoints(EdgeId(1)).unwrap(), (b, c));
        assert_eq!(g.edges().count(), 3);
    }

    #[test]
    fn forbidden_edges_and_bad_ids_are_errors() {
        let (mut g, [a, b, ..]) = chain();
        assert_eq!(g.add_edge(a, a), Err(GraphError::SelfLoop(a)));
        assert_eq!(
            g.add_edge(a, b),
            Err(GraphError::DuplicateEdge { from: a, to: b })
        );
        let ghost = FamilyId(99);
        assert_eq!(g.add_edge(a, ghost), Err(GraphError::UnknownFamily(ghost)));
        assert!(g.family(ghost).is_err());
        assert!(g.out_neighbours(ghost).is_err());
        assert_eq!(g.edge(ghost, a), None);
        assert!(g.edge_endpoints(EdgeId(7)).is_err());
        assert_eq!(
            g.add_family("A", 0),
            Err(GraphError::DuplicateName("A".into()))
        );
        assert!(g.cell_of(a, &[f64::NAN]).is_err());
        assert!(g.cell_of(ghost, &[0.5]).is_err());
        assert!(g.require_edge(b, a).is_err());
    }

    #[test]
    fn reachability() {
        let (g, [a, b, c, d]) = chain();
        assert!(g.is_reachable(a, c).unwrap());
        assert!(g.is_reachable(b, c).unwrap());
        assert!(!g.is_reachable(c, a).unwrap());
        assert!(!g.is_reachable(a, d).unwrap());
        assert!(g.is_reachable(d, d).unwrap());
        assert!(g.is_reachable(a, FamilyId(9)).is_err());
    }

    #[test]
    fn cell_helpers_go_through_the_family_grid() {
        let (g, [a, _, c, _]) = chain();
        assert_eq!(g.cell_of(c, &[0.3, 1.0]).unwrap(), CellIndex(7));
        assert_eq!(
            g.cell_bounds(c, CellIndex(7)).unwrap(),
            (vec![0.25, 0.75], vec![0.5, 1.0])
        );
        assert!(g.cell_bounds(a, CellIndex(10)).is_err());
    }

    #[test]
    fn shape_id_tracks_structure() {
        let (g1, _) = chain();
        let (mut g2, [_, _, c, d]) = chain();
        assert_eq!(g1.shape_id(), g2.shape_id());
        g2.add_edge(c, d).unwrap();
        assert_ne!(g1.shape_id(), g2.shape_id());
    }

    #[test]
    fn dense_graphs_add_edges_in_linear_time() {
        // 1000 families, all 999,000 ordered pairs: with a linear duplicate check this took
        // seconds; hash-indexed it is a fraction of one. Count the work, not the clock: each
        // pair is found by `edge` and a second insert is refused.
        let mut g = TransitionGraph::new();
        let ids: Vec<_> = (0..1000)
            .map(|i| g.add_family(format!("F{i}"), 1).unwrap())
            .collect();
        for &a in &ids {
            for &b in &ids {
                if a != b {
                    g.add_edge(a, b).unwrap();
                }
            }
        }
        assert_eq!(g.edge_count(), 999_000);
        assert_eq!(g.edge(ids[999], ids[998]), Some(EdgeId(999_000 - 1)));
        assert_eq!(g.edge(ids[1], ids[0]), Some(EdgeId(999)));
        assert_eq!(
            g.add_edge(ids[5], ids[6]),
            Err(GraphError::DuplicateEdge {
                from: ids[5],
                to: ids[6]
            })
        );
    }

    #[test]
    fn default_cells_are_configurable() {
        let mut g = TransitionGraph::with_default_cells(4).unwrap();
        let a = g.add_family("A", 2).unwrap();
        assert_eq!(g.family(a).unwrap().cell_count(), 16);
        assert!(TransitionGraph::with_default_cells(0).is_err());
    }
}
