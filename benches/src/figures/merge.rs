//! `leadplan-bench merge DIR... --out OUT`: the shards of a sharded figure run
//! (`figures --shard I/N`, one output directory each) put back together. It checks that
//! the shards are of one protocol (their `settings.toml` agree in everything but the
//! shard's index, no shard twice), that every row is the only one of its (scene, planner,
//! trial), belongs to its directory's shard and has the protocol's seed and time limit,
//! and that no trial is missing (an error listing the missing triples, unless
//! `--allow-incomplete`, when they are a warning). It then writes the merged `trials.csv`
//! (in the order an unsharded run schedules its trials) and an unsharded `settings.toml`,
//! so `OUT` resumes like any run, and the summary, figures and OMPL logs through
//! [`write_reports`], as an unsharded run does.

use super::csv::{CsvError, TrialWriter, differing_columns, read_rows};
use super::outputs::write_reports;
use super::protocol::triples;
use super::settings::{RunSettings, Sharding};
use super::shard::Shard;
use super::trial::{TrialRecord, seed_for};
use super::{FiguresError, load_scenes, summary};
use crate::machine;
use clap::Args;
use multimodal_planner::StrategyKind;
use std::collections::HashMap;
use std::fmt;
use std::path::{Path, PathBuf};
use std::time::Instant;
use thiserror::Error;

/// How many missing triples a message lists per shard before it counts the rest.
const LISTED: usize = 8;

/// The options of `leadplan-bench merge`.
#[derive(Debug, Clone, Args)]
pub struct MergeArgs {
    /// The shards' output directories (each written by `figures --shard I/N`).
    #[arg(required = true, value_name = "DIR")]
    pub dirs: Vec<PathBuf>,
    /// Where the merged trials.csv, summary, figures and OMPL logs go (a directory without
    /// a trials.csv).
    #[arg(long, short)]
    pub out: PathBuf,
    /// Write the outputs even when trials are missing (they are listed as a warning).
    #[arg(long)]
    pub allow_incomplete: bool,
}

/// `merge` refused its input.
#[derive(Debug, Error)]
pub enum MergeError {
    /// No directory was given.
    #[error("merge: no shard directory given")]
    NoShards,
    /// A directory cannot be a shard's.
    #[error("{dir}: not a shard's output directory: {reason}")]
    NotAShard {
        /// The directory.
        dir: PathBuf,
        /// Why.
        reason: String,
    },
    /// The same directory was given twice.
    #[error("{dir}: given twice")]
    SameDir {
        /// The directory.
        dir: PathBuf,
    },
    /// Two shards were run with different settings or protocols.
    #[error(
        "{dir}/settings.toml: not a shard of the same run as {first}/settings.toml: {what} \
         (every shard needs the same --trials, --scenes, --planners, --time-limit, \
         --leaf-planner and N of --shard I/N)"
    )]
    SettingsDiffer {
        /// The directory that disagrees.
        dir: PathBuf,
        /// The first directory given.
        first: PathBuf,
        /// The first difference, `first's vs dir's`.
        what: String,
    },
    /// Two directories are the same shard.
    #[error("shard {shard} is given twice: {first} and {second}")]
    ShardTwice {
        /// The shard.
        shard: Shard,
        /// Its first directory.
        first: PathBuf,
        /// Its second directory.
        second: PathBuf,
    },
    /// A `trials.csv` is not of this version.
    #[error("{path}: {reason}")]
    Header {
        /// The file.
        path: PathBuf,
        /// What its header is.
        reason: String,
    },
    /// The same row appears twice.
    #[error("{path}:{line}: {triple} is also at {first}:{first_line} (the same row twice)")]
    Duplicate {
        /// The file of the second row.
        path: PathBuf,
        /// Its line.
        line: usize,
        /// `scene/planner trial N`.
        triple: String,
        /// The file of the first row.
        first: PathBuf,
        /// Its line.
        first_line: usize,
    },
    /// Two different rows of one (scene, planner, trial).
    #[error(
        "{path}:{line}: {triple} conflicts with {first}:{first_line}: the rows differ in {columns}{note}"
    )]
    Conflict {
        /// The file of the second row.
        path: PathBuf,
        /// Its line.
        line: usize,
        /// `scene/planner trial N`.
        triple: String,
        /// The file of the first row.
        first: PathBuf,
        /// Its line.
        first_line: usize,
        /// The columns that differ, comma separated.
        columns: String,
        /// Whether the work is the same (one trial run twice) or not.
        note: &'static str,
    },
    /// A row that is not its directory's to hold.
    #[error("{path}:{line}: {reason}")]
    Foreign {
        /// The file.
        path: PathBuf,
        /// The row's line.
        line: usize,
        /// Why it does not belong.
        reason: String,
    },
    /// Trials are missing (and `--allow-incomplete` was not given).
    #[error(
        "{0}\nresume those shards (`figures` with the same options, --shard and --out), then merge again; or pass --allow-incomplete"
    )]
    Incomplete(Incomplete),
    /// The output directory already holds trials.
    #[error("{path} exists: merge writes a new trials.csv; remove it or choose another --out")]
    OutExists {
        /// The file.
        path: PathBuf,
    },
    /// The output directory is one of the shards.
    #[error("{dir}: --out is one of the shard directories; choose another")]
    OutIsShard {
        /// The directory.
        dir: PathBuf,
    },
}

/// One (scene, planner, trial).
type Triple = (String, StrategyKind, u32);

fn name((scene, planner, trial): &Triple) -> String {
    format!("{scene}/{} trial {trial}", planner.name())
}

/// The trials one shard lacks.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Missing {
    /// The shard.
    pub shard: Shard,
    /// Its directory, `None` when no directory of that shard was given.
    pub dir: Option<PathBuf>,
    /// Its triples not in its `trials.csv`, in run order.
    pub triples: Vec<Triple>,
}

impl fmt::Display for Missing {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.dir {
            None => write!(
                f,
                "shard {} was not given ({} trials",
                self.shard,
                self.triples.len()
            )?,
            Some(d) => write!(
                f,
                "shard {} ({}) lacks {}",
                self.shard,
                d.display(),
                self.triples.len()
            )?,
        }
        let listed: Vec<String> = self.triples.iter().take(LISTED).map(name).collect();
        write!(f, ": {}", listed.join(", "))?;
        if self.triples.len() > LISTED {
            write!(f, ", and {} more", self.triples.len() - LISTED)?;
        }
        if self.dir.is_none() {
            write!(f, ")")?;
        }
        Ok(())
    }
}

/// What is missing from a merge.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Incomplete {
    /// Trials of the whole protocol.
    pub total: usize,
    /// Per shard that lacks any, what it lacks.
    pub shards: Vec<Missing>,
}

impl Incomplete {
    /// The number of missing trials.
    #[must_use]
    pub fn missing(&self) -> usize {
        self.shards.iter().map(|m| m.triples.len()).sum()
    }
}

impl fmt::Display for Incomplete {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} of {} trials are missing", self.missing(), self.total)?;
        for m in &self.shards {
            write!(f, "\n  {m}")?;
        }
        Ok(())
    }
}

/// What a merge wrote.
#[derive(Debug, Clone)]
pub struct MergeOutcome {
    /// The merged records, in run order.
    pub records: Vec<TrialRecord>,
    /// The number of shards of the protocol.
    pub shards: u32,
    /// The missing trials (only with `--allow-incomplete`).
    pub incomplete: Option<Incomplete>,
    /// The files written.
    pub files: Vec<PathBuf>,
}

/// Merges and prints what was written (and, with `--allow-incomplete`, what is missing).
///
/// # Errors
/// [`FiguresError`], [`MergeError`] among them.
pub fn run(args: &MergeArgs) -> Result<(), FiguresError> {
    use std::io::Write as _;
    let out = run_merge(args)?;
    if let Some(inc) = &out.incomplete {
        eprintln!("warning: {inc}");
    }
    let mut o = std::io::stdout().lock();
    let _ = writeln!(
        o,
        "merged {} trials of {} shard directories ({} shards)",
        out.records.len(),
        args.dirs.len(),
        out.shards
    );
    for f in &out.files {
        let _ = writeln!(o, "wrote {}", f.display());
    }
    Ok(())
}

/// One shard: its directory and what it recorded.
struct ShardDir {
    dir: PathBuf,
    settings: RunSettings,
    sharding: Sharding,
}

/// Reads and checks the shards' settings (in the order given).
fn read_shards(dirs: &[PathBuf]) -> Result<(Vec<ShardDir>, Vec<PathBuf>), FiguresError> {
    let mut shards: Vec<ShardDir> = Vec::new();
    let mut canonical: Vec<PathBuf> = Vec::new();
    for dir in dirs {
        let not_a_shard = |reason: String| MergeError::NotAShard {
            dir: dir.clone(),
            reason,
        };
        let c = dir.canonicalize().map_err(|e| not_a_shard(e.to_string()))?;
        if canonical.contains(&c) {
            return Err(MergeError::SameDir { dir: dir.clone() }.into());
        }
        canonical.push(c);
        let settings =
            RunSettings::read(dir)?.ok_or_else(|| not_a_shard("it has no settings.toml".into()))?;
        let sharding = settings.sharding.clone().ok_or_else(|| {
            not_a_shard("its settings.toml records no shard (it was not run with --shard)".into())
        })?;
        if let Some(first) = shards.first() {
            let what = if first.settings.leaf_planner != settings.leaf_planner {
                Some(format!(
                    "leaf planner: {} vs {}",
                    first.settings.leaf_planner, settings.leaf_planner
                ))
            } else if first.settings.time_limit_s != settings.time_limit_s {
                Some(format!(
                    "time limit: {} s vs {} s",
                    first.settings.time_limit_s, settings.time_limit_s
                ))
            } else {
                first.sharding.differs_from(&sharding)
            };
            if let Some(what) = what {
                return Err(MergeError::SettingsDiffer {
                    dir: dir.clone(),
                    first: first.dir.clone(),
                    what,
                }
                .into());
            }
        }
        if let Some(twin) = shards.iter().find(|s| s.sharding.shard == sharding.shard) {
            return Err(MergeError::ShardTwice {
                shard: sharding.shard,
                first: twin.dir.clone(),
                second: dir.clone(),
            }
            .into());
        }
        shards.push(ShardDir {
            dir: dir.clone(),
            settings,
            sharding,
        });
    }
    Ok((shards, canonical))
}

/// Why `r` may not be a row of `shard`'s directory, if it may not.
fn foreign(r: &TrialRecord, shard: &ShardDir) -> Option<String> {
    let p = &shard.sharding;
    if !p.scenes.contains(&r.scene) {
        return Some(format!(
            "scene {} is not one of the run's scenes ({}) in settings.toml",
            r.scene,
            p.scenes.join(",")
        ));
    }
    if !p.planners.contains(&r.planner) {
        return Some(format!(
            "planner {} is not one of the run's planners in settings.toml",
            r.planner.name()
        ));
    }
    if r.trial >= p.trials {
        return Some(format!(
            "trial {} is past the run's {} trials (0-based)",
            r.trial, p.trials
        ));
    }
    let owner = p.shard.owner(&r.scene, r.planner, r.trial);
    if owner != p.shard {
        return Some(format!(
            "{} belongs to shard {owner}, but this directory is shard {}",
            name(&(r.scene.clone(), r.planner, r.trial)),
            p.shard
        ));
    }
    let seed = seed_for(&r.scene, r.trial);
    if r.seed != seed {
        return Some(format!(
            "seed {} is not the protocol's seed_for({}, {}) = {seed}",
            r.seed, r.scene, r.trial
        ));
    }
    if r.time_limit_s != shard.settings.time_limit_s {
        return Some(format!(
            "time limit {} s, but settings.toml says {} s",
            r.time_limit_s, shard.settings.time_limit_s
        ));
    }
    None
}

/// The rows of one shard's `trials.csv`, headers of other versions refused by name.
fn rows_of(path: &Path) -> Result<Vec<(usize, TrialRecord)>, FiguresError> {
    read_rows(path).map_err(|e| match e {
        CsvError::Header { path } => MergeError::Header {
            path,
            reason: "its header is not this version's trials.csv columns".into(),
        }
        .into(),
        CsvError::LegacyHeader { path } => MergeError::Header {
            path,
            reason: "written by an earlier version (no simplification columns); rerun that \
                     shard with this version"
                .into(),
        }
        .into(),
        other => other.into(),
    })
}

/// Reads every shard's rows into one map, refusing duplicates, conflicts and rows that are
/// not their directory's.
fn collect_rows(
    shards: &[ShardDir],
) -> Result<HashMap<Triple, (usize, usize, TrialRecord)>, FiguresError> {
    let csv = |k: usize| shards[k].dir.join("trials.csv");
    let mut rows: HashMap<Triple, (usize, usize, TrialRecord)> = HashMap::new();
    for (k, shard) in shards.iter().enumerate() {
        let path = csv(k);
        for (line, r) in rows_of(&path)? {
            let key: Triple = (r.scene.clone(), r.planner, r.trial);
            if let Some((j, first_line, prev)) = rows.get(&key) {
                let (first, first_line, triple) = (csv(*j), *first_line, name(&key));
                let columns = differing_columns(prev, &r);
                return Err(if columns.is_empty() {
                    MergeError::Duplicate {
                        path,
                        line,
                        triple,
                        first,
                        first_line,
                    }
                } else {
                    MergeError::Conflict {
                        path,
                        line,
                        triple,
                        first,
                        first_line,
                        columns: columns.join(", "),
                        note: if prev.without_timing() == r.without_timing() {
                            " (same seed and work, other timings: one trial run twice; keep one row)"
                        } else {
                            " (different work for one seed: other versions or settings?)"
                        },
                    }
                }
                .into());
            }
            if let Some(reason) = foreign(&r, shard) {
                return Err(MergeError::Foreign { path, line, reason }.into());
            }
            rows.insert(key, (k, line, r));
        }
    }
    Ok(rows)
}

/// What the shards lack, `None` when nothing.
fn incomplete(
    shards: &[ShardDir],
    rows: &HashMap<Triple, (usize, usize, TrialRecord)>,
) -> Option<Incomplete> {
    let p = &shards[0].sharding;
    let owned = |shard: Option<Shard>| {
        triples(&p.scenes, &p.planners, p.trials, shard)
            .map(|(i, planner, trial)| (p.scenes[i].clone(), planner, trial))
    };
    let lacking: Vec<Missing> = Shard::all(p.shard.count())
        .map(|shard| Missing {
            shard,
            dir: shards
                .iter()
                .find(|s| s.sharding.shard == shard)
                .map(|s| s.dir.clone()),
            triples: owned(Some(shard))
                .filter(|t| !rows.contains_key(t))
                .collect(),
        })
        .filter(|m| !m.triples.is_empty())
        .collect();
    (!lacking.is_empty()).then(|| Incomplete {
        total: owned(None).count(),
        shards: lacking,
    })
}

/// Writes `records` as a new `trials.csv` in `out` (through a `.partial` file renamed at
/// the end, so an interrupted merge leaves no half file under the real name).
fn write_trials(out: &Path, records: &[TrialRecord]) -> Result<PathBuf, FiguresError> {
    let path = out.join("trials.csv");
    let partial = out.join("trials.csv.partial");
    let io = |source| FiguresError::Write {
        path: partial.clone(),
        source,
    };
    match std::fs::remove_file(&partial) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(io(e)),
        _ => {}
    }
    let mut w = TrialWriter::open(&partial)?;
    for r in records {
        w.append(r)?;
    }
    drop(w);
    std::fs::rename(&partial, &path).map_err(io)?;
    Ok(path)
}

/// Checks the shards in `args.dirs`, then writes the merged outputs into `args.out`.
///
/// # Errors
/// [`FiguresError::Merge`] for shards that do not merge (each naming the file and, for a
/// row, its line); [`FiguresError`] for I/O and unreadable files.
pub fn run_merge(args: &MergeArgs) -> Result<MergeOutcome, FiguresError> {
    let started = Instant::now();
    if args.dirs.is_empty() {
        return Err(MergeError::NoShards.into());
    }
    let (shards, canonical) = read_shards(&args.dirs)?;
    let out = &args.out;
    if out.canonicalize().is_ok_and(|c| canonical.contains(&c)) {
        return Err(MergeError::OutIsShard { dir: out.clone() }.into());
    }
    if out.join("trials.csv").exists() {
        return Err(MergeError::OutExists {
            path: out.join("trials.csv"),
        }
        .into());
    }
    let mut rows = collect_rows(&shards)?;
    let missing = incomplete(&shards, &rows);
    if let Some(m) = missing.clone()
        && !args.allow_incomplete
    {
        return Err(MergeError::Incomplete(m).into());
    }
    let first = &shards[0];
    let p = &first.sharding;
    let scenes = load_scenes(&p.scenes)?;
    let records: Vec<TrialRecord> = triples(&p.scenes, &p.planners, p.trials, None)
        .filter_map(|(i, planner, trial)| rows.remove(&(p.scenes[i].clone(), planner, trial)))
        .map(|(_, _, r)| r)
        .collect();

    std::fs::create_dir_all(out.join("ompl")).map_err(|source| FiguresError::Write {
        path: out.clone(),
        source,
    })?;
    let unsharded = RunSettings {
        sharding: None,
        ..first.settings.clone()
    };
    unsharded.check_or_record(out)?;
    let mut files = vec![write_trials(out, &records)?];
    let info = summary::RunInfo {
        date: machine::now_utc(),
        machine: machine::describe(),
        command: std::env::args().collect::<Vec<_>>().join(" "),
        trials: p.trials,
        jobs: 0,
        time_limit_s: first.settings.time_limit_s,
        wall_s: started.elapsed().as_secs_f64(),
        merged_shards: Some(p.shard.count()),
    };
    write_reports(
        out,
        &records,
        &scenes,
        &p.planners,
        first.settings.leaf_planner,
        &info,
        &mut files,
    )?;
    Ok(MergeOutcome {
        records,
        shards: p.shard.count(),
        incomplete: missing,
        files,
    })
}
