//! The printed report of a solve: what was solved with what, whether it worked, the work
//! done, the mode changes of the returned plan and of the planner's first solution, the
//! path length before and after simplification and its time, the mode sequence by family
//! name with co-parameters, and why it failed.

use crate::plan_file::PlanFile;
use crate::svg::scene::theta_text;
use multimodal_planner::SimplifyReport;
use std::fmt::Write as _;
use std::time::Duration;

/// The report text for `plan` (its counts and path), the solve's wall-clock `time` (to the
/// planner's first solution) and, when the path was simplified, the simplification's
/// report.
pub fn solve_report(
    plan: &PlanFile,
    source: &str,
    time: Duration,
    min_transitions: usize,
    simplification: Option<&SimplifyReport>,
) -> String {
    let s = &plan.stats;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "scene        {} ({source})\nplanner      {}, seed {}",
        plan.scene, plan.planner, plan.seed
    );
    let _ = writeln!(
        o,
        "solved       {} in {:.2} s",
        if plan.solved { "yes" } else { "NO" },
        time.as_secs_f64()
    );
    let _ = writeln!(o, "iterations   {}", s.iterations);
    let _ = writeln!(o, "tree nodes   {}", s.tree_nodes);
    let _ = writeln!(
        o,
        "transitions  {} found of {} attempted",
        s.transitions_found, s.transitions_attempted
    );
    let _ = writeln!(
        o,
        "single-mode  {} plans of {} attempted",
        s.single_mode_succeeded, s.single_mode_attempted
    );
    match &plan.path {
        Some(segments) => {
            let _ = writeln!(
                o,
                "mode changes {} (the scene needs at least {min_transitions})",
                segments.len().saturating_sub(1)
            );
            simplification_lines(&mut o, simplification);
            let _ = writeln!(o, "mode sequence");
            for (i, seg) in segments.iter().enumerate() {
                let _ = writeln!(
                    o,
                    "  {:>2}. {}{}  ({} configuration{})",
                    i + 1,
                    seg.family,
                    theta_text(&seg.theta),
                    seg.configurations.len(),
                    if seg.configurations.len() == 1 {
                        ""
                    } else {
                        "s"
                    }
                );
            }
        }
        None => {
            let why = plan.failure.as_deref().unwrap_or("no path found");
            let _ = writeln!(o, "why          {why}");
            let _ = writeln!(
                o,
                "try          another --seed, a longer --time-limit, or another --planner"
            );
        }
    }
    o
}

/// The lines on simplification: the first solution's mode changes, the lengths and time.
fn simplification_lines(o: &mut String, simplification: Option<&SimplifyReport>) {
    let Some(r) = simplification else {
        let _ = writeln!(o, "simplified   no (--no-simplify)");
        return;
    };
    let _ = writeln!(
        o,
        "unsimplified {} mode changes (the planner's first solution)",
        r.mode_changes_before
    );
    let _ = writeln!(
        o,
        "path length  {:.3} -> {:.3} (simplified in {:.2} s)",
        r.length_before,
        r.length_after,
        r.time.as_secs_f64()
    );
}
