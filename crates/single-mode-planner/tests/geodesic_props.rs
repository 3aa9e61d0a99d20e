//! Property tests of the discrete geodesic: every state it returns is on the manifold within
//! tolerance, in bounds and valid, hops are at most lambda * delta, and the states pass
//! `check_path` in both directions — whether the walk reached its target or stopped.

use constraint_manifold::example_constraints::Sphere;
use constraint_manifold::{Constraint, Projector};
use proptest::prelude::*;
use single_mode_planner::{
    AlwaysValid, GeodesicConfig, LeafContext, PathCheck, StateValidity, check_path,
    discrete_geodesic, parity,
};

fn unit(v: [f64; 3]) -> Option<[f64; 3]> {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    (n > 0.1).then(|| [v[0] / n, v[1] / n, v[2] / n])
}

fn check_both_ways<C: Constraint, V: StateValidity>(
    c: &C,
    v: &V,
    space: &single_mode_planner::Space,
    states: &[Vec<f64>],
) {
    let check = PathCheck::default();
    let mut p = Projector::default();
    for q in states {
        assert!(p.residual_norm(c, q) <= 1e-4, "off manifold: {q:?}");
    }
    assert_eq!(check_path(c, v, space, &check, states), Ok(()));
    let back: Vec<Vec<f64>> = states.iter().rev().cloned().collect();
    assert_eq!(check_path(c, v, space, &check, &back), Ok(()));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn sphere_geodesic_invariants(
        a in prop::array::uniform3(-1.0f64..1.0),
        b in prop::array::uniform3(-1.0f64..1.0),
        walls in any::<bool>(),
    ) {
        let (Some(a), Some(b)) = (unit(a), unit(b)) else { return Ok(()); };
        let problem = parity::sphere();
        let s = Sphere::unit(3);
        let mut p = Projector::default();
        let cfg = GeodesicConfig::default();
        let result = if walls {
            if !problem.validity.is_valid(&a) { return Ok(()); }
            discrete_geodesic(&mut LeafContext::new(&s, &problem.validity, &problem.space, &mut p), cfg, &a, &b)
        } else {
            discrete_geodesic(&mut LeafContext::new(&s, &AlwaysValid, &problem.space, &mut p), cfg, &a, &b)
        };
        let states = match result {
            Ok(states) => {
                prop_assert_eq!(states.last().unwrap(), &b.to_vec());
                states
            }
            Err(e) => e.walked,
        };
        prop_assert_eq!(states.first().unwrap(), &a.to_vec());
        if walls {
            check_both_ways(&s, &problem.validity, &problem.space, &states);
        } else {
            check_both_ways(&s, &AlwaysValid, &problem.space, &states);
        }
    }

    #[test]
    fn chain_geodesic_invariants(
        a in prop::collection::vec(-1.5f64..1.5, 5),
        b in prop::collection::vec(-1.5f64..1.5, 5),
    ) {
        let problem = parity::chain(5).unwrap();
        let mut p = Projector::default();
        let (mut a, mut b) = (a, b);
        if p.project(&problem.constraint, &mut a).is_err()
            || p.project(&problem.constraint, &mut b).is_err()
            || !problem.space.contains(&a)
            || !problem.validity.is_valid(&a)
        {
            return Ok(());
        }
        let states = match discrete_geodesic(
            &mut problem.context(&mut p),
            GeodesicConfig::default(), &a, &b,
        ) {
            Ok(s) => s,
            Err(e) => e.walked,
        };
        check_both_ways(&problem.constraint, &problem.validity, &problem.space, &states);
    }
}
