//! Draws the shipped 7-DoF arm swinging over a table as the 3-D plan page and its three-view
//! SVG: `cargo run --release -p leadplan --example arm_page -- arm.html arm.svg`.
//! A path of your own robot is drawn the same way: a `robot3d::Robot`, its obstacles and
//! the path as plan-file segments in a `leadplan::view3d::Plan3d` (see `tests/common/
//! arm_demo.rs`, which this example shares with the browser tests).

#[path = "../tests/common/arm_demo.rs"]
mod arm_demo;

use leadplan::view3d::{page, three_view};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let (Some(html), Some(svg)) = (args.next(), args.next()) else {
        return Err("usage: arm_page OUT.html OUT.svg".into());
    };
    let demo = arm_demo::ArmDemo::new();
    std::fs::write(&html, page::render(&demo.plan()))?;
    std::fs::write(&svg, three_view::render(&demo.plan()))?;
    println!("wrote {html} and {svg}");
    Ok(())
}
