//! Criterion micro-benchmarks of the hot paths of leadplan, one group per layer.
//!
//! Run with `cargo bench -p leadplan-bench --bench micro`.

use criterion::{Criterion, criterion_group, criterion_main};

mod projection {
    //! Projection and Newton-step benchmarks (constraint-manifold).
    use constraint_manifold::example_constraints::{ChainTarget, PlanarChain, Sphere};
    use constraint_manifold::{Constraint, Projector, minimum_norm_step};
    use criterion::Criterion;
    use std::hint::black_box;

    /// A k x n Jacobian of a smooth, well-conditioned system (rows of a 9- or 15-link chain
    /// with different tip targets), with a residual, for timing one linear-algebra step.
    fn system(k: usize, n: usize) -> (Vec<f64>, Vec<f64>) {
        let mut jac = vec![0.0; k * n];
        let q: Vec<f64> = (0..n).map(|i| 0.3 * ((i * 7) % 5) as f64 - 0.5).collect();
        for r in 0..k.div_ceil(2) {
            let c = PlanarChain::new(n, 0.1 + 0.05 * r as f64, ChainTarget::AtPoint(0.3, 0.1))
                .expect("valid chain");
            let mut j2 = vec![0.0; 2 * n];
            c.jacobian(&q, &mut j2);
            let rows = (k - 2 * r).min(2);
            jac[2 * r * n..(2 * r + rows) * n].copy_from_slice(&j2[..rows * n]);
            // Make the blocks independent: shift each block's weight along the chain.
            for j in 0..n {
                for row in 0..rows {
                    jac[(2 * r + row) * n + j] *= 1.0 + (j * (r + 1)) as f64 * 0.1;
                }
            }
        }
        let f = (0..k).map(|i| 0.01 * (i as f64 + 1.0)).collect();
        (jac, f)
    }

    pub fn bench(c: &mut Criterion) {
        let mut g = c.benchmark_group("projection");
        for (k, n) in [(2, 9), (6, 15)] {
            let (jac, f) = system(k, n);
            let mut step = vec![0.0; n];
            g.bench_function(format!("newton_step_{k}x{n}"), |b| {
                b.iter(|| {
                    minimum_norm_step(k, n, black_box(&jac), black_box(&f), &mut step);
                    black_box(&step);
                })
            });
        }
        let sphere = Sphere::unit(3);
        let mut p = Projector::default();
        g.bench_function("project_sphere", |b| {
            b.iter(|| {
                let mut q = black_box([0.3, 1.6, -0.4]);
                p.project(&sphere, &mut q).expect("projects");
                black_box(q)
            })
        });
        let chain = PlanarChain::new(9, 0.15, ChainTarget::AtPoint(0.6, 0.4)).expect("valid");
        g.bench_function("project_9d_2_constraints", |b| {
            b.iter(|| {
                let mut q = black_box([0.3, -0.2, 0.5, 0.1, -0.4, 0.2, 0.3, -0.1, 0.2]);
                p.project(&chain, &mut q).expect("projects");
                black_box(q)
            })
        });
        g.finish();
    }
}

fn all(c: &mut Criterion) {
    projection::bench(c);
}

criterion_group!(micro, all);
criterion_main!(micro);
