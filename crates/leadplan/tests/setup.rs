//! The library door end to end on a shipped scene: solve and validate, seeds that replay,
//! experience kept between queries, a saved prior, another query's plan file, and typed
//! errors for bad input.

use leadplan::{Error, Invalid, Query, QueryStart, Setup, StrategyKind, ValidatorConfig};
use multimodal_planner::MultiModalProblem;

const SCENE: &str = "simple-monkey";

fn setup() -> Setup {
    let mut s = Setup::new(SCENE).expect("shipped scene");
    s.set_time_limit(60.0).expect("positive");
    s
}

#[test]
fn a_solve_validates_and_a_seed_replays_bit_for_bit() {
    let mut s = setup();
    let a = s.solve(3).expect("plannable");
    assert!(a.solved(), "{:?}", a.report.failure());
    let verdict = s
        .validate(&a.plan, &ValidatorConfig::default())
        .expect("same scene");
    assert!(verdict.is_ok(), "{verdict:?}");
    let b = s.solve(3).expect("plannable");
    assert_eq!(a.plan.to_json(), b.plan.to_json());
    let c = s.solve(4).expect("plannable");
    assert_ne!(a.plan.to_json(), c.plan.to_json());
}

#[test]
fn kept_experience_grows_and_a_fresh_one_replays_the_plain_solve() {
    let mut plain = setup();
    let cold = plain.solve(5).expect("plannable");
    let mut kept = setup();
    kept.keep_experience(true);
    let first = kept.solve(5).expect("plannable");
    // A fresh experience is the plain solve, bit for bit.
    assert_eq!(cold.plan.to_json(), first.plan.to_json());
    let after_one = kept.experience().expect("kept").roadmap_nodes();
    assert!(after_one > 0);
    let second = kept.solve(6).expect("plannable");
    assert!(second.solved());
    let experience = kept.experience().expect("kept");
    assert_eq!(experience.queries(), 2);
    assert!(experience.roadmap_nodes() >= after_one);
    assert!(
        kept.validate(&second.plan, &ValidatorConfig::default())
            .expect("same scene")
            .is_ok()
    );
    kept.keep_experience(false);
    assert!(kept.experience().is_none());
}

#[test]
fn saved_weights_load_back_as_a_prior() {
    let dir = std::env::temp_dir().join(format!("leadplan-setup-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("w.json");
    let mut s = setup();
    let first = s.solve(2).expect("plannable");
    s.save_weights(&first, &path).expect("writable");
    s.load_prior(&path).expect("weights of this scene");
    let primed = s.solve(2).expect("plannable");
    assert!(primed.solved());
    // Another strategy's layout is refused with a typed error.
    s.set_strategy(StrategyKind::Dijkstra);
    assert!(matches!(s.load_prior(&path), Err(Error::Usage { .. })));
    s.set_strategy(StrategyKind::Uniform);
    assert!(matches!(s.load_prior(&path), Err(Error::Usage { .. })));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_query_is_recorded_in_its_plan_and_validated_against_it() {
    let mut s = setup();
    let scene = &s.scene().scene;
    let query = Query {
        start: Some(QueryStart {
            configuration: scene.start_configuration().to_vec(),
            mode: scene.start_mode().clone(),
        }),
        goal: Some(scene.goal().clone()),
    };
    let solution = s.solve_query(&query, 1).expect("plannable");
    assert!(solution.solved());
    assert_eq!(solution.plan.query.as_ref(), Some(&query));
    let text = solution.plan.to_json();
    let back = leadplan::PlanFile::parse(&text, "q.json").expect("round trip");
    assert_eq!(back, solution.plan);
    assert!(
        s.validate(&back, &ValidatorConfig::default())
            .expect("same scene")
            .is_ok()
    );
    // The same path checked against another start is invalid, not an error.
    let mut moved = back.clone();
    if let Some(q) = moved.query.as_mut().and_then(|q| q.start.as_mut()) {
        q.configuration[0] += 0.5;
    }
    assert!(matches!(
        s.validate(&moved, &ValidatorConfig::default()),
        Ok(Err(Invalid::Violation(_)))
    ));
}

#[test]
fn bad_input_is_a_typed_error() {
    assert!(matches!(
        Setup::new("no-such-scene"),
        Err(Error::Scene { unknown: true, .. })
    ));
    let e = Setup::from_toml("name = 3\n", "broken.toml").expect_err("malformed");
    assert!(e.to_string().contains("broken.toml"), "{e}");
    let mut s = setup();
    assert!(matches!(s.set_time_limit(-1.0), Err(Error::Usage { .. })));
    let query = Query {
        start: Some(QueryStart {
            configuration: vec![0.0],
            mode: s.scene().scene.start_mode().clone(),
        }),
        goal: None,
    };
    assert!(matches!(
        s.solve_query(&query, 1),
        Err(Error::Problem { .. })
    ));
}

/// Issue 17, problem 6: editing only a comment (or spacing) keeps a scene's plans valid;
/// changing a number does not; plan files of earlier releases (digest of the file's bytes)
/// still validate against the same file.
#[test]
fn the_scene_digest_covers_meaning_not_comments() {
    let mut s = setup();
    let solution = s.solve(3).expect("plannable");
    let text = domains::shipped_scene_text(SCENE).expect("shipped");
    let dir = std::env::temp_dir().join(format!("leadplan-digest-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let write = |name: &str, body: &str| {
        let path = dir.join(name);
        std::fs::write(&path, body).expect("scene written");
        Setup::new(path.to_str().expect("utf-8 path")).expect("loads")
    };
    let commented = write(
        "commented.toml",
        &format!("# an author's note\n\n{text}\n# the end\n"),
    );
    assert_eq!(commented.digest(), s.digest());
    let verdict = commented.validate(&solution.plan, &ValidatorConfig::default());
    assert!(matches!(verdict, Ok(Ok(_))), "{verdict:?}");

    let ledge = "center = [-0.75, 2.15]";
    assert!(text.contains(ledge), "the ledge stands at (-0.75, 2.15)");
    let changed = write(
        "changed.toml",
        &text.replacen(ledge, "center = [-0.75, 2.1501]", 1),
    );
    assert_ne!(changed.digest(), s.digest());
    assert!(matches!(
        changed.validate(&solution.plan, &ValidatorConfig::default()),
        Err(Error::WrongScene { .. })
    ));

    let mut legacy = solution.plan.clone();
    legacy.scene_digest = leadplan::scene::bytes_digest(text.as_bytes());
    assert!(matches!(
        s.validate(&legacy, &ValidatorConfig::default()),
        Ok(Ok(_))
    ));
    assert!(matches!(
        commented.validate(&legacy, &ValidatorConfig::default()),
        Err(Error::WrongScene { .. })
    ));
    let _ = std::fs::remove_dir_all(&dir);
}
