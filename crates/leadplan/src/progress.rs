//! A progress line on standard error for solves longer than a second: redrawn in place on
//! a terminal, or one line per second when asked for with `--progress` elsewhere.

use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Runs `work` while a helper thread shows `label` and the elapsed time on standard error:
/// on a terminal after one second (always), elsewhere once a second when `forced`.
pub fn with_progress<T>(forced: bool, label: &str, work: impl FnOnce() -> T) -> T {
    let terminal = std::io::stderr().is_terminal();
    if !terminal && !forced {
        return work();
    }
    let done = AtomicBool::new(false);
    let started = Instant::now();
    std::thread::scope(|scope| {
        let ticker = scope.spawn(|| {
            let mut shown = false;
            let mut last_line = 0u64;
            while !done.load(Ordering::Acquire) {
                std::thread::park_timeout(Duration::from_millis(200));
                if done.load(Ordering::Acquire) {
                    break;
                }
                let t = started.elapsed();
                if t < Duration::from_secs(1) {
                    continue;
                }
                let mut err = std::io::stderr().lock();
                if terminal {
                    let _ = write!(err, "\r{label}: {:.1} s", t.as_secs_f64());
                    shown = true;
                } else if t.as_secs() > last_line {
                    last_line = t.as_secs();
                    let _ = writeln!(err, "{label}: {} s", t.as_secs());
                }
                let _ = err.flush();
            }
            if shown {
                let mut err = std::io::stderr().lock();
                let _ = write!(err, "\r\x1b[2K");
                let _ = err.flush();
            }
        });
        let out = work();
        done.store(true, Ordering::Release);
        ticker.thread().unpark();
        out
    })
}
