//! Continuous coordinates (angles on the circle): the space's wrapped distance is a metric,
//! interpolation starts and ends where it should and stays in the box, the k-d tree finds
//! exactly what brute force finds when the nearest point lies across the seam of the turn,
//! and both planners cross the seam when the long way round is blocked.

use constraint_manifold::{Bounds, Constraint, CoordinateKind, Projector};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use single_mode_planner::{
    Budget, KdTree, LeafContext, PathCheck, Prm, PrmConfig, RrtConnect, RrtConnectConfig,
    SingleModePlanner, Space, check_path,
};
use std::f64::consts::PI;

/// x in [-1, 1] (linear), an angle in [-pi, pi] (continuous), y in [-1, 1] (linear).
fn bounds() -> Bounds {
    Bounds::new(vec![-1.0, -PI, -1.0], vec![1.0, PI, 1.0])
        .unwrap()
        .with_kinds(vec![
            CoordinateKind::Linear,
            CoordinateKind::Continuous,
            CoordinateKind::Linear,
        ])
        .unwrap()
}

fn spaces() -> [Space; 2] {
    [
        Space::new(bounds()),
        Space::with_weights(bounds(), vec![0.5, 2.0, 1.5]).unwrap(),
    ]
}

/// A configuration of [`bounds`]: x, angle, y (angles often near the seam at +-pi).
fn config() -> impl Strategy<Value = Vec<f64>> {
    let angle = prop_oneof![-PI..=PI, (PI - 0.3)..=PI, -PI..=(-PI + 0.3)];
    (-1.0..=1.0f64, angle, -1.0..=1.0f64).prop_map(|(x, a, y)| vec![x, a, y])
}

proptest! {
    #[test]
    fn wrapped_distance_is_a_metric(a in config(), b in config(), c in config()) {
        for s in spaces() {
            prop_assert_eq!(s.distance(&a, &a), 0.0);
            prop_assert_eq!(s.distance(&a, &b).to_bits(), s.distance(&b, &a).to_bits());
            prop_assert!(s.distance(&a, &c) <= s.distance(&a, &b) + s.distance(&b, &c) + 1e-12);
            prop_assert!(s.distance(&a, &b) <= s.extent() + 1e-12);
            // Never longer than the straight difference: the short way round.
            let linear = Space::new(Bounds::new(bounds().lower().to_vec(), bounds().upper().to_vec()).unwrap());
            if s.weights().is_none() {
                prop_assert!(s.distance(&a, &b) <= linear.distance(&a, &b) + 1e-12);
            }
        }
    }

    #[test]
    fn interpolation_runs_the_short_way_between_its_endpoints(
        a in config(), b in config(), t in 0.0..=1.0f64,
    ) {
        for s in spaces() {
            let mut m = vec![0.0; 3];
            s.interpolate(&a, &b, 0.0, &mut m);
            prop_assert_eq!(&m, &a);
            s.interpolate(&a, &b, 1.0, &mut m);
            prop_assert!(s.distance(&m, &b) < 1e-12, "{:?} vs {:?}", m, b);
            s.interpolate(&a, &b, t, &mut m);
            prop_assert!(s.contains(&m), "{:?}", m);
            let (whole, first, rest) = (s.distance(&a, &b), s.distance(&a, &m), s.distance(&m, &b));
            prop_assert!((first - t * whole).abs() < 1e-9, "{} vs {}", first, t * whole);
            prop_assert!((first + rest - whole).abs() < 1e-9);
        }
    }

    #[test]
    fn kd_tree_matches_brute_force_across_the_seam(
        points in prop::collection::vec(config(), 1..120),
        queries in prop::collection::vec(config(), 1..12),
        k in 1usize..9,
    ) {
        for s in spaces() {
            let mut tree = KdTree::with_metric(3, s.metric().clone());
            for p in &points {
                tree.insert(p);
            }
            let mut out = Vec::new();
            for q in &queries {
                let mut brute: Vec<(usize, f64)> = points
                    .iter()
                    .enumerate()
                    .map(|(i, p)| (i, s.distance_sq(q, p)))
                    .collect();
                brute.sort_by(|x, y| x.1.total_cmp(&y.1).then(x.0.cmp(&y.0)));
                brute.truncate(k);
                tree.k_nearest(q, k, &mut out);
                prop_assert_eq!(&out, &brute);
                prop_assert_eq!(tree.nearest(q), Some(brute[0]));
            }
        }
    }
}

#[test]
fn the_nearest_point_across_the_seam_is_found() {
    // Many points near angle 0, one just across the seam from the query.
    let s = Space::new(bounds());
    let mut tree = KdTree::with_metric(3, s.metric().clone());
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for _ in 0..200 {
        tree.insert(&[
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            0.0,
        ]);
    }
    let across = tree.insert(&[0.0, -PI + 0.05, 0.0]);
    let (i, d) = tree.nearest(&[0.0, PI - 0.05, 0.0]).unwrap();
    assert_eq!(i, across);
    assert!((d.sqrt() - 0.1).abs() < 1e-12);
}

/// The plane x = 0 of the space above.
struct PlaneX;

impl Constraint for PlaneX {
    fn ambient_dim(&self) -> usize {
        3
    }
    fn codim(&self) -> usize {
        1
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        out[0] = q[0];
    }
    fn jacobian(&self, _q: &[f64], out: &mut [f64]) {
        out.copy_from_slice(&[1.0, 0.0, 0.0]);
    }
}

/// A state validity given as a plain function.
type Validity = fn(&[f64]) -> bool;

/// Only angles within 0.6 of the seam are valid: the long way round is a wall.
fn near_the_seam(q: &[f64]) -> bool {
    q[1].abs() > PI - 0.6
}

#[test]
fn planners_cross_the_seam_when_the_long_way_is_blocked() {
    let space = Space::new(bounds());
    let (start, goal) = ([0.0, PI - 0.3, -0.8], [0.0, -PI + 0.3, 0.8]);
    let validity = near_the_seam;
    let mut planners: Vec<Box<dyn SingleModePlanner<PlaneX, Validity>>> = vec![
        Box::new(RrtConnect::new(RrtConnectConfig::default()).unwrap()),
        Box::new(Prm::new(PrmConfig::default()).unwrap()),
    ];
    for planner in &mut planners {
        for seed in 0..3 {
            let mut projector = Projector::default();
            let validity: Validity = validity;
            let mut context = LeafContext::new(&PlaneX, &validity, &space, &mut projector);
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let path = planner
                .plan(&mut context, &start, &goal, &Budget::default(), &mut rng)
                .unwrap_or_else(|e| panic!("seed {seed}: {e:?}"));
            assert_eq!(path.states.first().map(Vec::as_slice), Some(&start[..]));
            assert_eq!(path.states.last().map(Vec::as_slice), Some(&goal[..]));
            let check = PathCheck::default();
            assert_eq!(
                check_path(&PlaneX, &validity, &space, &check, &path.states),
                Ok(())
            );
            assert!(path.states.iter().all(|q| near_the_seam(q)));
        }
    }
    // The same problem with a plain angle cannot be solved: the checks above can fail.
    let linear =
        Space::new(Bounds::new(bounds().lower().to_vec(), bounds().upper().to_vec()).unwrap());
    let mut projector = Projector::default();
    let validity: Validity = near_the_seam;
    let mut context = LeafContext::new(&PlaneX, &validity, &linear, &mut projector);
    let budget = Budget {
        max_samples: 2000,
        ..Budget::default()
    };
    let mut rrt = RrtConnect::new(RrtConnectConfig::default()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    assert!(
        rrt.plan(&mut context, &start, &goal, &budget, &mut rng)
            .is_err()
    );
}
