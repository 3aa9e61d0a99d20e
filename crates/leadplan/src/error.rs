//! [`Error`]: every way a command can fail before or around its real work, each with
//! what went wrong, where, and how to fix it, mapped to an [`ExitCode`].

use std::fmt;
use std::path::Path;

/// The documented exit codes of `leadplan`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExitCode {
    /// Solved, valid, or done (0).
    Success = 0,
    /// Not solved, or the plan is invalid (1).
    Failure = 1,
    /// Bad input: usage, a missing or broken file, a plan of another scene, an unwritable
    /// output (2).
    BadInput = 2,
    /// An internal error: a bug (3).
    Internal = 3,
}

impl ExitCode {
    /// The process exit status.
    pub fn code(self) -> u8 {
        self as u8
    }
}

/// Why a command could not do its work, as one readable report.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// The scene could not be found, read or parsed.
    Scene {
        /// The scene argument as given.
        scene: String,
        /// The loader's message (it names the file, line and column or the item).
        message: String,
        /// Whether the scene was not found at all (neither shipped nor a file).
        unknown: bool,
        /// How to fix it (from the loader: specific to what went wrong).
        fix: String,
    },
    /// A file could not be read.
    Read {
        /// What the file is ("plan file", "planner config", ...).
        what: &'static str,
        /// The path.
        path: String,
        /// The OS error.
        message: String,
    },
    /// A file was read but its content is malformed.
    Malformed {
        /// What the file is.
        what: &'static str,
        /// The path (with line and column when known).
        location: String,
        /// What is wrong.
        message: String,
        /// How to fix it.
        fix: String,
    },
    /// A plan file was made for another scene (or another version of it).
    WrongScene {
        /// The plan file.
        plan: String,
        /// The scene and digest the plan names.
        plan_scene: String,
        /// The plan's digest.
        plan_digest: String,
        /// The scene given on the command line.
        given_scene: String,
        /// Its digest.
        given_digest: String,
    },
    /// An output could not be written.
    Write {
        /// What the output is.
        what: &'static str,
        /// The path.
        path: String,
        /// The OS error.
        message: String,
    },
    /// The arguments do not fit together (beyond what clap checks).
    Usage {
        /// What is wrong.
        message: String,
        /// How to fix it.
        fix: String,
    },
    /// The scene cannot be planned on as given (bad start, goal or planner settings).
    Problem {
        /// The scene.
        scene: String,
        /// The planner's message.
        message: String,
    },
    /// The scene has preflight warnings and `--strict` makes them errors.
    Preflight {
        /// The scene.
        scene: String,
        /// The warnings.
        warnings: Vec<multimodal_planner::PreflightWarning>,
    },
    /// A bug: something that must not happen did.
    Internal {
        /// What happened.
        message: String,
    },
}

impl Error {
    /// A read error for `path`.
    pub fn read(what: &'static str, path: &Path, e: &std::io::Error) -> Self {
        Error::Read {
            what,
            path: path.display().to_string(),
            message: e.to_string(),
        }
    }

    /// A write error for `path`.
    pub fn write(what: &'static str, path: &Path, e: &std::io::Error) -> Self {
        Error::Write {
            what,
            path: path.display().to_string(),
            message: e.to_string(),
        }
    }

    /// A JSON file of kind `what` at `file` that does not parse, located at its line and
    /// column when serde knows them.
    pub fn json(what: &'static str, file: &str, e: &serde_json::Error, fix: &str) -> Self {
        Error::Malformed {
            what,
            location: if e.line() > 0 {
                format!("{file}:{}:{}", e.line(), e.column())
            } else {
                file.to_string()
            },
            message: e.to_string(),
            fix: fix.to_string(),
        }
    }

    /// The error for a file of kind `what` at `file` whose `format_version` is `got`, where
    /// this leadplan reads `supported`; `fix` says how to get a current file.
    pub fn format_version(
        what: &'static str,
        file: &str,
        got: u32,
        supported: u32,
        fix: &str,
    ) -> Self {
        Error::Malformed {
            what,
            location: file.to_string(),
            message: format!(
                "format_version {got} is not supported (this leadplan reads version {supported})"
            ),
            fix: fix.to_string(),
        }
    }

    /// The exit code this error ends the process with.
    pub fn exit_code(&self) -> ExitCode {
        match self {
            Error::Internal { .. } => ExitCode::Internal,
            _ => ExitCode::BadInput,
        }
    }

    /// One line: what went wrong.
    pub fn what(&self) -> String {
        match self {
            Error::Scene { scene, .. } => format!("cannot load scene '{scene}'"),
            Error::Read { what, .. } => format!("cannot read the {what}"),
            Error::Malformed { what, .. } => format!("the {what} is malformed"),
            Error::WrongScene {
                plan_scene,
                given_scene,
                ..
            } => {
                if plan_scene == given_scene {
                    format!("the plan was made for another version of scene '{given_scene}'")
                } else {
                    format!("the plan was made for scene '{plan_scene}', not for '{given_scene}'")
                }
            }
            Error::Write { what, .. } => format!("cannot write the {what}"),
            Error::Usage { message, .. } => message.clone(),
            Error::Problem { scene, .. } => format!("scene '{scene}' cannot be planned on"),
            Error::Preflight { scene, warnings } => format!(
                "scene '{scene}' has {} preflight warning(s), errors under --strict",
                warnings.len()
            ),
            Error::Internal { .. } => "internal error".to_string(),
        }
    }

    /// Where: the file, item or scene concerned.
    pub fn location(&self) -> Option<String> {
        match self {
            Error::Scene { .. } | Error::Usage { .. } | Error::Internal { .. } => None,
            Error::Read { path, .. } | Error::Write { path, .. } => Some(path.clone()),
            Error::Malformed { location, .. } => Some(location.clone()),
            Error::WrongScene { plan, .. } => Some(plan.clone()),
            Error::Problem { scene, .. } | Error::Preflight { scene, .. } => Some(scene.clone()),
        }
    }

    /// The detail: the underlying message.
    pub fn cause(&self) -> Option<String> {
        match self {
            Error::Scene { message, .. }
            | Error::Read { message, .. }
            | Error::Malformed { message, .. }
            | Error::Write { message, .. }
            | Error::Problem { message, .. }
            | Error::Internal { message } => Some(message.clone()),
            Error::WrongScene {
                plan_scene,
                plan_digest,
                given_scene,
                given_digest,
                ..
            } => Some(format!(
                "plan: scene '{plan_scene}', digest {plan_digest}; given: scene \
                 '{given_scene}', digest {given_digest}"
            )),
            Error::Preflight { warnings, .. } => Some(
                warnings
                    .iter()
                    .map(ToString::to_string)
                    .collect::<Vec<_>>()
                    .join("\n"),
            ),
            Error::Usage { .. } => None,
        }
    }

    /// How to fix it.
    pub fn fix(&self) -> String {
        match self {
            Error::Scene { fix, .. } => fix.clone(),
            Error::Read { .. } => "check that the path exists and is readable".to_string(),
            Error::Malformed { fix, .. } | Error::Usage { fix, .. } => fix.clone(),
            Error::WrongScene { .. } => "validate against the scene the plan was solved on, or \
                 solve this scene again with `leadplan solve <scene> --plan FILE`"
                .to_string(),
            Error::Write { .. } => {
                "check that the folder exists and is writable, or choose another path".to_string()
            }
            Error::Problem { .. } => "fix the scene's start or goal, or the planner settings \
                 named above (see `leadplan solve --help`)"
                .to_string(),
            Error::Preflight { warnings, .. } => {
                let fixes: Vec<String> = warnings.iter().map(|w| w.fix()).collect();
                format!("{} (or drop --strict)", fixes.join("; "))
            }
            Error::Internal { .. } => "this is a bug in leadplan: please report it with the \
                 command line that caused it"
                .to_string(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "error: {}", self.what())?;
        if let Some(at) = self.location() {
            writeln!(f, "  where: {at}")?;
        }
        if let Some(cause) = self.cause() {
            let mut lines = cause.lines();
            if let Some(first) = lines.next() {
                writeln!(f, "  cause: {first}")?;
            }
            for line in lines {
                writeln!(f, "         {line}")?;
            }
        }
        write!(f, "  fix:   {}", self.fix())
    }
}

impl std::error::Error for Error {}
