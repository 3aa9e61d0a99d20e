//! The plumbing the fuzz harnesses share (`crates/leadplan/tests/fuzz.rs`,
//! `crates/robot3d/tests/urdf_fuzz.rs`): how many cases, which seed, the proptest runner
//! made from them, and the memory guard. Included by path (`#[path] mod fuzz_runner;`), so
//! that no crate depends on another for its tests; it needs only proptest.
//!
//! `LEADPLAN_FUZZ_CASES` sets the cases per file kind (default 96, seconds in
//! `cargo test --release`; the long mode of issue 18 is 100000), `LEADPLAN_FUZZ_SEED` the
//! stream (default 18).

use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

/// The process's peak resident set may not pass this (1.5 GiB).
pub const MEMORY_BUDGET_KB: u64 = 3 << 19;

/// Cases per file kind.
pub fn cases() -> u32 {
    std::env::var("LEADPLAN_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(96)
}

/// The seed of the stream of cases (before the per-kind salt).
pub fn seed() -> u64 {
    std::env::var("LEADPLAN_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(18)
}

/// A runner of [`cases`] cases from [`seed`] `^ salt` (one salt per file kind), so the
/// normal run is reproducible and each kind has its own stream.
pub fn runner(salt: u64) -> TestRunner {
    let mut bytes = [0u8; 32];
    bytes[..8].copy_from_slice(&(seed() ^ salt).to_le_bytes());
    TestRunner::new_with_rng(
        Config {
            cases: cases(),
            failure_persistence: None,
            ..Config::default()
        },
        TestRng::from_seed(RngAlgorithm::ChaCha, &bytes),
    )
}

/// The peak resident set of this process in KiB, where the system says.
pub fn peak_rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Whether the peak resident set is within [`MEMORY_BUDGET_KB`] (true where the system
/// does not say), with the peak for the message.
pub fn memory_ok() -> (bool, u64) {
    match peak_rss_kb() {
        Some(kb) => (kb <= MEMORY_BUDGET_KB, kb),
        None => (true, 0),
    }
}
