//! Collision checking of a [`Robot`] among static obstacles: the obstacles' boxes as the
//! broad phase (scanned, or a parry3d BVH for many obstacles: [`broad`]), box and bounding
//! sphere pre-checks, then the narrow phase (f64 segment distance for sphere and capsule
//! pairs, parry3d for the rest); self-collision between
//! bodies (links joined by fixed joints form one body) that are neither joined by one joint
//! (a floating joint joins nothing) nor listed as disabled, as an SRDF does. A check runs
//! under a [`ContactRule`]: the strict one (`is_valid`), or a mode's, which exempts some
//! pairs and lets others touch within a tolerance ([`rule`]).

mod broad;
mod narrow;
mod rule;
mod solid;

use crate::families::Rectangle;
use crate::kinematics::{Frames, KinematicsError, Offset, with_memo};
use crate::math::{Transform, Vec3, add, sub};
use crate::robot::{Geometry, JointKind, Robot};
use broad::BroadPhase;
pub use narrow::segment_distance;
use narrow::{Solid, deeper, intersects};
pub use rule::{ContactRule, ContactSpec};
use solid::Placed;
use std::cell::RefCell;

/// A static obstacle.
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    /// A name, for reports.
    pub name: String,
    /// Its pose in the world.
    pub pose: Transform,
    /// Its geometry.
    pub geometry: Geometry,
}

/// Why a [`Collider`] could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CollisionError {
    /// A disabled pair names a link the robot does not have.
    #[error("disabled collision pair ({a}, {b}): the robot has no link \"{missing}\"")]
    UnknownLink {
        /// First link of the pair.
        a: String,
        /// Second link.
        b: String,
        /// The name not found.
        missing: String,
    },
    /// An obstacle's pose or size is not finite, or a size is not positive.
    #[error("obstacle \"{name}\": {message}")]
    BadObstacle {
        /// The obstacle.
        name: String,
        /// What is wrong.
        message: String,
    },
    /// A contact rule names a link or an obstacle the collider does not have.
    #[error("contact rule: no {what} with index {index}")]
    UnknownIndex {
        /// "link" or "obstacle".
        what: &'static str,
        /// The index given.
        index: usize,
    },
    /// A contact rule's tolerance is negative or not finite.
    #[error("contact rule: the tolerance must be finite and >= 0, got {0}")]
    BadTolerance(f64),
}

/// A link's shape close to an obstacle without touching it, found by
/// [`Collider::near_misses`].
#[derive(Debug, Clone, PartialEq)]
pub struct NearMiss {
    /// The link's name.
    pub link: String,
    /// The obstacle's name.
    pub obstacle: String,
    /// Their distance (metres, > 0).
    pub distance: f64,
}

/// One contact found by [`Collider::collisions`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Contact {
    /// A link touches an obstacle.
    Obstacle {
        /// The link's name.
        link: String,
        /// The obstacle's name.
        obstacle: String,
    },
    /// Two links touch.
    SelfCollision {
        /// One link.
        a: String,
        /// The other.
        b: String,
    },
}

/// A robot shape: its link and its pose in the link frame.
#[derive(Debug, Clone, Copy)]
struct RobotShape {
    link: usize,
    origin: Offset,
    solid: Solid,
}

impl RobotShape {
    /// The shape placed by its link's world pose among `frames`.
    #[inline]
    fn place(&self, frames: &[Transform]) -> Placed {
        Placed::new(&self.solid.geometry, self.origin.after(&frames[self.link]))
    }
}

/// Per-check buffers (placed robot shapes; the link frames come from the per-thread
/// kinematics memo); one per thread is kept by [`Collider::is_valid`], or pass your own to
/// [`Collider::is_valid_in`].
#[derive(Debug, Clone, Default)]
pub struct CollisionWorkspace {
    placed: Vec<Placed>,
}

thread_local! {
    static WORKSPACE: RefCell<CollisionWorkspace> = RefCell::new(CollisionWorkspace::default());
}

/// The collision checker of one robot among fixed obstacles. Immutable and `Sync`:
/// [`is_valid`](Collider::is_valid) takes `&self`, so it fits
/// `single_mode_planner::StateValidity` as a closure.
#[derive(Debug, Clone)]
pub struct Collider {
    robot: Robot,
    shapes: Vec<RobotShape>,
    /// Each shape's body (the root link of its rigid group).
    bodies: Vec<u32>,
    /// Pairs of robot shapes checked against each other.
    self_pairs: Vec<(u32, u32)>,
    /// The self pairs' indices by their bodies' pair (smaller first): sorted.
    by_bodies: Vec<((u32, u32), u32)>,
    /// The rule checking every self pair, nothing touching.
    strict: ContactRule,
    obstacles: Vec<(Obstacle, Solid, Placed)>,
    broad: BroadPhase,
}

impl Collider {
    /// A checker for `robot` among `obstacles`; `disabled` lists link pairs never checked
    /// against each other (besides bodies joined by one joint other than a floating one,
    /// which never are).
    pub fn new(
        robot: Robot,
        obstacles: Vec<Obstacle>,
        disabled: &[(&str, &str)],
    ) -> Result<Collider, CollisionError> {
        let disabled = disabled_bodies(&robot, disabled)?;
        let shapes: Vec<RobotShape> = robot
            .links()
            .iter()
            .enumerate()
            .flat_map(|(link, l)| {
                l.collision.iter().map(move |c| RobotShape {
                    link,
                    origin: Offset::new(c.origin),
                    solid: Solid::new(c.geometry),
                })
            })
            .collect();
        let self_pairs = self_pairs(&robot, &shapes, &disabled);
        let bodies: Vec<u32> = shapes
            .iter()
            .map(|s| robot.rigid_root(s.link) as u32)
            .collect();
        let mut by_bodies: Vec<((u32, u32), u32)> = self_pairs
            .iter()
            .enumerate()
            .map(|(k, &(i, j))| {
                let (x, y) = (bodies[i as usize], bodies[j as usize]);
                ((x.min(y), x.max(y)), k as u32)
            })
            .collect();
        by_bodies.sort_unstable();
        let strict = ContactRule::strict((shapes.len(), obstacles.len(), self_pairs.len()));
        let obstacles = obstacles
            .into_iter()
            .map(|o| {
                check_obstacle(&o)?;
                let placed = Placed::new(&o.geometry, o.pose);
                let solid = Solid::new(o.geometry);
                Ok((o, solid, placed))
            })
            .collect::<Result<Vec<_>, CollisionError>>()?;
        let placed: Vec<Placed> = obstacles.iter().map(|(_, _, p)| *p).collect();
        let broad = BroadPhase::new(&placed);
        Ok(Collider {
            robot,
            shapes,
            bodies,
            self_pairs,
            by_bodies,
            strict,
            obstacles,
            broad,
        })
    }

    /// The robot.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// The obstacles.
    pub fn obstacles(&self) -> impl Iterator<Item = &Obstacle> {
        self.obstacles.iter().map(|(o, _, _)| o)
    }

    /// How many pairs of robot shapes are checked for self-collision.
    pub fn self_pair_count(&self) -> usize {
        self.self_pairs.len()
    }

    /// The strict rule: the self pairs checked, nothing may touch (the rule of
    /// [`is_valid`](Collider::is_valid)).
    pub fn strict_rule(&self) -> &ContactRule {
        &self.strict
    }

    /// The rule of a mode: the strict rule's self pairs minus `spec.exempt`, those of them
    /// between `spec.touching` links allowed to touch, and the shapes of
    /// `spec.touching_obstacles` links allowed to touch those obstacles, each pair
    /// overlapping at most `spec.tolerance`. A link stands for its body (the links joined to
    /// it by fixed joints).
    ///
    /// # Errors
    /// [`CollisionError::UnknownIndex`] for a link or obstacle index out of range,
    /// [`CollisionError::BadTolerance`] for a negative or non-finite tolerance.
    pub fn contact_rule(&self, spec: &ContactSpec<'_>) -> Result<ContactRule, CollisionError> {
        if !(spec.tolerance >= 0.0 && spec.tolerance.is_finite()) {
            return Err(CollisionError::BadTolerance(spec.tolerance));
        }
        let links = self.robot.links().len();
        let body = |l: usize| {
            if l < links {
                Ok(self.robot.rigid_root(l) as u32)
            } else {
                Err(CollisionError::UnknownIndex {
                    what: "link",
                    index: l,
                })
            }
        };
        // The self pairs between the bodies of each link pair given, by index.
        let pairs_of = |pairs: &[(usize, usize)]| -> Result<Vec<u32>, CollisionError> {
            let mut out = Vec::new();
            for &(a, b) in pairs {
                let (x, y) = (body(a)?, body(b)?);
                let key = (x.min(y), x.max(y));
                let from = self.by_bodies.partition_point(|e| e.0 < key);
                let run = self.by_bodies[from..].iter().take_while(|e| e.0 == key);
                out.extend(run.map(|e| e.1));
            }
            out.sort_unstable();
            out.dedup();
            Ok(out)
        };
        let exempt = pairs_of(spec.exempt)?;
        let touching: Vec<u32> = pairs_of(spec.touching)?
            .into_iter()
            .filter(|k| exempt.binary_search(k).is_err())
            .collect();
        let mut skip: Vec<u32> = exempt.iter().chain(&touching).copied().collect();
        skip.sort_unstable();
        let touching = touching
            .iter()
            .map(|&k| self.self_pairs[k as usize])
            .collect();
        let mut touching_obstacles = Vec::with_capacity(spec.touching_obstacles.len());
        for &(link, obstacle) in spec.touching_obstacles {
            let b = body(link)?;
            if obstacle >= self.obstacles.len() {
                return Err(CollisionError::UnknownIndex {
                    what: "obstacle",
                    index: obstacle,
                });
            }
            touching_obstacles.push((b, obstacle as u32));
        }
        touching_obstacles.sort_unstable();
        touching_obstacles.dedup();
        Ok(ContactRule {
            skip,
            touching,
            touching_obstacles,
            tolerance: spec.tolerance,
            sizes: self.strict.sizes,
        })
    }

    /// The obstacles within `tolerance` of `rectangle` (the supports of a surface), by
    /// index.
    pub fn obstacles_near_rectangle(&self, rectangle: &Rectangle, tolerance: f64) -> Vec<usize> {
        let origin = rectangle.corner;
        let p = |v: Vec3| {
            let v = sub(v, origin);
            parry3d::math::Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32)
        };
        let (a, b) = (rectangle.corner, add(rectangle.corner, rectangle.edge1));
        let (c, d) = (
            add(b, rectangle.edge2),
            add(rectangle.corner, rectangle.edge2),
        );
        let halves = [
            parry3d::shape::Triangle::new(p(a), p(b), p(c)),
            parry3d::shape::Triangle::new(p(a), p(c), p(d)),
        ];
        let pose = parry3d::math::Pose::IDENTITY;
        (0..self.obstacles.len())
            .filter(|&o| {
                let (_, solid, placed) = &self.obstacles[o];
                let at = placed.parry_pose(&solid.geometry, origin);
                halves.iter().any(|t| {
                    parry3d::query::distance(&pose, t, &at, solid.parry.as_shape())
                        .is_ok_and(|d| f64::from(d.distance) <= tolerance)
                })
            })
            .collect()
    }

    /// The box (min, max) holding every obstacle (`None` without obstacles).
    pub fn obstacle_bounds(&self) -> Option<(Vec3, Vec3)> {
        self.obstacles
            .iter()
            .map(|(_, _, p)| (p.min, p.max))
            .reduce(|(a0, a1), (b0, b1)| {
                (
                    std::array::from_fn(|i| a0[i].min(b0[i])),
                    std::array::from_fn(|i| a1[i].max(b1[i])),
                )
            })
    }

    /// Whether `q` is collision free (no link touches an obstacle or a link it is checked
    /// against). A configuration of the wrong length or with a non-finite coordinate is
    /// invalid. Joint limits are the configuration box's business, not checked here.
    pub fn is_valid(&self, q: &[f64]) -> bool {
        self.is_valid_with(q, &self.strict)
    }

    /// Whether `q` is collision free under `rule` (a mode's, from
    /// [`contact_rule`](Collider::contact_rule)): no shape touches an obstacle it may not
    /// touch or overlaps one it may touch by more than the rule's tolerance, and likewise
    /// for the rule's pairs of shapes. Invalid under a rule made for another collider
    /// (other shape or obstacle counts).
    pub fn is_valid_with(&self, q: &[f64], rule: &ContactRule) -> bool {
        WORKSPACE.with(|w| match w.try_borrow_mut() {
            Ok(mut w) => self.check(q, rule, &mut w),
            // Only reachable if a check re-entered itself; use fresh buffers then.
            Err(_) => self.check(q, rule, &mut CollisionWorkspace::default()),
        })
    }

    /// [`is_valid`](Collider::is_valid) with caller-owned buffers.
    pub fn is_valid_in(&self, q: &[f64], w: &mut CollisionWorkspace) -> bool {
        self.check(q, &self.strict, w)
    }

    fn check(&self, q: &[f64], rule: &ContactRule, w: &mut CollisionWorkspace) -> bool {
        if q.len() != self.robot.dof()
            || q.iter().any(|v| !v.is_finite())
            || rule.sizes != self.strict.sizes
        {
            return false;
        }
        self.place(q, w);
        !self.hits_obstacle(&w.placed, rule) && !self.hits_itself(&w.placed, rule)
    }

    /// Every contact at `q` under the strict rule ([`collisions_with`](Self::collisions_with)).
    pub fn collisions(&self, q: &[f64]) -> Result<Vec<Contact>, KinematicsError> {
        self.collisions_with(q, &self.strict)
    }

    /// Every contact at `q` that is a collision under `rule`, found by testing all pairs
    /// without the broad phase (for reports and as the reference of the fast check). A
    /// rule made for another collider reports nothing.
    pub fn collisions_with(
        &self,
        q: &[f64],
        rule: &ContactRule,
    ) -> Result<Vec<Contact>, KinematicsError> {
        if rule.sizes != self.strict.sizes {
            return Ok(Vec::new());
        }
        let placed = self.placed_at(q)?;
        let name = |s: &RobotShape| self.robot.links()[s.link].name.clone();
        let mut out = Vec::new();
        for ((s, p), &body) in self.shapes.iter().zip(&placed).zip(&self.bodies) {
            for (k, (o, solid, po)) in self.obstacles.iter().enumerate() {
                if obstacle_hit(rule, body, &s.solid, p, k, solid, po) {
                    out.push(Contact::Obstacle {
                        link: name(s),
                        obstacle: o.name.clone(),
                    });
                }
            }
        }
        let strict = rule
            .strict_runs(&self.self_pairs)
            .flatten()
            .map(|p| (p, None));
        let touching = rule.touching.iter().map(|p| (p, Some(rule.tolerance)));
        for (&(i, j), tolerance) in strict.chain(touching) {
            let (i, j) = (i as usize, j as usize);
            if self.pair_hit(&placed, i, j, tolerance) {
                out.push(Contact::SelfCollision {
                    a: name(&self.shapes[i]),
                    b: name(&self.shapes[j]),
                });
            }
        }
        out.dedup();
        Ok(out)
    }

    /// Forward kinematics and every robot shape placed in the world, into `w`.
    /// Every (link, obstacle, distance) at `q` where a link's shape is closer than `within`
    /// to an obstacle it may not touch under `rule`, without touching it: a configuration
    /// that is valid, but only just (the start's preflight warning). All pairs are
    /// measured, without the broad phase. A rule made for another collider reports nothing.
    pub fn near_misses(
        &self,
        q: &[f64],
        rule: &ContactRule,
        within: f64,
    ) -> Result<Vec<NearMiss>, KinematicsError> {
        if rule.sizes != self.strict.sizes {
            return Ok(Vec::new());
        }
        let placed = self.placed_at(q)?;
        let mut out = Vec::new();
        for ((s, p), &body) in self.shapes.iter().zip(&placed).zip(&self.bodies) {
            for (k, (o, solid, po)) in self.obstacles.iter().enumerate() {
                if rule.may_touch(body, k) || intersects(&s.solid, p, solid, po) {
                    continue;
                }
                match narrow::distance(&s.solid, p, solid, po) {
                    Some(distance) if distance < within => out.push(NearMiss {
                        link: self.robot.links()[s.link].name.clone(),
                        obstacle: o.name.clone(),
                        distance,
                    }),
                    _ => {}
                }
            }
        }
        Ok(out)
    }

    /// The robot's shapes placed at `q` (for reports: allocates).
    fn placed_at(&self, q: &[f64]) -> Result<Vec<Placed>, KinematicsError> {
        let mut frames = Frames::new(&self.robot);
        self.robot.forward_kinematics(q, &mut frames)?;
        Ok(self
            .shapes
            .iter()
            .map(|s| s.place(frames.poses()))
            .collect())
    }

    /// Places the shapes at `q`, with the frames from the per-thread kinematics memo (the
    /// projection that produced `q` has usually just computed them).
    fn place(&self, q: &[f64], w: &mut CollisionWorkspace) {
        w.placed.resize(self.shapes.len(), Placed::EMPTY);
        with_memo(|memo| {
            let frames = memo.frames(&self.robot, q).poses();
            for (s, p) in self.shapes.iter().zip(w.placed.iter_mut()) {
                *p = s.place(frames);
            }
        });
    }

    fn hits_obstacle(&self, placed: &[Placed], rule: &ContactRule) -> bool {
        if self.broad.is_empty() {
            return false;
        }
        let shapes = self.shapes.iter().zip(placed).zip(&self.bodies);
        shapes.into_iter().any(|((s, p), &body)| {
            self.broad.any_overlap(p, |o| {
                let (_, solid, po) = &self.obstacles[o];
                obstacle_hit(rule, body, &s.solid, p, o, solid, po)
            })
        })
    }

    fn hits_itself(&self, placed: &[Placed], rule: &ContactRule) -> bool {
        // The strict pairs in a loop of their own, as before rules: the hot path of every
        // check; the touching pairs (few, often none) after.
        let touch = |&(i, j): &(u32, u32)| {
            let (i, j) = (i as usize, j as usize);
            placed[i].boxes_overlap(&placed[j]) && self.pair_hit(placed, i, j, None)
        };
        let strict = if rule.skip.is_empty() {
            self.self_pairs.iter().any(touch)
        } else {
            rule.strict_runs(&self.self_pairs)
                .any(|run| run.iter().any(touch))
        };
        strict
            || rule.touching.iter().any(|&(i, j)| {
                let (i, j) = (i as usize, j as usize);
                placed[i].boxes_overlap(&placed[j])
                    && self.pair_hit(placed, i, j, Some(rule.tolerance))
            })
    }

    /// Whether shapes `i` and `j` at `placed` collide: they intersect, and (for a pair
    /// that may touch, `tolerance` given) overlap by more than the tolerance.
    #[inline]
    fn pair_hit(&self, placed: &[Placed], i: usize, j: usize, tolerance: Option<f64>) -> bool {
        let (a, b) = (&self.shapes[i].solid, &self.shapes[j].solid);
        intersects(a, &placed[i], b, &placed[j])
            && tolerance.is_none_or(|t| deeper(a, &placed[i], b, &placed[j], t))
    }
}

/// Whether a robot shape of body `body` (`s` at `p`) collides with obstacle `o` (`solid`
/// at `po`) under `rule`: they intersect, and the rule does not let them touch or they
/// overlap by more than its tolerance.
#[inline]
fn obstacle_hit(
    rule: &ContactRule,
    body: u32,
    s: &Solid,
    p: &Placed,
    o: usize,
    solid: &Solid,
    po: &Placed,
) -> bool {
    intersects(s, p, solid, po)
        && (!rule.may_touch(body, o) || deeper(s, p, solid, po, rule.tolerance))
}

/// The disabled pairs as pairs of bodies (rigid roots), smaller first.
fn disabled_bodies(
    robot: &Robot,
    disabled: &[(&str, &str)],
) -> Result<Vec<(usize, usize)>, CollisionError> {
    disabled
        .iter()
        .map(|&(a, b)| {
            let find = |name: &str| {
                robot
                    .link_index(name)
                    .map(|l| robot.rigid_root(l))
                    .ok_or_else(|| CollisionError::UnknownLink {
                        a: a.to_string(),
                        b: b.to_string(),
                        missing: name.to_string(),
                    })
            };
            let (x, y) = (find(a)?, find(b)?);
            Ok((x.min(y), x.max(y)))
        })
        .collect()
}

/// Pairs of shapes on different bodies that are not joined by one moving, non-floating
/// joint nor disabled.
/// Each shape's body and its parent body are found once (a walk up the fixed joints), so
/// the pairs cost O(shapes^2), not O(shapes^2 x depth): a chain of 1000 fixed links made
/// this take seconds (issue 18).
fn self_pairs(
    robot: &Robot,
    shapes: &[RobotShape],
    disabled: &[(usize, usize)],
) -> Vec<(u32, u32)> {
    // A floating joint joins nothing physically (a free base, a movable object), so its
    // child is checked against its parent's body too.
    let parent_body = |b: usize| {
        robot.links()[b]
            .parent_joint
            .filter(|&j| robot.joints()[j].kind != JointKind::Floating)
            .map(|j| robot.rigid_root(robot.joints()[j].parent))
    };
    let bodies: Vec<(usize, Option<usize>)> = shapes
        .iter()
        .map(|s| {
            let body = robot.rigid_root(s.link);
            (body, parent_body(body))
        })
        .collect();
    let mut pairs = Vec::new();
    for (i, &(x, x_parent)) in bodies.iter().enumerate() {
        for (j, &(y, y_parent)) in bodies.iter().enumerate().skip(i + 1) {
            let joined = x == y || x_parent == Some(y) || y_parent == Some(x);
            if !joined && !disabled.contains(&(x.min(y), x.max(y))) {
                pairs.push((i as u32, j as u32));
            }
        }
    }
    pairs
}

/// An obstacle's pose is finite and its sizes positive and finite.
fn check_obstacle(o: &Obstacle) -> Result<(), CollisionError> {
    let bad = |message: &str| CollisionError::BadObstacle {
        name: o.name.clone(),
        message: message.to_string(),
    };
    let pose_finite = o.pose.translation.iter().all(|v| v.is_finite())
        && o.pose.rotation.0.iter().flatten().all(|v| v.is_finite());
    if !pose_finite {
        return Err(bad("its pose is not finite"));
    }
    let sizes: Vec<f64> = match o.geometry {
        Geometry::Box { half_extents } => half_extents.to_vec(),
        Geometry::Cylinder {
            radius,
            half_length,
        } => vec![radius, half_length],
        Geometry::Sphere { radius } => vec![radius],
        Geometry::Capsule {
            radius,
            half_length,
        } => {
            if half_length.is_nan() || half_length < 0.0 || half_length.is_infinite() {
                return Err(bad("its half length must not be negative"));
            }
            vec![radius]
        }
    };
    if sizes.iter().all(|v| v.is_finite() && *v > 0.0) {
        Ok(())
    } else {
        Err(bad("its sizes must be positive and finite"))
    }
}
