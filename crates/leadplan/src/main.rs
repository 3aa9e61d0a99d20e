//! The `leadplan` binary: parses the command line, runs the command through the library
//! ([`leadplan::run`]), prints any error as one report (what, where, how to fix) and exits
//! with the documented code: 0 solved / valid, 1 not solved / invalid, 2 bad input,
//! 3 internal error (a panic is caught and reported as one).

use clap::Parser;
use leadplan::{Cli, ExitCode};
use std::io::Write;

fn main() -> std::process::ExitCode {
    // A panic is a bug: reported like any other error (with its place), not as a dump.
    leadplan::panic::install_hook();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // --help and --version print and succeed; usage errors exit with 2.
            let _ = e.print();
            return std::process::ExitCode::from(if e.use_stderr() {
                ExitCode::BadInput.code()
            } else {
                ExitCode::Success.code()
            });
        }
    };
    let code = match leadplan::panic::catch(|| leadplan::run(cli)) {
        Ok(code) => code,
        Err(e) => {
            let _ = writeln!(std::io::stderr(), "{e}");
            e.exit_code()
        }
    };
    std::process::ExitCode::from(code.code())
}
