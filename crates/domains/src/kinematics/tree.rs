//! The kinematic tree: bodies in parent-before-child order, forward kinematics into a
//! stack-allocated [`Frames`], and analytic Jacobians of body points and body angles.

use super::joint::{Joint, JointKind};
use crate::geometry::{Pose, Vec2};
use arrayvec::ArrayVec;
use std::sync::atomic::{AtomicU64, Ordering};
use thiserror::Error;

/// The identity the next [`KinematicTree::new`] hands out (0 is never one: it marks an
/// empty [`KinematicTree::with_frames`] cache).
static NEXT_TREE_ID: AtomicU64 = AtomicU64::new(1);

/// Most bodies a tree may have (frames are computed on the stack).
pub const MAX_BODIES: usize = 32;
/// Most configuration coordinates a tree may have (Jacobian rows are built on the stack).
pub const MAX_DOF: usize = 64;

/// A body as given to [`KinematicTree::new`].
#[derive(Debug, Clone, PartialEq)]
pub struct BodySpec {
    /// Unique name.
    pub name: String,
    /// Index of the parent body (which must come earlier), or `None` for the world.
    pub parent: Option<usize>,
    /// The joint to the parent.
    pub joint: Joint,
}

/// Why a tree cannot be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum KinematicsError {
    /// More than [`MAX_BODIES`] bodies.
    #[error("{0} bodies, at most {MAX_BODIES} are supported")]
    TooManyBodies(usize),
    /// More than [`MAX_DOF`] coordinates.
    #[error("{0} joint coordinates, at most {MAX_DOF} are supported")]
    TooManyCoordinates(usize),
    /// A parent index does not refer to an earlier body.
    #[error("body '{0}': its parent must be listed before it")]
    ParentOrder(String),
    /// The limits do not match the joint, or are not finite intervals.
    #[error("body '{0}': joint limits must be one finite [lower, upper] per coordinate")]
    Limits(String),
}

#[derive(Debug, Clone)]
struct Body {
    name: String,
    parent: Option<usize>,
    joint: Joint,
    offset: usize,
}

/// A planar kinematic tree. Configuration coordinates are the joints' coordinates in body
/// order.
#[derive(Debug, Clone)]
pub struct KinematicTree {
    bodies: Vec<Body>,
    dof: usize,
    /// For each body, itself and its ancestors (nearest first).
    chains: Vec<Vec<usize>>,
    /// Unique per [`new`](Self::new) (a clone, being identical, shares it): the key of the
    /// shared frames of [`with_frames`](Self::with_frames). A tree is never changed after
    /// `new`, so equal ids mean equal trees.
    id: u64,
}

/// World poses of every body, and of every joint frame (the parent's pose composed with the
/// joint origin, before the joint's own motion), for one configuration.
///
/// Only the tree's own bodies are written: the storage is a fixed-capacity
/// [`ArrayVec`] on the stack, so a small robot does not pay for filling [`MAX_BODIES`]
/// entries (forward kinematics runs before every validity check and constraint
/// evaluation; filling and copying the full arrays was a third of a cluttered scene's
/// planning time).
#[derive(Debug, Clone)]
pub struct Frames {
    body: ArrayVec<Pose, MAX_BODIES>,
    joint: ArrayVec<Pose, MAX_BODIES>,
}

impl Default for Frames {
    fn default() -> Self {
        Self::new()
    }
}

impl Frames {
    /// No bodies yet: the buffer [`KinematicTree::forward_into`] fills (cheap to make, the
    /// storage is not initialised).
    pub const fn new() -> Self {
        Self {
            body: ArrayVec::new_const(),
            joint: ArrayVec::new_const(),
        }
    }

    /// Keeps the first `n` bodies only.
    pub(super) fn truncate(&mut self, n: usize) {
        self.body.truncate(n);
        self.joint.truncate(n);
    }

    /// The world pose of body `i` (identity for an index out of range).
    pub fn body(&self, i: usize) -> Pose {
        self.body.get(i).copied().unwrap_or(Pose::IDENTITY)
    }

    /// The world pose of body `i`'s joint frame.
    pub fn joint(&self, i: usize) -> Pose {
        self.joint.get(i).copied().unwrap_or(Pose::IDENTITY)
    }

    /// Number of bodies.
    pub fn len(&self) -> usize {
        self.body.len()
    }

    /// Whether there are no bodies.
    pub fn is_empty(&self) -> bool {
        self.body.is_empty()
    }
}

impl KinematicTree {
    /// Builds a tree; parents must precede children.
    pub fn new(specs: Vec<BodySpec>) -> Result<Self, KinematicsError> {
        if specs.len() > MAX_BODIES {
            return Err(KinematicsError::TooManyBodies(specs.len()));
        }
        let mut bodies = Vec::with_capacity(specs.len());
        let mut chains: Vec<Vec<usize>> = Vec::with_capacity(specs.len());
        let mut dof = 0;
        for (i, s) in specs.into_iter().enumerate() {
            if s.parent.is_some_and(|p| p >= i) {
                return Err(KinematicsError::ParentOrder(s.name));
            }
            let ok = s.joint.limits.len() == s.joint.kind.dof()
                && s.joint
                    .limits
                    .iter()
                    .all(|(l, u)| l.is_finite() && u.is_finite() && l <= u);
            if !ok {
                return Err(KinematicsError::Limits(s.name));
            }
            let mut chain = vec![i];
            if let Some(p) = s.parent {
                chain.extend(chains.get(p).into_iter().flatten().copied());
            }
            chains.push(chain);
            let d = s.joint.kind.dof();
            bodies.push(Body {
                name: s.name,
                parent: s.parent,
                joint: s.joint,
                offset: dof,
            });
            dof += d;
        }
        if dof > MAX_DOF {
            return Err(KinematicsError::TooManyCoordinates(dof));
        }
        Ok(Self {
            bodies,
            dof,
            chains,
            id: NEXT_TREE_ID.fetch_add(1, Ordering::Relaxed),
        })
    }

    /// This tree's identity (see the field).
    pub(super) fn id(&self) -> u64 {
        self.id
    }

    /// How many leading bodies, at most `at_most`, depend on the first `coordinates`
    /// configuration coordinates only: bodies come parent first and their coordinates in
    /// body order, so a body whose own coordinates end there has its ancestors' there too.
    pub(super) fn bodies_within(&self, coordinates: usize, at_most: usize) -> usize {
        self.bodies
            .iter()
            .take(at_most)
            .take_while(|b| b.offset + b.joint.kind.dof() <= coordinates)
            .count()
    }

    /// Number of configuration coordinates.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Number of bodies.
    pub fn body_count(&self) -> usize {
        self.bodies.len()
    }

    /// Name of body `i`.
    pub fn body_name(&self, i: usize) -> Option<&str> {
        self.bodies.get(i).map(|b| b.name.as_str())
    }

    /// Index of the body called `name`.
    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }

    /// Parent of body `i` (`None` for a root or an index out of range).
    pub fn parent(&self, i: usize) -> Option<usize> {
        self.bodies.get(i).and_then(|b| b.parent)
    }

    /// The joint of body `i`.
    pub fn joint(&self, i: usize) -> Option<&Joint> {
        self.bodies.get(i).map(|b| &b.joint)
    }

    /// The first configuration coordinate of body `i`'s joint.
    pub fn coordinate_offset(&self, i: usize) -> Option<usize> {
        self.bodies.get(i).map(|b| b.offset)
    }

    /// Lower and upper limits of every coordinate, in configuration order.
    pub fn limits(&self) -> (Vec<f64>, Vec<f64>) {
        let l = self.bodies.iter().flat_map(|b| b.joint.limits.iter());
        (l.clone().map(|x| x.0).collect(), l.map(|x| x.1).collect())
    }

    /// Forward kinematics: world poses of every body at `q`. Coordinates missing from a
    /// short `q` are taken as 0.
    pub fn forward(&self, q: &[f64]) -> Frames {
        let mut f = Frames::new();
        self.forward_into(q, self.bodies.len(), &mut f);
        f
    }

    /// Forward kinematics of the first `bodies` bodies (all when `bodies` is larger) into
    /// `frames`, replacing what it held: bodies come parent first, so these are exactly
    /// the poses of those bodies, bit for bit the same as [`forward`](Self::forward)'s, at
    /// the cost of their chain only. Writing into the caller's [`Frames`] instead of
    /// returning one saves copying it.
    #[inline]
    pub fn forward_into(&self, q: &[f64], bodies: usize, frames: &mut Frames) {
        frames.truncate(0);
        self.extend_into(q, bodies, frames);
    }

    /// Forward kinematics of the bodies from `frames.len()` up to the first `bodies` (none
    /// when it holds that many already), appended to `frames`, which must hold this tree's
    /// first bodies at `q` (their coordinates in `q`, at least): each body's pose is
    /// computed from its parent's alone, so the poses are bit for bit
    /// [`forward_into`](Self::forward_into)'s.
    #[inline]
    pub(super) fn extend_into(&self, q: &[f64], bodies: usize, frames: &mut Frames) {
        let start = frames.body.len().min(frames.joint.len());
        frames.truncate(start);
        // `new` caps the bodies at MAX_BODIES, so the pushes always fit.
        for b in self.bodies.iter().take(bodies.min(MAX_BODIES)).skip(start) {
            let parent = b
                .parent
                .and_then(|p| frames.body.get(p).copied())
                .unwrap_or(Pose::IDENTITY);
            let jf = parent.compose(&b.joint.origin);
            frames.joint.push(jf);
            frames
                .body
                .push(jf.compose(&b.joint.kind.motion_at(q, b.offset)));
        }
    }

    /// Writes the Jacobian of the world point `p` (rigidly attached to body `body`) into the
    /// rows `jx` (d p_x / d q) and `jy` (d p_y / d q), each of length `dof()`; columns of
    /// joints not on the body's chain are zero.
    pub fn point_jacobian(
        &self,
        frames: &Frames,
        body: usize,
        p: Vec2,
        jx: &mut [f64],
        jy: &mut [f64],
    ) {
        jx.iter_mut().for_each(|x| *x = 0.0);
        jy.iter_mut().for_each(|x| *x = 0.0);
        let Some(chain) = self.chains.get(body) else {
            return;
        };
        for &k in chain {
            let b = &self.bodies[k];
            let o = frames.body(k).origin();
            let jf = frames.joint(k);
            let col = b.offset;
            let mut set = |c: usize, v: Vec2| {
                if let (Some(x), Some(y)) = (jx.get_mut(c), jy.get_mut(c)) {
                    *x = v[0];
                    *y = v[1];
                }
            };
            let perp = [-(p[1] - o[1]), p[0] - o[0]];
            match b.joint.kind {
                JointKind::Fixed => {}
                JointKind::Revolute => set(col, perp),
                JointKind::Prismatic { axis } => set(col, jf.rotate(axis)),
                JointKind::Planar => {
                    set(col, jf.rotate([1.0, 0.0]));
                    set(col + 1, jf.rotate([0.0, 1.0]));
                    set(col + 2, perp);
                }
            }
        }
    }

    /// Writes the gradient of body `body`'s world angle into `out` (length `dof()`).
    pub fn angle_jacobian(&self, body: usize, out: &mut [f64]) {
        out.iter_mut().for_each(|x| *x = 0.0);
        let Some(chain) = self.chains.get(body) else {
            return;
        };
        for &k in chain {
            let b = &self.bodies[k];
            let col = match b.joint.kind {
                JointKind::Revolute => b.offset,
                JointKind::Planar => b.offset + 2,
                _ => continue,
            };
            if let Some(x) = out.get_mut(col) {
                *x = 1.0;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn lim(n: usize) -> Vec<(f64, f64)> {
        vec![(-3.0, 3.0); n]
    }

    /// base (planar) -> link (revolute at (0.1, 0)) -> slider (prismatic along x at 0.4).
    fn tree() -> KinematicTree {
        KinematicTree::new(vec![
            BodySpec {
                name: "base".into(),
                parent: None,
                joint: Joint {
                    kind: JointKind::Planar,
                    origin: Pose::IDENTITY,
                    limits: lim(3),
                },
            },
            BodySpec {
                name: "link".into(),
                parent: Some(0),
                joint: Joint {
                    kind: JointKind::Revolute,
                    origin: Pose::new(0.1, 0.0, 0.0),
                    limits: lim(1),
                },
            },
            BodySpec {
                name: "slider".into(),
                parent: Some(1),
                joint: Joint {
                    kind: JointKind::Prismatic { axis: [1.0, 0.0] },
                    origin: Pose::new(0.4, 0.0, 0.3),
                    limits: lim(1),
                },
            },
        ])
        .unwrap()
    }

    #[test]
    fn forward_matches_hand_computation() {
        let t = tree();
        assert_eq!(t.dof(), 5);
        let q = [1.0, 2.0, 0.5, -0.7, 0.2];
        let f = t.forward(&q);
        // Base at (1, 2) angle 0.5; link joint at base + R(0.5)(0.1, 0).
        let (s, c) = 0.5f64.sin_cos();
        let lx = 1.0 + 0.1 * c;
        let ly = 2.0 + 0.1 * s;
        let l = f.body(1);
        assert!((l.x - lx).abs() < 1e-12 && (l.y - ly).abs() < 1e-12);
        assert!((l.angle - (0.5 - 0.7)).abs() < 1e-12);
        // Slider: link frame + R(-0.2)(0.4, 0) then along R(-0.2 + 0.3) x by 0.2.
        let a1: f64 = 0.5 - 0.7;
        let a2 = a1 + 0.3;
        let sx = lx + 0.4 * a1.cos() + 0.2 * a2.cos();
        let sy = ly + 0.4 * a1.sin() + 0.2 * a2.sin();
        let sl = f.body(2);
        assert!((sl.x - sx).abs() < 1e-12 && (sl.y - sy).abs() < 1e-12);
        assert!((sl.angle - a2).abs() < 1e-12);
    }

    #[test]
    fn jacobians_match_finite_differences() {
        let t = tree();
        let n = t.dof();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let local = [0.15, -0.05];
        let point = |q: &[f64], b: usize| t.forward(q).body(b).transform_point(local);
        for _ in 0..50 {
            let q: Vec<f64> = (0..n).map(|_| rng.random_range(-2.0..2.0)).collect();
            for b in 0..3 {
                let f = t.forward(&q);
                let p = f.body(b).transform_point(local);
                let mut jx = vec![0.0; n];
                let mut jy = vec![0.0; n];
                let mut ja = vec![0.0; n];
                t.point_jacobian(&f, b, p, &mut jx, &mut jy);
                t.angle_jacobian(b, &mut ja);
                for j in 0..n {
                    let h = 1e-6;
                    let mut qp = q.clone();
                    let mut qm = q.clone();
                    qp[j] += h;
                    qm[j] -= h;
                    let (pp, pm) = (point(&qp, b), point(&qm, b));
                    let da =
                        (t.forward(&qp).body(b).angle - t.forward(&qm).body(b).angle) / (2.0 * h);
                    assert!((jx[j] - (pp[0] - pm[0]) / (2.0 * h)).abs() < 1e-6);
                    assert!((jy[j] - (pp[1] - pm[1]) / (2.0 * h)).abs() < 1e-6);
                    assert!((ja[j] - da).abs() < 1e-6);
                }
            }
        }
    }

    #[test]
    fn rejects_bad_trees() {
        let bad_parent = BodySpec {
            name: "x".into(),
            parent: Some(0),
            joint: Joint {
                kind: JointKind::Fixed,
                origin: Pose::IDENTITY,
                limits: vec![],
            },
        };
        assert!(matches!(
            KinematicTree::new(vec![bad_parent]),
            Err(KinematicsError::ParentOrder(_))
        ));
        let bad_limits = BodySpec {
            name: "y".into(),
            parent: None,
            joint: Joint {
                kind: JointKind::Revolute,
                origin: Pose::IDENTITY,
                limits: vec![(1.0, 0.0)],
            },
        };
        assert!(matches!(
            KinematicTree::new(vec![bad_limits]),
            Err(KinematicsError::Limits(_))
        ));
    }
}
