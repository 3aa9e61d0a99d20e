//! Whether a held object can be put into a resting family at all, and whether the leaf
//! planners find the held motion there:
//! `cargo run --release -p domains --example insertion_probe -- SCENE HELD REST [N]`.
//!
//! 1. N attempts into REST from uniform seeds (the damped, limit-holding projection of the
//!    7-DoF settings) for grasps in each fifth of HELD's first co-parameter (where along
//!    the object), the turn uniform: how many are valid in both modes, per fifth.
//! 2. From the first valid one, the object slid straight back along the world x axis in
//!    1 cm steps (the arm projected onto the held leaf with the object's pose fixed, from
//!    the previous step): how far it gets before a step is invalid, and what collides.
//! 3. Single-mode queries on the held leaf from the slid-out configuration back to the
//!    inserted one: the straight geodesic, then the PRM and RRT-Connect with several
//!    sample budgets (10 seeds each).

use constraint_manifold::{
    Constraint, ProjectionConfig, ProjectionOptions, Projector, Stacked, sample_interval,
};
use domains::SpatialScene;
use multimodal_planner::{Mode, MultiModalProblem, coparameter_of, leaf_of};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use single_mode_planner::{
    Budget, Geodesic, GeodesicConfig, LeafContext, Prm, PrmConfig, RrtConnect, RrtConnectConfig,
    SingleModePlanner, Space, StateValidity, WorkCounters,
};
use std::time::Instant;
use transition_graph::FamilyId;

/// Rows q[first + i] - target[i]: the object's seven pose coordinates fixed.
struct FixPose {
    n: usize,
    first: usize,
    target: Vec<f64>,
}

impl Constraint for FixPose {
    fn ambient_dim(&self) -> usize {
        self.n
    }
    fn codim(&self) -> usize {
        self.target.len()
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        for (i, t) in self.target.iter().enumerate() {
            out[i] = q[self.first + i] - t;
        }
    }
    fn jacobian(&self, _q: &[f64], out: &mut [f64]) {
        out.fill(0.0);
        for i in 0..self.target.len() {
            out[i * self.n + self.first + i] = 1.0;
        }
    }
}

fn family(p: &SpatialScene, name: &str) -> FamilyId {
    p.graph()
        .family_by_name(name)
        .unwrap_or_else(|| panic!("no family {name}"))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let any = domains::load_any_scene(&args[0]).expect("scene");
    let scene = any.spatial().expect("a 3-D scene");
    let held = family(scene, &args[1]);
    let rest = family(scene, &args[2]);
    let n: u32 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(2000);
    let bounds = scene.bounds();
    let mut projector = Projector::new(ProjectionConfig::default()).expect("valid");
    let options = ProjectionOptions {
        damping: 1e-3,
        max_step: None,
        limits: Some(bounds),
    };
    let goal = scene.goal();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut first: Option<(Vec<f64>, Mode)> = None;
    println!(
        "1. transitions {} -> {}, {n} attempts per fifth of the grasp",
        args[1], args[2]
    );
    for fifth in 0..5 {
        let (lo, hi) = (f64::from(fifth) / 5.0, f64::from(fifth + 1) / 5.0);
        let (mut converged, mut valid, started) = (0, 0, Instant::now());
        for _ in 0..n {
            let th = vec![sample_interval(&mut rng, lo, hi), rng.random::<f64>()];
            let hm = Mode::new(held, th);
            let ts: Vec<f64> = goal
                .theta_lower
                .iter()
                .zip(&goal.theta_upper)
                .map(|(l, u)| sample_interval(&mut rng, *l, *u))
                .collect();
            let sm = Mode::new(rest, ts);
            let (a, b) = (
                leaf_of(scene, &hm).expect("leaf"),
                leaf_of(scene, &sm).expect("leaf"),
            );
            let both = Stacked::new(a.as_ref(), b.as_ref()).expect("stack");
            let mut q = vec![0.0; bounds.dim()];
            bounds.sample_uniform(&mut rng, &mut q);
            if projector.project_with(&both, &mut q, &options).is_err() || !bounds.wrap_into(&mut q)
            {
                continue;
            }
            converged += 1;
            let t = coparameter_of(scene, rest, &q);
            if t.iter().any(|x| !(0.0..=1.0).contains(x)) {
                continue;
            }
            if scene.is_valid(&q, &hm) && scene.is_valid(&q, &Mode::new(rest, t)) {
                valid += 1;
                if first.is_none() {
                    first = Some((q.clone(), hm.clone()));
                }
            }
        }
        let ms = started.elapsed().as_secs_f64() * 1e3;
        println!("  along [{lo:.1}, {hi:.1}]: converged {converged}, valid {valid} ({ms:.0} ms)");
    }
    let Some((q_in, hm)) = first else {
        println!("no valid transition: nothing to slide");
        return;
    };
    println!("  first valid: grasp {:?}, q {:?}", hm.theta, fmt(&q_in));
    let hleaf = leaf_of(scene, &hm).expect("leaf");
    let obj = scene.objects()[0].first_coordinate;
    println!("2. slide back along -x in 1 cm steps");
    let mut q = q_in.clone();
    let mut q_out = q_in.clone();
    let mut steps = 0;
    for k in 1..=60 {
        let mut target = q_in[obj..obj + 7].to_vec();
        target[0] -= 0.01 * f64::from(k);
        let fix = FixPose {
            n: bounds.dim(),
            first: obj,
            target,
        };
        let both = Stacked::new(hleaf.as_ref(), &fix).expect("stack");
        let mut next = q.clone();
        if projector.project_with(&both, &mut next, &options).is_err()
            || !bounds.wrap_into(&mut next)
        {
            println!("  step {k}: the projection failed");
            break;
        }
        if !scene.is_valid(&next, &hm) {
            println!(
                "  step {k}: invalid: {:?}",
                scene.collision_report(&next, hm.family)
            );
            break;
        }
        steps = k;
        q = next;
        q_out.clone_from(&q);
    }
    println!(
        "  slid {steps} cm: object x {:.3} -> {:.3}",
        q_in[obj], q_out[obj]
    );
    if steps == 0 {
        return;
    }
    println!("3. held-leaf queries from the slid-out configuration to the inserted one");
    let space = Space::new(bounds.clone());
    let validity = |x: &[f64]| scene.is_valid(x, &hm);
    let validity: &dyn StateValidity = &validity;
    let geodesic = GeodesicConfig::default();
    {
        let mut ctx = LeafContext::new(hleaf.as_ref(), validity, &space, &mut projector);
        let mut g = Geodesic::new(geodesic).expect("valid");
        let mut out = Vec::new();
        let mut work = WorkCounters::default();
        let w = g.connect(&mut ctx, [&q_out, &q_in], &mut out, &mut work);
        println!(
            "  straight geodesic: {:?} ({} states), distance {:.3}",
            w.end,
            w.states,
            space.distance(&q_out, &q_in)
        );
    }
    queries(
        &mut projector,
        hleaf.as_ref(),
        validity,
        &space,
        &[(q_out, q_in.clone())],
        &[100, 1000],
    );
    let Some(table) = args.get(4).map(|n| family(scene, n)) else {
        return;
    };
    println!(
        "4. held-leaf queries from picks off {} to other insertions, same grasp",
        args[4]
    );
    let (mut picks, mut inserts) = (Vec::new(), Vec::new());
    for _ in 0..20_000 {
        if picks.len() >= 3 && inserts.len() >= 3 {
            break;
        }
        let (to, list) = if picks.len() < 3 {
            (table, &mut picks)
        } else {
            (rest, &mut inserts)
        };
        let t: Vec<f64> = if to == rest {
            goal.theta_lower
                .iter()
                .zip(&goal.theta_upper)
                .map(|(l, u)| sample_interval(&mut rng, *l, *u))
                .collect()
        } else {
            (0..3).map(|_| rng.random::<f64>()).collect()
        };
        let m = Mode::new(to, t);
        let leaf = leaf_of(scene, &m).expect("leaf");
        let both = Stacked::new(hleaf.as_ref(), leaf.as_ref()).expect("stack");
        let mut q = vec![0.0; bounds.dim()];
        bounds.sample_uniform(&mut rng, &mut q);
        if projector.project_with(&both, &mut q, &options).is_err() || !bounds.wrap_into(&mut q) {
            continue;
        }
        bounds.align_to(&mut q, &q_in);
        let t = coparameter_of(scene, to, &q);
        if t.iter().all(|x| (0.0..=1.0).contains(x))
            && scene.is_valid(&q, &hm)
            && scene.is_valid(&q, &Mode::new(to, t))
        {
            list.push(q);
        }
    }
    let pairs: Vec<_> = picks
        .iter()
        .flat_map(|p| inserts.iter().map(|i| (p.clone(), i.clone())))
        .collect();
    println!(
        "  {} picks, {} insertions: {} queries",
        picks.len(),
        inserts.len(),
        pairs.len()
    );
    queries(
        &mut projector,
        hleaf.as_ref(),
        validity,
        &space,
        &pairs,
        &[1000],
    );
}

/// Each planner kind with each budget on every (start, goal) pair, 3 seeds each: how many
/// succeed and how long they take.
fn queries(
    projector: &mut Projector,
    leaf: &dyn Constraint,
    validity: &dyn StateValidity,
    space: &Space,
    pairs: &[(Vec<f64>, Vec<f64>)],
    budgets: &[u64],
) {
    let geodesic = GeodesicConfig::default();
    for &samples in budgets {
        for kind in ["prm", "rrt-connect"] {
            let (mut ok, mut n, started) = (0, 0, Instant::now());
            for (start, goal) in pairs {
                for seed in 0..3 {
                    let mut rng = ChaCha8Rng::seed_from_u64(seed);
                    let mut ctx = LeafContext::new(leaf, validity, space, projector);
                    let budget = Budget {
                        max_samples: samples,
                        max_extensions: None,
                        time_limit: None,
                    };
                    let r = if kind == "prm" {
                        let mut p = Prm::new(PrmConfig {
                            geodesic,
                            ..PrmConfig::default()
                        })
                        .expect("valid");
                        p.plan(&mut ctx, start, goal, &budget, &mut rng).is_ok()
                    } else {
                        let mut p = RrtConnect::new(RrtConnectConfig {
                            geodesic,
                            ..RrtConnectConfig::default()
                        })
                        .expect("valid");
                        p.plan(&mut ctx, start, goal, &budget, &mut rng).is_ok()
                    };
                    ok += usize::from(r);
                    n += 1;
                }
            }
            println!(
                "  {kind} {samples} samples: {ok}/{n} ({:.2} s per query)",
                started.elapsed().as_secs_f64() / f64::from(n.max(1))
            );
        }
    }
}

fn fmt(q: &[f64]) -> Vec<String> {
    q.iter().map(|x| format!("{x:.3}")).collect()
}
