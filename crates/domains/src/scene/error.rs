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
    /// A robot file named by an `include` cannot be used: missing, including itself, or
    /// nested too deep (located at the `include`).
    #[error("{file}:{line}:{column}: include \"{path}\": {message}")]
    Include {
        /// The including file.
        file: String,
        /// 1-based line of the include.
        line: usize,
        /// 1-based column (in characters) of the include's path.
        column: usize,
        /// The path as written.
        path: String,
        /// What is wrong.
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

impl SceneError {
    /// How to fix this error, as one line for a report's `fix:`: specific to what went
    /// wrong (a collision at the start, an unreachable goal, an unknown name, a number out
    /// of range, a TOML key), not one sentence for every error.
    pub fn fix(&self) -> String {
        match self {
            SceneError::UnknownScene { .. } => "give a shipped scene name (`leadplan scenes` \
                lists them) or the path of a scene TOML file"
                .to_string(),
            SceneError::Io { .. } => "check that the scene file exists and is readable".to_string(),
            SceneError::Parse { message, .. } => parse_fix(message).to_string(),
            SceneError::Include { message, .. } if message.contains("includes itself") => {
                "remove the include that closes the loop: a robot file cannot include a \
                 file that includes it"
                    .to_string()
            }
            SceneError::Include { .. } => "give the path of an existing robot file, relative \
                to the file that includes it (the shipped one is planar-robots/monkey.toml)"
                .to_string(),
            SceneError::Invalid { item, message, .. } => invalid_fix(item, message),
        }
    }
}

/// The fix for a TOML error: an unknown key, a missing key, or the syntax.
fn parse_fix(message: &str) -> &'static str {
    if message.starts_with("[planner]") {
        "use the fields of PlannerConfig with values it accepts (domains/README.md, \
         `[planner]`), e.g. `goal_bias = 0.1` or `[planner.weights]` `cells_per_dim = 10`"
    } else if message.contains("unknown constant") {
        "define the constant under [constants] (or check its spelling); `pi` is built in"
    } else if message.contains("in \"") && message.contains("at character") {
        "fix the expression: numbers, constants and pi with + - * / and parentheses"
    } else if message.contains("unknown field") {
        "remove or rename the key: the keys of every table are listed in domains/README.md"
    } else if message.contains("missing field") {
        "add the missing key (domains/README.md lists the keys every table needs)"
    } else if message.contains("invalid type") || message.contains("invalid length") {
        "give the value the type and length the key takes (domains/README.md)"
    } else {
        "fix the TOML at that line and column (domains/README.md documents the format)"
    }
}

/// The fix for an item that parses but is impossible, from the item and what is wrong.
fn invalid_fix(item: &str, message: &str) -> String {
    let has = |needle: &str| message.contains(needle);
    let fix = if item == "start" && has("in collision") {
        "move the start out of collision: change its joint values (`leadplan render SCENE \
         -o start.svg` draws the start and the obstacles)"
    } else if item == "start" && has("off its leaf") {
        "set the start's joint values so that it lies on its family's leaf (for a grasp, the \
         end-effector on its bar), or start in the family it is on"
    } else if item == "goal" && has("cannot be reached") {
        "add edges, or give a rule a larger reach, so that a path of families leads from the \
         start family to the goal family (`leadplan info SCENE` lists the edges)"
    } else if has("defined twice") {
        "give each item a name of its own"
    } else if has("unknown ") {
        "use a name defined in this file (check the spelling and the section it is in)"
    } else if has("finite number") {
        "write a finite number (no nan or inf)"
    } else if has("must be within") || has("at most") || has("too many") {
        "keep the value within the limit named above (every limit is documented in \
         domains/README.md)"
    } else if has("zero length") || has("must not be zero") {
        "give the segment or axis a length: its two ends must differ"
    } else if item.starts_with("edge") {
        "make every edge lead between two different families of the scene, and give each \
         rule its reach (`bar_reach`, `box_reach`)"
    } else {
        return format!("fix {item} as the message says (domains/README.md documents it)");
    };
    fix.to_string()
}

/// The TOML `text` of file `file` as `T`; syntax and shape errors located by line and
/// column.
pub(crate) fn parse_toml<T: serde::de::DeserializeOwned>(
    text: &str,
    file: &str,
) -> Result<T, SceneError> {
    toml::from_str(text).map_err(|e| {
        let (line, column) = e.span().map_or((1, 1), |s| line_column(text, s.start));
        SceneError::Parse {
            file: file.to_string(),
            line,
            column,
            message: e.message().trim().to_string(),
        }
    })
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

    fn invalid(item: &str, message: &str) -> SceneError {
        SceneError::Invalid {
            file: "s.toml".into(),
            item: item.into(),
            message: message.into(),
        }
    }

    #[test]
    fn fixes_are_specific_to_the_error() {
        let collision = invalid(
            "start",
            "in collision: body 'base' overlaps obstacle 'ledge'",
        );
        assert!(collision.fix().contains("move the start out of collision"));
        let unreachable = invalid(
            "goal",
            "family 'G' cannot be reached from the start family 'S'",
        );
        assert!(
            unreachable
                .fix()
                .contains("`leadplan info SCENE` lists the edges")
        );
        assert!(
            invalid("bar 'B'", "defined twice")
                .fix()
                .contains("a name of its own")
        );
        assert!(
            invalid("goal", "unknown family 'Nope'")
                .fix()
                .contains("name defined in this file")
        );
        let parse = SceneError::Parse {
            file: "s.toml".into(),
            line: 3,
            column: 1,
            message: "unknown field `colour`, expected one of ...".into(),
        };
        assert!(parse.fix().starts_with("remove or rename the key"));
        // No two kinds of error share one fix.
        let fixes = [collision.fix(), unreachable.fix(), parse.fix()];
        assert!(fixes[0] != fixes[1] && fixes[1] != fixes[2]);
        assert!(
            invalid("robot", "something new")
                .fix()
                .starts_with("fix robot as")
        );
    }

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
