//! `leadplan.Plan`: one solve's outcome (or a plan file read back) as Python values: the
//! configurations as one numpy array, the segments as index ranges into it, the modes,
//! the work counts and times, and the plan file it saves as.

use crate::errors::{guarded, to_py};
use leadplan::{Error, PlanFile};
use multimodal_planner::SearchStats;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::path::PathBuf;

/// A plan: the path a solve found (or none, with the reason) and its statistics.
///
/// `configurations` is one (N, dof) float64 array of every configuration in path order;
/// segment `i` is `configurations[start:stop]` for `(start, stop) = segments[i]`, in mode
/// `modes[i]` (family name and co-parameters). A solve's plan carries its times in
/// `stats`; a plan read by `load_plan` only the work counts its file records.
#[pyclass(module = "leadplan", name = "Plan", frozen)]
pub struct Plan {
    pub(crate) file: PlanFile,
    /// The solve's full statistics (work counts and times), when it comes from a solve.
    stats: Option<SearchStats>,
    /// Length of one configuration, for the shape of an empty array.
    dof: usize,
}

impl Plan {
    /// The plan of a solve on a scene with `dof` degrees of freedom.
    pub fn from_solve(file: PlanFile, stats: SearchStats, dof: usize) -> Self {
        Self {
            file,
            stats: Some(stats),
            dof,
        }
    }

    /// A plan read from a file (its dof is that of its configurations, 0 when it has none).
    pub fn read(file: PlanFile) -> Self {
        let dof = segments(&file)
            .iter()
            .flat_map(|s| s.configurations.first())
            .map(Vec::len)
            .next()
            .unwrap_or(0);
        Self {
            file,
            stats: None,
            dof,
        }
    }
}

/// The segments of `file` (none when unsolved).
fn segments(file: &PlanFile) -> &[leadplan::plan_file::SegmentRecord] {
    file.path.as_deref().unwrap_or(&[])
}

#[pymethods]
impl Plan {
    /// Whether a path was found.
    #[getter]
    fn solved(&self) -> bool {
        self.file.solved
    }

    /// Why there is no path (None when solved).
    #[getter]
    fn failure(&self) -> Option<String> {
        self.file.failure.clone()
    }

    /// The scene's name.
    #[getter]
    fn scene(&self) -> String {
        self.file.scene.clone()
    }

    /// The lead strategy that planned it ("augmented", "dijkstra" or "uniform").
    #[getter]
    fn planner(&self) -> String {
        self.file.planner.clone()
    }

    /// The seed of the solve.
    #[getter]
    fn seed(&self) -> u64 {
        self.file.seed
    }

    /// Every configuration of the path in order, as a new (N, dof) float64 array
    /// ((0, dof) when unsolved).
    #[getter]
    fn configurations<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let rows: usize = segments(&self.file)
            .iter()
            .map(|s| s.configurations.len())
            .sum();
        let mut flat = Vec::with_capacity(rows * self.dof);
        for q in segments(&self.file).iter().flat_map(|s| &s.configurations) {
            if q.len() != self.dof {
                return Err(to_py(Error::Malformed {
                    what: "plan",
                    location: format!("plan of scene '{}'", self.file.scene),
                    message: format!("a configuration has {} values, not {}", q.len(), self.dof),
                    fix: "give a plan written by leadplan for this scene".to_string(),
                }));
            }
            flat.extend_from_slice(q);
        }
        let array = PyArray1::from_vec(py, flat).reshape([rows, self.dof])?;
        Ok(array.into_any())
    }

    /// The index range `(start, stop)` of each segment in `configurations`.
    #[getter]
    fn segments(&self) -> Vec<(usize, usize)> {
        let mut start = 0;
        segments(&self.file)
            .iter()
            .map(|s| {
                let range = (start, start + s.configurations.len());
                start = range.1;
                range
            })
            .collect()
    }

    /// The mode of each segment: `(family name, co-parameters)`.
    #[getter]
    fn modes<'py>(&self, py: Python<'py>) -> PyResult<Vec<(String, Bound<'py, PyTuple>)>> {
        segments(&self.file)
            .iter()
            .map(|s| Ok((s.family.clone(), PyTuple::new(py, &s.theta)?)))
            .collect()
    }

    /// Work counts (ints) and, for a solve, times in seconds (floats, keys ending in
    /// `_time`), by their Rust names (`iterations`, `tree_nodes`, `mode_changes`, ...).
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let value = guarded(|| {
            let value = match &self.stats {
                Some(stats) => serde_json::to_value(stats),
                None => serde_json::to_value(&self.file.stats),
            };
            value.map_err(|e| Error::Internal {
                message: format!("statistics as a dict: {e}"),
            })
        })?;
        let dict = PyDict::new(py);
        if let serde_json::Value::Object(fields) = value {
            for (key, v) in fields {
                match (v.as_u64(), duration_seconds(&v)) {
                    (Some(count), _) => dict.set_item(key, count)?,
                    (None, Some(seconds)) => dict.set_item(key, seconds)?,
                    (None, None) => dict.set_item(key, v.to_string())?,
                }
            }
        }
        Ok(dict)
    }

    /// The plan file's text (JSON, as `leadplan solve --plan` writes it).
    fn to_json(&self) -> String {
        self.file.to_json()
    }

    /// Writes the plan file to `path` (readable by `load_plan` and `leadplan validate`).
    fn save(&self, path: PathBuf) -> PyResult<()> {
        guarded(|| {
            std::fs::write(&path, self.file.to_json())
                .map_err(|e| Error::write("plan file", &path, &e))
        })
    }

    fn __repr__(&self) -> String {
        let rows: usize = segments(&self.file)
            .iter()
            .map(|s| s.configurations.len())
            .sum();
        format!(
            "Plan(scene={:?}, planner={:?}, seed={}, solved={}, segments={}, \
             configurations=({rows}, {}))",
            self.file.scene,
            self.file.planner,
            self.file.seed,
            if self.file.solved { "True" } else { "False" },
            segments(&self.file).len(),
            self.dof,
        )
    }
}

/// Seconds of a serialised `std::time::Duration` (`{"secs": s, "nanos": n}`).
fn duration_seconds(v: &serde_json::Value) -> Option<f64> {
    let secs = v.get("secs")?.as_u64()?;
    let nanos = v.get("nanos")?.as_u64()?;
    Some(secs as f64 + nanos as f64 * 1e-9)
}
