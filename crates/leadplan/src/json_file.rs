//! The versioned JSON files leadplan writes and reads back (plan files, run reports): one
//! reader that parses, checks the format version and locates every error in the file.

use crate::error::Error;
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

/// A file with a `format_version` field.
pub(crate) trait Versioned {
    /// Its format version.
    fn format_version(&self) -> u32;
}

/// Parses `text` (named `file` in errors) as a file of `kind`.
pub(crate) fn parse<T: DeserializeOwned + Versioned>(
    kind: &JsonKind,
    text: &str,
    file: &str,
) -> Result<T, Error> {
    let value: T = serde_json::from_str(text)
        .map_err(|e| Error::json(kind.what, file, &e, kind.written_by))?;
    if value.format_version() != kind.version {
        return Err(Error::format_version(
            kind.what,
            file,
            value.format_version(),
            kind.version,
            kind.refresh,
        ));
    }
    Ok(value)
}

/// Reads and parses the file of `kind` at `path`.
pub(crate) fn read<T: DeserializeOwned + Versioned>(
    kind: &JsonKind,
    path: &Path,
) -> Result<T, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::read(kind.what, path, &e))?;
    parse(kind, &text, &path.display().to_string())
}
