//! The scene picture: obstacles (dark grey), bars and surfaces (green lines), regions such
//! as the goal (orange, translucent), the robot at the start, and a legend panel. The
//! layers are public so that [`super::plan`] and the HTML page draw the same scene.

use super::{Bbox, Canvas, Style, Svg, escape};
use crate::scene::LoadedScene;
use domains::{DrawItem, Role};

/// The longest side of the world area in pixels.
pub const WORLD_PX: f64 = 760.0;
/// The margin around the world area in pixels.
pub const MARGIN: f64 = 16.0;

/// Obstacle fill.
pub const OBSTACLE: &str = "#4a4a4a";
/// Bar stroke.
pub const BAR: &str = "#2e9d3a";
/// Surface stroke.
pub const SURFACE: &str = "#1b6e2a";
/// Region fill and stroke.
pub const REGION: &str = "#ff9800";
/// Robot fill in the scene picture.
pub const ROBOT: &str = "#3b6fb6";
/// Object fill (purple, as in the paper's Fig. 5).
pub const OBJECT: &str = "#8e44ad";
/// End-effector points.
pub const END_EFFECTOR: &str = "#c0392b";

/// The bounding box of `items`.
pub fn bounds_of<'a>(items: impl IntoIterator<Item = &'a DrawItem>) -> Bbox {
    let mut b = Bbox::EMPTY;
    for i in items {
        b.add_item(i);
    }
    b
}

/// Draws the static geometry: regions, obstacles, surfaces, bars, then (when `labels`) the
/// names of bars, surfaces and regions; `group` holds the attributes of the enclosing `<g>`.
pub fn draw_static(svg: &mut Svg, canvas: &Canvas, items: &[DrawItem], labels: bool, group: &str) {
    svg.open_group(group);
    let with_role = |r: Role| items.iter().filter(move |i| i.role == r);
    let region = Style::outlined(REGION, 0.25, REGION, 1.5);
    for i in with_role(Role::Region) {
        svg.shape(canvas, &i.shape, &region);
    }
    let obstacle = Style::fill(OBSTACLE, 1.0);
    for i in with_role(Role::Obstacle) {
        svg.shape(canvas, &i.shape, &obstacle);
    }
    let thin = if labels { 1.0 } else { 0.5 };
    let surface = Style::outlined("none", 1.0, SURFACE, 4.0 * thin);
    for i in with_role(Role::Surface) {
        svg.shape(canvas, &i.shape, &surface);
    }
    let bar = Style::outlined("none", 1.0, BAR, 3.0 * thin);
    for i in with_role(Role::Bar) {
        svg.shape(canvas, &i.shape, &bar);
    }
    for i in items.iter().filter(|_| labels) {
        let (at, colour) = match (&i.role, &i.shape) {
            (Role::Bar | Role::Surface, domains::Shape::Segment { from, to }) => (
                [
                    canvas.x(0.5 * (from[0] + to[0])),
                    canvas.y(0.5 * (from[1] + to[1])) - 5.0,
                ],
                SURFACE,
            ),
            (Role::Region, domains::Shape::Region { min, max }) => (
                [
                    canvas.x(min[0].min(max[0])) + 3.0,
                    canvas.y(min[1].max(max[1])) + 11.0,
                ],
                "#b36b00",
            ),
            _ => continue,
        };
        let anchor = if i.role == Role::Region {
            "start"
        } else {
            "middle"
        };
        svg.text(
            at,
            9.0,
            &format!("fill=\"{colour}\" text-anchor=\"{anchor}\""),
            &i.name,
        );
    }
    svg.close_group();
}

/// Draws one robot state (bodies, objects, end-effector points). `robot` and `object` are
/// fill colours; `opacity` the fill opacity; `outline` a stroke colour for solid states.
pub fn draw_state(
    svg: &mut Svg,
    canvas: &Canvas,
    shapes: &[DrawItem],
    robot: &str,
    object: &str,
    opacity: f64,
    outline: Option<&str>,
) {
    let style = |fill: &str| match outline {
        Some(o) => Style::outlined(fill, opacity, o, 1.0),
        None => Style::fill(fill, opacity),
    };
    let (robot_style, object_style) = (style(robot), style(object));
    for i in shapes {
        match i.role {
            Role::Robot => svg.shape(canvas, &i.shape, &robot_style),
            Role::Object => svg.shape(canvas, &i.shape, &object_style),
            _ => {}
        }
    }
    if outline.is_some() {
        let ee = Style::fill(END_EFFECTOR, 1.0);
        for i in shapes.iter().filter(|i| i.role == Role::EndEffector) {
            svg.shape(canvas, &i.shape, &ee);
        }
    }
}

/// One legend line: a swatch colour (or none) and the text.
#[derive(Debug, Clone, PartialEq)]
pub struct LegendLine {
    /// Swatch colour, if any.
    pub swatch: Option<String>,
    /// Text.
    pub text: String,
}

/// Height of one legend line in pixels.
const LINE_PX: f64 = 17.0;

/// Width in pixels of a legend panel for `title` and `lines`.
pub fn legend_width(title: &str, lines: &[LegendLine]) -> f64 {
    let body = lines
        .iter()
        .map(|l| l.text.chars().count() as f64 * 6.4 + if l.swatch.is_some() { 18.0 } else { 0.0 })
        .fold(0.0, f64::max);
    // The title is bold and larger.
    let head = title.chars().count() as f64 * 7.6;
    (body.max(head) + 24.0).clamp(160.0, 640.0)
}

/// Height in pixels of a legend panel with `n` lines.
pub fn legend_height(n: usize) -> f64 {
    30.0 + LINE_PX * n as f64
}

/// Draws a legend panel at pixel `(x, y)`.
pub fn draw_legend(svg: &mut Svg, x: f64, y: f64, title: &str, lines: &[LegendLine]) {
    svg.open_group("id=\"legend\"");
    svg.text(
        [x + 8.0, y + 16.0],
        12.0,
        "font-weight=\"bold\" fill=\"#222\"",
        title,
    );
    for (k, l) in lines.iter().enumerate() {
        let ly = y + 30.0 + LINE_PX * k as f64;
        let tx = if let Some(c) = &l.swatch {
            svg.rect(
                x + 8.0,
                ly,
                12.0,
                12.0,
                &format!(
                    "fill=\"{}\" stroke=\"#222\" stroke-width=\"0.50\"",
                    escape(c)
                ),
            );
            x + 26.0
        } else {
            x + 8.0
        };
        svg.text([tx, ly + 10.5], 11.0, "fill=\"#222\"", &l.text);
    }
    svg.close_group();
}

/// The scene alone: static geometry, the robot at the start, and a key.
pub fn render(scene: &LoadedScene) -> String {
    render_with_note(scene, None)
}

/// The scene picture with an optional note (e.g. why a solve failed) atop the key.
pub fn render_with_note(scene: &LoadedScene, note: Option<&str>) -> String {
    let items = scene.static_items();
    let start = scene.shapes_at(&scene.start());
    let canvas = Canvas::fit(bounds_of(items.iter().chain(&start)), WORLD_PX, MARGIN);
    let mut svg = Svg::new();
    draw_static(&mut svg, &canvas, &items, true, "id=\"scene\"");
    svg.open_group("id=\"start\"");
    draw_state(
        &mut svg,
        &canvas,
        &start,
        ROBOT,
        OBJECT,
        0.9,
        Some("#1a1a1a"),
    );
    svg.close_group();
    let start_mode = scene.start_mode();
    let mut lines: Vec<LegendLine> = note
        .map(|n| LegendLine {
            swatch: None,
            text: n.to_string(),
        })
        .into_iter()
        .collect();
    lines.extend([
        LegendLine {
            swatch: None,
            text: scene.description().to_string(),
        },
        LegendLine {
            swatch: None,
            text: format!(
                "start mode: {}{}",
                scene.family_name(start_mode.family),
                theta_text(&start_mode.theta)
            ),
        },
        LegendLine {
            swatch: None,
            text: format!("at least {} transitions", scene.min_transitions()),
        },
    ]);
    let has = |r: Role| items.iter().any(|i| i.role == r);
    for (role, colour, text) in [
        (Role::Obstacle, OBSTACLE, "obstacle"),
        (Role::Bar, BAR, "bar"),
        (Role::Surface, SURFACE, "surface"),
        (Role::Region, REGION, "region (goal)"),
    ] {
        if has(role) {
            lines.push(LegendLine {
                swatch: Some(colour.to_string()),
                text: text.to_string(),
            });
        }
    }
    lines.push(LegendLine {
        swatch: Some(ROBOT.to_string()),
        text: "robot at the start".to_string(),
    });
    if start.iter().any(|i| i.role == Role::Object) {
        lines.push(LegendLine {
            swatch: Some(OBJECT.to_string()),
            text: "object".to_string(),
        });
    }
    let title = format!("scene {}", scene.name);
    let lw = legend_width(&title, &lines);
    draw_legend(&mut svg, canvas.width(), MARGIN, &title, &lines);
    let height = canvas
        .height()
        .max(legend_height(lines.len()) + 2.0 * MARGIN);
    svg.document(canvas.width() + lw, height, &title)
}

/// ` θ=(0.42)`-style text of a co-parameter (empty for dimension 0).
pub fn theta_text(theta: &[f64]) -> String {
    if theta.is_empty() {
        String::new()
    } else {
        let parts: Vec<String> = theta.iter().map(|t| format!("{t:.2}")).collect();
        format!(" \u{3b8}=({})", parts.join(", "))
    }
}
