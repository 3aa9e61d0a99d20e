//! The 3-D plan page: one self-contained HTML file (no network) with an orbit view of the
//! scene drawn by the vendored three.js (`vendor/three`, imported from the page's own text
//! through a `blob:` URL), the robot moving along the path with play/pause and a slider,
//! and the three-view SVG beneath (the whole picture where a browser has no WebGL). The
//! plan is embedded as JSON: the robot's shapes once, then per frame the segment and every
//! shape's world pose as a row-major 3 x 4 matrix with five decimals.

use super::{
    Marker, OBJECT_COLOUR, Placed, Plan3d, bar_radius, key_frames, object_shapes, obstacle_shapes,
    robot_shapes_at, three_view,
};
use crate::html::{FRAME_MS, MAX_FRAMES, page_start, script_safe};
use crate::svg::scene::theta_text;
use crate::svg::{escape, segment_colour};
use robot3d::{Frames, Geometry};
use serde::Serialize;

/// The vendored three.js (r170, MIT; see `vendor/three/README.md`).
const THREE_JS: &str = include_str!("../../vendor/three/three.module.min.js");
/// The viewer script.
const VIEWER_JS: &str = include_str!("viewer.js");

/// A shape as the viewer builds it: kind and dimensions (half extents; radius; radius and
/// half length).
#[derive(Debug, Serialize)]
struct ShapeData {
    k: &'static str,
    d: Vec<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    m: Option<[f64; 12]>,
    /// Colour and opacity (markers; a robot shape with a colour is an object's, which
    /// keeps it in every frame).
    #[serde(skip_serializing_if = "Option::is_none")]
    c: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    o: Option<f64>,
}

/// One animation frame.
#[derive(Debug, Serialize)]
struct FrameData {
    /// The segment (its colour).
    s: usize,
    /// Whether this is a transition configuration (a segment's first or last): drawn as a
    /// faint mark that stays.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    t: bool,
    label: String,
    /// Every robot shape's pose.
    m: Vec<[f64; 12]>,
}

/// Everything the viewer reads.
#[derive(Debug, Serialize)]
struct PageData {
    robot: Vec<ShapeData>,
    obstacles: Vec<ShapeData>,
    markers: Vec<ShapeData>,
    frames: Vec<FrameData>,
    colours: Vec<&'static str>,
    bounds: [[f64; 3]; 2],
    frame_ms: u32,
}

/// The page of `plan`.
pub fn render(plan: &Plan3d<'_>) -> String {
    let data = page_data(plan);
    let json = serde_json::to_string(&data).unwrap_or_else(|_| "{}".to_string());
    let start = page_start(
        plan.title,
        "#view { width: 800px; height: 520px; border: 1px solid #ccc; }\n",
    );
    let svg = three_view::render(plan);
    let legend = legend(plan);
    format!(
        r#"{start}{legend}<div id="view"></div>
<h2 style="font-size: 14px">Three views</h2>
{svg}<script type="application/json" id="plan-data">{data}</script>
<script type="text/plain" id="three-src">{three}</script>
<script type="module">
{viewer}</script>
</body>
</html>
"#,
        data = script_safe(&json),
        three = THREE_JS,
        viewer = VIEWER_JS,
    )
}

/// The legend: one line per segment, its colour and its mode (family and co-parameter).
fn legend(plan: &Plan3d<'_>) -> String {
    let mut o = String::from("<ol id=\"legend\" style=\"font-size: 13px; columns: 2\">\n");
    for (s, seg) in plan.segments.iter().enumerate() {
        o.push_str(&format!(
            "<li><span style=\"display: inline-block; width: 12px; height: 12px; background: {}\"></span> {}{}</li>\n",
            segment_colour(s),
            escape(&seg.family),
            escape(&theta_text(&seg.theta))
        ));
    }
    o.push_str("</ol>\n");
    o
}

/// The viewer's data: shapes, frames, colours and the bounds of everything drawn.
fn page_data(plan: &Plan3d<'_>) -> PageData {
    let mut frames_ws = Frames::new(plan.robot);
    let mut bounds = [[f64::INFINITY; 3], [f64::NEG_INFINITY; 3]];
    let mut grow = |placed: &[Placed]| {
        for p in placed {
            let t = p.pose.translation;
            let r = p.geometry.bounding_radius();
            for a in 0..3 {
                bounds[0][a] = bounds[0][a].min(t[a] - r);
                bounds[1][a] = bounds[1][a].max(t[a] + r);
            }
        }
    };
    let obstacles = obstacle_shapes(plan.obstacles);
    grow(&obstacles);
    let radius = bar_radius(plan);
    let markers: Vec<ShapeData> = plan
        .markers
        .iter()
        .map(|marker| {
            let placed = marker.placed(radius);
            grow(std::slice::from_ref(&placed));
            let opacity = match marker {
                Marker::Region { .. } => 0.3,
                Marker::Bar { .. } => 1.0,
            };
            ShapeData {
                c: Some(marker.colour()),
                o: Some(opacity),
                ..shape_data(&placed.geometry, Some(matrix(&placed)))
            }
        })
        .collect();
    let mut frames = Vec::new();
    for (s, k) in key_frames(plan.segments, MAX_FRAMES) {
        let seg = &plan.segments[s];
        let Ok(shapes) = robot_shapes_at(plan.robot, &mut frames_ws, &seg.configurations[k]) else {
            continue;
        };
        grow(&shapes);
        frames.push(FrameData {
            s,
            t: k == 0 || k + 1 == seg.configurations.len(),
            label: format!(
                "segment {}/{}: {}{} \u{b7} configuration {}/{}",
                s + 1,
                plan.segments.len(),
                seg.family,
                theta_text(&seg.theta),
                k + 1,
                seg.configurations.len()
            ),
            m: shapes.iter().map(matrix).collect(),
        });
    }
    if !bounds.iter().flatten().all(|v| v.is_finite()) {
        bounds = [[-1.0; 3], [1.0; 3]];
    }
    let robot_shapes = plan
        .robot
        .links()
        .iter()
        .flat_map(|l| &l.collision)
        .zip(object_shapes(plan))
        .map(|(s, is_object)| ShapeData {
            c: is_object.then_some(OBJECT_COLOUR),
            ..shape_data(&s.geometry, None)
        })
        .collect();
    PageData {
        robot: robot_shapes,
        obstacles: obstacles
            .iter()
            .map(|p| shape_data(&p.geometry, Some(matrix(p))))
            .collect(),
        markers,
        frames,
        colours: (0..plan.segments.len().max(1))
            .map(segment_colour)
            .collect(),
        bounds,
        frame_ms: FRAME_MS,
    }
}

/// A shape's kind and dimensions for the viewer.
fn shape_data(g: &Geometry, m: Option<[f64; 12]>) -> ShapeData {
    ShapeData {
        k: g.kind_name(),
        d: g.dimensions(),
        m,
        c: None,
        o: None,
    }
}

/// The pose of `p` as a row-major 3 x 4 matrix, five decimals.
fn matrix(p: &Placed) -> [f64; 12] {
    let r = &p.pose.rotation.0;
    let t = p.pose.translation;
    let round = |x: f64| (x * 1e5).round() / 1e5;
    let mut m = [0.0; 12];
    for i in 0..3 {
        for j in 0..3 {
            m[4 * i + j] = round(r[i][j]);
        }
        m[4 * i + 3] = round(t[i]);
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan_file::SegmentRecord;

    #[test]
    fn the_page_embeds_three_js_the_frames_and_the_three_views() {
        let arm = robot3d::shipped::load("arm7").unwrap().unwrap();
        let q = |a: f64| vec![a, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];
        let segments = vec![SegmentRecord {
            family: "Reach".into(),
            theta: vec![0.5],
            configurations: (0..5).map(|i| q(0.2 * f64::from(i))).collect(),
        }];
        let page = render(&Plan3d {
            title: "arm",
            robot: &arm,
            obstacles: &[],
            markers: &[],
            objects: &[],
            segments: &segments,
        });
        assert!(page.contains("Copyright 2010-2024 Three.js Authors"));
        // Embedded as it is: nothing in it may end its script element early.
        for text in [THREE_JS, VIEWER_JS] {
            assert!(!text.to_ascii_lowercase().contains("</script"));
        }
        assert!(page.contains("top (x, y)"));
        let start = page.find("id=\"plan-data\">").unwrap() + "id=\"plan-data\">".len();
        let end = start + page[start..].find("</script>").unwrap();
        let data: serde_json::Value = serde_json::from_str(&page[start..end]).unwrap();
        let shapes: usize = arm.links().iter().map(|l| l.collision.len()).sum();
        assert_eq!(data["robot"].as_array().unwrap().len(), shapes);
        let frames = data["frames"].as_array().unwrap();
        assert_eq!(frames.len(), 5);
        assert_eq!(frames[0]["m"].as_array().unwrap().len(), shapes);
        let label = frames[4]["label"].as_str().unwrap();
        assert!(label.starts_with("segment 1/1: Reach") && label.ends_with("configuration 5/5"));
    }
}
