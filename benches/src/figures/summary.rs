//! `summary.md`: per scene and planner the success count, the median and quartiles of the
//! time, the speed-ups over Uniform (and of Augmented over Dijkstra) with Mann-Whitney U
//! p-values, where the time goes by layer, the medians before and after simplification,
//! and a check of each of the paper's claims and of the 3-D figure's questions (do leads
//! beat Uniform on `monkey-3d`, does Augmented beat Uniform on `dual-arm-handoff`).
//!
//! Times of failed trials are the time limit (as the paper plots them), so medians and
//! tests count a failure as "at least the limit". A speed-up is the ratio of medians.

use super::stats::{mann_whitney, median, quantile};
use super::trial::TrialRecord;
use crate::scenes::Figure;
use multimodal_planner::StrategyKind;
use std::fmt::Write;

/// What the summary says about the run itself.
#[derive(Debug, Clone, Default)]
pub struct RunInfo {
    /// When the summary was written (free text, e.g. RFC 3339).
    pub date: String,
    /// The machine (host name, CPU, cores).
    pub machine: String,
    /// The command line.
    pub command: String,
    /// Trials per (scene, planner) asked for.
    pub trials: u32,
    /// Worker threads.
    pub jobs: usize,
    /// The time limit of this run's trials.
    pub time_limit_s: f64,
    /// Wall-clock seconds of this invocation (resumed trials not included).
    pub wall_s: f64,
    /// The number of shards, when this summary is `merge`'s of a sharded run (whose
    /// trials ran elsewhere: `jobs` and `wall_s` are then the merge's own).
    pub merged_shards: Option<u32>,
}

/// The records of one (scene, planner), sorted by trial.
#[must_use]
pub fn group<'a>(
    recs: &'a [TrialRecord],
    scene: &str,
    planner: StrategyKind,
) -> Vec<&'a TrialRecord> {
    let mut g: Vec<&TrialRecord> = recs
        .iter()
        .filter(|r| r.scene == scene && r.planner == planner)
        .collect();
    g.sort_by_key(|r| r.trial);
    g
}

/// The non-empty groups of `scenes` x `planners`, scene-major, each sorted by trial.
fn groups<'a>(
    recs: &'a [TrialRecord],
    scenes: &'a [String],
    planners: &'a [StrategyKind],
) -> impl Iterator<Item = (&'a str, StrategyKind, Vec<&'a TrialRecord>)> {
    scenes
        .iter()
        .flat_map(move |scene| {
            planners
                .iter()
                .map(move |&p| (scene.as_str(), p, group(recs, scene, p)))
        })
        .filter(|(_, _, g)| !g.is_empty())
}

/// A Markdown table's head: the column names and the separator row.
fn table_head(s: &mut String, columns: &[&str]) {
    let _ = writeln!(s, "| {} |", columns.join(" | "));
    let _ = writeln!(s, "|{}", "---|".repeat(columns.len()));
}

/// The time a trial is ranked, plotted and logged at: its planning time on success, its
/// time limit on failure (unsolved or invalid), as the paper counts failures.
#[must_use]
pub fn ranked_time(r: &TrialRecord) -> f64 {
    if r.success() {
        r.time_s
    } else {
        r.time_limit_s
    }
}

/// The [`ranked_time`]s of a group.
fn times(g: &[&TrialRecord]) -> Vec<f64> {
    g.iter().map(|r| ranked_time(r)).collect()
}

/// A speed-up of `fast` over `slow` (ratio of median times) with its p-value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedUp {
    /// median(slow) / median(fast).
    pub ratio: f64,
    /// Two-sided Mann-Whitney U p-value.
    pub p: f64,
}

/// The speed-up of planner `fast` over `slow` on `scene`, when both have trials.
#[must_use]
pub fn speed_up(
    recs: &[TrialRecord],
    scene: &str,
    fast: StrategyKind,
    slow: StrategyKind,
) -> Option<SpeedUp> {
    let f = times(&group(recs, scene, fast));
    let s = times(&group(recs, scene, slow));
    let mw = mann_whitney(&f, &s)?;
    Some(SpeedUp {
        ratio: median(&s)? / median(&f)?,
        p: mw.p,
    })
}

/// [`speed_up`] on each of `scenes`, in order.
fn speed_ups(
    recs: &[TrialRecord],
    scenes: &[&str],
    fast: StrategyKind,
    slow: StrategyKind,
) -> Vec<Option<SpeedUp>> {
    scenes
        .iter()
        .map(|s| speed_up(recs, s, fast, slow))
        .collect()
}

fn fmt_time(t: Option<f64>) -> String {
    match t {
        Some(t) if t < 0.1 => format!("{:.1} ms", t * 1e3),
        Some(t) => format!("{t:.2} s"),
        None => "-".into(),
    }
}

fn fmt_speed(s: Option<SpeedUp>) -> String {
    match s {
        Some(s) => format!("{:.2}x (p = {})", s.ratio, fmt_p(s.p)),
        None => "-".into(),
    }
}

fn fmt_p(p: f64) -> String {
    if p < 1e-4 {
        format!("{p:.1e}")
    } else {
        format!("{p:.4}")
    }
}

fn median_of(g: &[&TrialRecord], f: impl Fn(&TrialRecord) -> u64) -> String {
    let v: Vec<f64> = g.iter().map(|r| f(r) as f64).collect();
    median(&v).map_or("-".into(), |m| format!("{m:.0}"))
}

/// Writes the summary of `recs` for `scenes` x `planners`.
#[must_use]
pub fn render(
    recs: &[TrialRecord],
    scenes: &[String],
    planners: &[StrategyKind],
    min_transitions: &dyn Fn(&str) -> Option<usize>,
    info: &RunInfo,
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# leadplan: reproduction of the paper's Figs. 3-5, and 3-D scenes beyond the paper\n"
    );
    let _ = writeln!(s, "- date: {}", info.date);
    let _ = writeln!(s, "- machine: {}", info.machine);
    let _ = writeln!(s, "- command: `{}`", info.command);
    let threads = match info.merged_shards {
        None => format!(", {} worker threads", info.jobs),
        Some(_) => String::new(),
    };
    let _ = writeln!(
        s,
        "- {} trials per scene and planner, time limit {} s per trial (failures are plotted and ranked at the limit){threads}",
        info.trials, info.time_limit_s
    );
    if let Some(n) = info.merged_shards {
        let _ = writeln!(
            s,
            "- merged from {n} shards (`leadplan-bench merge`); each shard's machine, worker \
             threads and wall-clock time are not recorded here"
        );
    }
    let _ = writeln!(
        s,
        "- wall-clock time of this invocation: {:.0} s; trials in the table: {}\n",
        info.wall_s,
        recs.len()
    );

    let _ = writeln!(s, "## Results per scene and planner\n");
    let _ = writeln!(
        s,
        "Success = solved and the plan passed the independent validator. Times are medians \
         [first quartile, third quartile] over all trials, failures counted at the limit. \
         Work columns are medians.\n"
    );
    table_head(
        &mut s,
        &[
            "scene",
            "planner",
            "success",
            "invalid",
            "median time",
            "[Q1, Q3]",
            "iterations",
            "projections",
            "validity checks",
            "transitions in path",
        ],
    );
    for (scene, p, g) in groups(recs, scenes, planners) {
        let t = times(&g);
        let ok = g.iter().filter(|r| r.success()).count();
        let invalid = g.iter().filter(|r| r.solved && !r.valid).count();
        let _ = writeln!(
            s,
            "| {scene} | {p} | {ok}/{} | {invalid} | {} | [{}, {}] | {} | {} | {} | {} |",
            g.len(),
            fmt_time(median(&t)),
            fmt_time(quantile(&t, 0.25)),
            fmt_time(quantile(&t, 0.75)),
            median_of(&g, |r| r.iterations),
            median_of(&g, |r| r.projections),
            median_of(&g, |r| r.validity_checks),
            median_of(&g, |r| r.transitions_in_path),
        );
    }

    let _ = writeln!(s, "\n## Speed-ups\n");
    let _ = writeln!(
        s,
        "Ratio of median times (> 1: the first planner is faster), two-sided Mann-Whitney U \
         p-value (normal approximation, tie and continuity corrected).\n"
    );
    table_head(
        &mut s,
        &[
            "scene",
            "dijkstra over uniform",
            "augmented over uniform",
            "augmented over dijkstra",
        ],
    );
    use StrategyKind::{Augmented, Dijkstra, Uniform};
    for scene in scenes {
        let _ = writeln!(
            s,
            "| {scene} | {} | {} | {} |",
            fmt_speed(speed_up(recs, scene, Dijkstra, Uniform)),
            fmt_speed(speed_up(recs, scene, Augmented, Uniform)),
            fmt_speed(speed_up(recs, scene, Augmented, Dijkstra)),
        );
    }

    let _ = writeln!(s, "\n## Where the time goes\n");
    let _ = writeln!(
        s,
        "Share of the summed planning time of all trials of a row. Lead queries, transition \
         sampling and single-mode planning are disjoint layers of the planner; collision \
         checks (the scene's `is_valid`, one call in 8 timed and counted 8 times) happen inside \
         the transition and single-mode layers and are also shown on their own. `other` is \
         the rest (nearest-node selection, destination sampling, path assembly, final \
         validation).\n"
    );
    table_head(
        &mut s,
        &[
            "scene",
            "planner",
            "total",
            "lead queries",
            "transition sampling",
            "single-mode planning",
            "other",
            "of which collision checks",
        ],
    );
    for (scene, p, g) in groups(recs, scenes, planners) {
        // Measured time of the solve (failed trials: their stats, not the limit).
        let sum = |f: &dyn Fn(&TrialRecord) -> f64| g.iter().map(|r| f(r)).sum::<f64>();
        let lead = sum(&|r| r.lead_s);
        let tr = sum(&|r| r.transition_s);
        let sm = sum(&|r| r.single_mode_s);
        let col = sum(&|r| r.collision_s);
        let total = sum(&|r| r.time_s.max(r.lead_s + r.transition_s + r.single_mode_s));
        if total <= 0.0 {
            continue;
        }
        let pc = |x: f64| format!("{:.1}%", 100.0 * x / total);
        let _ = writeln!(
            s,
            "| {scene} | {p} | {total:.1} s | {} | {} | {} | {} | {} |",
            pc(lead),
            pc(tr),
            pc(sm),
            pc((total - lead - tr - sm).max(0.0)),
            pc(col)
        );
    }

    simplification_section(&mut s, recs, scenes, planners, min_transitions);

    let _ = writeln!(
        s,
        "\n## The paper's claims on our scenes, and the 3-D questions beyond the paper\n"
    );
    for line in claims(recs, scenes, min_transitions) {
        let _ = writeln!(s, "- {line}");
    }
    s
}

/// The median of `f` over the trials that were simplified.
fn simplified_median(g: &[&TrialRecord], f: impl Fn(&TrialRecord) -> Option<f64>) -> Option<f64> {
    let v: Vec<f64> = g.iter().filter_map(|r| f(r)).collect();
    median(&v)
}

/// Medians before and after simplification per scene and planner, over the trials whose
/// plan was simplified (success and a simplified plan): mode changes, weighted length, the
/// share by which the length shrank (median of the per-trial shares), and the time to the
/// first solution against the simplification time.
fn simplification_section(
    s: &mut String,
    recs: &[TrialRecord],
    scenes: &[String],
    planners: &[StrategyKind],
    min_transitions: &dyn Fn(&str) -> Option<usize>,
) {
    let _ = writeln!(s, "\n## Simplification\n");
    let _ = writeln!(
        s,
        "Medians over the trials whose valid plan was simplified (the time to the first \
         solution above does not include it). `bound` is the scene's minimum plus max(1, \
         25% of it); `shorter` is the median of 1 - after / before of the weighted length; \
         `added` is the median simplification time over the median time to the first \
         solution.\n"
    );
    table_head(
        s,
        &[
            "scene",
            "planner",
            "simplified",
            "mode changes before",
            "after",
            "bound",
            "length before",
            "after",
            "shorter",
            "first solution",
            "simplification",
            "added",
        ],
    );
    let opt = |x: Option<f64>, digits: usize| x.map_or("-".into(), |x| format!("{x:.digits$}"));
    for (scene, p, g) in groups(recs, scenes, planners) {
        let done: Vec<&TrialRecord> = g
            .iter()
            .copied()
            .filter(|r| r.success() && r.simplified_transitions.is_some())
            .collect();
        if done.is_empty() {
            continue;
        }
        let before = simplified_median(&done, |r| Some(r.transitions_in_path as f64));
        let after = simplified_median(&done, |r| r.simplified_transitions.map(|t| t as f64));
        let bound = min_transitions(scene).map(|m| m + (m / 4).max(1));
        let shorter = simplified_median(&done, |r| {
            let (b, a) = (r.path_length?, r.simplified_length?);
            (b > 0.0).then(|| 1.0 - a / b)
        });
        let solve = simplified_median(&done, |r| Some(r.time_s));
        let simplify = simplified_median(&done, |r| r.simplify_s);
        let added = solve
            .zip(simplify)
            .and_then(|(a, b)| (a > 0.0).then(|| b / a));
        let _ = writeln!(
            s,
            "| {scene} | {p} | {}/{} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            done.len(),
            g.len(),
            opt(before, 0),
            opt(after, 0),
            bound.map_or("-".into(), |b| b.to_string()),
            opt(simplified_median(&done, |r| r.path_length), 2),
            opt(simplified_median(&done, |r| r.simplified_length), 2),
            shorter.map_or("-".into(), |x| format!("{:.0}%", 100.0 * x)),
            fmt_time(solve),
            fmt_time(simplify),
            added.map_or("-".into(), |x| format!("{:.0}%", 100.0 * x)),
        );
    }
}

/// A verdict on one claim.
fn verdict(ok: Option<bool>) -> &'static str {
    match ok {
        Some(true) => "**reproduced**",
        Some(false) => "**not reproduced**",
        None => "not run",
    }
}

/// An answer to one of the 3-D figure's questions (which the paper does not ask, so
/// nothing is "reproduced").
fn answer(ok: Option<bool>) -> &'static str {
    match ok {
        Some(true) => "**yes**",
        Some(false) => "**no**",
        None => "not run",
    }
}

/// Whether a speed-up is a real win: faster median and p < 0.05.
fn wins(s: Option<SpeedUp>) -> Option<bool> {
    s.map(|s| s.ratio > 1.0 && s.p < 0.05)
}

fn all_some(v: &[Option<bool>]) -> Option<bool> {
    v.iter()
        .copied()
        .collect::<Option<Vec<bool>>>()
        .map(|v| v.iter().all(|b| *b))
}

/// The claims of the issue, each checked against the records (one line each).
#[must_use]
pub fn claims(
    recs: &[TrialRecord],
    scenes: &[String],
    min_transitions: &dyn Fn(&str) -> Option<usize>,
) -> Vec<String> {
    use StrategyKind::{Augmented, Dijkstra, Uniform};
    let present = |name: &str| scenes.iter().any(|s| s == name);
    let mut out = Vec::new();

    // Fig. 3.
    let f3 = Figure::Fig3.scenes();
    if f3.iter().all(|s| present(s)) {
        let d = speed_ups(recs, &f3, Dijkstra, Uniform);
        let a = speed_ups(recs, &f3, Augmented, Uniform);
        let beat = all_some(&d.iter().chain(&a).map(|s| wins(*s)).collect::<Vec<_>>());
        // Growing means a larger speed-up on 12 bars than on 6, and a real win on 12.
        let grows = match (d[0], d[2], a[0], a[2]) {
            (Some(d6), Some(d12), Some(a6), Some(a12)) => Some(
                d12.ratio > d6.ratio
                    && a12.ratio > a6.ratio
                    && wins(Some(d12)) == Some(true)
                    && wins(Some(a12)) == Some(true),
            ),
            _ => None,
        };
        let r = |v: &[Option<SpeedUp>]| {
            v.iter()
                .map(|s| s.map_or("-".into(), |s| format!("{:.2}x", s.ratio)))
                .collect::<Vec<_>>()
                .join(" / ")
        };
        out.push(format!(
            "Fig. 3, Dijkstra and Augmented beat Uniform on long monkey (faster median, p < 0.05): {} (Dijkstra {}, Augmented {} on 6 / 9 / 12 bars)",
            verdict(beat),
            r(&d),
            r(&a)
        ));
        out.push(format!(
            "Fig. 3, the gap grows from 6 to 12 bars (speed-up over Uniform larger on 12 than on 6 and significant on 12, both planners): {}",
            verdict(grows)
        ));
    } else {
        out.push("Fig. 3: not run (long-monkey-6/9/12 not all in this run)".into());
    }

    // Fig. 4.
    let f4 = Figure::Fig4.scenes();
    if f4.iter().all(|s| present(s)) {
        let ad = speed_ups(recs, &f4, Augmented, Dijkstra);
        let beat = all_some(&ad.iter().map(|s| wins(*s)).collect::<Vec<_>>());
        // Growing means a larger speed-up on clutter 3 than on 1, and a real win on 3.
        let grows = match (ad[0], ad[2]) {
            (Some(a1), Some(a3)) => Some(a3.ratio > a1.ratio && wins(Some(a3)) == Some(true)),
            _ => None,
        };
        let r = ad
            .iter()
            .map(|s| {
                s.map_or("-".into(), |s| {
                    format!("{:.2}x (p = {})", s.ratio, fmt_p(s.p))
                })
            })
            .collect::<Vec<_>>()
            .join(" / ");
        let solved = |p: StrategyKind| {
            f4.iter()
                .map(|s| {
                    let g = group(recs, s, p);
                    format!("{}/{}", g.iter().filter(|r| r.success()).count(), g.len())
                })
                .collect::<Vec<_>>()
                .join(" / ")
        };
        out.push(format!(
            "Fig. 4, Augmented beats Dijkstra on lateral monkey (faster median, p < 0.05): {} ({r} on clutter 1 / 2 / 3; solved: Augmented {}, Dijkstra {})",
            verdict(beat),
            solved(Augmented),
            solved(Dijkstra)
        ));
        out.push(format!(
            "Fig. 4, the gap grows with clutter (speed-up larger on clutter 3 than on 1 and significant on 3): {}",
            verdict(grows)
        ));
    } else {
        out.push("Fig. 4: not run (lateral-monkey-1/2/3 not all in this run)".into());
    }

    // Fig. 5.
    if present("tall-handoff") {
        let au = speed_up(recs, "tall-handoff", Augmented, Uniform);
        let fails = group(recs, "tall-handoff", Uniform)
            .iter()
            .filter(|r| !r.success())
            .count();
        out.push(format!(
            "Fig. 5, Augmented beats Uniform on tall handoff: {} ({}; Uniform failed {fails} trials, the paper's failed 4)",
            verdict(wins(au)),
            fmt_speed(au)
        ));
    } else {
        out.push("Fig. 5: not run (tall-handoff not in this run)".into());
    }

    spatial_claims(recs, scenes, &mut out);

    // Success and validity.
    let mut short = Vec::new();
    for scene in scenes {
        for p in [Dijkstra, Augmented] {
            let g = group(recs, scene, p);
            let ok = g.iter().filter(|r| r.success()).count();
            if !g.is_empty() && ok < g.len() {
                short.push(format!("{scene}/{p} {ok}/{}", g.len()));
            }
        }
    }
    let any_da = scenes
        .iter()
        .any(|s| !group(recs, s, Dijkstra).is_empty() || !group(recs, s, Augmented).is_empty());
    out.push(format!(
        "Dijkstra and Augmented solve every trial of every scene: {}{}",
        verdict(any_da.then_some(short.is_empty())),
        if short.is_empty() {
            String::new()
        } else {
            format!(" (short: {})", short.join(", "))
        }
    ));
    let solved: Vec<&TrialRecord> = recs.iter().filter(|r| r.solved).collect();
    let invalid = solved.iter().filter(|r| !r.valid).count();
    let too_short: Vec<String> = solved
        .iter()
        .filter(|r| min_transitions(&r.scene).is_some_and(|m| (r.transitions_in_path as usize) < m))
        .map(|r| format!("{}/{}/{}", r.scene, r.planner, r.trial))
        .collect();
    out.push(format!(
        "Every plan passes the independent validator: {} ({invalid} of {} solved trials invalid)",
        verdict((!solved.is_empty()).then_some(invalid == 0)),
        solved.len()
    ));
    out.push(format!(
        "Every plan has at least the scene's stated minimum number of transitions: {}{}",
        verdict((!solved.is_empty()).then_some(too_short.is_empty())),
        if too_short.is_empty() {
            String::new()
        } else {
            format!(" (fewer: {})", too_short.join(", "))
        }
    ));
    out
}

/// The 3-D scene on which the figure beyond the paper asks whether both lead planners beat
/// Uniform (as Fig. 3 asks of long monkey).
pub const SPATIAL_LEADS_SCENE: &str = "monkey-3d";

/// The 3-D scene on which it asks whether Augmented beats Uniform (as Fig. 5 asks of tall
/// handoff).
pub const SPATIAL_HANDOFF_SCENE: &str = "dual-arm-handoff";

/// The bound on Augmented's median time on every 3-D scene, seconds.
pub const SPATIAL_AUGMENTED_MEDIAN_S: f64 = 2.0;

/// The claims of the 3-D figure beyond the paper, for the 3-D scenes among `scenes` (one
/// line each, "not run" for a scene this run does not have).
fn spatial_claims(recs: &[TrialRecord], scenes: &[String], out: &mut Vec<String>) {
    use StrategyKind::{Augmented, Dijkstra, Uniform};
    let present = |name: &str| scenes.iter().any(|s| s == name);
    let speed = |scene: &str, fast| {
        let s = speed_up(recs, scene, fast, Uniform);
        (wins(s), fmt_speed(s))
    };
    let scene = SPATIAL_LEADS_SCENE;
    if present(scene) {
        let ((d, dt), (a, at)) = (speed(scene, Dijkstra), speed(scene, Augmented));
        let both = d.zip(a).map(|(d, a)| d && a);
        out.push(format!(
            "3-D, Dijkstra and Augmented beat Uniform on {scene} (faster median, p < 0.05): {} (Dijkstra {dt}, Augmented {at})",
            answer(both)
        ));
    } else {
        out.push(format!(
            "3-D, leads against Uniform: not run ({scene} not in this run)"
        ));
    }
    let scene = SPATIAL_HANDOFF_SCENE;
    if present(scene) {
        let (a, at) = speed(scene, Augmented);
        let fails = group(recs, scene, Uniform)
            .iter()
            .filter(|r| !r.success())
            .count();
        out.push(format!(
            "3-D, Augmented beats Uniform on {scene} (faster median, p < 0.05): {} ({at}; Uniform failed {fails} trials)",
            answer(a)
        ));
    } else {
        out.push(format!(
            "3-D, Augmented against Uniform on a handoff: not run ({scene} not in this run)"
        ));
    }
    let spatial: Vec<&str> = Figure::Spatial
        .scenes()
        .into_iter()
        .filter(|s| present(s))
        .collect();
    if spatial.is_empty() {
        out.push("3-D scenes: not run (no shipped 3-D scene in this run)".into());
        return;
    }
    let mut cells = Vec::new();
    let mut ok = Vec::new();
    for scene in &spatial {
        let solved = |p| {
            let g = group(recs, scene, p);
            let n = g.iter().filter(|r| r.success()).count();
            (n, g.len())
        };
        let ((da, dn), (aa, an)) = (solved(Dijkstra), solved(Augmented));
        let m = median(&times(&group(recs, scene, Augmented)));
        ok.push(Some(
            dn > 0
                && an > 0
                && da == dn
                && aa == an
                && m.is_some_and(|m| m <= SPATIAL_AUGMENTED_MEDIAN_S),
        ));
        cells.push(format!(
            "{scene}: Dijkstra {da}/{dn}, Augmented {aa}/{an}, Augmented median {}",
            fmt_time(m)
        ));
    }
    out.push(format!(
        "3-D, every 3-D scene solved in every trial by Dijkstra and Augmented with Augmented's median <= {SPATIAL_AUGMENTED_MEDIAN_S} s: {} ({})",
        answer(all_some(&ok)),
        cells.join("; ")
    ));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::csv::tests_support::record;

    fn rec(scene: &str, planner: StrategyKind, trial: u32, time_s: f64, ok: bool) -> TrialRecord {
        let mut r = record(scene, planner, trial);
        (r.solved, r.valid, r.time_s) = (ok, ok, time_s);
        r.transitions_in_path = if ok { 3 } else { 0 };
        r.lead_s = 0.1 * time_s;
        r.transition_s = 0.4 * time_s;
        r.single_mode_s = 0.4 * time_s;
        r.collision_s = 0.5 * time_s;
        r
    }

    #[test]
    fn speed_up_counts_failures_at_the_limit() {
        use StrategyKind::{Augmented, Uniform};
        let mut recs = Vec::new();
        for i in 0..5 {
            recs.push(rec("s", Uniform, i, 1.0 + f64::from(i), i != 0));
            recs.push(rec("s", Augmented, i, 0.1 + 0.1 * f64::from(i), true));
        }
        // Uniform: trial 0 failed -> 10 s; times {10, 2, 3, 4, 5}: median 4.
        // Augmented median 0.3: speed-up 13.33.
        let s = speed_up(&recs, "s", Augmented, Uniform).expect("both present");
        assert!((s.ratio - 4.0 / 0.3).abs() < 1e-9, "{}", s.ratio);
        assert!(s.p < 0.05);
        let md = render(
            &recs,
            &["s".to_owned()],
            &[Uniform, Augmented],
            &|_| Some(3),
            &RunInfo::default(),
        );
        assert!(
            md.contains("| s | uniform | 4/5 | 0 | 4.00 s | [3.00 s, 5.00 s] |"),
            "{md}"
        );
        assert!(md.contains("13.33x"), "{md}");
        assert!(md.contains("Fig. 3: not run"));
    }

    #[test]
    fn spatial_claims_are_checked_and_missing_scenes_not_run() {
        use StrategyKind::{Augmented, Dijkstra, Uniform};
        let mut recs = Vec::new();
        for i in 0..8 {
            let t = f64::from(i);
            recs.push(rec(SPATIAL_LEADS_SCENE, Uniform, i, 3.0 + 0.1 * t, true));
            recs.push(rec(SPATIAL_LEADS_SCENE, Dijkstra, i, 1.0 + 0.1 * t, true));
            // Augmented is fast but misses one trial: the solve-everything line fails.
            recs.push(rec(
                SPATIAL_LEADS_SCENE,
                Augmented,
                i,
                0.2 + 0.1 * t,
                i != 3,
            ));
        }
        let scenes = vec![SPATIAL_LEADS_SCENE.to_owned()];
        let lines = claims(&recs, &scenes, &|_| Some(3));
        let find = |key: &str| {
            lines
                .iter()
                .find(|l| l.contains(key))
                .unwrap_or_else(|| panic!("{key}: {lines:?}"))
                .clone()
        };
        assert!(find("beat Uniform on monkey-3d").contains("**yes**"));
        assert!(find("on a handoff: not run").contains(SPATIAL_HANDOFF_SCENE));
        let solved = find("every 3-D scene solved");
        assert!(solved.contains("**no**"), "{solved}");
        assert!(solved.contains("Augmented 7/8"), "{solved}");
        // Uniform faster than Dijkstra: the leads claim is not reproduced.
        for r in recs.iter_mut().filter(|r| r.planner == Uniform) {
            r.time_s = 0.01;
        }
        let lines = claims(&recs, &scenes, &|_| Some(3));
        assert!(
            lines
                .iter()
                .any(|l| l.contains("beat Uniform on monkey-3d") && l.contains("**no**"))
        );
    }
}
