//! The crate's toy "lines" problem (`multimodal_planner::toy`), named `lines` in these
//! tests.

use multimodal_planner::toy::Lines;

/// The toy problem, named `lines`.
pub fn lines() -> Lines {
    let mut p = Lines::new();
    p.name = "lines";
    p
}
