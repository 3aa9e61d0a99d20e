//! Robot files and `include`: a planar scene's `[robot]` (or a robot file) may say
//! `include = "planar-robots/monkey.toml"`, a file with a `[robot]` table's keys at its top
//! level (`[[body]]`, `[[end_effector]]`, and itself an `include`). The included bodies
//! and end-effectors come first, then the including file's own; `limits = { base = ... }`
//! beside the include replaces the named bodies' joint limits (the form is the joint's own
//! `limits`). The result is the scene table a file with the bodies written out would have,
//! so the scene's meaning, and its digest ([`scene_table`]), do not depend on whether the
//! robot was included or copied.
//!
//! A path is relative to the including file. A shipped scene ([`RobotFiles::Shipped`])
//! reads the robot files shipped with the crate (the workspace's `domains/planar-robots/`)
//! and never the file system; a scene on disk reads the file, and when there is no such
//! file, a path naming a shipped robot file is that shipped file (so a shipped scene copied
//! elsewhere still loads). A missing file, an include of a file that is already being
//! included (a loop) and a chain deeper than
//! [`MAX_INCLUDE_DEPTH`](super::limits::MAX_INCLUDE_DEPTH) are [`SceneError::Include`]
//! errors located at the `include` that fails. Robot files may use `pi` in expressions;
//! named constants are the scene's (`[constants]` in a robot file is an unknown key).

use super::RobotFiles;
use super::constants::{Constants, with_constants};
use super::error::{SceneError, line_column, parse_toml as parse};
use super::format::RobotFile;
use super::limits::{MAX_FILE_BYTES, MAX_INCLUDE_DEPTH};
use crate::shipped::shipped_robot_text;
use serde::Deserialize;
use std::io::Read;
use std::path::{Path, PathBuf};
use toml::{Spanned, Table, Value};

/// Where a scene or robot file comes from.
#[derive(Debug, Clone, PartialEq)]
enum Source {
    /// A file on disk.
    Disk(PathBuf),
    /// A file shipped with the crate, by its path under `domains/`.
    Shipped(String),
}

impl Source {
    fn name(&self) -> String {
        match self {
            Source::Disk(p) => p.display().to_string(),
            Source::Shipped(k) => k.clone(),
        }
    }
}

/// A file's `include`, with where it stands.
#[derive(Deserialize)]
struct IncludeAt {
    #[serde(default)]
    include: Option<Spanned<String>>,
}

/// A scene's `robot.include`, with where it stands.
#[derive(Deserialize)]
struct SceneIncludeAt {
    #[serde(default)]
    robot: Option<IncludeAt>,
}

/// The table of scene text `text` (`file` names it and locates its includes) with every
/// robot include resolved: what the scene means, as a TOML table. Text without includes
/// is its own table.
pub fn scene_table(text: &str, file: &str, robots: RobotFiles) -> Result<Table, SceneError> {
    let mut table: Table = parse(text, file)?;
    let include = parse::<SceneIncludeAt>(text, file)?
        .robot
        .and_then(|r| r.include);
    let Some(Value::Table(robot)) = table.remove("robot") else {
        return Ok(table);
    };
    let source = match robots {
        RobotFiles::Disk => Source::Disk(PathBuf::from(file)),
        RobotFiles::Shipped => Source::Shipped(file.to_string()),
    };
    let robot = resolve_robot(robot, include, text, &[source])?;
    table.insert("robot".into(), Value::Table(robot));
    Ok(table)
}

/// Robot table `own` of the last file of `chain` (whose text is `text`) with its
/// `include` (at `include`) and `limits` applied.
fn resolve_robot(
    mut own: Table,
    include: Option<Spanned<String>>,
    text: &str,
    chain: &[Source],
) -> Result<Table, SceneError> {
    own.remove("include");
    let limits = own.remove("limits");
    let here = chain.last().map(Source::name).unwrap_or_default();
    let mut merged = match include {
        Some(path) => {
            let mut included = included(&path, text, chain)?;
            for key in ["body", "end_effector"] {
                if let Some(Value::Array(mine)) = own.remove(key) {
                    match included.get_mut(key) {
                        Some(Value::Array(theirs)) => theirs.extend(mine),
                        _ => {
                            included.insert(key.into(), Value::Array(mine));
                        }
                    }
                }
            }
            // Anything else of `own` stays (and is then an unknown key of the robot).
            included.extend(own);
            included
        }
        None => own,
    };
    if let Some(Value::Table(limits)) = limits {
        set_limits(&mut merged, limits).map_err(|message| SceneError::Invalid {
            file: here,
            item: "robot.limits".into(),
            message,
        })?;
    }
    Ok(merged)
}

/// The resolved robot table of the file that `path` (written in the last file of
/// `chain`, whose text is `text`) names.
fn included(path: &Spanned<String>, text: &str, chain: &[Source]) -> Result<Table, SceneError> {
    let (line, column) = line_column(text, path.span().start);
    let from = chain.last().map(Source::name).unwrap_or_default();
    let fail = |message: String| SceneError::Include {
        file: from.clone(),
        line,
        column,
        path: path.get_ref().clone(),
        message,
    };
    if chain.len() > MAX_INCLUDE_DEPTH {
        return Err(fail(format!(
            "includes nest more than {MAX_INCLUDE_DEPTH} deep"
        )));
    }
    let (source, included_text) = read(path.get_ref(), chain).map_err(fail)?;
    if chain.contains(&source) {
        let mut names: Vec<String> = chain.iter().map(Source::name).collect();
        names.push(source.name());
        return Err(fail(format!("includes itself: {}", names.join(" -> "))));
    }
    let name = source.name();
    // Located errors in the robot file itself, with only `pi` in scope.
    with_constants(&Constants::default(), || {
        parse::<RobotFile>(&included_text, &name)
    })?;
    let table: Table = parse(&included_text, &name)?;
    let include = parse::<IncludeAt>(&included_text, &name)?.include;
    let mut chain = chain.to_vec();
    chain.push(source);
    resolve_robot(table, include, &included_text, &chain)
}

/// The source and text of `path`, relative to the last file of `chain`.
fn read(path: &str, chain: &[Source]) -> Result<(Source, String), String> {
    let shipped = |key: Option<String>| {
        key.and_then(|k| shipped_robot_text(&k).map(|t| (Source::Shipped(k), t.to_string())))
    };
    match chain.last() {
        Some(Source::Disk(from)) => {
            let dir = from.parent().unwrap_or(Path::new(""));
            let candidate = normalise_disk(&dir.join(path));
            if candidate.is_file() {
                return read_limited(&candidate).map(|t| (Source::Disk(candidate), t));
            }
            // A shipped robot file named from a scene on disk.
            shipped(normalise(path)).ok_or_else(|| {
                format!(
                    "no such file '{}' (a path is relative to the including file)",
                    candidate.display()
                )
            })
        }
        Some(Source::Shipped(from)) => {
            let dir = from.rsplit_once('/').map_or("", |(d, _)| d);
            let key = normalise(&format!("{dir}/{path}"));
            let known = key.clone();
            shipped(key).ok_or_else(|| {
                format!(
                    "'{}' is not a robot file shipped with the scenes (shipped: {})",
                    known.unwrap_or_else(|| path.to_string()),
                    crate::shipped::shipped_robot_files().join(", ")
                )
            })
        }
        None => Err("no including file".into()),
    }
}

/// The text of the file at `path`, refused past [`MAX_FILE_BYTES`] without reading more.
fn read_limited(path: &Path) -> Result<String, String> {
    let file = std::fs::File::open(path).map_err(|e| format!("cannot read: {e}"))?;
    let mut text = String::new();
    file.take(MAX_FILE_BYTES as u64 + 1)
        .read_to_string(&mut text)
        .map_err(|e| format!("cannot read: {e}"))?;
    if text.len() > MAX_FILE_BYTES {
        return Err(format!("more than {MAX_FILE_BYTES} bytes"));
    }
    Ok(text)
}

/// `path` with `.` and `x/..` removed (lexically; symlinks are not followed), so that one
/// file has one name in a chain of includes.
fn normalise_disk(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            std::path::Component::CurDir => {}
            std::path::Component::ParentDir
                if matches!(
                    out.components().next_back(),
                    Some(std::path::Component::Normal(_))
                ) =>
            {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

/// A shipped path (`/`-separated, relative to `domains/`) with `.`, `x/..` and empty parts
/// removed; `None` when it leaves `domains/`.
fn normalise(path: &str) -> Option<String> {
    let mut parts: Vec<&str> = Vec::new();
    for part in path.split('/') {
        match part {
            "" | "." => {}
            ".." => {
                parts.pop()?;
            }
            p => parts.push(p),
        }
    }
    Some(parts.join("/"))
}

/// Replaces the joint `limits` of the bodies of `robot` named in `limits`.
fn set_limits(robot: &mut Table, limits: Table) -> Result<(), String> {
    let Some(Value::Array(bodies)) = robot.get_mut("body") else {
        return Err("there are no bodies to set limits of".into());
    };
    for (name, value) in limits {
        let body = bodies
            .iter_mut()
            .filter_map(Value::as_table_mut)
            .find(|b| b.get("name").and_then(Value::as_str) == Some(name.as_str()))
            .ok_or_else(|| format!("unknown body '{name}'"))?;
        let joint = body
            .get_mut("joint")
            .and_then(Value::as_table_mut)
            .filter(|j| j.contains_key("limits"))
            .ok_or_else(|| format!("body '{name}' has no joint limits to replace"))?;
        joint.insert("limits".into(), value);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_paths_are_normalised() {
        assert_eq!(normalise("a/./b//c").as_deref(), Some("a/b/c"));
        assert_eq!(normalise("a/../b").as_deref(), Some("b"));
        assert_eq!(normalise("../b"), None);
        assert_eq!(
            normalise_disk(Path::new("x/./y/../z")),
            PathBuf::from("x/z")
        );
        assert_eq!(normalise_disk(Path::new("../z")), PathBuf::from("../z"));
    }

    #[test]
    fn limits_replace_a_named_body_s() {
        let mut robot: Table = toml::from_str(
            "[[body]]\nname = \"a\"\njoint = { type = \"revolute\", limits = [-1, 1] }\n\
             [[body]]\nname = \"f\"\njoint = { type = \"fixed\" }\n",
        )
        .unwrap();
        let limits: Table = toml::from_str("a = [-2, 2]").unwrap();
        set_limits(&mut robot, limits).unwrap();
        assert_eq!(
            robot["body"][0]["joint"]["limits"],
            toml::from_str::<Table>("l = [-2, 2]").unwrap()["l"]
        );
        let fixed: Table = toml::from_str("f = [0, 1]").unwrap();
        assert!(
            set_limits(&mut robot, fixed)
                .unwrap_err()
                .contains("no joint limits")
        );
        let unknown: Table = toml::from_str("g = [0, 1]").unwrap();
        assert!(
            set_limits(&mut robot, unknown)
                .unwrap_err()
                .contains("unknown body 'g'")
        );
    }
}
