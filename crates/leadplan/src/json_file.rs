//! The versioned JSON files leadplan writes and reads back (plan files, run reports): one
//! reader that parses, checks the format version and locates every error in the file.

use crate::error::Error;
use crate::plan_file::FORMAT_VERSION;
use crate::run_report::RUN_REPORT_VERSION;
use serde::de::DeserializeOwned;
use std::path::Path;

/// What a kind of file is called, the version this leadplan reads, and how to get a good one.
pub(crate) struct JsonKind {
    /// The file's kind in errors ("plan file").
    pub what: &'static str,
    /// The format version this leadplan writes and reads.
    pub version: u32,
    /// The fix for a file that does not parse.
    pub written_by: &'static str,
    /// The fix for a file of another version.
    pub refresh: &'static str,
}

/// Plan files (`leadplan solve --plan`).
pub(crate) const PLAN_FILE: JsonKind = JsonKind {
    what: "plan file",
    version: FORMAT_VERSION,
    written_by: "give a file written by `leadplan solve <scene> --plan FILE`",
    refresh: "solve again with this leadplan to write a current plan file",
};

/// Run reports (`leadplan solve --report`).
pub(crate) const RUN_REPORT: JsonKind = JsonKind {
    what: "run report",
    version: RUN_REPORT_VERSION,
    written_by: "give a file written by `leadplan solve <scene> --report FILE`",
    refresh: "solve again with this leadplan and --report",
};

/// The one field every versioned file has, read before the rest: a file of another
/// version is reported as such, not as whatever of its content this version cannot parse.
#[derive(serde::Deserialize)]
struct VersionProbe {
    format_version: u32,
}

/// Parses `text` (named `file` in errors) as a file of `kind`.
pub(crate) fn parse<T: DeserializeOwned>(
    kind: &JsonKind,
    text: &str,
    file: &str,
) -> Result<T, Error> {
    let json = |e: serde_json::Error| Error::json(kind.what, file, &e, kind.written_by);
    let probe: VersionProbe = serde_json::from_str(text).map_err(json)?;
    if probe.format_version != kind.version {
        return Err(Error::format_version(
            kind.what,
            file,
            probe.format_version,
            kind.version,
            kind.refresh,
        ));
    }
    serde_json::from_str(text).map_err(json)
}

/// Reads and parses the file of `kind` at `path`.
pub(crate) fn read<T: DeserializeOwned>(kind: &JsonKind, path: &Path) -> Result<T, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::read(kind.what, path, &e))?;
    parse(kind, &text, &path.display().to_string())
}
