//! Newton projection onto a constraint manifold: the [`Projector`] with its configuration,
//! reusable scratch buffers, work counters and typed failures, and the per-call
//! [`ProjectionOptions`] (damping, a step limit, joint limits kept during the iteration).

use crate::bounds::{Bounds, CoordinateKind};
use crate::check::finite_above;
use crate::constraint::{Constraint, Mismatch, checked_ambient, norm};
use crate::min_norm::damped_step;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Settings of Newton projection.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ProjectionConfig {
    /// q satisfies the constraint when ||F(q)|| <= tolerance. Default 1e-4 (as OMPL).
    pub tolerance: f64,
    /// Newton iterations before giving up. Default 50.
    pub max_iterations: usize,
    /// Projection fails as diverged when ||F|| exceeds this multiple of
    /// max(1, ||F(q0)||). Default 1e6.
    pub divergence_factor: f64,
}

impl Default for ProjectionConfig {
    fn default() -> Self {
        Self {
            tolerance: 1e-4,
            max_iterations: 50,
            divergence_factor: 1e6,
        }
    }
}

/// How one projection steps, chosen per call ([`Projector::project_with`]); the default is
/// the plain Newton iteration of [`Projector::project`].
#[derive(Debug, Clone, Copy, Default)]
pub struct ProjectionOptions<'b> {
    /// Relative damping of the least-squares step (Levenberg-Marquardt) where the
    /// minimum-norm Newton step would need the SVD (more than [`SMALL_CODIM`] rows, or
    /// dependent rows, as where two stacked leaves share a row):
    /// J^T (J J^T + mu I)^-1 F with mu = `damping` min(1, ||F||) times the largest squared
    /// row norm of J (shrinking with the residual, so the last steps are nearly Newton's),
    /// by a Cholesky of up to [`DAMPED_CODIM`] rows. 0: always the minimum-norm step. The
    /// damping also shortens steps where J is nearly singular (an arm stretched out)
    /// instead of letting them jump.
    ///
    /// [`SMALL_CODIM`]: crate::SMALL_CODIM
    /// [`DAMPED_CODIM`]: crate::DAMPED_CODIM
    pub damping: f64,
    /// Longest step (Euclidean norm in the ambient space); a longer one is scaled down to
    /// it. `None`: no limit.
    pub max_step: Option<f64>,
    /// Keep every revolute coordinate of these bounds within its limits during the
    /// iteration: after each step it is brought in by whole turns where one fits and
    /// clamped to its nearer limit otherwise, and a coordinate held at a limit that the
    /// next step would push past is left out of that step (its Jacobian column is
    /// zeroed), so the other coordinates do the work. Linear and continuous coordinates
    /// are untouched (a box without revolute coordinates projects as without bounds).
    pub limits: Option<&'b Bounds>,
}

/// A [`ProjectionConfig`] value that cannot be used.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ProjectionConfigError {
    /// The tolerance must be finite and strictly positive.
    #[error("projection tolerance must be finite and > 0, got {0}")]
    Tolerance(f64),
    /// At least one Newton iteration is needed.
    #[error("projection max_iterations must be at least 1")]
    MaxIterations,
    /// The divergence factor must be finite and > 1.
    #[error("projection divergence_factor must be finite and > 1, got {0}")]
    DivergenceFactor(f64),
}

impl ProjectionConfig {
    /// Checks every field; see [`ProjectionConfigError`].
    pub fn validate(&self) -> Result<(), ProjectionConfigError> {
        finite_above(self.tolerance, 0.0, ProjectionConfigError::Tolerance)?;
        if self.max_iterations == 0 {
            return Err(ProjectionConfigError::MaxIterations);
        }
        finite_above(
            self.divergence_factor,
            1.0,
            ProjectionConfigError::DivergenceFactor,
        )
    }
}

/// Why a projection failed. The configuration passed in is then left at an unspecified
/// (possibly non-finite) value: project a copy when the original matters.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ProjectionError {
    /// `q` does not have the constraint's ambient dimension.
    #[error("configuration has {found} coordinates, the constraint expects {expected}")]
    DimensionMismatch {
        /// The constraint's ambient dimension.
        expected: usize,
        /// Length of the slice passed in.
        found: usize,
    },
    /// The starting configuration contains NaN or infinity.
    #[error("starting configuration is not finite")]
    NonFiniteInput,
    /// F, J or the Newton step became NaN or infinite.
    #[error("F, its Jacobian or the Newton step became non-finite at iteration {iteration}")]
    NonFinite {
        /// Iteration at which it happened (0 = at the start).
        iteration: usize,
    },
    /// J has no rank in the direction of F (e.g. the sphere's centre): no step reduces ||F||.
    #[error("Jacobian is singular at iteration {iteration} (residual {residual:.3e})")]
    Singular {
        /// Iteration at which the step vanished.
        iteration: usize,
        /// ||F|| there.
        residual: f64,
    },
    /// ||F|| grew beyond the divergence bound.
    #[error("projection diverged at iteration {iteration} (residual {residual:.3e})")]
    Diverged {
        /// Iteration at which the bound was crossed.
        iteration: usize,
        /// ||F|| there.
        residual: f64,
    },
    /// The iteration budget ran out with ||F|| still above tolerance.
    #[error("projection did not converge in {iterations} iterations (residual {residual:.3e})")]
    NotConverged {
        /// Iterations performed.
        iterations: usize,
        /// Final ||F||.
        residual: f64,
    },
}

/// What a successful projection did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projected {
    /// Newton steps taken (0 when q already satisfied the constraint).
    pub iterations: usize,
    /// Final ||F(q)||, at most the tolerance.
    pub residual: f64,
}

/// Work counters of a [`Projector`], for planner statistics.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ProjectionStats {
    /// Calls to [`Projector::project`].
    pub projections: u64,
    /// Calls that failed.
    pub failures: u64,
    /// Newton steps over all calls.
    pub newton_steps: u64,
}

/// Newton-Raphson projection q <- q - J(q)^+ F(q) with reusable scratch buffers.
///
/// One projector serves constraints of any size; its buffers grow to the largest seen and
/// are then reused, so projection does not allocate in steady state (except on the SVD
/// fallback for rank-deficient or large systems).
#[derive(Debug, Clone)]
pub struct Projector {
    config: ProjectionConfig,
    residual: Vec<f64>,
    jacobian: Vec<f64>,
    step: Vec<f64>,
    stats: ProjectionStats,
}

impl Default for Projector {
    fn default() -> Self {
        Self::with_valid_config(ProjectionConfig::default())
    }
}

impl Projector {
    /// A projector with the given settings, after validating them.
    pub fn new(config: ProjectionConfig) -> Result<Self, ProjectionConfigError> {
        config.validate()?;
        Ok(Self::with_valid_config(config))
    }

    fn with_valid_config(config: ProjectionConfig) -> Self {
        Self {
            config,
            residual: Vec::new(),
            jacobian: Vec::new(),
            step: Vec::new(),
            stats: ProjectionStats::default(),
        }
    }

    /// The settings in use.
    pub fn config(&self) -> &ProjectionConfig {
        &self.config
    }

    /// Work done so far.
    pub fn stats(&self) -> ProjectionStats {
        self.stats
    }

    /// Resets the work counters to zero.
    pub fn reset_stats(&mut self) {
        self.stats = ProjectionStats::default();
    }

    /// ||F(q)|| for `c`, using the projector's buffers. Returns NaN when q has the wrong
    /// dimension.
    pub fn residual_norm<C: Constraint + ?Sized>(&mut self, c: &C, q: &[f64]) -> f64 {
        if q.len() != c.ambient_dim() {
            return f64::NAN;
        }
        self.residual.resize(c.codim(), 0.0);
        c.function(q, &mut self.residual);
        norm(&self.residual)
    }

    /// Whether ||F(q)|| <= tolerance.
    pub fn satisfies<C: Constraint + ?Sized>(&mut self, c: &C, q: &[f64]) -> bool {
        self.residual_norm(c, q) <= self.config.tolerance
    }

    /// Projects `q` in place onto the zero set of `c`.
    ///
    /// Success means ||F(q)|| <= tolerance and every coordinate of q finite; bounds and
    /// validity are the caller's business.
    pub fn project<C: Constraint + ?Sized>(
        &mut self,
        c: &C,
        q: &mut [f64],
    ) -> Result<Projected, ProjectionError> {
        self.project_with(c, q, &ProjectionOptions::default())
    }

    /// [`project`](Self::project) with the step rule of `options` (damping, a step limit,
    /// revolute limits kept during the iteration). Success means the same as there; with
    /// `options.limits` every revolute coordinate of q is also within its limits.
    pub fn project_with<C: Constraint + ?Sized>(
        &mut self,
        c: &C,
        q: &mut [f64],
        options: &ProjectionOptions<'_>,
    ) -> Result<Projected, ProjectionError> {
        self.stats.projections += 1;
        let out = self.project_inner(c, q, options);
        if out.is_err() {
            self.stats.failures += 1;
        }
        out
    }

    fn project_inner<C: Constraint + ?Sized>(
        &mut self,
        c: &C,
        q: &mut [f64],
        options: &ProjectionOptions<'_>,
    ) -> Result<Projected, ProjectionError> {
        let n = checked_ambient(c, q).map_err(|Mismatch { expected, found }| {
            ProjectionError::DimensionMismatch { expected, found }
        })?;
        let k = c.codim();
        if q.iter().any(|x| !x.is_finite()) {
            return Err(ProjectionError::NonFiniteInput);
        }
        self.residual.resize(k, 0.0);
        self.jacobian.resize(k * n, 0.0);
        self.step.resize(n, 0.0);
        let tol = self.config.tolerance;
        let limits = options.limits.filter(|b| b.dim() == n && has_revolute(b));
        if let Some(b) = limits {
            b.hold_revolute(q);
        }
        // Whether `self.jacobian` already holds J(q) (from a fused evaluation). J is not asked
        // for where ||F|| <= tol: the loop returns there before using it.
        let mut have_jacobian =
            c.function_and_jacobian_unless_within(q, &mut self.residual, &mut self.jacobian, tol);
        let mut r = norm(&self.residual);
        let bound = self.config.divergence_factor * r.max(1.0);
        for iteration in 0..self.config.max_iterations {
            if !r.is_finite() {
                return Err(ProjectionError::NonFinite { iteration });
            }
            if r <= tol {
                return Ok(Projected {
                    iterations: iteration,
                    residual: r,
                });
            }
            if r > bound {
                return Err(ProjectionError::Diverged {
                    iteration,
                    residual: r,
                });
            }
            if !have_jacobian {
                c.jacobian(q, &mut self.jacobian);
            }
            if self.jacobian.iter().any(|x| !x.is_finite()) {
                return Err(ProjectionError::NonFinite { iteration });
            }
            // Levenberg-Marquardt damping shrinks with the residual (mu ~ ||F||, Fan and
            // Yuan), so the last steps are Newton steps and convergence stays fast.
            let damping = options.damping * r.min(1.0);
            damped_step(
                k,
                n,
                &self.jacobian,
                &self.residual,
                &mut self.step,
                damping,
            );
            if let Some(b) = limits
                && block_limited(b, q, &self.step, k, &mut self.jacobian)
            {
                damped_step(
                    k,
                    n,
                    &self.jacobian,
                    &self.residual,
                    &mut self.step,
                    damping,
                );
            }
            if let Some(max) = options.max_step {
                let len = norm(&self.step);
                if len > max {
                    let s = max / len;
                    self.step.iter_mut().for_each(|x| *x *= s);
                }
            }
            let mut moved = 0.0;
            for (qi, si) in q.iter_mut().zip(&self.step) {
                *qi -= si;
                moved += si * si;
            }
            if !moved.is_finite() {
                return Err(ProjectionError::NonFinite { iteration });
            }
            if moved == 0.0 {
                return Err(ProjectionError::Singular {
                    iteration,
                    residual: r,
                });
            }
            if let Some(b) = limits {
                b.hold_revolute(q);
            }
            self.stats.newton_steps += 1;
            have_jacobian = c.function_and_jacobian_unless_within(
                q,
                &mut self.residual,
                &mut self.jacobian,
                tol,
            );
            r = norm(&self.residual);
        }
        let iterations = self.config.max_iterations;
        if r.is_finite() && r <= tol {
            Ok(Projected {
                iterations,
                residual: r,
            })
        } else if !r.is_finite() {
            Err(ProjectionError::NonFinite {
                iteration: iterations,
            })
        } else {
            Err(ProjectionError::NotConverged {
                iterations,
                residual: r,
            })
        }
    }
}

/// Whether `b` has a revolute coordinate.
fn has_revolute(b: &Bounds) -> bool {
    b.kinds().contains(&CoordinateKind::Revolute)
}

/// Zeroes the Jacobian columns (row-major, `k` rows) of the revolute coordinates that sit
/// at a limit which the step `q - step` would push past; says whether it zeroed any.
fn block_limited(b: &Bounds, q: &[f64], step: &[f64], k: usize, jac: &mut [f64]) -> bool {
    let n = q.len();
    let mut any = false;
    for (i, (x, s)) in q.iter().zip(step).enumerate() {
        if b.kind(i) != CoordinateKind::Revolute {
            continue;
        }
        let at_lower = *x <= b.lower()[i] && *s > 0.0;
        let at_upper = *x >= b.upper()[i] && *s < 0.0;
        if at_lower || at_upper {
            any = true;
            for r in 0..k {
                jac[r * n + i] = 0.0;
            }
        }
    }
    any
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::example_constraints::Sphere;

    #[test]
    fn projects_onto_sphere_and_counts_work() {
        let mut p = Projector::default();
        let mut q = [0.3, 2.0, -0.4];
        let out = p.project(&Sphere::unit(3), &mut q).unwrap();
        assert!(out.residual <= 1e-4);
        assert!((norm(&q) - 1.0).abs() <= 1e-4);
        assert!(out.iterations >= 1);
        assert_eq!(p.stats().projections, 1);
        assert_eq!(p.stats().newton_steps, out.iterations as u64);
    }

    /// The unit sphere, counting the Jacobians it was asked for and the evaluations where it
    /// was told the residual was within tolerance (so J was not wanted).
    #[derive(Default)]
    struct CountingSphere {
        jacobians: std::cell::Cell<usize>,
        skipped: std::cell::Cell<usize>,
    }

    impl Constraint for CountingSphere {
        fn ambient_dim(&self) -> usize {
            3
        }
        fn codim(&self) -> usize {
            1
        }
        fn function(&self, q: &[f64], out: &mut [f64]) {
            Sphere::unit(3).function(q, out);
        }
        fn jacobian(&self, q: &[f64], out: &mut [f64]) {
            self.jacobians.set(self.jacobians.get() + 1);
            Sphere::unit(3).jacobian(q, out);
        }
        fn function_and_jacobian_unless_within(
            &self,
            q: &[f64],
            f: &mut [f64],
            jacobian: &mut [f64],
            tolerance: f64,
        ) -> bool {
            self.function(q, f);
            if norm(f) <= tolerance {
                self.skipped.set(self.skipped.get() + 1);
                return false;
            }
            self.jacobian(q, jacobian);
            true
        }
    }

    #[test]
    fn the_converged_evaluation_computes_no_jacobian() {
        let (mut p, c) = (Projector::default(), CountingSphere::default());
        let mut q = [0.3, 2.0, -0.4];
        let out = p.project(&c, &mut q).unwrap();
        assert!(out.iterations >= 1, "{out:?}");
        // One Jacobian per Newton step, none at the converged point, and no separate call.
        assert_eq!(c.jacobians.get(), out.iterations);
        assert_eq!(c.skipped.get(), 1);
        // The same point, bit for bit, as the sphere that always computes J.
        let mut q2 = [0.3, 2.0, -0.4];
        let out2 = Projector::default()
            .project(&Sphere::unit(3), &mut q2)
            .unwrap();
        assert_eq!((q, out), (q2, out2));
    }

    #[test]
    fn centre_of_sphere_is_singular_not_nan() {
        let mut p = Projector::default();
        let mut q = [0.0; 3];
        let e = p.project(&Sphere::unit(3), &mut q).unwrap_err();
        assert!(
            matches!(e, ProjectionError::Singular { iteration: 0, .. }),
            "{e:?}"
        );
        assert_eq!(p.stats().failures, 1);
    }

    #[test]
    fn bad_inputs_are_typed_failures() {
        let mut p = Projector::default();
        let mut q = [f64::NAN, 0.0, 1.0];
        assert_eq!(
            p.project(&Sphere::unit(3), &mut q),
            Err(ProjectionError::NonFiniteInput)
        );
        let mut q2 = [1.0, 0.0];
        assert!(matches!(
            p.project(&Sphere::unit(3), &mut q2),
            Err(ProjectionError::DimensionMismatch {
                expected: 3,
                found: 2
            })
        ));
    }

    #[test]
    fn iteration_budget_is_respected() {
        let mut p = Projector::new(ProjectionConfig {
            tolerance: 1e-14,
            max_iterations: 1,
            ..ProjectionConfig::default()
        })
        .unwrap();
        let mut q = [5.0, 5.0, 5.0];
        assert!(matches!(
            p.project(&Sphere::unit(3), &mut q),
            Err(ProjectionError::NotConverged { iterations: 1, .. })
        ));
    }

    /// Two revolute joints of unit links reaching for the point (x, 0) of the plane: a
    /// planar two-link arm, the smallest inverse kinematics problem with joint limits.
    struct Reach(f64);

    impl Constraint for Reach {
        fn ambient_dim(&self) -> usize {
            2
        }
        fn codim(&self) -> usize {
            2
        }
        fn function(&self, q: &[f64], out: &mut [f64]) {
            out[0] = q[0].cos() + (q[0] + q[1]).cos() - self.0;
            out[1] = q[0].sin() + (q[0] + q[1]).sin();
        }
        fn jacobian(&self, q: &[f64], out: &mut [f64]) {
            let (s1, s12) = (q[0].sin(), (q[0] + q[1]).sin());
            let (c1, c12) = (q[0].cos(), (q[0] + q[1]).cos());
            out.copy_from_slice(&[-s1 - s12, -s12, c1 + c12, c12]);
        }
    }

    fn elbow_limited() -> Bounds {
        // The elbow may bend only one way (q1 in [0.1, 2.5]).
        Bounds::new(vec![-3.0, 0.1], vec![3.0, 2.5])
            .unwrap()
            .with_kinds(vec![CoordinateKind::Revolute; 2])
            .unwrap()
    }

    #[test]
    fn held_limits_find_the_solution_inside_them() {
        // From an elbow bent the forbidden way, Newton converges to the mirrored solution
        // (elbow negative, outside the limits); holding the limits finds the allowed one.
        let b = elbow_limited();
        let mut p = Projector::default();
        let mut free = [0.6, -0.8];
        p.project(&Reach(1.2), &mut free).unwrap();
        assert!(!b.contains(&free), "{free:?}");
        let mut held = [0.6, -0.8];
        let options = ProjectionOptions {
            limits: Some(&b),
            ..ProjectionOptions::default()
        };
        let out = p.project_with(&Reach(1.2), &mut held, &options).unwrap();
        assert!(out.residual <= 1e-4);
        assert!(b.contains(&held), "{held:?}");
    }

    #[test]
    fn damping_and_a_step_limit_still_converge_and_limit_the_first_step() {
        let options = ProjectionOptions {
            damping: 1e-2,
            max_step: Some(0.05),
            limits: None,
        };
        let mut p = Projector::default();
        let c = Sphere::unit(3);
        let mut q = [0.3, 2.0, -0.4];
        let before = q;
        let mut once = Projector::new(ProjectionConfig {
            max_iterations: 1,
            ..ProjectionConfig::default()
        })
        .unwrap();
        let _ = once.project_with(&c, &mut q, &options);
        let moved: f64 = q.iter().zip(before).map(|(a, b)| (a - b) * (a - b)).sum();
        assert!(moved.sqrt() <= 0.05 + 1e-12, "{}", moved.sqrt());
        let mut q = before;
        let out = p.project_with(&c, &mut q, &options).unwrap();
        assert!(out.residual <= 1e-4 && out.iterations > 1);
    }

    #[test]
    fn default_options_are_plain_projection() {
        let (mut a, mut b) = ([0.3, 2.0, -0.4], [0.3, 2.0, -0.4]);
        let mut p = Projector::default();
        let x = p.project(&Sphere::unit(3), &mut a).unwrap();
        let y = p
            .project_with(&Sphere::unit(3), &mut b, &ProjectionOptions::default())
            .unwrap();
        assert_eq!((a, x), (b, y));
    }

    #[test]
    fn config_validation() {
        let bad = |f: fn(&mut ProjectionConfig)| {
            let mut c = ProjectionConfig::default();
            f(&mut c);
            c.validate().is_err()
        };
        assert!(bad(|c| c.tolerance = 0.0));
        assert!(bad(|c| c.tolerance = f64::NAN));
        assert!(bad(|c| c.max_iterations = 0));
        assert!(bad(|c| c.divergence_factor = 1.0));
        assert!(ProjectionConfig::default().validate().is_ok());
        assert!(
            Projector::new(ProjectionConfig {
                tolerance: -1.0,
                ..Default::default()
            })
            .is_err()
        );
    }
}
