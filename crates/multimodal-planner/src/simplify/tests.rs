//! The simplifier on the toy lines problem: a detour is cut, a redundant visit goes,
//! bad input is a typed error, a seed replays, and (property) simplification never adds a
//! mode change and always validates.

use super::*;
use crate::config::PlannerConfig;
use crate::mode::Mode;
use crate::toy::Lines;
use crate::validate::Violation;
use lead_planner::StrategyKind;
use proptest::prelude::*;
use transition_graph::FamilyId;

fn kind() -> StrategyKind {
    StrategyKind::Augmented
}

fn config() -> PlannerConfig {
    PlannerConfig {
        time_limit_s: Some(30.0),
        max_iterations: 20_000,
        ..PlannerConfig::default()
    }
}

/// Straight-line configurations from `a` through every later point, at most 0.04 apart,
/// corners included exactly.
fn polyline(points: &[[f64; 2]]) -> Vec<Vec<f64>> {
    let mut out = vec![points[0].to_vec()];
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        let d = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        let pieces = (d / 0.04).ceil().max(1.0) as usize;
        for k in 1..pieces {
            let t = k as f64 / pieces as f64;
            out.push(vec![a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
        out.push(b.to_vec());
    }
    out
}

/// A path of (H or V, theta, corner points) segments on the toy problem.
fn path(p: &Lines, segments: &[(bool, f64, &[[f64; 2]])]) -> MultiModalPath {
    MultiModalPath {
        segments: segments
            .iter()
            .map(|(horizontal, theta, points)| PathSegment {
                mode: Mode::new(if *horizontal { p.h } else { p.v }, vec![*theta]),
                configurations: polyline(points),
            })
            .collect(),
    }
}

/// The shortest mode sequence over the wall: H(0.1) -> V(0.3) -> H(0.8) -> V(0.9), with a
/// detour up to y = 0.98 and back on V(0.3).
fn detour(p: &Lines) -> MultiModalPath {
    path(
        p,
        &[
            (true, 0.1, &[[0.1, 0.1], [0.3, 0.1]]),
            (false, 0.3, &[[0.3, 0.1], [0.3, 0.98], [0.3, 0.8]]),
            (true, 0.8, &[[0.3, 0.8], [0.9, 0.8]]),
            (false, 0.9, &[[0.9, 0.8], [0.9, 0.5]]),
        ],
    )
}

fn simplified(p: &Lines, input: &MultiModalPath, seed: u64) -> Simplified {
    let planner = Planner::new(p, config(), kind()).expect("planner");
    simplify(&planner, input, SimplifyConfig::default(), seed).expect("simplifies")
}

fn valid(p: &Lines, path: &MultiModalPath) {
    validate(p, path, &ValidatorConfig::for_planner(&config())).expect("validates");
}

#[test]
fn a_detour_on_a_leaf_is_cut() {
    let p = Lines::new();
    let input = detour(&p);
    valid(&p, &input);
    let out = simplified(&p, &input, 1);
    valid(&p, &out.path);
    let r = &out.report;
    assert_eq!(r.outcome, SimplifyOutcome::Improved);
    assert_eq!((r.mode_changes_before, r.mode_changes_after), (3, 3));
    // The detour alone is 2 x 0.18 long; everything left of it is at least the L1 distance.
    assert!(r.length_after < r.length_before - 0.3, "{r:?}");
    let top = out.path.segments[1]
        .configurations
        .iter()
        .map(|q| q[1])
        .fold(f64::MIN, f64::max);
    assert!(
        top < 0.9,
        "the detour to y = 0.98 is still there (top {top})"
    );
    assert_eq!(r.length_after, path_length(&p, &out.path));
}

#[test]
fn a_redundant_back_and_forth_visit_goes() {
    let p = Lines::new();
    // H(0.1) -> V(0.2) (up and back down) -> H(0.1) again -> V(0.3) -> H(0.8) -> V(0.9).
    let input = path(
        &p,
        &[
            (true, 0.1, &[[0.1, 0.1], [0.2, 0.1]]),
            (false, 0.2, &[[0.2, 0.1], [0.2, 0.4], [0.2, 0.1]]),
            (true, 0.1, &[[0.2, 0.1], [0.3, 0.1]]),
            (false, 0.3, &[[0.3, 0.1], [0.3, 0.8]]),
            (true, 0.8, &[[0.3, 0.8], [0.9, 0.8]]),
            (false, 0.9, &[[0.9, 0.8], [0.9, 0.5]]),
        ],
    );
    valid(&p, &input);
    let out = simplified(&p, &input, 2);
    valid(&p, &out.path);
    assert_eq!(out.report.mode_changes_before, 5);
    assert_eq!(out.path.mode_changes(), 3, "{:?}", out.path.families());
    assert!(out.report.counts.mode_shortcuts >= 1);
    assert!(out.report.length_after < out.report.length_before);
}

#[test]
fn an_extra_regrasp_goes_through_a_new_transition() {
    let p = Lines::new();
    // H(0.1) -> V(0.2) -> H(0.3) -> V(0.35) -> H(0.8) -> V(0.9): V(0.2) and H(0.3) are not
    // needed, since H(0.1) meets V(0.35) directly (the edge H -> V).
    let input = path(
        &p,
        &[
            (true, 0.1, &[[0.1, 0.1], [0.2, 0.1]]),
            (false, 0.2, &[[0.2, 0.1], [0.2, 0.3]]),
            (true, 0.3, &[[0.2, 0.3], [0.35, 0.3]]),
            (false, 0.35, &[[0.35, 0.3], [0.35, 0.8]]),
            (true, 0.8, &[[0.35, 0.8], [0.9, 0.8]]),
            (false, 0.9, &[[0.9, 0.8], [0.9, 0.5]]),
        ],
    );
    valid(&p, &input);
    let out = simplified(&p, &input, 3);
    valid(&p, &out.path);
    assert_eq!(out.path.mode_changes(), 3, "{:?}", out.path.families());
}

#[test]
fn a_seed_replays_bit_for_bit() {
    let p = Lines::new();
    let planner = Planner::new(&p, config(), kind()).expect("planner");
    let input = planner.solve(5).into_path().expect("solved");
    let a = simplify(&planner, &input, SimplifyConfig::default(), 9).expect("a");
    let b = simplify(&planner, &input, SimplifyConfig::default(), 9).expect("b");
    assert_eq!(a.path, b.path);
    let strip = |r: &SimplifyReport| SimplifyReport {
        time: Duration::ZERO,
        ..r.clone()
    };
    assert_eq!(strip(&a.report), strip(&b.report));
}

#[test]
fn bad_input_is_a_typed_error() {
    let p = Lines::new();
    let planner = Planner::new(&p, config(), kind()).expect("planner");
    let run = |path: &MultiModalPath| simplify(&planner, path, SimplifyConfig::default(), 0);
    let empty = run(&MultiModalPath::default());
    assert!(matches!(
        empty,
        Err(SimplifyError::InvalidPath {
            violation: Violation::Empty { .. }
        })
    ));
    // A path of another problem: another start.
    let mut other = Lines::new();
    other.task.start.configuration = vec![0.2, 0.1];
    let foreign = detour(&Lines::new());
    let planner_other = Planner::new(&other, config(), kind()).expect("planner");
    let e = simplify(&planner_other, &foreign, SimplifyConfig::default(), 0);
    assert!(matches!(e, Err(SimplifyError::InvalidPath { .. })), "{e:?}");
    // Unknown family, wrong-length configurations, a path through the wall.
    let mut unknown = detour(&p);
    unknown.segments[2].mode.family = FamilyId(7);
    assert!(matches!(
        run(&unknown),
        Err(SimplifyError::InvalidPath { .. })
    ));
    let mut short = detour(&p);
    short.segments[1].configurations[3] = vec![0.3];
    assert!(matches!(
        run(&short),
        Err(SimplifyError::InvalidPath { .. })
    ));
    let through = path(&p, &[(true, 0.1, &[[0.1, 0.1], [0.9, 0.1]])]);
    assert!(matches!(
        run(&through),
        Err(SimplifyError::InvalidPath { .. })
    ));
    let bad = SimplifyConfig {
        relocation_radius: f64::NAN,
        ..SimplifyConfig::default()
    };
    assert!(matches!(
        Simplifier::new(&planner, bad),
        Err(SimplifyError::Config {
            field: "relocation_radius",
            ..
        })
    ));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Planner paths on the toy problem (with a random extra obstacle) never gain a mode
    /// change or length, and every returned path validates.
    #[test]
    fn never_worse_and_always_valid(
        plan_seed in 0u64..1_000,
        simplify_seed in any::<u64>(),
        obstacle in proptest::option::of((0.6f64..0.8, 0.1f64..0.5)),
    ) {
        let mut p = Lines::new();
        p.obstacle = obstacle.map(|(x, y)| [x, x + 0.1, y, y + 0.15]);
        let planner = Planner::new(&p, config(), kind()).expect("planner");
        let report = planner.solve(plan_seed);
        prop_assume!(report.solved());
        let input = report.into_path().expect("solved");
        let out = simplify(&planner, &input, SimplifyConfig::default(), simplify_seed)
            .expect("a planner path simplifies");
        valid(&p, &out.path);
        let r = &out.report;
        prop_assert!(r.mode_changes_after <= r.mode_changes_before);
        prop_assert!(
            r.mode_changes_after < r.mode_changes_before || r.length_after <= r.length_before
        );
        prop_assert!(!matches!(r.outcome, SimplifyOutcome::Rejected { .. }), "{:?}", r.outcome);
        prop_assert!(r.mode_changes_after >= 3);
    }
}

#[test]
fn the_unrolled_problem_plans_only_paths_within_its_limit() {
    let p = Lines::new();
    let planner = Planner::new(&p, config(), kind()).expect("planner");
    // The graph allows H -> V (one change); the wall needs three, so with a limit of 3
    // every plan has exactly 3, and each passes the validator of the original problem.
    for seed in 0..4 {
        let layered = layered::Layered::new(&p, planner.graph(), 3).expect("unrolled");
        let inner = Planner::new(&layered, config(), kind()).expect("planner");
        let path = inner.solve(seed).into_path().expect("solved within 3");
        let path = layered.original_path(path);
        assert_eq!(path.mode_changes(), 3, "{:?}", path.families());
        valid(&p, &path);
    }
    // No path of the graph has 0 changes (the start is not in the goal family).
    assert!(layered::Layered::new(&p, planner.graph(), 0).is_none());
}

#[test]
fn a_path_far_above_the_target_is_re_planned_within_it() {
    let p = Lines::new();
    let planner = Planner::new(&p, config(), kind()).expect("planner");
    // Five extra back-and-forth visits: the re-plan (target 1 + 1 = 2, then halfway) or the
    // mode shortcuts must bring it down to the three changes the wall needs.
    let input = path(
        &p,
        &[
            (true, 0.1, &[[0.1, 0.1], [0.2, 0.1]]),
            (false, 0.2, &[[0.2, 0.1], [0.2, 0.4]]),
            (true, 0.4, &[[0.2, 0.4], [0.25, 0.4]]),
            (false, 0.25, &[[0.25, 0.4], [0.25, 0.1]]),
            (true, 0.1, &[[0.25, 0.1], [0.3, 0.1]]),
            (false, 0.3, &[[0.3, 0.1], [0.3, 0.8]]),
            (true, 0.8, &[[0.3, 0.8], [0.9, 0.8]]),
            (false, 0.9, &[[0.9, 0.8], [0.9, 0.5]]),
        ],
    );
    valid(&p, &input);
    let settings = SimplifyConfig {
        mode_shortcut_attempts: 0,
        ..SimplifyConfig::default()
    };
    let out = simplify(&planner, &input, settings, 4).expect("simplifies");
    valid(&p, &out.path);
    assert_eq!(out.path.mode_changes(), 3, "{:?}", out.path.families());
    assert!(out.report.counts.replans >= 1, "{:?}", out.report.counts);
}

/// The toy problem with a validity that depends on the mode: valid where the toy is, and
/// only in H below theta 0.5 or in V from theta 0.5 on, so a wrong family or co-parameter
/// handed on changes the answer.
struct ModeDependent(Lines);

impl crate::problem::MultiModalProblem for ModeDependent {
    fn bounds(&self) -> &constraint_manifold::Bounds {
        self.0.bounds()
    }
    fn graph(&self) -> &transition_graph::TransitionGraph {
        self.0.graph()
    }
    fn family_constraint(&self, family: FamilyId) -> &dyn constraint_manifold::Constraint {
        self.0.family_constraint(family)
    }
    fn coparameter_map(&self, family: FamilyId) -> &dyn constraint_manifold::Constraint {
        self.0.coparameter_map(family)
    }
    fn is_valid(&self, q: &[f64], mode: &Mode) -> bool {
        self.0.is_valid(q, mode) && ((mode.family == self.0.h) == (mode.theta[0] < 0.5))
    }
    fn task(&self) -> &crate::query::Task {
        self.0.task()
    }
}

#[test]
fn the_unrolled_problem_checks_validity_in_the_original_mode() {
    let p = ModeDependent(Lines::new());
    let planner = Planner::new(&p, config(), kind()).expect("planner");
    let layered = layered::Layered::new(&p, planner.graph(), 4).expect("unrolled");
    let families = layered.graph().family_count() as u32;
    let q = [0.2, 0.3];
    // Interleaved families and co-parameters (and one of two co-parameters), so a mode left
    // over from the previous check would show.
    for k in 0..4 * families {
        let family = FamilyId(k % families);
        let theta = vec![f64::from(k % 7) / 6.0];
        let unrolled = Mode::new(family, theta.clone());
        let original = layered.original_path(MultiModalPath {
            segments: vec![PathSegment {
                mode: unrolled.clone(),
                configurations: vec![q.to_vec()],
            }],
        });
        let original = &original.segments[0].mode;
        assert_eq!(
            layered.is_valid(&q, &unrolled),
            p.is_valid(&q, original),
            "{unrolled:?} is {original:?}"
        );
    }
}

#[test]
fn pairs_on_one_leaf_come_first_then_the_narrowest() {
    let p = Lines::new();
    let seg = |h: bool, theta: f64| PathSegment {
        mode: Mode::new(if h { p.h } else { p.v }, vec![theta]),
        configurations: vec![vec![0.0, 0.0]],
    };
    // H(0.1) V(0.2) H(0.3) V(0.2) H(0.1): segments 0 and 4, 1 and 3 share a leaf.
    let path = [
        seg(true, 0.1),
        seg(false, 0.2),
        seg(true, 0.3),
        seg(false, 0.2),
        seg(true, 0.1),
    ];
    let order = mode_shortcut::pair_order(&path);
    assert_eq!(order, vec![(0, 4), (1, 3), (0, 2), (2, 4), (0, 3), (1, 4)]);
}

#[test]
fn simplifying_on_the_solve_s_roadmaps_plans_on_them_and_replays() {
    let p = Lines::new();
    let planner = Planner::new(&p, config(), kind()).expect("planner");
    let mut experience = planner.experience().expect("experience");
    let report = planner
        .solve_with_experience(3, &mut experience)
        .expect("fits");
    let input = report.path().expect("solved").clone();
    let roadmaps = experience.roadmaps();
    assert!(roadmaps > 0, "the solve planned on leaves");
    let simplifier = Simplifier::new(&planner, SimplifyConfig::default()).expect("settings");
    let out = simplifier
        .simplify_with_experience(&input, 3, &mut experience)
        .expect("simplifies");
    valid(&p, &out.path);
    assert!(out.path.mode_changes() <= input.mode_changes());
    // The roadmaps stay in the experience (grown, never dropped), and the same solve and
    // simplification on a fresh experience give the same path.
    assert!(experience.roadmaps() >= roadmaps);
    let mut again = planner.experience().expect("experience");
    let replayed = planner.solve_with_experience(3, &mut again).expect("fits");
    assert_eq!(replayed.path(), Some(&input));
    let out_again = simplifier
        .simplify_with_experience(&input, 3, &mut again)
        .expect("simplifies");
    assert_eq!(out_again.path, out.path);
}

#[test]
fn a_planner_s_report_is_simplified_as_its_path_is() {
    let p = Lines::new();
    let planner = Planner::new(&p, config(), kind()).expect("planner");
    let simplifier = Simplifier::new(&planner, SimplifyConfig::default()).expect("settings");
    let mut experience = planner.experience().expect("experience");
    let report = planner
        .solve_with_experience(3, &mut experience)
        .expect("fits");
    let mut out = simplifier
        .simplify_solution(&report, 3, &mut experience)
        .expect("simplifies")
        .expect("solved");
    valid(&p, &out.path);
    // The same solve and simplification of its path, validated again, give the same.
    let mut again = planner.experience().expect("experience");
    let replayed = planner.solve_with_experience(3, &mut again).expect("fits");
    let input = replayed.path().expect("solved");
    let mut checked = simplifier
        .simplify_with_experience(input, 3, &mut again)
        .expect("simplifies");
    out.report.time = Duration::ZERO;
    checked.report.time = Duration::ZERO;
    assert_eq!(out, checked);
    // Unsolved: nothing to simplify.
    let mut unsolved = report.clone();
    unsolved.outcome = crate::PlanOutcome::Failed(crate::SearchFailure::Stopped);
    assert_eq!(
        simplifier.simplify_solution(&unsolved, 3, &mut experience),
        Ok(None)
    );
    // A report of another shape (another start, an unknown family, short configurations,
    // none at all) is a typed error, not a panic.
    let mut faults: Vec<MultiModalPath> = vec![MultiModalPath::default(); 4];
    faults[0] = path(&p, &[(true, 0.1, &[[0.2, 0.1], [0.3, 0.1]])]);
    faults[1] = input.clone();
    faults[1].segments[0].mode.family = FamilyId(7);
    faults[2] = input.clone();
    faults[2].segments[0].configurations[0] = vec![0.1];
    for fault in faults {
        let mut foreign = report.clone();
        foreign.outcome = crate::PlanOutcome::Solved(fault);
        let e = simplifier.simplify_solution(&foreign, 3, &mut experience);
        assert!(matches!(e, Err(SimplifyError::InvalidPath { .. })), "{e:?}");
    }
}

#[test]
fn an_experience_of_other_single_mode_settings_is_a_typed_error() {
    let p = Lines::new();
    let planner = Planner::new(&p, config(), kind()).expect("planner");
    let other = PlannerConfig {
        single_mode_samples: config().single_mode_samples + 1,
        ..config()
    };
    let other = Planner::new(&p, other, kind()).expect("planner");
    let mut experience = other.experience().expect("experience");
    let input = detour(&p);
    let simplifier = Simplifier::new(&planner, SimplifyConfig::default()).expect("settings");
    assert_eq!(
        simplifier.simplify_with_experience(&input, 1, &mut experience),
        Err(SimplifyError::Experience)
    );
}

#[test]
fn the_projection_floor_grows_with_the_paths_mode_changes() {
    let stats = |projections, mode_changes| SearchStats {
        projections,
        mode_changes,
        ..SearchStats::default()
    };
    let config = SimplifyConfig::default();
    let (per_change, min) = (config.min_projections_per_change, config.min_projections);
    // A cheap solve: the floor is per mode change, above the absolute one.
    let short = config.clone().for_solve(&stats(100, 3));
    assert_eq!(short.max_projections, Some((per_change * 3).max(min)));
    let long = config.clone().for_solve(&stats(100, 16));
    assert_eq!(long.max_projections, Some(per_change * 16));
    // An expensive solve: its share.
    let costly = config.clone().for_solve(&stats(1_000_000, 16));
    let share = (config.work_share * 1_000_000.0).ceil() as u64;
    assert_eq!(costly.max_projections, Some(share));
    // No mode changes (nothing solved): the absolute floor; an explicit limit still caps.
    assert_eq!(
        config.clone().for_solve(&stats(0, 0)).max_projections,
        Some(min)
    );
    let capped = SimplifyConfig {
        max_projections: Some(10),
        ..config
    };
    assert_eq!(capped.for_solve(&stats(100, 16)).max_projections, Some(10));
}
