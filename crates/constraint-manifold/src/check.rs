//! The check of a numeric setting: finite and above a floor. Every positive setting
//! (floor 0: tolerances, step lengths) and every slack factor (floor 1) of the planner
//! crates is checked by [`finite_above`].

/// `Ok` when `value` is finite and greater than `floor`, else `Err(error(value))` (a
/// setting's error variant, such as `ProjectionConfigError::Tolerance`).
///
/// ```
/// use constraint_manifold::{ProjectionConfigError, finite_above};
///
/// assert_eq!(finite_above(1e-4, 0.0, ProjectionConfigError::Tolerance), Ok(()));
/// assert_eq!(
///     finite_above(f64::INFINITY, 0.0, ProjectionConfigError::Tolerance),
///     Err(ProjectionConfigError::Tolerance(f64::INFINITY))
/// );
/// assert!(finite_above(1.0, 1.0, ProjectionConfigError::DivergenceFactor).is_err());
/// ```
pub fn finite_above<E>(value: f64, floor: f64, error: impl FnOnce(f64) -> E) -> Result<(), E> {
    if value.is_finite() && value > floor {
        Ok(())
    } else {
        Err(error(value))
    }
}
