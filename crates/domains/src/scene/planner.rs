//! Planner settings as TOML, and how they layer. A scene's optional `[planner]` table and a
//! settings file (`leadplan solve --config FILE`, whose top level is that table) hold the
//! same thing: the fields of [`PlannerConfig`], every one optional, unknown keys rejected,
//! values checked by [`PlannerConfig::validate`], every error located by line and column
//! ([`PlannerSettings::layered`]). Values are plain TOML (no scene constants or
//! expressions).
//!
//! The layers, lowest first: [`PlannerConfig::default()`], the scene's `[planner]`, a
//! `--config` file, then the command line's flags (`--time-limit`, applied by the front
//! door to the config this makes). Each layer is a TOML table merged onto the ones below
//! it: a key replaces that key only, a nested table such as `[weights]` merges key by key;
//! the merged table is then read once, with the defaults for every key no layer sets.

use multimodal_planner::PlannerConfig;
use serde::Deserialize;
use serde::de::DeserializeOwned;
use std::collections::BTreeMap;
use toml::{Spanned, Table, Value};

/// Where the settings stand in a text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Place {
    /// The whole document is the table (a settings file).
    Document,
    /// The `[planner]` table of a scene file (absent: no settings).
    SceneTable,
}

/// Planner settings: the table the layers so far set (merged, as written) and the
/// [`PlannerConfig`] it makes over the defaults. The default value sets nothing.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PlannerSettings {
    table: Table,
    config: PlannerConfig,
}

/// Planner settings that cannot be used: what is wrong, and where in the text when known.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct SettingsError {
    /// 1-based line and column (in characters) of the key or value at fault; `None` when
    /// no one place is (a value that is only wrong with the layers below it).
    pub at: Option<(usize, usize)>,
    /// What is wrong (the TOML parser's message, or the field named by the validation).
    pub message: String,
}

/// The table at `place` of `text` as `T` (`None`: a scene without a `[planner]` table).
fn pick<T: DeserializeOwned>(text: &str, place: Place) -> Result<Option<T>, toml::de::Error> {
    /// A scene's `planner` key; the scene's other keys are not looked at.
    #[derive(Deserialize)]
    #[serde(bound = "T: DeserializeOwned")]
    struct InScene<T> {
        #[serde(default)]
        planner: Option<T>,
    }
    match place {
        Place::Document => toml::from_str(text).map(Some),
        Place::SceneTable => toml::from_str::<InScene<T>>(text).map(|s| s.planner),
    }
}

/// `upper` merged onto `lower`: each key of `upper` replaces `lower`'s, except that two
/// tables merge key by key.
fn merge(lower: &mut Table, upper: &Table) {
    for (key, value) in upper {
        match (lower.get_mut(key), value) {
            (Some(Value::Table(below)), Value::Table(above)) => merge(below, above),
            _ => {
                lower.insert(key.clone(), value.clone());
            }
        }
    }
}

/// `table` flattened to `(dotted key, value)` pairs, nested tables' keys as `outer.inner`.
fn flatten(prefix: &str, table: &Table, out: &mut BTreeMap<String, Value>) {
    for (key, value) in table {
        let key = if prefix.is_empty() {
            key.clone()
        } else {
            format!("{prefix}.{key}")
        };
        match value {
            Value::Table(inner) => flatten(&key, inner, out),
            other => {
                out.insert(key, other.clone());
            }
        }
    }
}

/// Every field of `config` as dotted keys (fields that are `None` are absent).
fn fields(config: &PlannerConfig) -> BTreeMap<String, Value> {
    let mut out = BTreeMap::new();
    if let Ok(table) = Table::try_from(config) {
        flatten("", &table, &mut out);
    }
    out
}

impl PlannerSettings {
    /// The settings of `text` (at `place`) layered onto these ([module docs](self)): the
    /// text's table merged onto this one, read once over the defaults, then validated.
    ///
    /// # Errors
    /// [`SettingsError`] located at the TOML error (syntax, an unknown key, a wrong type)
    /// or at the key whose value [`PlannerConfig::validate`] rejects; without a place when
    /// that key is set only by a lower layer.
    pub fn layered(&self, text: &str, place: Place) -> Result<PlannerSettings, SettingsError> {
        let located = |e: toml::de::Error| SettingsError {
            at: e.span().map(|s| super::line_column(text, s.start)),
            message: e.message().trim().to_string(),
        };
        // The text alone, typed: its errors keep their places.
        if pick::<PlannerConfig>(text, place)
            .map_err(located)?
            .is_none()
        {
            return Ok(self.clone());
        }
        let own: Table = pick(text, place).map_err(located)?.unwrap_or_default();
        let mut table = self.table.clone();
        merge(&mut table, &own);
        let config =
            PlannerConfig::deserialize(Value::Table(table.clone())).map_err(|e| SettingsError {
                at: None,
                message: e.message().trim().to_string(),
            })?;
        config.validate().map_err(|e| {
            let spans: Option<BTreeMap<String, Spanned<Value>>> = pick(text, place).ok().flatten();
            let at = spans
                .as_ref()
                .and_then(|s| s.get(e.field()))
                .map(|v| super::line_column(text, v.span().start));
            SettingsError {
                at,
                message: e.to_string(),
            }
        })?;
        Ok(PlannerSettings { table, config })
    }

    /// The planner configuration these settings make.
    pub fn config(&self) -> &PlannerConfig {
        &self.config
    }

    /// The merged table of every layer so far, as written (the keys they set).
    pub fn table(&self) -> &Table {
        &self.table
    }

    /// Whether no layer set anything.
    pub fn is_empty(&self) -> bool {
        self.table.is_empty()
    }

    /// The fields whose value differs from [`PlannerConfig::default()`], as `(dotted key,
    /// TOML value)` in key order (`weights.cells_per_dim` for a nested one).
    pub fn non_default(&self) -> Vec<(String, String)> {
        let default = fields(&PlannerConfig::default());
        let mine = fields(&self.config);
        let mut keys: Vec<&String> = default.keys().chain(mine.keys()).collect();
        keys.sort();
        keys.dedup();
        keys.into_iter()
            .filter(|k| default.get(*k) != mine.get(*k))
            .map(|k| {
                let value = mine
                    .get(k)
                    .map_or_else(|| "none".to_owned(), Value::to_string);
                (k.clone(), value)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(planner: &str) -> String {
        format!("name = \"s\"\n[robot]\nurdf = \"x\"\n{planner}")
    }

    #[test]
    fn a_scene_without_a_table_sets_nothing() {
        let s = PlannerSettings::default()
            .layered(&scene(""), Place::SceneTable)
            .unwrap();
        assert!(s.is_empty());
        assert_eq!(s.config(), &PlannerConfig::default());
        assert!(s.non_default().is_empty());
    }

    #[test]
    fn a_file_overrides_one_key_and_merges_nested_tables_key_by_key() {
        let text = scene(
            "[planner]\ngoal_bias = 0.2\ndelta = 0.04\n[planner.weights]\nsuccess_penalty = 4.0\n",
        );
        let s = PlannerSettings::default()
            .layered(&text, Place::SceneTable)
            .unwrap();
        let file = "delta = 0.03\n[weights]\ncells_per_dim = 7\n";
        let both = s.layered(file, Place::Document).unwrap();
        let c = both.config();
        assert_eq!((c.goal_bias, c.delta), (0.2, 0.03));
        assert_eq!(c.weights.success_penalty, 4.0, "the scene's weight is kept");
        assert_eq!(c.weights.cells_per_dim, 7, "the file's weight is added");
        let d = PlannerConfig::default();
        assert_eq!(
            c.weights.no_transition_penalty,
            d.weights.no_transition_penalty
        );
        assert_eq!(c.max_iterations, d.max_iterations);
        let listed: Vec<String> = both.non_default().into_iter().map(|(k, _)| k).collect();
        assert_eq!(
            listed,
            [
                "delta",
                "goal_bias",
                "weights.cells_per_dim",
                "weights.success_penalty"
            ]
        );
    }

    #[test]
    fn a_key_set_to_its_default_is_not_listed() {
        let s = PlannerSettings::default()
            .layered(
                "goal_bias = 0.1\ntransition_damping = 0.001\n",
                Place::Document,
            )
            .unwrap();
        assert_eq!(
            s.non_default(),
            [("transition_damping".to_owned(), "0.001".to_owned())]
        );
    }

    #[test]
    fn errors_are_located_at_the_key() {
        let base = PlannerSettings::default();
        let text = scene("[planner]\ngoal_bias = 0.2\ngoal_bais = 0.3\n");
        let e = base.layered(&text, Place::SceneTable).unwrap_err();
        assert_eq!(e.at, Some((6, 1)), "{e}");
        assert!(e.message.contains("unknown field `goal_bais`"), "{e}");
        let text = scene("[planner]\nmax_iterations = \"many\"\n");
        let e = base.layered(&text, Place::SceneTable).unwrap_err();
        assert_eq!(e.at.map(|a| a.0), Some(5), "{e}");
        let text = scene("[planner]\ndelta = 0.05\ngoal_bias = 1.5\n");
        let e = base.layered(&text, Place::SceneTable).unwrap_err();
        assert_eq!(e.at, Some((6, 13)), "{e}");
        assert!(e.message.contains("goal_bias"), "{e}");
        let e = base
            .layered("[weights]\nsuccess_penalty = -1.0\n", Place::Document)
            .unwrap_err();
        assert_eq!(e.at, Some((1, 1)), "{e}");
    }

    #[test]
    fn a_value_rejected_only_with_a_lower_layer_has_no_place() {
        // A lower layer holding a value validation rejects (only one built by hand can):
        // the upper layer's text does not set it, so no place of that text is at fault.
        let mut table = Table::new();
        table.insert("goal_bias".into(), Value::Float(3.0));
        let below = PlannerSettings {
            table,
            config: PlannerConfig::default(),
        };
        let e = below
            .layered("delta = 0.04\n", Place::Document)
            .unwrap_err();
        assert_eq!(e.at, None);
        assert!(e.message.contains("goal_bias"), "{e}");
    }
}
