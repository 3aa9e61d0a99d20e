//! `trials.csv`: one row per finished trial, in a fixed column order. The writer appends
//! and flushes each row as it arrives, so an interrupted run keeps every finished trial;
//! the reader loads an existing file (dropping a torn last line) so a rerun can skip what
//! is done. Quoting, splitting and the typed cells are the `csv` crate's (with serde); the
//! cut of a torn last line is ours, as the crate only reads.
//!
//! The last four columns (the first solution's length and the simplified plan) were added
//! after the published results: a file with the earlier header ([`LEGACY_COLUMNS`]) still
//! reads ([`read_records`], empty cells for the new columns) but is never resumed or
//! appended to, so old and new rows do not mix in one file.

use super::trial::TrialRecord;
use multimodal_planner::StrategyKind;
use serde::{Deserialize, Serialize, Serializer};
use std::fs::{File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// The columns of `trials.csv`, in order.
pub const COLUMNS: [&str; 27] = [
    "scene",
    "planner",
    "trial",
    "seed",
    "solved",
    "valid",
    "time_s",
    "iterations",
    "nodes",
    "transitions_in_path",
    "projections",
    "validity_checks",
    "newton_steps",
    "transitions_attempted",
    "transitions_found",
    "single_mode_attempted",
    "single_mode_succeeded",
    "lead_s",
    "transition_s",
    "single_mode_s",
    "collision_s",
    "time_limit_s",
    "failure",
    "path_length",
    "simplified_transitions",
    "simplified_length",
    "simplify_s",
];

/// The columns of files written before the simplification columns: the first 23.
pub const LEGACY_COLUMNS: usize = 23;

/// `trials.csv` could not be read or written.
#[derive(Debug, Error)]
pub enum CsvError {
    /// An I/O error on the file.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: io::Error,
    },
    /// The file's header is not [`COLUMNS`] (written by another version).
    #[error(
        "{path}: the header differs from this version's columns; move the file away or use another --out"
    )]
    Header {
        /// The file.
        path: PathBuf,
    },
    /// The file has the header of an earlier version (without the simplification
    /// columns): it reads, but a run does not append to it.
    #[error(
        "{path}: written by an earlier version (no simplification columns); move the file away or use another --out to run trials"
    )]
    LegacyHeader {
        /// The file.
        path: PathBuf,
    },
    /// A row could not be parsed.
    #[error("{path}:{line}: {reason}")]
    Row {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        reason: String,
    },
}

/// `trials.csv`'s view of a [`TrialRecord`], through serde's remote derive (the record
/// lives in `trial.rs` without serde impls, and this keeps the file format in this file).
/// Field order is column order; seconds are written with six decimals and the time limit
/// in its shortest form (`20`, `0.5`), as the file has always been written. Text cells are
/// kept on one line (a line break becomes a space), so one row is one line and a torn row
/// is always the last line.
#[derive(Serialize, Deserialize)]
#[serde(remote = "TrialRecord")]
struct Row {
    #[serde(serialize_with = "one_line")]
    scene: String,
    planner: StrategyKind,
    trial: u32,
    seed: u64,
    solved: bool,
    valid: bool,
    #[serde(serialize_with = "six_decimals")]
    time_s: f64,
    iterations: u64,
    nodes: u64,
    transitions_in_path: u64,
    projections: u64,
    validity_checks: u64,
    newton_steps: u64,
    transitions_attempted: u64,
    transitions_found: u64,
    single_mode_attempted: u64,
    single_mode_succeeded: u64,
    #[serde(serialize_with = "six_decimals")]
    lead_s: f64,
    #[serde(serialize_with = "six_decimals")]
    transition_s: f64,
    #[serde(serialize_with = "six_decimals")]
    single_mode_s: f64,
    #[serde(serialize_with = "six_decimals")]
    collision_s: f64,
    #[serde(serialize_with = "shortest")]
    time_limit_s: f64,
    #[serde(serialize_with = "one_line")]
    failure: String,
    #[serde(default, serialize_with = "six_decimals_or_empty")]
    path_length: Option<f64>,
    #[serde(default)]
    simplified_transitions: Option<u64>,
    #[serde(default, serialize_with = "six_decimals_or_empty")]
    simplified_length: Option<f64>,
    #[serde(default, serialize_with = "six_decimals_or_empty")]
    simplify_s: Option<f64>,
}

fn six_decimals<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
    s.collect_str(&format_args!("{x:.6}"))
}

fn six_decimals_or_empty<S: Serializer>(x: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
    match x {
        Some(x) => six_decimals(x, s),
        None => s.serialize_none(),
    }
}

fn shortest<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
    s.collect_str(x)
}

fn one_line<S: Serializer>(x: &str, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(&x.replace(['\n', '\r'], " "))
}

/// A record to serialize as one row.
struct RowOut<'a>(&'a TrialRecord);

impl Serialize for RowOut<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        Row::serialize(self.0, s)
    }
}

/// A record deserialized from one row.
#[derive(Deserialize)]
struct RowIn(#[serde(with = "Row")] TrialRecord);

/// The csv writer of `trials.csv`: no header of its own (the header is written once, by
/// [`TrialWriter::open`], when the file is new), quoting only where needed.
fn csv_writer<W: Write>(out: W) -> ::csv::Writer<W> {
    ::csv::WriterBuilder::new()
        .has_headers(false)
        .quote_style(::csv::QuoteStyle::Necessary)
        .from_writer(out)
}

/// Why a row did not parse, without the position (the caller reports the line).
fn row_reason(e: &::csv::Error) -> String {
    match e.kind() {
        ::csv::ErrorKind::Deserialize { err, .. } => {
            let column = err
                .field()
                .and_then(|i| COLUMNS.get(usize::try_from(i).ok()?));
            match column {
                Some(c) => format!("{c}: {}", err.kind()),
                None => err.kind().to_string(),
            }
        }
        ::csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => format!("{len} cells, expected {expected_len}"),
        _ => e.to_string(),
    }
}

/// Which header a file has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Layout {
    /// [`COLUMNS`] (or an empty file).
    Current,
    /// The first [`LEGACY_COLUMNS`] of them.
    Legacy,
}

/// One row of a `trials.csv` and the line it starts on (1-based), for messages.
pub type Located = (usize, TrialRecord);

/// Parses the complete lines of a `trials.csv` (header first). Empty lines are skipped.
/// Cells are matched to fields by the header's names, so a legacy file reads with the
/// new columns empty.
fn parse(path: &Path, complete: &[u8]) -> Result<(Vec<Located>, Layout), CsvError> {
    let mut rdr = ::csv::ReaderBuilder::new().from_reader(complete);
    let header = rdr
        .headers()
        .map_err(|e| CsvError::Row {
            path: path.to_owned(),
            line: 1,
            reason: e.to_string(),
        })?
        .clone();
    if header.is_empty() {
        return Ok((Vec::new(), Layout::Current));
    }
    let layout = if header.iter().eq(COLUMNS) {
        Layout::Current
    } else if header.iter().eq(COLUMNS[..LEGACY_COLUMNS].iter().copied()) {
        Layout::Legacy
    } else {
        return Err(CsvError::Header {
            path: path.to_owned(),
        });
    };
    // The line a row starts on, counting empty lines (the crate's own count and position
    // leave out the empty lines before a row).
    let line_at = |p: Option<&::csv::Position>| {
        p.map_or(0, |p| {
            let mut at =
                usize::try_from(p.byte()).map_or(complete.len(), |b| b.min(complete.len()));
            while complete.get(at).is_some_and(|b| matches!(b, b'\n' | b'\r')) {
                at += 1;
            }
            1 + complete[..at].iter().filter(|&&b| b == b'\n').count()
        })
    };
    let row_error = |e: ::csv::Error| CsvError::Row {
        path: path.to_owned(),
        line: line_at(e.position()),
        reason: row_reason(&e),
    };
    let records = rdr
        .records()
        .map(|row| {
            let row = row.map_err(row_error)?;
            let line = line_at(row.position());
            let RowIn(r) = row.deserialize(Some(&header)).map_err(row_error)?;
            Ok((line, r))
        })
        .collect::<Result<_, _>>()?;
    Ok((records, layout))
}

/// The records of `located`, without their lines.
fn unlocated(located: Vec<Located>) -> Vec<TrialRecord> {
    located.into_iter().map(|(_, r)| r).collect()
}

/// The complete lines of `bytes`: all up to the last line break (a last line without one
/// is a write torn by an interruption).
fn complete_lines(bytes: &[u8]) -> &[u8] {
    bytes
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(&bytes[..0], |i| &bytes[..=i])
}

/// Reads the records of a `trials.csv` of this version or of the earlier layout (the
/// published results), without changing the file.
///
/// # Errors
/// [`CsvError`] for I/O, a foreign header or a malformed complete row.
pub fn read_records(path: &Path) -> Result<Vec<TrialRecord>, CsvError> {
    let bytes = std::fs::read(path).map_err(|source| CsvError::Io {
        path: path.to_owned(),
        source,
    })?;
    parse(path, &bytes).map(|(records, _)| unlocated(records))
}

/// Reads the rows of a shard's `trials.csv` for `merge`, each with its line, without
/// changing the file: a torn last line is left out (its trial counts as not run).
///
/// # Errors
/// [`CsvError`] for I/O, a foreign header, a file of the earlier layout
/// ([`CsvError::LegacyHeader`]) or a malformed complete row.
pub fn read_rows(path: &Path) -> Result<Vec<Located>, CsvError> {
    let bytes = std::fs::read(path).map_err(|source| CsvError::Io {
        path: path.to_owned(),
        source,
    })?;
    match parse(path, complete_lines(&bytes))? {
        (_, Layout::Legacy) => Err(CsvError::LegacyHeader {
            path: path.to_owned(),
        }),
        (rows, Layout::Current) => Ok(rows),
    }
}

/// Reads the records of an existing `trials.csv` to resume a run (an empty list when it
/// does not exist). A last line without its line break (a write torn by an interruption)
/// is cut off the file, so appending continues on a clean line.
///
/// # Errors
/// [`CsvError`] for I/O, a foreign header, a file of the earlier layout
/// ([`CsvError::LegacyHeader`]: nothing is cut or appended) or a malformed complete row.
pub fn read_existing(path: &Path) -> Result<Vec<TrialRecord>, CsvError> {
    let io = |source| CsvError::Io {
        path: path.to_owned(),
        source,
    };
    let bytes = match std::fs::read(path) {
        Ok(b) => b,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(io(e)),
    };
    let complete = complete_lines(&bytes);
    let (records, layout) = parse(path, complete)?;
    if layout == Layout::Legacy {
        return Err(CsvError::LegacyHeader {
            path: path.to_owned(),
        });
    }
    if complete.len() != bytes.len() {
        let f = OpenOptions::new().write(true).open(path).map_err(io)?;
        f.set_len(complete.len() as u64).map_err(io)?;
    }
    Ok(unlocated(records))
}

/// Appends rows to `trials.csv`, writing the header first when the file is new or empty.
pub struct TrialWriter {
    path: PathBuf,
    out: ::csv::Writer<File>,
}

impl TrialWriter {
    /// Opens `path` for appending (creating it with the header when needed).
    ///
    /// # Errors
    /// [`CsvError::Io`].
    pub fn open(path: &Path) -> Result<Self, CsvError> {
        let io = |source| CsvError::Io {
            path: path.to_owned(),
            source,
        };
        let f = OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .map_err(io)?;
        let empty = f.metadata().map_err(io)?.len() == 0;
        let mut w = Self {
            path: path.to_owned(),
            out: csv_writer(f),
        };
        if empty {
            let r = w.out.write_record(COLUMNS);
            w.flushed(r)?;
        }
        Ok(w)
    }

    /// Flushes the row just written (so a killed run keeps it) and reports an error of
    /// either step.
    fn flushed(&mut self, written: Result<(), ::csv::Error>) -> Result<(), CsvError> {
        written
            .map_err(io::Error::from)
            .and_then(|()| self.out.flush())
            .map_err(|source| CsvError::Io {
                path: self.path.clone(),
                source,
            })
    }

    /// Appends one record and flushes it to the file.
    ///
    /// # Errors
    /// [`CsvError::Io`].
    pub fn append(&mut self, r: &TrialRecord) -> Result<(), CsvError> {
        let written = self.out.serialize(RowOut(r));
        self.flushed(written)
    }
}

/// The columns in which the rows of `a` and `b` differ, as `trials.csv` writes them.
#[must_use]
pub fn differing_columns(a: &TrialRecord, b: &TrialRecord) -> Vec<&'static str> {
    let cells = |r: &TrialRecord| -> Vec<String> {
        let mut w = csv_writer(Vec::new());
        // Serializing to memory fails only on a bug in the remote derive.
        let _ = w.serialize(RowOut(r));
        let line = w.into_inner().unwrap_or_default();
        let mut rdr = ::csv::ReaderBuilder::new()
            .has_headers(false)
            .from_reader(line.as_slice());
        rdr.records()
            .next()
            .and_then(Result::ok)
            .map(|rec| rec.iter().map(str::to_owned).collect())
            .unwrap_or_default()
    };
    let (x, y) = (cells(a), cells(b));
    COLUMNS
        .iter()
        .enumerate()
        .filter(|&(i, _)| x.get(i) != y.get(i))
        .map(|(_, c)| *c)
        .collect()
}

/// Whether `records` already holds (scene, planner, trial).
#[must_use]
pub fn contains(records: &[TrialRecord], scene: &str, planner: StrategyKind, trial: u32) -> bool {
    records
        .iter()
        .any(|r| r.scene == scene && r.planner == planner && r.trial == trial)
}

/// A sample record for the unit tests of the figures modules.
#[cfg(test)]
pub(crate) mod tests_support {
    use super::*;

    /// A solved, valid record with small made-up numbers.
    pub(crate) fn record(scene: &str, planner: StrategyKind, trial: u32) -> TrialRecord {
        TrialRecord {
            scene: scene.to_owned(),
            planner,
            trial,
            seed: 17,
            solved: true,
            valid: true,
            time_s: 0.25,
            iterations: 10,
            nodes: 5,
            transitions_in_path: 3,
            projections: 100,
            validity_checks: 200,
            newton_steps: 300,
            transitions_attempted: 4,
            transitions_found: 3,
            single_mode_attempted: 3,
            single_mode_succeeded: 3,
            lead_s: 0.01,
            transition_s: 0.1,
            single_mode_s: 0.1,
            collision_s: 0.05,
            time_limit_s: 10.0,
            failure: String::new(),
            path_length: None,
            simplified_transitions: None,
            simplified_length: None,
            simplify_s: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::tests_support::record;
    use super::*;

    /// The rows of `records` as [`TrialWriter`] writes them (no header).
    fn rows(records: &[TrialRecord]) -> String {
        let mut w = csv_writer(Vec::new());
        for r in records {
            w.serialize(RowOut(r)).expect("serializes");
        }
        String::from_utf8(w.into_inner().expect("flushes")).expect("utf-8")
    }

    fn header_line() -> String {
        COLUMNS.join(",") + "\n"
    }

    #[test]
    fn rows_are_written_as_before_the_csv_crate() {
        // Lines written by the hand-made writer this one replaced (quoting only where a
        // cell holds a comma or a quote, six decimals, the limit in its shortest form).
        let cases = [
            (
                "a",
                "",
                0.0,
                20.0,
                "a,uniform,0,17,true,true,0.000000,10,5,3,100,200,300,4,3,3,3,0.000000,0.100000,0.100000,0.050000,20,,,,,",
            ),
            (
                "a",
                "time_limit",
                1.0 / 3.0,
                0.5,
                "a,uniform,0,17,true,true,0.333333,10,5,3,100,200,300,4,3,3,3,0.000000,0.100000,0.100000,0.050000,0.5,time_limit,,,,",
            ),
            (
                "a",
                "internal: bad, \"very\" bad",
                0.25,
                20.0,
                "a,uniform,0,17,true,true,0.250000,10,5,3,100,200,300,4,3,3,3,0.000000,0.100000,0.100000,0.050000,20,\"internal: bad, \"\"very\"\" bad\",,,,",
            ),
            (
                "s,c",
                "a\"b",
                0.25,
                20.0,
                "\"s,c\",uniform,0,17,true,true,0.250000,10,5,3,100,200,300,4,3,3,3,0.000000,0.100000,0.100000,0.050000,20,\"a\"\"b\",,,,",
            ),
            (
                "a",
                " spaced ",
                0.25,
                20.0,
                "a,uniform,0,17,true,true,0.250000,10,5,3,100,200,300,4,3,3,3,0.000000,0.100000,0.100000,0.050000,20, spaced ,,,,",
            ),
            (
                "a",
                "\"lead",
                0.25,
                20.0,
                "a,uniform,0,17,true,true,0.250000,10,5,3,100,200,300,4,3,3,3,0.000000,0.100000,0.100000,0.050000,20,\"\"\"lead\",,,,",
            ),
        ];
        for (scene, failure, time_s, limit, line) in cases {
            let mut r = record(scene, StrategyKind::Uniform, 0);
            r.failure = failure.into();
            r.time_s = time_s;
            r.time_limit_s = limit;
            r.lead_s = 1e-9;
            assert_eq!(rows(std::slice::from_ref(&r)), format!("{line}\n"));
            let back = parse(Path::new("t"), (header_line() + line + "\n").as_bytes());
            let back = unlocated(back.expect("parses").0);
            assert_eq!((&back[0].scene, &back[0].failure), (&r.scene, &r.failure));
            assert_eq!(rows(&back), format!("{line}\n"));
        }
        // A line break would end the row early: it is written as a space.
        let mut r = record("a", StrategyKind::Dijkstra, 3);
        r.failure = "panic: x\ny,\r\nz".into();
        let line = rows(std::slice::from_ref(&r));
        assert!(line.ends_with(",\"panic: x y,  z\",,,,\n"), "{line}");
    }

    /// The file `relative` to the bench crate: its path, text and records, one per line
    /// after the header.
    fn read_back(relative: &str) -> (std::path::PathBuf, String, Vec<TrialRecord>) {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(relative);
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{relative}: {e}"));
        let records = read_records(&path).expect("parses");
        assert_eq!(records.len(), text.lines().count() - 1);
        (path, text, records)
    }

    #[test]
    fn legacy_results_read_back_and_are_not_resumed() {
        // The first 30 rows of the results committed before the simplification columns
        // (benches/results/trials.csv at 81a2a3b): every row reads, with those empty, and
        // the old columns rewrite byte for byte.
        let (path, text, records) = read_back("testdata/legacy-trials.csv");
        assert!(records.iter().all(|r| r.simplified_transitions.is_none()));
        let legacy = |line: &str| {
            line.strip_suffix(",,,,")
                .map(str::to_owned)
                .unwrap_or_else(|| panic!("{line:?}"))
        };
        let old: Vec<String> = rows(&records).lines().map(legacy).collect();
        let head = COLUMNS[..LEGACY_COLUMNS].join(",");
        assert_eq!(format!("{head}\n{}\n", old.join("\n")), text);
        // A run does not append new rows to it.
        assert!(matches!(
            read_existing(&path),
            Err(CsvError::LegacyHeader { .. })
        ));
    }

    #[test]
    fn the_committed_results_read_back_byte_for_byte() {
        // The last full run (docs/RESULTS.md): every row reads, every solved one with its
        // simplification columns, and the rows rewrite byte for byte.
        let (_, text, records) = read_back("results/trials.csv");
        assert!(
            records
                .iter()
                .filter(|r| r.solved)
                .all(|r| r.simplified_transitions.is_some())
        );
        assert_eq!(format!("{}{}", header_line(), rows(&records)), text);
    }

    #[test]
    fn simplification_cells_round_trip() {
        let mut r = record("a", StrategyKind::Augmented, 4);
        r.path_length = Some(12.5);
        r.simplified_transitions = Some(2);
        r.simplified_length = Some(1.0 / 3.0);
        r.simplify_s = Some(0.25);
        let line = rows(std::slice::from_ref(&r));
        assert!(line.ends_with(",12.500000,2,0.333333,0.250000\n"), "{line}");
        let back = parse(Path::new("t"), (header_line() + &line).as_bytes()).expect("parses");
        assert_eq!(back.0[0].1.simplified_transitions, Some(2));
        assert_eq!(back.0[0].1.simplified_length, Some(0.333333));
    }

    #[test]
    fn columns_are_the_serde_field_names() {
        let mut w = ::csv::Writer::from_writer(Vec::new());
        w.serialize(RowOut(&record("a", StrategyKind::Augmented, 1)))
            .expect("serializes");
        let text = String::from_utf8(w.into_inner().expect("flushes")).expect("utf-8");
        assert!(text.starts_with(&header_line()), "{text}");
    }

    #[test]
    fn bad_rows_name_their_line_and_cell() {
        let p = Path::new("t");
        let bad = |row: &str| {
            let text = header_line() + &rows(&[record("a", StrategyKind::Uniform, 0)]) + row;
            match parse(p, text.as_bytes()) {
                Err(CsvError::Row { line, reason, .. }) => (line, reason),
                other => panic!("{other:?}"),
            }
        };
        assert_eq!(bad("a,b\n"), (3, "2 cells, expected 27".to_owned()));
        let (line, reason) =
            bad("a,uniform,x,17,true,true,0,1,1,1,1,1,1,1,1,1,1,0,0,0,0,20,,,,,\n");
        assert_eq!(line, 3);
        assert!(reason.starts_with("trial: "), "{reason}");
        let (_, reason) = bad("a,rrt,0,17,true,true,0,1,1,1,1,1,1,1,1,1,1,0,0,0,0,20,,,,,\n");
        assert!(
            reason.contains("`rrt`") && reason.contains("augmented"),
            "{reason}"
        );
        // Empty lines are skipped.
        let text = header_line() + "\n" + &rows(&[record("a", StrategyKind::Uniform, 0)]);
        assert_eq!(parse(p, text.as_bytes()).expect("parses").0.len(), 1);
    }

    #[test]
    fn resume_reads_back_and_cuts_a_torn_line() {
        let dir = std::env::temp_dir().join(format!("leadplan-csv-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("trials.csv");
        let _ = std::fs::remove_file(&path);
        assert!(read_existing(&path).expect("missing is empty").is_empty());
        {
            let mut w = TrialWriter::open(&path).expect("opens");
            w.append(&record("a", StrategyKind::Uniform, 0))
                .expect("row");
            w.append(&record("a", StrategyKind::Augmented, 1))
                .expect("row");
        }
        // An interrupted write leaves half a row behind.
        let mut f = OpenOptions::new().append(true).open(&path).expect("open");
        write!(f, "a,uniform,2,17,tr").expect("write");
        drop(f);
        let got = read_existing(&path).expect("reads");
        assert_eq!(got.len(), 2);
        assert!(contains(&got, "a", StrategyKind::Augmented, 1));
        assert!(!contains(&got, "a", StrategyKind::Augmented, 0));
        // Appending after the cut continues on a clean line and writes no second header.
        let mut w = TrialWriter::open(&path).expect("reopens");
        w.append(&record("a", StrategyKind::Uniform, 2))
            .expect("row");
        drop(w);
        let got = read_existing(&path).expect("reads");
        assert_eq!(got.len(), 3);
        let text = std::fs::read_to_string(&path).expect("text");
        assert_eq!(text.matches("scene,planner").count(), 1);
        // A foreign header is refused rather than appended to.
        std::fs::write(&path, "x,y\n1,2\n").expect("write");
        assert!(matches!(read_existing(&path), Err(CsvError::Header { .. })));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn merge_reads_rows_with_their_lines_and_leaves_the_file_alone() {
        let dir = std::env::temp_dir().join(format!("leadplan-csv-rows-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("trials.csv");
        let a = record("a", StrategyKind::Uniform, 0);
        let mut b = record("a", StrategyKind::Uniform, 1);
        let text = header_line()
            + &rows(std::slice::from_ref(&a))
            + "\n"
            + &rows(std::slice::from_ref(&b))
            + "a,unif";
        std::fs::write(&path, &text).expect("write");
        let got = read_rows(&path).expect("reads");
        assert_eq!(got, vec![(2, a.clone()), (4, b.clone())]);
        assert_eq!(
            std::fs::read_to_string(&path).expect("text"),
            text,
            "not cut"
        );
        std::fs::write(&path, COLUMNS[..LEGACY_COLUMNS].join(",") + "\n").expect("write");
        assert!(matches!(
            read_rows(&path),
            Err(CsvError::LegacyHeader { .. })
        ));
        let _ = std::fs::remove_dir_all(&dir);

        assert!(differing_columns(&a, &a).is_empty());
        b.trial = 0;
        b.time_s = 0.5;
        b.simplify_s = Some(0.1);
        assert_eq!(differing_columns(&a, &b), vec!["time_s", "simplify_s"]);
    }
}
