//! The figures as SVG, in the layout of the paper's Figs. 3-5: one panel per scene, the
//! planners side by side, a dot per trial on a logarithmic time axis (each panel its own
//! range, as in the paper), failures drawn black at the time limit, and a bar at each
//! planner's median. Written as plain SVG text.

use super::stats::median;
use super::summary::ranked_time;
use super::trial::TrialRecord;
use multimodal_planner::StrategyKind;
use std::fmt::Write;

const PANEL_W: f64 = 300.0;
/// The narrowest figure: wide enough for the title and the key line under the panels.
const MIN_FIGURE_W: f64 = 600.0;
const PANEL_H: f64 = 360.0;
const LEFT: f64 = 62.0;
const RIGHT: f64 = 12.0;
const TOP: f64 = 56.0;
const BOTTOM: f64 = 58.0;

/// The colour of a planner's dots.
fn colour(p: StrategyKind) -> &'static str {
    match p {
        StrategyKind::Uniform => "#1f77b4",
        StrategyKind::Dijkstra => "#ff7f0e",
        StrategyKind::Augmented => "#2ca02c",
    }
}

/// Escapes text for XML content and attribute values.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A decade label: 0.001 s, 0.01 s, ..., 1 s, 10 s, 100 s.
fn decade_label(e: i32) -> String {
    if e >= 0 {
        format!("{} s", 10f64.powi(e))
    } else {
        format!("{:.*} s", usize::try_from(-e).unwrap_or(0), 10f64.powi(e))
    }
}

/// A deterministic horizontal offset in [-1, 1] for trial `i` (so reruns draw the same).
fn jitter(i: u32) -> f64 {
    let x = (u64::from(i).wrapping_mul(0x9e37_79b9_7f4a_7c15) >> 40) as f64 / (1u64 << 24) as f64;
    2.0 * x - 1.0
}

/// One panel: `scene` with a column per planner, origin at (`x0`, 0).
fn panel(s: &mut String, x0: f64, scene: &str, recs: &[TrialRecord], planners: &[StrategyKind]) {
    let rows: Vec<&TrialRecord> = recs.iter().filter(|r| r.scene == scene).collect();
    let positive = rows.iter().map(|r| ranked_time(r)).filter(|t| *t > 0.0);
    let (lo, hi) = positive.fold((f64::INFINITY, 0.0f64), |(lo, hi), t| {
        (lo.min(t), hi.max(t))
    });
    let (lo, hi) = if lo.is_finite() {
        (lo, hi)
    } else {
        (0.1, 10.0)
    };
    // Whole decades around the data (failures are ranked at the limit, so the axis reaches
    // it when a trial failed); at least one decade.
    let e_hi = hi.log10().ceil() as i32;
    let e_lo = (lo.log10().floor() as i32).min(e_hi - 1);
    let (plot_l, plot_r) = (x0 + LEFT, x0 + PANEL_W - RIGHT);
    let (plot_t, plot_b) = (TOP, PANEL_H - BOTTOM);
    let y_of = |t: f64| {
        let f = (t.max(10f64.powi(e_lo)).log10() - f64::from(e_lo)) / f64::from(e_hi - e_lo);
        plot_b - f * (plot_b - plot_t)
    };
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle" font-size="14" font-weight="bold">{}</text>"#,
        (plot_l + plot_r) / 2.0,
        TOP - 12.0,
        esc(scene)
    );
    let _ = writeln!(
        s,
        r##"<rect x="{plot_l:.1}" y="{plot_t:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#444"/>"##,
        plot_r - plot_l,
        plot_b - plot_t
    );
    for e in e_lo..=e_hi {
        let y = y_of(10f64.powi(e));
        let _ = writeln!(
            s,
            r##"<line x1="{plot_l:.1}" y1="{y:.1}" x2="{plot_r:.1}" y2="{y:.1}" stroke="#ccc"/>"##
        );
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="end" font-size="11">{}</text>"#,
            plot_l - 5.0,
            y + 4.0,
            decade_label(e)
        );
        if e < e_hi {
            for m in [2.0, 5.0] {
                let y = y_of(m * 10f64.powi(e));
                let _ = writeln!(
                    s,
                    r##"<line x1="{plot_l:.1}" y1="{y:.1}" x2="{plot_r:.1}" y2="{y:.1}" stroke="#eee"/>"##
                );
            }
        }
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle" font-size="11" transform="rotate(-90 {:.1} {:.1})">planning time (log scale)</text>"#,
        x0 + 14.0,
        (plot_t + plot_b) / 2.0,
        x0 + 14.0,
        (plot_t + plot_b) / 2.0
    );
    // The limit is drawn where it lies on the axis: above the data's last decade (every
    // trial solved well within it) it would cross the panel's title.
    let limit = rows.iter().map(|r| r.time_limit_s).fold(0.0f64, f64::max);
    if limit > 0.0 && limit <= 10f64.powi(e_hi) {
        let y = y_of(limit);
        let _ = writeln!(
            s,
            r##"<line x1="{plot_l:.1}" y1="{y:.1}" x2="{plot_r:.1}" y2="{y:.1}" stroke="#000" stroke-dasharray="4 3"><title>time limit {limit} s</title></line>"##
        );
    }
    let col_w = (plot_r - plot_l) / planners.len().max(1) as f64;
    for (k, &p) in planners.iter().enumerate() {
        let cx = plot_l + col_w * (k as f64 + 0.5);
        let mine: Vec<&&TrialRecord> = rows.iter().filter(|r| r.planner == p).collect();
        let failures = mine.iter().filter(|r| !r.success()).count();
        for r in &mine {
            let x = cx + jitter(r.trial) * col_w * 0.3;
            let y = y_of(ranked_time(r));
            let fill = if r.success() { colour(p) } else { "#000" };
            let _ = writeln!(
                s,
                r#"<circle cx="{x:.1}" cy="{y:.1}" r="3.2" fill="{fill}" fill-opacity="0.8"><title>{} {} trial {}: {}</title></circle>"#,
                esc(scene),
                p,
                r.trial,
                if r.success() {
                    format!("{:.3} s", r.time_s)
                } else {
                    format!("failed ({})", esc(&r.failure))
                }
            );
        }
        let ts: Vec<f64> = mine.iter().map(|r| ranked_time(r)).collect();
        if let Some(m) = median(&ts) {
            let y = y_of(m);
            let _ = writeln!(
                s,
                r##"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#222" stroke-width="2"/>"##,
                cx - col_w * 0.38,
                cx + col_w * 0.38
            );
        }
        let _ = writeln!(
            s,
            r#"<text x="{cx:.1}" y="{:.1}" text-anchor="middle" font-size="12" fill="{}">{p}</text>"#,
            plot_b + 16.0,
            colour(p)
        );
        let _ = writeln!(
            s,
            r#"<text x="{cx:.1}" y="{:.1}" text-anchor="middle" font-size="10">{} ok, {failures} failed</text>"#,
            plot_b + 30.0,
            mine.len() - failures
        );
    }
}

/// The SVG of one figure: `title` over one panel per scene in `scenes`.
#[must_use]
pub fn render(
    title: &str,
    scenes: &[&str],
    recs: &[TrialRecord],
    planners: &[StrategyKind],
) -> String {
    let panels_w = PANEL_W * scenes.len().max(1) as f64;
    // A figure of one panel is as wide as two, so the title and the key fit; the panels
    // are centred.
    let width = panels_w.max(MIN_FIGURE_W);
    let panels_l = (width - panels_w) / 2.0;
    let height = PANEL_H + 20.0;
    let mut s = String::new();
    let _ = writeln!(s, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="20" text-anchor="middle" font-size="15">{}</text>"#,
        width / 2.0,
        esc(title)
    );
    for (i, scene) in scenes.iter().enumerate() {
        let _ = writeln!(s, r#"<g id="{}">"#, esc(scene));
        panel(&mut s, panels_l + PANEL_W * i as f64, scene, recs, planners);
        let _ = writeln!(s, "</g>");
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle" font-size="10">one dot per trial; black: failed (drawn at the time limit, dashed); bar: median</text>"#,
        width / 2.0,
        height - 6.0
    );
    let _ = writeln!(s, "</svg>");
    s
}

/// A minimal XML well-formedness check (balanced, properly nested tags, quoted
/// attributes), enough to catch a broken writer. Returns the first problem.
///
/// # Errors
/// A description of the first problem found.
pub fn check_well_formed(xml: &str) -> Result<(), String> {
    let mut stack: Vec<String> = Vec::new();
    let mut rest = xml;
    let mut roots = 0;
    while let Some(i) = rest.find('<') {
        let text = &rest[..i];
        if text.contains('>') {
            return Err(format!("stray '>' in text {text:?}"));
        }
        rest = &rest[i..];
        if let Some(r) = rest.strip_prefix("<?") {
            let end = r.find("?>").ok_or("unterminated <?")?;
            rest = &r[end + 2..];
            continue;
        }
        if let Some(r) = rest.strip_prefix("<!--") {
            let end = r.find("-->").ok_or("unterminated comment")?;
            rest = &r[end + 3..];
            continue;
        }
        let end = rest.find('>').ok_or("unterminated tag")?;
        let tag = &rest[1..end];
        rest = &rest[end + 1..];
        if tag.matches('"').count() % 2 != 0 {
            return Err(format!("unbalanced quotes in <{tag}>"));
        }
        if let Some(name) = tag.strip_prefix('/') {
            match stack.pop() {
                Some(open) if open == name.trim() => {}
                other => return Err(format!("</{name}> closes {other:?}")),
            }
            continue;
        }
        let name = tag
            .split(|c: char| c.is_whitespace() || c == '/')
            .next()
            .unwrap_or("");
        if name.is_empty() {
            return Err(format!("tag without a name: <{tag}>"));
        }
        if stack.is_empty() {
            roots += 1;
        }
        if !tag.ends_with('/') {
            stack.push(name.to_owned());
        }
    }
    if let Some(open) = stack.pop() {
        return Err(format!("<{open}> never closed"));
    }
    if roots != 1 {
        return Err(format!("{roots} root elements"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rec(scene: &str, planner: StrategyKind, trial: u32, t: f64, ok: bool) -> TrialRecord {
        let mut r = crate::figures::csv::tests_support::record(scene, planner, trial);
        r.time_s = t;
        r.solved = ok;
        r.valid = ok;
        r.failure = if ok {
            String::new()
        } else {
            "time_limit & <x>".into()
        };
        r
    }

    #[test]
    fn figure_is_well_formed_with_failures() {
        let mut recs = Vec::new();
        for (i, p) in StrategyKind::ALL.into_iter().enumerate() {
            for t in 0..5 {
                recs.push(rec(
                    "a<&>",
                    p,
                    t,
                    0.01 * f64::from(t + 1) * (i + 1) as f64,
                    t != 2,
                ));
            }
        }
        let svg = render("Fig. test", &["a<&>", "missing"], &recs, &StrategyKind::ALL);
        check_well_formed(&svg).expect("well formed");
        assert_eq!(svg.matches("<circle").count(), 15);
        assert_eq!(svg.matches(r##"fill="#000""##).count(), 3);
        assert!(svg.contains("a&lt;&amp;&gt;"));
        assert_eq!(svg.matches("stroke-dasharray").count(), 1, "one limit line");
    }

    #[test]
    fn the_limit_is_drawn_only_on_the_axis() {
        let solved: Vec<TrialRecord> = (0..5)
            .map(|t| {
                rec(
                    "fast",
                    StrategyKind::Augmented,
                    t,
                    0.01 * f64::from(t + 1),
                    true,
                )
            })
            .collect();
        assert!(solved.iter().all(|r| r.time_limit_s == 10.0));
        let svg = render("Fig. test", &["fast"], &solved, &[StrategyKind::Augmented]);
        check_well_formed(&svg).expect("well formed");
        assert!(
            !svg.contains("stroke-dasharray"),
            "10 s is above the 0.1 s axis"
        );
        let mut failed = solved.clone();
        failed.push(rec("fast", StrategyKind::Augmented, 5, 10.0, false));
        let svg = render("Fig. test", &["fast"], &failed, &[StrategyKind::Augmented]);
        assert_eq!(svg.matches("stroke-dasharray").count(), 1);
    }

    #[test]
    fn checker_catches_errors() {
        assert!(check_well_formed("<a><b></a></b>").is_err());
        assert!(check_well_formed("<a>").is_err());
        assert!(check_well_formed(r#"<a x="1/>"#).is_err());
        assert!(check_well_formed("<a/><b/>").is_err());
        assert!(check_well_formed("<?xml?><a><b/></a>").is_ok());
    }

    #[test]
    fn labels_and_jitter() {
        assert_eq!(decade_label(0), "1 s");
        assert_eq!(decade_label(-2), "0.01 s");
        assert_eq!(decade_label(1), "10 s");
        assert!((0..100).all(|i| jitter(i).abs() <= 1.0));
    }
}
