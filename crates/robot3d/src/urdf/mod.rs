//! Loading a [`Robot`] from URDF: a strict first pass over the XML (positions, joint types,
//! finite numbers), urdf-rs for the document, then the tree checks and conversion. Errors
//! are [`UrdfError`]s naming the file, the line and the element; the ranges and counts
//! checked are in [`limits`].

mod build;
mod error;
pub mod limits;
mod scan;

pub use error::{RangeLimit, UrdfError};

use crate::robot::Robot;
use std::path::Path;

impl Robot {
    /// Reads a robot from a URDF file; mesh files are resolved against its folder.
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Robot, UrdfError> {
        let path = path.as_ref();
        let io = |source| UrdfError::Io {
            file: path.to_path_buf(),
            source,
        };
        let bytes = std::fs::metadata(path).map_err(io)?.len();
        too_large(bytes, path)?;
        let text = std::fs::read_to_string(path).map_err(io)?;
        Robot::from_urdf_str(&text, path)
    }

    /// Reads a robot from URDF text; `file` names it in errors and its folder is where mesh
    /// file names are resolved.
    pub fn from_urdf_str(text: &str, file: impl AsRef<Path>) -> Result<Robot, UrdfError> {
        let file = file.as_ref();
        too_large(text.len() as u64, file)?;
        let positions = scan::scan(text, file)?;
        let doc = urdf_rs::read_from_string(text).map_err(|e| UrdfError::Parse {
            file: file.to_path_buf(),
            message: e.to_string(),
        })?;
        build::build(&doc, &positions, file)
    }
}

/// [`UrdfError::TooLarge`] when `bytes` is above [`limits::MAX_FILE_BYTES`].
fn too_large(bytes: u64, file: &Path) -> Result<(), UrdfError> {
    if bytes > limits::MAX_FILE_BYTES as u64 {
        return Err(UrdfError::TooLarge {
            file: file.to_path_buf(),
            bytes,
            limit: limits::MAX_FILE_BYTES,
        });
    }
    Ok(())
}
