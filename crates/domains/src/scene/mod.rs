//! Scene files: the TOML format ([`format`](mod@format)), its numbers and named constants
//! ([`constants`], with the expression grammar of `expr`), robot files included by a scene
//! (`include`, [`scene_table`]), the loader that checks and builds a
//! [`Scene`](crate::Scene) from one (`build`), the ranges it checks every number and count
//! against ([`limits`]), the edge rules (`rules`), the errors ([`SceneError`]) and the
//! optional `[planner]` table of planner settings and how settings layer ([`planner`]).

mod build;
pub mod constants;
mod error;
pub(crate) mod expr;
pub mod format;
mod include;
pub mod limits;
pub mod planner;
pub(crate) mod rules;
pub mod spatial_format;

pub use build::{
    RobotFiles, load_any_scene, load_scene, load_scene_file, parse_any_scene, parse_any_scene_with,
    parse_scene, parse_scene_with,
};
pub use error::{SceneError, line_column};
pub use include::scene_table;
pub use planner::{Place, PlannerSettings, SettingsError};
pub use rules::EDGE_RULES;
