//! Helpers of the figure-protocol tests: a fresh temporary directory and the small
//! protocol they run (toy-lines and long-monkey-6, two trials, 30 s limit, two threads).

use leadplan_bench::figures::FiguresArgs;
use multimodal_planner::LeafPlannerKind;
use std::path::{Path, PathBuf};

/// `leadplan-bench-<name>-<pid>` in the temporary directory, removed if it exists.
pub fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("leadplan-bench-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// The small protocol, written into `out`.
pub fn args(out: &Path) -> FiguresArgs {
    FiguresArgs {
        trials: 2,
        scenes: vec!["toy-lines".into(), "long-monkey-6".into()],
        planners: Vec::new(),
        time_limit: 30.0,
        leaf_planner: LeafPlannerKind::Prm,
        jobs: Some(2),
        out: Some(out.to_path_buf()),
        quiet: true,
        no_simplify: false,
        shard: None,
    }
}
