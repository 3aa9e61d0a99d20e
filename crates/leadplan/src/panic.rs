//! Panics as reports: the one place that turns a caught panic's payload into a message and
//! a panic inside a command into [`Error::Internal`] (exit code 3).

use crate::error::Error;
use std::any::Any;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// The message of a panic payload (`&str` or `String`; anything else is "unknown panic").
pub fn message(payload: &(dyn Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string())
}

/// Runs `work`; a panic inside it becomes [`Error::Internal`] with its message. (A panic is
/// a bug: it is reported, not dumped as a backtrace. The binary's panic hook prints the
/// location; this keeps the process alive to exit with code 3.)
pub fn catch<T>(work: impl FnOnce() -> Result<T, Error>) -> Result<T, Error> {
    match catch_unwind(AssertUnwindSafe(work)) {
        Ok(result) => result,
        Err(payload) => Err(Error::Internal {
            message: format!("panic: {}", message(payload.as_ref())),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::ExitCode;

    #[test]
    fn a_panic_becomes_an_internal_error_with_its_message() {
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let e = catch::<()>(|| panic!("on purpose {}", 7)).expect_err("caught");
        std::panic::set_hook(hook);
        assert_eq!(e.exit_code(), ExitCode::Internal);
        let report = e.to_string();
        assert!(report.starts_with("error: internal error"), "{report}");
        assert!(
            report.contains("on purpose 7") && report.contains("bug"),
            "{report}"
        );
        assert_eq!(catch(|| Ok::<_, Error>(3)).expect("no panic"), 3);
        assert_eq!(message(&"plain"), "plain");
        assert_eq!(message(&5u8), "unknown panic");
    }
}
