//! Scene files: the TOML format ([`format`](mod@format)), the loader that checks and builds a
//! [`Scene`](crate::Scene) from one (`build`), the ranges it checks every number and count
//! against ([`limits`]), the edge rules (`rules`) and the errors ([`SceneError`]).

mod build;
mod error;
pub mod format;
pub mod limits;
pub(crate) mod rules;
pub mod spatial_format;

pub use build::{
    RobotFiles, load_any_scene, load_scene, load_scene_file, parse_any_scene, parse_any_scene_with,
    parse_scene,
};
pub use error::{SceneError, line_column};
pub use rules::EDGE_RULES;
