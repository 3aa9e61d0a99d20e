//! The collision rule of one mode ([`ContactRule`]): which pairs of robot shapes are checked
//! against each other, which of them and which (shape, obstacle) pairs may *touch*, and by
//! how much those may overlap. A [`Collider`](super::Collider) keeps the strict rule (every
//! checked pair collides when it touches; `is_valid(q)`) and makes others from link-level
//! lists ([`ContactSpec`]) with [`Collider::contact_rule`](super::Collider::contact_rule).
//! Which pairs a task lets touch is the scene's business, not this crate's.

/// What a mode lets touch, by link (a link stands for its body: the links joined to it by
/// fixed joints) and obstacle index.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactSpec<'a> {
    /// Link pairs never checked against each other in the mode (a holder and the object it
    /// holds), beyond the collider's own exemptions.
    pub exempt: &'a [(usize, usize)],
    /// Link pairs that may touch, overlapping at most `tolerance`.
    pub touching: &'a [(usize, usize)],
    /// (link, obstacle) pairs that may touch, overlapping at most `tolerance`.
    pub touching_obstacles: &'a [(usize, usize)],
    /// The deepest overlap (penetration depth, metres) allowed to a touching pair; finite
    /// and >= 0.
    pub tolerance: f64,
}

/// The collision rule of one mode, by robot-shape and obstacle index of the
/// [`Collider`](super::Collider) that made it. A rule made by another collider is refused
/// by the checks (every configuration is invalid under it) unless the shape and obstacle
/// counts agree.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactRule {
    /// Shape pairs that collide when they touch.
    pub(super) pairs: Vec<(u32, u32)>,
    /// Shape pairs that may touch, overlapping at most `tolerance`.
    pub(super) touching: Vec<(u32, u32)>,
    /// (shape, obstacle) pairs that may touch, overlapping at most `tolerance`; sorted.
    pub(super) touching_obstacles: Vec<(u32, u32)>,
    /// The deepest overlap allowed to a touching pair.
    pub(super) tolerance: f64,
    /// The shape and obstacle counts of the collider the rule was made for.
    pub(super) sizes: (usize, usize),
}

impl ContactRule {
    /// The strict rule over `pairs` for a collider with `sizes` (shapes, obstacles).
    pub(super) fn strict(pairs: Vec<(u32, u32)>, sizes: (usize, usize)) -> Self {
        Self {
            pairs,
            touching: Vec::new(),
            touching_obstacles: Vec::new(),
            tolerance: 0.0,
            sizes,
        }
    }

    /// Whether nothing may touch (touching is a collision for every checked pair).
    pub fn is_strict(&self) -> bool {
        self.touching.is_empty() && self.touching_obstacles.is_empty()
    }

    /// The deepest overlap allowed to a touching pair (metres).
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// How many shape pairs are checked strictly and how many may touch.
    pub fn pair_counts(&self) -> (usize, usize) {
        (self.pairs.len(), self.touching.len())
    }

    /// How many (shape, obstacle) pairs may touch.
    pub fn touching_obstacle_count(&self) -> usize {
        self.touching_obstacles.len()
    }

    /// Whether robot shape `shape` may touch obstacle `obstacle`.
    #[inline]
    pub(super) fn may_touch(&self, shape: usize, obstacle: usize) -> bool {
        !self.touching_obstacles.is_empty()
            && self
                .touching_obstacles
                .binary_search(&(shape as u32, obstacle as u32))
                .is_ok()
    }
}

impl ContactRule {
    /// The strict pairs (no tolerance), then the touching ones (with the tolerance).
    #[inline]
    pub(super) fn pairs_with_tolerance(
        &self,
    ) -> impl Iterator<Item = (&(u32, u32), Option<f64>)> {
        let tolerance = Some(self.tolerance);
        self.pairs
            .iter()
            .map(|p| (p, None))
            .chain(self.touching.iter().map(move |p| (p, tolerance)))
    }
}
