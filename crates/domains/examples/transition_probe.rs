//! How transition sampling's attempts end, per seed and projection rule, for one edge of a
//! scene: `cargo run --release -p domains --example transition_probe -- SCENE FROM TO [N]`.
//!
//! From the scene's start configuration (FROM must be the start family) it draws N attempts
//! into TO with uniform co-parameters, as the planner's transition sampling does, and counts
//! how many converge, land in the bounds, have a co-parameter in [0, 1] and are valid in
//! both modes; then, from the first transition found, the same for each family edge out of
//! TO (e.g. a handoff after a pick). Prints one row per (seed, projection rule).

use constraint_manifold::{Bounds, ProjectionConfig, ProjectionOptions, Projector, Stacked};
use multimodal_planner::{Mode, MultiModalProblem, coparameter_of, leaf_of};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::time::Instant;
use transition_graph::FamilyId;

#[derive(Clone, Copy)]
enum Seed {
    Uniform,
    Near(f64),
    Node,
}

#[derive(Default)]
struct Tally {
    converged: u32,
    in_bounds: u32,
    theta_ok: u32,
    valid: u32,
    first: Option<Vec<f64>>,
}

struct Rule {
    name: &'static str,
    damping: f64,
    max_step: Option<f64>,
    hold: bool,
}

#[allow(clippy::too_many_arguments)]
fn probe<P: MultiModalProblem + ?Sized>(
    p: &P,
    from_q: &[f64],
    from_mode: &Mode,
    to: FamilyId,
    seed: Seed,
    rule: &Rule,
    n: u32,
    iterations: usize,
) -> Tally {
    let bounds: &Bounds = p.bounds();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut projector = Projector::new(ProjectionConfig {
        max_iterations: iterations,
        ..ProjectionConfig::default()
    })
    .expect("valid");
    let options = ProjectionOptions {
        damping: rule.damping,
        max_step: rule.max_step,
        limits: rule.hold.then_some(bounds),
    };
    let from_leaf = leaf_of(p, from_mode).expect("leaf");
    let d = p.graph().family(to).expect("family").dim();
    let mut t = Tally::default();
    let mut q = vec![0.0; bounds.dim()];
    for _ in 0..n {
        let theta: Vec<f64> = (0..d).map(|_| rng.random::<f64>()).collect();
        let target = Mode::new(to, theta);
        let to_leaf = leaf_of(p, &target).expect("leaf");
        let both = Stacked::new(from_leaf.as_ref(), to_leaf.as_ref()).expect("stack");
        match seed {
            Seed::Uniform => bounds.sample_uniform(&mut rng, &mut q),
            Seed::Near(r) => bounds.sample_near(&mut rng, from_q, r, &mut q),
            Seed::Node => q.copy_from_slice(from_q),
        }
        if projector.project_with(&both, &mut q, &options).is_err() {
            continue;
        }
        t.converged += 1;
        if !bounds.wrap_into(&mut q) {
            continue;
        }
        t.in_bounds += 1;
        bounds.align_to(&mut q, from_q);
        let th = coparameter_of(p, to, &q);
        if th.iter().any(|x| !(0.0..=1.0).contains(x)) {
            continue;
        }
        t.theta_ok += 1;
        let mode = Mode::new(to, th);
        if p.is_valid(&q, from_mode) && p.is_valid(&q, &mode) {
            t.valid += 1;
            if t.first.is_none() {
                t.first = Some(q.clone());
            }
        }
    }
    t
}

fn family(p: &impl MultiModalProblem, name: &str) -> FamilyId {
    p.graph()
        .families()
        .iter()
        .find(|f| f.name() == name)
        .unwrap_or_else(|| panic!("no family {name}"))
        .id()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let scene = domains::load_any_scene(args.first().map_or("dual-arm-handoff", String::as_str))
        .expect("scene");
    let to = family(&scene, args.get(2).map_or("Held_L", String::as_str));
    let n: u32 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1000);
    let iterations: usize = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(50);
    let rules = [
        Rule {
            name: "newton",
            damping: 0.0,
            max_step: None,
            hold: false,
        },
        Rule {
            name: "newton+hold",
            damping: 0.0,
            max_step: None,
            hold: true,
        },
        Rule {
            name: "lm1e-3+hold",
            damping: 1e-3,
            max_step: None,
            hold: true,
        },
        Rule {
            name: "lm1e-2+hold",
            damping: 1e-2,
            max_step: None,
            hold: true,
        },
        Rule {
            name: "lm1e-1+hold",
            damping: 1e-1,
            max_step: None,
            hold: true,
        },
        Rule {
            name: "lm1e-2",
            damping: 1e-2,
            max_step: None,
            hold: false,
        },
        Rule {
            name: "lm1e-2+step0.5+hold",
            damping: 1e-2,
            max_step: Some(0.5),
            hold: true,
        },
    ];
    let seeds = [
        ("uniform", Seed::Uniform),
        ("near0.3", Seed::Near(0.3)),
        ("node", Seed::Node),
    ];
    let to_name = args.get(2).map_or("Held_L", String::as_str);
    let (start_q, start_mode) = (scene.start_configuration(), scene.start_mode());
    let edge = Edge {
        q: start_q,
        mode: start_mode,
        to,
        n,
        iterations,
    };
    println!("edge start -> {to_name}: {n} attempts, {iterations} iterations");
    println!("seed rule converged in_bounds theta_ok valid us/attempt");
    let Some(q) = rows(&scene, &edge, &seeds, &rules) else {
        return;
    };
    let mode = Mode::new(to, coparameter_of(&scene, to, &q));
    for (_, a, b) in scene.graph().edges() {
        if a != to {
            continue;
        }
        let name = scene.graph().family(b).expect("family").name();
        println!("edge {to_name} -> {name} from the first transition found");
        let edge = Edge {
            q: &q,
            mode: &mode,
            to: b,
            n,
            iterations,
        };
        rows(&scene, &edge, &seeds, &rules);
    }
}

/// One edge to probe: from (q, mode) into family `to`, `n` attempts of `iterations` steps.
struct Edge<'a> {
    q: &'a [f64],
    mode: &'a Mode,
    to: FamilyId,
    n: u32,
    iterations: usize,
}

/// Prints one row per (seed, rule) for `edge`; the first valid transition found.
fn rows<P: MultiModalProblem>(
    p: &P,
    edge: &Edge<'_>,
    seeds: &[(&str, Seed)],
    rules: &[Rule],
) -> Option<Vec<f64>> {
    let mut first = None;
    for (sname, seed) in seeds {
        for rule in rules {
            let started = Instant::now();
            let t = probe(
                p,
                edge.q,
                edge.mode,
                edge.to,
                *seed,
                rule,
                edge.n,
                edge.iterations,
            );
            let us = started.elapsed().as_secs_f64() * 1e6 / f64::from(edge.n);
            println!(
                "{sname} {} {} {} {} {} {us:.0}",
                rule.name, t.converged, t.in_bounds, t.theta_ok, t.valid
            );
            if first.is_none() {
                first = t.first;
            }
        }
    }
    first
}
