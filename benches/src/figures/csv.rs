//! `trials.csv`: one row per finished trial, in a fixed column order. The writer appends
//! and flushes each row as it arrives, so an interrupted run keeps every finished trial;
//! the reader loads an existing file (dropping a torn last line) so a rerun can skip what
//! is done.

use super::trial::TrialRecord;
use multimodal_planner::StrategyKind;
use std::fs::{File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// The columns of `trials.csv`, in order.
pub const COLUMNS: [&str; 23] = [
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
];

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

/// Quotes a field when it holds a comma, a quote or a line break.
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\"").replace(['\n', '\r'], " "))
    } else {
        s.to_owned()
    }
}

/// Splits one CSV line (RFC 4180 quoting, no embedded line breaks).
fn split_line(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', true) => quoted = false,
            ('"', false) if cur.is_empty() => quoted = true,
            (',', false) => out.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    out.push(cur);
    out
}

/// The CSV line of a record (no line break).
#[must_use]
pub fn to_line(r: &TrialRecord) -> String {
    let cells = [
        field(&r.scene),
        r.planner.name().to_owned(),
        r.trial.to_string(),
        r.seed.to_string(),
        r.solved.to_string(),
        r.valid.to_string(),
        format!("{:.6}", r.time_s),
        r.iterations.to_string(),
        r.nodes.to_string(),
        r.transitions_in_path.to_string(),
        r.projections.to_string(),
        r.validity_checks.to_string(),
        r.newton_steps.to_string(),
        r.transitions_attempted.to_string(),
        r.transitions_found.to_string(),
        r.single_mode_attempted.to_string(),
        r.single_mode_succeeded.to_string(),
        format!("{:.6}", r.lead_s),
        format!("{:.6}", r.transition_s),
        format!("{:.6}", r.single_mode_s),
        format!("{:.6}", r.collision_s),
        format!("{}", r.time_limit_s),
        field(&r.failure),
    ];
    cells.join(",")
}

/// Parses one data line.
///
/// # Errors
/// A description of the first bad cell.
pub fn from_line(line: &str) -> Result<TrialRecord, String> {
    let c = split_line(line);
    if c.len() != COLUMNS.len() {
        return Err(format!("{} cells, expected {}", c.len(), COLUMNS.len()));
    }
    fn num<T: std::str::FromStr>(c: &[String], i: usize) -> Result<T, String> {
        c[i].parse()
            .map_err(|_| format!("{}: cannot parse {:?}", COLUMNS[i], c[i]))
    }
    Ok(TrialRecord {
        scene: c[0].clone(),
        planner: c[1].parse().map_err(|e| format!("planner: {e}"))?,
        trial: num(&c, 2)?,
        seed: num(&c, 3)?,
        solved: num(&c, 4)?,
        valid: num(&c, 5)?,
        time_s: num(&c, 6)?,
        iterations: num(&c, 7)?,
        nodes: num(&c, 8)?,
        transitions_in_path: num(&c, 9)?,
        projections: num(&c, 10)?,
        validity_checks: num(&c, 11)?,
        newton_steps: num(&c, 12)?,
        transitions_attempted: num(&c, 13)?,
        transitions_found: num(&c, 14)?,
        single_mode_attempted: num(&c, 15)?,
        single_mode_succeeded: num(&c, 16)?,
        lead_s: num(&c, 17)?,
        transition_s: num(&c, 18)?,
        single_mode_s: num(&c, 19)?,
        collision_s: num(&c, 20)?,
        time_limit_s: num(&c, 21)?,
        failure: c[22].clone(),
    })
}

/// Reads the records of an existing `trials.csv` (an empty list when it does not exist).
/// A last line without its line break (a write torn by an interruption) is cut off the
/// file, so appending continues on a clean line.
///
/// # Errors
/// [`CsvError`] for I/O, a foreign header or a malformed complete row.
pub fn read_existing(path: &Path) -> Result<Vec<TrialRecord>, CsvError> {
    let io = |source| CsvError::Io {
        path: path.to_owned(),
        source,
    };
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(io(e)),
    };
    let complete = match text.rfind('\n') {
        Some(i) => &text[..=i],
        None => "",
    };
    if complete.len() != text.len() {
        let f = OpenOptions::new().write(true).open(path).map_err(io)?;
        f.set_len(complete.len() as u64).map_err(io)?;
    }
    let mut lines = complete.lines();
    match lines.next() {
        None => return Ok(Vec::new()),
        Some(h) if h == COLUMNS.join(",") => {}
        Some(_) => {
            return Err(CsvError::Header {
                path: path.to_owned(),
            });
        }
    }
    let mut out = Vec::new();
    for (i, line) in lines.enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        out.push(from_line(line).map_err(|reason| CsvError::Row {
            path: path.to_owned(),
            line: i + 2,
            reason,
        })?);
    }
    Ok(out)
}

/// Appends rows to `trials.csv`, writing the header first when the file is new or empty.
pub struct TrialWriter {
    path: PathBuf,
    out: BufWriter<File>,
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
            out: BufWriter::new(f),
        };
        if empty {
            w.write_raw(&COLUMNS.join(","))?;
        }
        Ok(w)
    }

    fn write_raw(&mut self, line: &str) -> Result<(), CsvError> {
        let r = writeln!(self.out, "{line}").and_then(|()| self.out.flush());
        r.map_err(|source| CsvError::Io {
            path: self.path.clone(),
            source,
        })
    }

    /// Appends one record and flushes it to the file.
    ///
    /// # Errors
    /// [`CsvError::Io`].
    pub fn append(&mut self, r: &TrialRecord) -> Result<(), CsvError> {
        self.write_raw(&to_line(r))
    }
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
        }
    }
}

#[cfg(test)]
mod tests {
    use super::tests_support::record;
    use super::*;

    #[test]
    fn line_round_trips_with_quoting() {
        let mut r = record("a", StrategyKind::Dijkstra, 3);
        r.failure = "internal: bad, \"very\" bad".into();
        let back = from_line(&to_line(&r)).expect("parses");
        assert_eq!(back, r);
        assert!(from_line("a,b").is_err());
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
}
