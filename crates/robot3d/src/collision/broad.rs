//! The broad phase over the static obstacles: which obstacles' f64 bounding boxes overlap a
//! robot shape's. Up to [`SCAN_MAX`] obstacles are scanned in blocks of [`LANES`] boxes
//! stored by coordinate (a branch-free loop the compiler vectorises, faster than walking a
//! tree for the few dozen obstacles of a scene); more go through a parry3d BVH over
//! widened f32 boxes, whose candidates are then tested in f64. Both ways report exactly the
//! obstacles whose f64 boxes overlap the query's (touching counts).

use super::solid::Placed;
use crate::math::Vec3;
use parry3d::partitioning::{Bvh, BvhBuildStrategy};

/// Boxes per block of the scan.
const LANES: usize = 4;

/// The most obstacles scanned; a BVH above.
pub(crate) const SCAN_MAX: usize = 64;

/// [`LANES`] boxes by coordinate: `min[k][i]` is the k-th minimum of box i. Unused lanes
/// hold an empty box (min +inf, max -inf) that overlaps nothing.
#[derive(Debug, Clone, Copy)]
struct Block {
    min: [[f64; LANES]; 3],
    max: [[f64; LANES]; 3],
}

impl Block {
    const EMPTY: Block = Block {
        min: [[f64::INFINITY; LANES]; 3],
        max: [[f64::NEG_INFINITY; LANES]; 3],
    };

    /// Which lanes overlap the box (lo, hi), as bits.
    #[inline]
    fn overlaps(&self, lo: &Vec3, hi: &Vec3) -> u32 {
        let mut hit = [true; LANES];
        for k in 0..3 {
            for (i, h) in hit.iter_mut().enumerate() {
                *h &= (lo[k] <= self.max[k][i]) & (self.min[k][i] <= hi[k]);
            }
        }
        hit.iter()
            .enumerate()
            .fold(0, |bits, (i, &h)| bits | (u32::from(h) << i))
    }
}

/// How the obstacles are searched.
#[derive(Debug, Clone)]
enum Search {
    /// Blocks of boxes, scanned.
    Scan(Vec<Block>),
    /// A BVH over the boxes (f32, widened).
    Tree(Bvh),
}

/// The obstacles' boxes, ready for [`BroadPhase::any_overlap`].
#[derive(Debug, Clone)]
pub(crate) struct BroadPhase {
    /// Each obstacle's (min, max).
    boxes: Vec<(Vec3, Vec3)>,
    search: Search,
}

impl BroadPhase {
    /// The broad phase over obstacles placed as `placed`.
    pub(crate) fn new(placed: &[Placed]) -> BroadPhase {
        let boxes: Vec<(Vec3, Vec3)> = placed.iter().map(|p| (p.min, p.max)).collect();
        let search = if placed.len() <= SCAN_MAX {
            let blocks = boxes
                .chunks(LANES)
                .map(|chunk| {
                    let mut block = Block::EMPTY;
                    for (i, (lo, hi)) in chunk.iter().enumerate() {
                        for k in 0..3 {
                            block.min[k][i] = lo[k];
                            block.max[k][i] = hi[k];
                        }
                    }
                    block
                })
                .collect();
            Search::Scan(blocks)
        } else {
            let aabbs: Vec<_> = placed.iter().map(Placed::parry_aabb).collect();
            Search::Tree(Bvh::from_leaves(BvhBuildStrategy::Binned, &aabbs))
        };
        BroadPhase { boxes, search }
    }

    /// Whether `hit(o)` holds for an obstacle `o` whose box overlaps `query`'s; stops at
    /// the first.
    #[inline]
    pub(crate) fn any_overlap(&self, query: &Placed, mut hit: impl FnMut(usize) -> bool) -> bool {
        let (lo, hi) = (&query.min, &query.max);
        match &self.search {
            Search::Scan(blocks) => blocks.iter().enumerate().any(|(b, block)| {
                let mut bits = block.overlaps(lo, hi);
                while bits != 0 {
                    let i = bits.trailing_zeros() as usize;
                    bits &= bits - 1;
                    if hit(b * LANES + i) {
                        return true;
                    }
                }
                false
            }),
            Search::Tree(bvh) => bvh.intersect_aabb(&query.parry_aabb()).any(|o| {
                let o = o as usize;
                let (omin, omax) = &self.boxes[o];
                (0..3).all(|k| lo[k] <= omax[k] && omin[k] <= hi[k]) && hit(o)
            }),
        }
    }

    /// Whether there are no obstacles.
    pub(crate) fn is_empty(&self) -> bool {
        self.boxes.is_empty()
    }
}
