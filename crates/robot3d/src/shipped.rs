//! The robots shipped with the project: URDF files in `crates/robot3d/robots/`, written for
//! leadplan with primitive collision geometry, compiled into the crate so they load from
//! anywhere by name.

use crate::robot::Robot;
use crate::urdf::UrdfError;

/// (name, URDF text, (link, link) pairs whose self-collision is disabled).
type Entry = (
    &'static str,
    &'static str,
    &'static [(&'static str, &'static str)],
);

const ROBOTS: &[Entry] = &[
    ("arm7", include_str!("../robots/arm7.urdf"), &[]),
    ("dual-arm", include_str!("../robots/dual-arm.urdf"), &[]),
    ("monkey3d", include_str!("../robots/monkey3d.urdf"), &[]),
];

/// The names of the shipped robots.
pub fn names() -> impl Iterator<Item = &'static str> {
    ROBOTS.iter().map(|(name, _, _)| *name)
}

/// The URDF text of shipped robot `name`.
pub fn urdf(name: &str) -> Option<&'static str> {
    ROBOTS.iter().find(|e| e.0 == name).map(|e| e.1)
}

/// The link pairs a scene should disable for shipped robot `name` (pairs that touch by
/// construction, as an SRDF lists them), beyond the adjacent bodies the collider skips.
pub fn disabled_pairs(name: &str) -> &'static [(&'static str, &'static str)] {
    ROBOTS.iter().find(|e| e.0 == name).map_or(&[], |e| e.2)
}

/// Loads shipped robot `name` (`None` for an unknown name).
pub fn load(name: &str) -> Option<Result<Robot, UrdfError>> {
    urdf(name).map(|text| Robot::from_urdf_str(text, format!("robots/{name}.urdf")))
}
