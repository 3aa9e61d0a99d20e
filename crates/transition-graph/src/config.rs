//! The constants of the weight update rule, in one validated, serialisable struct.

use serde::{Deserialize, Serialize};

use crate::{ConfigError, Outcome};

/// Default cells per co-parameter dimension.
pub const DEFAULT_CELLS_PER_DIM: u32 = 10;

/// Every constant of the transition weights (DESIGN.md §3.4), with the paper's defaults.
///
/// In TOML or JSON every field is optional (missing fields take the default)
/// and unknown fields are an error. Call [`validate`](Self::validate) after
/// building one by hand; the weight tables do it on construction.
///
/// The penalty `p` of an outcome lands on the pair (source cell, destination
/// cell) and on every other pair at cell-grid distance `r` as
/// `p * exp(-r / spread)`, unless that factor is below `cutoff`. The
/// cell-grid distance is the Euclidean distance between the integer
/// multi-indices of the two pairs in the joint `(d_A + d_B)`-dimensional grid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WeightConfig {
    /// Weight every table entry starts at. Default 1; must be > 0.
    pub base_weight: f64,
    /// Penalty after a successful transition and single-mode plan (explore elsewhere too). Default 3.
    pub success_penalty: f64,
    /// Penalty when single-mode planning to the transition failed. Default 5.
    pub planning_failed_penalty: f64,
    /// Penalty when no transition configuration was found. Default 10.
    pub no_transition_penalty: f64,
    /// Length scale of the exponential drop-off, in cells. Default 1; 0 means no spreading.
    pub spread: f64,
    /// Drop-off factors below this fraction of the penalty are not applied. Default 0.01; in [0, 1].
    pub cutoff: f64,
    /// Cells per co-parameter dimension for families that do not choose their own. Default 10; >= 1.
    pub cells_per_dim: u32,
}

impl Default for WeightConfig {
    fn default() -> Self {
        Self {
            base_weight: 1.0,
            success_penalty: 3.0,
            planning_failed_penalty: 5.0,
            no_transition_penalty: 10.0,
            spread: 1.0,
            cutoff: 0.01,
            cells_per_dim: DEFAULT_CELLS_PER_DIM,
        }
    }
}

impl WeightConfig {
    /// Checks every value: all finite and non-negative, `base_weight > 0`,
    /// `cutoff <= 1`, `cells_per_dim >= 1`.
    ///
    /// # Errors
    /// The first offending field, as a [`ConfigError`].
    pub fn validate(&self) -> Result<(), ConfigError> {
        let fields = [
            ("base_weight", self.base_weight),
            ("success_penalty", self.success_penalty),
            ("planning_failed_penalty", self.planning_failed_penalty),
            ("no_transition_penalty", self.no_transition_penalty),
            ("spread", self.spread),
            ("cutoff", self.cutoff),
        ];
        for (field, value) in fields {
            if !value.is_finite() {
                return Err(ConfigError::NonFinite { field, value });
            }
            if value < 0.0 {
                return Err(ConfigError::Negative { field, value });
            }
        }
        if self.base_weight <= 0.0 {
            return Err(ConfigError::BaseWeightNotPositive(self.base_weight));
        }
        if self.cutoff > 1.0 {
            return Err(ConfigError::CutoffAboveOne(self.cutoff));
        }
        if self.cells_per_dim == 0 {
            return Err(ConfigError::ZeroCells);
        }
        Ok(())
    }

    /// The penalty of an outcome.
    #[must_use]
    pub fn penalty(&self, outcome: Outcome) -> f64 {
        match outcome {
            Outcome::Success => self.success_penalty,
            Outcome::PlanningFailed => self.planning_failed_penalty,
            Outcome::NoTransition => self.no_transition_penalty,
        }
    }

    /// The largest cell-grid distance that still receives part of a penalty:
    /// `spread * ln(1 / cutoff)` (infinite when `cutoff == 0`, 0 when `spread == 0`).
    #[must_use]
    pub fn reach(&self) -> f64 {
        if self.spread == 0.0 {
            0.0
        } else if self.cutoff == 0.0 {
            f64::INFINITY
        } else {
            -self.spread * self.cutoff.ln()
        }
    }

    /// The share of a penalty that lands at cell-grid distance `r`:
    /// `exp(-r / spread)`, or 0 when it is below `cutoff` (1 at `r == 0`).
    #[must_use]
    pub fn drop_off(&self, r: f64) -> f64 {
        if r == 0.0 {
            return 1.0;
        }
        if self.spread == 0.0 {
            return 0.0;
        }
        let factor = (-r / self.spread).exp();
        if factor < self.cutoff { 0.0 } else { factor }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_papers() {
        let c = WeightConfig::default();
        assert_eq!(
            (c.base_weight, c.success_penalty, c.planning_failed_penalty),
            (1.0, 3.0, 5.0)
        );
        assert_eq!(
            (c.no_transition_penalty, c.spread, c.cutoff),
            (10.0, 1.0, 0.01)
        );
        assert_eq!(c.cells_per_dim, 10);
        c.validate().unwrap();
        assert_eq!(c.penalty(Outcome::NoTransition), 10.0);
        assert!((c.reach() - 100f64.ln()).abs() < 1e-12);
    }

    #[test]
    fn validation_rejects_bad_values() {
        let ok = WeightConfig::default();
        let cases = [
            WeightConfig { spread: -1.0, ..ok },
            WeightConfig {
                success_penalty: f64::NAN,
                ..ok
            },
            WeightConfig {
                no_transition_penalty: f64::INFINITY,
                ..ok
            },
            WeightConfig {
                base_weight: 0.0,
                ..ok
            },
            WeightConfig { cutoff: 1.5, ..ok },
            WeightConfig { cutoff: -0.1, ..ok },
            WeightConfig {
                cells_per_dim: 0,
                ..ok
            },
        ];
        for bad in cases {
            assert!(bad.validate().is_err(), "{bad:?}");
        }
        assert_eq!(
            WeightConfig { spread: -1.0, ..ok }.validate(),
            Err(ConfigError::Negative {
                field: "spread",
                value: -1.0
            })
        );
        WeightConfig {
            spread: 0.0,
            cutoff: 0.0,
            success_penalty: 0.0,
            ..ok
        }
        .validate()
        .unwrap();
    }

    #[test]
    fn drop_off_edges() {
        let c = WeightConfig::default();
        assert_eq!(c.drop_off(0.0), 1.0);
        assert_eq!(c.drop_off(4.0), (-4.0f64).exp());
        assert_eq!(c.drop_off(5.0), 0.0); // e^-5 < 1%
        let sharp = WeightConfig { spread: 0.0, ..c };
        assert_eq!((sharp.drop_off(0.0), sharp.drop_off(1.0)), (1.0, 0.0));
        assert_eq!(sharp.reach(), 0.0);
        let uncut = WeightConfig { cutoff: 0.0, ..c };
        assert_eq!(uncut.reach(), f64::INFINITY);
        assert!(uncut.drop_off(30.0) > 0.0);
    }

    #[test]
    fn partial_toml_takes_defaults_and_unknown_fields_fail() {
        let c: WeightConfig = toml::from_str("spread = 2.0\ncells_per_dim = 4").unwrap();
        assert_eq!(
            c,
            WeightConfig {
                spread: 2.0,
                cells_per_dim: 4,
                ..Default::default()
            }
        );
        assert!(toml::from_str::<WeightConfig>("sprad = 2.0").is_err());
    }
}
