//! Tangent spaces: an orthonormal basis of the null space of J(q), the directions in which
//! a configuration can move while staying on the manifold to first order.

use crate::constraint::{Constraint, Mismatch, checked_ambient};
use faer::Mat;
use thiserror::Error;

/// Why a tangent basis could not be computed.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum TangentError {
    /// `q` does not have the constraint's ambient dimension.
    #[error("configuration has {found} coordinates, the constraint expects {expected}")]
    DimensionMismatch {
        /// The constraint's ambient dimension.
        expected: usize,
        /// Length of the slice passed in.
        found: usize,
    },
    /// The Jacobian contains NaN or infinity.
    #[error("Jacobian is not finite at this configuration")]
    NonFinite,
    /// The SVD did not converge.
    #[error("singular value decomposition did not converge")]
    Decomposition,
}

/// An orthonormal basis of the tangent space at a point, stored vector by vector.
#[derive(Debug, Clone, PartialEq)]
pub struct TangentBasis {
    ambient: usize,
    vectors: Vec<f64>,
}

impl TangentBasis {
    /// Dimension of the tangent space (n minus the rank of J).
    pub fn dim(&self) -> usize {
        self.vectors.len().checked_div(self.ambient).unwrap_or(0)
    }

    /// Ambient dimension n of each vector.
    pub fn ambient_dim(&self) -> usize {
        self.ambient
    }

    /// The i-th basis vector (length n). Panics if i >= dim().
    pub fn vector(&self, i: usize) -> &[f64] {
        &self.vectors[i * self.ambient..(i + 1) * self.ambient]
    }

    /// Iterates over the basis vectors.
    pub fn vectors(&self) -> impl Iterator<Item = &[f64]> {
        self.vectors.chunks_exact(self.ambient.max(1))
    }
}

/// The null space of J(q) by a full SVD (faer); singular values below 1e-10 of the largest
/// count as zero, so the dimension reflects the numerical rank of J.
pub fn tangent_basis<C: Constraint + ?Sized>(
    c: &C,
    q: &[f64],
) -> Result<TangentBasis, TangentError> {
    let n = checked_ambient(c, q).map_err(|Mismatch { expected, found }| {
        TangentError::DimensionMismatch { expected, found }
    })?;
    let k = c.codim();
    let mut jac = vec![0.0; k * n];
    c.jacobian(q, &mut jac);
    if jac.iter().any(|x| !x.is_finite()) {
        return Err(TangentError::NonFinite);
    }
    if k == 0 {
        let mut vectors = vec![0.0; n * n];
        for i in 0..n {
            vectors[i * n + i] = 1.0;
        }
        return Ok(TangentBasis {
            ambient: n,
            vectors,
        });
    }
    let j = Mat::<f64>::from_fn(k, n, |r, col| jac[r * n + col]);
    let svd = j.svd().map_err(|_| TangentError::Decomposition)?;
    let s = svd.S().column_vector();
    let smax = if s.nrows() > 0 { s[0] } else { 0.0 };
    let rank = (0..s.nrows())
        .filter(|&i| smax > 0.0 && s[i] > 1e-10 * smax)
        .count();
    let v = svd.V();
    let mut vectors = Vec::with_capacity((n - rank) * n);
    for col in rank..n {
        vectors.extend((0..n).map(|row| v[(row, col)]));
    }
    Ok(TangentBasis {
        ambient: n,
        vectors,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::example_constraints::{PlanarChain, Sphere};

    fn dot(a: &[f64], b: &[f64]) -> f64 {
        a.iter().zip(b).map(|(x, y)| x * y).sum()
    }

    #[test]
    fn sphere_tangent_is_orthogonal_to_normal() {
        let q = [0.6, 0.0, 0.8];
        let t = tangent_basis(&Sphere::unit(3), &q).unwrap();
        assert_eq!(t.dim(), 2);
        for (i, v) in t.vectors().enumerate() {
            assert!(dot(v, &q).abs() < 1e-12);
            assert!((dot(v, v) - 1.0).abs() < 1e-12);
            for w in t.vectors().skip(i + 1) {
                assert!(dot(v, w).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn chain_tangent_spans_null_space() {
        let chain = PlanarChain::tip_on_line(5, 0.2, 0.2).unwrap();
        let q = [0.1, -0.3, 0.4, 0.2, 1.0];
        let t = tangent_basis(&chain, &q).unwrap();
        assert_eq!(t.dim(), 4);
        let mut j = [0.0; 5];
        chain.jacobian(&q, &mut j);
        for v in t.vectors() {
            assert!(dot(v, &j).abs() < 1e-12);
        }
    }

    #[test]
    fn degenerate_jacobian_widens_tangent() {
        // At the sphere's centre J = 0: the whole space is tangent to first order.
        let t = tangent_basis(&Sphere::unit(3), &[0.0; 3]).unwrap();
        assert_eq!(t.dim(), 3);
        assert!(tangent_basis(&Sphere::unit(3), &[0.0; 2]).is_err());
    }
}
