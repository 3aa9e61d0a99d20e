//! SVG pictures written as text: no SVG library, no native dependency.
//!
//! [`Canvas`] maps world coordinates (y up) to pixels (y down) and formats every number with
//! two decimals, so the same input gives byte-identical output. [`Svg`] is a small writer
//! of escaped elements. The pictures themselves are in [`scene`] (the scene alone),
//! [`plan`] (the swept volume of a plan, in the style of the paper's Figs. 3-5) and
//! [`weights`] (one edge's learnt weights, like the paper's Fig. 2b).

pub mod plan;
pub mod scene;
pub mod weights;

use domains::{DrawItem, Shape};
use std::fmt::Write as _;

/// A number with two decimals, never `-0.00`.
pub fn num(x: f64) -> String {
    let x = if x.is_finite() { x } else { 0.0 };
    let s = format!("{x:.2}");
    if s == "-0.00" { "0.00".to_string() } else { s }
}

/// `s` escaped for XML text and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if (c as u32) < 0x20 && c != '\n' && c != '\t' => {}
            c => out.push(c),
        }
    }
    out
}

/// An axis-aligned world box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bbox {
    /// Lower corner.
    pub min: [f64; 2],
    /// Upper corner.
    pub max: [f64; 2],
}

impl Bbox {
    /// The empty box (grows with [`Bbox::add`]).
    pub const EMPTY: Bbox = Bbox {
        min: [f64::INFINITY, f64::INFINITY],
        max: [f64::NEG_INFINITY, f64::NEG_INFINITY],
    };

    /// Grows the box to contain the disc of radius `r` at `p` (ignores non-finite points).
    pub fn add(&mut self, p: [f64; 2], r: f64) {
        if !(p[0].is_finite() && p[1].is_finite()) {
            return;
        }
        for (k, x) in p.into_iter().enumerate() {
            self.min[k] = self.min[k].min(x - r);
            self.max[k] = self.max[k].max(x + r);
        }
    }

    /// Grows the box to contain `item`.
    pub fn add_item(&mut self, item: &DrawItem) {
        match item.shape {
            Shape::Capsule { from, to, radius } => {
                self.add(from, radius);
                self.add(to, radius);
            }
            Shape::Cuboid {
                center,
                half_extents: half,
                ..
            } => self.add(center, half[0].hypot(half[1])),
            Shape::Ball { center, radius } => self.add(center, radius),
            Shape::Segment { from, to } | Shape::Region { min: from, max: to } => {
                self.add(from, 0.0);
                self.add(to, 0.0);
            }
            Shape::Point { at } => self.add(at, 0.0),
        }
    }

    /// Whether the box contains anything.
    pub fn is_empty(&self) -> bool {
        !(self.min[0] <= self.max[0] && self.min[1] <= self.max[1])
    }
}

/// The world-to-pixel map of one picture: uniform scale, y flipped, a margin around.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Canvas {
    world: Bbox,
    scale: f64,
    margin: f64,
}

impl Canvas {
    /// A canvas showing `world` with its longer side `longest_px` pixels long.
    pub fn fit(world: Bbox, longest_px: f64, margin: f64) -> Self {
        let world = if world.is_empty() {
            Bbox {
                min: [0.0, 0.0],
                max: [1.0, 1.0],
            }
        } else {
            world
        };
        let span = (world.max[0] - world.min[0])
            .max(world.max[1] - world.min[1])
            .max(1e-9);
        Self {
            world,
            scale: longest_px / span,
            margin,
        }
    }

    /// Pixel x of world x.
    pub fn x(&self, x: f64) -> f64 {
        self.margin + (x - self.world.min[0]) * self.scale
    }

    /// Pixel y of world y (flipped: world y up, SVG y down).
    pub fn y(&self, y: f64) -> f64 {
        self.margin + (self.world.max[1] - y) * self.scale
    }

    /// A world length in pixels.
    pub fn len(&self, l: f64) -> f64 {
        l * self.scale
    }

    /// Pixel width of the world area with both margins.
    pub fn width(&self) -> f64 {
        2.0 * self.margin + (self.world.max[0] - self.world.min[0]) * self.scale
    }

    /// Pixel height of the world area with both margins.
    pub fn height(&self) -> f64 {
        2.0 * self.margin + (self.world.max[1] - self.world.min[1]) * self.scale
    }
}

/// How to paint a shape.
#[derive(Debug, Clone, PartialEq)]
pub struct Style {
    /// Fill colour (`none` for none).
    pub fill: String,
    /// Fill opacity.
    pub fill_opacity: f64,
    /// Stroke colour (`none` for none).
    pub stroke: String,
    /// Stroke width in pixels.
    pub stroke_width: f64,
}

impl Style {
    /// A filled shape without outline.
    pub fn fill(colour: &str, opacity: f64) -> Self {
        Self {
            fill: colour.to_string(),
            fill_opacity: opacity,
            stroke: "none".to_string(),
            stroke_width: 0.0,
        }
    }

    /// A filled shape with an outline.
    pub fn outlined(colour: &str, opacity: f64, stroke: &str, width: f64) -> Self {
        Self {
            fill: colour.to_string(),
            fill_opacity: opacity,
            stroke: stroke.to_string(),
            stroke_width: width,
        }
    }

    /// The style as SVG attributes.
    pub fn attrs(&self) -> String {
        let mut s = format!("fill=\"{}\"", escape(&self.fill));
        if self.fill != "none" && self.fill_opacity < 1.0 {
            let _ = write!(s, " fill-opacity=\"{}\"", num(self.fill_opacity));
        }
        if self.stroke != "none" && self.stroke_width > 0.0 {
            let _ = write!(
                s,
                " stroke=\"{}\" stroke-width=\"{}\"",
                escape(&self.stroke),
                num(self.stroke_width)
            );
        }
        s
    }
}

/// A minimal SVG text writer.
#[derive(Debug, Clone, Default)]
pub struct Svg {
    out: String,
}

impl Svg {
    /// An empty fragment (no `<svg>` element).
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends raw, already escaped markup.
    pub fn raw(&mut self, s: &str) {
        self.out.push_str(s);
    }

    /// Opens `<g>` with the given attributes (already escaped).
    pub fn open_group(&mut self, attrs: &str) {
        if attrs.is_empty() {
            self.out.push_str("<g>\n");
        } else {
            let _ = writeln!(self.out, "<g {attrs}>");
        }
    }

    /// Closes a `<g>`.
    pub fn close_group(&mut self) {
        self.out.push_str("</g>\n");
    }

    /// A pixel-space rectangle.
    pub fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, attrs: &str) {
        let _ = writeln!(
            self.out,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" {attrs}/>",
            num(x),
            num(y),
            num(w.max(0.0)),
            num(h.max(0.0))
        );
    }

    /// A pixel-space line.
    pub fn line(&mut self, a: [f64; 2], b: [f64; 2], attrs: &str) {
        let _ = writeln!(
            self.out,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {attrs}/>",
            num(a[0]),
            num(a[1]),
            num(b[0]),
            num(b[1])
        );
    }

    /// A pixel-space circle.
    pub fn circle(&mut self, c: [f64; 2], r: f64, attrs: &str) {
        let _ = writeln!(
            self.out,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {attrs}/>",
            num(c[0]),
            num(c[1]),
            num(r.max(0.0))
        );
    }

    /// A pixel-space closed polygon.
    pub fn polygon(&mut self, points: &[[f64; 2]], attrs: &str) {
        let pts: Vec<String> = points
            .iter()
            .map(|p| format!("{},{}", num(p[0]), num(p[1])))
            .collect();
        let _ = writeln!(self.out, "<polygon points=\"{}\" {attrs}/>", pts.join(" "));
    }

    /// Pixel-space text (escaped here).
    pub fn text(&mut self, at: [f64; 2], size: f64, attrs: &str, text: &str) {
        let _ = writeln!(
            self.out,
            "<text x=\"{}\" y=\"{}\" font-size=\"{}\" {attrs}>{}</text>",
            num(at[0]),
            num(at[1]),
            num(size),
            escape(text)
        );
    }

    /// A world-space shape through `canvas`, painted with `style`.
    pub fn shape(&mut self, canvas: &Canvas, shape: &Shape, style: &Style) {
        let p = |w: [f64; 2]| [canvas.x(w[0]), canvas.y(w[1])];
        match *shape {
            Shape::Capsule { from, to, radius } => {
                // A thick line with round caps is exactly a capsule.
                let mut a = format!(
                    "stroke=\"{}\" stroke-width=\"{}\" stroke-linecap=\"round\"",
                    escape(&style.fill),
                    num(2.0 * canvas.len(radius))
                );
                if style.fill_opacity < 1.0 {
                    let _ = write!(a, " stroke-opacity=\"{}\"", num(style.fill_opacity));
                }
                if style.stroke != "none" && style.stroke_width > 0.0 {
                    // Outline: a slightly wider line underneath in the stroke colour.
                    self.line(
                        p(from),
                        p(to),
                        &format!(
                            "stroke=\"{}\" stroke-width=\"{}\" stroke-linecap=\"round\"",
                            escape(&style.stroke),
                            num(2.0 * canvas.len(radius) + 2.0 * style.stroke_width)
                        ),
                    );
                }
                self.line(p(from), p(to), &a);
            }
            Shape::Cuboid {
                center,
                half_extents: half,
                angle,
            } => {
                let c = p(center);
                let (w, h) = (canvas.len(2.0 * half[0]), canvas.len(2.0 * half[1]));
                let mut a = style.attrs();
                if angle != 0.0 {
                    // World angles are counter-clockwise with y up: negate for SVG.
                    let _ = write!(
                        a,
                        " transform=\"rotate({} {} {})\"",
                        num(-angle.to_degrees()),
                        num(c[0]),
                        num(c[1])
                    );
                }
                self.rect(c[0] - w / 2.0, c[1] - h / 2.0, w, h, &a);
            }
            Shape::Ball { center, radius } => {
                self.circle(p(center), canvas.len(radius), &style.attrs());
            }
            Shape::Segment { from, to } => {
                let a = format!(
                    "stroke=\"{}\" stroke-width=\"{}\" stroke-linecap=\"round\"",
                    escape(&style.stroke),
                    num(style.stroke_width)
                );
                self.line(p(from), p(to), &a);
            }
            Shape::Region { min, max } => {
                let (a, b) = (p(min), p(max));
                self.rect(
                    a[0].min(b[0]),
                    a[1].min(b[1]),
                    (b[0] - a[0]).abs(),
                    (b[1] - a[1]).abs(),
                    &style.attrs(),
                );
            }
            Shape::Point { at } => {
                self.circle(p(at), 2.5, &style.attrs());
            }
        }
    }

    /// The markup written so far.
    pub fn finish(self) -> String {
        self.out
    }

    /// Wraps the markup in an `<svg>` element of `width` x `height` pixels with a light
    /// background and a `<title>`.
    pub fn document(self, width: f64, height: f64, title: &str) -> String {
        let (w, h) = (num(width.ceil()), num(height.ceil()));
        let mut s = format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" \
             viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\">\n<title>{}</title>\n\
             <rect x=\"0\" y=\"0\" width=\"{w}\" height=\"{h}\" fill=\"#fafafa\"/>\n",
            escape(title)
        );
        s.push_str(&self.out);
        s.push_str("</svg>\n");
        s
    }
}

/// The fixed palette for plan segments, after Tableau 10 with two darker colours instead of its green and orange
/// (green is for bars and surfaces, orange for the goal region).
pub const PALETTE: &[&str] = &[
    "#1f77b4", "#d62728", "#9467bd", "#17becf", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22",
    "#393b79", "#843c39",
];

/// The palette colour of segment `i`.
pub fn segment_colour(i: usize) -> &'static str {
    PALETTE[i % PALETTE.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_fixed_and_never_negative_zero() {
        assert_eq!(num(1.0), "1.00");
        assert_eq!(num(-0.001), "0.00");
        assert_eq!(num(2.345_678), "2.35");
        assert_eq!(num(f64::NAN), "0.00");
    }

    #[test]
    fn escapes_markup() {
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }

    #[test]
    fn canvas_flips_y() {
        let c = Canvas::fit(
            Bbox {
                min: [0.0, 0.0],
                max: [2.0, 1.0],
            },
            200.0,
            10.0,
        );
        assert_eq!(c.x(0.0), 10.0);
        assert_eq!(c.y(1.0), 10.0);
        assert_eq!(c.y(0.0), 110.0);
        assert_eq!(c.width(), 220.0);
        assert_eq!(c.height(), 120.0);
    }
}
