//! The figure protocol end to end on the built-in toy scene and one fast paper scene:
//! every output is written, the SVG is well formed, and a rerun after an interruption
//! resumes without losing or repeating a trial; and on the shipped 3-D scene, whose figure
//! and claims are written.

mod common;

use common::{args, temp_dir};
use leadplan_bench::figures::csv::read_existing;
use leadplan_bench::figures::svg::check_well_formed;
use leadplan_bench::figures::{FiguresArgs, FiguresError, run_figures};
use multimodal_planner::LeafPlannerKind;
use std::collections::HashSet;
use std::path::Path;

#[test]
fn writes_every_output_and_resumes_after_an_interruption() {
    let out = temp_dir("figures");
    let first = run_figures(&args(&out)).expect("runs");
    assert_eq!((first.ran, first.resumed), (12, 0));
    assert_eq!(first.records.len(), 12);
    assert!(
        first.records.iter().all(|r| r.success()),
        "{:?}",
        first.records
    );
    for f in [
        "trials.csv",
        "summary.md",
        "fig3.svg",
        "ompl.log",
        "ompl/long-monkey-6.log",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    assert!(!out.join("fig4.svg").exists(), "no panel of fig. 4 was run");
    let svg = std::fs::read_to_string(out.join("fig3.svg")).expect("svg");
    check_well_formed(&svg).expect("well-formed SVG");
    assert_eq!(svg.matches("<circle").count(), 6);
    let md = std::fs::read_to_string(out.join("summary.md")).expect("summary");
    assert!(md.contains("| toy-lines | augmented | 2/2 |"), "{md}");
    assert!(md.contains("| long-monkey-6 | uniform | 2/2 |"), "{md}");
    assert!(md.contains("## Simplification"), "{md}");
    assert!(
        first.records.iter().all(|r| r
            .simplified_transitions
            .is_some_and(|t| t <= r.transitions_in_path)),
        "{:?}",
        first.records
    );

    // Same output directory again: nothing to do.
    let again = run_figures(&args(&out)).expect("reruns");
    assert_eq!((again.ran, again.resumed), (0, 12));

    // Simulate an interruption: keep the header and five rows, plus half a row.
    let csv = out.join("trials.csv");
    let text = std::fs::read_to_string(&csv).expect("csv");
    let mut kept: Vec<&str> = text.lines().take(6).collect();
    kept.push("toy-lines,uniform,1,123,tr");
    std::fs::write(&csv, kept.join("\n")).expect("truncate");
    let resumed = run_figures(&args(&out)).expect("resumes");
    assert_eq!((resumed.ran, resumed.resumed), (7, 5));
    let rows = read_existing(&csv).expect("reads");
    assert_eq!(rows.len(), 12);
    let keys: HashSet<_> = rows
        .iter()
        .map(|r| (r.scene.clone(), r.planner, r.trial))
        .collect();
    assert_eq!(keys.len(), 12, "no trial twice");
    // Same seed, same counts: the rerun trial replays the original exactly.
    let by_key = |rs: &[leadplan_bench::figures::trial::TrialRecord]| {
        let mut v: Vec<_> = rs
            .iter()
            .map(|r| {
                (
                    r.scene.clone(),
                    r.planner,
                    r.trial,
                    r.seed,
                    r.projections,
                    r.iterations,
                )
            })
            .collect();
        v.sort();
        v
    };
    assert_eq!(by_key(&rows), by_key(&first.records));

    // The directory holds PRM trials: an RRT-Connect run must not resume into it.
    let mut rrt = args(&out);
    rrt.leaf_planner = LeafPlannerKind::RrtConnect;
    let e = run_figures(&rrt).expect_err("other leaf planner");
    assert!(e.to_string().contains("another --out"), "{e}");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn the_protocol_runs_with_rrt_connect_on_every_leaf() {
    let toy_run = |out: &Path, leaf_planner| {
        let a = FiguresArgs {
            scenes: vec!["toy-lines".into()],
            leaf_planner,
            ..args(out)
        };
        run_figures(&a).expect("runs")
    };
    let out = temp_dir("figures-rrt");
    let run = toy_run(&out, LeafPlannerKind::RrtConnect);
    assert_eq!(run.records.len(), 6);
    assert!(run.records.iter().all(|r| r.success()), "{:?}", run.records);
    let settings = std::fs::read_to_string(out.join("settings.toml")).expect("settings");
    assert!(settings.contains("rrt-connect"), "{settings}");
    // RRT-Connect keeps no roadmap: its trials differ from the PRM's in their work.
    let prm_out = temp_dir("figures-prm");
    let prm = toy_run(&prm_out, LeafPlannerKind::Prm);
    let work = |rs: &[leadplan_bench::figures::trial::TrialRecord]| {
        rs.iter().map(|r| r.validity_checks).sum::<u64>()
    };
    assert_ne!(work(&run.records), work(&prm.records));
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_dir_all(&prm_out);
}

#[test]
fn the_3d_scene_gets_its_figure_and_claims() {
    let out = temp_dir("figures-3d");
    let mut a = args(&out);
    a.trials = 1;
    a.scenes = vec!["monkey-3d".into()];
    a.no_simplify = true;
    let run = run_figures(&a).expect("runs");
    assert_eq!(run.records.len(), 3);
    assert!(run.records.iter().all(|r| r.success()), "{:?}", run.records);
    assert!(!out.join("fig3.svg").exists(), "no paper scene was run");
    let svg = std::fs::read_to_string(out.join("fig3d.svg")).expect("3-D figure");
    check_well_formed(&svg).expect("well-formed SVG");
    assert!(svg.contains("monkey-3d") && svg.contains("Beyond the paper"));
    assert_eq!(svg.matches("<circle").count(), 3);
    let md = std::fs::read_to_string(out.join("summary.md")).expect("summary");
    assert!(
        md.contains("3-D, Dijkstra and Augmented beat Uniform on monkey-3d"),
        "{md}"
    );
    assert!(
        md.contains("3-D, every 3-D scene solved in every trial"),
        "{md}"
    );
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn bad_names_are_clear_errors() {
    let out = temp_dir("bad-names");
    let mut a = args(&out);
    a.scenes = vec!["no-such-scene".into()];
    let e = run_figures(&a).expect_err("unknown scene");
    assert!(matches!(e, FiguresError::Scene(_)));
    let text = e.to_string();
    assert!(
        text.contains("no-such-scene") && text.contains("long-monkey-12"),
        "{text}"
    );
    let mut a = args(&out);
    a.planners = vec!["rrt".into()];
    let text = run_figures(&a).expect_err("unknown planner").to_string();
    assert!(text.contains("uniform, dijkstra or augmented"), "{text}");
    let mut a = args(&out);
    a.trials = 0;
    assert!(run_figures(&a).is_err());
    assert!(
        !out.exists(),
        "nothing written before the options are checked"
    );
}
