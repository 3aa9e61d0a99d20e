//! [`LeafContext`]: everything a single-mode query works with, as one value (the role of
//! OMPL's `SpaceInformation`): the leaf's constraint, the state validity, the ambient
//! space, the projector (which counts projection work) and the motion validator.

use crate::motion::{DiscreteMotionValidator, MotionValidator};
use crate::space::Space;
use crate::validity::StateValidity;
use constraint_manifold::{Constraint, Projector};

/// The leaf a single-mode query plans on and the tools to check it; passed as one value to
/// the geodesic ([`Geodesic::walk`](crate::Geodesic::walk)), the endpoint checks and the
/// planners ([`SingleModePlanner::plan`](crate::SingleModePlanner::plan)).
///
/// The parameters are generic so that hot paths are monomorphised; `dyn Constraint` and
/// `dyn StateValidity` work too (`C` and `V` may be unsized). The projector is borrowed
/// mutably because it counts its work ([`Projector::stats`]). The fields are public so a
/// caller can build the context in place and borrow its parts separately.
pub struct LeafContext<'a, C: ?Sized, V: ?Sized, M = DiscreteMotionValidator> {
    /// The leaf: F(q) = 0 defines the manifold planned on.
    pub constraint: &'a C,
    /// Whether a configuration is valid in this mode (collision and the like).
    pub validity: &'a V,
    /// The ambient space: bounds, distance, interpolation.
    pub space: &'a Space,
    /// Projects configurations onto the leaf and counts projections and Newton steps.
    pub projector: &'a mut Projector,
    /// Checks the motion between consecutive states of a walk.
    pub motion: M,
}

impl<'a, C, V> LeafContext<'a, C, V>
where
    C: Constraint + ?Sized,
    V: StateValidity + ?Sized,
{
    /// The context of a leaf with the default [`DiscreteMotionValidator`].
    pub fn new(
        constraint: &'a C,
        validity: &'a V,
        space: &'a Space,
        projector: &'a mut Projector,
    ) -> Self {
        Self {
            constraint,
            validity,
            space,
            projector,
            motion: DiscreteMotionValidator::new(),
        }
    }
}

impl<'a, C, V, M> LeafContext<'a, C, V, M>
where
    C: Constraint + ?Sized,
    V: StateValidity + ?Sized,
    M: MotionValidator,
{
    /// The same context with another motion validator.
    pub fn with_motion_validator<N: MotionValidator>(self, motion: N) -> LeafContext<'a, C, V, N> {
        LeafContext {
            constraint: self.constraint,
            validity: self.validity,
            space: self.space,
            projector: self.projector,
            motion,
        }
    }

    /// Whether the motion between the good states `from` and `to`, `length` apart, is valid
    /// at `resolution` (the motion validator's verdict; its checks are counted in `work`).
    #[inline]
    pub fn motion_valid(
        &mut self,
        from: &[f64],
        to: &[f64],
        length: f64,
        resolution: f64,
        work: &mut crate::WorkCounters,
    ) -> bool {
        self.motion.check_motion(crate::MotionCheck {
            validity: self.validity,
            space: self.space,
            motion: crate::Motion {
                from,
                to,
                length,
                resolution,
            },
            work,
        })
    }
}
