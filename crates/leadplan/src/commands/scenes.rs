//! `leadplan scenes`: the shipped scenes, one line each.

use crate::error::{Error, ExitCode};

/// Lists the shipped scenes.
pub fn run() -> Result<ExitCode, Error> {
    let scenes = crate::scene::shipped();
    let width = scenes.iter().map(|(n, _)| n.len()).max().unwrap_or(0);
    let mut out = String::new();
    for (name, description) in scenes {
        out.push_str(&format!("{name:<width$}  {description}\n"));
    }
    super::print(&out);
    Ok(ExitCode::Success)
}
