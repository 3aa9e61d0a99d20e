//! The three-view SVG of a 3-D plan: top (x right, y up), front (x right, z up) and side
//! (y right, z up) orthographic projections side by side at one common scale. Obstacles are
//! grey; the robot is drawn at the path's key frames in its segment's colour, faint between
//! transitions and solid, outlined, at every segment's first and last configuration (the
//! transitions), like the 2-D swept-volume pictures. Each shape's projection is exact for
//! spheres (a disc) and capsules (a stadium) and the convex hull of its corners (boxes) or
//! of 24 points on each rim (cylinders).

use super::{
    Marker, OBJECT_COLOUR, Placed, Plan3d, bar_radius, key_frames, object_shapes, obstacle_shapes,
    robot_shapes_at,
};
use crate::svg::{Style, Svg, escape, num, segment_colour};
use robot3d::{Frames, Geometry, Vec3};

/// At most this many key frames are drawn.
const MAX_FRAMES: usize = 48;
/// Pixels of the longest world extent in a panel.
const PANEL_PX: f64 = 250.0;
/// Margin around and between panels, pixels.
const MARGIN: f64 = 24.0;
/// Points on each rim of a cylinder.
const RIM_POINTS: usize = 24;

/// One orthographic view: the world axes drawn right and up, and its name.
#[derive(Debug, Clone, Copy)]
struct View {
    right: usize,
    up: usize,
    name: &'static str,
}

const VIEWS: [View; 3] = [
    View {
        right: 0,
        up: 1,
        name: "top (x, y)",
    },
    View {
        right: 0,
        up: 2,
        name: "front (x, z)",
    },
    View {
        right: 1,
        up: 2,
        name: "side (y, z)",
    },
];

/// The robot at one key frame.
struct Pose {
    shapes: Vec<Outline>,
    segment: usize,
    transition: bool,
}

/// The three-view SVG of `plan`.
pub fn render(plan: &Plan3d<'_>) -> String {
    let objects = object_shapes(plan);
    let obstacles: Vec<Outline> = obstacle_shapes(plan.obstacles)
        .iter()
        .map(Outline::of)
        .collect();
    let radius = bar_radius(plan);
    let markers: Vec<(Outline, &Marker)> = plan
        .markers
        .iter()
        .map(|m| (Outline::of(&m.placed(radius)), m))
        .collect();
    let poses = robot_poses(plan);
    let mut lower = [f64::INFINITY; 3];
    let mut upper = [f64::NEG_INFINITY; 3];
    let everything = obstacles
        .iter()
        .chain(markers.iter().map(|(p, _)| p))
        .chain(poses.iter().flat_map(|p| &p.shapes));
    for outline in everything {
        for p in &outline.points {
            for a in 0..3 {
                lower[a] = lower[a].min(p[a] - outline.reach);
                upper[a] = upper[a].max(p[a] + outline.reach);
            }
        }
    }
    if !lower.iter().chain(&upper).all(|v| v.is_finite()) {
        (lower, upper) = ([-1.0; 3], [1.0; 3]);
    }
    let extent = (0..3).map(|a| upper[a] - lower[a]).fold(1e-6, f64::max);
    // A little room around what is drawn.
    for a in 0..3 {
        lower[a] -= 0.04 * extent;
        upper[a] += 0.04 * extent;
    }
    let scale = PANEL_PX / extent;
    let mut svg = Svg::new();
    let mut x0 = MARGIN;
    let mut height: f64 = 0.0;
    for view in VIEWS {
        let w = (upper[view.right] - lower[view.right]) * scale;
        let h = (upper[view.up] - lower[view.up]) * scale;
        let top = MARGIN + 18.0;
        let to_px = |p: Vec3| {
            [
                x0 + (p[view.right] - lower[view.right]) * scale,
                top + h - (p[view.up] - lower[view.up]) * scale,
            ]
        };
        svg.text([x0, MARGIN + 8.0], 13.0, "fill=\"#333\"", view.name);
        svg.rect(x0, top, w, h, "fill=\"#ffffff\" stroke=\"#cccccc\"");
        let grey = Style::outlined("#9a9a9a", 1.0, "#6b6b6b", 0.6);
        for outline in &obstacles {
            draw(&mut svg, outline, &to_px, scale, &grey);
        }
        for (outline, marker) in &markers {
            let style = match marker {
                Marker::Region { .. } => {
                    Style::outlined(marker.colour(), 0.25, marker.colour(), 0.8)
                }
                Marker::Bar { .. } => Style::fill(marker.colour(), 1.0),
            };
            draw(&mut svg, outline, &to_px, scale, &style);
        }
        for pose in poses.iter().filter(|p| !p.transition) {
            let robot = Style::fill(segment_colour(pose.segment), 0.12);
            let object = Style::fill(OBJECT_COLOUR, 0.12);
            for (outline, &is_object) in pose.shapes.iter().zip(&objects) {
                let style = if is_object { &object } else { &robot };
                draw(&mut svg, outline, &to_px, scale, style);
            }
        }
        for pose in poses.iter().filter(|p| p.transition) {
            let robot = Style::outlined(segment_colour(pose.segment), 0.85, "#1a1a1a", 0.5);
            let object = Style::outlined(OBJECT_COLOUR, 0.85, "#1a1a1a", 0.5);
            for (outline, &is_object) in pose.shapes.iter().zip(&objects) {
                let style = if is_object { &object } else { &robot };
                draw(&mut svg, outline, &to_px, scale, style);
            }
        }
        x0 += w + MARGIN;
        height = height.max(top + h + MARGIN);
    }
    svg.document(x0, height, plan.title)
}

/// The robot at the key frames of the path (none for an empty path or configurations
/// that do not fit the robot).
fn robot_poses(plan: &Plan3d<'_>) -> Vec<Pose> {
    let mut frames = Frames::new(plan.robot);
    key_frames(plan.segments, MAX_FRAMES)
        .into_iter()
        .filter_map(|(s, k)| {
            let seg = &plan.segments[s];
            let shapes = robot_shapes_at(plan.robot, &mut frames, &seg.configurations[k]).ok()?;
            let shapes = shapes.iter().map(Outline::of).collect();
            Some(Pose {
                shapes,
                segment: s,
                transition: k == 0 || k + 1 == seg.configurations.len(),
            })
        })
        .collect()
}

/// A shape ready to be projected: its kind, the world points of its outline and how far it
/// reaches beyond them (computed once, projected in every view).
struct Outline {
    geometry: Geometry,
    points: Vec<Vec3>,
    reach: f64,
}

impl Outline {
    fn of(placed: &Placed) -> Self {
        Self {
            geometry: placed.geometry,
            points: outline_points(placed),
            reach: reach(placed),
        }
    }
}

/// How far a shape reaches beyond its outline points (the radius of round shapes).
fn reach(placed: &Placed) -> f64 {
    match placed.geometry {
        Geometry::Sphere { radius } | Geometry::Capsule { radius, .. } => radius,
        Geometry::Box { .. } | Geometry::Cylinder { .. } => 0.0,
    }
}

/// World points whose projection's hull (grown by [`reach`]) is the shape's projection:
/// a sphere's centre, a capsule's two cap centres, a box's corners, a cylinder's rims.
fn outline_points(placed: &Placed) -> Vec<Vec3> {
    let at = |p: Vec3| placed.pose.transform_point(p);
    match placed.geometry {
        Geometry::Sphere { .. } => vec![at([0.0; 3])],
        Geometry::Capsule { half_length, .. } => {
            vec![at([0.0, 0.0, -half_length]), at([0.0, 0.0, half_length])]
        }
        Geometry::Box { half_extents: h } => (0..8)
            .map(|i| {
                let sign = |bit: usize| if i & bit == 0 { -1.0 } else { 1.0 };
                at([sign(1) * h[0], sign(2) * h[1], sign(4) * h[2]])
            })
            .collect(),
        Geometry::Cylinder {
            radius,
            half_length,
        } => (0..2 * RIM_POINTS)
            .map(|i| {
                let a = std::f64::consts::TAU * (i % RIM_POINTS) as f64 / RIM_POINTS as f64;
                let z = if i < RIM_POINTS {
                    -half_length
                } else {
                    half_length
                };
                at([radius * a.cos(), radius * a.sin(), z])
            })
            .collect(),
    }
}

/// Draws the projection of `outline` through `to_px` with `style`.
fn draw(
    svg: &mut Svg,
    outline: &Outline,
    to_px: &dyn Fn(Vec3) -> [f64; 2],
    scale: f64,
    style: &Style,
) {
    let points: Vec<[f64; 2]> = outline.points.iter().map(|&p| to_px(p)).collect();
    let radius = outline.reach * scale;
    match outline.geometry {
        Geometry::Sphere { .. } => svg.circle(points[0], radius, &style.attrs()),
        Geometry::Capsule { .. } => {
            // A thick line with round caps is exactly the projected capsule.
            let mut a = format!(
                "stroke=\"{}\" stroke-width=\"{}\" stroke-linecap=\"round\"",
                escape(&style.fill),
                num(2.0 * radius)
            );
            if style.fill_opacity < 1.0 {
                a.push_str(&format!(" stroke-opacity=\"{}\"", num(style.fill_opacity)));
            }
            svg.line(points[0], points[1], &a);
        }
        Geometry::Box { .. } | Geometry::Cylinder { .. } => {
            svg.polygon(&convex_hull(points), &style.attrs());
        }
    }
}

/// The convex hull of `points`, counter-clockwise (Andrew's monotone chain); fewer than
/// three distinct points come back as they are.
fn convex_hull(mut points: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * points.len());
    for pass in 0..2 {
        let start = hull.len();
        let ordered: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(points.iter())
        } else {
            Box::new(points.iter().rev())
        };
        for &p in ordered {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan_file::SegmentRecord;
    use robot3d::{Obstacle, Transform};

    #[test]
    fn hulls_drop_inner_points() {
        let square = vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.5, 0.5],
            [1.0, 0.5],
        ];
        let hull = convex_hull(square);
        assert_eq!(hull.len(), 4, "{hull:?}");
        assert!(hull.contains(&[0.0, 0.0]) && hull.contains(&[1.0, 1.0]));
        assert_eq!(convex_hull(vec![[1.0, 1.0], [1.0, 1.0]]), vec![[1.0, 1.0]]);
    }

    #[test]
    fn a_box_projects_to_its_extents_in_each_view() {
        let b = Placed {
            geometry: Geometry::Box {
                half_extents: [1.0, 2.0, 3.0],
            },
            pose: Transform::IDENTITY,
        };
        let pts = outline_points(&b);
        for (axis, h) in [(0, 1.0), (1, 2.0), (2, 3.0)] {
            let max = pts
                .iter()
                .map(|p| p[axis])
                .fold(f64::NEG_INFINITY, f64::max);
            assert_eq!(max, h);
        }
    }

    #[test]
    fn the_picture_has_three_panels_the_obstacles_and_the_robot_at_every_transition() {
        let arm = robot3d::shipped::load("arm7").unwrap().unwrap();
        let table = Obstacle {
            name: "table".into(),
            pose: Transform::from_xyz_rpy([0.5, 0.0, 0.2], [0.0; 3]),
            geometry: Geometry::Box {
                half_extents: [0.3, 0.5, 0.02],
            },
        };
        let q = |a: f64| vec![a, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];
        let segments = vec![
            SegmentRecord {
                family: "A".into(),
                theta: vec![],
                configurations: (0..10).map(|i| q(0.1 * i as f64)).collect(),
            },
            SegmentRecord {
                family: "B".into(),
                theta: vec![],
                configurations: vec![q(0.9), q(1.2)],
            },
        ];
        let obstacles = [table];
        let markers = [Marker::Bar {
            from: [0.3, -0.4, 0.5],
            to: [0.3, 0.4, 0.5],
        }];
        let svg = render(&Plan3d {
            title: "arm <test>",
            robot: &arm,
            obstacles: &obstacles,
            markers: &markers,
            objects: &[],
            segments: &segments,
        });
        let doc = roxmltree::Document::parse(&svg).expect("well-formed SVG");
        let texts: Vec<_> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text())
            .collect();
        assert_eq!(texts, vec!["top (x, y)", "front (x, z)", "side (y, z)"]);
        assert!(svg.contains("<title>arm &lt;test&gt;</title>"));
        // The table in each view, and both segments' colours.
        let grey = doc
            .descendants()
            .filter(|n| n.attribute("fill") == Some("#9a9a9a"))
            .count();
        assert_eq!(grey, 3);
        assert!(svg.contains(segment_colour(0)) && svg.contains(segment_colour(1)));
        assert!(svg.contains(crate::view3d::BAR_COLOUR), "the bar is drawn");
        // Deterministic.
        assert_eq!(
            svg,
            render(&Plan3d {
                title: "arm <test>",
                robot: &arm,
                obstacles: &obstacles,
                markers: &markers,
                objects: &[],
                segments: &segments
            })
        );
    }

    #[test]
    fn objects_are_drawn_in_their_colour_where_each_configuration_puts_them() {
        let ball = robot3d::FreeBody {
            name: "ball".into(),
            shapes: vec![robot3d::CollisionShape {
                origin: Transform::IDENTITY,
                geometry: Geometry::Sphere { radius: 0.05 },
            }],
        };
        let arm = robot3d::shipped::load("arm7").unwrap().unwrap();
        let robot = arm.with_objects(&[ball]).unwrap();
        let q = |x: f64| {
            let mut q = vec![0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];
            q.extend([x, x - 0.6, 0.5 + x, 1.0, 0.0, 0.0, 0.0]);
            q
        };
        let segments = vec![SegmentRecord {
            family: "A".into(),
            theta: vec![],
            configurations: vec![q(0.2), q(0.6)],
        }];
        let link = robot.link_index("ball").unwrap();
        let plan = |objects: &[usize]| {
            render(&Plan3d {
                title: "ball",
                robot: &robot,
                obstacles: &[],
                markers: &[],
                objects,
                segments: &segments,
            })
        };
        let svg = plan(&[link]);
        let doc = roxmltree::Document::parse(&svg).expect("well-formed SVG");
        // The ball in each of the three views at both configurations, at two places.
        let balls: Vec<_> = doc
            .descendants()
            .filter(|n| n.attribute("fill") == Some(crate::view3d::OBJECT_COLOUR))
            .collect();
        assert_eq!(balls.len(), 6);
        let mut drawn: Vec<String> = balls
            .iter()
            .map(|n| format!("{:?}", n.attributes().collect::<Vec<_>>()))
            .collect();
        drawn.sort();
        drawn.dedup();
        assert_eq!(drawn.len(), 6, "the ball moves with the configuration");
        assert!(!plan(&[]).contains(crate::view3d::OBJECT_COLOUR));
    }
}
