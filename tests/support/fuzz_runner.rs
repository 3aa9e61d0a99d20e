//! The plumbing the fuzz harnesses share (`crates/leadplan/tests/fuzz.rs`,
//! `crates/robot3d/tests/urdf_fuzz.rs`): how many cases, which seed, the proptest runner
//! made from them, the shape of a mutation and its strategy, and the memory guard. Included by path (`#[path] mod fuzz_runner;`), so
//! that no crate depends on another for its tests; it needs only proptest.
//!
//! `LEADPLAN_FUZZ_CASES` sets the cases per file kind (default 96, seconds in
//! `cargo test --release`; the long mode of issue 18 is 100000), `LEADPLAN_FUZZ_SEED` the
//! stream (default 18).

use proptest::prelude::*;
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

/// One mutation: what to do (`kind`, the harness's own numbering), where (an index into
/// the candidate nodes, modulo their number) and with which value (an index into the
/// harness's values or the file's names).
#[derive(Debug, Clone, Copy)]
pub struct Mutation {
    pub kind: u8,
    pub at: usize,
    pub with: usize,
}

/// One to four mutations of `kinds` kinds (0 to `kinds - 1`), applied in order.
pub fn mutations(kinds: u8) -> impl Strategy<Value = Vec<Mutation>> {
    prop::collection::vec(
        (0..kinds, any::<usize>(), any::<usize>()).prop_map(|(kind, at, with)| Mutation {
            kind,
            at,
            with,
        }),
        1..5,
    )
}

/// Paths (child indices from `root`) to every node of a tree that `pick` accepts, in
/// document order (preorder); `children` lists a node's children.
pub fn paths<'t, T>(
    root: &'t T,
    children: &dyn Fn(&'t T) -> Vec<&'t T>,
    pick: &dyn Fn(&T) -> bool,
) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut stack = vec![(root, Vec::new())];
    while let Some((node, path)) = stack.pop() {
        if pick(node) {
            out.push(path.clone());
        }
        for (i, c) in children(node).into_iter().enumerate().rev() {
            let mut p = path.clone();
            p.push(i);
            stack.push((c, p));
        }
    }
    out
}

/// A shipped document of a file kind: its name, the document, the names it holds.
pub type Document<D> = (String, D, Vec<String>);

/// Runs [`cases`] cases over `docs` on the [`runner`] of `salt`: each picks a document,
/// [`mutations`] of `kinds` kinds and a value of `extra`, and `case` says whether the
/// mutant was accepted (or fails the property). Panics with `what` and the shrunk case on
/// a failure, and when no mutant was accepted in a run of 20 or more (a harness whose
/// every mutant is refused tests only the refusals).
pub fn fuzz_documents<D, S: Strategy>(
    what: &str,
    salt: u64,
    docs: &[Document<D>],
    kinds: u8,
    extra: S,
    case: impl Fn(&str, &D, &[String], &[Mutation], S::Value) -> Result<bool, TestCaseError>,
) {
    let accepted = std::sync::atomic::AtomicU32::new(0);
    let strategy = (0..docs.len(), mutations(kinds), extra);
    runner(salt)
        .run(&strategy, |(which, muts, extra)| {
            let (name, doc, names) = &docs[which];
            if case(name, doc, names, &muts, extra)? {
                accepted.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("a fuzzed {what} crashed, hung or broke a limit: {e}"));
    let accepted = accepted.into_inner();
    eprintln!("fuzzed {what}: {accepted} of {} accepted", cases());
    assert!(accepted > 0 || cases() < 20, "no mutated {what} loaded");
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
