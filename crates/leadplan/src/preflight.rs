//! The preflight warnings of a loaded scene ([`Setup::preflight`](crate::Setup::preflight)):
//! the planner's seeded probes ([`multimodal_planner::preflight_warnings`]: family edges
//! with no transition, a goal box with no valid configuration) and the domain's own (a
//! start, planar or 3-D, closer than the contact tolerance to an obstacle it may not
//! touch), as
//! text for `leadplan solve` and `leadplan info`.

use crate::scene::LoadedScene;
use domains::AnyScene;
use multimodal_planner::{
    MultiModalProblem, PlannerConfig, PreflightWarning, ProbeConfig, ProblemError,
    preflight_warnings,
};
use std::fmt::Write as _;

/// Every preflight warning of `loaded` under `config`: the planner's (edges, goal box,
/// probed as `probe` says), then the start's contacts.
///
/// # Errors
/// [`ProblemError::Projection`] when `config`'s projection settings are unusable.
pub fn warnings(
    loaded: &LoadedScene,
    config: &PlannerConfig,
    probe: &ProbeConfig,
) -> Result<Vec<PreflightWarning>, ProblemError> {
    let scene = &loaded.scene;
    let mut out = preflight_warnings(scene, config, probe)?;
    let start = scene.task().start.clone();
    let (near, tolerance) = match scene {
        AnyScene::Planar(s) => (
            s.near_misses(&start.configuration, start.mode.family),
            s.contact_tolerance(),
        ),
        AnyScene::Spatial(s) => (
            s.near_misses(&start.configuration, start.mode.family),
            s.contact_tolerance(),
        ),
    };
    let family = scene
        .graph()
        .family(start.mode.family)
        .map_or_else(|_| "?".to_owned(), |f| f.name().to_owned());
    out.extend(near.into_iter().map(|(body, obstacle, distance)| {
        PreflightWarning::StartTouching {
            family: family.clone(),
            body,
            obstacle,
            distance,
            tolerance,
        }
    }));
    Ok(out)
}

/// The warnings as the commands print them: `warning: ...` and `  fix: ...` per warning.
pub fn text(warnings: &[PreflightWarning]) -> String {
    let mut out = String::new();
    for w in warnings {
        let _ = writeln!(out, "warning: {w}\n  fix: {}", w.fix());
    }
    out
}
