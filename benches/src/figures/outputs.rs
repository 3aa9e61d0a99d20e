//! The files made from a finished set of trials: `summary.md`, the figures whose scenes
//! were run, `ompl.log` and `ompl/<scene>.log`. One code path for an unsharded run
//! ([`run_figures`](super::run_figures)) and for `merge` of the shards of a sharded one, so
//! both write the same files from the same rows.

use super::trial::TrialRecord;
use super::{FiguresError, ompl_log, summary, svg};
use crate::machine;
use crate::scenes::{Figure, Scene};
use multimodal_planner::{LeafPlannerKind, StrategyKind};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Writes `text` to `path` and lists it in `files`.
///
/// # Errors
/// [`FiguresError::Write`].
pub fn write(path: PathBuf, text: &str, files: &mut Vec<PathBuf>) -> Result<(), FiguresError> {
    std::fs::write(&path, text).map_err(|source| FiguresError::Write {
        path: path.clone(),
        source,
    })?;
    files.push(path);
    Ok(())
}

/// Writes the summary, the figures and the OMPL logs of `records` (the trials of `scenes` x
/// `planners` run with `leaf_planner` and `info.time_limit_s`) into `out_dir` (whose
/// `ompl/` folder exists), listing each file in `files`.
///
/// # Errors
/// [`FiguresError::Write`].
pub fn write_reports(
    out_dir: &Path,
    records: &[TrialRecord],
    scenes: &[Scene],
    planners: &[StrategyKind],
    leaf_planner: LeafPlannerKind,
    info: &summary::RunInfo,
    files: &mut Vec<PathBuf>,
) -> Result<(), FiguresError> {
    let names: Vec<String> = scenes.iter().map(|s| s.name.clone()).collect();
    let mins: HashMap<String, Option<usize>> = scenes
        .iter()
        .map(|s| (s.name.clone(), s.min_transitions))
        .collect();
    let md = summary::render(
        records,
        &names,
        planners,
        &|s| mins.get(s).copied().flatten(),
        info,
    );
    write(out_dir.join("summary.md"), &md, files)?;

    for fig in Figure::ALL {
        let in_run: Vec<&str> = fig
            .scenes()
            .iter()
            .copied()
            .filter(|s| names.iter().any(|n| n == s))
            .collect();
        if in_run.is_empty() {
            continue;
        }
        let svg = svg::render(fig.title(), &in_run, records, planners);
        write(out_dir.join(format!("{}.svg", fig.stem())), &svg, files)?;
    }

    let host = machine::hostname();
    let cpu = machine::describe();
    let setup = format!(
        "leadplan figure protocol: scenes {}; planners {}; each scene's planner settings (PlannerConfig::default() under its [planner] table) with time_limit_s = {}, leaf_planner = {}; seeds = seed_for(scene, trial)",
        names.join(","),
        planners
            .iter()
            .map(|p| p.name())
            .collect::<Vec<_>>()
            .join(","),
        info.time_limit_s,
        leaf_planner
    );
    let base = ompl_log::Experiment {
        name: "leadplan-figures",
        host: &host,
        date: &info.date,
        cpu: &cpu,
        setup: &setup,
        time_limit_s: info.time_limit_s,
        runs: info.trials,
    };
    let all_planners = ompl_log::planners_of(records, &names, planners, None);
    write(
        out_dir.join("ompl.log"),
        &ompl_log::render(&base, &all_planners),
        files,
    )?;
    for scene in &names {
        let ps = ompl_log::planners_of(records, &names, planners, Some(scene));
        let e = ompl_log::Experiment {
            name: scene,
            ..base.clone()
        };
        write(
            out_dir.join("ompl").join(format!("{scene}.log")),
            &ompl_log::render(&e, &ps),
            files,
        )?;
    }
    Ok(())
}
