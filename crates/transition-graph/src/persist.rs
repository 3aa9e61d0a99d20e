//! Saving and loading learnt weights (serde; JSON or TOML).
//!
//! The saved form names edges by their families' names, so a file can be
//! loaded into a graph rebuilt from the same scene. Loading checks
//! everything: format version, config, layout, every edge present once with
//! the right table shape, every weight finite and strictly positive. JSON
//! parsing is exact (`float_roundtrip`), so save -> load gives back the same
//! bits.

use std::collections::HashSet;

use serde::{Deserialize, Serialize};

use crate::{
    CellLayout, LoadError, MAX_CELLS_PER_FAMILY, MAX_TABLE_ENTRIES, TransitionGraph,
    TransitionWeights, WeightConfig, WeightError,
};

/// The format version written by this crate.
pub const FORMAT_VERSION: u32 = 1;

/// The saved form of [`TransitionWeights`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedWeights {
    /// Format version ([`FORMAT_VERSION`]).
    pub format: u32,
    /// Cell layout of the tables.
    pub layout: CellLayout,
    /// The configuration the weights were learnt with.
    pub config: WeightConfig,
    /// One table per edge.
    pub edges: Vec<SavedEdge>,
}

/// One edge's table in [`SavedWeights`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedEdge {
    /// Source family name.
    pub from: String,
    /// Destination family name.
    pub to: String,
    /// Source cells.
    pub rows: u32,
    /// Destination cells.
    pub cols: u32,
    /// `rows * cols` weights, row-major.
    pub weights: Vec<f64>,
}

impl SavedWeights {
    /// Checks the file on its own, without a graph: the format version, every table's
    /// `rows x cols` against the number of weights it holds (both at most
    /// [`MAX_CELLS_PER_FAMILY`] cells a side), the total against [`MAX_TABLE_ENTRIES`],
    /// and every weight finite and strictly positive. Readers that use the tables without
    /// loading them into a graph (to list or draw them) call this first, so a file that
    /// claims more cells than it holds is refused instead of being walked cell by cell.
    ///
    /// # Errors
    /// [`WeightError::Load`] ([`LoadError::UnsupportedFormat`],
    /// [`LoadError::TableSize`], [`LoadError::BadWeight`]) or [`WeightError::TooLarge`].
    pub fn check(&self) -> Result<(), WeightError> {
        if self.format != FORMAT_VERSION {
            return Err(LoadError::UnsupportedFormat(self.format).into());
        }
        let mut total: u64 = 0;
        for edge in &self.edges {
            edge.check()?;
            total += edge.weights.len() as u64;
            if total > MAX_TABLE_ENTRIES {
                return Err(WeightError::TooLarge {
                    entries: total,
                    limit: MAX_TABLE_ENTRIES,
                });
            }
        }
        Ok(())
    }
}

impl SavedEdge {
    /// Checks this table on its own (see [`SavedWeights::check`]).
    ///
    /// # Errors
    /// [`LoadError::TableSize`], [`LoadError::BadWeight`].
    pub fn check(&self) -> Result<(), LoadError> {
        let side = 1..=MAX_CELLS_PER_FAMILY;
        let claimed = u64::from(self.rows) * u64::from(self.cols);
        if !side.contains(&self.rows)
            || !side.contains(&self.cols)
            || claimed != self.weights.len() as u64
        {
            return Err(LoadError::TableSize {
                from: self.from.clone(),
                to: self.to.clone(),
                rows: self.rows,
                cols: self.cols,
                len: self.weights.len(),
                limit: MAX_CELLS_PER_FAMILY,
            });
        }
        match first_bad_weight(&self.weights) {
            Some((index, value)) => Err(LoadError::BadWeight {
                from: self.from.clone(),
                to: self.to.clone(),
                index,
                value,
            }),
            None => Ok(()),
        }
    }
}

/// The first weight that is not finite and strictly positive, with its index.
fn first_bad_weight(weights: &[f64]) -> Option<(usize, f64)> {
    weights
        .iter()
        .copied()
        .enumerate()
        .find(|(_, v)| !(v.is_finite() && *v > 0.0))
}

impl TransitionWeights {
    /// The saved form of these weights, naming edges by `graph`'s family names.
    ///
    /// # Errors
    /// [`WeightError::GraphMismatch`] when `graph` is not the graph the
    /// weights were built for.
    pub fn to_saved(&self, graph: &TransitionGraph) -> Result<SavedWeights, WeightError> {
        if !self.fits(graph) {
            return Err(WeightError::GraphMismatch {
                expected: self.shape_id(),
                got: graph.shape_id(),
            });
        }
        let values = self.values();
        let edges = self
            .tables()
            .iter()
            .map(|t| {
                Ok(SavedEdge {
                    from: graph.family(t.from)?.name().to_owned(),
                    to: graph.family(t.to)?.name().to_owned(),
                    rows: t.rows,
                    cols: t.cols,
                    weights: values[t.offset..t.offset + t.len()].to_vec(),
                })
            })
            .collect::<Result<_, WeightError>>()?;
        Ok(SavedWeights {
            format: FORMAT_VERSION,
            layout: self.layout(),
            config: *self.config(),
            edges,
        })
    }

    /// Weights for `graph` from their saved form.
    ///
    /// # Errors
    /// [`WeightError::Config`] or [`WeightError::Load`] when the file does not fit.
    pub fn from_saved(graph: &TransitionGraph, saved: &SavedWeights) -> Result<Self, WeightError> {
        if saved.format != FORMAT_VERSION {
            return Err(LoadError::UnsupportedFormat(saved.format).into());
        }
        let mut weights = Self::with_layout(graph, saved.config, saved.layout)?;
        let mut seen = HashSet::new();
        for edge in &saved.edges {
            let family = |name: &str| {
                graph
                    .family_by_name(name)
                    .ok_or_else(|| LoadError::UnknownFamily(name.to_owned()))
            };
            let (from, to) = (family(&edge.from)?, family(&edge.to)?);
            let names = || (edge.from.clone(), edge.to.clone());
            let Some(id) = graph.edge(from, to) else {
                let (from, to) = names();
                return Err(LoadError::UnknownEdge { from, to }.into());
            };
            if !seen.insert(id) {
                let (from, to) = names();
                return Err(LoadError::DuplicateEdge { from, to }.into());
            }
            let info = weights.table_info(id)?;
            if (edge.rows, edge.cols) != (info.rows, info.cols) || edge.weights.len() != info.len()
            {
                let (from, to) = names();
                return Err(LoadError::TableShape {
                    from,
                    to,
                    rows: info.rows,
                    cols: info.cols,
                    got_rows: edge.rows,
                    got_cols: edge.cols,
                    got_len: edge.weights.len(),
                }
                .into());
            }
            if let Some((index, value)) = first_bad_weight(&edge.weights) {
                let (from, to) = names();
                return Err(LoadError::BadWeight {
                    from,
                    to,
                    index,
                    value,
                }
                .into());
            }
            weights.values_mut()[info.offset..info.offset + info.len()]
                .copy_from_slice(&edge.weights);
        }
        if let Some((_, from, to)) = graph.edges().find(|(id, _, _)| !seen.contains(id)) {
            return Err(LoadError::MissingEdge {
                from: graph.family(from)?.name().to_owned(),
                to: graph.family(to)?.name().to_owned(),
            }
            .into());
        }
        Ok(weights)
    }

    /// These weights as pretty-printed JSON.
    ///
    /// # Errors
    /// As [`to_saved`](Self::to_saved); [`WeightError::Json`].
    pub fn to_json(&self, graph: &TransitionGraph) -> Result<String, WeightError> {
        Ok(serde_json::to_string_pretty(&self.to_saved(graph)?)?)
    }

    /// Weights for `graph` from JSON written by [`to_json`](Self::to_json).
    ///
    /// # Errors
    /// [`WeightError::Json`]; as [`from_saved`](Self::from_saved).
    pub fn from_json(graph: &TransitionGraph, json: &str) -> Result<Self, WeightError> {
        Self::from_saved(graph, &serde_json::from_str(json)?)
    }

    /// These weights as TOML.
    ///
    /// # Errors
    /// As [`to_saved`](Self::to_saved); [`WeightError::TomlWrite`].
    pub fn to_toml(&self, graph: &TransitionGraph) -> Result<String, WeightError> {
        Ok(toml::to_string(&self.to_saved(graph)?)?)
    }

    /// Weights for `graph` from TOML written by [`to_toml`](Self::to_toml).
    ///
    /// # Errors
    /// [`WeightError::TomlParse`]; as [`from_saved`](Self::from_saved).
    pub fn from_toml(graph: &TransitionGraph, text: &str) -> Result<Self, WeightError> {
        Self::from_saved(graph, &toml::from_str(text)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{CellIndex, EdgeId, Outcome};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn learnt() -> (TransitionGraph, TransitionWeights) {
        let mut g = TransitionGraph::new();
        let a = g.add_family("Left_Bar1", 1).unwrap();
        let b = g.add_family("Right_Bar2", 1).unwrap();
        let c = g.add_family_with_cells("Base_Goal", 2, 4).unwrap();
        let d = g.add_family("Stand", 0).unwrap();
        for (x, y) in [(a, b), (b, a), (b, c), (c, d), (d, a)] {
            g.add_edge(x, y).unwrap();
        }
        let mut w = TransitionWeights::new(&g, WeightConfig::default()).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..500 {
            let e = EdgeId(rng.random_range(0..5));
            let (from, _) = g.edge_endpoints(e).unwrap();
            let theta = g.sample_theta(from, None, &mut rng).unwrap();
            w.record(e, &theta, None, Outcome::PlanningFailed).unwrap();
            let cells = w.table_info(e).unwrap().cols;
            let cell = CellIndex(rng.random_range(0..cells));
            w.record(e, &theta, Some(cell), Outcome::Success).unwrap();
        }
        (g, w)
    }

    #[test]
    fn json_and_toml_round_trip_exactly() {
        let (g, w) = learnt();
        let from_json = TransitionWeights::from_json(&g, &w.to_json(&g).unwrap()).unwrap();
        let from_toml = TransitionWeights::from_toml(&g, &w.to_toml(&g).unwrap()).unwrap();
        for back in [from_json, from_toml] {
            assert_eq!(back, w);
            let bits =
                |t: &TransitionWeights| t.values().iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&back), bits(&w));
        }
    }

    #[test]
    fn loading_checks_the_file_against_the_graph() {
        let (g, w) = learnt();
        let good = w.to_saved(&g).unwrap();

        let mut bad = good.clone();
        bad.edges[0].weights[3] = 0.0;
        assert!(matches!(
            TransitionWeights::from_saved(&g, &bad),
            Err(WeightError::Load(LoadError::BadWeight { index: 3, .. }))
        ));
        let mut bad = good.clone();
        bad.edges.pop();
        assert!(matches!(
            TransitionWeights::from_saved(&g, &bad),
            Err(WeightError::Load(LoadError::MissingEdge { .. }))
        ));
        let mut bad = good.clone();
        let dup = bad.edges[0].clone();
        bad.edges.push(dup);
        assert!(matches!(
            TransitionWeights::from_saved(&g, &bad),
            Err(WeightError::Load(LoadError::DuplicateEdge { .. }))
        ));
        let mut bad = good.clone();
        bad.edges[0].rows = 3;
        assert!(matches!(
            TransitionWeights::from_saved(&g, &bad),
            Err(WeightError::Load(LoadError::TableShape { .. }))
        ));
        let mut bad = good.clone();
        bad.edges[0].from = "Nobody".into();
        assert!(matches!(
            TransitionWeights::from_saved(&g, &bad),
            Err(WeightError::Load(LoadError::UnknownFamily(_)))
        ));
        let mut bad = good.clone();
        bad.edges[0].to = "Stand".into();
        assert!(matches!(
            TransitionWeights::from_saved(&g, &bad),
            Err(WeightError::Load(LoadError::UnknownEdge { .. }))
        ));
        let mut bad = good.clone();
        bad.format = 9;
        assert!(TransitionWeights::from_saved(&g, &bad).is_err());
        let mut bad = good.clone();
        bad.config.spread = -1.0;
        assert!(matches!(
            TransitionWeights::from_saved(&g, &bad),
            Err(WeightError::Config(_))
        ));
        let mut bad = good;
        bad.layout = CellLayout::OneCellPerFamily;
        assert!(TransitionWeights::from_saved(&g, &bad).is_err());
        assert!(TransitionWeights::from_json(&g, "{").is_err());
        assert!(TransitionWeights::from_toml(&g, "format = ").is_err());
    }

    #[test]
    fn weights_file_claims_more_cells_than_data() {
        // 200,000 x 200,000 cells and one weight: refused from the sizes, at once.
        let (g, w) = learnt();
        let good = w.to_saved(&g).unwrap();
        assert!(good.check().is_ok());
        let mut bad = good.clone();
        bad.edges[0].rows = 200_000;
        bad.edges[0].cols = 200_000;
        bad.edges[0].weights = vec![1.0];
        assert!(matches!(
            bad.check(),
            Err(WeightError::Load(LoadError::TableSize {
                rows: 200_000,
                len: 1,
                ..
            }))
        ));
        // rows x cols overflowing u32 is no way around it.
        bad.edges[0].rows = 65_536;
        bad.edges[0].cols = 65_536;
        assert!(bad.check().is_err());
        let mut bad = good.clone();
        bad.edges[0].rows = 0;
        bad.edges[0].weights.clear();
        assert!(bad.check().is_err());
        let mut bad = good.clone();
        bad.edges[1].weights[0] = f64::NAN;
        assert!(matches!(
            bad.check(),
            Err(WeightError::Load(LoadError::BadWeight { index: 0, .. }))
        ));
        let mut bad = good;
        bad.format = 2;
        assert!(bad.check().is_err());
    }

    #[test]
    fn saving_with_another_graph_is_an_error() {
        let (_, w) = learnt();
        let other = TransitionGraph::new();
        assert!(matches!(
            w.to_saved(&other),
            Err(WeightError::GraphMismatch { .. })
        ));
    }
}
