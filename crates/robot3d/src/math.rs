//! Small f64 rigid-body algebra: 3-vectors, rotation matrices, rigid transforms, URDF's
//! roll-pitch-yaw and unit quaternions. Everything is `Copy` and on the stack, so forward
//! kinematics allocates nothing.

/// A 3-vector (a point or a direction).
pub type Vec3 = [f64; 3];

/// Dot product.
#[inline]
pub fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Cross product a x b.
#[inline]
pub fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// a + b.
#[inline]
pub fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// a - b.
#[inline]
pub fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// s a.
#[inline]
pub fn scale(a: Vec3, s: f64) -> Vec3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// Euclidean norm.
#[inline]
pub fn norm(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}

/// A 3x3 matrix stored by rows; used for rotations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mat3(pub [[f64; 3]; 3]);

impl Mat3 {
    /// The identity.
    pub const IDENTITY: Mat3 = Mat3([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);

    /// Column `j` (for a rotation: the image of the j-th basis vector).
    #[inline]
    pub fn column(&self, j: usize) -> Vec3 {
        [self.0[0][j], self.0[1][j], self.0[2][j]]
    }

    /// The matrix times a vector.
    #[inline]
    pub fn mul_vec(&self, v: Vec3) -> Vec3 {
        [dot(self.0[0], v), dot(self.0[1], v), dot(self.0[2], v)]
    }

    /// The transpose times a vector (for a rotation: the inverse rotation).
    #[inline]
    pub fn transpose_mul_vec(&self, v: Vec3) -> Vec3 {
        let m = &self.0;
        [
            m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
            m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
            m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
        ]
    }

    /// The product self * other.
    #[inline]
    pub fn mul(&self, other: &Mat3) -> Mat3 {
        let a = &self.0;
        let b = &other.0;
        let mut out = [[0.0; 3]; 3];
        for (row, a_row) in out.iter_mut().zip(a) {
            for (j, cell) in row.iter_mut().enumerate() {
                *cell = a_row[0] * b[0][j] + a_row[1] * b[1][j] + a_row[2] * b[2][j];
            }
        }
        Mat3(out)
    }

    /// The transpose.
    pub fn transpose(&self) -> Mat3 {
        let m = &self.0;
        Mat3([
            [m[0][0], m[1][0], m[2][0]],
            [m[0][1], m[1][1], m[2][1]],
            [m[0][2], m[1][2], m[2][2]],
        ])
    }

    /// URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
    pub fn from_rpy(rpy: Vec3) -> Mat3 {
        let (sr, cr) = rpy[0].sin_cos();
        let (sp, cp) = rpy[1].sin_cos();
        let (sy, cy) = rpy[2].sin_cos();
        Mat3([
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ])
    }

    /// Rotation by the angle with cosine `c` and sine `s` about the unit axis `a`
    /// (Rodrigues' formula).
    #[inline]
    pub fn from_axis_cos_sin(a: Vec3, c: f64, s: f64) -> Mat3 {
        let t = 1.0 - c;
        let [x, y, z] = a;
        Mat3([
            [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
        ])
    }

    /// The rotation of the quaternion (w, x, y, z) after normalising it; the identity for
    /// a zero (or non-finite-norm) quaternion.
    pub fn from_quaternion(q: [f64; 4]) -> Mat3 {
        let n2 = q.iter().map(|v| v * v).sum::<f64>();
        if !(n2 > 0.0 && n2.is_finite()) {
            return Mat3::IDENTITY;
        }
        let s = 2.0 / n2;
        let [w, x, y, z] = q;
        Mat3([
            [
                1.0 - s * (y * y + z * z),
                s * (x * y - w * z),
                s * (x * z + w * y),
            ],
            [
                s * (x * y + w * z),
                1.0 - s * (x * x + z * z),
                s * (y * z - w * x),
            ],
            [
                s * (x * z - w * y),
                s * (y * z + w * x),
                1.0 - s * (x * x + y * y),
            ],
        ])
    }

    /// The unit quaternion (w, x, y, z) of a rotation matrix, with w >= 0 (Shepperd's
    /// method: the largest of the four squared components is taken first).
    pub fn to_quaternion(&self) -> [f64; 4] {
        let m = &self.0;
        let trace = m[0][0] + m[1][1] + m[2][2];
        let q = if trace > 0.0 {
            let s = (trace + 1.0).sqrt() * 2.0;
            [
                0.25 * s,
                (m[2][1] - m[1][2]) / s,
                (m[0][2] - m[2][0]) / s,
                (m[1][0] - m[0][1]) / s,
            ]
        } else if m[0][0] > m[1][1] && m[0][0] > m[2][2] {
            let s = (1.0 + m[0][0] - m[1][1] - m[2][2]).sqrt() * 2.0;
            [
                (m[2][1] - m[1][2]) / s,
                0.25 * s,
                (m[0][1] + m[1][0]) / s,
                (m[0][2] + m[2][0]) / s,
            ]
        } else if m[1][1] > m[2][2] {
            let s = (1.0 + m[1][1] - m[0][0] - m[2][2]).sqrt() * 2.0;
            [
                (m[0][2] - m[2][0]) / s,
                (m[0][1] + m[1][0]) / s,
                0.25 * s,
                (m[1][2] + m[2][1]) / s,
            ]
        } else {
            let s = (1.0 + m[2][2] - m[0][0] - m[1][1]).sqrt() * 2.0;
            [
                (m[1][0] - m[0][1]) / s,
                (m[0][2] + m[2][0]) / s,
                (m[1][2] + m[2][1]) / s,
                0.25 * s,
            ]
        };
        if q[0] < 0.0 { q.map(|v| -v) } else { q }
    }
}

/// A rigid transform x -> R x + t (a frame's pose in its parent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transform {
    /// The rotation R.
    pub rotation: Mat3,
    /// The translation t.
    pub translation: Vec3,
}

impl Transform {
    /// The identity.
    pub const IDENTITY: Transform = Transform {
        rotation: Mat3::IDENTITY,
        translation: [0.0; 3],
    };

    /// URDF's `<origin xyz rpy>`.
    pub fn from_xyz_rpy(xyz: Vec3, rpy: Vec3) -> Transform {
        Transform {
            rotation: Mat3::from_rpy(rpy),
            translation: xyz,
        }
    }

    /// self * other: first `other`, then `self`.
    #[inline]
    pub fn compose(&self, other: &Transform) -> Transform {
        Transform {
            rotation: self.rotation.mul(&other.rotation),
            translation: add(self.rotation.mul_vec(other.translation), self.translation),
        }
    }

    /// The image of a point.
    #[inline]
    pub fn transform_point(&self, p: Vec3) -> Vec3 {
        add(self.rotation.mul_vec(p), self.translation)
    }

    /// The image of a direction (rotation only).
    #[inline]
    pub fn transform_vector(&self, v: Vec3) -> Vec3 {
        self.rotation.mul_vec(v)
    }

    /// The inverse transform.
    pub fn inverse(&self) -> Transform {
        let rt = self.rotation.transpose();
        Transform {
            rotation: rt,
            translation: scale(rt.mul_vec(self.translation), -1.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &Mat3, b: &Mat3) -> bool {
        a.0.iter()
            .flatten()
            .zip(b.0.iter().flatten())
            .all(|(x, y)| (x - y).abs() < 1e-12)
    }

    #[test]
    fn rpy_is_z_y_x() {
        let rpy: Vec3 = [0.3, -0.7, 1.1];
        let rx = Mat3::from_axis_cos_sin([1.0, 0.0, 0.0], rpy[0].cos(), rpy[0].sin());
        let ry = Mat3::from_axis_cos_sin([0.0, 1.0, 0.0], rpy[1].cos(), rpy[1].sin());
        let rz = Mat3::from_axis_cos_sin([0.0, 0.0, 1.0], rpy[2].cos(), rpy[2].sin());
        assert!(close(&Mat3::from_rpy(rpy), &rz.mul(&ry).mul(&rx)));
    }

    #[test]
    fn quaternion_round_trip_and_normalisation() {
        let r = Mat3::from_rpy([2.9, 0.4, -2.0]);
        let q = r.to_quaternion();
        assert!((q.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(close(&Mat3::from_quaternion(q), &r));
        assert!(close(&Mat3::from_quaternion(q.map(|v| 3.0 * v)), &r));
        assert_eq!(Mat3::from_quaternion([0.0; 4]), Mat3::IDENTITY);
    }

    #[test]
    fn inverse_composes_to_identity() {
        let t = Transform::from_xyz_rpy([1.0, -2.0, 0.5], [0.1, 0.2, 0.3]);
        let id = t.compose(&t.inverse());
        assert!(close(&id.rotation, &Mat3::IDENTITY));
        assert!(norm(id.translation) < 1e-12);
        assert_eq!(cross([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]);
    }
}
