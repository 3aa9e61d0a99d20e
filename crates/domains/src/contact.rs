//! Contact that is not collision: which pairs of collision items may *touch* in a family's
//! modes, and by how much they may overlap (the scene's contact tolerance). This module
//! owns the rule, independent of the dimension; the planar collider
//! ([`Collider::collides`](crate::collision::Collider::collides)) applies
//! it, and a 3-D scene applies the same lists to its links and objects (through
//! `robot3d::Collider::contact_rule`).
//!
//! The rule: a family names the contacts its task needs ([`Touch`]): a `held` family its
//! holder's body and the object, an `on_surface` family the object and every obstacle
//! supporting the surface (within the tolerance of the surface's segment). A transition
//! configuration lies in the modes of both families of an edge, and the planner's paths
//! leave it continuously, so each family's modes allow its own contacts and those of every
//! family it shares an edge with ([`touches_per_family`]). Allowed pairs may overlap by at
//! most the tolerance (penetration depth <= tolerance; exact touching always passes);
//! every other pair, and any deeper overlap, is a collision as before. In a `held` family's
//! own modes the holder and its object are exempt from each other ([`TaskContact::exempt`]).

use std::collections::BTreeSet;
use transition_graph::TransitionGraph;

/// The default contact tolerance as a fraction of the scene's scale (the larger side of
/// the box holding its obstacles, bars and surfaces).
pub const DEFAULT_RELATIVE_TOLERANCE: f64 = 1e-3;

/// What a body may touch besides itself.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Toucher {
    /// Another body (of the robot or a movable object), by body (3-D: link) index.
    Body(usize),
    /// A static obstacle, by index in the scene's obstacle list.
    Obstacle(usize),
}

/// A pair that may touch: a body (planar body index, or a 3-D link index) and another
/// body or an obstacle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Touch {
    /// The body.
    pub body: usize,
    /// What it may touch.
    pub other: Toucher,
}

impl Touch {
    /// A body-body pair, in a canonical order (the smaller index first).
    pub fn bodies(a: usize, b: usize) -> Self {
        Self {
            body: a.min(b),
            other: Toucher::Body(a.max(b)),
        }
    }

    /// A body-obstacle pair.
    pub fn obstacle(body: usize, obstacle: usize) -> Self {
        Self {
            body,
            other: Toucher::Obstacle(obstacle),
        }
    }

    /// Whether this is the body pair (a, b), in either order.
    pub fn is_bodies(&self, a: usize, b: usize) -> bool {
        *self == Self::bodies(a, b)
    }
}

/// The contact a family's task makes, over a surface type `S` (a planar segment, a 3-D
/// rectangle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TaskContact<S> {
    /// A holder's body (planar body or 3-D link) grasps an object.
    Grasp {
        /// The holder.
        holder: usize,
        /// The object.
        object: usize,
    },
    /// An object rests on a surface.
    Rest {
        /// The object.
        object: usize,
        /// The surface.
        surface: S,
    },
}

impl<S> TaskContact<S> {
    /// What the task touches: a grasp its holder and object, a rest its object and every
    /// obstacle `supports` finds under its surface (those within the tolerance of it).
    pub fn touches(&self, supports: impl FnOnce(&S) -> Vec<usize>) -> Vec<Touch> {
        match self {
            TaskContact::Grasp { holder, object } => vec![Touch::bodies(*holder, *object)],
            TaskContact::Rest { object, surface } => supports(surface)
                .into_iter()
                .map(|o| Touch::obstacle(*object, o))
                .collect(),
        }
    }

    /// The body pair exempt from each other in the family's own modes: a holder and the
    /// object it holds (their overlap is the grasp's business, fixed by the leaf).
    pub fn exempt(&self) -> Vec<(usize, usize)> {
        match self {
            TaskContact::Grasp { holder, object } => vec![(*holder, *object)],
            TaskContact::Rest { .. } => Vec::new(),
        }
    }
}

/// The touches each family's modes allow: `own[f]` (what family `f`'s task touches) united
/// with `own[g]` for every family `g` joined to `f` by an edge of `graph` (either
/// direction). Sorted and without duplicates; families without an `own` entry touch
/// nothing of their own.
pub fn touches_per_family(graph: &TransitionGraph, own: &[Vec<Touch>]) -> Vec<Vec<Touch>> {
    let n = graph.family_count();
    let mut sets: Vec<BTreeSet<Touch>> = (0..n)
        .map(|f| own.get(f).into_iter().flatten().copied().collect())
        .collect();
    for (_, a, b) in graph.edges() {
        let (a, b) = (a.index(), b.index());
        for (to, from) in [(a, b), (b, a)] {
            let add: Vec<Touch> = own.get(from).into_iter().flatten().copied().collect();
            if let Some(set) = sets.get_mut(to) {
                set.extend(add);
            }
        }
    }
    sets.into_iter().map(|s| s.into_iter().collect()).collect()
}

/// The default tolerance of a scene whose static items span `extent` (the larger side of
/// their bounding box; `None` for a scene without any): [`DEFAULT_RELATIVE_TOLERANCE`]
/// times it, with 1 as the scale of an empty world.
pub fn default_tolerance(extent: Option<f64>) -> f64 {
    let scale = extent.filter(|e| e.is_finite() && *e > 0.0).unwrap_or(1.0);
    DEFAULT_RELATIVE_TOLERANCE * scale
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neighbours_share_their_contacts_and_others_do_not() {
        let mut g = TransitionGraph::new();
        let on = g.add_family("On", 1).unwrap();
        let held = g.add_family("Held", 1).unwrap();
        g.add_family("Far", 1).unwrap();
        g.add_edge(on, held).unwrap();
        let own = vec![
            vec![Touch::obstacle(4, 0)],
            vec![Touch::bodies(4, 1)],
            vec![Touch::bodies(7, 2)],
        ];
        let t = touches_per_family(&g, &own);
        assert_eq!(t[0], vec![Touch::bodies(1, 4), Touch::obstacle(4, 0)]);
        assert_eq!(t[1], t[0]);
        assert_eq!(t[2], vec![Touch::bodies(2, 7)]);
        assert!(Touch::bodies(4, 1).is_bodies(1, 4));
    }

    #[test]
    fn default_is_relative_to_the_scene() {
        assert_eq!(default_tolerance(Some(5.0)), 5e-3);
        assert_eq!(default_tolerance(None), 1e-3);
        assert_eq!(default_tolerance(Some(f64::NAN)), 1e-3);
    }
}
