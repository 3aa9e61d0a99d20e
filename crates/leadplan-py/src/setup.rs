//! `leadplan.Setup`: a scene ready to be solved, on [`leadplan::Setup`] (the front door):
//! solving with the interpreter released and Ctrl-C honoured, validation, the pictures.

use crate::errors::{InvalidPlan, bad_argument, guarded, to_py};
use crate::interrupt;
use crate::plan::Plan;
use leadplan::{Error, StopFlag, StrategyKind, ValidatorConfig};
use pyo3::exceptions::PyOverflowError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard, PoisonError};

/// A scene ready to be solved: a shipped scene by name (`leadplan.scenes()`) or the path
/// of a scene TOML file, with the scene's planner settings (its `[planner]` table over the
/// defaults).
///
/// Raises `SceneError` when the scene is unknown or its file is unreadable or malformed
/// (the message names the file, line and column or the item).
#[pyclass(module = "leadplan", name = "Setup")]
pub struct PySetup {
    /// The mutex only makes the setup `Sync` (Python may hand it to any thread): methods
    /// that change it take `&mut self` (Python's borrow flag makes that exclusive) and use
    /// it without locking; the others lock it only while they run, holding the
    /// interpreter, so the lock is never waited on while a solve runs.
    inner: Mutex<leadplan::Setup>,
}

impl PySetup {
    fn wrap(setup: leadplan::Setup) -> Self {
        Self {
            inner: Mutex::new(setup),
        }
    }

    /// The setup, for reading.
    fn setup(&self) -> MutexGuard<'_, leadplan::Setup> {
        self.inner.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// The setup, for changing (no lock: `&mut self` is exclusive).
    fn setup_mut(&mut self) -> &mut leadplan::Setup {
        self.inner.get_mut().unwrap_or_else(PoisonError::into_inner)
    }
}

#[pymethods]
impl PySetup {
    #[new]
    fn new(scene: PathBuf) -> PyResult<Self> {
        let Some(scene) = scene.to_str() else {
            return Err(bad_argument(format!(
                "the scene {} is not a UTF-8 name or path",
                scene.display()
            )));
        };
        guarded(|| leadplan::Setup::new(scene)).map(Self::wrap)
    }

    /// A scene given as TOML text (the format of `domains/README.md`); `file` names it in
    /// error messages.
    #[staticmethod]
    #[pyo3(signature = (text, file = "<string>"))]
    fn from_toml(text: &str, file: &str) -> PyResult<Self> {
        guarded(|| leadplan::Setup::from_toml(text, file)).map(Self::wrap)
    }

    /// The scene's name (from its file).
    #[getter]
    fn name(&self) -> String {
        self.setup().name().to_string()
    }

    /// The scene's one-line description.
    #[getter]
    fn description(&self) -> String {
        self.setup().scene().description().to_string()
    }

    /// The digest of the scene's meaning, as plan files record it.
    #[getter]
    fn digest(&self) -> String {
        self.setup().digest().to_string()
    }

    /// Degrees of freedom: the length of one configuration (joints and object poses).
    #[getter]
    fn dof(&self) -> usize {
        self.setup().dof()
    }

    /// The names of the scene's mode families.
    #[getter]
    fn families(&self) -> Vec<String> {
        self.setup().families()
    }

    /// Reads planner settings from a TOML file (the fields of `PlannerConfig`, all
    /// optional; `leadplan solve --config` takes the same file) and merges them key by key
    /// onto the scene's own settings.
    fn read_config(&mut self, path: PathBuf) -> PyResult<()> {
        guarded(|| self.setup_mut().read_config(&path))
    }

    /// Solves the scene with the lead strategy `planner` ("augmented", "dijkstra" or
    /// "uniform") and `seed`; the same seed gives the same plan. `time_limit` (seconds)
    /// bounds this solve, else the settings' limit (60 s by default). Runs without the
    /// interpreter lock; Ctrl-C stops it and raises `KeyboardInterrupt`. A solve that
    /// runs out of time or iterations returns an unsolved plan (`plan.failure` says why).
    /// `simplify` (default True) shortens the first solution with the multi-modal path
    /// simplifier, as `leadplan solve` does; False returns the first solution as found.
    #[pyo3(signature = (planner = "augmented", seed = Seed(1), time_limit = None, simplify = true))]
    fn solve(
        &mut self,
        py: Python<'_>,
        planner: &str,
        seed: Seed,
        time_limit: Option<Seconds>,
        simplify: bool,
    ) -> PyResult<Plan> {
        let kind: StrategyKind = planner.parse().map_err(|e| bad_argument(format!("{e}")))?;
        let (Seed(seed), time_limit) = (seed, time_limit.map(|t| t.0));
        if let Some(t) = time_limit.filter(|t| !(t.is_finite() && *t > 0.0)) {
            return Err(bad_argument(format!(
                "time_limit must be a positive number of seconds, got {t}"
            )));
        }
        // This solve's strategy and limit; the settings are restored afterwards.
        let setup = self.setup_mut();
        let settings = setup.config().clone();
        if let Some(t) = time_limit {
            guarded(|| setup.set_time_limit(t))?;
        }
        setup.set_strategy(kind);
        let simplified_before = setup.simplifies();
        setup.set_simplify(simplify);
        let stop = StopFlag::new();
        setup.set_stop_flag(stop.clone());
        let outcome = interrupt::run(py, &stop, || setup.solve(seed), panic_error);
        guarded(|| setup.set_config(settings))?;
        setup.set_simplify(simplified_before);
        let solution = outcome?.map_err(to_py)?;
        // The work counts are the planner's; the mode changes are those of the returned
        // path (the simplified one, unless `simplify` is False), as in the plan file.
        let mut stats = solution.report.stats;
        stats.mode_changes = solution.plan.stats.mode_changes;
        Ok(Plan::from_solve(solution.plan, stats, setup.dof()))
    }

    /// The scene's preflight warnings (what `leadplan solve` and `leadplan info` print):
    /// impossibilities a quick seeded probe finds before any search, as a list of dicts
    /// with "warning" (its kind: "impossible_edge", "goal_box_unreachable" or
    /// "start_touching"), "message", "fix" and "families" (the names it is about). The
    /// same on every call; empty for a scene without any. `tries` (default 512, as
    /// `--probe-tries`) sets the probe's seeded tries per family edge and for the goal box
    /// for this call; 0 raises `ValueError`.
    #[pyo3(signature = (tries = None))]
    fn preflight<'py>(
        &mut self,
        py: Python<'py>,
        tries: Option<u32>,
    ) -> PyResult<Vec<Bound<'py, PyDict>>> {
        let setup = self.setup_mut();
        let kept = setup.probe();
        let warnings = guarded(|| {
            if let Some(count) = tries {
                setup.set_probe(leadplan::ProbeConfig { count, ..kept })?;
            }
            let warnings = setup.preflight();
            setup.set_probe(kept)?;
            warnings
        })?;
        warnings
            .iter()
            .map(|w| {
                let d = PyDict::new(py);
                d.set_item("warning", w.kind())?;
                d.set_item("message", w.to_string())?;
                d.set_item("fix", w.fix())?;
                d.set_item("families", w.families())?;
                Ok(d)
            })
            .collect()
    }

    /// Runs the independent validator on `plan`; returns None when it is valid.
    ///
    /// Raises `InvalidPlan` with the first violation (or when the plan holds no path) and
    /// `ValueError` for a plan of another scene or with families the scene does not have.
    fn validate(&self, plan: PyRef<'_, Plan>) -> PyResult<()> {
        let setup = self.setup();
        let validator = ValidatorConfig::for_planner(setup.config());
        match guarded(|| setup.validate(&plan.file, &validator))? {
            Ok(_) => Ok(()),
            Err(invalid) => Err(InvalidPlan::new_err(invalid.to_string())),
        }
    }

    /// Writes the SVG picture of `plan` (the scene alone when `plan` is None) to `path`; for
    /// a 3-D scene the three-view picture.
    #[pyo3(signature = (plan, path))]
    fn render_svg(&self, plan: Option<PyRef<'_, Plan>>, path: PathBuf) -> PyResult<()> {
        let setup = self.setup();
        let svg = guarded(|| Ok(setup.svg(plan.as_deref().map(|p| &p.file))))?;
        write("SVG picture", &path, &svg)
    }

    /// Writes the self-contained HTML page animating `plan` to `path` (for a 3-D scene, the
    /// three.js page).
    fn render_html(&self, plan: PyRef<'_, Plan>, path: PathBuf) -> PyResult<()> {
        if !plan.file.solved {
            return Err(bad_argument("the plan holds no path to animate"));
        }
        let setup = self.setup();
        let html = guarded(|| Ok(setup.html(&plan.file)))?;
        write("HTML page", &path, &html)
    }

    fn __repr__(&self) -> String {
        let setup = self.setup();
        format!(
            "Setup({:?}, dof={}, families={})",
            setup.name(),
            setup.dof(),
            setup.families().len()
        )
    }
}

/// A seed: a Python int from 0 to 2**64 - 1.
struct Seed(u64);

/// A time limit in seconds: a Python float or int (checked positive by `solve`).
struct Seconds(f64);

impl<'a, 'py> FromPyObject<'a, 'py> for Seed {
    type Error = PyErr;

    fn extract(value: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        in_range(&value, "seed must be an integer from 0 to 2**64 - 1").map(Seed)
    }
}

impl<'a, 'py> FromPyObject<'a, 'py> for Seconds {
    type Error = PyErr;

    fn extract(value: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        in_range(&value, "time_limit must be a positive number of seconds").map(Seconds)
    }
}

/// `value` as a `T`: a `TypeError` for a value of the wrong type, a `ValueError` saying
/// `expected` for a number out of `T`'s range (Python raises `OverflowError` for those,
/// e.g. a seed of 2**200 or a time limit of 2**2000, which is no documented error here).
fn in_range<'py, T>(value: &Bound<'py, PyAny>, expected: &str) -> PyResult<T>
where
    T: for<'a> FromPyObject<'a, 'py, Error = PyErr>,
{
    value.extract::<T>().map_err(|e| {
        if e.is_instance_of::<PyOverflowError>(value.py()) {
            bad_argument(format!("{expected}, got {value}"))
        } else {
            e
        }
    })
}

/// Writes `text` to `path`; `what` names the output in the error.
fn write(what: &'static str, path: &Path, text: &str) -> PyResult<()> {
    guarded(|| std::fs::write(path, text).map_err(|e| Error::write(what, path, &e)))
}

/// A panic of the solve thread as the error it is: a bug.
fn panic_error(payload: Box<dyn std::any::Any + Send>) -> Result<leadplan::Solution, Error> {
    Err(Error::Internal {
        message: format!("panic: {}", leadplan::panic::message(payload.as_ref())),
    })
}
