//! Our OMPL benchmark log goes through OMPL's own `ompl_benchmark_statistics` (Debian
//! package `ompl-demos`) into a Planner Arena database. Skipped, with a note, when the
//! tool is not installed: CI does not depend on it.

use leadplan_bench::figures::{FiguresArgs, run_figures};
use std::path::Path;
use std::process::Command;

fn tool() -> Option<&'static str> {
    [
        "/usr/bin/ompl_benchmark_statistics",
        "/usr/bin/ompl_benchmark_statistics.py",
    ]
    .into_iter()
    .find(|p| Path::new(p).is_file())
    .or_else(|| {
        ["ompl_benchmark_statistics", "ompl_benchmark_statistics.py"]
            .into_iter()
            .find(|t| {
                Command::new("which")
                    .arg(t)
                    .output()
                    .is_ok_and(|o| o.status.success())
            })
    })
}

#[test]
fn ompl_benchmark_statistics_reads_our_log() {
    let Some(tool) = tool() else {
        println!(
            "note: ompl_benchmark_statistics is not installed (apt-get install ompl-demos); test skipped"
        );
        return;
    };
    let out = std::env::temp_dir().join(format!("leadplan-ompl-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    run_figures(&FiguresArgs {
        trials: 2,
        scenes: vec!["toy-lines".into()],
        time_limit: 30.0,
        jobs: Some(2),
        out: Some(out.clone()),
        quiet: true,
        ..FiguresArgs::default()
    })
    .expect("runs");
    for log in [out.join("ompl.log"), out.join("ompl").join("toy-lines.log")] {
        let db = log.with_extension("db");
        let o = Command::new(tool)
            .arg(&log)
            .arg("-d")
            .arg(&db)
            .output()
            .expect("runs the tool");
        let text = format!(
            "{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(
            o.status.success(),
            "{tool} failed on {}:\n{text}",
            log.display()
        );
        assert!(!text.contains("Traceback"), "{text}");
        assert!(db.metadata().is_ok_and(|m| m.len() > 0), "no database");
        // Three planners parsed, with two runs each.
        assert_eq!(text.matches("Parsing data for").count(), 3, "{text}");
    }
    let _ = std::fs::remove_dir_all(&out);
}
