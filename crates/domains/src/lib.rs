//! Concrete multi-modal planning problems for leadplan: planar robots built from general
//! primitives, collision checking with parry2d, and the paper's scenes as TOML files.
//!
//! - [`kinematics`]: trees of bodies joined by revolute, prismatic, planar or fixed joints;
//!   forward kinematics and analytic Jacobians.
//! - [`shapes`]: the one shape type, [`Shape`], from the scene file to the pictures, and
//!   the parry2d form of its solids; [`collision`]: a grid broad phase and parry2d's
//!   narrow phase; [`contact`]: which pairs may touch in a family's modes (contact that
//!   is not collision) and the contact tolerance.
//! - [`families`]: the family primitives (a point on a segment, a point in a box), each a
//!   family constraint and a co-parameter map with analytic Jacobians.
//! - [`scene`]: the file format, the loader and its errors; [`Scene`] implements
//!   [`MultiModalProblem`](multimodal_planner::MultiModalProblem).
//! - [`draw`]: world-space item lists ([`DrawItem`], [`Role`]) for renderers.
//! - [`spatial`]: 3-D scenes ([`SpatialScene`]): a URDF robot of `robot3d` among parry3d
//!   obstacles, with 3-D bars and families, from the same scene format and loader;
//!   [`AnyScene`] is a loaded scene of either kind, one `MultiModalProblem`.
//!
//! No sampler or planner lives here: a scene supplies constraints, co-parameter maps,
//! validity and the transition graph, and the planner's generic projection does the rest.
//!
#![doc = include_str!("../README.md")]
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

mod any_scene;
pub mod collision;
pub mod contact;
pub mod draw;
pub mod families;
pub mod geometry;
pub mod kinematics;
mod problem;
pub mod scene;
pub mod shapes;
mod shipped;
pub mod spatial;

pub use any_scene::AnyScene;
pub use draw::{DrawItem, Role};
pub use problem::{EndEffector, FamilyKind, NamedSegment, Scene};
pub use scene::{
    PlannerSettings, RobotFiles, SceneError, load_any_scene, load_scene, load_scene_file,
    parse_any_scene, parse_any_scene_with, parse_scene, parse_scene_with, scene_table,
};
pub use shapes::Shape;
pub use shipped::{
    shipped_robot_files, shipped_robot_text, shipped_scene_text, shipped_scenes,
    shipped_spatial_scenes,
};
pub use spatial::SpatialScene;
