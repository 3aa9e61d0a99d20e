//! [`StateValidity`]: the seam between planning and collision checking.

/// Whether a configuration is valid (collision-free, or whatever the mode demands).
///
/// Planners count every call in their statistics, so implementations need no interior
/// mutability. The trait is object safe: `&dyn StateValidity` works everywhere a
/// `V: StateValidity + ?Sized` is accepted. Closures `Fn(&[f64]) -> bool` implement it.
///
/// Bounds and the manifold are checked by the planners themselves; `is_valid` is only
/// called on configurations of the right dimension.
pub trait StateValidity {
    /// Whether `q` is valid.
    fn is_valid(&self, q: &[f64]) -> bool;
}

impl<F: Fn(&[f64]) -> bool> StateValidity for F {
    fn is_valid(&self, q: &[f64]) -> bool {
        self(q)
    }
}

/// Every configuration is valid (a mode without obstacles).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct AlwaysValid;

impl StateValidity for AlwaysValid {
    fn is_valid(&self, _q: &[f64]) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closures_and_trait_objects_work() {
        let half = |q: &[f64]| q[0] > 0.0;
        let dynamic: &dyn StateValidity = &half;
        assert!(dynamic.is_valid(&[1.0]));
        assert!(!dynamic.is_valid(&[-1.0]));
        assert!(AlwaysValid.is_valid(&[]));
    }
}
