//! Projects random points onto the torus (R = 2, r = 1) and onto the circle where it meets
//! a sphere, and prints the work and the residuals.
//!
//! `cargo run --release -p constraint-manifold --example project`

use constraint_manifold::example_constraints::{Sphere, Torus};
use constraint_manifold::{Bounds, Intersection, Projector, sample_on_manifold};
use rand::SeedableRng;

fn main() {
    let torus = Torus::new(2.0, 1.0).expect("valid radii");
    let sphere = Sphere::new(vec![0.0; 3], 5f64.sqrt()).expect("valid sphere");
    let circle = Intersection::new(vec![&torus, &sphere]).expect("same ambient dimension");
    let bounds = Bounds::cube(3, -4.0, 4.0).expect("finite box");
    let mut projector = Projector::default();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let mut q = [0.0; 3];
    for (name, manifold) in [
        ("torus", &torus as &dyn constraint_manifold::Constraint),
        ("torus ∩ sphere", &circle),
    ] {
        projector.reset_stats();
        let mut worst: f64 = 0.0;
        for _ in 0..1000 {
            if sample_on_manifold(manifold, &mut projector, &bounds, &mut rng, 20, &mut q).is_ok() {
                worst = worst.max(projector.residual_norm(manifold, &q));
            }
        }
        let s = projector.stats();
        println!(
            "{name}: {} projections, {} failed, {:.2} Newton steps each, worst residual {worst:.2e}",
            s.projections,
            s.failures,
            s.newton_steps as f64 / s.projections as f64
        );
    }
}
