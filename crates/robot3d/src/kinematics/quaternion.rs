//! The unit-norm rows of a robot's floating joints: one row (|q_k|^2 - 1) / 2 per floating
//! joint, a [`Constraint`] to stack with every leaf of a problem whose robot or objects
//! float. Its Jacobian is q_k^T in the quaternion's four columns: full rank everywhere but at
//! the zero quaternion, far from the manifold.

use crate::robot::Robot;
use constraint_manifold::Constraint;

/// The unit-quaternion constraint of a robot's floating joints.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnitQuaternions {
    dof: usize,
    /// Index of each quaternion's w coordinate.
    starts: Vec<usize>,
}

impl UnitQuaternions {
    /// The constraint of `robot`'s floating joints (codim 0 for a robot without any).
    pub fn new(robot: &Robot) -> UnitQuaternions {
        UnitQuaternions {
            dof: robot.dof(),
            starts: robot.floating_starts().iter().map(|s| s + 3).collect(),
        }
    }
}

impl Constraint for UnitQuaternions {
    fn ambient_dim(&self) -> usize {
        self.dof
    }

    fn codim(&self) -> usize {
        self.starts.len()
    }

    fn function(&self, q: &[f64], out: &mut [f64]) {
        for (row, &s) in out.iter_mut().zip(&self.starts) {
            *row = (q[s..s + 4].iter().map(|v| v * v).sum::<f64>() - 1.0) / 2.0;
        }
    }

    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        out.fill(0.0);
        for (row, &s) in self.starts.iter().enumerate() {
            out[row * self.dof + s..row * self.dof + s + 4].copy_from_slice(&q[s..s + 4]);
        }
    }
}
