//! Scene files: the TOML format ([`format`](mod@format)), the loader that checks and builds a
//! [`Scene`](crate::Scene) from one (`build`), the edge rules (`rules`) and the errors
//! ([`SceneError`]).

mod build;
mod error;
pub mod format;
mod rules;

pub use build::{load_scene, load_scene_file, parse_scene};
pub use error::{SceneError, line_column};
pub use rules::EDGE_RULES;
