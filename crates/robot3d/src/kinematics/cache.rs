//! A memo of the last kinematics evaluated: the link frames of one configuration of one
//! robot and the point Jacobians asked of it. A leaf of a 3-D scene stacks several rows
//! over the same robot (a family's rows, its co-parameter map, another family's rows at a
//! transition), and a Newton step asks each for its values and then for its Jacobian at
//! the same configuration; with the memo forward kinematics runs once per configuration
//! instead of once per row block and call. The key is the robot's [`Instance`] and the
//! bits of the configuration, so a hit returns exactly what a fresh evaluation would.

use super::fk::Frames;
use crate::math::Vec3;
use crate::robot::Robot;
use std::cell::RefCell;
use std::sync::atomic::{AtomicU64, Ordering};

thread_local! {
    /// The per-thread memo: the families of a leaf and the collision checker share it, so
    /// the frames of a configuration are computed once for all of its rows and its check.
    static MEMO: RefCell<KinematicsCache> = RefCell::new(KinematicsCache::default());
}

/// Runs `f` with this thread's memo (a fresh one if `f` re-entered it).
pub(crate) fn with_memo<T>(f: impl FnOnce(&mut KinematicsCache) -> T) -> T {
    MEMO.with(|cell| match cell.try_borrow_mut() {
        Ok(mut memo) => f(&mut memo),
        Err(_) => f(&mut KinematicsCache::default()),
    })
}

/// Which built robot a value is: fresh for every robot built or rebased, shared by its
/// clones (which are the same robot). It is no part of a robot's value, so any two
/// instances compare equal.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Instance(u64);

impl Instance {
    /// An instance no robot had before.
    pub(crate) fn fresh() -> Instance {
        static NEXT: AtomicU64 = AtomicU64::new(0);
        Instance(NEXT.fetch_add(1, Ordering::Relaxed))
    }
}

impl PartialEq for Instance {
    fn eq(&self, _: &Instance) -> bool {
        true
    }
}

/// One memoised point Jacobian: the link, the point's bits, and its (position,
/// orientation) blocks, each 3 x dof.
#[derive(Debug, Default)]
struct Entry {
    link: usize,
    point: [u64; 3],
    position: Vec<f64>,
    orientation: Vec<f64>,
}

/// The memo (see the module doc). It allocates only when it meets a larger robot or more
/// points per configuration than before.
#[derive(Debug, Default)]
pub(crate) struct KinematicsCache {
    frames: Option<Frames>,
    /// The robot and configuration `frames` holds, if it holds any.
    key: Option<u64>,
    q: Vec<u64>,
    entries: Vec<Entry>,
    /// How many of `entries` hold Jacobians of the current key.
    used: usize,
}

impl KinematicsCache {
    /// The link frames of `robot` at `q`, computed unless they are the last ones asked.
    pub(crate) fn frames(&mut self, robot: &Robot, q: &[f64]) -> &Frames {
        let same = self.key == Some(robot.instance.0)
            && self.q.len() == q.len()
            && self.q.iter().zip(q).all(|(a, b)| *a == b.to_bits());
        if !same {
            let frames = match &mut self.frames {
                Some(fr) if fr.poses.len() == robot.links().len() => fr,
                slot => slot.insert(Frames::new(robot)),
            };
            robot.fk_into(q, &mut frames.poses);
            self.key = Some(robot.instance.0);
            self.q.clear();
            self.q.extend(q.iter().map(|v| v.to_bits()));
            self.used = 0;
        }
        self.frames.as_ref().expect("filled above")
    }

    /// The index of the memoised Jacobian of `point` on `link` at `q` (after
    /// [`KinematicsCache::frames`] of the same robot and `q`), computed unless asked
    /// before at this configuration; read it with [`KinematicsCache::jacobian`].
    pub(crate) fn point_jacobian(
        &mut self,
        robot: &Robot,
        q: &[f64],
        link: usize,
        point: Vec3,
    ) -> usize {
        let bits = point.map(f64::to_bits);
        let found = self.entries[..self.used]
            .iter()
            .position(|e| e.link == link && e.point == bits);
        if let Some(i) = found {
            return i;
        }
        if self.used == self.entries.len() {
            self.entries.push(Entry::default());
        }
        let i = self.used;
        self.used += 1;
        let n = 3 * robot.dof();
        let frames = self.frames.as_ref().expect("frames before Jacobians");
        let e = &mut self.entries[i];
        e.link = link;
        e.point = bits;
        e.position.resize(n, 0.0);
        e.orientation.resize(n, 0.0);
        // Lengths were set just above, so this fails only for a link out of range, which
        // the families' constructors refuse (the blocks are then zeros).
        if robot
            .point_jacobian(q, frames, link, point, &mut e.position, &mut e.orientation)
            .is_err()
        {
            e.position.fill(0.0);
            e.orientation.fill(0.0);
        }
        i
    }

    /// The frames last computed (after [`KinematicsCache::frames`]).
    pub(crate) fn last_frames(&self) -> &Frames {
        self.frames.as_ref().expect("frames computed first")
    }

    /// The (position, orientation) blocks of memoised Jacobian `i`.
    pub(crate) fn jacobian(&self, i: usize) -> (&[f64], &[f64]) {
        let e = &self.entries[i];
        (&e.position, &e.orientation)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shipped;

    #[test]
    fn a_hit_returns_what_a_fresh_evaluation_does() {
        let arm = shipped::load("arm7").unwrap().unwrap();
        let tcp = arm.link_index("tcp").unwrap();
        let mut cache = KinematicsCache::default();
        let (a, b) = ([0.1, -0.7, 0.2, -2.0, 0.3, 1.5, 0.7], [0.0; 7]);
        for q in [&a, &a, &b, &a] {
            let mut want = Frames::new(&arm);
            arm.forward_kinematics(q, &mut want).unwrap();
            assert_eq!(cache.frames(&arm, q), &want);
            let mut jac = super::super::PointJacobian::new(&arm);
            jac.compute(&arm, q, &want, tcp, [0.0, 0.0, 0.1]).unwrap();
            for _ in 0..2 {
                let i = cache.point_jacobian(&arm, q, tcp, [0.0, 0.0, 0.1]);
                assert_eq!(cache.jacobian(i), (&jac.position[..], &jac.orientation[..]));
            }
        }
    }

    #[test]
    fn another_robot_or_a_rebased_one_misses() {
        let arm = shipped::load("arm7").unwrap().unwrap();
        let moved = arm
            .clone()
            .with_base(crate::Transform::from_xyz_rpy([1.0, 0.0, 0.0], [0.0; 3]));
        let q = [0.0; 7];
        let mut cache = KinematicsCache::default();
        let at_arm = cache.frames(&arm, &q).clone();
        let at_moved = cache.frames(&moved, &q).clone();
        assert_ne!(at_arm, at_moved);
        assert_eq!(cache.frames(&arm.clone(), &q), &at_arm);
    }
}
