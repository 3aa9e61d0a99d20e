//! `Geodesic::connect_limited`: a walk within its step limit is `connect`'s bit for bit; a
//! walk that creeps (the chain parity problem, where projections undo most of each step)
//! is refused at the limit, having projected no more than the limit allows, and most such
//! walks would not have reached; and the PRM refuses a bad limit factor.

use constraint_manifold::{Projector, sample_on_manifold};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use single_mode_planner::parity;
use single_mode_planner::{
    AlwaysValid, Geodesic, GeodesicConfig, GeodesicStop, LeafContext, Prm, PrmConfig, Space,
    StateValidity, StepLimit, Walk, WalkEnd, WorkCounters,
};

/// The connection from `a` to `b` on OMPL's 5-link chain (self-collision ignored when
/// `valid` is `AlwaysValid`) under `limit`: the walk, its states, its projections.
fn chain_connect(
    valid: &dyn StateValidity,
    [a, b]: [&[f64]; 2],
    limit: StepLimit,
) -> (Walk, Vec<f64>, u64) {
    let p = parity::chain(5).unwrap();
    let mut projector = Projector::default();
    let mut context = LeafContext::new(&p.constraint, valid, &p.space, &mut projector);
    let mut g = Geodesic::new(GeodesicConfig::default()).unwrap();
    let (mut out, mut work) = (Vec::new(), WorkCounters::default());
    let w = g.connect_limited(&mut context, [a, b], limit, &mut out, &mut work);
    (w, out, projector.stats().projections)
}

/// Seeded configurations on the chain's manifold, in its bounds.
fn chain_samples(count: usize, seed: u64) -> Vec<Vec<f64>> {
    let p = parity::chain(5).unwrap();
    let mut projector = Projector::default();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let mut q = vec![0.0; 5];
            sample_on_manifold(
                &p.constraint,
                &mut projector,
                p.space.bounds(),
                &mut rng,
                100,
                &mut q,
            )
            .unwrap();
            q
        })
        .collect()
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn within_the_limit_a_connection_is_connect_bit_for_bit_and_a_creeping_one_is_cut() {
    let q = chain_samples(24, 7);
    let space: &Space = &parity::chain(5).unwrap().space;
    let (mut reached, mut cut, mut doomed) = (0, 0, 0);
    for (i, a) in q.iter().enumerate() {
        for b in &q[i + 1..] {
            let free = chain_connect(&AlwaysValid, [a, b], StepLimit::None);
            let limited = chain_connect(&AlwaysValid, [a, b], StepLimit::Times(2.0));
            let cap = (2.0 * 2.0 * space.distance(a, b) / 0.05).ceil() as usize;
            if limited.0.end == WalkEnd::Stopped(GeodesicStop::TooManySteps) {
                // Cut at the cap: the unlimited walk went past it, and went on in vain
                // more often than not (`doomed`).
                cut += 1;
                doomed += usize::from(free.0.end != WalkEnd::Reached);
                assert!(limited.1.is_empty(), "a refused connection appends nothing");
                assert_eq!(limited.2, cap as u64, "one projection per step taken");
                assert!(free.2 > limited.2);
            } else {
                // Within the cap: everything as without it.
                reached += usize::from(free.0.end == WalkEnd::Reached);
                assert_eq!(limited.0, free.0);
                assert_eq!(bits(&limited.1), bits(&free.1));
                assert_eq!(limited.2, free.2);
            }
        }
    }
    assert!(reached > 10, "too few reached walks to compare: {reached}");
    eprintln!("reached {reached}, cut {cut}, of which doomed {doomed}");
    assert!(cut > 0, "no walk crept past the cap");
    assert!(
        2 * doomed > cut,
        "{doomed} of {cut} cut walks would not have reached"
    );
}

#[test]
fn a_tight_limit_refuses_a_walk_that_would_reach() {
    let q = chain_samples(24, 11);
    let space: &Space = &parity::chain(5).unwrap().space;
    let (a, b, free) = q
        .iter()
        .flat_map(|a| q.iter().map(move |b| (a, b)))
        .map(|(a, b)| (a, b, chain_connect(&AlwaysValid, [a, b], StepLimit::None)))
        .find(|(_, _, free)| free.0.end == WalkEnd::Reached && free.0.states > 20)
        .expect("a reached walk of more than 20 states");
    // A quarter of the slack is half the distance in full steps: too few to get there.
    let cap = (0.25 * 2.0 * space.distance(a, b) / 0.05).ceil() as u64;
    assert!(cap + 1 < free.0.states as u64);
    let tight = chain_connect(&AlwaysValid, [a, b], StepLimit::Times(0.25));
    assert_eq!(tight.0.end, WalkEnd::Stopped(GeodesicStop::TooManySteps));
    assert_eq!((tight.0.states, tight.1.len()), (0, 0));
    assert_eq!(tight.2, cap);
}

#[test]
fn the_prm_refuses_a_bad_limit_factor() {
    for f in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let config = PrmConfig {
            step_limit: StepLimit::Times(f),
            ..PrmConfig::default()
        };
        assert!(Prm::new(config).is_err(), "{f}");
    }
    for limit in [StepLimit::None, StepLimit::Times(0.5)] {
        let config = PrmConfig {
            step_limit: limit,
            ..PrmConfig::default()
        };
        assert!(Prm::new(config).is_ok());
    }
}
