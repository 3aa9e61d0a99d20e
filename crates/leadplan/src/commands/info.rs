//! `leadplan info`: a scene's robot, families, expanded edges and graph distance, and its
//! preflight warnings (errors under `--strict`).

use crate::cli::InfoArgs;
use crate::error::{Error, ExitCode};
use crate::setup::Setup;

/// Loads the scene and prints its [`crate::info::SceneInfo`] and preflight warnings.
pub fn run(args: &InfoArgs) -> Result<ExitCode, Error> {
    let mut setup = Setup::new(&args.scene)?;
    super::print(&setup.info().to_string());
    super::preflight(&mut setup, &args.preflight)?;
    Ok(ExitCode::Success)
}
