//! Planner settings files (`--config FILE`): the fields of [`PlannerConfig`] as TOML, every
//! field optional, unknown keys rejected, layered onto the scene's `[planner]` settings
//! ([`domains::scene::planner`], the one reader of both), each error located by line and
//! column.
//!
//! [`PlannerConfig`]: multimodal_planner::PlannerConfig

use crate::error::Error;
use domains::PlannerSettings;
use domains::scene::Place;
use std::path::Path;

/// Reads the planner settings file at `path` and layers it onto `base` (the scene's
/// settings): a key of the file replaces that key only, a nested table merges key by key.
///
/// # Errors
/// [`Error::Read`], or [`Error::Malformed`] located at the key or value at fault.
pub fn read(path: &Path, base: &PlannerSettings) -> Result<PlannerSettings, Error> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Error::read("planner config", path, &e))?;
    base.layered(&text, Place::Document)
        .map_err(|e| Error::Malformed {
            what: "planner config",
            location: match e.at {
                Some((line, column)) => format!("{}:{line}:{column}", path.display()),
                None => format!("{} (over the scene's [planner] settings)", path.display()),
            },
            message: e.message,
            fix: "use the field names of PlannerConfig (see crates/multimodal-planner) with \
                  values it accepts, e.g. `goal_bias = 0.1` or `[weights]` `cells_per_dim = 10`"
                .to_string(),
        })
}
