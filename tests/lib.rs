//! Workspace integration tests of leadplan (no library code: the tests live in
//! `solve_scenes.rs` and use the crates as a user would).
