//! Shared code of the leadplan benchmarks (the figure reproduction, the single-mode parity
//! problems and the CI gate live here as they are built).

pub mod single_mode;
