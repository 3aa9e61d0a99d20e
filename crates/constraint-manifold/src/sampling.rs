//! Sampling on a manifold: draw an ambient configuration (uniform in the bounds, or near a
//! point), project it, bring angles into the box by whole turns ([`Bounds::wrap_into`]), and
//! reject failures and out-of-bounds results.

use crate::bounds::Bounds;
use crate::constraint::Constraint;
use crate::projection::Projector;
use rand::Rng;
use thiserror::Error;

/// Why no sample on the manifold was produced.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum SamplingError {
    /// Bounds, constraint and output buffer disagree on the dimension.
    #[error("dimension mismatch: constraint {constraint}, bounds {bounds}, output {output}")]
    DimensionMismatch {
        /// The constraint's ambient dimension.
        constraint: usize,
        /// The bounds' dimension.
        bounds: usize,
        /// Length of the output slice.
        output: usize,
    },
    /// Every attempt failed to project or landed outside the bounds.
    #[error("no sample on the manifold within {attempts} attempts")]
    Exhausted {
        /// Attempts made.
        attempts: usize,
    },
}

fn check_dims<C: Constraint + ?Sized>(
    c: &C,
    bounds: &Bounds,
    out: &[f64],
) -> Result<(), SamplingError> {
    if c.ambient_dim() != bounds.dim() || out.len() != bounds.dim() {
        return Err(SamplingError::DimensionMismatch {
            constraint: c.ambient_dim(),
            bounds: bounds.dim(),
            output: out.len(),
        });
    }
    Ok(())
}

/// Samples uniformly in `bounds` and projects onto `c`, up to `attempts` times; on success
/// `out` holds a configuration on the manifold inside the bounds (angles wrapped by whole
/// turns, see [`Bounds::wrap_into`]) and the number of attempts used is returned.
pub fn sample_on_manifold<C: Constraint + ?Sized, R: Rng + ?Sized>(
    c: &C,
    projector: &mut Projector,
    bounds: &Bounds,
    rng: &mut R,
    attempts: usize,
    out: &mut [f64],
) -> Result<usize, SamplingError> {
    check_dims(c, bounds, out)?;
    for attempt in 1..=attempts {
        bounds.sample_uniform(rng, out);
        if projector.project(c, out).is_ok() && bounds.wrap_into(out) {
            return Ok(attempt);
        }
    }
    Err(SamplingError::Exhausted { attempts })
}

/// Where near samples come from: the box of half-width `radius` (per coordinate) around
/// `center`, clipped to the bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Neighbourhood<'a> {
    /// The point the samples are drawn around.
    pub center: &'a [f64],
    /// Half-width of the box, per coordinate.
    pub radius: f64,
}

/// Samples uniformly in the `near` box (clipped to `bounds`) and projects onto `c`, up to
/// `attempts` times; on success `out` holds a configuration on the manifold inside the
/// bounds and the number of attempts used is returned.
pub fn sample_near_on_manifold<C: Constraint + ?Sized, R: Rng + ?Sized>(
    c: &C,
    projector: &mut Projector,
    bounds: &Bounds,
    near: Neighbourhood<'_>,
    rng: &mut R,
    attempts: usize,
    out: &mut [f64],
) -> Result<usize, SamplingError> {
    check_dims(c, bounds, out)?;
    if near.center.len() != bounds.dim() {
        return Err(SamplingError::DimensionMismatch {
            constraint: c.ambient_dim(),
            bounds: bounds.dim(),
            output: near.center.len(),
        });
    }
    for attempt in 1..=attempts {
        bounds.sample_near(rng, near.center, near.radius, out);
        if projector.project(c, out).is_ok() && bounds.wrap_into(out) {
            return Ok(attempt);
        }
    }
    Err(SamplingError::Exhausted { attempts })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::example_constraints::Sphere;
    use rand::SeedableRng;

    #[test]
    fn samples_are_on_the_sphere_and_in_bounds() {
        let s = Sphere::unit(3);
        let b = Bounds::cube(3, -2.0, 2.0).unwrap();
        let mut p = Projector::default();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let mut q = [0.0; 3];
        for _ in 0..200 {
            sample_on_manifold(&s, &mut p, &b, &mut rng, 10, &mut q).unwrap();
            assert!(p.satisfies(&s, &q) && b.contains(&q));
            let c = q;
            let near = Neighbourhood {
                center: &c,
                radius: 0.1,
            };
            sample_near_on_manifold(&s, &mut p, &b, near, &mut rng, 10, &mut q).unwrap();
            assert!(p.satisfies(&s, &q));
            let d: f64 = c
                .iter()
                .zip(&q)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                .sqrt();
            assert!(d < 0.5, "near sample jumped {d}");
        }
    }

    #[test]
    fn unreachable_manifold_exhausts() {
        // Sphere of radius 5 does not meet the box [-1, 1]^3.
        let s = Sphere::new(vec![0.0; 3], 5.0).unwrap();
        let b = Bounds::cube(3, -1.0, 1.0).unwrap();
        let mut p = Projector::default();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let mut q = [0.0; 3];
        assert_eq!(
            sample_on_manifold(&s, &mut p, &b, &mut rng, 5, &mut q),
            Err(SamplingError::Exhausted { attempts: 5 })
        );
        let mut short = [0.0; 2];
        assert!(matches!(
            sample_on_manifold(&s, &mut p, &b, &mut rng, 5, &mut short),
            Err(SamplingError::DimensionMismatch { .. })
        ));
    }
}
