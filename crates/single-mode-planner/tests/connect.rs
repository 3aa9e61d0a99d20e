//! `Geodesic::connect` (a roadmap edge, hops checked once the target is reached) against
//! `Geodesic::walk`: the same verdict and, when it reaches, the same states bit for bit and
//! the same checks; fewer checks when a state blocks the way; a fault in a hop alone is
//! still refused, and a refused connection appends nothing.

use constraint_manifold::example_constraints::Sphere;
use constraint_manifold::{Bounds, Projector};
use single_mode_planner::{
    AlwaysValid, Geodesic, GeodesicConfig, GeodesicStop, LeafContext, Space, StateValidity, Walk,
    WalkEnd, WorkCounters,
};

/// What one walk did: how it ended, `out` after it, its validity checks and projections.
type Done = (Walk, Vec<f64>, (u64, u64));

/// The two walks on the unit sphere from `a` to `b` under `valid`: by `walk` without a
/// length limit, then by `connect`. `out` starts with one marker state, which must stay
/// first.
fn both(valid: &dyn StateValidity, a: [f64; 3], b: [f64; 3]) -> [Done; 2] {
    let sphere = Sphere::unit(3);
    let space = Space::new(Bounds::cube(3, -2.0, 2.0).unwrap());
    let marker = vec![9.0, 9.0, 9.0];
    let run = |connect: bool| {
        let mut p = Projector::default();
        let mut context = LeafContext::new(&sphere, valid, &space, &mut p);
        let mut g = Geodesic::new(GeodesicConfig::default()).unwrap();
        let (mut out, mut work) = (marker.clone(), WorkCounters::default());
        let w = if connect {
            g.connect(&mut context, [&a, &b], &mut out, &mut work)
        } else {
            g.walk(&mut context, &a, &b, f64::INFINITY, &mut out, &mut work)
        };
        assert_eq!(out[..3], marker[..], "the caller's states are kept");
        (w, out, (work.validity_checks, p.stats().projections))
    };
    [run(false), run(true)]
}

#[test]
fn a_reached_connection_is_the_walk_bit_for_bit() {
    let [(w, out, work), (c, cout, cwork)] = both(&AlwaysValid, [1.0, 0.0, 0.0], [0.0, 0.6, 0.8]);
    assert_eq!(w.end, WalkEnd::Reached);
    assert_eq!(c, w);
    assert!(w.states > 20);
    assert_eq!(
        cout.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        out.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    assert_eq!(cwork.0, work.0);
    assert_eq!(cwork.1, work.1);
}

#[test]
fn a_blocked_connection_skips_the_hops_before_the_block() {
    // A wall across the way: the walk and the connection both stop at the first state in
    // it; the walk has checked the hops before it, the connection has not.
    let wall = |q: &[f64]| !(q[1] > 0.4 && q[1] < 0.5);
    let [(w, out, work), (c, cout, cwork)] = both(&wall, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
    assert_eq!(w.end, WalkEnd::Stopped(GeodesicStop::Invalid));
    assert!(w.states > 3 && out.len() > 3);
    assert_eq!(c.end, WalkEnd::Stopped(GeodesicStop::Invalid));
    assert_eq!(
        (c.states, cout.len()),
        (0, 3),
        "a refused connection appends nothing"
    );
    assert_eq!(cwork.1, work.1);
    // One state check per state, plus at least one interior point per hop for the walk.
    assert!(cwork.0 + w.states as u64 <= work.0);
}

#[test]
fn a_fault_in_a_hop_alone_is_refused_at_the_end() {
    // Every state on the sphere (within the projection's 1e-4) is valid, but the midpoint
    // of a chord as long as a hop dips up to 3e-4 below it: only hops are invalid. The walk
    // stops at its first long hop; the connection walks on to the target and then refuses
    // the edge.
    let shell = |q: &[f64]| (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt() > 1.0 - 1.2e-4;
    let [(w, _, work), (c, cout, cwork)] = both(&shell, [1.0, 0.0, 0.0], [0.0, 0.6, 0.8]);
    assert_eq!(w.end, WalkEnd::Stopped(GeodesicStop::Invalid));
    assert!(w.states < 10, "{w:?}");
    assert_eq!(c.end, WalkEnd::Stopped(GeodesicStop::Invalid));
    assert_eq!((c.states, cout.len()), (0, 3));
    assert!(cwork.1 > work.1 + 20);
}
