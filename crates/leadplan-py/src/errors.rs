//! The Python exceptions of the module and the one mapping from [`leadplan::Error`] (and
//! from panics) to them, so that bad input always raises and never ends the interpreter.
//!
//! | Rust | Python |
//! |---|---|
//! | `Error::Scene`, `Error::Problem`, `Error::Preflight` | `leadplan.SceneError` (a `ValueError`) |
//! | `Error::Usage`, `Error::Malformed`, `Error::WrongScene` | `ValueError` |
//! | `Error::Read`, `Error::Write` | `OSError` |
//! | `Error::Internal`, a caught panic | `RuntimeError` (a bug) |
//! | the validator's verdict | `leadplan.InvalidPlan` |
//!
//! The message is the command's report without its `error: ` prefix: what, then the
//! `where:` (file, line and column or item), `cause:` and `fix:` lines.

use leadplan::Error;
use pyo3::PyErr;
use pyo3::exceptions::{PyException, PyOSError, PyRuntimeError, PyValueError};

pyo3::create_exception!(
    leadplan,
    SceneError,
    PyValueError,
    "A scene that cannot be loaded or planned on: unknown name, unreadable file, malformed \
     TOML (the message names the file, line and column) or an impossible item, start or goal."
);

pyo3::create_exception!(
    leadplan,
    InvalidPlan,
    PyException,
    "The independent validator rejected a plan: the message is its first violation (or says \
     that the plan holds no path)."
);

/// The Python exception for `e`.
pub fn to_py(e: Error) -> PyErr {
    let report = e.to_string();
    let message = report
        .strip_prefix("error: ")
        .unwrap_or(&report)
        .to_string();
    match e {
        Error::Scene { .. } | Error::Problem { .. } | Error::Preflight { .. } => {
            SceneError::new_err(message)
        }
        Error::Usage { .. } | Error::Malformed { .. } | Error::WrongScene { .. } => {
            PyValueError::new_err(message)
        }
        Error::Read { .. } | Error::Write { .. } => PyOSError::new_err(message),
        Error::Internal { .. } => PyRuntimeError::new_err(message),
    }
}

/// Runs `work` (Rust only, no Python objects), turning its error and any panic into the
/// Python exception.
pub fn guarded<T>(work: impl FnOnce() -> Result<T, Error>) -> Result<T, PyErr> {
    leadplan::panic::catch(work).map_err(to_py)
}

/// A `ValueError` for a bad argument.
pub fn bad_argument(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}
