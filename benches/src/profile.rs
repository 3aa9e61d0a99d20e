//! Measuring where a trial's time goes: [`CollisionTimer`] wraps a problem and times its
//! validity checks (the planner itself times lead queries, transition sampling and
//! single-mode planning), and [`peak_rss_mib`] reads the process's peak resident memory.

use multimodal_planner::{Mode, MultiModalProblem, Task};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// Every how many validity checks [`CollisionTimer`] reads the clock: one in
/// `TIMED_EVERY`, its time counted `TIMED_EVERY` times.
pub const TIMED_EVERY: u64 = 8;

/// A problem that forwards everything to `inner` and estimates the wall-clock time spent in
/// [`is_valid`](MultiModalProblem::is_valid) (collision checking). One per trial: the
/// counters are atomics only so that the wrapper is `Sync`, never contended. The two
/// clock reads cost about 40 ns, 5% of a cluttered trial when every check was timed: so
/// only one check in [`TIMED_EVERY`] is (the 1st, 9th, ...), and its time stands for
/// the [`TIMED_EVERY`] checks around it. The calls themselves are all counted.
pub struct CollisionTimer<'a, P: MultiModalProblem + ?Sized> {
    inner: &'a P,
    nanos: AtomicU64,
    calls: AtomicU64,
}

impl<'a, P: MultiModalProblem + ?Sized> CollisionTimer<'a, P> {
    /// Wraps `inner` with zeroed counters.
    pub fn new(inner: &'a P) -> Self {
        Self {
            inner,
            nanos: AtomicU64::new(0),
            calls: AtomicU64::new(0),
        }
    }

    /// Time spent in validity checks so far (estimated from the timed ones).
    pub fn time(&self) -> Duration {
        Duration::from_nanos(self.nanos.load(Ordering::Relaxed))
    }

    /// Validity checks so far.
    pub fn calls(&self) -> u64 {
        self.calls.load(Ordering::Relaxed)
    }
}

impl<P: MultiModalProblem + ?Sized> MultiModalProblem for CollisionTimer<'_, P> {
    multimodal_planner::forward_domain!(inner);
    fn is_valid(&self, q: &[f64], mode: &Mode) -> bool {
        if self.calls.fetch_add(1, Ordering::Relaxed) % TIMED_EVERY != 0 {
            return self.inner.is_valid(q, mode);
        }
        let t = Instant::now();
        let valid = self.inner.is_valid(q, mode);
        let ns = u64::try_from(t.elapsed().as_nanos()).unwrap_or(u64::MAX);
        self.nanos
            .fetch_add(ns.saturating_mul(TIMED_EVERY), Ordering::Relaxed);
        valid
    }
    fn task(&self) -> &Task {
        self.inner.task()
    }
}

/// The peak resident set size of this process in MiB (`VmHWM` of `/proc/self/status`),
/// or `None` where that file does not exist (not Linux).
#[must_use]
pub fn peak_rss_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::toy::ToyLines;

    #[test]
    fn counts_checks_and_forwards() {
        let toy = ToyLines::new();
        let timed = CollisionTimer::new(&toy);
        assert_eq!(timed.name(), toy.name());
        assert!(timed.is_valid(&[0.1, 0.1], toy.start_mode()));
        assert!(!timed.is_valid(&[0.5, 0.1], toy.start_mode()));
        assert_eq!(timed.calls(), 2);
        // Only the first of every TIMED_EVERY checks reads the clock, counted that often.
        let first = timed.time();
        assert_eq!(first.as_nanos() % u128::from(TIMED_EVERY), 0);
        for _ in 2..TIMED_EVERY {
            assert!(timed.is_valid(&[0.1, 0.1], toy.start_mode()));
        }
        assert_eq!((timed.time(), timed.calls()), (first, TIMED_EVERY));
        if cfg!(target_os = "linux") {
            assert!(peak_rss_mib().is_some_and(|m| m > 0.0));
        }
    }
}
