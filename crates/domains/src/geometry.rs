//! Planar rigid transforms and axis-aligned boxes in f64: the arithmetic that forward
//! kinematics, the families and the broad phase share.

/// A 2-D point or vector.
pub type Vec2 = [f64; 2];

/// A planar rigid transform: rotation by `angle` then translation by `(x, y)`.
///
/// The cosine and sine are stored so that composing transforms needs no trigonometry; the
/// angle is kept unwrapped (the sum of the angles composed), which the angle rows of the
/// families use directly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Translation, x.
    pub x: f64,
    /// Translation, y.
    pub y: f64,
    /// Rotation angle in radians (not wrapped).
    pub angle: f64,
    /// cos(angle).
    pub cos: f64,
    /// sin(angle).
    pub sin: f64,
}

impl Default for Pose {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Pose {
    /// The identity transform.
    pub const IDENTITY: Pose = Pose {
        x: 0.0,
        y: 0.0,
        angle: 0.0,
        cos: 1.0,
        sin: 0.0,
    };

    /// Rotation by `angle` followed by translation by `(x, y)`.
    #[inline]
    pub fn new(x: f64, y: f64, angle: f64) -> Self {
        let (sin, cos) = angle.sin_cos();
        Self {
            x,
            y,
            angle,
            cos,
            sin,
        }
    }

    /// The translation as a point.
    pub fn origin(&self) -> Vec2 {
        [self.x, self.y]
    }

    /// `self * other`: first `other`, then `self`.
    #[inline]
    pub fn compose(&self, other: &Pose) -> Pose {
        let [x, y] = self.transform_point([other.x, other.y]);
        Pose {
            x,
            y,
            angle: self.angle + other.angle,
            cos: self.cos * other.cos - self.sin * other.sin,
            sin: self.sin * other.cos + self.cos * other.sin,
        }
    }

    /// Rotates a vector.
    pub fn rotate(&self, v: Vec2) -> Vec2 {
        [
            self.cos * v[0] - self.sin * v[1],
            self.sin * v[0] + self.cos * v[1],
        ]
    }

    /// Rotates a vector by the inverse rotation.
    pub fn inverse_rotate(&self, v: Vec2) -> Vec2 {
        [
            self.cos * v[0] + self.sin * v[1],
            -self.sin * v[0] + self.cos * v[1],
        ]
    }

    /// Maps a point from this frame to its parent frame.
    pub fn transform_point(&self, p: Vec2) -> Vec2 {
        let [rx, ry] = self.rotate(p);
        [rx + self.x, ry + self.y]
    }

    /// Maps a point from the parent frame into this frame.
    pub fn inverse_transform_point(&self, p: Vec2) -> Vec2 {
        self.inverse_rotate([p[0] - self.x, p[1] - self.y])
    }

    /// The same transform in parry2d's f32 type.
    #[inline]
    pub fn to_parry(&self) -> parry2d::math::Pose {
        parry2d::math::Pose::from_parts(
            parry2d::math::Vector::new(self.x as f32, self.y as f32),
            parry2d::math::Rotation::from_cos_sin_unchecked(self.cos as f32, self.sin as f32),
        )
    }
}

/// An axis-aligned box `[min, max]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// Lower corner.
    pub min: Vec2,
    /// Upper corner.
    pub max: Vec2,
}

impl Aabb {
    /// The box around `center` with half-widths `half`.
    pub fn around(center: Vec2, half: Vec2) -> Self {
        Self {
            min: [center[0] - half[0], center[1] - half[1]],
            max: [center[0] + half[0], center[1] + half[1]],
        }
    }

    /// Whether the two boxes overlap (touching counts).
    pub fn overlaps(&self, other: &Aabb) -> bool {
        self.min[0] <= other.max[0]
            && other.min[0] <= self.max[0]
            && self.min[1] <= other.max[1]
            && other.min[1] <= self.max[1]
    }

    /// The smallest box holding both.
    pub fn union(&self, other: &Aabb) -> Aabb {
        Aabb {
            min: [self.min[0].min(other.min[0]), self.min[1].min(other.min[1])],
            max: [self.max[0].max(other.max[0]), self.max[1].max(other.max[1])],
        }
    }
}

/// Dot product.
pub fn dot(a: Vec2, b: Vec2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// `a - b`.
pub fn sub(a: Vec2, b: Vec2) -> Vec2 {
    [a[0] - b[0], a[1] - b[1]]
}

/// Euclidean length.
pub fn length(a: Vec2) -> f64 {
    a[0].hypot(a[1])
}

/// Distance from point `p` to the segment `[a, b]`.
pub fn point_segment_distance(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    let ab = sub(b, a);
    let l2 = dot(ab, ab);
    let t = if l2 > 0.0 {
        (dot(sub(p, a), ab) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    length(sub(p, [a[0] + t * ab[0], a[1] + t * ab[1]]))
}

fn cross(a: Vec2, b: Vec2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Closest distance between the segments `[a, b]` and `[c, d]` (0 when they cross).
pub fn segment_segment_distance(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> f64 {
    let r = sub(b, a);
    let s = sub(d, c);
    let denom = cross(r, s);
    if denom.abs() > 1e-12 {
        let t = cross(sub(c, a), s) / denom;
        let u = cross(sub(c, a), r) / denom;
        if (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u) {
            return 0.0;
        }
    }
    point_segment_distance(a, c, d)
        .min(point_segment_distance(b, c, d))
        .min(point_segment_distance(c, a, b))
        .min(point_segment_distance(d, a, b))
}

/// Closest distance between the segment `[a, b]` and the axis-aligned box (0 when they meet).
pub fn segment_box_distance(a: Vec2, b: Vec2, bx: &Aabb) -> f64 {
    let inside =
        |p: Vec2| p[0] >= bx.min[0] && p[0] <= bx.max[0] && p[1] >= bx.min[1] && p[1] <= bx.max[1];
    if inside(a) || inside(b) {
        return 0.0;
    }
    let corners = [
        bx.min,
        [bx.max[0], bx.min[1]],
        bx.max,
        [bx.min[0], bx.max[1]],
    ];
    (0..4)
        .map(|i| segment_segment_distance(a, b, corners[i], corners[(i + 1) % 4]))
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compose_matches_trig() {
        let a = Pose::new(1.0, 2.0, 0.7);
        let b = Pose::new(-0.3, 0.5, -1.9);
        let c = a.compose(&b);
        let d = Pose::new(c.x, c.y, 0.7 - 1.9);
        assert!((c.cos - d.cos).abs() < 1e-12 && (c.sin - d.sin).abs() < 1e-12);
        let p = [0.4, -0.2];
        let via = a.transform_point(b.transform_point(p));
        let direct = c.transform_point(p);
        assert!(length(sub(via, direct)) < 1e-12);
        let back = c.inverse_transform_point(direct);
        assert!(length(sub(back, p)) < 1e-12);
    }

    #[test]
    fn distances() {
        assert!((point_segment_distance([0.0, 1.0], [-1.0, 0.0], [1.0, 0.0]) - 1.0).abs() < 1e-12);
        assert!((point_segment_distance([3.0, 0.0], [-1.0, 0.0], [1.0, 0.0]) - 2.0).abs() < 1e-12);
        assert_eq!(
            segment_segment_distance([-1.0, 0.0], [1.0, 0.0], [0.0, -1.0], [0.0, 1.0]),
            0.0
        );
        let d = segment_segment_distance([0.0, 0.0], [1.0, 0.0], [0.0, 2.0], [1.0, 2.0]);
        assert!((d - 2.0).abs() < 1e-12);
        let bx = Aabb::around([0.0, 3.0], [1.0, 0.5]);
        assert!((segment_box_distance([-2.0, 0.0], [2.0, 0.0], &bx) - 2.5).abs() < 1e-12);
        assert_eq!(segment_box_distance([0.0, 2.0], [0.0, 4.0], &bx), 0.0);
    }

    #[test]
    fn aabb_overlap() {
        let a = Aabb::around([0.0, 0.0], [1.0, 1.0]);
        assert!(a.overlaps(&Aabb::around([1.9, 0.0], [1.0, 1.0])));
        assert!(!a.overlaps(&Aabb::around([2.1, 0.0], [1.0, 1.0])));
    }
}
