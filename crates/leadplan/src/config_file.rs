//! Planner settings files: the fields of [`PlannerConfig`] as TOML, every field optional,
//! unknown keys rejected, each error located by line and column.

use crate::error::Error;
use multimodal_planner::PlannerConfig;
use std::path::Path;

/// Reads planner settings from a TOML file (every field optional; unknown keys rejected).
pub fn read(path: &Path) -> Result<PlannerConfig, Error> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Error::read("planner config", path, &e))?;
    let config: PlannerConfig = toml::from_str(&text).map_err(|e| {
        let location = match e.span() {
            Some(span) => {
                let (line, column) = domains::scene::line_column(&text, span.start);
                format!("{}:{line}:{column}", path.display())
            }
            None => path.display().to_string(),
        };
        Error::Malformed {
            what: "planner config",
            location,
            message: e.message().trim().to_string(),
            fix: "use the field names of PlannerConfig (see crates/multimodal-planner), e.g. \
                  `goal_bias = 0.1` or `[weights]` `cells_per_dim = 10`"
                .to_string(),
        }
    })?;
    config.validate().map_err(|e| Error::Malformed {
        what: "planner config",
        location: path.display().to_string(),
        message: e.to_string(),
        fix: "change the value named above".to_string(),
    })?;
    Ok(config)
}
