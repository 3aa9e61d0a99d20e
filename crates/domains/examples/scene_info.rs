//! Prints what a scene file holds: `cargo run -p domains --example scene_info -- NAME|PATH`.

use multimodal_planner::MultiModalProblem;

fn main() {
    let names: Vec<String> = std::env::args().skip(1).collect();
    let names = if names.is_empty() {
        domains::shipped_scenes()
            .iter()
            .map(|s| s.0.to_string())
            .collect()
    } else {
        names
    };
    for name in names {
        match domains::load_scene(&name) {
            Ok(s) => {
                println!(
                    "{}: {} DOF, {} families, {} edges, {} obstacles, min transitions {}",
                    s.name(),
                    s.dof(),
                    s.graph().family_count(),
                    s.graph().edge_count(),
                    s.obstacles().len(),
                    s.min_transitions()
                );
                println!("  start mode {:?}", s.start_mode());
            }
            Err(e) => println!("{e}"),
        }
    }
}
