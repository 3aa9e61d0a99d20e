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

/// The collision rule of one mode, relative to the [`Collider`](super::Collider) that made
/// it: which of its self pairs are left out (exempt, or allowed to touch), the shape pairs
/// that may touch, and the (body, obstacle) pairs that may touch, with the tolerance. Its
/// size is that of the differences, not of the collider's pair list, so a scene keeps one
/// per family cheaply. A rule made by another collider is refused by the checks (every
/// configuration is invalid under it) unless its counts of shapes, obstacles and pairs
/// agree.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactRule {
    /// Indices into the collider's self pairs of those not checked strictly; sorted.
    pub(super) skip: Vec<u32>,
    /// Shape pairs that may touch, overlapping at most `tolerance`.
    pub(super) touching: Vec<(u32, u32)>,
    /// (body, obstacle) pairs that may touch, overlapping at most `tolerance`; sorted. A
    /// body is the index of its root link (the links joined by fixed joints).
    pub(super) touching_obstacles: Vec<(u32, u32)>,
    /// The deepest overlap allowed to a touching pair.
    pub(super) tolerance: f64,
    /// The shape, obstacle and self-pair counts of the collider the rule was made for.
    pub(super) sizes: (usize, usize, usize),
}

impl ContactRule {
    /// The strict rule of a collider with `sizes` (shapes, obstacles, self pairs).
    pub(super) fn strict(sizes: (usize, usize, usize)) -> Self {
        Self {
            skip: Vec::new(),
            touching: Vec::new(),
            touching_obstacles: Vec::new(),
            tolerance: 0.0,
            sizes,
        }
    }

    /// Whether nothing may touch and nothing is exempt (the collider's strict rule).
    pub fn is_strict(&self) -> bool {
        self.skip.is_empty() && self.touching_obstacles.is_empty()
    }

    /// The deepest overlap allowed to a touching pair (metres).
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// How many shape pairs are checked strictly and how many may touch.
    pub fn pair_counts(&self) -> (usize, usize) {
        (self.sizes.2 - self.skip.len(), self.touching.len())
    }

    /// How many (body, obstacle) pairs may touch.
    pub fn touching_obstacle_count(&self) -> usize {
        self.touching_obstacles.len()
    }

    /// Whether body `body` (a root link) may touch obstacle `obstacle`.
    #[inline]
    pub(super) fn may_touch(&self, body: u32, obstacle: usize) -> bool {
        !self.touching_obstacles.is_empty()
            && self
                .touching_obstacles
                .binary_search(&(body, obstacle as u32))
                .is_ok()
    }

    /// The runs of `pairs` (the collider's self pairs) checked strictly: the whole list
    /// for the strict rule, split around the skipped pairs otherwise.
    #[inline]
    pub(super) fn strict_runs<'p>(
        &'p self,
        pairs: &'p [(u32, u32)],
    ) -> impl Iterator<Item = &'p [(u32, u32)]> {
        let ends = self
            .skip
            .iter()
            .map(|&k| k as usize)
            .chain(std::iter::once(pairs.len()));
        let mut start = 0;
        ends.map(move |end| {
            let run = pairs.get(start..end).unwrap_or(&[]);
            start = end + 1;
            run
        })
    }
}
