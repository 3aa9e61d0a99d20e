//! The scene's fused leaf constraints (`Scene::leaf_constraint`) equal the generic leaf
//! [F(q); pi(q) - theta] row for row, in value and Jacobian, for every family of every
//! shipped scene, and their analytic Jacobians match finite differences.
//!
//! The equality is checked bit for bit (stronger than the 1e-12 the fused leaf promises at
//! least): the fused leaf does the generic leaf's arithmetic in the same order, so swapping
//! one for the other leaves every seeded run unchanged.

use constraint_manifold::{Constraint, check_jacobian};
use domains::{Scene, load_scene, shipped_scenes};
use multimodal_planner::{GenericLeaf, Mode, MultiModalProblem};
use rand::{Rng, SeedableRng};
use transition_graph::FamilyId;

fn all() -> Vec<Scene> {
    shipped_scenes()
        .iter()
        .map(|(name, _)| load_scene(name).unwrap_or_else(|e| panic!("{name}: {e}")))
        .collect()
}

fn assert_same(what: &str, fused: &[f64], generic: &[f64]) {
    assert_eq!(fused.len(), generic.len(), "{what}");
    for (i, (a, b)) in fused.iter().zip(generic).enumerate() {
        assert!(
            (a - b).abs() <= 1e-12 && a.to_bits() == b.to_bits(),
            "{what}: entry {i}: fused {a} vs generic {b}"
        );
    }
}

#[test]
fn fused_leaf_equals_the_generic_leaf_for_every_shipped_family() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
    for s in all() {
        let n = s.dof();
        let mut q = vec![0.0; n];
        for f in 0..s.graph().family_count() {
            let id = FamilyId(f as u32);
            let d = s.coparameter_map(id).codim();
            for trial in 0..40 {
                let theta: Vec<f64> = (0..d).map(|_| rng.random_range(0.0..=1.0)).collect();
                let mode = Mode::new(id, theta.clone());
                let fused = s
                    .leaf_constraint(&mode)
                    .unwrap_or_else(|| panic!("{} family {f}: no fused leaf", s.name()));
                let generic =
                    GenericLeaf::try_new(s.family_constraint(id), s.coparameter_map(id), &theta)
                        .unwrap();
                assert_eq!(fused.ambient_dim(), generic.ambient_dim());
                assert_eq!(fused.codim(), generic.codim());
                let k = generic.codim();
                if trial % 2 == 0 {
                    s.bounds().sample_uniform(&mut rng, &mut q);
                } else {
                    s.bounds()
                        .sample_near(&mut rng, s.start_configuration(), 0.5, &mut q);
                }
                let what = format!("{} family {f} q {q:?}", s.name());
                // Poisoned output buffers: every entry must be written.
                let (mut a, mut b) = (vec![f64::NAN; k], vec![f64::NAN; k]);
                fused.function(&q, &mut a);
                generic.function(&q, &mut b);
                assert_same(&format!("{what}: F"), &a, &b);
                let (mut ja, mut jb) = (vec![f64::NAN; k * n], vec![f64::NAN; k * n]);
                fused.jacobian(&q, &mut ja);
                generic.jacobian(&q, &mut jb);
                assert_same(&format!("{what}: J"), &ja, &jb);
                let r = check_jacobian(&*fused, &q).unwrap();
                assert!(r.within(1e-6), "{what}: {r}");
            }
        }
    }
}

#[test]
fn fused_leaf_refuses_a_theta_of_the_wrong_length_like_the_generic_leaf() {
    for s in all() {
        for f in 0..s.graph().family_count() {
            let id = FamilyId(f as u32);
            let d = s.coparameter_map(id).codim();
            for len in std::iter::once(d + 1).chain(d.checked_sub(1)) {
                let theta = vec![0.5; len];
                let mode = Mode::new(id, theta.clone());
                assert!(
                    s.leaf_constraint(&mode).is_none(),
                    "{} family {f}",
                    s.name()
                );
                assert!(
                    GenericLeaf::try_new(s.family_constraint(id), s.coparameter_map(id), &theta)
                        .is_none()
                );
            }
        }
    }
}
