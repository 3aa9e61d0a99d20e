//! Criterion benchmarks of the 3-D robot layer: one validity check of the shipped 7-DoF arm
//! among 20 obstacles (target <= 2 us median; at collision-free configurations, which test
//! every pair, and at random ones within the joint limits, as a sampler asks) and forward
//! kinematics with the full point Jacobian of its tool centre point (target <= 300 ns).

use criterion::{Criterion, criterion_group, criterion_main};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot3d::{Collider, Frames, Geometry, Obstacle, PointJacobian, Robot, Transform, shipped};
use std::hint::black_box;

fn arm() -> Robot {
    shipped::load("arm7").expect("shipped").expect("loads")
}

/// 20 obstacles around the arm: a table, shelves, posts and clutter (5 of each kind).
fn obstacles() -> Vec<Obstacle> {
    let mut out = Vec::new();
    let mut push = |name: String, xyz: [f64; 3], rpy: [f64; 3], geometry: Geometry| {
        out.push(Obstacle {
            name,
            pose: Transform::from_xyz_rpy(xyz, rpy),
            geometry,
        })
    };
    for i in 0..5 {
        let a = i as f64 * 1.2566;
        let (s, c) = a.sin_cos();
        push(
            format!("box{i}"),
            [0.75 * c, 0.75 * s, 0.1 + 0.2 * i as f64],
            [0.0, 0.0, a],
            Geometry::Box {
                half_extents: [0.1, 0.2, 0.05],
            },
        );
        push(
            format!("cylinder{i}"),
            [0.9 * (a + 0.6).cos(), 0.9 * (a + 0.6).sin(), 0.5],
            [0.0; 3],
            Geometry::Cylinder {
                radius: 0.05,
                half_length: 0.5,
            },
        );
        push(
            format!("sphere{i}"),
            [0.6 * (a + 0.3).cos(), 0.6 * (a + 0.3).sin(), 1.1],
            [0.0; 3],
            Geometry::Sphere { radius: 0.08 },
        );
        push(
            format!("capsule{i}"),
            [1.0 * (a + 0.9).cos(), 1.0 * (a + 0.9).sin(), 0.3],
            [1.2, 0.0, a],
            Geometry::Capsule {
                radius: 0.04,
                half_length: 0.2,
            },
        );
    }
    out
}

/// Configurations within the joint limits (a fixed seed), collision-free ones only when
/// `free`.
fn configurations(checker: &Collider, count: usize, free: bool) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let coords = checker.robot().coordinates().to_vec();
    let mut out = Vec::new();
    while out.len() < count {
        let q: Vec<f64> = coords
            .iter()
            .map(|c| rng.random_range(c.lower..=c.upper))
            .collect();
        if !free || checker.is_valid(&q) {
            out.push(q);
        }
    }
    out
}

fn validity(c: &mut Criterion) {
    let checker = Collider::new(arm(), obstacles(), &[]).expect("collider");
    for (name, free) in [("collision-free q", true), ("random q", false)] {
        let qs = configurations(&checker, 256, free);
        let mut i = 0;
        c.bench_function(&format!("arm7 validity, 20 obstacles ({name})"), |b| {
            b.iter(|| {
                i = (i + 1) % qs.len();
                black_box(checker.is_valid(black_box(&qs[i])))
            })
        });
    }
}

fn fk_jacobian(c: &mut Criterion) {
    let arm = arm();
    let tcp = arm.link_index("tcp").expect("tcp");
    let mut frames = Frames::new(&arm);
    let mut jac = PointJacobian::new(&arm);
    let q = [0.3, -0.6, 0.2, -2.1, 0.4, 1.7, 0.9];
    c.bench_function("arm7 FK + tcp Jacobian (6 x 7)", |b| {
        b.iter(|| {
            arm.forward_kinematics(black_box(&q), &mut frames)
                .expect("fk");
            jac.compute(&arm, &q, &frames, tcp, [0.0; 3])
                .expect("jacobian");
            black_box(jac.position[0] + jac.orientation[20])
        })
    });
}

criterion_group!(benches, validity, fk_jacobian);
criterion_main!(benches);
