//! Solves a scene once and prints what happened:
//! `cargo run --release -p domains --example solve -- NAME|PATH [uniform|dijkstra|augmented] [SEED] [SECONDS]`.

use multimodal_planner::{
    MultiModalProblem, Planner, PlannerConfig, StrategyKind, ValidatorConfig, validate,
};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map_or("simple-monkey", String::as_str);
    let kind = match args.get(1).map(String::as_str) {
        Some("uniform") => StrategyKind::Uniform,
        Some("dijkstra") => StrategyKind::Dijkstra,
        _ => StrategyKind::Augmented,
    };
    let seed = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let secs = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(30.0);
    let scene = match domains::load_scene(name) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let config = PlannerConfig {
        time_limit_s: Some(secs),
        ..PlannerConfig::default()
    };
    let planner = match Planner::new(&scene, config.clone(), kind) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let report = planner.solve(seed);
    println!("{name} {kind} seed {seed}: solved {}", report.solved());
    println!("{:?}", report.stats);
    if let Some(f) = &report.failure {
        println!("failure: {f:?}");
    }
    if let Some(path) = &report.path {
        let names: Vec<String> = path
            .families()
            .iter()
            .map(|f| {
                scene
                    .graph()
                    .family(*f)
                    .map_or("?".into(), |x| x.name().to_string())
            })
            .collect();
        println!(
            "{} mode changes: {}",
            path.mode_changes(),
            names.join(" -> ")
        );
        println!(
            "validate: {:?}",
            validate(&scene, path, &ValidatorConfig::for_planner(&config))
        );
    }
}
