//! The scenes shipped with the crate: the files of the workspace's top-level `domains/`
//! folder, compiled into the binary so that loading by name works from anywhere. A 3-D
//! scene's `robot.urdf = "robots/NAME.urdf"` is robot `NAME` shipped with `robot3d`
//! (`domains/robots` links `crates/robot3d/robots`, so the same file loads from disk too).
//! A planar scene's `include = "planar-robots/NAME.toml"` is the robot file of that name in
//! `domains/planar-robots/`, compiled in too ([`shipped_robot_text`]).

/// (name, one-line description) of every shipped scene, in a stable order.
const SCENES: &[(&str, &str)] = &[
    (
        "simple-monkey",
        "The paper's Fig. 2: two bars, an obstacle beside bar 2, reach the goal above it",
    ),
    (
        "long-monkey-6",
        "A route of 7 short bars (6 hand-over-hand moves) with dead-end branches",
    ),
    (
        "long-monkey-9",
        "A route of 10 short bars (9 hand-over-hand moves) with dead-end branches",
    ),
    (
        "long-monkey-12",
        "A route of 13 short bars (12 hand-over-hand moves) with dead-end branches",
    ),
    (
        "lateral-monkey-1",
        "Eight long bars, light clutter: where to grasp each bar starts to matter",
    ),
    (
        "lateral-monkey-2",
        "Eight long bars, medium clutter: only parts of each bar lead on",
    ),
    (
        "lateral-monkey-3",
        "Eight long bars, heavy clutter: narrow windows decide where to grasp",
    ),
    (
        "tall-handoff",
        "Two translating grippers lift a long rod up a narrow shaft by regrasps and handoffs",
    ),
];

/// The shipped 3-D scenes (loaded by [`load_any_scene`](crate::load_any_scene)).
const SPATIAL_SCENES: &[(&str, &str)] = &[
    (
        "monkey-3d",
        "A floating 3-D monkey (URDF) swings along bars at different heights and depths, past dead ends",
    ),
    (
        "dual-arm-handoff",
        "Two 7-DoF arms on a torso pass a rod over a wall, from a table only the left reaches to one only the right reaches",
    ),
    (
        "arm-regrasp",
        "A 7-DoF arm must put a long box down and regrasp it at its end to slide it into a narrow shelf slot",
    ),
];

/// The shipped planar scenes as (name, one-line description): the ones
/// [`load_scene`](crate::load_scene) loads.
pub fn shipped_scenes() -> &'static [(&'static str, &'static str)] {
    SCENES
}

/// The shipped 3-D scenes as (name, one-line description), loaded by
/// [`load_any_scene`](crate::load_any_scene) like every shipped scene.
pub fn shipped_spatial_scenes() -> &'static [(&'static str, &'static str)] {
    SPATIAL_SCENES
}

/// The file text of shipped scene `name`.
pub fn shipped_scene_text(name: &str) -> Option<&'static str> {
    Some(match name {
        "simple-monkey" => include_str!("../scenes/simple-monkey.toml"),
        "long-monkey-6" => include_str!("../scenes/long-monkey-6.toml"),
        "long-monkey-9" => include_str!("../scenes/long-monkey-9.toml"),
        "long-monkey-12" => include_str!("../scenes/long-monkey-12.toml"),
        "lateral-monkey-1" => include_str!("../scenes/lateral-monkey-1.toml"),
        "lateral-monkey-2" => include_str!("../scenes/lateral-monkey-2.toml"),
        "lateral-monkey-3" => include_str!("../scenes/lateral-monkey-3.toml"),
        "tall-handoff" => include_str!("../scenes/tall-handoff.toml"),
        "monkey-3d" => include_str!("../scenes/monkey-3d.toml"),
        "dual-arm-handoff" => include_str!("../scenes/dual-arm-handoff.toml"),
        "arm-regrasp" => include_str!("../scenes/arm-regrasp.toml"),
        _ => return None,
    })
}

/// The robot files shipped with the scenes, by their path under `domains/` (what a shipped
/// scene's `include` names).
const ROBOT_FILES: &[(&str, &str)] = &[(
    "planar-robots/monkey.toml",
    include_str!("../scenes/planar-robots/monkey.toml"),
)];

/// The text of the shipped robot file at `path` (relative to `domains/`, e.g.
/// `planar-robots/monkey.toml`).
pub fn shipped_robot_text(path: &str) -> Option<&'static str> {
    ROBOT_FILES
        .iter()
        .find(|(p, _)| *p == path)
        .map(|(_, t)| *t)
}

/// The paths of the shipped robot files.
pub fn shipped_robot_files() -> Vec<&'static str> {
    ROBOT_FILES.iter().map(|(p, _)| *p).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_scene_has_text() {
        for (name, _) in shipped_scenes().iter().chain(shipped_spatial_scenes()) {
            assert!(shipped_scene_text(name).is_some(), "{name}");
        }
        assert!(shipped_scene_text("nope").is_none());
    }
}
