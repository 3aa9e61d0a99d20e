//! Helpers shared by the command-level tests (`cli.rs`, `hostile.rs`): running the built
//! binary, reading its output, scratch folders and the shape of an error report; and those
//! of the contact tests ([`contact`]).
// Each test crate uses its own subset of the helpers.
#![allow(dead_code)]

pub mod contact;
pub mod shipped_3d;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the `leadplan` binary of this build with `args`.
pub fn leadplan(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_leadplan"))
        .args(args)
        .output()
        .expect("run leadplan")
}

/// The exit code (the binary is never killed by a signal in these tests).
pub fn code(o: &Output) -> i32 {
    o.status.code().expect("exit code")
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Standard output as text, after asserting that the run exited with `expected` (both
/// streams are printed when it did not).
pub fn stdout_after(o: &Output, expected: i32) -> String {
    let out = stdout(o);
    assert_eq!(code(o), expected, "{out}{}", stderr(o));
    out
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A fresh folder for one test, named after the test file's `suite` and the test.
pub fn temp(suite: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("leadplan-{suite}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// A path as the `&str` a command line takes.
pub fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// Asserts a readable error report: what, where/fix lines, no panic or debug dump.
pub fn assert_report(o: &Output, expect: &str) {
    let e = stderr(o);
    assert!(e.starts_with("error: "), "not a report:\n{e}");
    assert!(e.contains("  fix:"), "no fix line:\n{e}");
    assert!(e.contains(expect), "expected {expect:?} in:\n{e}");
    assert!(
        !e.contains("panicked") && !e.contains("RUST_BACKTRACE"),
        "{e}"
    );
    assert!(!e.contains(" { "), "looks like a debug dump:\n{e}");
}

/// Asserts that `text` contains every one of `needles`.
pub fn assert_contains(text: &str, needles: &[&str]) {
    for needle in needles {
        assert!(text.contains(needle), "{needle:?} missing:\n{text}");
    }
}
