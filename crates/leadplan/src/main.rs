//! The `leadplan` binary: parses the command line, runs the command through the library
//! ([`leadplan::run`]), prints any error as one report (what, where, how to fix) and exits
//! with the documented code: 0 solved / valid, 1 not solved / invalid, 2 bad input,
//! 3 internal error (a panic is caught and reported as one).

use clap::Parser;
use leadplan::{Cli, Error, ExitCode};
use std::io::Write;

fn main() -> std::process::ExitCode {
    // A panic is a bug: its location goes into the report, not a backtrace dump.
    std::panic::set_hook(Box::new(|info| {
        let at = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        let e = Error::Internal {
            message: format!("panic{at}: {}", leadplan::panic::message(info.payload())),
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
    let code = match leadplan::panic::catch(|| leadplan::run(cli)) {
        Ok(code) => code,
        // The hook has already reported a panic.
        Err(Error::Internal { message }) if message.starts_with("panic: ") => ExitCode::Internal,
        Err(e) => {
            let _ = writeln!(std::io::stderr(), "{e}");
            e.exit_code()
        }
    };
    std::process::ExitCode::from(code.code())
}
