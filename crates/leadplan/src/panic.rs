//! Panics as reports: the one place that turns a caught panic into a message and a panic
//! inside a command into [`Error::Internal`] (exit code 3). [`install_hook`] replaces the
//! default panic output (a backtrace hint) by recording where the panic happened, and
//! [`catch`] puts that place into the error, so the binary prints every error one way.

use crate::error::Error;
use std::any::Any;
use std::cell::RefCell;
use std::panic::{AssertUnwindSafe, catch_unwind};

thread_local! {
    /// Where the last panic on this thread happened (set by the hook of [`install_hook`]).
    static PANIC_LOCATION: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// The message of a panic payload (`&str` or `String`; anything else is "unknown panic").
pub fn message(payload: &(dyn Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string())
}

/// Makes panics silent, remembering only where they happened, for [`catch`] to report. For
/// programs that report panics themselves (the `leadplan` binary).
pub fn install_hook() {
    std::panic::set_hook(Box::new(|info| {
        let at = info
            .location()
            .map(|l| format!("{}:{}", l.file(), l.line()));
        PANIC_LOCATION.with(|slot| *slot.borrow_mut() = at);
    }));
}

/// Runs `work`; a panic inside it becomes [`Error::Internal`] with its message, and with
/// its location when [`install_hook`] was called. A panic is a bug: it is reported, not
/// dumped as a backtrace.
pub fn catch<T>(work: impl FnOnce() -> Result<T, Error>) -> Result<T, Error> {
    match catch_unwind(AssertUnwindSafe(work)) {
        Ok(result) => result,
        Err(payload) => {
            let at = PANIC_LOCATION
                .with(|slot| slot.borrow_mut().take())
                .map(|l| format!(" at {l}"))
                .unwrap_or_default();
            Err(Error::Internal {
                message: format!("panic{at}: {}", message(payload.as_ref())),
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::ExitCode;

    #[test]
    fn a_panic_becomes_an_internal_error_with_its_message_and_place() {
        let hook = std::panic::take_hook();
        install_hook();
        let e = catch::<()>(|| panic!("on purpose {}", 7)).expect_err("caught");
        std::panic::set_hook(hook);
        assert_eq!(e.exit_code(), ExitCode::Internal);
        let report = e.to_string();
        assert!(report.starts_with("error: internal error"), "{report}");
        assert!(
            report.contains("on purpose 7") && report.contains("bug"),
            "{report}"
        );
        assert!(
            report.contains("panic at ") && report.contains("panic.rs:"),
            "{report}"
        );
        assert_eq!(catch(|| Ok::<_, Error>(3)).expect("no panic"), 3);
        assert_eq!(message(&"plain"), "plain");
        assert_eq!(message(&5u8), "unknown panic");
    }
}
