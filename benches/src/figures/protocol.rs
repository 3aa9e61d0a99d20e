//! The figure protocol: every selected scene x planner x trial, run in parallel on a
//! rayon pool of `jobs` threads (each trial single-threaded and seeded by
//! [`seed_for`](super::trial::seed_for)), with each finished trial sent to the main thread,
//! appended to `trials.csv` and flushed at once. Trials already in `trials.csv` are
//! skipped, so a rerun with the same output directory resumes. A sharded run
//! (`--shard I/N`) runs the triples its [`Shard`] owns and no other.

use super::FiguresError;
use super::csv::{TrialWriter, contains, read_existing};
use super::settings::RunSettings;
use super::shard::Shard;
use super::trial::{TrialRecord, TrialSpec, run_trial, seed_for};
use crate::scenes::{Scene, SharedProblem};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use multimodal_planner::{LeafPlannerKind, PlannerConfig, StrategyKind};
use rayon::prelude::*;
use std::io::IsTerminal;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Instant;

/// One pending trial: which scene (index into the loaded scenes) and what to run.
struct Job {
    scene: usize,
    planner: StrategyKind,
    trial: u32,
    seed: u64,
}

/// The (scene index, planner, trial) triples of `scenes` x `planners` x `0..trials` that
/// `shard` owns (all of them when `None`), in run order: by trial index, then scene, then
/// planner, so a partial run covers every (scene, planner) evenly.
pub fn triples<'a, S: AsRef<str>>(
    scenes: &'a [S],
    planners: &'a [StrategyKind],
    trials: u32,
    shard: Option<Shard>,
) -> impl Iterator<Item = (usize, StrategyKind, u32)> + 'a {
    (0..trials)
        .flat_map(move |trial| {
            scenes
                .iter()
                .enumerate()
                .flat_map(move |(i, _)| planners.iter().map(move |&planner| (i, planner, trial)))
        })
        .filter(move |&(i, planner, trial)| {
            shard.is_none_or(|s| s.owns(scenes[i].as_ref(), planner, trial))
        })
}

/// The triples of [`triples`] not yet in `done`, as jobs.
fn pending(
    names: &[&str],
    planners: &[StrategyKind],
    trials: u32,
    shard: Option<Shard>,
    done: &[TrialRecord],
) -> Vec<Job> {
    triples(names, planners, trials, shard)
        .filter(|&(i, planner, trial)| !contains(done, names[i], planner, trial))
        .map(|(i, planner, trial)| Job {
            scene: i,
            planner,
            trial,
            seed: seed_for(names[i], trial),
        })
        .collect()
}

/// The progress display: an indicatif bar on a terminal, a line every 5% otherwise.
struct Progress {
    bar: Option<ProgressBar>,
    total: u64,
    done: u64,
    failures: u64,
    started: Instant,
}

impl Progress {
    fn new(total: u64, show: bool) -> Self {
        let bar = (show && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
            let style = ProgressStyle::with_template(
                "{elapsed_precise} [{bar:40}] {pos}/{len} trials, {msg}, ~{eta} left",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> ");
            bar.set_style(style);
            bar.set_message("0 failures");
            bar
        });
        Self {
            bar,
            total,
            done: 0,
            failures: 0,
            started: Instant::now(),
        }
    }

    fn finished(&mut self, r: &TrialRecord, show: bool) {
        self.done += 1;
        if !r.success() {
            self.failures += 1;
        }
        if let Some(bar) = &self.bar {
            bar.set_message(format!("{} failures", self.failures));
            bar.inc(1);
        } else if show {
            let step = (self.total / 20).max(1);
            if self.done % step == 0 || self.done == self.total {
                let el = self.started.elapsed().as_secs_f64();
                let left = el / self.done as f64 * (self.total - self.done) as f64;
                eprintln!(
                    "[{}/{}] {} failures, {el:.0} s elapsed, ~{left:.0} s left",
                    self.done, self.total, self.failures
                );
            }
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish();
        }
    }
}

/// What [`run_trials`] did.
#[derive(Debug, Clone, Default)]
pub struct RunCounts {
    /// Trials found already done in `trials.csv`.
    pub resumed: usize,
    /// Trials run now.
    pub ran: usize,
    /// Of those, failures (unsolved or invalid).
    pub failures: usize,
}

/// Runs every pending trial (of `settings`' shard, when sharded) and appends it to
/// `csv_path`; returns all records of the file (earlier and new) and the counts.
///
/// # Errors
/// [`FiguresError`] for I/O on the CSV, an unreadable CSV, or a thread-pool failure. When
/// appending fails, no new trial is started and the error is returned after the running
/// ones finish.
pub fn run_trials(
    scenes: &[Scene],
    planners: &[StrategyKind],
    trials: u32,
    settings: &RunSettings,
    jobs: usize,
    csv_path: &Path,
    show_progress: bool,
) -> Result<(Vec<TrialRecord>, RunCounts), FiguresError> {
    let mut records = read_existing(csv_path)?;
    let shard = settings.shard();
    let names: Vec<&str> = scenes.iter().map(|s| s.name.as_str()).collect();
    let todo = pending(&names, planners, trials, shard, &records);
    let share = triples(&names, planners, trials, shard).count();
    let mut counts = RunCounts {
        resumed: share - todo.len(),
        ..RunCounts::default()
    };
    if show_progress && counts.resumed > 0 {
        eprintln!(
            "resuming: {} trials already in {}, {} to run",
            counts.resumed,
            csv_path.display(),
            todo.len()
        );
    }
    let mut writer = TrialWriter::open(csv_path)?;
    if todo.is_empty() {
        return Ok((records, counts));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .thread_name(|i| format!("trial-{i}"))
        .build()
        .map_err(|e| FiguresError::Pool(e.to_string()))?;
    let problems: Vec<SharedProblem> = scenes.iter().map(|s| s.problem.clone()).collect();
    let configs: Vec<&PlannerConfig> = scenes.iter().map(Scene::config).collect();
    let leaf_planners: Vec<LeafPlannerKind> = scenes
        .iter()
        .map(|s| s.leaf_planner(settings.leaf_planner))
        .collect();
    let stop = AtomicBool::new(false);
    let (tx, rx) = mpsc::channel::<TrialRecord>();
    let mut progress = Progress::new(todo.len() as u64, show_progress);
    let mut write_error = None;
    std::thread::scope(|scope| {
        let (problems, configs, leaf_planners, names, stop) =
            (&problems, &configs, &leaf_planners, &names, &stop);
        scope.spawn(move || {
            pool.install(|| {
                todo.into_par_iter()
                    .with_max_len(1)
                    .for_each_with(tx, |tx, job| {
                        if stop.load(Ordering::Relaxed) {
                            return;
                        }
                        let spec = TrialSpec {
                            scene: names[job.scene],
                            planner: job.planner,
                            trial: job.trial,
                            seed: job.seed,
                            time_limit_s: settings.time_limit_s,
                            leaf_planner: leaf_planners[job.scene],
                            base: configs[job.scene],
                            simplify: settings.simplify,
                        };
                        let rec = run_trial(problems[job.scene].as_ref(), &spec);
                        // The receiver only goes away after the pool is done.
                        let _ = tx.send(rec);
                    });
            });
        });
        for rec in rx {
            if write_error.is_none()
                && let Err(e) = writer.append(&rec)
            {
                stop.store(true, Ordering::Relaxed);
                write_error = Some(e);
            }
            counts.ran += 1;
            if !rec.success() {
                counts.failures += 1;
            }
            progress.finished(&rec, show_progress);
            records.push(rec);
        }
    });
    progress.finish();
    match write_error {
        Some(e) => Err(e.into()),
        None => Ok((records, counts)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pending_skips_done_and_interleaves() {
        let scenes = [crate::toy::TOY_SCENE];
        let mut done = Vec::new();
        let mut r = crate::figures::csv::tests_support::record(
            crate::toy::TOY_SCENE,
            StrategyKind::Uniform,
            0,
        );
        done.push(r.clone());
        r.trial = 1;
        done.push(r);
        let jobs = pending(&scenes, &StrategyKind::ALL, 2, None, &done);
        let got: Vec<(StrategyKind, u32)> = jobs.iter().map(|j| (j.planner, j.trial)).collect();
        use StrategyKind::{Augmented, Dijkstra};
        assert_eq!(
            got,
            vec![(Dijkstra, 0), (Augmented, 0), (Dijkstra, 1), (Augmented, 1)]
        );
        assert!(
            jobs.iter()
                .all(|j| j.seed == seed_for(crate::toy::TOY_SCENE, j.trial))
        );
        // The shards' pending jobs are the unsharded ones, each in exactly one shard, in the
        // same order.
        let mut sharded: Vec<(StrategyKind, u32, u32)> = Shard::all(3)
            .flat_map(|shard| {
                pending(&scenes, &StrategyKind::ALL, 2, Some(shard), &done)
                    .into_iter()
                    .map(move |j| (j.planner, j.trial, shard.index()))
            })
            .collect();
        sharded.sort_by_key(|&(p, t, _)| (t, p));
        let plain: Vec<(StrategyKind, u32)> = sharded.iter().map(|&(p, t, _)| (p, t)).collect();
        assert_eq!(plain, got);
    }
}
