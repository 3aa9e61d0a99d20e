//! `toy-lines`: the harness's fast stand-in scene for tests and smoke runs, the
//! multimodal-planner's own toy problem ([`multimodal_planner::toy::Lines`]; not one of the
//! paper's scenes).

/// The name the harness knows the toy scene by (the toy problem's own name).
pub const TOY_SCENE: &str = "toy-lines";

/// The toy problem (wall on, no extra obstacle).
pub type ToyLines = multimodal_planner::toy::Lines;

#[cfg(test)]
mod tests {
    use super::*;
    use multimodal_planner::{Planner, PlannerConfig, StrategyKind};

    #[test]
    fn builds_and_solves() {
        let p = ToyLines::new();
        let planner = Planner::new(&p, PlannerConfig::default(), StrategyKind::Augmented)
            .expect("well-formed");
        assert!(planner.solve(1).solved());
    }
}
