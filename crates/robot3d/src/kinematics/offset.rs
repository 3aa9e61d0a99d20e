//! Fixed rigid offsets (joint origins, collision origins) prepared once for composing on
//! the right of a moving pose. URDF origins are mostly a pure translation or a rotation
//! about one coordinate axis (`rpy` with one nonzero angle), and composing with those needs
//! no 3x3 product: a pose times a rotation about axis k mixes two of the pose's columns,
//! and a pose times the identity is the pose. The result equals `pose.compose(offset)`
//! (the same products and sums in the same order, minus the terms multiplied by an exact
//! zero or one), so the shortcut changes no number but the sign of a zero.

use crate::math::{Mat3, Transform, Vec3};

/// The columns (a, b) a rotation about a coordinate axis mixes, in right-handed order:
/// about x the columns 1, 2; about y 2, 0; about z 0, 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// The index of the axis (0, 1, 2).
    pub(crate) fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    /// The (a, b) columns a rotation about the axis mixes.
    fn columns(self) -> (usize, usize) {
        match self {
            Axis::X => (1, 2),
            Axis::Y => (2, 0),
            Axis::Z => (0, 1),
        }
    }

    /// `r` times the rotation about this axis by the angle of cosine `c` and sine `s`:
    /// columns a' = c a + s b, b' = c b - s a.
    #[inline(always)]
    pub(crate) fn turn(self, r: &Mat3, c: f64, s: f64) -> Mat3 {
        match self {
            Axis::X => mix::<1, 2>(r, c, s),
            Axis::Y => mix::<2, 0>(r, c, s),
            Axis::Z => mix::<0, 1>(r, c, s),
        }
    }
}

/// Columns `A` and `B` of `r` mixed by (c, s), as [`Axis::turn`].
#[inline(always)]
fn mix<const A: usize, const B: usize>(r: &Mat3, c: f64, s: f64) -> Mat3 {
    let mut out = *r;
    for row in &mut out.0 {
        let (x, y) = (row[A], row[B]);
        row[A] = c * x + s * y;
        row[B] = c * y - s * x;
    }
    out
}

/// What the rotation of an offset is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Turn {
    /// Exactly the identity.
    None,
    /// Exactly a rotation about a coordinate axis by the angle of cosine `c`, sine `s`.
    About { axis: Axis, c: f64, s: f64 },
    /// Anything else.
    General,
}

impl Turn {
    /// The kind of `r` (exact comparisons: only matrices that are exactly of a kind).
    fn of(r: &Mat3) -> Turn {
        if *r == Mat3::IDENTITY {
            return Turn::None;
        }
        let m = &r.0;
        for axis in Axis::ALL {
            let k = axis.index();
            let unit_k = (0..3).all(|i| {
                let e = if i == k { 1.0 } else { 0.0 };
                m[i][k] == e && m[k][i] == e
            });
            let (a, b) = axis.columns();
            if unit_k && m[a][a] == m[b][b] && m[a][b] == -m[b][a] {
                return Turn::About {
                    axis,
                    c: m[a][a],
                    s: m[b][a],
                };
            }
        }
        Turn::General
    }

    /// `r` times this rotation (`full` is the rotation as a matrix, for `General`).
    #[inline(always)]
    fn apply(self, r: &Mat3, full: &Mat3) -> Mat3 {
        match self {
            Turn::None => *r,
            Turn::About { axis, c, s } => axis.turn(r, c, s),
            Turn::General => r.mul(full),
        }
    }
}

/// A fixed transform prepared for [`Offset::after`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Offset {
    pub(crate) transform: Transform,
    pub(crate) turn: Turn,
    /// Whether the translation is nonzero.
    moves: bool,
}

impl Offset {
    /// `transform`, classified.
    pub(crate) fn new(transform: Transform) -> Offset {
        Offset {
            transform,
            turn: Turn::of(&transform.rotation),
            moves: transform.translation != [0.0; 3],
        }
    }

    /// `pose * offset` (equal to `pose.compose(&offset)`).
    #[inline]
    pub(crate) fn after(&self, pose: &Transform) -> Transform {
        Transform {
            rotation: self.rotate(&pose.rotation),
            translation: self.translate(pose),
        }
    }

    /// The rotation of `pose * offset` for a pose of rotation `r`.
    #[inline]
    pub(crate) fn rotate(&self, r: &Mat3) -> Mat3 {
        self.turn.apply(r, &self.transform.rotation)
    }

    /// The translation of `pose * offset`: the image of the offset's translation.
    #[inline]
    pub(crate) fn translate(&self, pose: &Transform) -> Vec3 {
        if self.moves {
            pose.transform_point(self.transform.translation)
        } else {
            pose.translation
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn after_equals_compose_for_every_kind() {
        let pose = Transform::from_xyz_rpy([0.3, -1.2, 2.0], [0.4, -1.1, 2.5]);
        let cases = [
            ([0.0; 3], [0.0; 3]),
            ([0.1, 0.0, -0.3], [0.0; 3]),
            ([0.0; 3], [1.2, 0.0, 0.0]),
            ([0.0, -0.316, 0.0], [-1.3, 0.0, 0.0]),
            ([0.0; 3], [0.0, 0.7, 0.0]),
            ([0.2, 0.0, 0.0], [0.0, 0.0, -0.7]),
            ([0.2, 0.1, 0.0], [0.3, 0.2, 0.1]),
        ];
        for (xyz, rpy) in cases {
            let t = Transform::from_xyz_rpy(xyz, rpy);
            // Equal as numbers (== treats the zeros of either sign alike).
            assert_eq!(
                Offset::new(t).after(&pose),
                pose.compose(&t),
                "{xyz:?} {rpy:?}"
            );
        }
        assert_eq!(Offset::new(Transform::IDENTITY).turn, Turn::None);
        assert!(matches!(
            Offset::new(Transform::from_xyz_rpy([0.0; 3], [0.0, 0.7, 0.0])).turn,
            Turn::About { axis: Axis::Y, .. }
        ));
        assert_eq!(
            Offset::new(Transform::from_xyz_rpy([0.0; 3], [0.3, 0.2, 0.1])).turn,
            Turn::General
        );
    }
}
