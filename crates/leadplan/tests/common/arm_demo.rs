//! The shipped 7-DoF arm turning at the shoulder over a table with a post, then lowering its
//! forearm: a 3-D path of two segments, drawn by the picture example
//! (`examples/arm_page.rs`) and loaded in a real browser by `tests/browser.rs`.

use leadplan::plan_file::SegmentRecord;
use leadplan::view3d::Plan3d;
use robot3d::{Geometry, Obstacle, Robot, Transform};

/// The arm, its obstacles and its path.
pub struct ArmDemo {
    arm: Robot,
    obstacles: Vec<Obstacle>,
    segments: Vec<SegmentRecord>,
}

impl ArmDemo {
    /// The demo (the arm is a shipped robot, so this cannot fail but for a broken build).
    pub fn new() -> Self {
        let arm = robot3d::shipped::load("arm7")
            .expect("arm7 is shipped")
            .expect("arm7 loads");
        let obstacle = |name: &str, xyz, geometry| Obstacle {
            name: name.into(),
            pose: Transform::from_xyz_rpy(xyz, [0.0; 3]),
            geometry,
        };
        let obstacles = vec![
            obstacle(
                "table",
                [0.55, 0.0, 0.2],
                Geometry::Box {
                    half_extents: [0.3, 0.6, 0.02],
                },
            ),
            obstacle(
                "post",
                [0.55, 0.45, 0.45],
                Geometry::Cylinder {
                    radius: 0.04,
                    half_length: 0.25,
                },
            ),
        ];
        let q = |turn: f64, elbow: f64| vec![turn, -0.3, 0.0, elbow, 0.0, 1.9, 0.785];
        let segment = |family: &str, configurations: Vec<Vec<f64>>| SegmentRecord {
            family: family.into(),
            theta: vec![],
            configurations,
        };
        let segments = vec![
            segment(
                "Turn",
                (0..=40)
                    .map(|i| q(-0.9 + 0.045 * f64::from(i), -2.2))
                    .collect(),
            ),
            segment(
                "Lower",
                (0..=30)
                    .map(|i| q(0.9, -2.2 + 0.02 * f64::from(i)))
                    .collect(),
            ),
        ];
        Self {
            arm,
            obstacles,
            segments,
        }
    }

    /// The demo as a plan to draw.
    pub fn plan(&self) -> Plan3d<'_> {
        Plan3d {
            title: "arm7 over a table",
            robot: &self.arm,
            obstacles: &self.obstacles,
            markers: &[],
            objects: &[],
            segments: &self.segments,
        }
    }
}
