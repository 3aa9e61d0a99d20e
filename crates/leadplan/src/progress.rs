//! A progress line on standard error for solves longer than a second, drawn by indicatif:
//! a spinner redrawn in place on a terminal, or one plain line per second when asked for
//! with `--progress` elsewhere (a log, CI).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle, TermLike};
use std::io::{IsTerminal, Write};
use std::time::Duration;

/// Runs `work` while a spinner shows `label` and the elapsed time on standard error: on a
/// terminal after one second (always), elsewhere once a second when `forced`.
pub fn with_progress<T>(forced: bool, label: &str, work: impl FnOnce() -> T) -> T {
    let terminal = std::io::stderr().is_terminal();
    if !terminal && !forced {
        return work();
    }
    let target = if terminal {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::term_like_with_hz(Box::new(LineLog), 1)
    };
    let style = ProgressStyle::with_template("{msg}: {elapsed}")
        .unwrap_or_else(|_| ProgressStyle::default_spinner());
    let spinner = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden())
        .with_style(style)
        .with_message(label.to_string());
    // Shown only after a second, so that quick solves print nothing extra.
    let out = std::thread::scope(|scope| {
        let (done, waiting) = std::sync::mpsc::channel::<()>();
        let spinner = &spinner;
        scope.spawn(move || {
            if waiting.recv_timeout(Duration::from_secs(1)).is_err() {
                spinner.set_draw_target(target);
                spinner.enable_steady_tick(Duration::from_millis(200));
            }
        });
        let out = work();
        let _ = done.send(());
        out
    });
    spinner.finish_and_clear();
    out
}

/// A draw target for standard error that is not a terminal: every redraw is a new line,
/// cursor movement is ignored.
#[derive(Debug)]
struct LineLog;

impl TermLike for LineLog {
    fn width(&self) -> u16 {
        100
    }
    fn move_cursor_up(&self, _n: usize) -> std::io::Result<()> {
        Ok(())
    }
    fn move_cursor_down(&self, _n: usize) -> std::io::Result<()> {
        Ok(())
    }
    fn move_cursor_right(&self, _n: usize) -> std::io::Result<()> {
        Ok(())
    }
    fn move_cursor_left(&self, _n: usize) -> std::io::Result<()> {
        Ok(())
    }
    fn write_line(&self, s: &str) -> std::io::Result<()> {
        writeln!(std::io::stderr().lock(), "{s}")
    }
    fn write_str(&self, s: &str) -> std::io::Result<()> {
        if s.trim().is_empty() {
            return Ok(());
        }
        writeln!(std::io::stderr().lock(), "{s}")
    }
    fn clear_line(&self) -> std::io::Result<()> {
        Ok(())
    }
    fn flush(&self) -> std::io::Result<()> {
        std::io::stderr().flush()
    }
}
