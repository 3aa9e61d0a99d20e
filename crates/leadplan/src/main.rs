//! The `leadplan` binary: parses the command line, runs the command, prints any error as
//! one report (what, where, how to fix) and exits with the documented code: 0 solved /
//! valid, 1 not solved / invalid, 2 bad input, 3 internal error.

use clap::Parser;
use leadplan::{Cli, CliError, ExitCode};
use std::io::Write;

fn main() -> std::process::ExitCode {
    // A panic is a bug: report it as an internal error, not as a backtrace dump.
    std::panic::set_hook(Box::new(|info| {
        let message = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| (*s).to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".to_string());
        let at = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        let e = CliError::Internal {
            message: format!("panic{at}: {message}"),
        };
        let _ = writeln!(std::io::stderr(), "{e}");
    }));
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
    let code = match std::panic::catch_unwind(|| {
        // Lets the end-to-end tests check that a bug ends as exit code 3 with a report.
        if std::env::var_os("LEADPLAN_TEST_PANIC").is_some() {
            panic!("LEADPLAN_TEST_PANIC is set");
        }
        leadplan::run(cli)
    }) {
        Ok(Ok(code)) => code,
        Ok(Err(e)) => {
            let _ = writeln!(std::io::stderr(), "{e}");
            e.exit_code()
        }
        Err(_) => ExitCode::Internal,
    };
    std::process::ExitCode::from(code.code())
}
