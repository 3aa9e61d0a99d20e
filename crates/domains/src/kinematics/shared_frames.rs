//! Forward kinematics shared between the evaluations of one configuration: a per-thread
//! copy of the last frames computed, keyed by the tree and the exact bits of `q`.
//!
//! A planner projects a configuration onto a leaf (the leaf constraint runs forward
//! kinematics of the bodies it depends on at every Newton iterate, the converged one
//! last) and then checks the converged configuration for collisions (forward kinematics of
//! every body, at the same `q`). [`KinematicTree::with_frames`] lets the second reuse the
//! first's poses: it keeps the leading bodies whose coordinates are bit for bit those of
//! the last call on this thread, for the same tree, and computes only the others. A pose
//! depends only on the coordinates of its body and its ancestors, which come before it, so
//! the frames are bit for bit those of [`KinematicTree::forward_into`]: planning results
//! and work counts do not change, only the time.

use super::tree::{Frames, KinematicTree, MAX_DOF};
use arrayvec::ArrayVec;
use std::cell::RefCell;

/// The last frames computed on this thread: of tree `tree` (0: none) at the configuration
/// `q` (compared bit for bit).
struct Last {
    tree: u64,
    q: ArrayVec<f64, MAX_DOF>,
    frames: Frames,
}

thread_local! {
    static LAST: RefCell<Last> = const {
        RefCell::new(Last {
            tree: 0,
            q: ArrayVec::new_const(),
            frames: Frames::new(),
        })
    };
}

impl Last {
    /// Makes `frames` hold (at least) the first `bodies` bodies of `tree` at `q`, keeping
    /// the bodies that do not depend on a coordinate that changed, and records `q`.
    fn update(&mut self, tree: &KinematicTree, q: &[f64], bodies: usize) {
        let keep = if self.tree == tree.id() && self.q.len() == q.len() {
            let same = self
                .q
                .iter()
                .zip(q)
                .take_while(|(a, b)| a.to_bits() == b.to_bits())
                .count();
            tree.bodies_within(same, self.frames.len())
        } else {
            0
        };
        // Bodies past `keep` were computed at other coordinates: drop them before `q`
        // becomes the key.
        self.frames.truncate(keep);
        tree.extend_into(q, bodies, &mut self.frames);
        self.q.clear();
        self.tree = match self.q.try_extend_from_slice(q) {
            Ok(()) => tree.id(),
            // Too long to key: never matched.
            Err(_) => 0,
        };
    }
}

impl KinematicTree {
    /// Calls `f` with the frames of (at least) the first `bodies` bodies at `q`, bit for
    /// bit [`forward_into`](Self::forward_into)'s, reusing the poses of the last call on
    /// this thread that do not depend on a coordinate that changed (see the module doc).
    /// The frames given to `f` may hold more bodies than asked for, all of them at `q`.
    /// Coordinates missing from a short `q` are taken as 0. A call from inside `f`
    /// computes its own frames.
    #[inline]
    pub fn with_frames<R>(&self, q: &[f64], bodies: usize, f: impl FnOnce(&Frames) -> R) -> R {
        LAST.with(|last| match last.try_borrow_mut() {
            Ok(mut last) => {
                last.update(self, q, bodies);
                f(&last.frames)
            }
            Err(_) => {
                let mut own = Frames::new();
                self.forward_into(q, bodies, &mut own);
                f(&own)
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::geometry::Pose;
    use crate::kinematics::{BodySpec, Frames, Joint, JointKind, KinematicTree};
    use proptest::prelude::*;

    /// A planar base with two arms of revolute links and a prismatic tip on the first,
    /// then a free object: 11 coordinates. `reach` scales the link lengths (two trees of
    /// the same shape and size, with different poses).
    fn tree(reach: f64) -> KinematicTree {
        let body = |name: &str, parent, kind: JointKind, origin| BodySpec {
            name: name.into(),
            parent,
            joint: Joint {
                kind,
                origin,
                limits: vec![(-4.0, 4.0); kind.dof()],
            },
        };
        let link = |x: f64| Pose::new(x * reach, 0.0, 0.0);
        KinematicTree::new(vec![
            body("base", None, JointKind::Planar, Pose::IDENTITY),
            body("a1", Some(0), JointKind::Revolute, link(0.1)),
            body("a2", Some(1), JointKind::Revolute, link(0.4)),
            body(
                "tip",
                Some(2),
                JointKind::Prismatic { axis: [1.0, 0.0] },
                link(0.4),
            ),
            body(
                "b1",
                Some(0),
                JointKind::Revolute,
                Pose::new(-0.1, 0.0, 3.1),
            ),
            body("b2", Some(4), JointKind::Revolute, link(0.4)),
            body("cap", Some(5), JointKind::Fixed, link(0.2)),
            body("obj", None, JointKind::Planar, Pose::new(1.0, 0.0, 0.2)),
        ])
        .unwrap()
    }

    fn bits(f: &Frames, bodies: usize) -> Vec<[u64; 10]> {
        (0..bodies)
            .map(|i| {
                let (b, j) = (f.body(i), f.joint(i));
                [
                    b.x, b.y, b.angle, b.cos, b.sin, j.x, j.y, j.angle, j.cos, j.sin,
                ]
                .map(f64::to_bits)
            })
            .collect()
    }

    /// One call of a sequence: which tree, how many bodies, and the configuration as the
    /// previous one with some coordinates redrawn (so that prefixes, suffixes and single
    /// coordinates of the last key repeat, and some calls repeat it exactly).
    #[derive(Debug, Clone)]
    struct Call {
        tree: usize,
        bodies: usize,
        changes: Vec<(usize, f64)>,
        negate_zero: bool,
    }

    fn call() -> impl Strategy<Value = Call> {
        (
            0..3usize,
            0..10usize,
            proptest::collection::vec((0..11usize, -3.0..3.0f64), 0..4),
            any::<bool>(),
        )
            .prop_map(|(tree, bodies, changes, negate_zero)| Call {
                tree,
                bodies,
                changes,
                negate_zero,
            })
    }

    proptest! {
        /// Whatever came before on the thread, the shared frames are bit for bit the
        /// uncached ones: a different tree (`b` has `a`'s shape, other link lengths), a
        /// changed coordinate or a zero of the other sign never reuses a stale pose; a
        /// clone of a tree (the same tree) may.
        #[test]
        fn shared_frames_equal_fresh_ones(calls in proptest::collection::vec(call(), 1..40)) {
            let a = tree(1.0);
            let b = tree(1.5);
            let trees = [a.clone(), b, a];
            let mut q = vec![0.0; 11];
            for c in calls {
                for &(i, x) in &c.changes {
                    q[i] = x;
                }
                if c.negate_zero {
                    q[3] = if q[3].to_bits() == 0 { -0.0 } else { 0.0 };
                }
                let t = &trees[c.tree];
                let mut fresh = Frames::new();
                t.forward_into(&q, c.bodies, &mut fresh);
                let n = fresh.len();
                let shared = t.with_frames(&q, c.bodies, |f| {
                    assert!(f.len() >= n);
                    // Every pose given, even past the ones asked for, is at `q`.
                    let mut all = Frames::new();
                    t.forward_into(&q, f.len(), &mut all);
                    assert_eq!(bits(f, f.len()), bits(&all, all.len()));
                    bits(f, n)
                });
                prop_assert_eq!(shared, bits(&fresh, n));
            }
        }
    }

    #[test]
    fn a_call_inside_computes_its_own_frames() {
        let t = tree(1.0);
        let q = [0.3, -0.2, 0.5, 1.0, -1.0, 0.2, 0.7, 0.1, 0.0, 2.0, -0.4];
        let outer = t.with_frames(&q, 8, |f| {
            let inner = t.with_frames(&q[..4], 2, |g| bits(g, 2));
            let mut fresh = Frames::new();
            t.forward_into(&q[..4], 2, &mut fresh);
            assert_eq!(inner, bits(&fresh, 2));
            bits(f, 8)
        });
        assert_eq!(outer, bits(&t.forward(&q), 8));
    }
}
