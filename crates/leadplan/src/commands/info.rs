//! `leadplan info`: a scene's robot, families, expanded edges and graph distance.

use crate::cli::InfoArgs;
use crate::error::{Error, ExitCode};
use crate::setup::Setup;

/// Loads the scene and prints its [`crate::info::SceneInfo`].
pub fn run(args: &InfoArgs) -> Result<ExitCode, Error> {
    let setup = Setup::new(&args.scene)?;
    super::print(&setup.info().to_string());
    Ok(ExitCode::Success)
}
