//! Running long Rust work off the interpreter: the work runs on its own thread while the
//! calling thread, detached from Python (other Python threads run meanwhile), wakes every
//! [`POLL`] to run Python's signal handlers. When one raises (Ctrl-C: `KeyboardInterrupt`)
//! the [`StopFlag`] is raised, the work ends at its next check and the exception
//! propagates. A panic on the work thread comes back as the work's own error.

use leadplan::StopFlag;
use pyo3::prelude::*;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::{Condvar, Mutex, PoisonError};
use std::thread;
use std::time::Duration;

/// How often the calling thread looks for signals while the work runs.
pub const POLL: Duration = Duration::from_millis(50);

/// A caught panic's payload.
type Panic = Box<dyn std::any::Any + Send>;

/// Runs `work` on a new thread, watching for signals every [`POLL`]; raises `stop` (which
/// `work` must watch) when a signal handler raises, waits for `work` to end, and returns
/// that exception. `on_panic` turns a panic of `work` into its result.
pub fn run<T: Send>(
    py: Python<'_>,
    stop: &StopFlag,
    work: impl FnOnce() -> T + Send,
    on_panic: impl FnOnce(Panic) -> T,
) -> PyResult<T> {
    let slot = Slot::default();
    let result = thread::scope(|scope| {
        scope.spawn(|| slot.put(catch_unwind(AssertUnwindSafe(work))));
        loop {
            if let Some(done) = py.detach(|| slot.take_within(POLL)) {
                return Ok(done);
            }
            if let Err(signal) = py.check_signals() {
                stop.stop();
                // The work stops at its next check: wait for it without holding Python.
                let _ = py.detach(|| slot.take());
                return Err(signal);
            }
        }
    })?;
    Ok(result.unwrap_or_else(on_panic))
}

/// A one-value hand-over between the work thread and the caller.
struct Slot<T> {
    value: Mutex<Option<T>>,
    ready: Condvar,
}

impl<T> Default for Slot<T> {
    fn default() -> Self {
        Self {
            value: Mutex::new(None),
            ready: Condvar::new(),
        }
    }
}

impl<T> Slot<T> {
    fn put(&self, value: T) {
        *self.value.lock().unwrap_or_else(PoisonError::into_inner) = Some(value);
        self.ready.notify_all();
    }

    /// The value, if it arrives within `timeout`.
    fn take_within(&self, timeout: Duration) -> Option<T> {
        let guard = self.value.lock().unwrap_or_else(PoisonError::into_inner);
        let (mut guard, _) = self
            .ready
            .wait_timeout_while(guard, timeout, |v| v.is_none())
            .unwrap_or_else(PoisonError::into_inner);
        guard.take()
    }

    /// The value, waiting as long as it takes.
    fn take(&self) -> Option<T> {
        let guard = self.value.lock().unwrap_or_else(PoisonError::into_inner);
        let mut guard = self
            .ready
            .wait_while(guard, |v| v.is_none())
            .unwrap_or_else(PoisonError::into_inner);
        guard.take()
    }
}
