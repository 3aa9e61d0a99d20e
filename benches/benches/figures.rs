//! `cargo bench -p leadplan-bench --bench figures`: the full figure protocol with its
//! defaults (the paper's eight scenes and the shipped 3-D scenes x three planners x 30
//! trials, 20 s limit, all cores, output in `target/figures/`), through the same library
//! function as `leadplan-bench figures`.
//! Arguments cargo passes to bench targets (`--bench`, filters) are ignored.

use leadplan_bench::figures::{FiguresArgs, run};
use std::process::ExitCode;

fn main() -> ExitCode {
    match run(&FiguresArgs::default()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
