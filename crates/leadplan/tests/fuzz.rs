//! A structure-aware fuzz harness on the stable toolchain, as proptest properties: every
//! file kind the project reads (scene TOML, plan JSON, weights JSON) is taken from a real
//! one (the shipped scenes, a plan and the weights of a solve) and mutated where it has
//! structure: a number replaced by an edge value (0, -1, 1024, u32::MAX, 1e6 + 1, 1e50,
//! 1e308, NaN, ±inf, ...) or scaled by 1e7, an array element duplicated or removed, a key
//! removed or added, a name swapped for another name of the file.
//!
//! The property for every case: no panic (a panic becomes `Error::Internal`, exit 3, through
//! `leadplan::panic::catch`, as in the binary), no internal error, and bounded time (a load
//! or read under 2 s; a solve of an accepted scene, given 0.05 s, back within 0.5 s more)
//! and memory (the process's peak resident set, read from `/proc/self/status` where there
//! is one, under 1.5 GiB).
//!
//! Cases per file kind: `LEADPLAN_FUZZ_CASES` (default 96: a few hundred in all, seconds in
//! `cargo test --release`). The long mode of issue 18 is
//! `LEADPLAN_FUZZ_CASES=100000 cargo test --release -p leadplan --test fuzz` (hours; see
//! `crates/leadplan/README.md`). A failing case is printed by proptest with the mutations
//! that made it, and `LEADPLAN_FUZZ_SEED` picks another stream of cases.

use leadplan::{Error, Setup, ValidatorConfig};
use proptest::prelude::*;
use serde_json::{Number, Value};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

#[path = "../../../tests/support/fuzz_runner.rs"]
mod fuzz_runner;
use fuzz_runner::{Document, Mutation, fuzz_documents, memory_ok, mutations, paths, runner};

/// The longest a load or a read of one input may take.
const LOAD_BUDGET: Duration = Duration::from_secs(2);
/// The time limit a fuzzed solve gets, and how long after it it must be back.
const SOLVE_LIMIT_S: f64 = 0.05;
const SOLVE_GRACE: Duration = Duration::from_millis(500);

/// Stand-ins for the numbers JSON cannot hold; written into TOML as `nan`, `inf`, `-inf`.
const NAN: &str = "\u{1}nan";
const INF: &str = "\u{1}inf";
const NEG_INF: &str = "\u{1}-inf";

/// The edge values a number is replaced by.
fn edge_value(i: usize) -> Value {
    let floats = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        0.5,
        2.0,
        1e-300,
        1e6,
        1e6 + 1.0,
        -1e6 - 1.0,
        1e50,
        -1e50,
        1e308,
        -1e308,
        f64::MAX,
        f64::MIN_POSITIVE,
        std::f64::consts::PI,
    ];
    let ints: [i64; 9] = [
        0,
        -1,
        1,
        1024,
        1025,
        1 << 20,
        u32::MAX as i64,
        1 << 32,
        i64::MAX,
    ];
    let specials = [NAN, INF, NEG_INF];
    let n = floats.len() + ints.len() + specials.len();
    match i % n {
        k if k < floats.len() => Number::from_f64(floats[k]).map_or(Value::Null, Value::Number),
        k if k < floats.len() + ints.len() => Value::from(ints[k - floats.len()]),
        k => Value::String(specials[k - floats.len() - ints.len()].to_string()),
    }
}

/// Paths (as child indices) to every node of `v` that `pick` accepts, in document order.
fn nodes(v: &Value, pick: &dyn Fn(&Value) -> bool) -> Vec<Vec<usize>> {
    fn children(v: &Value) -> Vec<&Value> {
        match v {
            Value::Array(a) => a.iter().collect(),
            Value::Object(o) => o.values().collect(),
            _ => vec![],
        }
    }
    paths(v, &children, pick)
}

/// The node at `path`.
fn node_mut<'a>(v: &'a mut Value, path: &[usize]) -> &'a mut Value {
    path.iter().fold(v, |v, &i| match v {
        Value::Array(a) => &mut a[i],
        Value::Object(o) => o.values_mut().nth(i).expect("path"),
        _ => unreachable!("paths lead through containers"),
    })
}

/// Every string of `v` (the file's names, for swapping).
fn strings(v: &Value) -> Vec<String> {
    nodes(v, &|n| n.is_string())
        .iter()
        .filter_map(|p| {
            let mut c = v.clone();
            node_mut(&mut c, p).as_str().map(str::to_string)
        })
        .collect()
}

/// The number of mutation kinds [`mutate`] knows.
const KINDS: u8 = 9;

/// Applies `m` to `doc` (a no-op when the document has no node of the kind).
fn mutate(doc: &mut Value, m: Mutation, names: &[String]) {
    let pick: &dyn Fn(&Value) -> bool = match m.kind {
        0 | 1 => &|n| n.is_number(),
        2..=4 => &|n| n.is_array(),
        5 | 6 => &|n| n.is_object(),
        _ => &|n| n.is_string(),
    };
    let found = nodes(doc, pick);
    if found.is_empty() {
        return;
    }
    let node = node_mut(doc, &found[m.at % found.len()]);
    match (m.kind, node) {
        (0, n) => *n = edge_value(m.with),
        (1, n) => {
            let x = n.as_f64().unwrap_or(1.0) * 1e7;
            *n = Number::from_f64(x).map_or(Value::Null, Value::Number);
        }
        (2, Value::Array(a)) if !a.is_empty() && a.len() < 4096 => {
            let copy = a[m.with % a.len()].clone();
            a.push(copy);
        }
        (3, Value::Array(a)) if !a.is_empty() => {
            a.remove(m.with % a.len());
        }
        (4, Value::Array(a)) => a.push(edge_value(m.with)),
        (5, Value::Object(o)) if !o.is_empty() => {
            let key = o.keys().nth(m.with % o.len()).cloned().expect("key");
            o.remove(&key);
        }
        (6, Value::Object(o)) => {
            o.insert(format!("fuzz{}", m.with % 3), edge_value(m.with));
        }
        (_, n) => {
            let pool = ["", "world", "base", "Base_Goal", "\u{0}"];
            *n = Value::String(match m.with % (names.len() + pool.len()) {
                k if k < names.len() => names[k].clone(),
                k => pool[k - names.len()].to_string(),
            });
        }
    }
}

/// A copy of `doc` with `muts` applied in order.
fn mutated(doc: &Value, muts: &[Mutation], names: &[String]) -> Value {
    let mut doc = doc.clone();
    for &m in muts {
        mutate(&mut doc, m, names);
    }
    doc
}

/// `doc` as TOML text (the stand-ins written as TOML's special floats); `None` when TOML
/// cannot hold it (e.g. a null), which is no finding.
fn to_toml(doc: &Value) -> Option<String> {
    let value = toml::Value::try_from(doc).ok()?;
    let text = toml::to_string(&value).ok()?;
    Some(
        text.replace(&format!("\"{NAN}\""), "nan")
            .replace(&format!("\"{NEG_INF}\""), "-inf")
            .replace(&format!("\"{INF}\""), "inf"),
    )
}

/// The property's checks on one result: not an internal error (a panic is one), in time,
/// in memory.
fn check<T>(
    what: &str,
    result: &Result<T, Error>,
    took: Duration,
    budget: Duration,
) -> Result<(), TestCaseError> {
    if let Err(e) = result {
        prop_assert!(!matches!(e, Error::Internal { .. }), "{what}: exit 3: {e}");
    }
    prop_assert!(took <= budget, "{what}: took {took:?}, budget {budget:?}");
    let (memory_ok, kb) = memory_ok();
    prop_assert!(memory_ok, "{what}: peak memory {kb} KiB");
    Ok(())
}

/// Runs `work` as the binary does (a panic becomes an internal error), timed.
fn timed<T>(work: impl FnOnce() -> Result<T, Error>) -> (Result<T, Error>, Duration) {
    let started = Instant::now();
    let result = leadplan::panic::catch(work);
    (result, started.elapsed())
}

/// The shipped scenes, planar and 3-D, as JSON documents, with their names; only those
/// named in `LEADPLAN_FUZZ_SCENES` (comma separated) when it is set, for a long run on one
/// kind of scene (e.g. `LEADPLAN_FUZZ_SCENES=monkey-3d`).
fn scene_docs() -> &'static [Document<Value>] {
    static DOCS: OnceLock<Vec<Document<Value>>> = OnceLock::new();
    DOCS.get_or_init(|| {
        let only = std::env::var("LEADPLAN_FUZZ_SCENES").ok();
        let wanted = |name: &str| {
            only.as_deref()
                .is_none_or(|o| o.split(',').any(|n| n == name))
        };
        domains::shipped_scenes()
            .iter()
            .chain(domains::shipped_spatial_scenes())
            .filter(|(name, _)| wanted(name))
            .map(|(name, _)| {
                let text = domains::shipped_scene_text(name).expect("shipped");
                let value: toml::Value = toml::from_str(text).expect("shipped scene parses");
                let doc = serde_json::to_value(value).expect("as JSON");
                let names = strings(&doc);
                (name.to_string(), doc, names)
            })
            .collect()
    })
}

/// A solved plan and the weights of simple-monkey (seed 1), and its setup.
fn solved() -> &'static (String, String) {
    static SOLVED: OnceLock<(String, String)> = OnceLock::new();
    SOLVED.get_or_init(|| {
        let mut setup = Setup::new("simple-monkey").expect("shipped");
        let solution = setup.solve(1).expect("solves");
        assert!(solution.solved());
        let weights = setup.weights_json(&solution).expect("weights");
        (solution.plan.to_json(), weights)
    })
}

/// One of the files of [`solved`] as a document with its names, and the setup it belongs
/// to.
fn solved_document(text: &str) -> (Value, Vec<String>, Setup) {
    let doc: Value = serde_json::from_str(text).expect("JSON");
    let names = strings(&doc);
    (doc, names, Setup::new("simple-monkey").expect("shipped"))
}

#[test]
fn fuzz_scene_files() {
    let case = |name: &str, doc: &Value, names: &[String], muts: &[Mutation], solve| {
        let doc = mutated(doc, muts, names);
        let Some(text) = to_toml(&doc) else {
            return Ok(false);
        };
        // Named as if beside the shipped files in domains/, so that a 3-D scene's
        // `robots/...` URDF path resolves (the fuzzed text itself is never written).
        let file = format!(
            "{}/../../domains/{name}-fuzzed.toml",
            env!("CARGO_MANIFEST_DIR")
        );
        let (setup, took) = timed(|| Setup::from_toml(&text, &file));
        check("load", &setup, took, LOAD_BUDGET)?;
        let loaded = setup.is_ok();
        if let (Ok(mut setup), true) = (setup, solve) {
            let (solution, took) = timed(|| {
                setup.set_time_limit(SOLVE_LIMIT_S)?;
                setup.solve(7)
            });
            let budget = Duration::from_secs_f64(SOLVE_LIMIT_S) + SOLVE_GRACE;
            check("solve", &solution, took, budget)?;
        }
        Ok(loaded)
    };
    // Not vacuous: some mutants are accepted (and so solved), not all refused.
    fuzz_documents("scene", 1, scene_docs(), KINDS, any::<bool>(), case);
}

#[test]
fn fuzz_plan_files() {
    let (doc, names, setup) = solved_document(&solved().0);
    runner(2)
        .run(&mutations(KINDS), |muts| {
            let doc = mutated(&doc, &muts, &names);
            let text = doc.to_string();
            let (verdict, took) = timed(|| {
                let plan = leadplan::PlanFile::parse(&text, "fuzzed.json")?;
                setup.validate(&plan, &ValidatorConfig::default())
            });
            check("validate", &verdict, took, LOAD_BUDGET)
        })
        .expect("no plan file crashes or hangs the validator");
}

#[test]
fn fuzz_weights_files() {
    let (doc, names, setup) = solved_document(&solved().1);
    let dir = std::env::temp_dir().join(format!("leadplan-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("w.json");
    runner(3)
        .run(&mutations(KINDS), |muts| {
            let doc = mutated(&doc, &muts, &names);
            std::fs::write(&path, doc.to_string()).expect("write");
            // As `solve --prior` reads it: against the scene's graph.
            let (prior, took) = timed(|| setup.read_weights(&path));
            check("read weights", &prior, took, LOAD_BUDGET)?;
            // As `leadplan weights` reads it: on its own, then listed and drawn.
            let (drawn, took) = timed(|| {
                let usage = |e: &dyn std::fmt::Display| Error::Usage {
                    message: e.to_string(),
                    fix: String::new(),
                };
                let saved: transition_graph::SavedWeights =
                    serde_json::from_value(doc.clone()).map_err(|e| usage(&e))?;
                saved.check().map_err(|e| usage(&e))?;
                Ok(saved
                    .edges
                    .iter()
                    .map(|e| {
                        leadplan::svg::weights::range(e);
                        leadplan::svg::weights::render(e).len()
                    })
                    .sum::<usize>())
            });
            check("draw weights", &drawn, took, LOAD_BUDGET)
        })
        .expect("no weights file crashes or hangs a reader");
    let _ = std::fs::remove_dir_all(&dir);
}
