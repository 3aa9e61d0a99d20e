//! Draws the shipped 7-DoF arm swinging over a table as the 3-D plan page and its three-view
//! SVG: `cargo run --release -p leadplan --example arm_page -- arm.html arm.svg`.
//! A path of your own robot is drawn the same way: a `robot3d::Robot`, its obstacles and
//! the path as plan-file segments in a `leadplan::view3d::Plan3d`.

use leadplan::plan_file::SegmentRecord;
use leadplan::view3d::{Plan3d, page, three_view};
use robot3d::{Geometry, Obstacle, Transform};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let (Some(html), Some(svg)) = (args.next(), args.next()) else {
        return Err("usage: arm_page OUT.html OUT.svg".into());
    };
    let arm = robot3d::shipped::load("arm7").ok_or("arm7 is shipped")??;
    let table = Obstacle {
        name: "table".into(),
        pose: Transform::from_xyz_rpy([0.55, 0.0, 0.2], [0.0; 3]),
        geometry: Geometry::Box {
            half_extents: [0.3, 0.6, 0.02],
        },
    };
    let post = Obstacle {
        name: "post".into(),
        pose: Transform::from_xyz_rpy([0.55, 0.45, 0.45], [0.0; 3]),
        geometry: Geometry::Cylinder {
            radius: 0.04,
            half_length: 0.25,
        },
    };
    // Two segments: the arm turns at the shoulder, then lowers its forearm.
    let ready = |turn: f64, elbow: f64| vec![turn, -0.3, 0.0, elbow, 0.0, 1.9, 0.785];
    let turn: Vec<Vec<f64>> = (0..=40)
        .map(|i| ready(-0.9 + 0.045 * f64::from(i), -2.2))
        .collect();
    let lower: Vec<Vec<f64>> = (0..=30)
        .map(|i| ready(0.9, -2.2 + 0.02 * f64::from(i)))
        .collect();
    let segments = vec![
        SegmentRecord {
            family: "Turn".into(),
            theta: vec![],
            configurations: turn,
        },
        SegmentRecord {
            family: "Lower".into(),
            theta: vec![0.5],
            configurations: lower,
        },
    ];
    let obstacles = [table, post];
    let plan = Plan3d {
        title: "arm7 over a table",
        robot: &arm,
        obstacles: &obstacles,
        markers: &[],
        segments: &segments,
    };
    std::fs::write(&html, page::render(&plan))?;
    std::fs::write(&svg, three_view::render(&plan))?;
    println!("wrote {html} and {svg}");
    Ok(())
}
