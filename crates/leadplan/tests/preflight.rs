//! Preflight warnings (issue 17): impossibilities found by a quick seeded probe before
//! search, typed from `Setup::preflight`, printed by `leadplan solve` and `leadplan info`,
//! errors (exit 2) under `--strict`. The impossible scene (`tests/scenes/out-of-reach.toml`,
//! bar 2 beyond the monkey's span) warns about exactly its impossible edges; the shipped
//! scenes warn about nothing but the true impossibilities of tall-handoff and
//! dual-arm-handoff, and arm-regrasp's rare transitions at the default 512 tries.

mod common;

use common::{code, leadplan, stdout, stdout_after};
use leadplan::Setup;
use multimodal_planner::PreflightWarning;
use std::path::Path;

fn test_scene(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/scenes")
        .join(name)
        .display()
        .to_string()
}

fn edges(warnings: &[PreflightWarning]) -> Vec<(String, String)> {
    let mut out: Vec<_> = warnings
        .iter()
        .filter_map(|w| match w {
            PreflightWarning::ImpossibleEdge { from, to, .. } => Some((from.clone(), to.clone())),
            _ => None,
        })
        .collect();
    out.sort();
    out
}

fn pairs(v: &[(&str, &str)]) -> Vec<(String, String)> {
    let mut out: Vec<_> = v
        .iter()
        .map(|(a, b)| (a.to_string(), b.to_string()))
        .collect();
    out.sort();
    out
}

/// The touching-grasp scene with a lid over shelf B: no box can rest there, and nothing
/// can be placed there.
fn lidded_scene() -> String {
    let text = std::fs::read_to_string(test_scene("touching-grasp.toml")).unwrap();
    text.replacen(
        "[start]",
        "[[obstacle]]\nname = \"lid\"\ntype = \"cuboid\"\ncenter = [1.0, 0.1]\n\
         half_extents = [0.4, 0.08]\n\n[start]",
        1,
    )
}

#[test]
fn the_impossible_scene_names_its_impossible_edges() {
    let setup = Setup::new(&test_scene("out-of-reach.toml")).unwrap();
    let warnings = setup.preflight().unwrap();
    assert_eq!(
        edges(&warnings),
        pairs(&[
            ("Left_Bar1", "Right_Bar2"),
            ("Left_Bar2", "Right_Bar1"),
            ("Right_Bar1", "Left_Bar2"),
            ("Right_Bar2", "Left_Bar1"),
        ])
    );
    let w = &warnings[0];
    assert_eq!(w.families().len(), 2);
    assert!(w.fix().contains("remove the edge"), "{}", w.fix());
    // The same on every call: the probe is seeded.
    assert_eq!(setup.preflight().unwrap(), warnings);
}

#[test]
fn shipped_scenes_warn_only_about_true_impossibilities() {
    for (name, _) in leadplan::scene::shipped() {
        let setup = Setup::new(name).unwrap();
        let warnings = setup.preflight().unwrap();
        if name == "tall-handoff" {
            // The rule pairs every strip with every gripper, but blue reaches y >= 1.8 only
            // (the rod on S0 ends below 1.6) and red y <= 2.2 only (the rod on S4 starts
            // above 2.4): four edges that truly have no transition.
            assert_eq!(
                edges(&warnings),
                pairs(&[
                    ("On_S0", "Held_Blue"),
                    ("Held_Blue", "On_S0"),
                    ("On_S4", "Held_Red"),
                    ("Held_Red", "On_S4"),
                ]),
                "{name}"
            );
            assert_eq!(warnings.len(), 4, "{name}: {warnings:?}");
        } else if name == "dual-arm-handoff" {
            // The rule pairs both tables with both hands, but a grasp point of the rod
            // resting on one arm's table is 1.13 from the other arm's shoulder, beyond the
            // 1.09 its tcp reaches (the scene's header): four edges with no transition.
            assert_eq!(
                edges(&warnings),
                pairs(&[
                    ("On_A", "Held_R"),
                    ("On_B", "Held_L"),
                    ("Held_L", "On_B"),
                    ("Held_R", "On_A"),
                ]),
                "{name}"
            );
            assert_eq!(warnings.len(), 4, "{name}: {warnings:?}");
        } else if name == "arm-regrasp" {
            // Every edge has transitions (its solves find each), but those of the held box
            // are rare for uniform probes: only a grasp within 0.1 of the box's outer end
            // inserts it, at an aligned yaw (64 of 2000 such attempts are valid, the
            // scene's header). 512 tries miss three edges; 2048 find every one.
            assert_eq!(
                edges(&warnings),
                pairs(&[
                    ("Box_held", "Box_on_table"),
                    ("Box_held", "Box_in_slot"),
                    ("Box_in_slot", "Box_held"),
                ]),
                "{name}"
            );
            let mut setup = setup;
            setup
                .set_probe(leadplan::ProbeConfig {
                    count: 2048,
                    ..setup.probe()
                })
                .unwrap();
            let warnings = setup.preflight().unwrap();
            assert!(warnings.is_empty(), "{name} with 2048 tries: {warnings:?}");
        } else {
            assert!(warnings.is_empty(), "{name}: {warnings:?}");
        }
    }
}

#[test]
fn an_unreachable_goal_box_and_a_touching_start_are_warned_about() {
    let text = std::fs::read_to_string(test_scene("touching-grasp.toml")).unwrap();
    let lidded = lidded_scene();
    let w = Setup::from_toml(&lidded, "lidded.toml")
        .unwrap()
        .preflight()
        .unwrap();
    assert!(
        w.contains(&PreflightWarning::GoalBoxUnreachable {
            family: "On_B".into(),
            probes: 512,
        }),
        "{w:?}"
    );
    assert_eq!(
        edges(&w),
        pairs(&[("Held", "On_B"), ("On_B", "Held")]),
        "{w:?}"
    );
    // The gripper 0.001 from the wall (closer than the 2.8e-3 tolerance) at the start.
    let close = text.replacen(
        "gripper_x = 0.0\ngripper = 1.5",
        "gripper_x = -0.101\ngripper = 0.3",
        1,
    );
    let w = Setup::from_toml(&close, "close.toml")
        .unwrap()
        .preflight()
        .unwrap();
    let touching: Vec<_> = w
        .iter()
        .filter_map(|w| match w {
            PreflightWarning::StartTouching {
                body,
                obstacle,
                distance,
                ..
            } => Some((body.as_str(), obstacle.as_str(), *distance)),
            _ => None,
        })
        .collect();
    assert_eq!(touching.len(), 1, "{w:?}");
    assert_eq!((touching[0].0, touching[0].1), ("gripper", "wall"));
    assert!((touching[0].2 - 1e-3).abs() < 1e-5, "{touching:?}");
}

#[test]
fn the_commands_print_them_and_strict_makes_them_errors() {
    let scene = test_scene("out-of-reach.toml");
    let o = leadplan(&["info", &scene]);
    let out = stdout_after(&o, 0);
    assert!(
        out.contains("warning: family edge Left_Bar1 -> Right_Bar2: no transition"),
        "{out}"
    );
    assert!(out.contains("  fix: "), "{out}");
    let o = leadplan(&["info", &scene, "--strict"]);
    assert_eq!(code(&o), 2);
    let err = common::stderr(&o);
    assert!(err.contains("preflight warning"), "{err}");
    assert!(err.contains("Left_Bar1 -> Right_Bar2"), "{err}");
    let o = leadplan(&["solve", &scene, "--strict", "--time-limit", "1"]);
    assert_eq!(code(&o), 2, "{}", common::stderr(&o));
    // A clean scene passes --strict.
    let o = leadplan(&["solve", "simple-monkey", "--strict", "--seed", "1"]);
    assert_eq!(code(&o), 0, "{}", common::stderr(&o));
    assert!(!stdout(&o).contains("warning:"));
}

#[test]
fn the_probe_looks_as_hard_as_it_is_told() {
    let mut setup = Setup::from_toml(&lidded_scene(), "lidded.toml").unwrap();
    let probe = leadplan::ProbeConfig {
        count: 64,
        ..setup.probe()
    };
    setup.set_probe(probe).unwrap();
    assert!(
        setup
            .preflight()
            .unwrap()
            .contains(&PreflightWarning::GoalBoxUnreachable {
                family: "On_B".into(),
                probes: 64,
            })
    );
    let none = leadplan::ProbeConfig { count: 0, ..probe };
    assert!(setup.set_probe(none).is_err(), "a probe of no tries");
    assert_eq!(setup.probe(), probe, "a refused probe leaves the old one");

    // On the command line: one try per edge misses edges that 512 find (false alarms),
    // and no tries at all is a usage error.
    let warnings = |extra: &[&str]| {
        let mut args = vec!["info", "tall-handoff"];
        args.extend_from_slice(extra);
        stdout_after(&leadplan(&args), 0)
            .matches("warning:")
            .count()
    };
    let (one, default) = (warnings(&["--probe-tries", "1"]), warnings(&[]));
    assert_eq!(default, 4);
    assert!(one > default, "1 try: {one} warnings, 512 tries: {default}");
    assert_eq!(
        code(&leadplan(&["info", "tall-handoff", "--probe-tries", "0"])),
        2
    );
}
