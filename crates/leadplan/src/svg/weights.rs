//! One edge's learnt transition weights as a heat map, like the paper's Fig. 2b: X = the
//! source family's co-parameter cell, Y = the destination family's (pointing up), darker =
//! higher weight (a transition expected to be harder).

use super::{Svg, escape, num};
use transition_graph::SavedEdge;

/// The fill of a cell at fraction `t` in [0, 1] of the weight range: light to dark blue.
pub fn shade(t: f64) -> String {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let lo = [247.0, 251.0, 255.0];
    let hi = [8.0, 48.0, 107.0];
    let c: Vec<u8> = (0..3)
        .map(|k| (lo[k] + (hi[k] - lo[k]) * t).round() as u8)
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// The weight range (min, max) of `edge` (0, 0 when empty).
pub fn range(edge: &SavedEdge) -> (f64, f64) {
    let lo = edge.weights.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = edge
        .weights
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    if lo.is_finite() && hi.is_finite() {
        (lo, hi)
    } else {
        (0.0, 0.0)
    }
}

/// The heat map of `edge`.
pub fn render(edge: &SavedEdge) -> String {
    let (rows, cols) = (edge.rows.max(1) as usize, edge.cols.max(1) as usize);
    let cell = (420.0 / rows.max(cols) as f64).clamp(2.0, 40.0);
    let (x0, y0) = (78.0, 44.0);
    let (gw, gh) = (cell * rows as f64, cell * cols as f64);
    let (lo, hi) = range(edge);
    let span = hi - lo;
    let t = |w: f64| if span > 0.0 { (w - lo) / span } else { 0.0 };
    let mut svg = Svg::new();
    let title = format!("weights {} \u{2192} {}", edge.from, edge.to);
    svg.text(
        [x0, 24.0],
        14.0,
        "font-weight=\"bold\" fill=\"#222\"",
        &title,
    );
    svg.open_group("id=\"cells\"");
    for r in 0..rows {
        for c in 0..cols {
            let Some(&w) = edge.weights.get(r * cols + c) else {
                continue;
            };
            // X = source cell r; Y = destination cell c, upwards.
            svg.rect(
                x0 + cell * r as f64,
                y0 + cell * (cols - 1 - c) as f64,
                cell,
                cell,
                &format!(
                    "fill=\"{}\" data-weight=\"{}\"",
                    shade(t(w)),
                    escape(&format!("{w}"))
                ),
            );
        }
    }
    svg.close_group();
    svg.rect(
        x0,
        y0,
        gw,
        gh,
        "fill=\"none\" stroke=\"#222\" stroke-width=\"1.00\"",
    );
    // Ticks: cell boundaries 0, n/2 and n of each axis (for a 1-D co-parameter, cell i
    // covers [i/n, (i+1)/n)).
    for k in [0.0, 0.5, 1.0] {
        let x = x0 + gw * k;
        svg.line([x, y0 + gh], [x, y0 + gh + 4.0], "stroke=\"#222\"");
        svg.text(
            [x, y0 + gh + 15.0],
            10.0,
            "fill=\"#222\" text-anchor=\"middle\"",
            &format!("{}", (k * rows as f64).round()),
        );
        let y = y0 + gh * (1.0 - k);
        svg.line([x0 - 4.0, y], [x0, y], "stroke=\"#222\"");
        svg.text(
            [x0 - 7.0, y + 3.5],
            10.0,
            "fill=\"#222\" text-anchor=\"end\"",
            &format!("{}", (k * cols as f64).round()),
        );
    }
    svg.text(
        [x0 + gw / 2.0, y0 + gh + 32.0],
        12.0,
        "fill=\"#222\" text-anchor=\"middle\"",
        &format!("{}: source cell", edge.from),
    );
    let ly = y0 + gh / 2.0;
    svg.text(
        [x0 - 40.0, ly],
        12.0,
        &format!(
            "fill=\"#222\" text-anchor=\"middle\" transform=\"rotate(-90 {} {})\"",
            num(x0 - 40.0),
            num(ly)
        ),
        &format!("{}: destination cell", edge.to),
    );
    // Colour bar.
    let bx = x0 + gw + 24.0;
    let steps = 10;
    for s in 0..steps {
        let h = gh / steps as f64;
        svg.rect(
            bx,
            y0 + gh - h * (s + 1) as f64,
            14.0,
            h,
            &format!("fill=\"{}\"", shade((s as f64 + 0.5) / steps as f64)),
        );
    }
    svg.rect(
        bx,
        y0,
        14.0,
        gh,
        "fill=\"none\" stroke=\"#222\" stroke-width=\"0.50\"",
    );
    svg.text(
        [bx + 18.0, y0 + 9.0],
        10.0,
        "fill=\"#222\"",
        &format!("{hi:.1} (harder)"),
    );
    svg.text(
        [bx + 18.0, y0 + gh],
        10.0,
        "fill=\"#222\"",
        &format!("{lo:.1}"),
    );
    svg.document(bx + 100.0, y0 + gh + 48.0, &title)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shades_run_light_to_dark() {
        assert_eq!(shade(0.0), "#f7fbff");
        assert_eq!(shade(1.0), "#08306b");
        assert_eq!(shade(f64::NAN), "#f7fbff");
    }
}
