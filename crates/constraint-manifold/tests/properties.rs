//! Property tests of the numerics: projection converges from points near each example
//! manifold, analytic Jacobians match finite differences, stacked constraints project onto
//! the intersection, and degenerate inputs give typed failures (never NaN as success).

use constraint_manifold::example_constraints::{ChainTarget, PlanarChain, Sphere, Torus};
use constraint_manifold::{
    Constraint, Intersection, ProjectionError, Projector, Stacked, check_jacobian, norm,
};
use proptest::prelude::*;

fn residual<C: Constraint>(c: &C, q: &[f64]) -> f64 {
    let mut f = vec![0.0; c.codim()];
    c.function(q, &mut f);
    norm(&f)
}

/// `on + noise` projected onto `c` by a fresh projector; the projection must succeed.
fn project_near<C: Constraint, const N: usize>(c: &C, on: [f64; N], noise: [f64; N]) -> [f64; N] {
    let mut q: [f64; N] = std::array::from_fn(|i| on[i] + noise[i]);
    Projector::default()
        .project(c, &mut q)
        .expect("projects from near the manifold");
    q
}

fn unit(v: [f64; 3]) -> Option<[f64; 3]> {
    let n = norm(&v);
    (n > 1e-3).then(|| [v[0] / n, v[1] / n, v[2] / n])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn sphere_projection_converges(dir in prop::array::uniform3(-1.0f64..1.0), r in 0.3f64..3.0) {
        let Some(u) = unit(dir) else { return Ok(()) };
        let mut q = [u[0] * r, u[1] * r, u[2] * r];
        let s = Sphere::unit(3);
        let mut p = Projector::default();
        let out = p.project(&s, &mut q).expect("projects");
        prop_assert!(out.residual <= 1e-4);
        prop_assert!(residual(&s, &q) <= 1e-4);
        prop_assert!(q.iter().all(|x| x.is_finite()));
    }

    #[test]
    fn torus_projection_converges(
        a in -std::f64::consts::PI..std::f64::consts::PI,
        b in -std::f64::consts::PI..std::f64::consts::PI,
        noise in prop::array::uniform3(-0.4f64..0.4),
    ) {
        let t = Torus::new(2.0, 1.0).unwrap();
        let on = [(2.0 + b.cos()) * a.cos(), (2.0 + b.cos()) * a.sin(), b.sin()];
        prop_assert!(residual(&t, &on) < 1e-12);
        prop_assert!(residual(&t, &project_near(&t, on, noise)) <= 1e-4);
    }

    #[test]
    fn chain_projection_converges_near_the_manifold(
        angles in prop::array::uniform5(-2.5f64..2.5),
        noise in prop::array::uniform5(-0.05f64..0.05),
    ) {
        let chain = PlanarChain::tip_on_line(5, 0.2, 0.2).unwrap();
        let mut p = Projector::default();
        let mut on = angles;
        prop_assume!(p.project(&chain, &mut on).is_ok());
        prop_assert!(residual(&chain, &project_near(&chain, on, noise)) <= 1e-4);
    }

    #[test]
    fn analytic_jacobians_match_finite_differences(
        q9 in prop::array::uniform9(-3.0f64..3.0),
        x in prop::array::uniform3(-3.0f64..3.0),
    ) {
        // Skip the measure-zero singular sets (sphere centre, torus axis and core circle).
        prop_assume!(norm(&x) > 0.05);
        prop_assume!((x[0] * x[0] + x[1] * x[1]).sqrt() > 0.05);
        let s = Sphere::unit(3);
        prop_assert!(check_jacobian(&s, &x).unwrap().within(1e-6));
        let rho = (x[0] * x[0] + x[1] * x[1]).sqrt();
        prop_assume!(((rho - 2.0).powi(2) + x[2] * x[2]).sqrt() > 0.05);
        let t = Torus::new(2.0, 1.0).unwrap();
        let report = check_jacobian(&t, &x).unwrap();
        prop_assert!(report.within(1e-5), "{}", report);
        let line = PlanarChain::tip_on_line(9, 0.1, 0.1).unwrap();
        let point = PlanarChain::new(9, 0.1, ChainTarget::AtPoint(0.3, 0.4)).unwrap();
        prop_assert!(check_jacobian(&line, &q9).unwrap().within(1e-6));
        prop_assert!(check_jacobian(&point, &q9).unwrap().within(1e-6));
    }

    #[test]
    fn stacked_constraints_project_onto_the_intersection(
        a in -std::f64::consts::PI..std::f64::consts::PI,
        noise in prop::array::uniform3(-0.2f64..0.2),
    ) {
        // The sphere of radius sqrt(5) meets the torus (2, 1) in the circle rho = 2, z = 1
        // (torus angle b = pi/2: rho = 2 + cos b = 2, z = sin b = 1, rho^2 + z^2 = 5).
        let s = Sphere::new(vec![0.0; 3], 5f64.sqrt()).unwrap();
        let t = Torus::new(2.0, 1.0).unwrap();
        let b = std::f64::consts::FRAC_PI_2;
        let on = [(2.0 + b.cos()) * a.cos(), (2.0 + b.cos()) * a.sin(), b.sin()];
        prop_assert!(residual(&s, &on) < 1e-9 && residual(&t, &on) < 1e-9);
        let q = project_near(&Stacked::new(&s, &t).unwrap(), on, noise);
        prop_assert!(residual(&s, &q) <= 1e-4 && residual(&t, &q) <= 1e-4);
        let q2 = project_near(&Intersection::new(vec![&s, &t]).unwrap(), on, noise);
        prop_assert!(residual(&s, &q2) <= 1e-4 && residual(&t, &q2) <= 1e-4);
    }

    #[test]
    fn non_finite_inputs_are_typed_failures(i in 0usize..3, bad in prop::sample::select(vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY])) {
        let mut q = [0.5, 0.5, 0.5];
        q[i] = bad;
        let mut p = Projector::default();
        prop_assert_eq!(p.project(&Sphere::unit(3), &mut q), Err(ProjectionError::NonFiniteInput));
    }
}

/// A constraint whose Jacobian is identically zero away from its zero set: rank 0.
struct Flat;
impl Constraint for Flat {
    fn ambient_dim(&self) -> usize {
        2
    }
    fn codim(&self) -> usize {
        1
    }
    fn function(&self, _q: &[f64], out: &mut [f64]) {
        out[0] = 1.0;
    }
    fn jacobian(&self, _q: &[f64], out: &mut [f64]) {
        out.fill(0.0);
    }
}

/// A constraint that evaluates to NaN for x > 1: Newton from x = 0.9 toward the root at 2
/// steps into the NaN region.
struct NanBeyondOne;
impl Constraint for NanBeyondOne {
    fn ambient_dim(&self) -> usize {
        1
    }
    fn codim(&self) -> usize {
        1
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        out[0] = if q[0] > 1.0 { f64::NAN } else { q[0] - 2.0 };
    }
    fn jacobian(&self, _q: &[f64], out: &mut [f64]) {
        out[0] = 1.0;
    }
}

/// Two identical rows (rank 1 of 2) with a consistent residual: the SVD path still converges.
struct Doubled;
impl Constraint for Doubled {
    fn ambient_dim(&self) -> usize {
        3
    }
    fn codim(&self) -> usize {
        2
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        let f = q[0] + q[1] - 1.0;
        out[0] = f;
        out[1] = f;
    }
    fn jacobian(&self, _q: &[f64], out: &mut [f64]) {
        out.copy_from_slice(&[1.0, 1.0, 0.0, 1.0, 1.0, 0.0]);
    }
}

#[test]
fn rank_zero_jacobian_is_singular() {
    let mut q = [0.3, 0.3];
    let e = Projector::default().project(&Flat, &mut q).unwrap_err();
    assert!(matches!(e, ProjectionError::Singular { .. }), "{e:?}");
}

#[test]
fn nan_residual_is_non_finite_failure() {
    let mut q = [0.9];
    let e = Projector::default()
        .project(&NanBeyondOne, &mut q)
        .unwrap_err();
    assert!(matches!(e, ProjectionError::NonFinite { .. }), "{e:?}");
}

#[test]
fn rank_deficient_but_consistent_system_converges() {
    let mut q = [3.0, -1.0, 7.0];
    let out = Projector::default().project(&Doubled, &mut q).unwrap();
    assert!(out.residual <= 1e-4);
    assert_eq!(
        q[2], 7.0,
        "minimum-norm step does not move the free coordinate"
    );
}
