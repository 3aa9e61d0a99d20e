//! [`SimplifyError`]: why a path cannot be simplified (it is not a valid path of the
//! problem, or the settings are unusable). Simplification never panics on its input.

use crate::validate::Violation;
use thiserror::Error;

/// Why the simplifier refused its input. A path that can be simplified but not improved
/// is not an error: it comes back unchanged.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimplifyError {
    /// The input path does not pass the independent validator for this problem: it is not
    /// valid, or it was planned for another problem (another scene or query).
    #[error("the path to simplify is not a valid path of this problem: {violation}")]
    InvalidPath {
        /// The validator's first violation.
        violation: Violation,
    },
    /// A [`SimplifyConfig`](super::SimplifyConfig) field is unusable.
    #[error("simplifier setting {field}: {detail}")]
    Config {
        /// The field.
        field: &'static str,
        /// What is wrong with it.
        detail: String,
    },
    /// The experience given to simplify on holds roadmaps grown with other single-mode
    /// settings than the planner's.
    #[error(
        "the experience's roadmaps were grown with other single-mode settings than the planner's"
    )]
    Experience,
}
