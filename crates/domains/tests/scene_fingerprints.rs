//! The loaded shipped scenes stay exactly what they were: the same families in the same
//! order, the same edges, the same projected start (to the bit), the same static geometry
//! and body shapes, and the same collision verdicts at fixed random configurations. A
//! refactor of the loader or of the shape types must not move any of these, or the
//! planner's fixed-seed work counts would change.

use domains::{Scene, load_scene, shipped_scenes};
use multimodal_planner::MultiModalProblem;
use rand::{Rng, SeedableRng};
use std::fmt::Write;
use transition_graph::FamilyId;

/// (scene, FNV-1a digest of its fingerprint, static items, obstacles), recorded before the
/// shape types were merged and the loader split.
const EXPECTED: &[(&str, u64, usize, usize)] = &[
    ("simple-monkey", 17047657873460479033, 4, 1),
    ("long-monkey-6", 16306673674763194774, 18, 0),
    ("long-monkey-9", 3669968814082833821, 27, 0),
    ("long-monkey-12", 10035972638048235601, 36, 0),
    ("lateral-monkey-1", 1474996957753665835, 23, 14),
    ("lateral-monkey-2", 13812288473460180838, 30, 21),
    ("lateral-monkey-3", 1789104082337144746, 33, 24),
    ("tall-handoff", 1166961650494505341, 13, 8),
];

fn fnv1a(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

fn fingerprint(s: &Scene) -> String {
    let mut out = String::new();
    let g = s.graph();
    for (i, name) in s.family_names().enumerate() {
        let id = FamilyId(i as u32);
        let next: Vec<u32> = g.out_neighbours(id).unwrap().iter().map(|f| f.0).collect();
        writeln!(out, "family {i} {name} {:?} -> {next:?}", s.family_kind(id)).unwrap();
    }
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    writeln!(out, "start {:?}", bits(s.start_configuration())).unwrap();
    let m = s.start_mode();
    writeln!(out, "start mode {} {:?}", m.family.0, bits(&m.theta)).unwrap();
    let goal = s.goal();
    writeln!(
        out,
        "goal {} {:?} {:?}",
        goal.family.0, goal.theta_lower, goal.theta_upper
    )
    .unwrap();
    for d in s.static_geometry() {
        writeln!(out, "static {d:?}").unwrap();
    }
    for d in s.shapes_at(s.start_configuration()) {
        writeln!(out, "at start {d:?}").unwrap();
    }
    let (lo, hi) = (s.bounds().lower(), s.bounds().upper());
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    for f in 0..g.family_count() {
        let verdicts: String = (0..200)
            .map(|_| {
                let q: Vec<f64> = lo
                    .iter()
                    .zip(hi)
                    .map(|(l, h)| rng.random_range(*l..=*h))
                    .collect();
                if s.is_collision_free(&q, FamilyId(f as u32)) {
                    '.'
                } else {
                    'x'
                }
            })
            .collect();
        writeln!(out, "collisions {f} {verdicts}").unwrap();
    }
    out
}

#[test]
fn shipped_scenes_load_to_the_same_problems() {
    let mut got = Vec::new();
    for (name, _) in shipped_scenes() {
        let s = load_scene(name).unwrap();
        let items = s.static_geometry().len();
        got.push((*name, fnv1a(&fingerprint(&s)), items, s.obstacles().len()));
    }
    assert_eq!(got, EXPECTED);
}
