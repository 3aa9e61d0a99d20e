//! The distances of the `bars_within_reach` edge rule in 3-D: segment to segment
//! (`robot3d::segment_distance`, closed form) and segment to an axis-aligned box.

use crate::scene::rules::Reach;
use robot3d::Vec3;

/// The 3-D distances; a box is (min, max).
pub(crate) const SPATIAL: Reach<Vec3, (Vec3, Vec3)> = Reach {
    segments: robot3d::segment_distance,
    segment_box: segment_box_distance,
};

/// Distance from `p` to the box (0 inside).
fn point_box_distance(p: Vec3, (min, max): &(Vec3, Vec3)) -> f64 {
    (0..3)
        .map(|i| (min[i] - p[i]).max(p[i] - max[i]).max(0.0).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// Closest distance between the segment `[a, b]` and a box: the distance to a convex set
/// along a line is convex in the line's parameter, so a golden-section search over [0, 1]
/// finds its minimum (to 1e-12 of the parameter in 60 steps), checked against both ends.
pub(crate) fn segment_box_distance(a: Vec3, b: Vec3, bx: &(Vec3, Vec3)) -> f64 {
    let at = |t: f64| point_box_distance([0, 1, 2].map(|i| a[i] + t * (b[i] - a[i])), bx);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if at(x1) <= at(x2) {
            hi = x2;
        } else {
            lo = x1;
        }
    }
    at((lo + hi) / 2.0).min(at(0.0)).min(at(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_to_box() {
        let bx = ([0.0; 3], [1.0; 3]);
        // Through the box, beside it, and past a corner.
        assert_eq!(
            segment_box_distance([-1.0, 0.5, 0.5], [2.0, 0.5, 0.5], &bx),
            0.0
        );
        let d = segment_box_distance([-1.0, 2.0, 0.5], [2.0, 2.0, 0.5], &bx);
        assert!((d - 1.0).abs() < 1e-9, "{d}");
        let d = segment_box_distance([2.0, 2.0, 2.0], [3.0, 3.0, 3.0], &bx);
        assert!((d - 3f64.sqrt()).abs() < 1e-9, "{d}");
        // A segment whose closest point is inside it, not at an end.
        let d = segment_box_distance([-1.0, 3.0, 0.5], [3.0, -1.0 + 4.0, 0.5], &bx);
        assert!((d - 2.0).abs() < 1e-9, "{d}");
    }
}
