//! The validator catches each way a path can be wrong: a planned path on the toy problem is
//! corrupted in one way at a time and the named violation must come back.

mod common;

use multimodal_planner::toy::Lines;
use multimodal_planner::{
    Mode, MultiModalPath, Planner, PlannerConfig, StrategyKind, ValidatorConfig, Violation,
    validate,
};

fn solved() -> (Lines, MultiModalPath, ValidatorConfig) {
    let p = common::lines();
    let cfg = PlannerConfig::default();
    let path = Planner::new(&p, cfg.clone(), StrategyKind::Augmented)
        .unwrap()
        .solve(3)
        .into_path()
        .expect("solves");
    (p, path, ValidatorConfig::for_planner(&cfg))
}

#[test]
fn the_planned_path_is_valid() {
    let (p, path, v) = solved();
    validate(&p, &path, &v).unwrap();
}

#[test]
fn off_leaf_state_is_caught() {
    let (p, mut path, v) = solved();
    let seg = &mut path.segments[0];
    let mid = seg.configurations.len() / 2;
    seg.configurations[mid][1] += 1e-3; // leaves y = theta
    let e = validate(&p, &path, &v).unwrap_err();
    assert!(
        matches!(e, Violation::OffLeaf { at, .. } if at.segment == 0 && at.index == mid),
        "{e}"
    );
}

#[test]
fn collision_is_caught() {
    let (mut p, path, v) = solved();
    let q = path.segments[0].configurations[1].clone();
    p.obstacle = Some([q[0] - 1e-6, q[0] + 1e-6, q[1] - 1e-6, q[1] + 1e-6]);
    let e = validate(&p, &path, &v).unwrap_err();
    assert!(
        matches!(e, Violation::Invalid { at } if at.segment == 0 && at.index == 1),
        "{e}"
    );
}

#[test]
fn gap_is_caught() {
    let (p, mut path, v) = solved();
    let seg = &mut path.segments[1];
    assert!(seg.configurations.len() >= 3);
    seg.configurations.remove(1);
    seg.configurations.remove(1);
    let e = validate(&p, &path, &v);
    assert!(
        matches!(e, Err(Violation::Gap { at, .. }) if at.segment == 1),
        "{e:?}"
    );
}

#[test]
fn wrong_transition_is_caught() {
    let (p, mut path, v) = solved();
    // Two consecutive segments in the same family: not an edge of the graph.
    let fam = path.segments[0].mode.family;
    path.segments[1].mode = Mode::new(fam, path.segments[1].mode.theta.clone());
    let e = validate(&p, &path, &v).unwrap_err();
    assert!(
        matches!(
            e,
            Violation::NotAnEdge { segment: 1, .. }
                | Violation::TransitionOffLeaf { segment: 1, .. }
        ),
        "{e}"
    );
    // A transition configuration that is not on the next leaf.
    let (p, mut path, v) = solved();
    path.segments[1].mode.theta[0] = (path.segments[1].mode.theta[0] + 0.05).min(1.0);
    let e = validate(&p, &path, &v).unwrap_err();
    assert!(
        matches!(e, Violation::TransitionOffLeaf { segment: 1, .. }),
        "{e}"
    );
    // Segments that do not meet.
    let (p, mut path, v) = solved();
    path.segments[1].configurations[0][0] += 1e-6;
    let e = validate(&p, &path, &v).unwrap_err();
    assert!(
        matches!(
            e,
            Violation::Disconnected {
                segment: 1,
                previous: 0
            }
        ),
        "{e}"
    );
}

#[test]
fn wrong_goal_and_wrong_start_are_caught() {
    let (p, mut path, v) = solved();
    path.segments.pop();
    let e = validate(&p, &path, &v).unwrap_err();
    assert!(matches!(e, Violation::NotInGoal { .. }), "{e}");
    let (mut p, path, v) = solved();
    p.task.goal.theta_lower = vec![0.0];
    p.task.goal.theta_upper = vec![0.01];
    let e = validate(&p, &path, &v).unwrap_err();
    assert!(matches!(e, Violation::NotInGoal { .. }), "{e}");
    let (p, mut path, v) = solved();
    path.segments[0].configurations[0][0] += 0.01;
    let e = validate(&p, &path, &v).unwrap_err();
    assert!(matches!(e, Violation::WrongStart { .. }), "{e}");
    let e = validate(&p, &MultiModalPath::default(), &v).unwrap_err();
    assert!(matches!(e, Violation::Empty { .. }), "{e}");
}

#[test]
fn malformed_input_is_caught_without_panic() {
    let (p, mut path, v) = solved();
    path.segments[1].configurations[2] = vec![f64::NAN, 0.5];
    assert!(matches!(
        validate(&p, &path, &v),
        Err(Violation::Malformed { .. })
    ));
    let (p, mut path, v) = solved();
    path.segments[1].configurations[2] = vec![0.5];
    assert!(matches!(
        validate(&p, &path, &v),
        Err(Violation::Malformed { .. })
    ));
    let (p, mut path, v) = solved();
    path.segments[1].mode.theta = vec![1.5];
    assert!(matches!(
        validate(&p, &path, &v),
        Err(Violation::BadMode { segment: 1, .. })
    ));
    let (p, mut path, v) = solved();
    path.segments[1].mode.family = transition_graph::FamilyId(99);
    assert!(matches!(
        validate(&p, &path, &v),
        Err(Violation::BadMode { segment: 1, .. })
    ));
}

#[test]
fn motion_through_an_obstacle_is_caught() {
    // A sliver of obstacle at the first interior check point of a motion longer than the
    // resolution, touching neither end.
    let (mut p, path, v) = solved();
    let (s, i, a, b) = path
        .segments
        .iter()
        .enumerate()
        .flat_map(|(s, seg)| {
            seg.configurations
                .windows(2)
                .enumerate()
                .map(move |(i, w)| (s, i + 1, w[0].clone(), w[1].clone()))
        })
        .find(|(_, _, a, b)| ((a[0] - b[0]).hypot(a[1] - b[1])) > 2.0 * v.resolution)
        .expect("a long enough motion");
    let m = ((a[0] - b[0]).hypot(a[1] - b[1]) / v.resolution).ceil();
    let t = 1.0 / m;
    let mid = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
    let r = 1e-9;
    p.obstacle = Some([mid[0] - r, mid[0] + r, mid[1] - r, mid[1] + r]);
    let e = validate(&p, &path, &v).unwrap_err();
    assert!(
        matches!(e, Violation::MotionInvalid { at, .. } if at.segment == s && at.index == i),
        "{e}"
    );
}

#[test]
fn a_motion_and_its_reverse_are_checked_at_the_same_points() {
    // A zero-width obstacle exactly at the first interior check point of 0.30 -> 0.38
    // (computed as the validator does, from the smaller endpoint). The path reaches 0.38
    // by a hop whose check points miss it (0.28 -> 0.38), then comes back 0.38 -> 0.30:
    // that reversed motion must be checked at the very same, bit-identical point.
    let (mut p, _, v) = solved();
    let (lo, hi) = (0.3f64, 0.38f64);
    let m = ((hi - lo) / v.resolution).ceil();
    let x = lo + (1.0 / m) * (hi - lo);
    p.obstacle = Some([x, x, 0.1, 0.1]);
    let path = MultiModalPath {
        segments: vec![multimodal_planner::PathSegment {
            mode: Mode::new(p.h, vec![0.1]),
            configurations: [0.1, 0.2, 0.28, hi, lo]
                .iter()
                .map(|&x| vec![x, 0.1])
                .collect(),
        }],
    };
    let e = validate(&p, &path, &v).unwrap_err();
    assert!(
        matches!(e, Violation::MotionInvalid { at, .. } if at.index == 4),
        "{e}"
    );
}
