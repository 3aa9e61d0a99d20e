//! [`StopFlag`]: a cooperative stop for a solve running on another thread (Ctrl-C in an
//! interactive session, a cancel button). The planner reads it where it checks its wall-
//! clock deadline, between iterations and between lead steps, and ends the search with
//! [`SearchFailure::Stopped`](crate::SearchFailure::Stopped). Reading the flag draws no
//! random number and counts no work, so a run that is never stopped replays bit for bit.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// A shared "please stop" switch: clones share one flag. Raise it from any thread with
/// [`stop`](Self::stop); a planner given a clone
/// ([`Planner::with_stop_flag`](crate::Planner::with_stop_flag)) stops at its next check.
#[derive(Debug, Clone, Default)]
pub struct StopFlag(Arc<AtomicBool>);

impl StopFlag {
    /// A flag that is not raised.
    pub fn new() -> Self {
        Self::default()
    }

    /// Raises the flag: every holder of a clone sees [`is_stopped`](Self::is_stopped).
    pub fn stop(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether the flag has been raised.
    pub fn is_stopped(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clones_share_the_flag_across_threads() {
        let flag = StopFlag::new();
        let other = flag.clone();
        assert!(!other.is_stopped());
        std::thread::spawn(move || flag.stop())
            .join()
            .expect("thread");
        assert!(other.is_stopped());
        assert!(!StopFlag::new().is_stopped(), "a new flag is its own");
    }
}
