//! A scene carries its planner settings (issue 12): the optional `[planner]` table of the
//! scene format, planar and 3-D alike, is the base of every solve of the scene, left out
//! of its digest, listed by `leadplan info`, located when wrong (exit 2), and layered
//! under `--config` (key by key, nested tables merged) and the command line's flags.

mod common;

use common::{assert_report, code, leadplan, s, stderr, stdout_after};
use leadplan::{PlannerConfig, Setup};
use std::path::PathBuf;

/// The shipped planar scene's file, to which tests add a `[planner]` table.
fn simple_monkey() -> String {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../domains/simple-monkey.toml"
    );
    std::fs::read_to_string(path).expect("shipped scene file")
}

/// `text` written as `name` into a fresh folder of the test `test`.
fn write(test: &str, name: &str, text: &str) -> PathBuf {
    let dir = common::temp("scene-planner", test);
    let path = dir.join(name);
    std::fs::write(&path, text).expect("written");
    path
}

/// simple-monkey with a `[planner]` table.
fn planar_with(planner: &str) -> String {
    format!("{}\n[planner]\n{planner}", simple_monkey())
}

#[test]
fn a_planar_table_is_the_setups_base_config() {
    let text =
        planar_with("goal_bias = 0.2\nmax_iterations = 5000\n[planner.weights]\nspread = 0.5\n");
    let setup = Setup::from_toml(&text, "simple-monkey-tuned.toml").expect("loads");
    let c = setup.config();
    assert_eq!((c.goal_bias, c.max_iterations), (0.2, 5000));
    assert_eq!(c.weights.spread, 0.5);
    let d = PlannerConfig::default();
    assert_eq!(c.weights.cutoff, d.weights.cutoff);
    assert_eq!(c.delta, d.delta);
    // A scene without a table: the defaults.
    assert_eq!(Setup::new("simple-monkey").expect("shipped").config(), &d);
    assert_eq!(Setup::new("monkey-3d").expect("shipped").config(), &d);
}

#[test]
fn the_3d_handoff_carries_its_measured_settings() {
    let setup = Setup::new("dual-arm-handoff").expect("shipped");
    let expected = PlannerConfig {
        transition_damping: 0.001,
        transition_hold_limits: true,
        transition_node_probability: 0.25,
        transition_near_radius: 0.3,
        ..PlannerConfig::default()
    };
    assert_eq!(setup.config(), &expected);
    // The planner settings are not part of the meaning: the digest is the one the scene
    // had when the settings were a separate file (plans written then stay valid).
    assert_eq!(setup.digest(), "scene-fnv1a64:02d34ab3591d9c96");
}

#[test]
fn config_overrides_one_key_and_keeps_the_scenes_others() {
    let mut setup = Setup::new("dual-arm-handoff").expect("shipped");
    let file = write("override", "planner.toml", "transition_near_radius = 0.5\n");
    setup.read_config(&file).expect("reads");
    let c = setup.config();
    assert_eq!(c.transition_near_radius, 0.5);
    assert_eq!(c.transition_damping, 0.001);
    assert!(c.transition_hold_limits);
    assert_eq!(c.transition_node_probability, 0.25);
    // read_config layers onto the scene's settings, not onto what set_config set.
    setup
        .set_config(PlannerConfig::default())
        .expect("valid settings");
    assert_eq!(setup.config(), &PlannerConfig::default());
    setup.read_config(&file).expect("reads");
    assert_eq!(setup.config().transition_damping, 0.001);
}

#[test]
fn nested_tables_merge_key_by_key() {
    let text = planar_with("goal_bias = 0.2\n[planner.weights]\nspread = 0.5\ncells_per_dim = 8\n");
    let mut setup = Setup::from_toml(&text, "s.toml").expect("loads");
    let file = write(
        "nested",
        "planner.toml",
        "delta = 0.04\n[weights]\ncells_per_dim = 6\ncutoff = 0.2\n",
    );
    setup.read_config(&file).expect("reads");
    let c = setup.config();
    assert_eq!((c.goal_bias, c.delta), (0.2, 0.04));
    assert_eq!(
        c.weights.spread, 0.5,
        "the scene's key the file does not set"
    );
    assert_eq!(
        c.weights.cells_per_dim, 6,
        "the file's key over the scene's"
    );
    assert_eq!(
        c.weights.cutoff, 0.2,
        "the file's key the scene does not set"
    );
    let d = PlannerConfig::default().weights;
    assert_eq!(c.weights.success_penalty, d.success_penalty);
}

#[test]
fn the_time_limit_flag_is_over_every_file() {
    let text = planar_with("time_limit_s = 5.0\n");
    let scene = write("flags", "scene.toml", &text);
    let file = scene.with_file_name("planner.toml");
    std::fs::write(&file, "time_limit_s = 7.0\n").expect("written");
    let mut setup = Setup::new(s(&scene)).expect("loads");
    assert_eq!(setup.config().time_limit_s, Some(5.0));
    setup.read_config(&file).expect("reads");
    assert_eq!(setup.config().time_limit_s, Some(7.0));
    setup.set_time_limit(9.0).expect("valid");
    assert_eq!(setup.config().time_limit_s, Some(9.0));
}

#[test]
fn planner_settings_leave_the_digest_and_plans_valid() {
    let plain = Setup::new("simple-monkey").expect("shipped");
    let tuned_text = planar_with("goal_bias = 0.3\n[planner.weights]\nspread = 0.5\n");
    let tuned_file = write("digest", "simple-monkey.toml", &tuned_text);
    let tuned = Setup::new(s(&tuned_file)).expect("loads");
    assert_eq!(tuned.digest(), plain.digest());
    assert_ne!(tuned.config(), plain.config());
    // A plan of the shipped scene validates on the tuned copy, by the command too.
    let plan = tuned_file.with_file_name("plan.json");
    let o = leadplan(&["solve", "simple-monkey", "--seed", "1", "--plan", s(&plan)]);
    stdout_after(&o, 0);
    assert!(tuned.read_plan(&plan).is_ok());
    let o = leadplan(&["validate", s(&tuned_file), s(&plan)]);
    assert!(stdout_after(&o, 0).starts_with("valid:"));
    // A change of the scene itself still changes the digest.
    let moved = tuned_text.replacen("min_transitions = 2", "min_transitions = 3", 1);
    let moved = Setup::from_toml(&moved, "s.toml").expect("loads");
    assert_ne!(moved.digest(), plain.digest());
}

#[test]
fn bad_planner_tables_are_located_and_exit_2() {
    let lines = simple_monkey().lines().count();
    // (command, the [planner] table, line after the scene's, column, message): an
    // unknown key at its line, a wrong type and a rejected value at the value.
    let cases = [
        (
            "solve",
            "goal_bias = 0.2\ngoal_bais = 0.3\n",
            4,
            1,
            "unknown field `goal_bais`",
        ),
        ("info", "max_iterations = \"many\"\n", 3, 18, "invalid type"),
        (
            "solve",
            "delta = 0.05\ngoal_bias = 1.5\n",
            4,
            13,
            "goal_bias must be a probability",
        ),
    ];
    for (i, (command, table, line, column, message)) in cases.into_iter().enumerate() {
        let scene = write(&format!("bad-{i}"), "scene.toml", &planar_with(table));
        let o = leadplan(&[command, s(&scene)]);
        assert_eq!(code(&o), 2, "{table}: {}", stderr(&o));
        assert_report(&o, &format!("scene.toml:{}:{column}", lines + line));
        assert_report(&o, message);
    }
    // The same in a 3-D scene.
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../domains/dual-arm-handoff.toml"
    );
    let text = std::fs::read_to_string(path).expect("shipped scene file");
    let bad = text.replacen("transition_damping = 0.001", "transition_damping = -1.0", 1);
    assert_ne!(bad, text);
    let line = bad
        .lines()
        .position(|l| l.starts_with("transition_damping"))
        .expect("the key")
        + 1;
    let e = Setup::from_toml(&bad, "handoff.toml").expect_err("rejected");
    assert!(
        e.to_string().contains(&format!("handoff.toml:{line}:22")),
        "{e}"
    );
    assert!(e.to_string().contains("transition_damping"), "{e}");
    let bad = text.replacen("[planner]\n", "[planner]\ntransition_dumping = 0.1\n", 1);
    let e = Setup::from_toml(&bad, "handoff.toml").expect_err("rejected");
    assert!(
        e.to_string().contains(&format!("handoff.toml:{}:1", line)),
        "{e}"
    );
}

#[test]
fn info_lists_the_settings_the_scene_sets() {
    let o = leadplan(&["info", "dual-arm-handoff", "--probe-tries", "1"]);
    let out = stdout_after(&o, 0);
    let listed = "planner settings the scene sets (other than the defaults): 4\n  \
                  transition_damping = 0.001\n  transition_hold_limits = true\n  \
                  transition_near_radius = 0.3\n  transition_node_probability = 0.25\n";
    assert!(out.contains(listed), "{out}");
    let o = leadplan(&["info", "simple-monkey"]);
    let out = stdout_after(&o, 0);
    assert!(out.contains("planner settings: the defaults"), "{out}");
    // A key set to its default value is not listed.
    let scene = write(
        "info",
        "scene.toml",
        &planar_with("goal_bias = 0.1\ndelta = 0.04\n"),
    );
    let o = leadplan(&["info", s(&scene)]);
    let out = stdout_after(&o, 0);
    assert!(
        out.contains("other than the defaults): 1\n  delta = 0.04\n"),
        "{out}"
    );
}

/// The 3-D handoff solves with its own settings and no `--config` (about 15 s with seed 1
/// in release; the outer limit is a bound, not the budget).
#[test]
fn the_3d_handoff_solves_without_a_config_file() {
    let dir = common::temp("scene-planner", "handoff");
    let plan = dir.join("plan.json");
    let o = leadplan(&[
        "solve",
        "dual-arm-handoff",
        "--seed",
        "1",
        "--time-limit",
        "120",
        "--plan",
        s(&plan),
    ]);
    stdout_after(&o, 0);
    let o = leadplan(&["validate", "dual-arm-handoff", s(&plan)]);
    assert!(stdout_after(&o, 0).starts_with("valid:"));
}
