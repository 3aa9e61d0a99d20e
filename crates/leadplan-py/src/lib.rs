//! The native part of the Python package `leadplan` (`leadplan._leadplan`), on the front
//! door [`leadplan::Setup`]: `scenes()`, `Setup` (solve, validate, pictures), `Plan`
//! (configurations as a numpy array, segments, modes, statistics, the plan file) and
//! `load_plan`, with the exceptions `SceneError` and `InvalidPlan` ([`errors`]). Solving
//! runs without the interpreter lock and stops on Ctrl-C ([`interrupt`]).
//!
//! The package (`python/leadplan`) re-exports this module and carries the type stubs.

mod errors;
mod interrupt;
mod plan;
mod setup;

use errors::guarded;
use plan::Plan;
use pyo3::prelude::*;
use std::path::PathBuf;

/// The names of the shipped scenes (`Setup(name)` loads one).
#[pyfunction]
fn scenes() -> Vec<String> {
    leadplan::scene::shipped()
        .into_iter()
        .map(|(name, _)| name.to_string())
        .collect()
}

/// Reads the plan file at `path` (written by `Plan.save` or `leadplan solve --plan`).
/// `Setup.validate` checks that it belongs to its scene.
#[pyfunction]
fn load_plan(path: PathBuf) -> PyResult<Plan> {
    let file = guarded(|| leadplan::PlanFile::read(&path))?;
    Ok(Plan::read(file))
}

/// The module `leadplan._leadplan`.
#[pymodule]
fn _leadplan(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_function(wrap_pyfunction!(scenes, m)?)?;
    m.add_function(wrap_pyfunction!(load_plan, m)?)?;
    m.add_class::<setup::PySetup>()?;
    m.add_class::<Plan>()?;
    m.add("SceneError", py.get_type::<errors::SceneError>())?;
    m.add("InvalidPlan", py.get_type::<errors::InvalidPlan>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
