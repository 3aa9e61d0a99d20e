//! The [`Constraint`] trait: a smooth function F: R^n -> R^k whose zero set is a manifold,
//! its Jacobian (with a central finite-difference default), blanket implementations for
//! references and smart pointers, and the check that a configuration passed in has the
//! constraint's ambient dimension.

use std::sync::Arc;

/// Largest dimensions for which the finite-difference default works on stack buffers only.
const STACK_DIM: usize = 32;

/// A smooth constraint function F: R^n -> R^k; a configuration q satisfies it when
/// ||F(q)|| <= tolerance.
///
/// Implementors supply [`function`](Constraint::function) and, preferably, an analytic
/// [`jacobian`](Constraint::jacobian); the default Jacobian is a central finite difference
/// (see [`finite_difference_jacobian`]). Slices passed in always have the lengths
/// `ambient_dim()` (for `q`), `codim()` (for F) and `codim() * ambient_dim()` (for J, row
/// major: entry (i, j) = dF_i/dq_j is `out[i * n + j]`); callers in this workspace check
/// this before calling, so implementations may index without further checks.
pub trait Constraint {
    /// Dimension n of the ambient space.
    fn ambient_dim(&self) -> usize;

    /// Number k of scalar equations (the co-dimension of the manifold when J has full rank).
    fn codim(&self) -> usize;

    /// Writes F(q) into `out` (length k).
    fn function(&self, q: &[f64], out: &mut [f64]);

    /// Writes the k x n Jacobian of F at q into `out`, row major.
    ///
    /// The default is [`finite_difference_jacobian`]; override it with the analytic Jacobian
    /// whenever you have one (and check it with [`check_jacobian`](crate::check_jacobian)).
    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        finite_difference_jacobian(self, q, out);
    }

    /// Writes F(q) into `f` and, when that is cheap, J(q) into `jacobian`; returns whether
    /// it wrote J. The projector calls it after every Newton step, when it does not yet
    /// know whether it will need J there, and asks for [`jacobian`](Constraint::jacobian)
    /// separately when this returned false.
    ///
    /// The default writes F only and returns false. Override it when one evaluation of both
    /// costs little more than F alone (both from one forward-kinematics pass, say); the
    /// values must be those of `function` and `jacobian`, bit for bit, so that a projection
    /// does not depend on which path computed them.
    fn function_and_jacobian(&self, q: &[f64], f: &mut [f64], _jacobian: &mut [f64]) -> bool {
        self.function(q, f);
        false
    }

    /// As [`function_and_jacobian`](Constraint::function_and_jacobian), but J is not wanted
    /// when `||F(q)|| <= tolerance` (with [`norm`]'s value): there the projector has
    /// converged and would throw J away. Returns whether it wrote J.
    ///
    /// The default is `function_and_jacobian`. Override it when the Jacobian costs something
    /// on top of F even from a shared evaluation (rows of point Jacobians, a backward pass
    /// over a chain): compute F, and the rest only when `!(norm(f) <= tolerance)` (so a NaN
    /// residual still gets its Jacobian, as from `function_and_jacobian`). F and J must be
    /// bit for bit those of `function` and `jacobian`.
    fn function_and_jacobian_unless_within(
        &self,
        q: &[f64],
        f: &mut [f64],
        jacobian: &mut [f64],
        _tolerance: f64,
    ) -> bool {
        self.function_and_jacobian(q, f, jacobian)
    }
}

/// A configuration whose length is not the constraint's ambient dimension (each public
/// function taking one turns it into its own error's `DimensionMismatch`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Mismatch {
    /// The constraint's ambient dimension.
    pub(crate) expected: usize,
    /// Length of the slice passed in.
    pub(crate) found: usize,
}

/// The ambient dimension n of `c`, checked against the configuration `q` passed in.
pub(crate) fn checked_ambient<C: Constraint + ?Sized>(c: &C, q: &[f64]) -> Result<usize, Mismatch> {
    let n = c.ambient_dim();
    if q.len() == n {
        Ok(n)
    } else {
        Err(Mismatch {
            expected: n,
            found: q.len(),
        })
    }
}

/// Central finite-difference Jacobian of `c` at `q`, row major into `out`.
///
/// Step rule: coordinate j is perturbed by h_j = eps^(1/3) * max(1, |q_j|), with eps the
/// machine epsilon of f64 (h is about 6.1e-6 for |q_j| <= 1), which balances truncation
/// (O(h^2)) and rounding (O(eps / h)) error for a central difference. The step actually used
/// is (q_j + h_j) - (q_j - h_j), so the representation error of q_j ± h_j cancels.
/// Works on stack buffers when n and k are at most 32, else allocates.
pub fn finite_difference_jacobian<C: Constraint + ?Sized>(c: &C, q: &[f64], out: &mut [f64]) {
    let n = c.ambient_dim();
    let k = c.codim();
    if n <= STACK_DIM && k <= STACK_DIM {
        let mut x = [0.0; STACK_DIM];
        let mut fp = [0.0; STACK_DIM];
        let mut fm = [0.0; STACK_DIM];
        fd_into(c, q, out, &mut x[..n], &mut fp[..k], &mut fm[..k]);
    } else {
        let mut x = vec![0.0; n];
        let mut fp = vec![0.0; k];
        let mut fm = vec![0.0; k];
        fd_into(c, q, out, &mut x, &mut fp, &mut fm);
    }
}

fn fd_into<C: Constraint + ?Sized>(
    c: &C,
    q: &[f64],
    out: &mut [f64],
    x: &mut [f64],
    fp: &mut [f64],
    fm: &mut [f64],
) {
    let n = x.len();
    let cbrt_eps = f64::EPSILON.cbrt();
    x.copy_from_slice(&q[..n]);
    for j in 0..n {
        let h = cbrt_eps * q[j].abs().max(1.0);
        let plus = q[j] + h;
        let minus = q[j] - h;
        x[j] = plus;
        c.function(x, fp);
        x[j] = minus;
        c.function(x, fm);
        x[j] = q[j];
        let width = plus - minus;
        for (i, (a, b)) in fp.iter().zip(fm.iter()).enumerate() {
            out[i * n + j] = (a - b) / width;
        }
    }
}

/// Forwards every method of [`Constraint`] through a pointer type.
macro_rules! forward_constraint {
    ($($ptr:ty),*) => {$(
        impl<T: Constraint + ?Sized> Constraint for $ptr {
            fn ambient_dim(&self) -> usize {
                (**self).ambient_dim()
            }
            fn codim(&self) -> usize {
                (**self).codim()
            }
            fn function(&self, q: &[f64], out: &mut [f64]) {
                (**self).function(q, out);
            }
            fn jacobian(&self, q: &[f64], out: &mut [f64]) {
                (**self).jacobian(q, out);
            }
            fn function_and_jacobian(&self, q: &[f64], f: &mut [f64], j: &mut [f64]) -> bool {
                (**self).function_and_jacobian(q, f, j)
            }
            fn function_and_jacobian_unless_within(
                &self,
                q: &[f64],
                f: &mut [f64],
                j: &mut [f64],
                tolerance: f64,
            ) -> bool {
                (**self).function_and_jacobian_unless_within(q, f, j, tolerance)
            }
        }
    )*};
}

forward_constraint!(&T, Box<T>, Arc<T>);

/// Euclidean norm of a vector.
pub fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// F(x, y) = (x^2 y, sin x + y^3): no analytic Jacobian, so the default is used.
    struct Curvy;
    impl Constraint for Curvy {
        fn ambient_dim(&self) -> usize {
            2
        }
        fn codim(&self) -> usize {
            2
        }
        fn function(&self, q: &[f64], out: &mut [f64]) {
            out[0] = q[0] * q[0] * q[1];
            out[1] = q[0].sin() + q[1].powi(3);
        }
    }

    #[test]
    fn finite_difference_matches_hand_jacobian() {
        let q = [0.7, -1.3];
        let mut j = [0.0; 4];
        Curvy.jacobian(&q, &mut j);
        let exact = [
            2.0 * q[0] * q[1],
            q[0] * q[0],
            q[0].cos(),
            3.0 * q[1] * q[1],
        ];
        for (a, b) in j.iter().zip(exact) {
            assert!((a - b).abs() < 1e-8, "{a} vs {b}");
        }
    }

    #[test]
    fn blanket_impls_forward() {
        let boxed: Box<dyn Constraint> = Box::new(Curvy);
        let arc: Arc<dyn Constraint> = Arc::new(Curvy);
        let mut a = [0.0; 2];
        let mut b = [0.0; 2];
        boxed.function(&[1.0, 2.0], &mut a);
        let by_ref: &dyn Constraint = &arc;
        by_ref.function(&[1.0, 2.0], &mut b);
        assert_eq!(a, b);
        assert_eq!(boxed.codim(), 2);
    }
}
