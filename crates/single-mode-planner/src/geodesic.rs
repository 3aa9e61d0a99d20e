//! The discrete geodesic (DESIGN §3.2): walk from `a` toward `b` in steps of `delta`,
//! projecting every step onto the manifold and checking it, so that the states walked form
//! a path that passes [`check_path`](crate::check_path) in either direction.

//!
//! The walk works in a [`LeafContext`]: it projects with the context's projector and checks
//! each hop with the context's [`MotionValidator`](crate::MotionValidator).

use crate::context::LeafContext;
use crate::motion::MotionValidator;
use crate::stats::WorkCounters;
use crate::validity::StateValidity;
use constraint_manifold::{Constraint, finite_above};
use thiserror::Error;

/// Settings of the discrete geodesic.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeodesicConfig {
    /// Ambient step toward the target before projection (default 0.05, as OMPL).
    pub delta: f64,
    /// Slack factor, > 1 (default 2.0, as OMPL): a step may be at most `lambda * delta`
    /// long and the walk at most `lambda * d(a, b)`.
    pub lambda: f64,
    /// Spacing of the validity checks on the straight segment between consecutive states
    /// (default `delta / 2`, i.e. the midpoint of a `delta`-long hop).
    pub resolution: f64,
}

impl Default for GeodesicConfig {
    fn default() -> Self {
        Self {
            delta: 0.05,
            lambda: 2.0,
            resolution: 0.025,
        }
    }
}

/// An unusable [`GeodesicConfig`].
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GeodesicConfigError {
    /// `delta` must be finite and > 0.
    #[error("geodesic delta must be finite and > 0, got {0}")]
    Delta(f64),
    /// `lambda` must be finite and > 1.
    #[error("geodesic lambda must be finite and > 1, got {0}")]
    Lambda(f64),
    /// `resolution` must be finite and > 0.
    #[error("geodesic resolution must be finite and > 0, got {0}")]
    Resolution(f64),
}

impl GeodesicConfig {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), GeodesicConfigError> {
        finite_above(self.delta, 0.0, GeodesicConfigError::Delta)?;
        finite_above(self.lambda, 1.0, GeodesicConfigError::Lambda)?;
        finite_above(self.resolution, 0.0, GeodesicConfigError::Resolution)
    }

    /// Longest distance allowed between consecutive states: `lambda * delta`.
    pub fn max_step(&self) -> f64 {
        self.lambda * self.delta
    }
}

/// Why a walk stopped short of its target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
pub enum GeodesicStop {
    /// Projection of the next step failed.
    #[error("projection failed")]
    ProjectionFailed,
    /// The next state left the bounds.
    #[error("state out of bounds")]
    OutOfBounds,
    /// The next state, or the segment to it, is invalid.
    #[error("state or segment invalid")]
    Invalid,
    /// Projection moved the state more than `lambda * delta` from the previous one.
    #[error("step longer than lambda * delta")]
    StepTooLong,
    /// The walked length exceeded `lambda * d(a, b)`.
    #[error("walk longer than lambda * d(a, b)")]
    TooLong,
    /// The distance to the target did not shrink.
    #[error("no progress toward the target")]
    NoProgress,
    /// A connection walk took its allowed number of steps without reaching the target
    /// (see [`Geodesic::connect_limited`]).
    #[error("more steps than the step limit allows")]
    TooManySteps,
    /// Within `delta` of the target, but the target is off the manifold.
    #[error("target off the manifold")]
    TargetOffManifold,
}

/// How a walk ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WalkEnd {
    /// The target was reached; it is the last state appended (none when `a == b`).
    Reached,
    /// The requested length limit was walked (the target is farther).
    LengthLimit,
    /// The walk stopped; the states appended so far are all good.
    Stopped(GeodesicStop),
}

/// Summary of one walk.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Walk {
    /// How it ended.
    pub end: WalkEnd,
    /// States appended to the output (each `dim` values).
    pub states: usize,
    /// Length walked (sum of the distances between consecutive states, from `a`).
    pub length: f64,
}

/// A walk that did not reach its target, from [`discrete_geodesic`].
#[derive(Debug, Clone, PartialEq, Error)]
#[error("geodesic stopped after {} states: {reason}", walked.len())]
pub struct GeodesicFailure {
    /// Why it stopped.
    pub reason: GeodesicStop,
    /// The states walked, `a` first (all of them good).
    pub walked: Vec<Vec<f64>>,
}

/// The discrete-geodesic walker with its scratch buffers (reuse one per planner: walks
/// then do not allocate).
#[derive(Debug, Clone, Default)]
pub struct Geodesic {
    config: GeodesicConfig,
    prev: Vec<f64>,
    next: Vec<f64>,
}

impl Geodesic {
    /// A walker with the given settings, after validating them.
    pub fn new(config: GeodesicConfig) -> Result<Self, GeodesicConfigError> {
        config.validate()?;
        Ok(Self {
            config,
            ..Self::default()
        })
    }

    /// The settings in use.
    pub fn config(&self) -> &GeodesicConfig {
        &self.config
    }

    /// Walks from `from` toward `to`, appending every state after `from` to `out` (flat,
    /// `dim` values per state), and stops when `to` is reached (appending `to` itself,
    /// bit for bit, after checking the final hop), when `max_length` has been walked
    /// (`f64::INFINITY` for no limit), or at the first failure (DESIGN §3.2).
    ///
    /// `from` is taken as good (on the manifold, valid, in bounds): it is a node the caller
    /// already checked. Every appended state is on the manifold, in bounds and valid, at
    /// most `lambda * delta` from its predecessor, and the motion to it passes the
    /// context's motion validator at `resolution`. Dimensions must agree (`from`, `to`,
    /// space and constraint).
    pub fn walk<C, V, M>(
        &mut self,
        context: &mut LeafContext<'_, C, V, M>,
        from: &[f64],
        to: &[f64],
        max_length: f64,
        out: &mut Vec<f64>,
        work: &mut WorkCounters,
    ) -> Walk
    where
        C: Constraint + ?Sized,
        V: StateValidity + ?Sized,
        M: MotionValidator,
    {
        self.walk_with(
            context,
            [from, to],
            (max_length, usize::MAX),
            out,
            work,
            Motions::EachHop,
        )
    }

    /// The walk from `from` all the way to `to` that a roadmap edge needs: the same states,
    /// checks and verdict as [`walk`](Self::walk) without a length limit, except that the
    /// motions between consecutive states are checked only once the target is reached
    /// (PRM connections, DESIGN §3.2). An edge is kept only when the whole walk is good, and
    /// most connection attempts in clutter end at an invalid state: checking their hops
    /// first was about a third of a cluttered solve's validity checks (lateral-monkey-3),
    /// spent on walks thrown away. A walk whose only fault is a hop goes on past it (more
    /// projections) and is refused at the end. The verdict, and the states appended when it is
    /// [`WalkEnd::Reached`], are exactly those of [`walk`](Self::walk); any other end
    /// appends nothing (`out` is left as it was) and reports no states.
    pub fn connect<C: Constraint + ?Sized, V: StateValidity + ?Sized, M: MotionValidator>(
        &mut self,
        context: &mut LeafContext<'_, C, V, M>,
        ends: [&[f64]; 2],
        out: &mut Vec<f64>,
        work: &mut WorkCounters,
    ) -> Walk {
        self.connect_limited(context, ends, StepLimit::None, out, work)
    }

    /// [`connect`](Self::connect) under a [`StepLimit`]: with [`StepLimit::Times`]`(f)` the
    /// walk is refused ([`GeodesicStop::TooManySteps`]) once it has taken
    /// `ceil(f * lambda * d(a, b) / delta)` steps without coming within `delta` of the
    /// target, before projecting another. `lambda * d(a, b) / delta` is the number of full
    /// `delta` steps a walk of the longest allowed length would take; a walk needing many
    /// more is one whose projections keep undoing most of each step, creeping where the
    /// manifold turns away from the target, and such a walk usually ends without progress
    /// after hundreds of projections. Otherwise the verdict and states are those of
    /// `connect`.
    pub fn connect_limited<C, V, M>(
        &mut self,
        context: &mut LeafContext<'_, C, V, M>,
        [from, to]: [&[f64]; 2],
        limit: StepLimit,
        out: &mut Vec<f64>,
        work: &mut WorkCounters,
    ) -> Walk
    where
        C: Constraint + ?Sized,
        V: StateValidity + ?Sized,
        M: MotionValidator,
    {
        let start = out.len();
        let max_steps = match limit {
            StepLimit::None => usize::MAX,
            // Saturating (NaN to 0): an infinite or huge bound is no limit.
            StepLimit::Times(f) => {
                let c = self.config;
                (f * c.lambda * context.space.distance(from, to) / c.delta).ceil() as usize
            }
        };
        let w = self.walk_with(
            context,
            [from, to],
            (f64::INFINITY, max_steps),
            out,
            work,
            Motions::AtEnd,
        );
        let hops_good = w.end == WalkEnd::Reached && {
            let (resolution, space) = (self.config.resolution, context.space);
            let n = from.len().max(1);
            let walked = &out[start..];
            let mut prev = from;
            walked.chunks(n).all(|next| {
                let good =
                    context.motion_valid(prev, next, space.distance(prev, next), resolution, work);
                prev = next;
                good
            })
        };
        if hops_good {
            return w;
        }
        out.truncate(start);
        let end = match w.end {
            WalkEnd::Reached => WalkEnd::Stopped(GeodesicStop::Invalid),
            other => other,
        };
        Walk {
            end,
            states: 0,
            length: 0.0,
        }
    }

    fn walk_with<C, V, M>(
        &mut self,
        context: &mut LeafContext<'_, C, V, M>,
        [from, to]: [&[f64]; 2],
        (max_length, max_steps): (f64, usize),
        out: &mut Vec<f64>,
        work: &mut WorkCounters,
        motions: Motions,
    ) -> Walk
    where
        C: Constraint + ?Sized,
        V: StateValidity + ?Sized,
        M: MotionValidator,
    {
        let each_hop = motions == Motions::EachHop;
        work.geodesic_calls += 1;
        let GeodesicConfig {
            delta,
            lambda,
            resolution,
        } = self.config;
        let n = from.len();
        self.prev.clear();
        self.prev.extend_from_slice(from);
        self.next.resize(n, 0.0);
        let space = context.space;
        let d_ab = space.distance(from, to);
        let max_total = lambda * d_ab;
        let max_step = lambda * delta;
        let mut dist = d_ab;
        let mut total = 0.0;
        let mut states = 0;
        let stop = |reason, states, length| Walk {
            end: WalkEnd::Stopped(reason),
            states,
            length,
        };
        if d_ab == 0.0 {
            return Walk {
                end: WalkEnd::Reached,
                states: 0,
                length: 0.0,
            };
        }
        loop {
            if dist <= delta {
                // Final hop onto the target itself, checked like every other hop.
                if !context.projector.satisfies(context.constraint, to) {
                    return stop(GeodesicStop::TargetOffManifold, states, total);
                }
                if !space.contains(to) {
                    return stop(GeodesicStop::OutOfBounds, states, total);
                }
                work.validity_checks += 1;
                if !context.validity.is_valid(to)
                    || (each_hop && !context.motion_valid(&self.prev, to, dist, resolution, work))
                {
                    return stop(GeodesicStop::Invalid, states, total);
                }
                out.extend_from_slice(to);
                return Walk {
                    end: WalkEnd::Reached,
                    states: states + 1,
                    length: total + dist,
                };
            }
            if total >= max_length {
                return Walk {
                    end: WalkEnd::LengthLimit,
                    states,
                    length: total,
                };
            }
            if states >= max_steps {
                return stop(GeodesicStop::TooManySteps, states, total);
            }
            space.interpolate(&self.prev, to, delta / dist, &mut self.next);
            if context
                .projector
                .project(context.constraint, &mut self.next)
                .is_err()
            {
                return stop(GeodesicStop::ProjectionFailed, states, total);
            }
            space.bounds().wrap_continuous(&mut self.next);
            if !space.contains(&self.next) {
                return stop(GeodesicStop::OutOfBounds, states, total);
            }
            let step = space.distance(&self.prev, &self.next);
            if step > max_step {
                return stop(GeodesicStop::StepTooLong, states, total);
            }
            if total + step > max_total {
                return stop(GeodesicStop::TooLong, states, total);
            }
            let d_new = space.distance(&self.next, to);
            if !(d_new < dist) {
                return stop(GeodesicStop::NoProgress, states, total);
            }
            work.validity_checks += 1;
            if !context.validity.is_valid(&self.next)
                || (each_hop
                    && !context.motion_valid(&self.prev, &self.next, step, resolution, work))
            {
                return stop(GeodesicStop::Invalid, states, total);
            }
            out.extend_from_slice(&self.next);
            std::mem::swap(&mut self.prev, &mut self.next);
            total += step;
            dist = d_new;
            states += 1;
        }
    }
}

/// Whether a connection walk ([`Geodesic::connect_limited`]) is limited in its number of
/// steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepLimit {
    /// Only the limits of [`Geodesic::walk`] (OMPL's).
    None,
    /// At most `ceil(f * lambda * d(a, b) / delta)` steps before the final hop (`f` finite
    /// and > 0).
    Times(f64),
}

/// When a walk checks the motion between consecutive states.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Motions {
    /// Before taking each state (the walk stops at the first bad hop).
    EachHop,
    /// Not during the walk: [`Geodesic::connect`] checks them once the target is reached.
    AtEnd,
}

/// Convenience wrapper: the full discrete geodesic from `a` to `b`, `a` and `b` included,
/// or the states walked before it stopped. `a` is assumed good (see [`Geodesic::walk`]).
pub fn discrete_geodesic<C, V, M>(
    context: &mut LeafContext<'_, C, V, M>,
    config: GeodesicConfig,
    a: &[f64],
    b: &[f64],
) -> Result<Vec<Vec<f64>>, GeodesicFailure>
where
    C: Constraint + ?Sized,
    V: StateValidity + ?Sized,
    M: MotionValidator,
{
    let mut g = Geodesic {
        config,
        ..Geodesic::default()
    };
    let mut flat = Vec::new();
    let mut work = WorkCounters::default();
    let walk = g.walk(context, a, b, f64::INFINITY, &mut flat, &mut work);
    let n = a.len().max(1);
    let mut states = vec![a.to_vec()];
    states.extend(flat.chunks(n).map(<[f64]>::to_vec));
    match walk.end {
        WalkEnd::Reached => {
            if walk.states == 0 {
                states.push(b.to_vec());
            }
            Ok(states)
        }
        WalkEnd::LengthLimit => unreachable!("no length limit was set"),
        WalkEnd::Stopped(reason) => Err(GeodesicFailure {
            reason,
            walked: states,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::{DiscreteMotionValidator, Motion, MotionCheck};
    use crate::path_check::{PathCheck, check_path};
    use crate::space::Space;
    use crate::validity::AlwaysValid;
    use constraint_manifold::example_constraints::Sphere;
    use constraint_manifold::{Bounds, Projector};

    fn cube3() -> Space {
        Space::new(Bounds::cube(3, -2.0, 2.0).unwrap())
    }

    /// Why the walk from `a` to `b` on `c` (states checked by `valid`, in the cube's
    /// bounds, a fresh projector) stops short; it must.
    fn stop(
        c: &dyn Constraint,
        valid: &dyn StateValidity,
        cfg: GeodesicConfig,
        (a, b): (&[f64], &[f64]),
    ) -> GeodesicFailure {
        let mut p = Projector::default();
        discrete_geodesic(&mut LeafContext::new(c, valid, &cube3(), &mut p), cfg, a, b).unwrap_err()
    }

    /// Parallel planes z = j * spacing (F = sin(pi z / spacing)).
    struct Planes(f64);
    impl Constraint for Planes {
        fn ambient_dim(&self) -> usize {
            3
        }
        fn codim(&self) -> usize {
            1
        }
        fn function(&self, q: &[f64], out: &mut [f64]) {
            out[0] = (std::f64::consts::PI * q[2] / self.0).sin();
        }
        fn jacobian(&self, q: &[f64], out: &mut [f64]) {
            let k = std::f64::consts::PI / self.0;
            out[0] = 0.0;
            out[1] = 0.0;
            out[2] = k * (k * q[2]).cos();
        }
    }

    #[test]
    fn reaches_the_target_on_the_manifold() {
        let s = Sphere::unit(3);
        let mut p = Projector::default();
        let cfg = GeodesicConfig::default();
        let a = [1.0, 0.0, 0.0];
        let b = [0.0, 0.6, 0.8];
        let space = cube3();
        let mut context = LeafContext::new(&s, &AlwaysValid, &space, &mut p);
        let path = discrete_geodesic(&mut context, cfg, &a, &b).unwrap();
        assert_eq!(path.first().unwrap(), &a.to_vec());
        assert_eq!(path.last().unwrap(), &b.to_vec());
        assert!(path.len() > 20);
        for q in &path {
            assert!(p.satisfies(&s, q));
        }
        let check = PathCheck::default();
        assert_eq!(
            check_path(&s, &AlwaysValid, &cube3(), &check, &path),
            Ok(())
        );
        let mut back = path.clone();
        back.reverse();
        assert_eq!(
            check_path(&s, &AlwaysValid, &cube3(), &check, &back),
            Ok(())
        );
    }

    #[test]
    fn stops_on_an_obstacle_with_only_good_states() {
        let s = Sphere::unit(3);
        let wall = |q: &[f64]| !(q[1] > 0.4 && q[1] < 0.5);
        let ends: (&[f64], &[f64]) = (&[1.0, 0.0, 0.0], &[0.0, 1.0, 0.0]);
        let e = stop(&s, &wall, GeodesicConfig::default(), ends);
        assert_eq!(e.reason, GeodesicStop::Invalid);
        assert!(e.walked.len() > 3);
        assert!(e.walked.iter().all(|q| q[1] <= 0.4));
        let check = PathCheck::default();
        assert_eq!(check_path(&s, &wall, &cube3(), &check, &e.walked), Ok(()));
    }

    #[test]
    fn refuses_to_jump_between_sheets() {
        // Planes 0.09 apart: one ambient step of 0.05 lands nearer the next plane, and the
        // projection jumps 0.09 > lambda * delta = 0.075.
        let cfg = GeodesicConfig {
            lambda: 1.5,
            ..GeodesicConfig::default()
        };
        let e = stop(
            &Planes(0.09),
            &AlwaysValid,
            cfg,
            (&[0.0; 3], &[0.0, 0.0, 0.27]),
        );
        assert_eq!(e.reason, GeodesicStop::StepTooLong);
        assert_eq!(e.walked.len(), 1);
    }

    #[test]
    fn fails_without_progress_and_on_off_manifold_targets() {
        let s = Sphere::unit(3);
        let cfg = GeodesicConfig::default();
        // Antipodes: the straight line passes through the centre; steps project back.
        let e = stop(&s, &AlwaysValid, cfg, (&[0.0, 0.0, -1.0], &[0.0, 0.0, 1.0]));
        assert_eq!(e.reason, GeodesicStop::NoProgress);
        let e = stop(&s, &AlwaysValid, cfg, (&[1.0, 0.0, 0.0], &[1.0, 0.04, 0.0]));
        assert_eq!(e.reason, GeodesicStop::TargetOffManifold);
    }

    #[test]
    fn length_limit_and_counters() {
        let s = Sphere::unit(3);
        let mut p = Projector::default();
        let mut g = Geodesic::new(GeodesicConfig::default()).unwrap();
        let mut out = Vec::new();
        let mut work = WorkCounters::default();
        let space = cube3();
        let w = g.walk(
            &mut LeafContext::new(&s, &AlwaysValid, &space, &mut p),
            &[1.0, 0.0, 0.0],
            &[-0.6, 0.8, 0.0],
            0.3,
            &mut out,
            &mut work,
        );
        assert_eq!(w.end, WalkEnd::LengthLimit);
        assert!(w.length >= 0.3 && w.length < 0.3 + 0.1);
        assert_eq!(out.len(), 3 * w.states);
        assert_eq!(work.geodesic_calls, 1);
        assert!(work.validity_checks >= w.states as u64);
        let no_slack = GeodesicConfig {
            lambda: 1.0,
            ..Default::default()
        };
        assert_eq!(no_slack.validate(), Err(GeodesicConfigError::Lambda(1.0)));
        let no_step = GeodesicConfig {
            delta: 0.0,
            ..Default::default()
        };
        assert_eq!(no_step.validate(), Err(GeodesicConfigError::Delta(0.0)));
    }

    /// The default motion check of the segment `from`-`to` at resolution 0.025.
    fn discrete_check(
        validity: &dyn StateValidity,
        space: &Space,
        from: &[f64],
        to: &[f64],
        length: f64,
        work: &mut WorkCounters,
    ) -> bool {
        let motion = Motion {
            from,
            to,
            length,
            resolution: 0.025,
        };
        DiscreteMotionValidator::new().check_motion(MotionCheck {
            validity,
            space,
            motion,
            work,
        })
    }

    /// Bit patterns of every point the validity checker sees.
    fn recorded<F: FnOnce(&dyn StateValidity)>(run: F) -> Vec<Vec<u64>> {
        let seen = std::cell::RefCell::new(Vec::new());
        let record = |q: &[f64]| {
            seen.borrow_mut()
                .push(q.iter().map(|x| x.to_bits()).collect::<Vec<u64>>());
            true
        };
        run(&record);
        seen.into_inner()
    }

    /// Segments whose interior points round differently from the two ends (so that
    /// `a + t (b - a)` and `b + (1 - t)(a - b)` disagree in the last bit somewhere), and
    /// ties in the leading coordinates.
    fn awkward_segments() -> Vec<([f64; 3], [f64; 3])> {
        vec![
            ([0.1, 0.7, -0.3], [0.43, -0.2, 0.9]),
            ([0.3, 0.1, 1.0 / 3.0], [0.3, -0.7, 0.2]),
            ([-1.0 / 7.0, 2.0 / 3.0, 0.1], [-1.0 / 7.0, 2.0 / 3.0, -0.35]),
            ([1e-3, 1.9, -1.7], [0.177, -1.3, 1.1]),
        ]
    }

    #[test]
    fn a_segment_and_its_reverse_check_bit_identical_points() {
        let space = cube3();
        let mut differs = false;
        for (a, b) in awkward_segments() {
            let len = space.distance(&a, &b);
            assert_eq!(len.to_bits(), space.distance(&b, &a).to_bits());
            let check = |from: &[f64], to: &[f64]| {
                recorded(|v| {
                    let mut work = WorkCounters::default();
                    assert!(discrete_check(v, &space, from, to, len, &mut work));
                    assert_eq!(work.validity_checks as f64, (len / 0.025).ceil() - 1.0);
                })
            };
            let forward = check(&a, &b);
            let mut backward = check(&b, &a);
            assert!(forward.len() > 10);
            backward.reverse();
            assert_eq!(forward, backward, "{a:?} -> {b:?}");
            // The naive interpolation from the walk direction would not have been
            // symmetric for at least one of these segments.
            let m = forward.len() + 1;
            for i in 1..m {
                let t = i as f64 / m as f64;
                let mut x = [0.0; 3];
                let mut y = [0.0; 3];
                space.interpolate(&a, &b, t, &mut x);
                space.interpolate(&b, &a, (m - i) as f64 / m as f64, &mut y);
                differs |= x.iter().zip(&y).any(|(p, q)| p.to_bits() != q.to_bits());
            }
        }
        assert!(
            differs,
            "the test segments do not exercise rounding asymmetry"
        );
    }

    #[test]
    fn a_segment_checks_the_same_points_in_the_geodesic_and_in_check_path() {
        let space = cube3();
        let check = PathCheck {
            tolerance: f64::INFINITY,
            max_step: f64::INFINITY,
            resolution: 0.025,
        };
        let planes = Planes(1e9);
        for (a, b) in awkward_segments() {
            let len = space.distance(&a, &b);
            let geodesic = recorded(|v| {
                let mut work = WorkCounters::default();
                discrete_check(v, &space, &a, &b, len, &mut work);
            });
            for path in [[a, b], [b, a]] {
                let mut seen = recorded(|v| {
                    assert_eq!(check_path(&planes, v, &space, &check, &path), Ok(()));
                });
                // check_path checks state 0 and state 1 before the segment between them.
                let ends: Vec<Vec<u64>> = seen.drain(..2).collect();
                assert_eq!(ends[1], path[1].map(f64::to_bits).to_vec());
                if path[0] != a {
                    seen.reverse();
                }
                assert_eq!(seen, geodesic, "{path:?}");
            }
        }
    }
}
