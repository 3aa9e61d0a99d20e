//! The digest of a scene's meaning: FNV-1a 64 ([`transition_graph::Fnv1a64`]) over a
//! canonical form of the parsed TOML (tables by sorted key, numbers by value, strings and
//! arrays as written), so that comments, whitespace, key order and the spelling of a number
//! (`1e-3`, `0.001`) do not change it and every value does. A scene whose robot includes a
//! robot file is digested with the include resolved ([`domains::scene_table`]), so the
//! digest covers the included robot too and does not tell an included robot from one
//! written out. The scene's `[planner]` table is left out: planner settings say how to
//! solve the scene, not what it is, so plan files stay valid when only they change. A plan
//! file records the digest to tie the plan to its scene.
//!
//! It guards against validating a plan against the wrong scene by accident, not against
//! forgery, so a small stable hash is enough. Plan files written before this digest carry
//! the digest of the file's bytes ([`bytes_digest`]), which is still accepted for the same
//! bytes.

use transition_graph::Fnv1a64;

/// The prefix of a meaning digest.
pub const PREFIX: &str = "scene-fnv1a64:";

/// The digest of the scene whose text is `text`: [`PREFIX`] and 16 hex digits; `None` when
/// the text is not TOML (the loader reports that error with its location).
pub fn meaning_digest(text: &str) -> Option<String> {
    let table: toml::Table = text.parse().ok()?;
    Some(table_digest(&table))
}

/// The top-level key of a scene that is not part of its meaning: its planner settings.
const NOT_MEANING: &str = "planner";

/// The digest of a scene's table (as [`domains::scene_table`] gives it, includes
/// resolved), without its `[planner]` table: [`PREFIX`] and 16 hex digits.
pub fn table_digest(table: &toml::Table) -> String {
    let mut hash = Fnv1a64::new().write(b"leadplan scene v1");
    if table.contains_key(NOT_MEANING) {
        let mut meaning = table.clone();
        meaning.remove(NOT_MEANING);
        write_table(&mut hash, &meaning);
    } else {
        write_table(&mut hash, table);
    }
    format!("{PREFIX}{:016x}", hash.finish())
}

/// The digest of a file's bytes, as plan files of earlier releases record it: `fnv1a64:`
/// and 16 hex digits.
pub fn bytes_digest(bytes: &[u8]) -> String {
    format!("fnv1a64:{:016x}", transition_graph::fnv1a64(bytes))
}

fn write_table(hash: &mut Fnv1a64, table: &toml::Table) {
    let mut keys: Vec<&String> = table.keys().collect();
    keys.sort();
    *hash = hash.write(b"{");
    *hash = hash.write_u64(keys.len() as u64);
    for key in keys {
        write_str(hash, key);
        write_value(hash, &table[key]);
    }
    *hash = hash.write(b"}");
}

fn write_str(hash: &mut Fnv1a64, s: &str) {
    *hash = hash.write_u64(s.len() as u64);
    *hash = hash.write(s.as_bytes());
}

fn write_value(hash: &mut Fnv1a64, value: &toml::Value) {
    match value {
        toml::Value::String(s) => {
            *hash = hash.write(b"s");
            write_str(hash, s);
        }
        toml::Value::Integer(i) => {
            *hash = hash.write(b"i");
            *hash = hash.write_u64(u64::from_le_bytes(i.to_le_bytes()));
        }
        toml::Value::Float(x) => {
            *hash = hash.write(b"f");
            // -0.0 and 0.0 mean the same coordinate; every NaN is one NaN.
            let x = if *x == 0.0 { 0.0 } else { *x };
            let bits = if x.is_nan() {
                f64::NAN.to_bits()
            } else {
                x.to_bits()
            };
            *hash = hash.write_u64(bits);
        }
        toml::Value::Boolean(b) => *hash = hash.write(if *b { b"T" } else { b"F" }),
        toml::Value::Datetime(d) => {
            *hash = hash.write(b"d");
            write_str(hash, &d.to_string());
        }
        toml::Value::Array(items) => {
            *hash = hash.write(b"[");
            *hash = hash.write_u64(items.len() as u64);
            for item in items {
                write_value(hash, item);
            }
            *hash = hash.write(b"]");
        }
        toml::Value::Table(t) => write_table(hash, t),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = "name = \"s\"\n[robot]\nbase = [0.0, 1.5]\nlinks = 3\n";

    #[test]
    fn comments_whitespace_order_and_spelling_do_not_change_it() {
        let d = meaning_digest(SCENE).unwrap();
        assert!(d.starts_with(PREFIX));
        let edited = "# a new comment\nname   = \"s\"  # trailing\n\n[robot]\nlinks = 3\nbase = [0e0, 15e-1]\n";
        assert_eq!(meaning_digest(edited).unwrap(), d);
        assert_eq!(
            meaning_digest("name = \"s\"\nrobot = { base = [-0.0, 1.5], links = 3 }").unwrap(),
            d
        );
    }

    #[test]
    fn every_value_changes_it() {
        let d = meaning_digest(SCENE).unwrap();
        for other in [
            SCENE.replace("1.5", "1.25"),
            SCENE.replace("links = 3", "links = 4"),
            SCENE.replace("\"s\"", "\"t\""),
            SCENE.replace("[0.0, 1.5]", "[1.5, 0.0]"),
            SCENE.replace("links = 3", "links = 3.0"),
            format!("{SCENE}extra = true\n"),
        ] {
            assert_ne!(meaning_digest(&other).unwrap(), d, "{other}");
        }
    }

    #[test]
    fn planner_settings_are_not_part_of_the_meaning() {
        let d = meaning_digest(SCENE).unwrap();
        let with = format!("{SCENE}[planner]\ngoal_bias = 0.2\n[planner.weights]\nspread = 2.0\n");
        assert_eq!(meaning_digest(&with).unwrap(), d);
        let other = with.replace("goal_bias = 0.2", "goal_bias = 0.3");
        assert_eq!(meaning_digest(&other).unwrap(), d);
        // Only the top-level table is left out: a key of that name elsewhere counts.
        let nested = SCENE.replace("links = 3", "links = 3\nplanner = 1");
        assert_ne!(meaning_digest(&nested).unwrap(), d);
    }

    #[test]
    fn not_toml_has_no_digest() {
        assert_eq!(meaning_digest("name = "), None);
    }
}
