//! Sharding the figure protocol across machines: [`Shard`] is `I/N` (I is 1-based, `1 <= I
//! <= N`, as Slurm's `--array=1-N` numbers its tasks), parsed from `--shard I/N` and
//! recorded in a shard's `settings.toml`, and [`Shard::owns`], the rule that gives every
//! (scene, planner, trial) triple to exactly one shard.
//!
//! The rule depends on the triple and `N` only (never on timing, the selection's order, or
//! the other triples), so every shard of one protocol agrees on it, and a shard runs its
//! triples with the same seeds and work counts as an unsharded run. Within one (scene,
//! planner) the trials go round-robin over the shards from an offset hashed from the
//! scene and planner, so each shard gets an even share (to within one trial) of every
//! cell, costly or cheap.

use multimodal_planner::StrategyKind;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;
use thiserror::Error;

/// `--shard` is not of the form `I/N` with `1 <= I <= N`.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error(
    "shard `{text}`: {reason} (expected I/N with 1 <= I <= N; I is 1-based, e.g. 1/3, 2/3, 3/3)"
)]
pub struct ShardError {
    /// What was given.
    pub text: String,
    /// What is wrong with it.
    pub reason: String,
}

/// Shard `index` of `count` (`1 <= index <= count`, 1-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Shard {
    index: u32,
    count: u32,
}

impl Shard {
    /// Shard `index` of `count`.
    ///
    /// # Errors
    /// [`ShardError`] unless `1 <= index <= count`.
    pub fn new(index: u32, count: u32) -> Result<Self, ShardError> {
        let err = |reason: &str| ShardError {
            text: format!("{index}/{count}"),
            reason: reason.to_owned(),
        };
        if count == 0 {
            return Err(err("N must be at least 1"));
        }
        if index == 0 {
            return Err(err("I is 1-based: the first shard is 1"));
        }
        if index > count {
            return Err(err("I must not exceed N"));
        }
        Ok(Self { index, count })
    }

    /// The shard's number, 1-based.
    #[must_use]
    pub fn index(self) -> u32 {
        self.index
    }

    /// The number of shards.
    #[must_use]
    pub fn count(self) -> u32 {
        self.count
    }

    /// The shards of a protocol split `count` ways, `1/count` first.
    pub fn all(count: u32) -> impl Iterator<Item = Shard> {
        (1..=count).map(move |index| Shard { index, count })
    }

    /// The shard (of this one's count) that runs trial `trial` of (`scene`, `planner`).
    #[must_use]
    pub fn owner(self, scene: &str, planner: StrategyKind, trial: u32) -> Shard {
        let cell = transition_graph::fnv1a64(format!("{scene}/{}", planner.name()).as_bytes());
        let slot = cell.wrapping_add(u64::from(trial)) % u64::from(self.count);
        // slot < count <= u32::MAX.
        let index = u32::try_from(slot).unwrap_or(0) + 1;
        Shard {
            index,
            count: self.count,
        }
    }

    /// Whether this shard runs trial `trial` of (`scene`, `planner`).
    #[must_use]
    pub fn owns(self, scene: &str, planner: StrategyKind, trial: u32) -> bool {
        self.owner(scene, planner, trial) == self
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = ShardError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let err = |reason: &str| ShardError {
            text: s.to_owned(),
            reason: reason.to_owned(),
        };
        let (i, n) = s.trim().split_once('/').ok_or_else(|| err("no `/`"))?;
        let number = |x: &str, what: &str| {
            x.trim()
                .parse::<u32>()
                .map_err(|_| err(&format!("{what} is not a whole number")))
        };
        let (index, count) = (number(i, "I")?, number(n, "N")?);
        Self::new(index, count).map_err(|e| err(&e.reason))
    }
}

impl TryFrom<String> for Shard {
    type Error = ShardError;

    fn try_from(s: String) -> Result<Self, Self::Error> {
        s.parse()
    }
}

impl From<Shard> for String {
    fn from(s: Shard) -> Self {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_one_based_shards_and_refuses_the_rest() {
        let s: Shard = "2/3".parse().expect("parses");
        assert_eq!((s.index(), s.count()), (2, 3));
        assert_eq!(s.to_string(), "2/3");
        assert_eq!(
            " 1 / 1 ".parse::<Shard>().expect("spaces"),
            Shard::new(1, 1).unwrap()
        );
        for (bad, why) in [
            ("0/3", "1-based"),
            ("4/3", "exceed"),
            ("1/0", "at least 1"),
            ("3", "no `/`"),
            ("a/3", "I is not"),
            ("1/-2", "N is not"),
            ("1/99999999999", "N is not"),
        ] {
            let e = bad.parse::<Shard>().expect_err(bad).to_string();
            assert!(
                e.contains(why) && e.contains(bad) && e.contains("1-based"),
                "{e}"
            );
        }
    }

    #[test]
    fn every_triple_has_one_owner_and_cells_split_evenly() {
        let scenes = ["toy-lines", "long-monkey-6", "lateral-monkey-3"];
        for count in [1, 2, 3, 7] {
            for scene in scenes {
                for planner in StrategyKind::ALL {
                    let mut per_shard = vec![0_u32; count as usize];
                    for trial in 0..30 {
                        let owners: Vec<Shard> = Shard::all(count)
                            .filter(|s| s.owns(scene, planner, trial))
                            .collect();
                        assert_eq!(owners.len(), 1, "{scene} {planner:?} {trial}");
                        assert_eq!(
                            owners[0],
                            Shard::new(1, count).unwrap().owner(scene, planner, trial)
                        );
                        per_shard[owners[0].index() as usize - 1] += 1;
                    }
                    let (lo, hi) = (per_shard.iter().min(), per_shard.iter().max());
                    assert!(hi.unwrap() - lo.unwrap() <= 1, "{per_shard:?}");
                }
            }
        }
        // Pinned (checked against an independent Python FNV-1a): changing the rule would
        // change which shard runs what.
        let owners = |scene: &str, planner, count, n| -> Vec<u32> {
            let s = Shard::new(1, count).unwrap();
            (0..n).map(|t| s.owner(scene, planner, t).index()).collect()
        };
        use StrategyKind::{Augmented, Uniform};
        assert_eq!(owners("long-monkey-6", Augmented, 3, 6), [1, 2, 3, 1, 2, 3]);
        assert_eq!(owners("long-monkey-6", Augmented, 7, 3), [7, 1, 2]);
        assert_eq!(owners("toy-lines", Uniform, 3, 3), [2, 3, 1]);
    }

    #[test]
    fn serialises_as_text() {
        #[derive(Serialize, Deserialize)]
        struct W {
            shard: Shard,
        }
        let text = toml::to_string(&W {
            shard: Shard::new(2, 5).unwrap(),
        })
        .unwrap();
        assert_eq!(text.trim(), "shard = \"2/5\"");
        let back: Result<W, _> = toml::from_str("shard = \"6/5\"");
        assert!(back.is_err());
    }
}
