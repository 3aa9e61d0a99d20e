//! The figure protocol beyond one machine: a small protocol run unsharded and as three
//! shards (`--shard I/3`) plus `merge` gives exactly the unsharded rows (same seeds, same
//! work counts; only the wall-clock columns differ), and merge refuses each kind of bad
//! input with an error naming the file (and the row).

mod common;

use common::{args, temp_dir};
use leadplan_bench::figures::csv::{COLUMNS, LEGACY_COLUMNS, read_existing};
use leadplan_bench::figures::merge::{MergeArgs, MergeError, run_merge};
use leadplan_bench::figures::settings::RunSettings;
use leadplan_bench::figures::shard::Shard;
use leadplan_bench::figures::trial::TrialRecord;
use leadplan_bench::figures::{FiguresArgs, FiguresError, run_figures};
use std::path::{Path, PathBuf};
use std::process::Command;

const TRIALS: u32 = 3;

fn shard_args(out: &Path, shard: Option<Shard>) -> FiguresArgs {
    FiguresArgs {
        trials: TRIALS,
        shard,
        ..args(out)
    }
}

fn merge_args(dirs: &[&Path], out: &Path) -> MergeArgs {
    MergeArgs {
        dirs: dirs.iter().map(|d| d.to_path_buf()).collect(),
        out: out.to_path_buf(),
        allow_incomplete: false,
    }
}

fn merge_err(dirs: &[&Path], out: &Path) -> (MergeError, String) {
    match run_merge(&merge_args(dirs, out)) {
        Err(FiguresError::Merge(e)) => {
            let text = e.to_string();
            (*e, text)
        }
        other => panic!("expected a merge error, got {other:?}"),
    }
}

/// The deterministic columns of `rows`, sorted by (scene, planner, trial).
fn deterministic(rows: &[TrialRecord]) -> Vec<TrialRecord> {
    let mut v: Vec<TrialRecord> = rows.iter().map(TrialRecord::without_timing).collect();
    v.sort_by(|a, b| (&a.scene, a.planner, a.trial).cmp(&(&b.scene, b.planner, b.trial)));
    v
}

/// A copy of shard directory `src` (its trials.csv and settings.toml) at `dst`.
fn copy_shard(src: &Path, dst: &Path) -> PathBuf {
    let _ = std::fs::remove_dir_all(dst);
    std::fs::create_dir_all(dst).expect("dir");
    for f in ["trials.csv", "settings.toml"] {
        std::fs::copy(src.join(f), dst.join(f)).expect("copy");
    }
    dst.to_path_buf()
}

fn lines(path: &Path) -> Vec<String> {
    std::fs::read_to_string(path)
        .expect("reads")
        .lines()
        .map(str::to_owned)
        .collect()
}

fn write_lines(path: &Path, lines: &[String]) {
    std::fs::write(path, lines.join("\n") + "\n").expect("writes");
}

/// The three shards of the small protocol, run once for every test of this file.
struct Shards {
    root: PathBuf,
    /// The rows of the unsharded run's trials.csv.
    unsharded: Vec<TrialRecord>,
    dirs: Vec<PathBuf>,
}

fn shards() -> &'static Shards {
    static SHARDS: std::sync::OnceLock<Shards> = std::sync::OnceLock::new();
    SHARDS.get_or_init(|| {
        let root = temp_dir("shards");
        let whole = run_figures(&shard_args(&root.join("whole"), None)).expect("runs");
        assert_eq!(whole.ran, 18);
        let mut dirs = Vec::new();
        let mut ran = 0;
        for shard in Shard::all(3) {
            let dir = root.join(format!("shard-{}", shard.index()));
            let out = run_figures(&shard_args(&dir, Some(shard))).expect("shard runs");
            assert!(
                out.records
                    .iter()
                    .all(|r| shard.owns(&r.scene, r.planner, r.trial)),
                "{shard}: {:?}",
                out.records
            );
            assert_eq!(out.records.len(), out.ran);
            ran += out.ran;
            dirs.push(dir);
        }
        assert_eq!(ran, 18, "every trial in exactly one shard");
        // The rows as written (six decimals), not the records in memory.
        let unsharded = read_existing(&root.join("whole").join("trials.csv")).expect("reads");
        assert_eq!(unsharded.len(), whole.records.len());
        Shards {
            root,
            unsharded,
            dirs,
        }
    })
}

impl Shards {
    fn dir(&self, i: usize) -> &Path {
        &self.dirs[i]
    }

    fn all(&self) -> Vec<&Path> {
        self.dirs.iter().map(PathBuf::as_path).collect()
    }

    fn out(&self, name: &str) -> PathBuf {
        let d = self.root.join(name);
        let _ = std::fs::remove_dir_all(&d);
        d
    }
}

#[test]
fn merged_shards_give_exactly_the_rows_of_an_unsharded_run() {
    let s = shards();
    for dir in s.all() {
        for f in ["trials.csv", "settings.toml"] {
            assert!(dir.join(f).is_file(), "{f} in {}", dir.display());
        }
        for f in ["summary.md", "fig3.svg", "ompl.log", "ompl"] {
            assert!(!dir.join(f).exists(), "a shard writes no {f}");
        }
    }
    let out = s.out("merged");
    let merged = run_merge(&merge_args(&s.all(), &out)).expect("merges");
    assert!(merged.incomplete.is_none());
    assert_eq!(merged.shards, 3);
    let rows = read_existing(&out.join("trials.csv")).expect("reads");
    assert_eq!(rows, merged.records, "the file is what merge reports");
    assert_eq!(rows.len(), 18);
    assert_eq!(deterministic(&rows), deterministic(&s.unsharded));
    assert!(rows.iter().all(TrialRecord::success), "{rows:?}");
    // In the order an unsharded run schedules them: by trial, then scene, then planner.
    let first: Vec<(u32, &str)> = rows
        .iter()
        .take(6)
        .map(|r| (r.trial, r.scene.as_str()))
        .collect();
    assert!(first.iter().all(|&(t, _)| t == 0), "{first:?}");
    for f in [
        "summary.md",
        "fig3.svg",
        "ompl.log",
        "ompl/long-monkey-6.log",
        "ompl/toy-lines.log",
    ] {
        assert!(out.join(f).is_file(), "{f} missing from the merge");
    }
    let md = std::fs::read_to_string(out.join("summary.md")).expect("summary");
    assert!(md.contains("| toy-lines | augmented | 3/3 |"), "{md}");
    assert!(md.contains("| long-monkey-6 | uniform | 3/3 |"), "{md}");
    assert!(md.contains("merged from 3 shards"), "{md}");
    let log = std::fs::read_to_string(out.join("ompl.log")).expect("log");
    assert!(
        log.contains("3 runs per planner") && log.contains("\n6 planners\n"),
        "{log}"
    );
    // The merged directory is an unsharded run: resuming it has nothing left to do.
    let settings = RunSettings::read(&out).expect("reads").expect("recorded");
    assert_eq!(settings.shard(), None);
    let again = run_figures(&shard_args(&out, None)).expect("resumes");
    assert_eq!((again.ran, again.resumed), (0, 18));
    // And merging into a directory that has trials is refused.
    let (e, text) = merge_err(&s.all(), &out);
    assert!(matches!(e, MergeError::OutExists { .. }), "{text}");
}

#[test]
fn a_shard_resumes_as_itself_only() {
    let s = shards();
    let dir = copy_shard(s.dir(1), &s.out("resume"));
    let again = run_figures(&shard_args(&dir, Some(Shard::new(2, 3).unwrap()))).expect("resumes");
    assert_eq!(again.ran, 0);
    assert!(again.resumed > 0);
    for (other, asks) in [
        (Some(Shard::new(1, 3).unwrap()), "shard 1/3"),
        (Some(Shard::new(2, 4).unwrap()), "shard 2/4"),
        (None, "an unsharded run"),
    ] {
        let e = run_figures(&shard_args(&dir, other)).expect_err("another shard");
        let text = e.to_string();
        assert!(
            text.contains("holds shard 2/3")
                && text.contains(asks)
                && text.contains("another --out"),
            "{text}"
        );
    }
}

#[test]
fn missing_trials_are_listed_and_an_error_unless_allowed() {
    let s = shards();
    let out = s.out("incomplete");
    let (e, text) = merge_err(&[s.dir(0), s.dir(1)], &out);
    let MergeError::Incomplete(inc) = e else {
        panic!("{text}")
    };
    let third = inc
        .shards
        .iter()
        .find(|m| m.shard.index() == 3)
        .expect("3/3");
    assert!(third.dir.is_none());
    assert!(text.contains("shard 3/3 was not given"), "{text}");
    assert!(text.contains("--allow-incomplete"), "{text}");
    assert!(!out.join("trials.csv").exists(), "nothing written");

    // A shard that lost a row lacks exactly that triple.
    let two = copy_shard(s.dir(1), &s.out("lacking"));
    let mut l = lines(&two.join("trials.csv"));
    let lost = l.pop().expect("a row");
    write_lines(&two.join("trials.csv"), &l);
    let cells: Vec<&str> = lost.split(',').collect();
    let (_, text) = merge_err(&[s.dir(0), &two, s.dir(2)], &out);
    let triple = format!("{}/{} trial {}", cells[0], cells[1], cells[2]);
    assert!(
        text.contains("1 of 18 trials are missing")
            && text.contains(&format!("lacks 1: {triple}"))
            && text.contains(&two.display().to_string()),
        "{text}"
    );

    let mut allowed = merge_args(&[s.dir(0), &two], &out);
    allowed.allow_incomplete = true;
    let m = run_merge(&allowed).expect("merges anyway");
    let inc = m.incomplete.expect("reported");
    assert_eq!(m.records.len() + inc.missing(), 18);
    assert_eq!(inc.total, 18);
    assert!(out.join("summary.md").is_file());
    // The merged directory is an unsharded run: resuming it runs just the missing trials,
    // which replay the unsharded run's.
    let filled = run_figures(&shard_args(&out, None)).expect("resumes");
    assert_eq!(
        (filled.ran, filled.resumed),
        (inc.missing(), m.records.len())
    );
    let rows = read_existing(&out.join("trials.csv")).expect("reads");
    assert_eq!(deterministic(&rows), deterministic(&s.unsharded));
}

#[test]
fn duplicated_and_conflicting_rows_are_refused_by_file_and_line() {
    let s = shards();
    let out = s.out("rows-out");
    let one = lines(&s.dir(0).join("trials.csv"));
    let row = one[1].clone();

    // The same row in two shards.
    let two = copy_shard(s.dir(1), &s.out("dup"));
    let mut l = lines(&two.join("trials.csv"));
    l.push(row.clone());
    write_lines(&two.join("trials.csv"), &l);
    let (e, text) = merge_err(&[s.dir(0), &two, s.dir(2)], &out);
    assert!(matches!(e, MergeError::Duplicate { .. }), "{text}");
    let at = format!("{}:{}", two.join("trials.csv").display(), l.len());
    let first = format!("{}:2", s.dir(0).join("trials.csv").display());
    assert!(text.starts_with(&at) && text.contains(&first), "{text}");

    // The same triple with other work: a conflict naming the column.
    let mut cells: Vec<String> = row.split(',').map(str::to_owned).collect();
    let it = COLUMNS
        .iter()
        .position(|c| *c == "iterations")
        .expect("column");
    cells[it] = (cells[it].parse::<u64>().expect("count") + 1).to_string();
    let mut l = lines(&s.dir(1).join("trials.csv"));
    l.push(cells.join(","));
    write_lines(&two.join("trials.csv"), &l);
    let (e, text) = merge_err(&[s.dir(0), &two, s.dir(2)], &out);
    assert!(matches!(e, MergeError::Conflict { .. }), "{text}");
    assert!(
        text.starts_with(&at)
            && text.contains("differ in iterations")
            && text.contains("different work"),
        "{text}"
    );

    // The same trial run twice (other timings only).
    let ts = COLUMNS.iter().position(|c| *c == "lead_s").expect("column");
    let mut cells: Vec<String> = row.split(',').map(str::to_owned).collect();
    cells[ts] = "9.999999".into();
    l.pop();
    l.push(cells.join(","));
    write_lines(&two.join("trials.csv"), &l);
    let (_, text) = merge_err(&[s.dir(0), &two, s.dir(2)], &out);
    assert!(
        text.contains("differ in lead_s") && text.contains("one trial run twice"),
        "{text}"
    );

    // A row moved to another shard's directory is not that shard's.
    let one_less = copy_shard(s.dir(0), &s.out("moved"));
    write_lines(
        &one_less.join("trials.csv"),
        &[one[0].clone()]
            .into_iter()
            .chain(one[2..].iter().cloned())
            .collect::<Vec<_>>(),
    );
    let (e, text) = merge_err(&[&one_less, &two, s.dir(2)], &out);
    assert!(matches!(e, MergeError::Foreign { .. }), "{text}");
    assert!(
        text.starts_with(&at) && text.contains("belongs to shard 1/3"),
        "{text}"
    );
    assert!(!out.join("trials.csv").exists(), "nothing written");
}

#[test]
fn shards_of_other_runs_and_foreign_files_are_refused() {
    let s = shards();
    let out = s.out("settings-out");
    let edit = |name: &str, from: &str, to: &str| {
        let d = copy_shard(s.dir(1), &s.out(name));
        let text = std::fs::read_to_string(d.join("settings.toml")).expect("settings");
        assert!(text.contains(from), "{text}");
        std::fs::write(d.join("settings.toml"), text.replace(from, to)).expect("write");
        d
    };
    for (name, from, to, what) in [
        ("trials", "trials = 3", "trials = 4", "trials: 3 vs 4"),
        (
            "limit",
            "time_limit_s = 30.0",
            "time_limit_s = 5.0",
            "time limit: 30 s vs 5 s",
        ),
        (
            "leaf",
            "\"prm\"",
            "\"rrt-connect\"",
            "leaf planner: prm vs rrt-connect",
        ),
        ("count", "\"2/3\"", "\"2/4\"", "shard count: 3 vs 4"),
    ] {
        let d = edit(name, from, to);
        let (e, text) = merge_err(&[s.dir(0), &d, s.dir(2)], &out);
        assert!(matches!(e, MergeError::SettingsDiffer { .. }), "{text}");
        let file = format!("{}/settings.toml", d.display());
        assert!(text.starts_with(&file) && text.contains(what), "{text}");
    }

    // One shard twice, one directory twice, an unsharded directory.
    let twin = copy_shard(s.dir(0), &s.out("twin"));
    let (e, text) = merge_err(&[s.dir(0), &twin], &out);
    assert!(
        matches!(e, MergeError::ShardTwice { .. }) && text.contains("shard 1/3"),
        "{text}"
    );
    let (e, _) = merge_err(&[s.dir(0), s.dir(0)], &out);
    assert!(matches!(e, MergeError::SameDir { .. }));
    let plain = s.out("plain");
    run_figures(&FiguresArgs {
        scenes: vec!["toy-lines".into()],
        trials: 1,
        ..shard_args(&plain, None)
    })
    .expect("runs");
    let (e, text) = merge_err(&[&plain], &out);
    assert!(
        matches!(e, MergeError::NotAShard { .. }) && text.contains("not run with --shard"),
        "{text}"
    );
    let (e, text) = merge_err(&[s.dir(0)], s.dir(0));
    assert!(matches!(e, MergeError::OutIsShard { .. }), "{text}");

    // Legacy and unknown headers.
    let legacy = copy_shard(s.dir(1), &s.out("legacy"));
    std::fs::write(
        legacy.join("trials.csv"),
        COLUMNS[..LEGACY_COLUMNS].join(",") + "\n",
    )
    .expect("write");
    let (e, text) = merge_err(&[s.dir(0), &legacy, s.dir(2)], &out);
    assert!(matches!(e, MergeError::Header { .. }), "{text}");
    assert!(
        text.contains(&legacy.join("trials.csv").display().to_string())
            && text.contains("earlier version"),
        "{text}"
    );
    std::fs::write(legacy.join("trials.csv"), "scene,planner,x\n").expect("write");
    let (_, text) = merge_err(&[s.dir(0), &legacy, s.dir(2)], &out);
    assert!(text.contains("not this version's"), "{text}");
}

/// Runs `leadplan-bench` with `args`: (succeeded, stdout, stderr).
fn leadplan_bench<I, S>(args: I) -> (bool, String, String)
where
    I: IntoIterator<Item = S>,
    S: AsRef<std::ffi::OsStr>,
{
    let o = Command::new(env!("CARGO_BIN_EXE_leadplan-bench"))
        .args(args)
        .output()
        .expect("runs");
    let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    (o.status.success(), text(&o.stdout), text(&o.stderr))
}

#[test]
fn the_command_line_validates_shards_and_merges() {
    let s = shards();
    let out = s.out("cli");
    let path = |p: &Path| p.as_os_str().to_owned();
    for bad in ["0/3", "4/3", "3", "x/3"] {
        let (ok, _, err) = leadplan_bench(
            ["figures", "--quiet", "--shard", bad, "--out"]
                .map(std::ffi::OsString::from)
                .into_iter()
                .chain([path(&out)]),
        );
        assert!(!ok && err.contains("1-based"), "{bad}: {err}");
        assert!(!out.exists(), "nothing written for {bad}");
    }
    let mut args = vec!["merge".into()];
    args.extend(s.all().into_iter().map(path));
    args.extend(["--out".into(), path(&out)]);
    let (ok, stdout, err) = leadplan_bench(args);
    assert!(ok, "{err}");
    assert!(
        stdout.contains("merged 18 trials of 3 shard directories (3 shards)"),
        "{stdout}"
    );
    let (ok, _, err) = leadplan_bench([
        "merge".into(),
        path(s.dir(0)),
        "-o".into(),
        path(&s.out("cli-incomplete")),
    ]);
    assert!(!ok && err.contains("shard 2/3 was not given"), "{err}");
}
