//! Analytic Jacobians of a point fixed to a link: position rows d p / d q (3 x dof) and
//! orientation rows (3 x dof, the world angular velocity w_j with dR/dq_j = [w_j]x R), both
//! row major as in constraint-manifold. A floating joint's quaternion columns include the
//! normalisation (forward kinematics uses q / |q|), so they are exact off the unit sphere
//! too.

use super::fk::{Frames, KinematicsError};
use crate::math::{Vec3, cross, scale, sub};
use crate::robot::{JointKind, Robot};

/// Buffers for a point Jacobian (see [`Robot::point_jacobian`]), made once per robot.
#[derive(Debug, Clone, PartialEq)]
pub struct PointJacobian {
    /// Position rows, 3 x dof, row major.
    pub position: Vec<f64>,
    /// Orientation rows (world angular velocity), 3 x dof, row major.
    pub orientation: Vec<f64>,
}

impl PointJacobian {
    /// Zeroed buffers for `robot`.
    pub fn new(robot: &Robot) -> PointJacobian {
        PointJacobian {
            position: vec![0.0; 3 * robot.dof()],
            orientation: vec![0.0; 3 * robot.dof()],
        }
    }

    /// Fills the buffers with the Jacobian of `point` (in the frame of `link`) at `q`,
    /// whose link poses `frames` holds.
    pub fn compute(
        &mut self,
        robot: &Robot,
        q: &[f64],
        frames: &Frames,
        link: usize,
        point: Vec3,
    ) -> Result<(), KinematicsError> {
        robot.point_jacobian(
            q,
            frames,
            link,
            point,
            &mut self.position,
            &mut self.orientation,
        )
    }
}

impl Robot {
    /// Writes the Jacobian of `point` (coordinates in the frame of `link`) at `q` into
    /// `position` and `orientation` (each 3 x dof, row major; entry (i, j) at `i * dof + j`).
    /// `frames` must hold the forward kinematics of the same `q`.
    pub fn point_jacobian(
        &self,
        q: &[f64],
        frames: &Frames,
        link: usize,
        point: Vec3,
        position: &mut [f64],
        orientation: &mut [f64],
    ) -> Result<(), KinematicsError> {
        self.check(q, frames)?;
        if link >= self.links.len() {
            return Err(KinematicsError::Link {
                link,
                links: self.links.len(),
            });
        }
        let n = self.dof();
        if position.len() != 3 * n || orientation.len() != 3 * n {
            return Err(KinematicsError::Dimension {
                expected: 3 * n,
                got: position.len().min(orientation.len()),
            });
        }
        position.fill(0.0);
        orientation.fill(0.0);
        let p = frames.poses[link].transform_point(point);
        let mut put = |col: usize, lin: Vec3, ang: Vec3| {
            for r in 0..3 {
                position[r * n + col] = lin[r];
                orientation[r * n + col] = ang[r];
            }
        };
        for &j in &self.chains[link] {
            let joint = &self.joints[j];
            let child = &frames.poses[joint.child];
            let col = joint.first_coordinate;
            match joint.kind {
                JointKind::Revolute | JointKind::Continuous => {
                    // A coordinate axis' image is a column of the child's rotation.
                    let axis = match self.plans[j].axis {
                        Some((a, sign)) => scale(child.rotation.column(a.index()), sign),
                        None => child.transform_vector(joint.axis),
                    };
                    put(col, cross(axis, sub(p, child.translation)), axis);
                }
                JointKind::Prismatic => {
                    put(col, child.transform_vector(joint.axis), [0.0; 3]);
                }
                JointKind::Floating => {
                    let frame = frames.poses[joint.parent]
                        .rotation
                        .mul(&joint.origin.rotation);
                    for k in 0..3 {
                        put(col + k, frame.column(k), [0.0; 3]);
                    }
                    let quat = [q[col + 3], q[col + 4], q[col + 5], q[col + 6]];
                    let arm = sub(p, child.translation);
                    for (k, w) in quaternion_rates(quat).into_iter().enumerate() {
                        let w = frame.mul_vec(w);
                        put(col + 3 + k, cross(w, arm), w);
                    }
                }
                JointKind::Fixed => {}
            }
        }
        Ok(())
    }
}

/// The angular velocity (in the joint frame) of the rotation of q / |q| per unit change of
/// each quaternion component w, x, y, z: (2 / |q|) E(q / |q|) e_k; zero for a zero q.
fn quaternion_rates(q: [f64; 4]) -> [Vec3; 4] {
    let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    if !(n > 0.0 && n.is_finite()) {
        return [[0.0; 3]; 4];
    }
    let [w, x, y, z] = scale4(q, 1.0 / n);
    let s = 2.0 / n;
    [
        scale([-x, -y, -z], s),
        scale([w, z, -y], s),
        scale([-z, w, x], s),
        scale([y, -x, w], s),
    ]
}

fn scale4(q: [f64; 4], s: f64) -> [f64; 4] {
    q.map(|v| v * s)
}
