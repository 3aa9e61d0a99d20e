//! The breakdown's outputs: Markdown tables (per scene and strategy; per direction of the
//! edges; the cells of the edges toward the goal; per distance of a family to the goal) and
//! the pooled per-cell and per-family counts as CSV.

use super::pooled::{Direction, Pooled, TrialTotals};
use crate::figures::stats::{mann_whitney, median};
use leadplan::PlannerConfig;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// `part / whole` as a percentage with one decimal, `-` when `whole` is 0.
fn pct(part: u64, whole: u64) -> String {
    if whole == 0 {
        "-".to_owned()
    } else {
        format!("{:.1}%", 100.0 * part as f64 / whole as f64)
    }
}

/// The median over trials of `f`.
fn med(trials: &[TrialTotals], f: impl Fn(&TrialTotals) -> f64) -> f64 {
    median(&trials.iter().map(f).collect::<Vec<_>>()).unwrap_or(f64::NAN)
}

/// All tables, with a line naming each scene's configuration (`configs`, by scene) that is
/// not the default.
#[must_use]
pub fn markdown(rows: &[Pooled], trials: u32, configs: &[(&str, &PlannerConfig)]) -> String {
    let mut o = String::new();
    let limit = configs.first().and_then(|(_, c)| c.time_limit_s);
    let default = PlannerConfig {
        time_limit_s: limit,
        ..PlannerConfig::default()
    };
    let others: Vec<String> = configs
        .iter()
        .filter(|(_, c)| **c != default)
        .map(|(scene, c)| format!("{scene}: PlannerConfig {c:?}"))
        .collect();
    let _ = writeln!(
        o,
        "Trials 0-{} of each scene (the figure protocol's seeds), time limit {} s; {}.\n",
        trials.saturating_sub(1),
        limit.unwrap_or(f64::INFINITY),
        if others.is_empty() {
            "default PlannerConfig".to_owned()
        } else {
            others.join("; ")
        }
    );
    summary(&mut o, rows);
    compare(&mut o, rows);
    directions(&mut o, rows);
    toward_cells(&mut o, rows);
    levels(&mut o, rows);
    o
}

/// Per scene and strategy: time, iterations, lead steps and their ends, single-mode work.
fn summary(o: &mut String, rows: &[Pooled]) {
    o.push_str(
        "| scene | planner | solved | median time | median iterations | median lead steps | \
         transitions found / step | plans / transition | median validity checks | \
         single-mode checks in failed queries |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let t = &r.trials;
        let sum = |f: fn(&TrialTotals) -> u64| t.iter().map(f).sum::<u64>();
        let _ = writeln!(
            o,
            "| {} | {} | {}/{} | {:.3} s | {:.0} | {:.0} | {} | {} | {:.0} | {} |",
            r.scene,
            r.planner,
            t.iter().filter(|x| x.solved).count(),
            t.len(),
            med(t, |x| x.time_s),
            med(t, |x| x.iterations as f64),
            med(t, |x| x.lead_steps as f64),
            pct(sum(|x| x.transitions_found), sum(|x| x.lead_steps)),
            pct(
                sum(|x| x.single_mode_succeeded),
                sum(|x| x.single_mode_attempted)
            ),
            med(t, |x| x.validity_checks as f64),
            pct(
                sum(|x| x.failed_single_mode_checks),
                sum(|x| x.single_mode_checks)
            ),
        );
    }
    o.push('\n');
}

/// Per scene, each strategy against the scene's first: the ratio of median times and of
/// median iterations (> 1: the other is faster / needs fewer), with two-sided
/// Mann-Whitney U p-values (iterations are deterministic, so their test replays).
fn compare(o: &mut String, rows: &[Pooled]) {
    o.push_str(
        "| scene | planner | over | time ratio | p (time) | iteration ratio | p (iterations) \
         |\n|---|---|---|---|---|---|---|\n",
    );
    let mut first: Option<&Pooled> = None;
    for r in rows {
        let Some(base) = first.filter(|b| b.scene == r.scene) else {
            first = Some(r);
            continue;
        };
        let col =
            |p: &Pooled, f: fn(&TrialTotals) -> f64| p.trials.iter().map(f).collect::<Vec<_>>();
        let mut cells = String::new();
        for f in [
            (|t: &TrialTotals| t.time_s) as fn(&TrialTotals) -> f64,
            |t| t.iterations as f64,
        ] {
            let (b, x) = (col(base, f), col(r, f));
            let ratio = median(&b).unwrap_or(f64::NAN) / median(&x).unwrap_or(f64::NAN);
            let p = mann_whitney(&x, &b).map_or(f64::NAN, |m| m.p);
            let _ = write!(cells, " {ratio:.2}x | {p:.3} |");
        }
        let _ = writeln!(
            o,
            "| {} | {} | {} |{cells}",
            r.scene, r.planner, base.planner
        );
    }
    o.push('\n');
}

/// Lead steps by the direction of their edge, pooled over trials.
fn directions(o: &mut String, rows: &[Pooled]) {
    o.push_str(
        "| scene | planner | edges | share of lead steps | transitions found / step | \
         plans / transition |\n|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let all: u64 = r.by_direction.values().map(|e| e.attempts).sum();
        for dir in Direction::ALL {
            let Some(e) = r.by_direction.get(&dir) else {
                continue;
            };
            let _ = writeln!(
                o,
                "| {} | {} | {} | {} | {} | {} |",
                r.scene,
                r.planner,
                dir.name(),
                pct(e.attempts, all),
                pct(e.transitions_found, e.attempts),
                pct(e.plans_succeeded, e.transitions_found),
            );
        }
    }
    o.push('\n');
}

/// Per (destination family, cell) of the edges toward the goal, the plans per transition
/// found over all strategies of one scene: the common ranking of its cells.
fn common_rates<'a>(scene: impl Iterator<Item = &'a Pooled>) -> BTreeMap<(&'a str, u32), f64> {
    let mut sums: BTreeMap<(&str, u32), (u64, u64)> = BTreeMap::new();
    for r in scene {
        for (c, d) in &r.cells {
            if let (Direction::Toward, Some(cell)) = (d, c.cell) {
                let e = sums.entry((c.edge.to.as_str(), cell)).or_default();
                e.0 += c.edge.transitions_found;
                e.1 += c.edge.plans_succeeded;
            }
        }
    }
    sums.into_iter()
        .map(|(k, (found, plans))| (k, plans as f64 / found.max(1) as f64))
        .collect()
}

/// The share of `r`'s transitions toward the goal that went into the better half of their
/// family's cells by `rates` (cells never found count as none).
fn better_half(r: &Pooled, rates: &BTreeMap<(&str, u32), f64>) -> (u64, u64) {
    let mut good: BTreeMap<&str, Vec<u32>> = BTreeMap::new();
    for (family, &n) in &r.cell_counts {
        let rate = |c: u32| rates.get(&(family.as_str(), c)).copied().unwrap_or(0.0);
        let mut cells: Vec<u32> = (0..n).collect();
        cells.sort_by(|&a, &b| rate(b).total_cmp(&rate(a)).then(a.cmp(&b)));
        cells.truncate(n.div_ceil(2) as usize);
        good.insert(family.as_str(), cells);
    }
    let (mut inside, mut all) = (0, 0);
    for (c, d) in &r.cells {
        if let (Direction::Toward, Some(cell)) = (d, c.cell) {
            all += c.edge.transitions_found;
            if good
                .get(c.edge.to.as_str())
                .is_some_and(|g| g.contains(&cell))
            {
                inside += c.edge.transitions_found;
            }
        }
    }
    (inside, all)
}

/// The destination cells of the edges toward the goal: how many (edge, cell) pairs found a
/// transition and how many of those were ever planned to; the share of the transitions
/// that went into the better half of their family's cells (ranked by plans per transition
/// over all strategies of the scene, so the strategies compare on one scale); and the share
/// of the steps that carried a cell in the grid's boundary cells, against the share an
/// even spread would give.
fn toward_cells(o: &mut String, rows: &[Pooled]) {
    o.push_str(
        "| scene | planner | (edge, cell) pairs with a transition | of which ever planned to | \
         transitions into the better half of the cells | steps into boundary cells (even \
         spread) |\n|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let rates = common_rates(rows.iter().filter(|x| x.scene == r.scene));
        let (inside, all) = better_half(r, &rates);
        let with_transition = r.cells.iter().filter(|(c, d)| {
            *d == Direction::Toward && c.cell.is_some() && c.edge.transitions_found > 0
        });
        let (pairs, planned) = with_transition.fold((0, 0), |(n, p), (c, _)| {
            (n + 1, p + u32::from(c.edge.plans_succeeded > 0))
        });
        let f = &r.focus;
        let _ = writeln!(
            o,
            "| {} | {} | {pairs} | {planned} | {} | {} ({:.1}%) |",
            r.scene,
            r.planner,
            pct(inside, all),
            pct(f.boundary, f.steps),
            100.0 * f.boundary_share_if_even,
        );
    }
    o.push('\n');
}

/// Per distance of a family to the goal family (families pooled): iterations, single-mode
/// queries and their checks.
fn levels(o: &mut String, rows: &[Pooled]) {
    o.push_str(
        "| scene | planner | family edges to the goal | share of iterations | single-mode \
         queries | succeeded | share of single-mode checks |\n|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let mut by: BTreeMap<Option<usize>, [u64; 4]> = BTreeMap::new();
        for (f, d) in &r.families {
            let e = by.entry(*d).or_default();
            e[0] += f.iterations;
            e[1] += f.single_mode_attempted;
            e[2] += f.single_mode_succeeded;
            e[3] += f.single_mode_checks;
        }
        let iterations: u64 = by.values().map(|e| e[0]).sum();
        let checks: u64 = by.values().map(|e| e[3]).sum();
        for (d, e) in by.iter().rev() {
            let d = d.map_or_else(|| "none".to_owned(), |d| d.to_string());
            let _ = writeln!(
                o,
                "| {} | {} | {d} | {} | {} | {} | {} |",
                r.scene,
                r.planner,
                pct(e[0], iterations),
                e[1],
                pct(e[2], e[1]),
                pct(e[3], checks),
            );
        }
    }
    o.push('\n');
}

/// `rows` written as CSV with `header` (quoting where a cell needs it).
fn csv_text(header: &[&str], rows: impl Iterator<Item = Vec<String>>) -> String {
    let write = || -> Result<Vec<u8>, String> {
        let mut w = ::csv::Writer::from_writer(Vec::new());
        w.write_record(header).map_err(|e| e.to_string())?;
        for row in rows {
            w.write_record(&row).map_err(|e| e.to_string())?;
        }
        w.into_inner().map_err(|e| e.to_string())
    };
    // Writing into memory fails only on a bug (a row of another length).
    let bytes = write().unwrap_or_else(|e| unreachable!("CSV into memory: {e}"));
    String::from_utf8_lossy(&bytes).into_owned()
}

/// Pooled per-(edge, cell) counts; an empty `cell`: aimed at none, no transition.
#[must_use]
pub fn cells_csv(rows: &[Pooled]) -> String {
    let header = [
        "scene",
        "planner",
        "from",
        "to",
        "direction",
        "cell",
        "attempts",
        "transitions_found",
        "plans_succeeded",
    ];
    csv_text(
        &header,
        rows.iter().flat_map(|r| {
            r.cells.iter().map(|(c, d)| {
                let e = &c.edge;
                vec![
                    r.scene.clone(),
                    r.planner.to_string(),
                    e.from.clone(),
                    e.to.clone(),
                    d.name().to_owned(),
                    c.cell.map_or_else(String::new, |c| c.to_string()),
                    e.attempts.to_string(),
                    e.transitions_found.to_string(),
                    e.plans_succeeded.to_string(),
                ]
            })
        }),
    )
}

/// Pooled per-family counts; an empty `edges_to_goal`: cannot reach the goal family.
#[must_use]
pub fn families_csv(rows: &[Pooled]) -> String {
    let header = [
        "scene",
        "planner",
        "family",
        "edges_to_goal",
        "iterations",
        "single_mode_attempted",
        "single_mode_succeeded",
        "single_mode_checks",
        "failed_single_mode_checks",
    ];
    csv_text(
        &header,
        rows.iter().flat_map(|r| {
            r.families.iter().map(|(f, d)| {
                vec![
                    r.scene.clone(),
                    r.planner.to_string(),
                    f.family.clone(),
                    d.map_or_else(String::new, |d| d.to_string()),
                    f.iterations.to_string(),
                    f.single_mode_attempted.to_string(),
                    f.single_mode_succeeded.to_string(),
                    f.single_mode_checks.to_string(),
                    f.failed_single_mode_checks.to_string(),
                ]
            })
        }),
    )
}
