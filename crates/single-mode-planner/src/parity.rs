//! OMPL's constrained-planning demo problems, defined exactly as OMPL defines them, so that
//! this crate's planners can be compared with OMPL's `ProjectedStateSpace` on the same work
//! (DESIGN §6): the sphere with three slotted walls, and the planar chain with its tip on a
//! line and self-collision.

use crate::context::LeafContext;
use crate::space::Space;
use crate::validity::StateValidity;
use constraint_manifold::example_constraints::{ExampleError, PlanarChain, Sphere};
use constraint_manifold::{Bounds, BoundsError, Constraint, Projector};
use std::f64::consts::PI;
use thiserror::Error;

/// A single-mode planning problem: a leaf, its validity, its space and a query.
#[derive(Debug, Clone)]
pub struct ParityProblem<C, V> {
    /// The constraint (the leaf).
    pub constraint: C,
    /// The validity checker.
    pub validity: V,
    /// The ambient space.
    pub space: Space,
    /// Start configuration (on the leaf, valid).
    pub start: Vec<f64>,
    /// Goal configuration (on the leaf, valid).
    pub goal: Vec<f64>,
}

impl<C: Constraint, V: StateValidity> ParityProblem<C, V> {
    /// The problem's leaf as a planning context, projecting with `projector`.
    pub fn context<'a>(&'a self, projector: &'a mut Projector) -> LeafContext<'a, C, V> {
        LeafContext::new(&self.constraint, &self.validity, &self.space, projector)
    }
}

/// Why a parity problem cannot be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ParityError {
    /// The chain needs at least two links.
    #[error("the chain problem needs at least 2 links, got {0}")]
    TooFewLinks(usize),
    /// The constraint rejected its parameters.
    #[error(transparent)]
    Constraint(#[from] ExampleError),
    /// The bounds are bad.
    #[error(transparent)]
    Bounds(#[from] BoundsError),
}

/// The walls of OMPL's sphere demo (`ConstrainedPlanningSphere`): three horizontal bands,
/// each passable only through a slot.
///
/// - -0.8 < z < -0.6: valid only if |y| < 0.05 and x > 0;
/// - -0.1 < z < 0.1: valid only if |x| < 0.05 and y < 0;
/// - 0.6 < z < 0.8: valid only if |y| < 0.05 and x < 0;
/// - everything else is valid.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SphereWalls;

impl StateValidity for SphereWalls {
    #[inline]
    fn is_valid(&self, q: &[f64]) -> bool {
        let (x, y, z) = (q[0], q[1], q[2]);
        if -0.8 < z && z < -0.6 {
            -0.05 < y && y < 0.05 && x > 0.0
        } else if -0.1 < z && z < 0.1 {
            -0.05 < x && x < 0.05 && y < 0.0
        } else if 0.6 < z && z < 0.8 {
            -0.05 < y && y < 0.05 && x < 0.0
        } else {
            true
        }
    }
}

/// OMPL's sphere problem: R^3 in [-2, 2]^3, F(x) = ||x|| - 1, [`SphereWalls`], start
/// (0, 0, -1), goal (0, 0, 1).
pub fn sphere() -> ParityProblem<Sphere, SphereWalls> {
    ParityProblem {
        constraint: Sphere::unit(3),
        validity: SphereWalls,
        space: Space::new(Bounds::cube(3, -2.0, 2.0).expect("constant bounds are valid")),
        start: vec![0.0, 0.0, -1.0],
        goal: vec![0.0, 0.0, 1.0],
    }
}

/// Self-collision of a planar chain of equal links based at the origin (relative joint
/// angles): invalid when two non-adjacent links intersect (touching counts). Adjacent links
/// share a joint and are not tested.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainSelfCollision {
    links: usize,
    link_length: f64,
}

impl ChainSelfCollision {
    /// The checker for `links` links of `link_length`.
    pub fn new(links: usize, link_length: f64) -> Self {
        Self { links, link_length }
    }

    fn joints(&self, q: &[f64], out: &mut [[f64; 2]]) {
        let (mut x, mut y, mut phi) = (0.0, 0.0, 0.0);
        out[0] = [0.0, 0.0];
        for (i, qi) in q.iter().take(self.links).enumerate() {
            phi += qi;
            let (s, c) = phi.sin_cos();
            x += self.link_length * c;
            y += self.link_length * s;
            out[i + 1] = [x, y];
        }
    }

    fn collides(&self, p: &[[f64; 2]]) -> bool {
        let m = self.links;
        (0..m).any(|i| (i + 2..m).any(|j| segments_intersect(p[i], p[i + 1], p[j], p[j + 1])))
    }
}

impl StateValidity for ChainSelfCollision {
    fn is_valid(&self, q: &[f64]) -> bool {
        const STACK: usize = 33;
        if self.links < STACK {
            let mut p = [[0.0; 2]; STACK];
            self.joints(q, &mut p);
            !self.collides(&p)
        } else {
            let mut p = vec![[0.0; 2]; self.links + 1];
            self.joints(q, &mut p);
            !self.collides(&p)
        }
    }
}

fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

fn on_segment(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> bool {
    p[0] >= a[0].min(b[0])
        && p[0] <= a[0].max(b[0])
        && p[1] >= a[1].min(b[1])
        && p[1] <= a[1].max(b[1])
}

/// Whether the closed segments a-b and c-d share a point.
fn segments_intersect(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on_segment(c, d, a))
        || (d2 == 0.0 && on_segment(c, d, b))
        || (d3 == 0.0 && on_segment(a, b, c))
        || (d4 == 0.0 && on_segment(a, b, d))
}

/// OMPL's planar chain problem with `links` links (OMPL uses 5): relative joint angles in
/// [-pi, pi], link length 1/links, base at the origin, the tip's y equal to 1/links,
/// [`ChainSelfCollision`]; start (0, ..., 0, pi/2), goal (pi, 0, ..., 0, -pi/2).
pub fn chain(links: usize) -> Result<ParityProblem<PlanarChain, ChainSelfCollision>, ParityError> {
    if links < 2 {
        return Err(ParityError::TooFewLinks(links));
    }
    let l = 1.0 / links as f64;
    let mut start = vec![0.0; links];
    start[links - 1] = PI / 2.0;
    let mut goal = vec![0.0; links];
    goal[0] = PI;
    goal[links - 1] = -PI / 2.0;
    Ok(ParityProblem {
        constraint: PlanarChain::tip_on_line(links, l, l)?,
        validity: ChainSelfCollision::new(links, l),
        space: Space::new(Bounds::cube(links, -PI, PI)?),
        start,
        goal,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use constraint_manifold::Constraint;

    #[test]
    fn sphere_walls_match_ompl() {
        let w = SphereWalls;
        assert!(w.is_valid(&[0.0, 0.0, -1.0]));
        assert!(w.is_valid(&[0.5, 0.0, -0.7]));
        assert!(!w.is_valid(&[-0.5, 0.0, -0.7]));
        assert!(!w.is_valid(&[0.5, 0.1, -0.7]));
        assert!(w.is_valid(&[0.0, -0.9, 0.0]));
        assert!(!w.is_valid(&[0.0, 0.9, 0.0]));
        assert!(w.is_valid(&[-0.6, 0.0, 0.7]));
        assert!(!w.is_valid(&[0.6, 0.0, 0.7]));
        assert!(w.is_valid(&[0.6, 0.6, 0.5]));
    }

    #[test]
    fn chain_endpoints_are_good_and_folding_collides() {
        for links in [3, 5, 8] {
            let p = chain(links).unwrap();
            let mut f = [0.0];
            p.constraint.function(&p.start, &mut f);
            assert!(f[0].abs() < 1e-12);
            p.constraint.function(&p.goal, &mut f);
            assert!(f[0].abs() < 1e-12);
            assert!(p.validity.is_valid(&p.start) && p.validity.is_valid(&p.goal));
            assert!(p.space.contains(&p.start) && p.space.contains(&p.goal));
        }
        // Two sharp turns bring link 3 back across link 1.
        let c = ChainSelfCollision::new(4, 0.25);
        assert!(!c.is_valid(&[0.0, 2.5, 2.5, 0.0]));
        assert!(c.is_valid(&[0.0, 2.5, 0.0, 0.0]));
        // A crossing: a tight zig-zag that brings link 3 back over link 1.
        let c5 = ChainSelfCollision::new(5, 0.2);
        assert!(!c5.is_valid(&[0.0, 2.8, 2.8, 0.0, 0.0]));
        assert!(c5.is_valid(&[0.0, 0.3, -0.3, 0.3, -0.3]));
        assert!(chain(1).is_err());
    }
}
