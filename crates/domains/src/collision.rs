//! Collision checking: robot (and object) shapes against static obstacles through a uniform
//! grid broad phase, and chosen pairs of robot shapes against each other, with an AABB
//! pre-check before every parry2d narrow-phase test.
//!
//! The grid makes the cost of a check grow with the obstacles *near* the robot, not with
//! their number. Its memory is linear in the obstacles: one covering more than
//! [`MAX_GRID_CELLS_PER_OBSTACLE`] cells is not listed in cells at all but on an
//! 'everywhere' list every check tests (10,000 overlapping obstacles used to list
//! themselves in up to 128 x 128 cells each: 1.2 GB). Everything a check needs is computed on the stack: no allocation, no
//! interior state, so one [`Collider`] serves many threads.

use crate::contact::{Touch, Toucher};
use crate::geometry::{Aabb, Pose, Vec2, segment_segment_distance};
use crate::kinematics::{Frames, KinematicTree};
use crate::shapes::{Collidable, Shape, segment_aabb};
use arrayvec::ArrayVec;
use parry2d::query::{contact, distance, intersection_test};
use parry2d::shape::Segment;

/// Most shapes (over all bodies) a robot may have.
pub const MAX_SHAPES: usize = 64;

/// Most grid cells one obstacle is listed in; a bigger one goes on the grid's 'everywhere'
/// list. So the grid holds at most 128 entries per obstacle (4 bytes each: 51 MB at the
/// loader's 100,000 obstacles), whatever their sizes and overlaps.
pub const MAX_GRID_CELLS_PER_OBSTACLE: usize = 128;

/// A shape attached to a body of the kinematic tree.
#[derive(Debug, Clone)]
pub struct BodyShape {
    /// Index of the body.
    pub body: usize,
    /// The shape in the body's frame.
    pub shape: Collidable,
}

#[derive(Debug, Clone)]
struct Obstacle {
    shape: Collidable,
    placed: Placed,
}

/// A uniform grid over the obstacles' bounding box; each cell lists the obstacles whose
/// boxes overlap it (compressed rows), except the obstacles covering more than
/// [`MAX_GRID_CELLS_PER_OBSTACLE`] cells, which are listed once, in `everywhere`.
#[derive(Debug, Clone)]
struct Grid {
    min: [f64; 2],
    inv_cell: f64,
    nx: usize,
    ny: usize,
    starts: Vec<u32>,
    items: Vec<u32>,
    everywhere: Vec<u32>,
    /// Per obstacle, the cell of its box's lower corner: the first cell of a query that
    /// lists it is the larger of this and the query's own (see [`Grid::any`]).
    first_cell: Vec<[u16; 2]>,
}

impl Grid {
    fn new(boxes: &[Aabb]) -> Self {
        let Some(first) = boxes.first() else {
            return Self {
                min: [0.0; 2],
                inv_cell: 1.0,
                nx: 0,
                ny: 0,
                starts: vec![0],
                items: vec![],
                everywhere: vec![],
                first_cell: vec![],
            };
        };
        let all = boxes.iter().fold(*first, |a, b| a.union(b));
        let w = (all.max[0] - all.min[0]).max(1e-9);
        let h = (all.max[1] - all.min[1]).max(1e-9);
        // About four cells per obstacle, at most 128 per side.
        let cell = (w * h / (4.0 * boxes.len() as f64))
            .sqrt()
            .max(w / 128.0)
            .max(h / 128.0);
        let nx = ((w / cell).ceil() as usize).clamp(1, 128);
        let ny = ((h / cell).ceil() as usize).clamp(1, 128);
        let mut g = Self {
            min: all.min,
            inv_cell: 1.0 / cell,
            nx,
            ny,
            starts: vec![],
            items: vec![],
            everywhere: vec![],
            first_cell: Vec::with_capacity(boxes.len()),
        };
        let mut cells: Vec<Vec<u32>> = vec![Vec::new(); nx * ny];
        for (i, b) in boxes.iter().enumerate() {
            let (x0, y0, x1, y1) = g.range(b);
            // Cells are at most 128 per side, so they fit.
            g.first_cell.push([x0 as u16, y0 as u16]);
            if (x1 - x0 + 1) * (y1 - y0 + 1) > MAX_GRID_CELLS_PER_OBSTACLE {
                g.everywhere.push(i as u32);
                continue;
            }
            for y in y0..=y1 {
                for x in x0..=x1 {
                    cells[y * nx + x].push(i as u32);
                }
            }
        }
        g.starts.push(0);
        for c in cells {
            g.items.extend(c);
            g.starts.push(g.items.len() as u32);
        }
        g
    }

    fn cell_of(&self, p: [f64; 2]) -> (usize, usize) {
        // Clamped at 0 first, so truncation is the floor: `as usize` truncates without a
        // libm call (floor() is one on the baseline x86-64 target, 4% of a cluttered
        // trial), and it saturates (NaN -> 0), so this never indexes out of range.
        let fx = (p[0] - self.min[0]) * self.inv_cell;
        let fy = (p[1] - self.min[1]) * self.inv_cell;
        let cx = (fx.max(0.0) as usize).min(self.nx.saturating_sub(1));
        let cy = (fy.max(0.0) as usize).min(self.ny.saturating_sub(1));
        (cx, cy)
    }

    fn range(&self, b: &Aabb) -> (usize, usize, usize, usize) {
        let (x0, y0) = self.cell_of(b.min);
        let (x1, y1) = self.cell_of(b.max);
        (x0, y0, x1, y1)
    }

    /// Calls `hit` for every obstacle whose box may overlap `q` (each at most once); returns
    /// true as soon as `hit` does.
    fn any(&self, q: &Aabb, boxes: &[Aabb], mut hit: impl FnMut(usize) -> bool) -> bool {
        if self.nx == 0 {
            return false;
        }
        for &o in &self.everywhere {
            let o = o as usize;
            if boxes.get(o).is_some_and(|b| b.overlaps(q)) && hit(o) {
                return true;
            }
        }
        let (x0, y0, x1, y1) = self.range(q);
        for y in y0..=y1 {
            for x in x0..=x1 {
                let c = y * self.nx + x;
                let (Some(&s), Some(&e)) = (self.starts.get(c), self.starts.get(c + 1)) else {
                    continue;
                };
                for &o in self.items.get(s as usize..e as usize).unwrap_or(&[]) {
                    let o = o as usize;
                    let (Some(b), Some(&[ox, oy])) = (boxes.get(o), self.first_cell.get(o)) else {
                        continue;
                    };
                    if !b.overlaps(q) {
                        continue;
                    }
                    // Test each pair once: in the cell holding the lower corner of the
                    // overlap, max(q.min, b.min). `cell_of` is monotone in each
                    // coordinate, so that cell is the larger of the two corners' cells.
                    if (x0.max(usize::from(ox)), y0.max(usize::from(oy))) != (x, y) {
                        continue;
                    }
                    if hit(o) {
                        return true;
                    }
                }
            }
        }
        false
    }
}

/// The collision checker of a scene: the robot's shapes and the static obstacles.
#[derive(Debug, Clone)]
pub struct Collider {
    shapes: Vec<BodyShape>,
    obstacles: Vec<Obstacle>,
    boxes: Vec<Aabb>,
    grid: Grid,
}

/// A shape placed in the world: its box, the frame it is placed at (its parry pose is
/// derived from it only for a pair parry tests) and for capsules and balls the world core
/// segment (a ball's is a point) so that those pairs skip parry.
#[derive(Debug, Clone, Copy)]
struct Placed {
    aabb: Aabb,
    frame: Pose,
    core: Option<([f64; 2], [f64; 2], f64)>,
}

impl Placed {
    /// Inlined so that the placement is written where it is kept (returned through
    /// memory, its copy stalled on the stores: 3% of a cluttered solve).
    #[inline(always)]
    fn new(shape: &Collidable, frame: &Pose) -> Self {
        let (aabb, core) = match *shape.spec() {
            // The box of a capsule or ball from its core, transformed once: the same
            // numbers as `Collidable::aabb`.
            Shape::Capsule { from, to, radius } => {
                let (a, b) = (frame.transform_point(from), frame.transform_point(to));
                (segment_aabb(a, b, radius), Some((a, b, radius)))
            }
            Shape::Ball { center, radius } => {
                let c = frame.transform_point(center);
                (Aabb::around(c, [radius, radius]), Some((c, c, radius)))
            }
            _ => (shape.aabb(frame), None),
        };
        Self {
            aabb,
            frame: *frame,
            core,
        }
    }

    /// The parry pose of `shape` placed here.
    fn pose(&self, shape: &Collidable) -> parry2d::math::Pose {
        shape.pose_in(&self.frame).to_parry()
    }
}

/// Whether two placed shapes intersect: capsules and balls by segment distance, anything
/// else by parry2d (an unsupported pair counts as a hit).
fn narrow(a: &Collidable, pa: &Placed, b: &Collidable, pb: &Placed) -> bool {
    if let (Some((a0, a1, ra)), Some((b0, b1, rb))) = (pa.core, pb.core) {
        return segment_segment_distance(a0, a1, b0, b1) <= ra + rb;
    }
    intersection_test(&pa.pose(a), a.shape(), &pb.pose(b), b.shape())
        .map_or(true, |r| r.intersecting)
}

/// Whether two placed shapes overlap by more than `tolerance` (penetration depth):
/// capsules and balls by segment distance, anything else by parry2d's contact (an
/// unsupported pair counts as deeper).
fn deeper(a: &Collidable, pa: &Placed, b: &Collidable, pb: &Placed, tolerance: f64) -> bool {
    if let (Some((a0, a1, ra)), Some((b0, b1, rb))) = (pa.core, pb.core) {
        return segment_segment_distance(a0, a1, b0, b1) < ra + rb - tolerance;
    }
    match contact(&pa.pose(a), a.shape(), &pb.pose(b), b.shape(), 0.0) {
        Ok(Some(c)) => -f64::from(c.dist) > tolerance,
        Ok(None) => false,
        Err(_) => true,
    }
}

/// The collision rule of one mode, by shape index (see [`crate::contact`]): the shape
/// pairs checked against each other strictly (touching is a collision), the pairs and the
/// (shape, obstacle) pairs that may touch, and by how much those may overlap. Every shape
/// is checked against every obstacle; only the listed ones may touch it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ModeContacts {
    /// Shape pairs that collide when they touch.
    pub pairs: Vec<(u16, u16)>,
    /// Shape pairs that may touch, overlapping at most `tolerance`.
    pub touching: Vec<(u16, u16)>,
    /// (shape, obstacle) pairs that may touch, overlapping at most `tolerance`; sorted.
    pub touching_obstacles: Vec<(u16, u32)>,
    /// The deepest overlap allowed to a touching pair (scene length units).
    pub tolerance: f64,
}

impl ModeContacts {
    /// The strict rule: `pairs` are checked, nothing may touch.
    pub fn strict(pairs: Vec<(u16, u16)>) -> Self {
        Self {
            pairs,
            ..Self::default()
        }
    }

    /// Whether shape `shape` may touch obstacle `obstacle`.
    fn may_touch(&self, shape: usize, obstacle: usize) -> bool {
        !self.touching_obstacles.is_empty()
            && self
                .touching_obstacles
                .binary_search(&(shape as u16, obstacle as u32))
                .is_ok()
    }
}

impl Collider {
    /// A checker for `shapes` (at most [`MAX_SHAPES`]; extra shapes are ignored, which the
    /// scene loader prevents) among the world-fixed `obstacles`.
    pub fn new(shapes: Vec<BodyShape>, obstacles: Vec<Collidable>) -> Self {
        let obstacles: Vec<Obstacle> = obstacles
            .into_iter()
            .map(|shape| {
                let placed = Placed::new(&shape, &Pose::IDENTITY);
                Obstacle { shape, placed }
            })
            .collect();
        let boxes: Vec<Aabb> = obstacles.iter().map(|o| o.placed.aabb).collect();
        let grid = Grid::new(&boxes);
        let mut shapes = shapes;
        shapes.truncate(MAX_SHAPES);
        Self {
            shapes,
            obstacles,
            boxes,
            grid,
        }
    }

    /// The robot's shapes, in index order.
    pub fn shapes(&self) -> &[BodyShape] {
        &self.shapes
    }

    /// Number of static obstacles.
    pub fn obstacle_count(&self) -> usize {
        self.obstacles.len()
    }

    /// The bounding box of the obstacles (`None` without obstacles).
    pub fn obstacle_box(&self) -> Option<Aabb> {
        let first = self.boxes.first()?;
        Some(self.boxes.iter().fold(*first, |a, b| a.union(b)))
    }

    /// The obstacles within `tolerance` of the segment `from`-`to` (the supports of a
    /// surface), by index.
    pub fn obstacles_near_segment(&self, from: Vec2, to: Vec2, tolerance: f64) -> Vec<usize> {
        let v = |p: Vec2| parry2d::math::Vector::new(p[0] as f32, p[1] as f32);
        let segment = Segment::new(v(from), v(to));
        let pose = parry2d::math::Pose::IDENTITY;
        self.obstacles
            .iter()
            .enumerate()
            .filter(|(_, o)| {
                distance(&pose, &segment, &o.placed.pose(&o.shape), o.shape.shape())
                    .is_ok_and(|d| f64::from(d.distance) <= tolerance)
            })
            .map(|(i, _)| i)
            .collect()
    }

    /// The shape-index pairs to check against each other: shapes of different bodies that
    /// are not parent and child, minus the body pairs in `exempt` (in either order).
    pub fn self_pairs(&self, tree: &KinematicTree, exempt: &[(usize, usize)]) -> Vec<(u16, u16)> {
        let mut out = Vec::new();
        for (i, a) in self.shapes.iter().enumerate() {
            for (j, b) in self.shapes.iter().enumerate().skip(i + 1) {
                let (x, y) = (a.body, b.body);
                let adjacent = x == y || tree.parent(x) == Some(y) || tree.parent(y) == Some(x);
                let excused = exempt
                    .iter()
                    .any(|&(p, q)| (p, q) == (x, y) || (q, p) == (x, y));
                if !adjacent && !excused {
                    out.push((i as u16, j as u16));
                }
            }
        }
        out
    }

    /// The collision rule of a mode: [`self_pairs`](Self::self_pairs) minus `exempt`, split
    /// into the strict pairs and those `touches` allows to touch, and the (shape, obstacle)
    /// pairs `touches` allows, each within `tolerance`.
    pub fn mode_contacts(
        &self,
        tree: &KinematicTree,
        exempt: &[(usize, usize)],
        touches: &[Touch],
        tolerance: f64,
    ) -> ModeContacts {
        let (touching, pairs) = self
            .self_pairs(tree, exempt)
            .into_iter()
            .partition(|&(i, j)| {
                let body = |s: u16| self.shapes.get(s as usize).map_or(usize::MAX, |b| b.body);
                touches.iter().any(|t| t.is_bodies(body(i), body(j)))
            });
        let mut touching_obstacles: Vec<(u16, u32)> = touches
            .iter()
            .filter_map(|t| match t.other {
                Toucher::Obstacle(o) => Some((t.body, o)),
                Toucher::Body(_) => None,
            })
            .flat_map(|(body, o)| {
                self.shapes
                    .iter()
                    .enumerate()
                    .filter(move |(_, s)| s.body == body)
                    .map(move |(i, _)| (i as u16, o as u32))
            })
            .collect();
        touching_obstacles.sort_unstable();
        touching_obstacles.dedup();
        ModeContacts {
            pairs,
            touching,
            touching_obstacles,
            tolerance,
        }
    }

    /// Whether the shapes at `frames` collide under a mode's rule `contacts`: a shape hits
    /// an obstacle, a strict pair hits, or a touching pair or shape and obstacle overlap
    /// by more than the tolerance.
    pub fn collides(&self, frames: &Frames, contacts: &ModeContacts) -> bool {
        // Stack buffers sized to the robot: filling a 64-entry buffer would cost more than
        // the checks of a small robot.
        match self.shapes.len() {
            0..=8 => self.collides_in::<8>(frames, contacts),
            9..=16 => self.collides_in::<16>(frames, contacts),
            17..=32 => self.collides_in::<32>(frames, contacts),
            _ => self.collides_in::<MAX_SHAPES>(frames, contacts),
        }
    }

    fn collides_in<const N: usize>(&self, frames: &Frames, contacts: &ModeContacts) -> bool {
        // Filled as the shapes are placed (no initialised buffer to write first), each
        // checked against the obstacles as soon as it is placed, so that a hit returns
        // before the later shapes are placed.
        let mut placed: ArrayVec<Placed, N> = ArrayVec::new();
        for (i, s) in self.shapes.iter().take(N).enumerate() {
            let p = Placed::new(&s.shape, &frames.body(s.body));
            let hit = self.grid.any(&p.aabb, &self.boxes, |o| {
                self.hits_obstacle(i, s, &p, o, contacts)
            });
            if hit {
                return true;
            }
            placed.push(p);
        }
        let n = placed.len();
        let pair_hits = |&(i, j): &(u16, u16), tolerance: Option<f64>| {
            let (i, j) = (i as usize, j as usize);
            match (
                self.shapes.get(i),
                self.shapes.get(j),
                placed.get(i),
                placed.get(j),
            ) {
                (Some(a), Some(b), Some(pa), Some(pb)) if i < n && j < n => {
                    pair_hit(a, pa, b, pb, tolerance)
                }
                _ => false,
            }
        };
        contacts.pairs.iter().any(|p| pair_hits(p, None))
            || contacts
                .touching
                .iter()
                .any(|p| pair_hits(p, Some(contacts.tolerance)))
    }

    /// Whether shape `i` (`s`, placed at `p`) hits obstacle `o` under `contacts`.
    fn hits_obstacle(
        &self,
        i: usize,
        s: &BodyShape,
        p: &Placed,
        o: usize,
        contacts: &ModeContacts,
    ) -> bool {
        self.obstacles.get(o).is_some_and(|ob| {
            narrow(&s.shape, p, &ob.shape, &ob.placed)
                && (!contacts.may_touch(i, o)
                    || deeper(&s.shape, p, &ob.shape, &ob.placed, contacts.tolerance))
        })
    }

    /// The pairs of `contacts` (strict and touching) whose shapes collide at `frames` under
    /// its rule (for diagnostics).
    pub fn colliding_pairs(&self, frames: &Frames, contacts: &ModeContacts) -> Vec<(u16, u16)> {
        let strict = contacts.pairs.iter().map(|p| (p, None));
        let touching = contacts
            .touching
            .iter()
            .map(|p| (p, Some(contacts.tolerance)));
        strict
            .chain(touching)
            .filter(|&(&(i, j), tolerance)| {
                match (self.shapes.get(i as usize), self.shapes.get(j as usize)) {
                    (Some(a), Some(b)) => {
                        let pa = Placed::new(&a.shape, &frames.body(a.body));
                        let pb = Placed::new(&b.shape, &frames.body(b.body));
                        pair_hit(a, &pa, b, &pb, tolerance)
                    }
                    _ => false,
                }
            })
            .map(|(&p, _)| p)
            .collect()
    }

    /// Indices of the obstacles that shape `shape` hits at `frames` under `contacts` (for
    /// diagnostics).
    pub fn obstacle_hits(
        &self,
        frames: &Frames,
        shape: usize,
        contacts: &ModeContacts,
    ) -> Vec<usize> {
        let Some(s) = self.shapes.get(shape) else {
            return vec![];
        };
        let p = Placed::new(&s.shape, &frames.body(s.body));
        (0..self.obstacles.len())
            .filter(|&o| {
                self.boxes.get(o).is_some_and(|b| b.overlaps(&p.aabb))
                    && self.hits_obstacle(shape, s, &p, o, contacts)
            })
            .collect()
    }

    /// The (shape, obstacle, distance) of every shape closer than `within` to an obstacle
    /// it may not touch under `contacts`, without hitting it (for the start's warnings:
    /// a configuration that only just clears an obstacle).
    pub fn near_misses(
        &self,
        frames: &Frames,
        contacts: &ModeContacts,
        within: f64,
    ) -> Vec<(usize, usize, f64)> {
        let mut out = Vec::new();
        for (i, s) in self.shapes.iter().enumerate() {
            let p = Placed::new(&s.shape, &frames.body(s.body));
            for (o, ob) in self.obstacles.iter().enumerate() {
                if contacts.may_touch(i, o) || narrow(&s.shape, &p, &ob.shape, &ob.placed) {
                    continue;
                }
                let (ps, po) = (p.pose(&s.shape), ob.placed.pose(&ob.shape));
                if let Ok(d) = distance(&ps, s.shape.shape(), &po, ob.shape.shape()) {
                    let d = f64::from(d.distance);
                    if d < within {
                        out.push((i, o, d));
                    }
                }
            }
        }
        out
    }
}

/// Whether a pair of placed shapes collides: any intersection for a strict pair
/// (`tolerance` `None`), an overlap deeper than the tolerance for a touching one.
fn pair_hit(
    a: &BodyShape,
    pa: &Placed,
    b: &BodyShape,
    pb: &Placed,
    tolerance: Option<f64>,
) -> bool {
    pa.aabb.overlaps(&pb.aabb)
        && narrow(&a.shape, pa, &b.shape, pb)
        && tolerance.is_none_or(|t| deeper(&a.shape, pa, &b.shape, pb, t))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Pose;
    use crate::kinematics::{BodySpec, Joint, JointKind};

    fn one_body() -> KinematicTree {
        KinematicTree::new(vec![
            BodySpec {
                name: "b".into(),
                parent: None,
                joint: Joint {
                    kind: JointKind::Planar,
                    origin: Pose::IDENTITY,
                    limits: vec![(-10.0, 10.0); 3],
                },
            },
            BodySpec {
                name: "c".into(),
                parent: Some(0),
                joint: Joint {
                    kind: JointKind::Revolute,
                    origin: Pose::new(0.5, 0.0, 0.0),
                    limits: vec![(-4.0, 4.0)],
                },
            },
            BodySpec {
                name: "d".into(),
                parent: Some(1),
                joint: Joint {
                    kind: JointKind::Revolute,
                    origin: Pose::new(0.5, 0.0, 0.0),
                    limits: vec![(-4.0, 4.0)],
                },
            },
        ])
        .unwrap()
    }

    fn capsule() -> Collidable {
        Collidable::new(Shape::Capsule {
            from: [0.0, 0.0],
            to: [0.5, 0.0],
            radius: 0.05,
        })
        .unwrap()
    }

    fn collider(obstacles: &[Shape]) -> Collider {
        let shapes = (0..3)
            .map(|body| BodyShape {
                body,
                shape: capsule(),
            })
            .collect();
        let obstacles = obstacles.iter().map(|s| Collidable::new(*s).unwrap());
        Collider::new(shapes, obstacles.collect())
    }

    #[test]
    fn obstacles_hit_and_miss() {
        let t = one_body();
        let ball = Shape::Ball {
            center: [1.0, 0.3],
            radius: 0.2,
        };
        let c = collider(&[ball]);
        let pairs = c.self_pairs(&t, &[]);
        assert_eq!(pairs, vec![(0, 2)]);
        // Straight along x at y = 0: passes 0.3 below the ball's centre (radius 0.2 + 0.05).
        assert!(!c.collides(
            &t.forward(&[0.0, 0.0, 0.0, 0.0, 0.0]),
            &ModeContacts::strict(pairs.clone())
        ));
        // Shifted up by 0.1: now within reach.
        assert!(c.collides(
            &t.forward(&[0.0, 0.1, 0.0, 0.0, 0.0]),
            &ModeContacts::strict(pairs.clone())
        ));
        assert_eq!(
            c.obstacle_hits(
                &t.forward(&[0.0, 0.1, 0.0, 0.0, 0.0]),
                2,
                &ModeContacts::default()
            ),
            vec![0]
        );
    }

    #[test]
    fn self_collision_of_non_adjacent_bodies() {
        let t = one_body();
        let c = collider(&[]);
        let pairs = c.self_pairs(&t, &[]);
        // Fold the chain back on itself: body d overlaps body b.
        let folded = t.forward(&[0.0, 0.0, 0.0, 3.0, 3.0]);
        assert!(c.collides(&folded, &ModeContacts::strict(pairs.clone())));
        // Exempting the pair makes it pass.
        let none = c.self_pairs(&t, &[(0, 2)]);
        assert!(!c.collides(&folded, &ModeContacts::strict(none.clone())));
    }

    #[test]
    fn overlapping_obstacles_bounded_memory() {
        // 10,000 big obstacles over one another: each used to be listed in every one of
        // the up to 128 x 128 cells its box covers (1.2 GB). Now the grid holds at most
        // MAX_GRID_CELLS_PER_OBSTACLE entries per obstacle, and checks still agree with
        // brute force.
        let obstacles: Vec<Shape> = (0..10_000)
            .map(|i| Shape::Cuboid {
                center: [20.0 + (i % 7) as f64 * 0.01, 20.0],
                half_extents: [5.0 + (i % 13) as f64 * 0.1, 5.0],
                angle: 0.0,
            })
            .chain([Shape::Ball {
                center: [0.0, 0.3],
                radius: 0.2,
            }])
            .collect();
        let c = collider(&obstacles);
        let g = &c.grid;
        assert!(
            g.items.len() + g.everywhere.len() <= obstacles.len() * MAX_GRID_CELLS_PER_OBSTACLE,
            "{} entries",
            g.items.len()
        );
        assert!(!g.everywhere.is_empty());
        let t = one_body();
        for (q, hits) in [
            ([0.0, 0.1, 0.0, 0.0, 0.0], true),   // through the ball
            ([0.0, -2.0, 0.0, 0.0, 0.0], false), // below everything
            ([18.0, 20.0, 0.0, 0.0, 0.0], true), // inside the stack
        ] {
            let f = t.forward(&q);
            let brute =
                (0..3).any(|s| !c.obstacle_hits(&f, s, &ModeContacts::default()).is_empty());
            assert_eq!(c.collides(&f, &ModeContacts::default()), brute, "q = {q:?}");
            assert_eq!(brute, hits, "q = {q:?}");
        }
    }

    #[test]
    fn grid_finds_every_obstacle_once() {
        // Many obstacles: a check against each must agree with brute force.
        let obstacles: Vec<Shape> = (0..60)
            .map(|i| Shape::Cuboid {
                center: [(i % 10) as f64 * 0.7 - 3.0, (i / 10) as f64 * 0.7 - 2.0],
                half_extents: [0.1 + 0.02 * (i % 3) as f64, 0.15],
                angle: 0.1 * i as f64,
            })
            .collect();
        let t = one_body();
        let c = collider(&obstacles);
        let pairs = c.self_pairs(&t, &[]);
        for k in 0..400 {
            let k = k as f64;
            let q = [
                (k * 0.37).sin() * 3.0,
                (k * 0.23).cos() * 2.5,
                k * 0.1,
                (k * 0.7).sin(),
                (k * 0.3).cos(),
            ];
            let f = t.forward(&q);
            let brute =
                (0..3).any(|s| !c.obstacle_hits(&f, s, &ModeContacts::default()).is_empty());
            let folded = c.collides(&f, &ModeContacts::default());
            assert_eq!(brute, folded, "q = {q:?}");
            let _ = c.collides(&f, &ModeContacts::strict(pairs.clone()));
        }
    }
}
