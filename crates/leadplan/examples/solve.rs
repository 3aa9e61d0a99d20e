//! Solves a scene once through the library door and prints what happened:
//! `cargo run --release -p leadplan --example solve -- NAME|PATH [uniform|dijkstra|augmented] [SEED] [SECONDS]`.

use leadplan::{Error, Setup, StrategyKind, ValidatorConfig};

fn main() -> Result<(), Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map_or("simple-monkey", String::as_str);
    let strategy = match args.get(1) {
        Some(s) => s.parse::<StrategyKind>().map_err(|e| Error::Usage {
            message: e.to_string(),
            fix: "name one of uniform, dijkstra, augmented".to_string(),
        })?,
        None => StrategyKind::Augmented,
    };
    let seed = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let seconds = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(30.0);

    let mut setup = Setup::new(name)?;
    setup.set_strategy(strategy);
    setup.set_time_limit(seconds)?;
    let solution = setup.solve(seed)?;
    println!(
        "{name} {strategy} seed {seed}: solved {}",
        solution.solved()
    );
    println!("{:?}", solution.report.stats);
    if let Some(f) = solution.report.failure() {
        println!("failure: {f}");
    }
    if let Some(segments) = &solution.plan.path {
        let families: Vec<&str> = segments.iter().map(|s| s.family.as_str()).collect();
        println!(
            "{} mode changes: {}",
            families.len().saturating_sub(1),
            families.join(" -> ")
        );
        let verdict = setup.validate(&solution.plan, &ValidatorConfig::default())?;
        println!("validate: {:?}", verdict.map(|_| "valid"));
    }
    Ok(())
}
