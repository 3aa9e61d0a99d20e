//! Checking an analytic Jacobian against central finite differences, reporting the worst
//! entry; every constraint in the workspace is tested with it.

use crate::constraint::{Constraint, finite_difference_jacobian};

/// Comparison of an analytic Jacobian with finite differences at one configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct JacobianReport {
    /// Largest |analytic - numeric| / max(1, |numeric|) over all entries.
    pub max_error: f64,
    /// Row (equation) of the worst entry.
    pub row: usize,
    /// Column (coordinate) of the worst entry.
    pub col: usize,
    /// The analytic value there.
    pub analytic: f64,
    /// The finite-difference value there.
    pub numeric: f64,
}

impl JacobianReport {
    /// Whether the worst error is at most `tol` (and not NaN).
    pub fn within(&self, tol: f64) -> bool {
        self.max_error <= tol
    }
}

impl std::fmt::Display for JacobianReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "worst Jacobian entry ({}, {}): analytic {:.6e}, finite difference {:.6e}, error {:.3e}",
            self.row, self.col, self.analytic, self.numeric, self.max_error
        )
    }
}

/// Compares `c.jacobian(q)` with [`finite_difference_jacobian`]. A NaN in either counts as
/// an infinite error. Returns `None` when q has the wrong dimension.
pub fn check_jacobian<C: Constraint + ?Sized>(c: &C, q: &[f64]) -> Option<JacobianReport> {
    let n = c.ambient_dim();
    let k = c.codim();
    if q.len() != n {
        return None;
    }
    let mut analytic = vec![0.0; k * n];
    let mut numeric = vec![0.0; k * n];
    c.jacobian(q, &mut analytic);
    finite_difference_jacobian(c, q, &mut numeric);
    let mut report = JacobianReport {
        max_error: 0.0,
        row: 0,
        col: 0,
        analytic: analytic.first().copied().unwrap_or(0.0),
        numeric: numeric.first().copied().unwrap_or(0.0),
    };
    for (idx, (a, b)) in analytic.iter().zip(&numeric).enumerate() {
        let err = (a - b).abs() / b.abs().max(1.0);
        let err = if err.is_nan() { f64::INFINITY } else { err };
        if err > report.max_error {
            report = JacobianReport {
                max_error: err,
                row: idx / n,
                col: idx % n,
                analytic: *a,
                numeric: *b,
            };
        }
    }
    Some(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A constraint whose "analytic" Jacobian has a deliberate error in entry (0, 1).
    struct Wrong;
    impl Constraint for Wrong {
        fn ambient_dim(&self) -> usize {
            2
        }
        fn codim(&self) -> usize {
            1
        }
        fn function(&self, q: &[f64], out: &mut [f64]) {
            out[0] = q[0] * q[1];
        }
        fn jacobian(&self, q: &[f64], out: &mut [f64]) {
            out[0] = q[1];
            out[1] = 2.0 * q[0];
        }
    }

    #[test]
    fn finds_the_wrong_entry() {
        let r = check_jacobian(&Wrong, &[1.5, 0.5]).unwrap();
        assert_eq!((r.row, r.col), (0, 1));
        assert!((r.analytic - 3.0).abs() < 1e-12);
        assert!((r.numeric - 1.5).abs() < 1e-8);
        assert!(!r.within(1e-3));
        assert!(r.to_string().contains("(0, 1)"));
        assert!(check_jacobian(&Wrong, &[1.0]).is_none());
    }
}
