//! Scene errors: where a file is malformed (file, line, column) or which item is wrong.

use thiserror::Error;

/// Why a scene could not be loaded.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SceneError {
    /// The file could not be read.
    #[error("{file}: cannot read: {message}")]
    Io {
        /// The path.
        file: String,
        /// The OS error.
        message: String,
    },
    /// Not a shipped scene name, and no such file.
    #[error("unknown scene '{name}' (shipped scenes: {available})")]
    UnknownScene {
        /// What was asked for.
        name: String,
        /// The shipped names, comma separated.
        available: String,
    },
    /// TOML syntax, an unknown key, a missing key or a wrong type.
    #[error("{file}:{line}:{column}: {message}")]
    Parse {
        /// The file.
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column (in characters).
        column: usize,
        /// What the parser said.
        message: String,
    },
    /// The file parses but says something impossible.
    #[error("{file}: {item}: {message}")]
    Invalid {
        /// The file.
        file: String,
        /// The item, e.g. "bar 'Bar2'" or "start".
        item: String,
        /// What is wrong.
        message: String,
    },
}

/// 1-based line and column (in characters) of byte offset `at` in `text`.
pub fn line_column(text: &str, at: usize) -> (usize, usize) {
    let mut at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[start..].chars().count() + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_and_columns() {
        let t = "ab\ncdé\nf";
        assert_eq!(line_column(t, 0), (1, 1));
        assert_eq!(line_column(t, 4), (2, 2));
        assert_eq!(line_column(t, 8), (3, 1));
        assert_eq!(line_column(t, 999), (3, 2));
        // Inside the two-byte 'é': rounds down to its start.
        assert_eq!(line_column(t, 6), (2, 3));
    }
}
